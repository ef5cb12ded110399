"""Suite-wide set-up: offscreen EGL for VTK, and an Xvfb display started for Qt tests.

VTK tests render through EGL (no display needed).  Qt needs an X server to host a
VTK render window (QT_QPA_PLATFORM=offscreen cannot), so when no DISPLAY is set the
suite starts its own Xvfb on a free display number and stops it at the end.
"""
from __future__ import annotations

import os
import shutil
import subprocess
import sys

import pytest

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
os.environ.setdefault("PYVISTA_OFF_SCREEN", "true")
os.environ.setdefault("QT_QPA_PLATFORM", "xcb")

_XVFB = None


def _start_xvfb():
    global _XVFB
    exe = shutil.which("Xvfb")
    if exe is None:
        return None
    r, w = os.pipe()
    proc = subprocess.Popen([exe, "-displayfd", str(w), "-screen", "0", "1280x1024x24", "-nolisten", "tcp"],
                            pass_fds=(w,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(w)
    with os.fdopen(r) as f:
        number = f.readline().strip()
    if not number:
        proc.kill()
        return None
    _XVFB = proc
    os.environ["DISPLAY"] = f":{number}"
    return proc


def pytest_configure(config):
    if not os.environ.get("DISPLAY"):
        _start_xvfb()


def pytest_unconfigure(config):
    if _XVFB is not None:
        _XVFB.terminate()
        try:
            _XVFB.wait(5)
        except subprocess.TimeoutExpired:
            _XVFB.kill()


@pytest.fixture(scope="session")
def teapot_path():
    from pathlib import Path
    return Path(__file__).resolve().parent.parent / "resources" / "teapot.obj"


@pytest.fixture
def python_exe():
    return sys.executable
