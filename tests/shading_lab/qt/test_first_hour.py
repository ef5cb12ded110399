"""What a student meets in the window's first hour, driven with real keys and mouse (pytest-qt):
Undo and Redo wherever the focus is, a refused value that stays refused, the wheel over the docks,
the progress dialog that keeps its size, the Keyboard and mouse page."""
from __future__ import annotations

import shutil
import subprocess

import numpy as np
import pytest
from PySide6 import QtCore, QtWidgets

from meshio_course.resources import TEAPOT
from shading_lab.qt.help import ShortcutsDialog
from shading_lab.qt.loading import MeshLoader

LEFT = QtCore.Qt.MouseButton.LeftButton
Key = QtCore.Qt.Key
CTRL = QtCore.Qt.KeyboardModifier.ControlModifier
SHIFT = QtCore.Qt.KeyboardModifier.ShiftModifier


def _type_into(qtbot, spin, text):
    """Click the number box, select what is there and type `text` key by key, then Enter."""
    qtbot.mouseClick(spin.lineEdit(), LEFT)
    qtbot.waitUntil(spin.hasFocus)
    spin.lineEdit().selectAll()
    qtbot.keyClicks(spin.lineEdit(), text)
    qtbot.keyClick(spin.lineEdit(), Key.Key_Return)


def _focused(window, qtbot):
    window.activateWindow()
    qtbot.waitUntil(lambda: QtWidgets.QApplication.activeWindow() is window)
    w = QtWidgets.QApplication.focusWidget()
    assert w is not None
    return w


def test_ctrl_z_and_redo_work_right_after_enter_in_a_number_box(window, qtbot):
    spin = window.panel.sliders["ks"].spin
    ks0 = window.state.ks
    window.activateWindow()
    _type_into(qtbot, spin, "0.9")
    assert window.state.ks == pytest.approx(0.9)
    focus = _focused(window, qtbot)
    assert focus in (spin, spin.lineEdit())                 # the number box keeps the focus
    qtbot.keyClick(focus, Key.Key_Z, CTRL)
    assert window.state.ks == pytest.approx(ks0)
    assert spin.value() == pytest.approx(ks0)
    qtbot.keyClick(focus, Key.Key_Z, CTRL | SHIFT)
    assert window.state.ks == pytest.approx(0.9)
    qtbot.keyClick(focus, Key.Key_Z, CTRL)
    qtbot.keyClick(focus, Key.Key_Y, CTRL)
    assert window.state.ks == pytest.approx(0.9)


def test_ctrl_z_while_typing_undoes_the_typing_not_the_state(window, qtbot):
    spin = window.panel.sliders["kd"].spin
    window.state.ka = 0.3                                    # a step the window could undo
    window.activateWindow()
    qtbot.mouseClick(spin.lineEdit(), LEFT)
    qtbot.waitUntil(spin.hasFocus)
    spin.lineEdit().selectAll()
    qtbot.keyClicks(spin.lineEdit(), "0.2")                  # not committed yet
    qtbot.keyClick(spin.lineEdit(), Key.Key_Z, CTRL)
    assert window.state.ka == pytest.approx(0.3)


def test_undo_works_with_the_focus_on_a_combo_and_in_the_view(window, qtbot):
    window.state.ks = 0.8
    for w in (window.panel.interpolation, window.view.plotter):
        window.state.ks = 0.8
        window.activateWindow()
        w.setFocus()
        qtbot.waitUntil(w.hasFocus)
        qtbot.keyClick(w, Key.Key_Z, CTRL)
        assert window.state.ks == pytest.approx(0.5)


def test_a_value_refused_while_typing_is_refused_when_enter_comes(window, qtbot):
    spin = window.panel.sliders["ks"].spin
    window.state.ks = 0.9
    window.activateWindow()
    _type_into(qtbot, spin, "1e9")
    message = window.statusBar().currentMessage()
    assert "kept 0.9" in message, message
    assert window.state.ks == pytest.approx(0.9)             # what the status bar says is what holds
    assert spin.value() == pytest.approx(0.9) and window.panel.sliders["ks"].slider.value() == 900
    qtbot.wait(10)
    assert spin.lineEdit().text() == "0.900"                 # the field shows the kept value


