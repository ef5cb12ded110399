"""Settings that persist (and survive corruption); loading in the background with progress and cancel."""
from __future__ import annotations

import threading

import numpy as np
import pytest
from PySide6 import QtWidgets

import meshio_course
from shading_lab.qt.loading import MeshLoader
from shading_lab.qt.settings import MAX_RECENT, AppSettings
from shading_lab.qt.window import MainWindow


def _window(qtbot, path, settings_path, **kw):
    w = MainWindow(path, settings=AppSettings(settings_path), **kw)
    qtbot.addWidget(w)
    w.show()
    qtbot.waitExposed(w)
    return w


def test_settings_persist_across_runs(qtbot, tmp_path, teapot_path, sphere_path):
    ini = tmp_path / "s.ini"
    w = _window(qtbot, teapot_path, ini)
    w.resize(900, 620)
    w.panel.sliders["ka"].spin.setValue(0.37)
    w.open_path(sphere_path)
    w.close()
    w2 = _window(qtbot, None, ini)
    try:
        assert w2.state.ka == pytest.approx(0.37)
        assert w2.panel.sliders["ka"].spin.value() == pytest.approx(0.37)
        assert (w2.width(), w2.height()) == (900, 620)
        files = [a.data() for a in w2.recent_menu.actions()]
        assert files[0] == str(sphere_path) and files[1] == str(teapot_path)
        assert w2.settings.last_folder() == str(sphere_path.parent)
        assert not w2.notices
    finally:
        w2.close()


def test_recent_files_keep_ten_newest_without_duplicates(tmp_path):
    s = AppSettings(tmp_path / "r.ini")
    for i in range(15):
        s.add_recent_file(f"/m/{i}.obj")
    s.add_recent_file("/m/7.obj")
    files = s.recent_files()
    assert len(files) == MAX_RECENT == 10
    assert files[0] == "/m/7.obj" and files.count("/m/7.obj") == 1
    assert files[1:4] == ["/m/14.obj", "/m/13.obj", "/m/12.obj"]


@pytest.mark.parametrize("content", [
    b"\x00\xff\xfe garbage \x00" * 50,
    b"[shading]\nstate=\"{not json\"\n[files]\nrecent=42\n[window]\ngeometry=zz\n",
    b"[shading]\nstate=\"{\\\"ka\\\": 5}\"\n",
])
def test_corrupt_settings_fall_back_with_a_notice(qtbot, tmp_path, teapot_path, content):
    ini = tmp_path / "bad.ini"
    ini.write_bytes(content)
    w = _window(qtbot, teapot_path, ini)
    try:
        assert w.notices, "a notice must say the settings were not usable"
        assert all("\n" not in n for n in w.notices)
        assert w.state.ka == 0.1 and w.state.camera == "course"     # the lecture's defaults
        assert w.view.mesh is not None and w.isVisible()
    finally:
        w.close()
    # closing wrote good settings back: the next run reads them cleanly
    s = AppSettings(ini)
    assert s.state() is not None and not s.notices


def _big_course_file(tmp_path, n=60000):
    rng = np.random.default_rng(1)
    pts = rng.normal(size=(n, 3))
    faces = rng.integers(0, n, size=(2 * n, 3))
    mesh = meshio_course.CourseMesh(pts, faces, pts / np.linalg.norm(pts, axis=1, keepdims=True))
    path = tmp_path / "big.txt"
    meshio_course.write(path, mesh)
    return path, mesh


def test_background_load_with_progress_dialog(window, qtbot, tmp_path):
    path, mesh = _big_course_file(tmp_path)
    window.loader.threshold_bytes = 1000
    with qtbot.waitSignal(window.loader.loaded, timeout=60000):
        assert window.open_path(path)
        dlg = window.loader.dialog
        assert isinstance(dlg, QtWidgets.QProgressDialog)
        assert window.loader.busy
    assert window.loader.dialog is None
    qtbot.waitUntil(lambda: window.current_path == str(path))
    assert window.view.mesh.n_points == mesh.n_points


def test_the_dialog_is_busy_until_the_reader_measures_its_progress(window, qtbot, tmp_path):
    path, _ = _big_course_file(tmp_path)
    loader = window.loader
    loader.threshold_bytes = 1000
    gate = threading.Event()
    loader.prepare = lambda mesh, stop: gate.wait(60) and None      # holds the dialog open
    with qtbot.waitSignal(loader.loaded, timeout=60000):
        assert window.open_path(path)
        dlg = loader.dialog
        assert (dlg.minimum(), dlg.maximum()) == (0, 0)             # busy: it moves before any count
        qtbot.waitUntil(lambda: dlg.value() >= 800, timeout=60000)  # read: the count has come
        assert (dlg.minimum(), dlg.maximum()) == (0, 1000)
        gate.set()


def test_the_window_loads_the_readers_compiled_code_after_its_first_frame(qtbot, teapot_path, tmp_path,
                                                                         monkeypatch):
    calls = []
    monkeypatch.setattr(MeshLoader, "warm_up", staticmethod(lambda: calls.append("warm-up")))
    w = MainWindow(teapot_path, settings=AppSettings(tmp_path / "w.ini"), restore_state=False)
    qtbot.addWidget(w)
    w.show()
    qtbot.waitUntil(lambda: calls == ["warm-up"], timeout=30000)
    w.view.render()                                  # later frames start nothing more
    qtbot.wait(50)
    assert calls == ["warm-up"]
    w.close()


def test_cancel_keeps_the_previous_model(window, qtbot, tmp_path):
    path, _ = _big_course_file(tmp_path)
    window.loader.threshold_bytes = 1000
    before = window.view.mesh
    with qtbot.waitSignal(window.loader.cancelled, timeout=60000):
        window.open_path(path)
        cancel = window.loader.dialog.findChild(QtWidgets.QPushButton)
        cancel.click()
    assert window.view.mesh is before
    assert window.current_path.endswith("teapot.course")
    assert not window.loader.busy


def test_background_load_error_is_a_message(window, qtbot, tmp_path):
    path = tmp_path / "broken.txt"
    path.write_bytes(b"3 1\n0 0 0\n1 0 0\n" + b"9 9 9\n" * 300000)
    window.loader.threshold_bytes = 1000
    before = window.view.mesh
    with qtbot.waitSignal(window.loader.failed, timeout=60000):
        window.open_path(path)
    assert "broken.txt" in window.last_message.text() and "\n" not in window.last_message.text()
    assert window.view.mesh is before
