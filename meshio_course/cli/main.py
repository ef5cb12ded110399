"""`course-mesh`: the subcommands `info`, `convert` and `normal`, and how the command ends.

Bad input exits 2 with one line on stderr (`course-mesh: error: FILE:LINE:COL: message`);
a reader that leaves early (`course-mesh info FILE | head -1`) ends it quietly, exit 0.
"""
from __future__ import annotations

import sys

from .. import __version__
from ..errors import MeshFileError, ReadCancelled
from . import convert, info, normal
from .args import OneLineParser, glue_negative_values, quiet_broken_pipe

__all__ = ["main", "build_parser"]


def build_parser() -> OneLineParser:
    ap = OneLineParser(prog="course-mesh", description="Course mesh format tools.")
    ap.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    sub = ap.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for module in (info, convert, normal):
        module.add_parser(sub)
    return ap


def main(argv: list[str] | None = None) -> int:
    ap = build_parser()
    args = ap.parse_args(glue_negative_values(sys.argv[1:] if argv is None else list(argv)))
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
    except KeyboardInterrupt:
        print("course-mesh: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