def _wheel_at(qtbot, global_pos, notches=1):
    """Turn the wheel `notches` up (down when negative) with the pointer at `global_pos`, through the
    X server (xdotool), as a mouse does: Qt passes an ignored wheel event on to the parents only when
    it came from the window system.  Returns the widget that was under the pointer."""
    if shutil.which("xdotool") is None:
        pytest.skip("needs xdotool (make sysdeps installs it)")
    target = QtWidgets.QApplication.widgetAt(global_pos)
    button = "4" if notches > 0 else "5"
    subprocess.run(["xdotool", "mousemove", str(global_pos.x()), str(global_pos.y()),
                    "click", "--repeat", str(abs(notches)), button], check=True, timeout=10)
    qtbot.wait(60)
    return target


def _click_combo(qtbot, combo, key):
    """Click a combo (its list opens), then close the list with `key`."""
    qtbot.mouseClick(combo, LEFT)
    qtbot.waitUntil(lambda: QtWidgets.QApplication.activePopupWidget() is not None)
    qtbot.keyClick(QtWidgets.QApplication.focusWidget(), key)
    qtbot.waitUntil(lambda: QtWidgets.QApplication.activePopupWidget() is None)
    qtbot.waitUntil(combo.hasFocus)


def _scroll_to_top(area, w):
    """Scroll `area` so that `w` is near the top of its viewport."""
    area.verticalScrollBar().setValue(w.mapTo(area.widget(), QtCore.QPoint(0, 0)).y() - 5)


