"""The end-to-end scenario, run by tests/shading_lab/qt/e2e/test_window_e2e.py in a process of its own on a
display with a window manager: the real window, driven by real X input (xdotool), checked
from inside.  Prints one JSON line: each step's name and "ok" or what went wrong.

    python -m tests.shading_lab.qt.e2e.driver SPHERE BAD OUT_PNG SETTINGS
"""
from __future__ import annotations

import json
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
from PIL import Image
from PySide6 import QtCore, QtWidgets

import meshio_course
from meshio_course.resources import TEAPOT
from shading_lab.qt.settings import AppSettings
from shading_lab.qt.window import MainWindow
from shading_lab.render.headless import render_image

APP = QtWidgets.QApplication([sys.argv[0]])


def pump(seconds: float = 0.05) -> None:
    end = time.perf_counter() + seconds
    while time.perf_counter() < end:
        APP.processEvents()
        time.sleep(0.005)


def wait_for(condition, what: str, timeout: float = 20.0) -> None:
    end = time.perf_counter() + timeout
    while time.perf_counter() < end:
        APP.processEvents()
        if condition():
            return
        time.sleep(0.01)
    raise AssertionError(f"timed out waiting for {what}")


def xdo(*args) -> None:
    subprocess.run(["xdotool", *map(str, args)], check=True, timeout=30)
    pump(0.05)


def centre(widget) -> tuple[int, int]:
    p = widget.mapToGlobal(QtCore.QPoint(widget.width() // 2, widget.height() // 2))
    return p.x(), p.y()


def drag(x, y, dx, dy, steps: int = 8) -> None:
    xdo("mousemove", x, y)
    xdo("mousedown", 1)
    for k in range(1, steps + 1):
        xdo("mousemove", x + dx * k // steps, y + dy * k // steps)
    xdo("mouseup", 1)


def menu_item(key: str) -> None:
    """File menu, then the item by its key (Return: the first one, Open...)."""
    xdo("key", "--clearmodifiers", "alt+f")
    wait_for(lambda: QtWidgets.QApplication.activePopupWidget() is not None, "the File menu")
    xdo("key", key)


def scroll_to(widget) -> None:
    """Scroll the dock so that `widget` is on screen, as a user would."""
    parent = widget.parentWidget()
    while parent is not None and not isinstance(parent, QtWidgets.QScrollArea):
        parent = parent.parentWidget()
    if parent is not None:
        parent.ensureWidgetVisible(widget)
        pump(0.1)


def choose(combo, value) -> None:
    """Pick `value` in a combo box with the mouse and the keys."""
    scroll_to(combo)
    xdo("mousemove", *centre(combo))
    xdo("click", 1)
    wait_for(lambda: combo.view().isVisible(), "the combo's list")
    steps = combo.findData(value) - combo.currentIndex()
    for _ in range(abs(steps)):
        xdo("key", "Down" if steps > 0 else "Up")
    xdo("key", "Return")
    wait_for(lambda: combo.currentData() == value, f"the combo to show {value}")


def main(sphere: str, bad: str, out_png: str, settings: str) -> dict:
    results: dict[str, str] = {}
    win = MainWindow(TEAPOT, settings=AppSettings(settings), restore_state=False)
    win.resize(1200, 800)
    win.show()
    wait_for(lambda: win.isActiveWindow() and win.view.mesh is not None, "the window to be shown and active")
    pump(0.5)

    def step(name, body):
        try:
            body()
            results[name] = "ok"
        except Exception as e:  # noqa: BLE001 -- the report says which step failed and why
            results[name] = f"{type(e).__name__}: {e}"

    def open_file():
        menu_item("Return")
        wait_for(lambda: win.file_dialog is not None and win.file_dialog.isVisible(), "the Open dialog")
        xdo("type", "--delay", "5", sphere)
        xdo("key", "Return")
        expected = meshio_course.read(sphere).n_faces
        wait_for(lambda: win.view.mesh is not None and win.view.mesh.n_faces == expected, "the sphere on screen")
    step("open a file through the menu and the dialog", open_file)

    def drag_ks():
        s = win.panel.sliders["ks"]
        scroll_to(s.slider)
        ks0 = win.state.ks
        opt = QtWidgets.QStyleOptionSlider()
        s.slider.initStyleOption(opt)
        handle = s.slider.style().subControlRect(QtWidgets.QStyle.ComplexControl.CC_Slider, opt,
                                                 QtWidgets.QStyle.SubControl.SC_SliderHandle, s.slider)
        p = s.slider.mapToGlobal(handle.center())
        drag(p.x(), p.y(), 70, 0)
        wait_for(lambda: win.state.ks > ks0 + 0.05, "ks to grow")
        if not win.panel.sliders["ks"].spin.value() == win.state.ks:
            raise AssertionError("the spin box does not show the slider's value")
        win.history.undo()
        if win.state.ks != ks0:
            raise AssertionError(f"one undo did not undo the whole drag: ks {win.state.ks} != {ks0}")
        win.history.redo()
    step("drag the ks slider (one undo step)", drag_ks)

    course = {}

    def orbit():
        course["image"] = win.view.image()
        choose(win.panel.camera, "orbit")
        eye0 = win.view.orbit_eye
        drag(*centre(win.view.plotter), 150, 60, steps=12)
        wait_for(lambda: not np.allclose(win.view.orbit_eye, eye0), "the orbit camera to turn")
        choose(win.panel.camera, "course")
        pump(0.2)
        if not np.array_equal(win.view.image(), course["image"]):
            raise AssertionError("back in the course camera the picture differs from before orbiting")
    step("orbit, and back to the same course picture", orbit)

    def export():
        menu_item("e")
        wait_for(lambda: win.export_dialog is not None and win.export_dialog.isVisible(), "the export dialog")
        dlg = win.export_dialog
        wait_for(lambda: dlg.path.hasFocus() or (dlg.path.setFocus() or True), "the path field")
        xdo("key", "ctrl+a")
        xdo("type", "--delay", "5", out_png)
        size = (dlg.width_spin.value(), dlg.height_spin.value())
        xdo("key", "Return")
        wait_for(lambda: Path(out_png).exists(), "the exported file")
        got = np.asarray(Image.open(out_png))
        want = render_image(win.view.mesh, win.state, size)
        if got.shape != want.shape or not np.array_equal(got, want):
            raise AssertionError("the exported picture is not the headless render of the state")
    step("export a screenshot through the menu", export)

    def open_bad():
        model = win.view.mesh
        menu_item("Return")
        wait_for(lambda: win.file_dialog is not None and win.file_dialog.isVisible(), "the Open dialog")
        xdo("type", "--delay", "5", bad)
        xdo("key", "Return")
        wait_for(lambda: win.last_message is not None and win.last_message.isVisible(), "the error box")
        text = win.last_message.text()
        if "bad.obj" not in text or "\n" in text:
            raise AssertionError(f"the error is not one line naming the file: {text!r}")
        xdo("key", "Return")
        wait_for(lambda: not win.last_message.isVisible(), "the error box to close")
        if win.view.mesh is not model:
            raise AssertionError("the previous model did not stay")
    step("open a bad file: one line, and the previous model stays", open_bad)

    def quit_by_key():
        xdo("key", "--clearmodifiers", "ctrl+q")
        wait_for(lambda: not win.isVisible(), "the window to close")
    step("quit with Ctrl+Q", quit_by_key)
    return results


if __name__ == "__main__":
    print("RESULT " + json.dumps(main(*sys.argv[1:5])), flush=True)
