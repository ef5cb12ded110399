"""`course-mesh`'s parser and how a subcommand's errors end: one line, exit 2.

Loaded by `main.py` once Ctrl-C is taken over (this module brings NumPy and the subcommands).
"""
from __future__ import annotations

import sys

from .. import __version__
from ..errors import MeshFileError, ReadCancelled
from . import convert, data, info, normal
from .args import OneLineParser, glue_negative_values, quiet_broken_pipe

__all__ = ["build_parser", "run"]


def build_parser() -> OneLineParser:
    """The `course-mesh` parser with its subcommands."""
    ap = OneLineParser(prog="course-mesh", description="Course mesh format tools. Exit status: 0 done, "
                       "1 info --check found a problem, 2 bad input, 130 interrupted.")
    ap.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    sub = ap.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for module in (info, convert, normal, data):
        module.add_parser(sub)
    return ap


def run(argv: list[str]) -> int:
    """Parse `argv` and run its subcommand: its exit code, or 2 after one line on bad input."""
    args = build_parser().parse_args(glue_negative_values(argv))
    try:
        code = args.func(args)
        sys.stdout.flush()
        return code
    except BrokenPipeError:
        return quiet_broken_pipe()
    except (MeshFileError, ValueError, OSError) as e:
        msg = str(e) if not isinstance(e, OSError) or not e.filename else f"{e.filename}: {e.strerror}"
        print(f"course-mesh: error: {msg}", file=sys.stderr)
        return 2
    except ReadCancelled:
        print("course-mesh: error: cancelled", file=sys.stderr)
        return 2
