"""The window as people use it: each defect seen with real mouse and keyboard, reproduced, and the
features users of desktop mesh viewers expect (undo, help, fit view, tooltips)."""
from __future__ import annotations

import gc

import numpy as np
import pytest
from PySide6 import QtCore, QtGui, QtWidgets

from meshio_course.resources import TEAPOT
from shading_lab.core.camera import fitted_eye
from shading_lab.core.state import FIELDS
from shading_lab.qt.menus import recent_label
from shading_lab.qt.settings import AppSettings
from shading_lab.qt.widgets import ColorButton
from shading_lab.qt.window import MainWindow, start
from shading_lab.qt.window_files import OPEN_FILTERS

LEFT = QtCore.Qt.MouseButton.LeftButton


def _drag(qtbot, view, dx=120, dy=40):
    w, h = view.viewport_size()
    qtbot.mousePress(view.plotter, LEFT, pos=QtCore.QPoint(w // 2, h // 2))
    for k in range(1, 11):
        qtbot.mouseMove(view.plotter, QtCore.QPoint(w // 2 + dx * k // 10, h // 2 + dy * k // 10))
    qtbot.mouseRelease(view.plotter, LEFT, pos=QtCore.QPoint(w // 2 + dx, h // 2 + dy))


def _wheel(widget, notches=1):
    pos = QtCore.QPointF(widget.width() / 2, widget.height() / 2)
    ev = QtGui.QWheelEvent(pos, widget.mapToGlobal(pos), QtCore.QPoint(0, 0), QtCore.QPoint(0, 120 * notches),
                           QtCore.Qt.MouseButton.NoButton, QtCore.Qt.KeyboardModifier.NoModifier,
                           QtCore.Qt.ScrollPhase.NoScrollPhase, False)
    QtWidgets.QApplication.sendEvent(widget, ev)


# --------------------------------------------------------------------------- 1, 2: the cameras
def test_orbiting_never_changes_the_course_picture(window, qtbot, tmp_path):
    course = window.view.image()
    c0 = window.state.camera_position
    window.panel.camera.setCurrentIndex(window.panel.camera.findData("orbit"))
    _drag(qtbot, window.view)
    _drag(qtbot, window.view, -60, 80)
    assert window.state.camera_position == c0
    window.panel.camera.setCurrentIndex(window.panel.camera.findData("course"))
    np.testing.assert_array_equal(window.view.image(), course)
    # and across a restart: the settings keep the orbit view apart from the state
    window.save_settings()
    again = MainWindow(TEAPOT, settings=AppSettings(window.settings.path))
    qtbot.addWidget(again)
    again.resize(window.size())
    again.show()
    qtbot.waitExposed(again)
    qtbot.wait(20)                                      # its first layout settles, as in the fixture
    assert again.state.camera_position == c0 and again.state.camera == "course"
    assert again.view.image().shape == course.shape
    np.testing.assert_array_equal(again.view.image(), course)
    again.close()


def test_reset_in_orbit_goes_back_to_the_fitted_view(window, qtbot):
    window.state.camera = "orbit"
    view = window.view
    home = view.orbit_eye
    _drag(qtbot, view)
    assert not np.allclose(view.orbit_eye, home)
    window.act_reset.trigger()
    w, h = view.viewport_size()
    np.testing.assert_allclose(view.orbit_eye, fitted_eye(window.state.camera_position, w / h,
                                                         view.scene.model_corners()), rtol=1e-12)


def test_reset_in_course_brings_the_viewer_back(window):
    window.state.camera_position = (3.0, 1.0, 4.0)
    window.act_reset.trigger()
    assert window.state.camera_position == FIELDS["camera_position"][0]


@pytest.mark.parametrize("size", [(700, 1000), (1400, 500)])
def test_the_orbit_camera_fits_the_model_in_a_tall_or_wide_view(window, qtbot, size):
    window.toggle_docks()                      # the view alone: its aspect is the window's
    window.resize(*size)
    qtbot.wait(50)
    window.state.camera = "orbit"
    window.act_reset.trigger()
    img = window.view.image()
    bg = np.rint(np.asarray(window.state.background) * 255)
    covered = np.abs(img.astype(int) - bg).max(axis=2) > 2
    assert covered.sum() > 5000
    rows, cols = np.flatnonzero(covered.any(axis=1)), np.flatnonzero(covered.any(axis=0))
    h, w = covered.shape
    assert rows[0] > 0 and rows[-1] < h - 1 and cols[0] > 0 and cols[-1] < w - 1, "the model is cut off"
    # and it fills the view along its tighter side (fitted, not merely small)
    assert max((rows[-1] - rows[0]) / h, (cols[-1] - cols[0]) / w) > 0.6


# --------------------------------------------------------------------------- 4: VTK's keys are off
@pytest.mark.parametrize("key", ["w", "s", "3", "f", "p", "e", "q", "j", "t", "c", "a", "u", "v", "b"])
def test_vtks_and_pyvistas_key_bindings_do_nothing(window, qtbot, key):
    view = window.view
    before = view.image()
    rep = view.scene.property.GetRepresentation()
    view.plotter.setFocus()
    qtbot.keyClick(view.plotter, key)
    qtbot.wait(20)
    assert view.scene.property.GetRepresentation() == rep and window.state.representation == "surface"
    assert not view.plotter.render_window.GetStereoRender()
    assert window.isVisible() and not view._closed
    np.testing.assert_array_equal(view.image(), before)


def test_a_course_camera_drag_says_why_nothing_moves(window, qtbot):
    before = window.view.image()
    _drag(qtbot, window.view)
    assert "course camera is fixed" in window.statusBar().currentMessage()
    np.testing.assert_array_equal(window.view.image(), before)


# --------------------------------------------------------------------------- 5: the wheel over a dock
def test_the_wheel_over_an_unfocused_control_scrolls_the_dock_not_the_value(window, qtbot):
    combos = [window.panel.representation, window.panel.camera, window.panel.interpolation]
    spin = window.panel.sliders["ka"].spin
    slider = window.panel.sliders["ks"].slider
    window.panel.sliders["kd"].spin.setFocus()         # the focus elsewhere
    before = window.state.to_dict()
    for w in combos + [spin, slider]:
        _wheel(w, -1)
        _wheel(w, 1)
    assert window.state.to_dict() == before
    window.activateWindow()
    window.panel.sections["surface"].set_open(True)
    window.panel.representation.setFocus()
    qtbot.waitUntil(window.panel.representation.hasFocus)
    _wheel(window.panel.representation, -1)           # focused but never clicked: it stays
    assert window.state.representation == "surface"
    qtbot.mouseClick(window.panel.representation, LEFT)
    window.panel.representation.hidePopup()
    qtbot.waitUntil(window.panel.representation.hasFocus)
    _wheel(window.panel.representation, -1)           # clicked: it changes, as a user asked
    assert window.state.representation == "wireframe"


# --------------------------------------------------------------------------- 6: the view owns the window
@pytest.mark.parametrize("size", [(1200, 760), (900, 600), (800, 600)])
def test_the_view_gets_most_of_the_window(window, qtbot, size):
    window.resize(*size)
    qtbot.wait(50)
    assert window.view.width() >= 0.55 * window.width(), (window.view.width(), window.width())
    # every dock's form scrolls, so nothing is out of reach at the bottom
    for dock in (window.panel, window.readout, window.surface):
        assert isinstance(dock.widget(), QtWidgets.QScrollArea)


def test_ctrl_d_hides_and_shows_the_docks(window, qtbot):
    window.act_docks.trigger()
    qtbot.wait(50)
    assert not any(d.isVisible() for d in window.docks)
    assert window.view.width() >= 0.95 * window.width()
    window.act_docks.trigger()
    assert window.panel.isVisible() and window.readout.isVisible()


# --------------------------------------------------------------------------- 7: refused values say so
def test_a_typed_value_out_of_range_is_refused_where_the_user_looks(window, qtbot):
    spin = window.panel.sliders["ka"].spin
    spin.setFocus()
    spin.lineEdit().selectAll()
    qtbot.keyClicks(spin.lineEdit(), "5")
    qtbot.keyClick(spin.lineEdit(), QtCore.Qt.Key.Key_Return)
    assert window.state.ka == pytest.approx(0.1)
    assert "ka: 5 is outside 0 to 1; kept 0.1" in window.statusBar().currentMessage()
    assert "d33" in spin.styleSheet() and "outside 0 to 1" in spin.toolTip()
    spin.lineEdit().selectAll()
    qtbot.keyClicks(spin.lineEdit(), "x")
    assert "'x' is not a number" in window.statusBar().currentMessage()


def test_shininess_box_and_slider_share_one_range_and_zero_is_explained(window):
    s = window.panel.sliders["shininess"]
    assert (s.spin.minimum(), s.spin.maximum()) == (s.lo, s.hi) == (0.0, 100000.0)
    assert s.from_slider(0) == 0.0 and s.from_slider(1000) == pytest.approx(100000.0)
    s.spin.setValue(0.0)
    assert window.state.shininess == 0.0 and s.slider.value() == 0
    assert "0^0 = 1" in window.statusBar().currentMessage()


# --------------------------------------------------------------------------- 8: status bar, open, recent
def test_status_messages_are_never_cut_off(window, qtbot):
    text = ("opened /a/rather/long/folder/name/of/meshes/for/the/course/teapot_at_a_high_resolution.obj "
            "(1234 ms to show); 3 normal(s) were not unit length (normalised)")
    window.statusBar().showMessage(text)
    label = window.statusBar().message_label
    assert window.statusBar().currentMessage() == text and label.toolTip() == text
    metrics = QtGui.QFontMetrics(label.font())
    assert metrics.horizontalAdvance(label.text()) <= label.width()
    assert label.text() == text or "…" in label.text()


def test_the_open_dialog_offers_every_supported_format_first(window):
    first = OPEN_FILTERS.split(";;")[0]
    for ext in ("*.obj", "*.ply", "*.stl", "*.vtp", "*.vtk", "*.txt"):
        assert ext in first
    dlg = window.open_dialog()
    assert dlg.selectedNameFilter() == first
    dlg.reject()


def test_recent_files_of_one_name_in_two_folders_differ():
    a, b = recent_label(0, "/home/u/a/teapot.obj"), recent_label(1, "/home/u/b/teapot.obj")
    assert a != b and "/home/u/a" in a and "/home/u/b" in b


# --------------------------------------------------------------------------- expected features
def test_undo_and_redo_a_slider_drag_as_one_step(window):
    slider = window.panel.sliders["ks"].slider
    ks0 = window.state.ks
    slider.sliderPressed.emit()
    for v in (600, 700, 800, 900):
        slider.setValue(v)
    slider.sliderReleased.emit()
    assert window.state.ks == 0.9
    window.panel.sliders["ka"].spin.setValue(0.4)           # a second step
    window.act_undo.trigger()
    assert window.state.ka == pytest.approx(0.1) and window.state.ks == 0.9
    window.act_undo.trigger()
    assert window.state.ks == ks0
    assert not window.act_undo.isEnabled()
    window.act_redo.trigger()
    assert window.state.ks == 0.9 and window.panel.sliders["ks"].spin.value() == 0.9
    window.act_redo.trigger()
    assert window.state.ka == 0.4


def test_reset_to_the_lectures_defaults_is_undoable(window):
    window.state.update(ka=0.5, lights=[{}, {"position": (0, 3, 0)}], interpolation="flat")
    window.act_defaults.trigger()
    assert window.state.ka == 0.1 and len(window.state.lights) == 1 and window.state.interpolation == "phong"
    window.act_undo.trigger()
    assert window.state.ka == 0.5 and len(window.state.lights) == 2


def test_the_help_menu(window):
    box = window.show_about()
    text = box.text()
    for part in ("Shading Lab 0.", "Python 3.", "VTK 9.", "Qt 6.", "OpenGL: "):
        assert part in text
    assert "unknown" not in text.split("OpenGL: ")[1]
    box.close()
    dlg = window.show_shortcuts()
    keys = [dlg.table.item(i, 1).text() for i in range(dlg.table.rowCount())]
    assert "Ctrl+Z" in keys and "Ctrl+O" in keys and "F" in keys
    dlg.close()
    docs = window.show_docs()
    docs.pages.setCurrentRow(4)
    assert "several lights" in docs.browser.toPlainText().lower()
    docs.close()


def test_fit_view_key_in_orbit_and_a_hint_in_course(window, qtbot):
    window.act_home.trigger()
    assert "course camera is fixed" in window.statusBar().currentMessage()
    window.state.camera = "orbit"
    _drag(qtbot, window.view)
    assert not window.view.at_home
    window.act_home.trigger()
    assert window.view.at_home


def test_a_dropped_bad_file_gets_the_same_error_as_open(window, qtbot, tmp_path):
    bad = tmp_path / "bad.obj"
    bad.write_text("3 1\n0 0 0\n1 0 0\n0 1 zero\n0 1 2\n")
    model = window.view.mesh
    mime = QtCore.QMimeData()
    mime.setUrls([QtCore.QUrl.fromLocalFile(str(bad))])
    drop = QtGui.QDropEvent(QtCore.QPointF(50, 50), QtCore.Qt.DropAction.CopyAction, mime, LEFT,
                            QtCore.Qt.KeyboardModifier.NoModifier)
    window.dropEvent(drop)
    qtbot.waitUntil(lambda: window.last_message is not None)
    dropped = window.last_message.text(), window.last_message.informativeText()
    window.last_message.close()
    window.last_message = None
    window.open_path(bad)
    assert (window.last_message.text(), window.last_message.informativeText()) == dropped
    assert "bad.obj:4:5" in dropped[1]
    assert window.view.mesh is model


def test_every_control_in_the_docks_has_a_tooltip(window):
    missing = []
    for dock in window.docks:
        for w in dock.findChildren(QtWidgets.QWidget):
            if not isinstance(w, (QtWidgets.QAbstractButton, QtWidgets.QComboBox, QtWidgets.QAbstractSpinBox,
                                  QtWidgets.QSlider, QtWidgets.QListWidget, ColorButton)):
                continue
            if isinstance(w.parent(), (QtWidgets.QAbstractSpinBox, QtWidgets.QScrollBar)) or \
                    w.objectName().startswith("qt_"):
                continue                                   # Qt's own: a spin box's arrows, a dock's title buttons
            if not w.toolTip().strip():
                missing.append(f"{dock.objectName()}: {type(w).__name__} {w.objectName()}")
    assert missing == []


def test_q_has_a_tooltip_with_units_and_range(window):
    tip = window.panel.lights.position[0].toolTip()
    assert "scene units" in tip and "[-1, 1]" in tip


def test_start_freezes_what_start_up_made_and_collects_again(qtbot, tmp_path):
    # a full collection of start-up's objects stalled the event loop in the middle of a load
    gc.unfreeze()                                  # what an earlier window's warm-up froze
    gc.disable()                                   # as `shading-lab` does before the imports
    try:
        _app, win = start(str(TEAPOT), AppSettings(tmp_path / "s.ini"), restore_state=False)
        qtbot.addWidget(win)
        assert gc.isenabled() and gc.get_freeze_count() > 0
    finally:
        gc.unfreeze()
        gc.enable()
    win.close()
