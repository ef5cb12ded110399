"""The page's picked-point readout: what one click on the view shows (the window's readout).

`probe_at(scene, x, y[, mesh])` is `core.picking.pick` at the pixel (x, y) of the scene's viewport
(column from the left, row from the top) on the mesh the scene shades, with the scene's model
matrix and viewer; `readout_lines(probe, state)` its text: p, n, v, then for each light that is
on l, r (Phong) or h (Blinn-Phong), its attenuation and spot factors and its three terms, then
the terms summed over the lights and the colour I.  No trame import here.
"""
from __future__ import annotations

from typing import Any

import numpy as np

from meshio_course.mesh import CourseMesh

from ..core.geometry import shading_geometry
from ..core.picking import pick
from ..core.state import ShadingState
from ..render.scene import ShadingScene

__all__ = ["probe_at", "readout_lines", "HINT"]

HINT = "Click the surface to see p and the lecture's vectors and terms there."


def probe_at(scene: ShadingScene, x: float, y: float, mesh: CourseMesh | None = None) -> dict[str, Any] | None:
    """What pixel (x, y) of the scene's viewport shows of the surface (None: the background):
    of the mesh the scene draws, or of `mesh` under its own fit (a heavy mesh whose stand-in
    the scene draws: its still frames show the full mesh)."""
    model = None if mesh is not None else scene.model_matrix
    mesh = mesh if mesh is not None else scene.mesh
    if mesh is None:
        return None
    points, faces, normals = shading_geometry(mesh, scene.state)
    return pick(points, faces, normals, scene.state, scene.viewport_size, int(x), int(y),
                model, eye=scene.eye())


def _v(a: Any) -> str:
    return "(" + ", ".join(f"{float(x):.3f}" for x in np.asarray(a, dtype=float).ravel()) + ")"


def readout_lines(probe: dict[str, Any] | None, state: ShadingState) -> list[str]:
    """The readout's lines for `probe` (the hint when the click missed the surface)."""
    if probe is None:
        return [HINT]
    out = [f"p = {_v(probe['p'])}", f"n = {_v(probe['n'])}", f"v = {_v(probe['v'])}"]
    half = state.specular == "blinn"
    for light in probe["lights"]:
        i = light["index"]
        out += [f"light {i}: l = {_v(light['l'])}",
                f"  {'h' if half else 'r'} = {_v(light['h'] if half else light['r'])}",
                f"  att = {light['att']:.3f}, spot = {light['spot']:.3f}",
                f"  ambient {_v(light['ambient'])}, diffuse {_v(light['diffuse'])}, "
                f"specular {_v(light['specular'])}"]
    if not probe["lights"]:
        out.append("(no light is on)")
    out += [f"ambient = {_v(probe['ambient'])}", f"diffuse = {_v(probe['diffuse'])}",
            f"specular = {_v(probe['specular'])}", f"I = {_v(probe['color'])}"]
    return out
