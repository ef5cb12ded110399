"""How this program loads VTK: its modules found from one listing of their folder.

Owned here: `index_modules()`.  VTK 9's import hook (`vtkmodules.find_lib_path`) lists the
whole `vtkmodules` folder, some 500 files, for every VTK module it loads, a few milliseconds
each; the scene loads a dozen and the window (PyVista) some forty.  `index_modules()` gives the
hook a version that lists the folder once and looks for `<module><extension suffix>` in that
listing, the same file VTK's search finds, and that falls back to VTK's own search for any
other name.  `shading-lab` calls it before it loads a command (docs/benchmarks.md has what it
saves).
"""
from __future__ import annotations

import functools
import importlib.machinery
import os

import vtkmodules

__all__ = ["index_modules"]


@functools.cache
def _listing(folder: str) -> frozenset[str]:
    try:
        return frozenset(os.listdir(folder))
    except OSError:             # not a folder that can be listed: VTK's own search decides
        return frozenset()


def _extension(paths, name: str) -> str | None:
    """The extension module file `name` in one of the folders `paths`, else None."""
    for folder in paths:
        for suffix in importlib.machinery.EXTENSION_SUFFIXES:
            if name + suffix in _listing(folder):
                return os.path.realpath(os.path.join(folder, name + suffix))
    return None


@functools.cache
def index_modules() -> None:
    """Have VTK's import hook find its modules from one listing of their folder (once)."""
    search = getattr(vtkmodules, "find_lib_path", None)
    if search is None:          # a VTK without that hook: nothing to shorten
        return

    def find_lib_path(paths, vtk_module_name):
        return _extension(paths, vtk_module_name) or search(paths, vtk_module_name)
    vtkmodules.find_lib_path = find_lib_path
