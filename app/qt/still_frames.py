"""Still frames of large meshes for the window's views: `StillFrames`, the Qt side of
`render.still_renderer.StillRenderer`.

One per window (the 2x2 view's four views share it, one key each): it starts the renderer
on the first large mesh, and turns the renderer's results, which arrive in its thread, into
Qt signals delivered on the GUI thread.  A view asks with a token and keeps only the result
of its latest token, so a frame that a later change made stale is never shown.  The still
frames' times do not go into the window's `FrameBudget`: drawn offscreen and culled
(`render/cull.py`), they cost what no count of triangles predicts, and the budget sizes the
stand-ins the window draws, which are never culled.
"""
from __future__ import annotations

import numpy as np
from PySide6 import QtCore

from meshio_course.mesh import CourseMesh

from ..core.state import ShadingState
from ..render.mesh_plan import MeshPlan
from ..render.still_renderer import StillRenderer

__all__ = ["StillFrames"]


class StillFrames(QtCore.QObject):
    ready = QtCore.Signal(object, int, object)     # key, token, image
    failed = QtCore.Signal(object, object, str)    # key, token, message

    def __init__(self, parent: QtCore.QObject | None = None):
        super().__init__(parent)
        self._renderer: StillRenderer | None = None
        self._mesh: CourseMesh | None = None

    def _worker(self) -> StillRenderer:
        if self._renderer is None:
            # emitted in the renderer's thread: queued to the views, which live in the GUI's
            self._renderer = StillRenderer(lambda k, t, img: self.ready.emit(k, t, img),
                                           lambda k, t, msg: self.failed.emit(k, t, msg))
        return self._renderer

    def set_mesh(self, plan: MeshPlan, token: int) -> None:
        """The full mesh the still frames show (built in the renderer's thread)."""
        if plan.mesh is not self._mesh:
            self._mesh = plan.mesh
            self._worker().set_mesh(plan.full(), token)

    def request(self, key: object, token: int, state: ShadingState, size: tuple[int, int],
                orbit_eye: np.ndarray | None) -> None:
        self._worker().request(key, token, state, size, orbit_eye)

    def cancel(self, key: object) -> None:
        if self._renderer is not None:
            self._renderer.cancel(key)

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
        self._mesh = None
