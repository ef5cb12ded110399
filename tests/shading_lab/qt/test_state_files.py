"""File > Save shading state and Open shading state: the JSON `shading-lab render --state` reads,
the title naming the file, and a round trip through the menu."""
from __future__ import annotations

import json
import os
import subprocess
import sys

from PySide6 import QtWidgets

from meshio_course.resources import TEAPOT
from shading_lab.core.state import ShadingState


def _answer(window, path):
    dlg = window.panel.file_dialog
    assert isinstance(dlg, QtWidgets.QFileDialog) and dlg.isVisible()
    dlg.selectFile(str(path))
    dlg.accept()


def test_save_and_open_the_shading_state_through_the_file_menu(window, qtbot, tmp_path):
    window.state.update(ks=0.9, shininess=12.0, interpolation="gouraud", camera="orbit",
                        lights=[{"position": (1.0, 2.0, 3.0)}, {"position": (-1.0, 0.5, 2.0), "on": False}])
    saved = window.state.to_dict()
    path = tmp_path / "lecture 3.json"
    menu = [a.text() for a in window.menuBar().actions()[0].menu().actions()]
    assert "Save shading st&ate..." in menu and "Open shading &state..." in menu
    window.act_save_state.trigger()
    _answer(window, path)
    qtbot.waitUntil(path.exists)
    assert json.loads(path.read_text()) == json.loads(ShadingState(**saved).to_json())
    assert "lecture 3.json" in window.windowTitle() and not window.isWindowModified()
    assert f"state saved to {path}" in window.statusBar().currentMessage()
    # a change marks the title; opening the file brings the saved state back, as one undo step
    window.state.update(ks=0.2, interpolation="flat", lights=[{}])
    assert window.isWindowModified()
    window.act_open_state.trigger()
    _answer(window, path)
    qtbot.waitUntil(lambda: window.state.ks == 0.9)
    assert window.state.to_dict() == saved
    assert "lecture 3.json" in window.windowTitle() and not window.isWindowModified()
    assert f"state loaded from {path}" in window.statusBar().currentMessage()
    assert window.panel.sliders["ks"].spin.value() == 0.9 and window.panel.interpolation.currentData() == "gouraud"
    window.act_undo.trigger()
    assert window.state.ks == 0.2 and len(window.state.lights) == 1


def test_render_state_draws_the_saved_file(window, qtbot, tmp_path):
    window.state.update(ka=0.3, specular="blinn", lights=[{"position": (0.0, 3.0, 2.0), "ld": (1.0, 0.5, 0.5)}])
    path = tmp_path / "s.json"
    assert window.panel.save_state_file(str(path))
    out = tmp_path / "s.png"
    env = dict(os.environ)
    run = subprocess.run([sys.executable, "-m", "shading_lab", "render", str(TEAPOT), "--state", str(path),
                          "-o", str(out), "--size", "64x48"], capture_output=True, text=True, timeout=120, env=env)
    assert run.returncode == 0, run.stderr
    assert out.exists() and out.stat().st_size > 0
    assert ShadingState.load(path) == window.state


def test_a_bad_state_file_is_refused_and_the_state_stays(window, qtbot, tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{"ks": 7}')
    before = window.state.to_dict()
    window.act_open_state.trigger()
    _answer(window, bad)
    qtbot.waitUntil(lambda: window.last_message is not None)
    assert "bad.json" in window.last_message.text()
    assert window.state.to_dict() == before and "bad.json" not in window.windowTitle()