def test_the_wheel_goes_on_scrolling_the_dock_over_a_combo_it_brings_under_the_pointer(window, qtbot):
    combo = window.panel.representation
    window.state.representation = "wireframe"               # the last item: the wheel up would change it
    for section in window.panel.sections.values():           # the dock long enough to scroll
        section.set_open(True)
    qtbot.wait(50)
    area = window.panel.widget()
    window.activateWindow()
    _scroll_to_top(area, combo)
    qtbot.wait(20)
    _click_combo(qtbot, combo, Key.Key_Return)               # still a wireframe
    bar = area.verticalScrollBar()
    below = combo.mapToGlobal(QtCore.QPoint(combo.width() // 2, combo.height() // 2 + 120))
    assert area.viewport().rect().contains(area.viewport().mapFromGlobal(below))
    start = bar.value()
    targets = []
    for _ in range(8):
        targets.append(_wheel_at(qtbot, below, 1))                  # up: the combo comes down toward the pointer
        if bar.value() == bar.minimum():
            break
    assert combo in targets, "the combo never came under the pointer: the test proves nothing"
    assert window.state.representation == "wireframe"
    assert bar.value() < start


def test_the_wheel_changes_a_combo_that_was_clicked_under_the_pointer(window, qtbot):
    combo = window.panel.representation
    window.panel.sections["surface"].set_open(True)
    qtbot.wait(50)
    window.activateWindow()
    window.panel.widget().ensureWidgetVisible(combo)
    qtbot.wait(20)
    _click_combo(qtbot, combo, Key.Key_Escape)
    assert combo.hasFocus()
    _wheel_at(qtbot, combo.mapToGlobal(combo.rect().center()), -1)
    assert window.state.representation == "wireframe"


def test_the_progress_dialog_keeps_its_size_while_shown(qtbot, tmp_path):
    long_name = tmp_path / ("a_rather_long_name_for_a_teapot_" + "x" * 20 + ".obj")
    long_name.write_bytes(TEAPOT.read_bytes() if hasattr(TEAPOT, "read_bytes") else open(TEAPOT, "rb").read())
    parent = QtWidgets.QWidget()
    qtbot.addWidget(parent)
    parent.show()
    loader = MeshLoader(parent, threshold_bytes=0, prepare=lambda mesh, stop: None)
    sizes, labels = [], []
    original = loader._on_progress

    def watch(steps, label):
        original(steps, label)
        if loader.dialog is not None:
            sizes.append(loader.dialog.size())
            labels.append(loader.dialog.labelText())
    loader._on_progress = watch
    worker_progress = loader.dialog
    assert worker_progress is None
    done = []
    loader.loaded.connect(lambda *a: done.append(a))
    assert loader.start(long_name)
    first = loader.dialog.size()
    qtbot.waitUntil(lambda: bool(done), timeout=20000)
    assert any(t.startswith("Preparing") for t in labels), labels
    assert all(s == first for s in sizes), (first, sizes)


def test_the_keyboard_and_mouse_page_lists_ctrl_y_and_cuts_nothing(window, qtbot):
    dlg = window.show_shortcuts()
    qtbot.waitExposed(dlg)
    t = dlg.table
    rows = {t.item(i, 0).text(): t.item(i, 1).text() for i in range(t.rowCount())}
    assert "Ctrl+Y" in rows["Redo"] and "Ctrl+Shift+Z" in rows["Redo"]
    assert rows["probe the point: p, n, l, v, r and the terms in the readout"] == "left click"
    metrics = t.fontMetrics()
    for i in range(t.rowCount()):
        for c in (0, 1):
            need = metrics.horizontalAdvance(t.item(i, c).text()) + 8
            assert need <= t.columnWidth(c), (t.item(i, c).text(), need, t.columnWidth(c))
    right = t.horizontalHeader().sectionViewportPosition(1) + t.columnWidth(1)
    assert right <= t.viewport().width(), (right, t.viewport().width())
    assert isinstance(dlg, ShortcutsDialog)
    dlg.close()


# --------------------------------------------------------------------------- the default window's docks
def _controls(dock):
    """The dock's visible controls (not Qt's own parts of them)."""
    kinds = (QtWidgets.QAbstractButton, QtWidgets.QComboBox, QtWidgets.QAbstractSpinBox, QtWidgets.QSlider,
             QtWidgets.QListWidget, QtWidgets.QLabel)
    out = []
    for w in dock.widget().widget().findChildren(QtWidgets.QWidget):
        if isinstance(w, kinds) and w.isVisible() and not isinstance(
                w.parent(), (QtWidgets.QAbstractSpinBox, QtWidgets.QComboBox)):
            out.append(w)
    return out


def _clipped(area, w) -> str | None:
    """Why `w` is cut off in the scroll area `area` (sideways, or smaller than it needs), or None."""
    vp = area.viewport()
    left = w.mapTo(vp, QtCore.QPoint(0, 0)).x()
    name = f"{type(w).__name__} {w.objectName() or getattr(w, 'text', lambda: '')()}"
    if left < 0 or left + w.width() > vp.width():
        return f"{name}: x {left}..{left + w.width()} outside 0..{vp.width()}"
    need = w.minimumSizeHint()
    if w.width() < need.width() or w.height() < need.height():
        return f"{name}: {w.width()}x{w.height()} smaller than {need.width()}x{need.height()}"
    if isinstance(w, QtWidgets.QComboBox):
        opt = QtWidgets.QStyleOptionComboBox()
        w.initStyleOption(opt)
        field = w.style().subControlRect(QtWidgets.QStyle.ComplexControl.CC_ComboBox, opt,
                                         QtWidgets.QStyle.SubControl.SC_ComboBoxEditField, w)
        if w.fontMetrics().horizontalAdvance(w.currentText()) > field.width():
            return f"{name}: its text {w.currentText()!r} is cut"
    return None


@pytest.mark.parametrize("size", [(1200, 760), (1024, 640), (800, 600)])
def test_the_default_window_shows_the_most_used_controls_and_clips_nothing(qtbot, tmp_path, size):
    from shading_lab.qt.settings import AppSettings
    from shading_lab.qt.window import MainWindow
    win = MainWindow(TEAPOT, settings=AppSettings(tmp_path / "first.ini"), restore_state=False)
    qtbot.addWidget(win)
    if size != (1200, 760):
        win.resize(*size)
    win.show()
    qtbot.waitExposed(win)
    qtbot.wait(50)
    assert (win.width(), win.height()) == size
    p = win.panel
    area = p.widget()
    assert area.horizontalScrollBar().maximum() == 0 and not area.horizontalScrollBar().isVisible()
    assert area.verticalScrollBar().value() == 0
    vp = area.viewport()
    wanted = [*(p.sliders[n] for n in ("ka", "kd", "ks", "shininess")), p.interpolation, p.camera,
              p.reset_button, *p.lights.position]
    for w in wanted:
        top = w.mapTo(vp, QtCore.QPoint(0, 0)).y()
        assert w.isVisible() and 0 <= top and top + w.height() <= vp.height(), (w.objectName(), top, vp.height())
    assert p.lights.position_label.text() == "q, light 0"
    # the rest folds; nothing is cut, folded or not
    assert p.sections and not any(s.is_open() for s in p.sections.values())
    for opened in (False, True):
        for s in p.sections.values():
            s.set_open(opened)
        qtbot.wait(20)
        problems = [why for w in _controls(p) if (why := _clipped(area, w))]
        assert problems == [], problems
        assert area.horizontalScrollBar().maximum() == 0
    # the Picked point dock: its hint whole, its light choice filled before the first click
    r = win.readout
    assert r.hint.height() >= r.hint.heightForWidth(r.hint.width())
    assert r.light.count() == len(win.state.lights) and r.light.currentText() == "light 0"
    problems = [why for w in _controls(r) if (why := _clipped(r.widget(), w))]
    assert problems == [], problems
    win.close()


# --------------------------------------------------------------------------- the bundled teapot's note
def test_the_bundled_teapots_repeated_vertices_read_as_a_note_about_the_data(qtbot, tmp_path):
    from shading_lab.qt.settings import AppSettings
    from shading_lab.qt.window import MainWindow
    win = MainWindow(TEAPOT, settings=AppSettings(tmp_path / "first.ini"), restore_state=False)
    qtbot.addWidget(win)
    text = win.statusBar().currentMessage()
    assert text.startswith(f"opened {TEAPOT}"), text
    assert "note: Newell's teapot has 32 faces at its poles that repeat a vertex; kept" in text
    assert "degenerate" not in text
    # another file with such faces is still warned about
    other = tmp_path / "mine.obj"
    other.write_bytes(open(TEAPOT, "rb").read())
    assert win.open_path(other)
    assert "mine.obj: 32 face(s) repeat a vertex index (degenerate, kept)" in win.statusBar().currentMessage()
    win.close()


# --------------------------------------------------------------------------- where the light is
def _light_pixels(img, color=(255, 255, 255), tol=20):
    return np.all(np.abs(img.astype(int) - np.array(color)) <= tol, axis=2)


def _corners(mask, k=48):
    """How many marked pixels lie in each corner's k x k box: (upper left, upper right, lower left,
    lower right) of the picture as it is on screen."""
    return (int(mask[:k, :k].sum()), int(mask[:k, -k:].sum()), int(mask[-k:, :k].sum()), int(mask[-k:, -k:].sum()))


@pytest.mark.parametrize("camera", ["course", "orbit"])
def test_a_marker_at_the_views_edge_points_to_the_light_outside_it(window, qtbot, camera):
    window.state.camera = camera
    qtbot.wait(30)
    view = window.view
    q = np.asarray(window.state.lights[0].position)
    assert tuple(q) == (2.0, 2.0, 4.0)                       # the lecture's light, up and to the right
    img = view.image()
    ul, ur, ll, lr = _corners(_light_pixels(img))
    assert ur >= 15 and ul == ll == lr == 0, (ul, ur, ll, lr)     # its colour Ld (white), upper right
    # the glyph's overlay off: no marker; a light in the view: its ball, no marker
    window.panel.overlay_boxes["lights"].setChecked(False)
    assert _corners(_light_pixels(view.image()))[1] == 0
    window.panel.overlay_boxes["lights"].setChecked(True)
    window.state.set_light(0, ld=(1.0, 0.2, 0.2))
    ur_red = _corners(_light_pixels(view.image(), (255, 51, 51), 25))[1]
    assert ur_red >= 15                                       # the marker takes the light's colour
    assert view.overlay.markers.placed and view.overlay.markers.placed[0][0] == 0


def test_no_marker_for_a_light_the_view_shows(window, qtbot):
    window.state.set_light(0, position=(0.5, 0.6, 0.8))        # inside the course view's box
    qtbot.wait(30)
    assert window.view.overlay.markers.placed == []
    assert sum(_corners(_light_pixels(window.view.image()))) == 0


def test_the_q_row_at_the_top_edits_the_light_selected_in_the_lights_section(window, qtbot):
    box = window.panel.lights
    assert box.add_light()                                   # selects the new light
    assert box.position_label.text() == "q, light 1"
    box.position[1].setValue(-0.5)
    assert window.state.lights[1].position[1] == -0.5 and window.state.lights[0].position == (2.0, 2.0, 4.0)
    box.list.setCurrentRow(0)
    assert box.position_label.text() == "q, light 0" and box.position[1].value() == 2.0
    assert window.readout.light.count() == 2                  # the readout offers both before a click
