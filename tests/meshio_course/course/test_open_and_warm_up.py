"""The course reader's `open_mesh` (paths that are not mesh files are refused at once) and
`warm_up` (the compiled tokenizer loaded ahead)."""
from __future__ import annotations

import os
import subprocess
import sys

import pytest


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

