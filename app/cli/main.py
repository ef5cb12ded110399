"""`shading-lab`: the entry point, which loads the one command it runs and nothing else.

`shading-lab render ...` is `render.py` (offscreen, no Qt), `shading-lab paraview ...` is
`paraview.py` (through ParaView), and anything else is `window.py` (the window, or its
headless fallback).  The console script is `console()`: `main()`, then the end of the
process.
"""
from __future__ import annotations

import gc
import importlib
import os
import sys

from ..render import vtk_loading

__all__ = ["main", "console", "COMMANDS"]

# a first argument that names a command -> the module of this package that runs it
COMMANDS = {"render": "render", "paraview": "paraview"}
WINDOW = "window"


def _command(argv: list[str]):
    """(the module that runs `argv`, the arguments it is given)."""
    name = COMMANDS.get(argv[0]) if argv else None
    module = importlib.import_module(f"{__package__}.{name or WINDOW}")
    return module, (argv[1:] if name else argv)


def main(argv=None) -> int:
    module, args = _command(list(sys.argv[1:] if argv is None else argv))
    return module.main(args)


def console() -> None:
    """`shading-lab` and `python -m shading_lab`: `main()`, then the process ends at once.

    VTK's modules are found from one listing of their folder (`render.vtk_loading`), and the
    command's modules (NumPy's and VTK's among them, some 300,000 objects) load with the
    cycle collector off, which would otherwise walk them again and again as they load; they
    are then frozen (`gc.freeze`), so that no later collection walks them, and the collector
    runs as usual for the command's own work.  The window does the same for Qt's modules.
    When a command returns, its picture is written and closed (atomically) and nothing is
    left to save; the interpreter's own teardown of VTK's and NumPy's modules would take
    longer than a small render itself, so the process ends with `os._exit` after the output
    is flushed, as the window's does when it closes."""
    gc.disable()
    vtk_loading.index_modules()
    module, args = _command(sys.argv[1:])
    gc.freeze()
    gc.enable()
    code = module.main(args)
    try:
        sys.stdout.flush()
        sys.stderr.flush()
    except BrokenPipeError:      # the reader of stdout left (`shading-lab | head -2`): not an error
        pass
    os._exit(code)


if __name__ == "__main__":
    console()
