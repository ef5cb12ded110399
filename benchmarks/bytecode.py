"""The project's modules byte-compiled before a benchmark times fresh processes.

pip compiles a package's modules when it installs it, so the peers (PyVista, VTK, f3d) never
compile at start-up, and neither does an installed Shading Lab.  A checkout run with
PYTHONDONTWRITEBYTECODE set (as on this workplace's machines) would instead compile every
module of the project from source at every start: `compile_project()` writes the bytecode
first, as the wheel has it.
"""
from __future__ import annotations

import compileall
from pathlib import Path

import meshio_course
import meshio_course.resources
import shading_lab

__all__ = ["compile_project"]


def compile_project() -> None:
    """Write the missing or stale bytecode of meshio_course, shading_lab and resources/; say so."""
    for package in (meshio_course, meshio_course.resources, shading_lab):
        compileall.compile_dir(Path(package.__file__).parent, quiet=1)
    print("the project's modules are byte-compiled first, as pip does when it installs them")
