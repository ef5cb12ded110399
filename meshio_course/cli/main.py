"""`course-mesh`: the subcommands `info`, `convert`, `normal` and `data`, and how the command ends.

Bad input exits 2 with one line on stderr (`course-mesh: error: FILE:LINE:COL: message`);
a reader that leaves early (`course-mesh info FILE | head -1`) ends it quietly, exit 0;
Ctrl-C at any moment prints `interrupted`, exit 130 (`interrupt.run_command`).  This module
loads nothing heavy: the parser and the subcommands (`commands.py`, and NumPy with them) are
loaded on first use, once `run_command` has taken over Ctrl-C.
"""
from __future__ import annotations

import sys

from .interrupt import run_command

__all__ = ["main"]


def _run(argv: list[str]) -> int:
    from .commands import run
    return run(argv)


def main(argv: list[str] | None = None) -> int:
    """The exit code of `course-mesh` with `argv` (default: this process's arguments)."""
    return run_command(_run, argv)


if __name__ == "__main__":
    sys.exit(main())
