"""`shading-lab web [FILE] [--port N] [--host ADDRESS]`: the lab in a browser (docs/web.md).

Serves the page on ADDRESS:N (default 127.0.0.1, a free port when N is 0 or not given: 8080
when free) and prints the address to open on stdout, one line.  Each browser tab gets its own
session (`web.launcher`).  Ctrl-C stops it: one line on stderr, exit 130.  Without the `web`
extra it says in one line what to install and exits 2.  The web modules (and trame) load only
here, after the arguments are read.
"""
from __future__ import annotations

import importlib.util
import sys

from meshio_course.cli.args import OneLineParser
from meshio_course.convert import load_any
from meshio_course.resources import TEAPOT

from .. import __version__

__all__ = ["main", "build_parser", "missing_extra"]

# what the `web` extra brings; without any of them the command cannot serve
NEEDS = ("trame", "trame_vtk", "trame_vuetify", "aiohttp")
INSTALL = "pip install 'shading-lab[web]'"


def missing_extra() -> list[str]:
    """The modules of the `web` extra that cannot be imported here."""
    return [name for name in NEEDS if not _found(name)]


def _found(name: str) -> bool:
    try:
        return importlib.util.find_spec(name) is not None
    except (ImportError, ValueError):        # a broken or blocked installation: not usable either
        return False


def build_parser() -> OneLineParser:
    p = OneLineParser(prog="shading-lab web", error_name="shading-lab",
                      description="Serve Shading Lab as a web page (one session per browser tab).")
    p.add_argument("--version", action="version", version=f"shading-lab {__version__}")
    p.add_argument("file", metavar="FILE", nargs="?", default=str(TEAPOT),
                   help="mesh each new tab opens (default: the bundled teapot)")
    p.add_argument("--port", type=int, default=8080, help="port to serve on (default 8080; 0: any free one)")
    p.add_argument("--host", default="127.0.0.1",
                   help="address to bind (default 127.0.0.1, this machine only; 0.0.0.0: every interface)")
    p.add_argument("--max-sessions", type=int, default=16, help="tabs served at once (default 16)")
    p.add_argument("--idle", type=int, default=20, metavar="SECONDS",
                   help="a tab's session stops this long after its last client left (default 20)")
    p.add_argument("--max-upload", type=float, default=64.0, metavar="MIB",
                   help="largest mesh a tab may upload, in MiB (default 64)")
    return p


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    try:
        args = build_parser().parse_args(argv)
    except SystemExit as e:
        return int(e.code or 0)
    missing = missing_extra()
    if missing:
        print(f"shading-lab: error: the web page needs {', '.join(missing)}: {INSTALL}", file=sys.stderr)
        return 2
    if not 0 <= args.port <= 65535:
        print(f"shading-lab: error: --port: expected 0 to 65535, got {args.port}", file=sys.stderr)
        return 2
    if args.idle < 1:
        print(f"shading-lab: error: --idle: expected at least 1 second, got {args.idle}", file=sys.stderr)
        return 2
    if args.max_sessions < 1:
        print(f"shading-lab: error: --max-sessions: expected at least 1, got {args.max_sessions}", file=sys.stderr)
        return 2
    if not 0 < args.max_upload <= 4096:
        print(f"shading-lab: error: --max-upload: expected more than 0 and at most 4096 MiB, got {args.max_upload:g}",
              file=sys.stderr)
        return 2
    try:
        load_any(args.file)          # a bad FILE is said once here, not in every tab
    except (ValueError, OSError) as e:
        text = str(e).strip().splitlines()[0] if str(e).strip() else type(e).__name__
        print(f"shading-lab: error: {text}", file=sys.stderr)
        return 2
    from ..web.launcher import serve  # trame and aiohttp: only for this command
    return serve(args.file, args.host, args.port, args.max_sessions, args.idle, int(args.max_upload * 2**20))


if __name__ == "__main__":
    sys.exit(main())
