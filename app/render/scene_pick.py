"""Picking on a ShadingScene: `ScenePicker.pick(scene, x, y, full_mesh)` is what pixel (x, y) of
the scene's viewport shows of the surface (`core.picking.pick`), for the window's view and the
web page alike.

It picks the mesh as it is shaded (`core.geometry.shading_geometry`: the chosen normals, split
at creases), kept while the mesh and its normals' settings stay, so a click does not compute
normals again.  A heavy mesh is picked on its full mesh under that mesh's own fit (what its
still frames show), never on the stand-in the scene may be drawing.
"""
from __future__ import annotations

from typing import Any

import numpy as np

from meshio_course.mesh import CourseMesh

from ..core.geometry import shading_geometry
from ..core.picking import pick
from .scene import ShadingScene

__all__ = ["ScenePicker"]


class ScenePicker:
    """Picks on one scene, keeping the shaded geometry of the last mesh it picked on."""

    def __init__(self) -> None:
        self._cache: tuple[CourseMesh, tuple[str, float], Any] | None = None

    def geometry(self, mesh: CourseMesh, scene: ShadingScene) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(points, faces, normals) of `mesh` as the scene's state shades it."""
        key = (scene.state.normals_source, scene.state.crease_angle)
        if self._cache is None or self._cache[0] is not mesh or self._cache[1] != key:
            self._cache = (mesh, key, shading_geometry(mesh, scene.state))
        return self._cache[2]

    def pick(self, scene: ShadingScene, x: int, y: int, full_mesh: CourseMesh | None = None,
             size: tuple[int, int] | None = None) -> dict | None:
        """`core.picking.pick` at pixel (x, y) of the scene's viewport (column from the left, row
        from the top; `size` the viewport's pixels where its window knows better than the scene):
        of `full_mesh` under its own fit where given (a heavy mesh), else of the mesh the scene
        draws with the scene's model matrix; None off the surface."""
        mesh = full_mesh if full_mesh is not None else scene.mesh
        if mesh is None:
            return None
        points, faces, normals = self.geometry(mesh, scene)
        model = None if full_mesh is not None else scene.model_matrix
        return pick(points, faces, normals, scene.state, size or scene.viewport_size, int(x), int(y), model,
                    eye=scene.eye())

    def clear(self) -> None:
        """Forget the kept geometry (the mesh is gone)."""
        self._cache = None
