"""shading_lab.qt.view.view_input: the 3-D view's mouse, fed synthetic events through a stand-in view
that records what it is asked: a drag in the orbit camera turns the eye by TURN_DEGREES_PER_PIXEL
a pixel (worked out by hand), the wheel zooms by ZOOM_PER_NOTCH a notch, a click picks where it
was, the course camera hints (a drag there begins and ends no interaction); and nothing reaches VTK."""
from __future__ import annotations

import pytest
from PySide6 import QtCore, QtGui

from shading_lab.core.camera import CLICK_SLOP
from shading_lab.core.state import ShadingState
from shading_lab.qt.view.view_input import ViewInput

LEFT = QtCore.Qt.MouseButton.LeftButton
NONE = QtCore.Qt.KeyboardModifier.NoModifier


class View(QtCore.QObject):
    hint = QtCore.Signal(str)

    def __init__(self, camera):
        super().__init__()
        self.plotter = QtCore.QObject()
        self.state = ShadingState(camera=camera)
        self.closed = False
        self.asked: list[tuple] = []
        self.hint.connect(lambda text: self.asked.append(("hint", text)))

    def turn(self, d_azimuth, d_elevation):
        self.asked.append(("turn", round(d_azimuth, 9), round(d_elevation, 9)))

    def zoom(self, factor):
        self.asked.append(("zoom", round(factor, 12)))

    def pick(self, x, y):
        self.asked.append(("pick", x, y))

    def set_interacting(self, on):
        self.asked.append(("interacting", on))

    def sync_size(self):
        self.asked.append(("sync_size",))


def _mouse(kind, x, y, button=LEFT):
    t = {"press": QtCore.QEvent.Type.MouseButtonPress, "move": QtCore.QEvent.Type.MouseMove,
         "release": QtCore.QEvent.Type.MouseButtonRelease}[kind]
    held = QtCore.Qt.MouseButton.NoButton if kind == "release" else button
    at = QtCore.QPointF(x, y)
    return QtGui.QMouseEvent(t, at, at, button if kind != "move" else QtCore.Qt.MouseButton.NoButton, held, NONE)


def _wheel(degrees_times_8):
    at = QtCore.QPointF(50, 50)
    return QtGui.QWheelEvent(at, at, QtCore.QPoint(0, 0), QtCore.QPoint(0, degrees_times_8),
                             QtCore.Qt.MouseButton.NoButton, NONE, QtCore.Qt.ScrollPhase.NoScrollPhase, False)


@pytest.fixture
def orbit(qapp):
    view = View("orbit")
    return view, ViewInput(view)


def _send(view, vi, *events):
    return [vi.eventFilter(view.plotter, ev) for ev in events]


def test_a_drag_turns_the_eye_step_by_step_and_ends_the_interaction(orbit):
    view, vi = orbit
    taken = _send(view, vi, _mouse("press", 10, 10), _mouse("move", 10 + CLICK_SLOP, 10),     # still a click
                  _mouse("move", 20, 15), _mouse("move", 25, 5), _mouse("release", 25, 5))
    assert all(taken)                                      # every event kept from VTK
    # first step from the press: (10, 5) px -> (-0.4 * 10, 0.4 * 5); then (5, -10) px -> (-2, -4)
    assert view.asked == [("interacting", True), ("turn", -4.0, 2.0), ("turn", -2.0, -4.0), ("interacting", False)]


def test_the_wheel_zooms_by_a_factor_a_notch(orbit):
    view, vi = orbit
    _send(view, vi, _wheel(240), _wheel(-120))
    assert view.asked == [("zoom", round(1.1 ** -2, 12)), ("zoom", round(1.1, 12))]     # nearer, then farther


def test_a_click_picks_where_it_was_once_the_events_have_run(orbit, qtbot):
    view, vi = orbit
    _send(view, vi, _mouse("press", 30, 40), _mouse("move", 31, 41), _mouse("release", 31, 41))
    assert view.asked == []
    qtbot.waitUntil(lambda: view.asked == [("pick", 31.0, 41.0)], timeout=5000)


def test_the_course_camera_hints_and_neither_turns_nor_zooms(qapp):
    view = View("course")
    vi = ViewInput(view)
    _send(view, vi, _wheel(120), _mouse("press", 0, 0), _mouse("move", 50, 0), _mouse("move", 90, 0),
          _mouse("release", 90, 0))
    assert [a[0] for a in view.asked if a[0] != "interacting"] == ["hint", "hint"]   # the wheel; the drag once
    assert "orbit" in view.asked[0][1]


def test_a_drag_in_the_course_camera_asks_for_nothing_but_the_hint(qapp):
    view = View("course")
    vi = ViewInput(view)
    _send(view, vi, _mouse("press", 0, 0), _mouse("move", 50, 0), _mouse("release", 50, 0))
    assert [a[0] for a in view.asked] == ["hint"]


def test_events_of_other_objects_and_of_a_closed_view_pass_on(orbit):
    view, vi = orbit
    assert vi.eventFilter(QtCore.QObject(), _wheel(120)) is False
    view.closed = True
    assert vi.eventFilter(view.plotter, _wheel(120)) is False and view.asked == []
