"""How `course-mesh` ends when the reader of its output leaves early (a closed pipe, `| head -1`)."""
from __future__ import annotations

import subprocess
import sys

from meshio_course.resources import TEAPOT
from tests.helpers import reader_gone


def test_course_mesh_info_into_a_closed_pipe_ends_quietly():
    rc, err = reader_gone(["-m", "meshio_course", "info", str(TEAPOT), "--check"])
    assert rc == 0 and err == ""


def test_course_mesh_info_piped_into_head_prints_one_line():
    r = subprocess.run(f"{sys.executable} -m meshio_course info {TEAPOT} | head -1", shell=True,
                       capture_output=True, text=True, timeout=120)
    assert r.stdout.startswith("Center: (") and r.stdout.count("\n") == 1 and r.stderr == ""

