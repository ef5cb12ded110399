"""`shading-lab`: the entry point, which loads the one command it runs and nothing else.

`shading-lab render ...` is `render.py` (offscreen, no Qt), `shading-lab paraview ...` is
`paraview.py` (through ParaView), and anything else is `window.py` (the window, or its
headless fallback).  The console script is `console()`: the command loaded with the cycle
collector off, then its exit code, the whole run under the kit's `run_command` (Ctrl-C at
any moment, loading included: one line `interrupted`, exit 130, no partial file).
"""
from __future__ import annotations

import gc
import importlib
import sys
from types import ModuleType

from meshio_course.cli.interrupt import run_command

__all__ = ["main", "console", "COMMANDS"]

# a first argument that names a command -> the module of this package that runs it
COMMANDS = {"render": "render", "paraview": "paraview", "web": "web"}
WINDOW = "window"


def _command(argv: list[str]) -> tuple[ModuleType, list[str]]:
    """(the module that runs `argv`, the arguments it is given)."""
    name = COMMANDS.get(argv[0]) if argv else None
    module = importlib.import_module(f"{__package__}.{name or WINDOW}")
    return module, (argv[1:] if name else argv)


def main(argv: list[str] | None = None) -> int:
    """Run the command `argv` names (default: this process's arguments); its exit code."""
    module, args = _command(list(sys.argv[1:] if argv is None else argv))
    return module.main(args)


def console() -> int:
    """`shading-lab` and `python -m shading_lab`: the command's exit code (130 after Ctrl-C).

    The command's modules (NumPy's and VTK's among them, some 300,000 objects) load with the
    cycle collector off, which would otherwise walk them again and again as they load; they
    are then frozen (`gc.freeze`), so that no later collection walks them, and the collector
    runs as usual for the command's own work (what it saves: docs/benchmarks.md).  The window
    does the same for Qt's modules."""
    return run_command(_console)


def _console(argv: list[str]) -> int:
    gc.disable()
    module, args = _command(argv)
    gc.freeze()
    gc.enable()
    return module.main(args)


if __name__ == "__main__":
    sys.exit(console())
