"""Suite-wide set-up: offscreen EGL for VTK, and an Xvfb display started for Qt tests.

VTK tests render through EGL (no display needed).  Qt needs an X server to host a
VTK render window (QT_QPA_PLATFORM=offscreen cannot), so when no DISPLAY is set the
suite starts its own Xvfb on a free display number and stops it at the end.
The ParaView tests (tests/paraview) run only with --paraview (`make test-paraview`).
"""
from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest

from meshio_course.resources import TEAPOT
from tools.xvfb import ensure_display

HERE = Path(__file__).resolve().parent
PARAVIEW_TESTS = HERE / "paraview"
# folders whose every test drives a window (or ParaView): all marked slow
SLOW_FOLDERS = (HERE / "shading_lab" / "qt", HERE / "paraview")

os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
os.environ.setdefault("PYVISTA_OFF_SCREEN", "true")
os.environ.setdefault("QT_QPA_PLATFORM", "xcb")


def pytest_addoption(parser):
    parser.addoption("--paraview", action="store_true",
                     help="run the ParaView tests in tests/paraview (make test-paraview)")


def pytest_ignore_collect(collection_path, config):
    if collection_path == PARAVIEW_TESTS and not config.getoption("--paraview"):
        return True
    return None


def pytest_collection_modifyitems(config, items):
    slow = pytest.mark.slow
    for item in items:
        if any(folder in item.path.parents for folder in SLOW_FOLDERS):
            item.add_marker(slow)


def pytest_configure(config):
    if not os.environ.get("DISPLAY"):
        try:
            ensure_display("1280x1024x24")
        except RuntimeError:
            if os.environ.get("CI"):
                raise       # CI installs Xvfb (make test): skipping the Qt tests would hide that
            # elsewhere the Qt tests skip, saying why


@pytest.fixture(scope="session")
def teapot_path():
    return TEAPOT


@pytest.fixture
def python_exe():
    return sys.executable
