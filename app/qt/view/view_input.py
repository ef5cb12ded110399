"""The 3-D view's mouse and keys: `ViewInput`, an event filter on the view's interactor.

The view owns its mouse and keys: VTK's interactor (and PyVista's key bindings) get none of
them, so nothing can change the picture behind the state's back.  In the orbit camera a left
drag turns the eye about the model (`SceneView.turn`, TURN_DEGREES_PER_PIXEL) and the wheel
moves it nearer or farther (`SceneView.zoom`, ZOOM_PER_NOTCH a notch); in the course camera
a drag or the wheel only emits the view's `hint(COURSE_HINT)`.  A click (press and release
within CLICK_SLOP pixels) picks the surface (`SceneView.pick`).  A drag is an interaction:
the view draws a large mesh's stand-in until the button is let go.
"""
from __future__ import annotations

from typing import TYPE_CHECKING, cast

from PySide6 import QtCore, QtGui

from ...core.camera import CLICK_SLOP, TURN_DEGREES_PER_PIXEL, ZOOM_PER_NOTCH
from ..language import mark, tr

if TYPE_CHECKING:
    from .scene_view import SceneView

__all__ = ["ViewInput", "COURSE_HINT"]

COURSE_HINT = mark("ViewInput", "the course camera is fixed: switch to orbit to turn the model")
_INPUT_EVENTS = {QtCore.QEvent.Type.KeyPress, QtCore.QEvent.Type.KeyRelease, QtCore.QEvent.Type.MouseButtonPress,
                 QtCore.QEvent.Type.MouseButtonRelease, QtCore.QEvent.Type.MouseButtonDblClick,
                 QtCore.QEvent.Type.MouseMove, QtCore.QEvent.Type.Wheel}


class ViewInput(QtCore.QObject):
    """Turns the plotter's mouse and key events into the view's camera moves and picks."""

    def __init__(self, view: SceneView):
        super().__init__(view)
        self.view = view
        self._press: QtCore.QPointF | None = None    # where the left button went down
        self._last: QtCore.QPointF | None = None     # the pointer at the last drag step
        self._dragging = False
        self._interacting = False                    # this drag began an interaction (orbit only)

    def eventFilter(self, obj: QtCore.QObject, ev: QtCore.QEvent) -> bool:  # noqa: N802
        """The plotter's keys and mouse are the view's: handled here, never passed to VTK."""
        view = self.view
        t = ev.type()
        if obj is not view.plotter:
            return False
        if t == QtCore.QEvent.Type.Resize:
            QtCore.QTimer.singleShot(0, view.sync_size)
            return False
        if t not in _INPUT_EVENTS or view.closed:
            return False
        mouse = cast(QtGui.QMouseEvent, ev)
        if t == QtCore.QEvent.Type.MouseButtonPress and mouse.button() == QtCore.Qt.MouseButton.LeftButton:
            self._press = self._last = mouse.position()
            self._dragging = False
        elif t == QtCore.QEvent.Type.MouseMove and self._press is not None:
            self._drag(mouse.position())
        elif t == QtCore.QEvent.Type.MouseButtonRelease and mouse.button() == QtCore.Qt.MouseButton.LeftButton:
            start, self._press = self._press, None
            if self._dragging:
                self._dragging = False
                if self._interacting:
                    self._interacting = False
                    view.set_interacting(False)
            elif start is not None:
                at = mouse.position()
                QtCore.QTimer.singleShot(0, lambda: self._pick_later(at))
        elif t == QtCore.QEvent.Type.Wheel:
            if view.state.camera == "orbit":
                notches = cast(QtGui.QWheelEvent, ev).angleDelta().y() / 120.0
                view.zoom(ZOOM_PER_NOTCH ** -notches)
            else:
                view.hint.emit(tr("ViewInput", COURSE_HINT))
        return True

    def _drag(self, pos: QtCore.QPointF) -> None:
        view = self.view
        assert self._press is not None and self._last is not None
        d = pos - self._press
        if not self._dragging and abs(d.x()) <= CLICK_SLOP and abs(d.y()) <= CLICK_SLOP:
            return
        if view.state.camera != "orbit":
            if not self._dragging:
                view.hint.emit(tr("ViewInput", COURSE_HINT))
            self._dragging = True
            return
        if not self._dragging:
            self._dragging = self._interacting = True
            view.set_interacting(True)
        step = pos - self._last
        self._last = pos
        view.turn(-TURN_DEGREES_PER_PIXEL * step.x(), TURN_DEGREES_PER_PIXEL * step.y())

    def _pick_later(self, pos) -> None:
        if not self.view.closed:
            self.view.pick(pos.x(), pos.y())
