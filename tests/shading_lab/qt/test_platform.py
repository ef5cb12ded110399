"""A display whose Qt platform plugin cannot load: one line naming the library, then the headless
render, never Qt's abort."""
from __future__ import annotations

import os
import subprocess
import sys

import pytest

from meshio_course.resources import TEAPOT
from shading_lab.qt.display import debian_package, platform_problem


@pytest.mark.parametrize("lib, package", [("libxcb-cursor.so.0", "libxcb-cursor0"),
                                          ("libxkbcommon-x11.so.0", "libxkbcommon-x11-0"),
                                          ("libxcb-icccm.so.4", "libxcb-icccm4"), ("libEGL.so.1", "libegl1"),
                                          ("libdbus-1.so.3", "libdbus-1-3")])
def test_debian_package_names(lib, package):
    assert debian_package(lib) == package


def test_the_working_plugin_loads():
    assert platform_problem() is None


def test_a_broken_xcb_library_gives_one_line_and_the_headless_render(tmp_path):
    """libxcb-cursor.so.0 that the loader finds first and cannot load: without the probe Qt
    prints its complaint and aborts the process (exit 134)."""
    libs = tmp_path / "lib"
    libs.mkdir()
    (libs / "libxcb-cursor.so.0").write_bytes(b"not a library")
    env = dict(os.environ, LD_LIBRARY_PATH=str(libs), QT_QPA_PLATFORM="xcb",
               SHADING_LAB_SETTINGS=str(tmp_path / "s.ini"))
    r = subprocess.run([sys.executable, "-m", "shading_lab", str(TEAPOT), "-o", str(tmp_path / "t.png")],
                       env=env, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    first = r.stderr.splitlines()[0]
    assert "libxcb-cursor.so.0" in first and "apt-get install libxcb-cursor0" in first
    assert (tmp_path / "t.png").stat().st_size > 1000 and r.stdout.startswith("Center: (")
