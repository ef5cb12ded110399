"""The window as a user meets it: the teapot at start, File menu, drops, bad files, status bar."""
from __future__ import annotations

import os
import subprocess
import sys

import numpy as np
import pytest
from PySide6 import QtCore, QtGui, QtWidgets

from .conftest import compare_with_oracle


def header_counts(path) -> tuple[int, int]:
    """n, m from the course file's first line (read here, independently of the reader)."""
    with open(path) as f:
        n, m = f.readline().split()[:2]
    return int(n), int(m)


def test_opens_the_teapot_in_the_course_camera(window, teapot_path):
    n, m = header_counts(teapot_path)
    assert window.view.mesh.n_points == n and window.view.mesh.n_faces == m
    assert window.state.camera == "course"
    assert "teapot.course" in window.windowTitle()
    assert window.statusBar().counts.text() == f"{n:,} vertices, {m:,} faces"
    # the HW#21 centre and box lengths, from the file's own points
    pts = np.loadtxt(teapot_path, skiprows=1, max_rows=n)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    c, L = (lo + hi) / 2, hi - lo
    assert f"centre ({c[0]:.6g}, {c[1]:.6g}, {c[2]:.6g})" in window.statusBar().counts.toolTip()
    assert f"box {L[0]:.6g} x {L[1]:.6g} x {L[2]:.6g}" in window.statusBar().counts.toolTip()
    assert window.statusBar().normals.text() == "normals: file"
    # the picture on screen is the lecture's formula (NumPy oracle), interior pixels
    mean, p99, frame = compare_with_oracle(window.view)
    assert mean <= 1.0 and p99 <= 3.0, (mean, p99)
    # course camera: the teapot's box touches the window's sides within the 5 % margin
    bg = np.asarray(window.state.background) * 255
    covered = np.abs(frame.astype(float) - bg).sum(axis=2) > 6
    cols = np.flatnonzero(covered.any(axis=0))
    w = frame.shape[1]
    assert cols[0] <= 0.05 * w and cols[-1] >= 0.95 * w - 1, (cols[0], cols[-1], w)
    assert window.statusBar().frame.text().endswith(" ms")


def test_file_open_dialog_opens_the_chosen_file(window, qtbot, sphere_path, sphere_mesh):
    window.act_open.trigger()
    dlg = window.file_dialog
    assert isinstance(dlg, QtWidgets.QFileDialog) and dlg.isVisible()
    assert "Wavefront OBJ (*.obj)" in dlg.nameFilters() and "All files (*)" in dlg.nameFilters()
    dlg.selectFile(str(sphere_path))
    dlg.accept()
    qtbot.waitUntil(lambda: window.current_path == str(sphere_path))
    assert window.view.mesh.n_points == sphere_mesh.n_points
    assert window.statusBar().counts.text() == f"{sphere_mesh.n_points:,} vertices, {sphere_mesh.n_faces:,} faces"
    # recent files: newest first, in the menu
    recent = [a.data() for a in window.recent_menu.actions()]
    assert recent[0] == str(sphere_path) and recent[1].endswith("teapot.course")
    # Reload (F5) reads the file again: a changed file shows its new content
    assert window.act_reload.shortcut().toString() == "F5"
    import meshio_course
    half = meshio_course.CourseMesh(sphere_mesh.points * 0.5, sphere_mesh.faces[:10], sphere_mesh.normals)
    meshio_course.write(sphere_path, half)
    window.act_reload.trigger()
    assert window.view.mesh.n_faces == 10
    # Open Recent re-opens the teapot
    window.recent_menu.actions()[1].trigger()
    assert window.current_path.endswith("teapot.course")


def test_shortcuts(window):
    K = QtGui.QKeySequence
    assert window.act_open.shortcut() == K(K.StandardKey.Open)
    assert window.act_export.shortcut().toString() == "Ctrl+Shift+S"
    assert window.act_quit.shortcut().toString() == "Ctrl+Q"


