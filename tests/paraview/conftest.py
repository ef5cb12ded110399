"""The ParaView tests' set-up (run by `make test-paraview`, which installs Debian's paraview and
openmpi-bin): ParaView's own executables, the suite's Xvfb (Debian's ParaView renders through
GLX only: no EGL, no OSMesa), Open MPI allowed to run as root, and `paraview.run` for a
script in ParaView's Python, serial or under `mpiexec -n N`."""
from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import pytest

from meshio_course.paraview import LOADER

SCRIPTS = Path(__file__).resolve().parent / "scripts"
EXECUTABLES = ("pvpython", "pvbatch", "mpiexec", "paraview")


class ParaView:
    """ParaView's executables, run with an environment of their own."""

    def __init__(self, paths, display):
        self.paths = paths
        self.display = display
        self.loader = LOADER

    def env(self):
        env = {k: v for k, v in os.environ.items()
               if k not in ("PYTHONPATH", "PYTHONHOME", "VIRTUAL_ENV", "VTK_DEFAULT_OPENGL_WINDOW")}
        env["DISPLAY"] = self.display
        env["OMPI_ALLOW_RUN_AS_ROOT"] = env["OMPI_ALLOW_RUN_AS_ROOT_CONFIRM"] = "1"
        env["OMPI_MCA_rmaps_base_oversubscribe"] = "1"      # more ranks than cores is allowed
        return env

    def run(self, exe, script, *args, ranks=1, timeout=600, cwd=None):
        cmd = [self.paths[exe], str(script), *(str(a) for a in args)]
        if ranks > 1:
            cmd = [self.paths["mpiexec"], "-n", str(ranks), *cmd]
        return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, env=self.env(),
                              cwd=cwd)


@pytest.fixture(scope="session")
def paraview():
    paths = {name: shutil.which(name) for name in EXECUTABLES}
    missing = [name for name, path in paths.items() if path is None]
    if missing:
        pytest.fail(f"not installed: {', '.join(missing)} (make test-paraview installs them)")
    if not os.environ.get("DISPLAY"):
        pytest.fail("no DISPLAY: Debian's ParaView renders through an X server (the suite's Xvfb)")
    return ParaView(paths, os.environ["DISPLAY"])
