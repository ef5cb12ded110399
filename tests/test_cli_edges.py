"""How the commands end and what they refuse: a reader that leaves early, paths that are not
files, and the atomic writer's promises (fsync, symbolic links, the umask)."""
from __future__ import annotations

import os
import stat
import subprocess
import sys

import numpy as np
import pytest

import meshio_course as mc
from meshio_course import files
from meshio_course.resources import TEAPOT


def _reader_gone(args, **kw):
    """Run `args` with its stdout a pipe whose reader has already left (as `| head -1` does once
    it has its line); returns (exit code, stderr)."""
    p = subprocess.Popen([sys.executable, *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, **kw)
    p.stdout.close()
    err = p.stderr.read().decode()
    return p.wait(timeout=120), err


def test_course_mesh_info_into_a_closed_pipe_ends_quietly():
    rc, err = _reader_gone(["-m", "meshio_course", "info", str(TEAPOT), "--check"])
    assert rc == 0 and err == ""


def test_course_mesh_info_piped_into_head_prints_one_line():
    r = subprocess.run(f"{sys.executable} -m meshio_course info {TEAPOT} | head -1", shell=True,
                       capture_output=True, text=True, timeout=120)
    assert r.stdout.startswith("Center: (") and r.stdout.count("\n") == 1 and r.stderr == ""


def test_the_headless_fallback_into_a_closed_pipe_ends_quietly(tmp_path):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM")}
    rc, err = _reader_gone(["-m", "shading_lab", str(TEAPOT), "-o", str(tmp_path / "t.png")], env=env)
    assert rc == 0 and "Traceback" not in err and "Broken pipe" not in err
    assert (tmp_path / "t.png").stat().st_size > 1000


@pytest.mark.parametrize("kind", ["fifo", "folder", "missing", "device"])
def test_paths_that_are_not_mesh_files_are_refused_at_once(tmp_path, kind):
    path = {"fifo": tmp_path / "pipe", "folder": tmp_path, "missing": tmp_path / "nope.obj",
            "device": "/dev/zero"}[kind]
    if kind == "fifo":
        os.mkfifo(path)
    r = subprocess.run([sys.executable, "-m", "meshio_course", "info", str(path)], capture_output=True,
                       text=True, timeout=60)
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and str(path) in r.stderr
    assert {"fifo": "not a regular file", "folder": "folder", "missing": "no such file",
            "device": "not a regular file"}[kind] in r.stderr


def _mesh():
    return mc.CourseMesh(np.eye(3), [[0, 1, 2]], np.tile([0.0, 0.0, 1.0], (3, 1)))


def test_atomic_writes_go_through_a_symbolic_link(tmp_path):
    real = tmp_path / "real.obj"
    real.write_text("old")
    link = tmp_path / "link.obj"
    link.symlink_to(real)
    mc.write(link, _mesh())
    assert link.is_symlink() and os.readlink(link) == str(real)
    assert mc.read(real).n_faces == 1
    assert sorted(p.name for p in tmp_path.iterdir()) == ["link.obj", "real.obj"]


def test_atomic_writes_are_flushed_to_disk_before_the_rename(tmp_path, monkeypatch):
    events = []
    real_fsync, real_replace = os.fsync, os.replace
    monkeypatch.setattr(os, "fsync", lambda fd: (events.append("fsync"), real_fsync(fd))[1])
    monkeypatch.setattr(os, "replace", lambda a, b: (events.append("replace"), real_replace(a, b))[1])
    mc.write(tmp_path / "m.obj", _mesh())
    assert events[:2] == ["fsync", "replace"]


def test_atomic_writes_never_change_the_process_umask(tmp_path, monkeypatch):
    def no_umask(mask):
        raise AssertionError("os.umask changed while writing")
    monkeypatch.setattr(os, "umask", no_umask)
    mc.write(tmp_path / "m.obj", _mesh())
    mode = stat.S_IMODE((tmp_path / "m.obj").stat().st_mode)
    assert mode == 0o666 & ~files._UMASK


def test_the_umask_is_read_without_changing_it():
    mask = os.umask(0o027)
    try:
        r = subprocess.run([sys.executable, "-c", "from meshio_course import files; print(oct(files._UMASK))"],
                           capture_output=True, text=True, timeout=60)
    finally:
        os.umask(mask)
    assert r.stdout.strip() == "0o27"