def _drop(widget, path):
    mime = QtCore.QMimeData()
    mime.setUrls([QtCore.QUrl.fromLocalFile(str(path))])
    pos = QtCore.QPointF(widget.width() / 2, widget.height() / 2)
    enter = QtGui.QDragEnterEvent(pos.toPoint(), QtCore.Qt.DropAction.CopyAction, mime,
                                  QtCore.Qt.MouseButton.LeftButton, QtCore.Qt.KeyboardModifier.NoModifier)
    QtWidgets.QApplication.sendEvent(widget, enter)
    drop = QtGui.QDropEvent(pos, QtCore.Qt.DropAction.CopyAction, mime,
                            QtCore.Qt.MouseButton.LeftButton, QtCore.Qt.KeyboardModifier.NoModifier)
    QtWidgets.QApplication.sendEvent(widget, drop)
    return enter, drop


def test_dropped_file_opens(window, qtbot, sphere_path, sphere_mesh):
    assert not window.view.plotter.acceptDrops()     # the VTK widget leaves drops to the window
    enter, drop = _drop(window, sphere_path)
    assert enter.isAccepted() and drop.isAccepted()
    qtbot.waitUntil(lambda: window.current_path == str(sphere_path))
    assert window.view.mesh.n_points == sphere_mesh.n_points


def test_drop_of_a_folder_is_refused(window, tmp_path):
    enter, _ = _drop(window, tmp_path)
    assert not enter.isAccepted()
    assert window.current_path.endswith("teapot.course")


BAD_FILES = {
    "empty.txt": (b"", None),
    "binary.txt": (bytes(range(256)) * 8, None),
    "letters.txt": (b"three four\n1 2 3\n", "letters.txt:1:"),
    "short.txt": (b"4 2\n0 0 0\n1 0 0\n0 1 0\n", None),
    "badindex.txt": (b"3 1\n0 0 0\n1 0 0\n0 1 0\n0 1 7\n", None),
    "nan.txt": (b"3 1\n0 0 0\n1 0 nan\n0 1 0\n0 1 2\n", None),
    "trunc.ply": (b"ply\nformat ascii 1.0\nelement vertex 3\n", None),
}


@pytest.mark.parametrize("name", sorted(BAD_FILES))
def test_bad_file_shows_one_line_and_keeps_the_model(window, tmp_path, name):
    data, where = BAD_FILES[name]
    path = tmp_path / name
    path.write_bytes(data)
    before = window.view.mesh
    frame_before = window.view.image()
    assert window.open_path(path) is False
    box = window.last_message
    assert box is not None and box.isVisible()
    text, line = box.text(), box.informativeText()
    assert text == f"Could not open {name}", text
    assert "\n" not in line and name in line and "Traceback" not in line, line
    if where:
        assert where in line, line
    # the previous model stays, on screen, and the window still works
    assert window.view.mesh is before
    assert window.current_path.endswith("teapot.course")
    assert np.array_equal(window.view.image(), frame_before)
    box.close()
    window.panel.sliders["ka"].slider.setValue(500)
    assert window.state.ka == pytest.approx(0.5)


def test_missing_file_and_folder(window, tmp_path):
    assert window.open_path(tmp_path / "nope.obj") is False
    assert "no such file" in window.last_message.informativeText()
    assert window.open_path(tmp_path) is False
    assert "folder" in window.last_message.informativeText()
    assert window.view.mesh is not None


def test_status_bar_follows_normals_source(window):
    window.panel.normals_source.setCurrentIndex(window.panel.normals_source.findData("area"))
    assert window.state.normals_source == "area"
    assert window.statusBar().normals.text() == "normals: area"


@pytest.mark.no_display
def test_no_display_prints_one_line_render_and_report(tmp_path, teapot_path):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM")}
    env["VTK_DEFAULT_OPENGL_WINDOW"] = "vtkEGLRenderWindow"
    r = subprocess.run([sys.executable, "-m", "shading_lab", str(teapot_path)], cwd=tmp_path, env=env,
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    notes = r.stderr.splitlines()            # the notices on stderr, the report alone on stdout
    assert "no display" in notes[0] and "headless render" in notes[0]
    out = tmp_path / "teapot.png"
    assert notes[1] == f"shading-lab: wrote {out}" and out.stat().st_size > 1000
    lines = r.stdout.splitlines()
    n, _ = header_counts(teapot_path)
    pts = np.loadtxt(teapot_path, skiprows=1, max_rows=n)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    c, L = (lo + hi) / 2, hi - lo
    assert lines == ["Center: ({:.6g}, {:.6g}, {:.6g})".format(*c)] + [
        f"Box length in {a}-direction: {v:.6g}" for a, v in zip("xyz", L)]
    assert "Traceback" not in r.stderr
