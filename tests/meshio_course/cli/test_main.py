"""How `course-mesh` ends when the reader of its output leaves early (a closed pipe, `| head -1`)."""
from __future__ import annotations

import os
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


def _mesh():
    return mc.CourseMesh(np.eye(3), [[0, 1, 2]], np.tile([0.0, 0.0, 1.0], (3, 1)))


def _scheme(monkeypatch, tmp_path, scheme):
    """Force the portable named scheme, or check the unnamed one (O_TMPFILE) is there."""
    if scheme == "named":
        monkeypatch.setattr(files, "_unnamed", lambda folder: None)
        return
    fd = files._unnamed(str(tmp_path))
    if fd is None:
        pytest.skip("no O_TMPFILE on this system or file system")
    os.close(fd)


_KILLED_MID_WRITE = """
import os, signal, sys
from meshio_course.files import atomic_path
with atomic_path(sys.argv[1], ".tmp") as tmp:
    with open(tmp, "wb") as f:
        f.write(b"x" * (1 << 20))
        f.flush()
        os.kill(os.getpid(), signal.SIGKILL)
"""


def test_course_mesh_info_into_a_closed_pipe_ends_quietly():
    rc, err = _reader_gone(["-m", "meshio_course", "info", str(TEAPOT), "--check"])
    assert rc == 0 and err == ""


def test_course_mesh_info_piped_into_head_prints_one_line():
    r = subprocess.run(f"{sys.executable} -m meshio_course info {TEAPOT} | head -1", shell=True,
                       capture_output=True, text=True, timeout=120)
    assert r.stdout.startswith("Center: (") and r.stdout.count("\n") == 1 and r.stderr == ""

