"""Still frames of large meshes for the window's views: `StillFrames`, the Qt side of
`render.still.StillRenderer`.

One per window (the 2x2 view's four views share it, one key each): it starts the renderer
on the first large mesh, and turns the renderer's results, which arrive in its thread, into
Qt signals delivered on the GUI thread.  A view asks with a token and keeps only the result
of its latest token, so a frame that a later change made stale is never shown.  Each full
frame's time goes into the window's `FrameBudget`: what a large mesh costs on this machine
is learnt from the frames that draw it.
"""
from __future__ import annotations

from PySide6 import QtCore

from ..render.lod import FrameBudget
from ..render.still import StillRenderer

__all__ = ["StillFrames"]


class StillFrames(QtCore.QObject):
    ready = QtCore.Signal(object, int, object)     # key, token, image
    failed = QtCore.Signal(object, object, str)    # key, token, message
    _timed = QtCore.Signal(object, int, object, float)

    def __init__(self, budget: FrameBudget | None = None, parent=None):
        super().__init__(parent)
        self.budget = budget
        self._renderer: StillRenderer | None = None
        self._mesh = None
        self._timed.connect(self._arrived)         # queued: emitted in the renderer's thread

    def _worker(self) -> StillRenderer:
        if self._renderer is None:
            self._renderer = StillRenderer(lambda k, t, img, sec: self._timed.emit(k, t, img, sec),
                                           lambda k, t, msg: self.failed.emit(k, t, msg))
        return self._renderer

    def _arrived(self, key, token: int, image, seconds: float) -> None:
        if self.budget is not None and self._mesh is not None:
            self.budget.record(self._mesh.n_faces, seconds, image.shape[0] * image.shape[1])
        self.ready.emit(key, token, image)

    def set_mesh(self, mesh, token: int) -> None:
        """The full mesh the still frames show (built in the renderer's thread)."""
        if mesh is not self._mesh:
            self._mesh = mesh
            self._worker().set_mesh(mesh, token)

    def request(self, key, token: int, state, size, orbit_eye) -> None:
        self._worker().request(key, token, state, size, orbit_eye)

    def cancel(self, key) -> None:
        if self._renderer is not None:
            self._renderer.cancel(key)

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
        self._mesh = None
