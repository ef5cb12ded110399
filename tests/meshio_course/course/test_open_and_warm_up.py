"""The course reader's `open_mesh` (paths that are not mesh files are refused at once) and
`warm_up` (the compiled tokenizer loaded ahead)."""
from __future__ import annotations

import os
import subprocess
import sys

import numpy as np
import pytest

import meshio_course as mc
from meshio_course import files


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


@pytest.mark.slow
def test_warm_up_loads_the_compiled_tokenizer():
    code = ("import sys; from meshio_course import warm_up; warm_up(); "
            "assert 'meshio_course.course.compiled' in sys.modules; print('ok')")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and r.stdout.strip() == "ok", r.stderr

