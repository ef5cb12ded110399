"""`shading-lab [FILE]`: the window on a mesh, or where none can open its headless fallback.

`shading-lab [FILE]` opens the window on FILE (default: the bundled teapot).  Where no
window can open (no display, or a Qt platform plugin that cannot load) it says why in
one line on stderr, writes the headless render (`-o PATH`, else `./<name>.png`, then
`<name>-1.png` ... so as not to overwrite) and prints the HW#21 report on stdout (`-q`: only
errors; `-v`: each step and its time).
The window's modules (PySide6, PyVista) load only once a display is known to work.
"""
from __future__ import annotations

import gc
import sys
from pathlib import Path

from meshio_course.cli.args import OneLineParser, glue_negative_values, quiet_broken_pipe
from meshio_course.cli.interrupt import defer_interrupts
from meshio_course.cli.output import Output, add_output_options
from meshio_course.convert import load_any
from meshio_course.report import report_lines
from meshio_course.resources import TEAPOT

from .. import __version__
from ..core.state import ShadingState
from ..qt.display import display_available, platform_problem
from ..render.headless import render_image
from ..render.images import format_for, save_image
from .topics import add_help_topic

__all__ = ["main", "build_parser", "headless"]


def _free_name(path: Path) -> Path:
    if not path.exists():
        return path
    for i in range(1, 1000):
        p = path.with_name(f"{path.stem}-{i}{path.suffix}")
        if not p.exists():
            return p
    return path


def _first_line(e: BaseException) -> str:
    return str(e).strip().splitlines()[0] if str(e).strip() else type(e).__name__


def headless(path: str, output: str | None, why: str, out: Output | None = None) -> int:
    """No window: say so (stderr), write the headless render, print the HW#21 report (stdout);
    `out` (-q: errors only; -v: the steps and their times).  Bad input (the file, the output's
    name or folder) is found first, so that it gets its one line alone."""
    out = out or Output("shading-lab")
    target = Path(output) if output else _free_name(Path.cwd() / (Path(path).stem + ".png"))
    try:
        format_for(target)
        if not target.parent.is_dir():
            raise ValueError(f"{target}: cannot write: the folder {target.parent} does not exist")
        with out.step("read"):
            mesh = load_any(path)
    except (ValueError, OSError) as e:
        print(f"shading-lab: error: {_first_line(e)}", file=sys.stderr)
        return 2
    if not out.quiet:
        print(f"shading-lab: {why}; writing the headless render instead of opening the window",
              file=sys.stderr)
    try:
        with out.step("render"), defer_interrupts():
            image = render_image(mesh, ShadingState(), (800, 600))
        with out.step("write"):
            save_image(str(target), image)
    except (OSError, ValueError, RuntimeError) as e:
        text = _first_line(e)
        print(f"shading-lab: error: {text if str(target) in text else f'{target}: {text}'}", file=sys.stderr)
        return 2
    if not out.quiet:
        print(f"shading-lab: wrote {target}", file=sys.stderr)
    try:
        for line in report_lines(mesh):
            out.result(line)
        sys.stdout.flush()
    except BrokenPipeError:       # `shading-lab | head -2`: the reader left; not an error
        return quiet_broken_pipe()
    return 0


# each command of COMMANDS (main.py): what its usage line shows after its name, and what it does
SUBCOMMANDS = {"render": ("[FILE ...] -o OUT [options]", "an offscreen picture, no window"),
               "paraview": ("[FILE] -o OUT.png [options]", "the same picture drawn by ParaView's pvbatch"),
               "web": ("[FILE] [--port N] [--host ADDR]", "the lab as a web page, one session per browser tab")}


def build_parser() -> OneLineParser:
    p = OneLineParser(prog="shading-lab", description="Shading Lab: the Phong model on a mesh, live.",
                      epilog="commands: " + "; ".join(f"`shading-lab {name}`: {what}" for name, (_, what)
                                                       in SUBCOMMANDS.items())
                             + " (`shading-lab COMMAND --help` for each).")
    p.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    p.add_argument("file", metavar="FILE", nargs="?", default=str(TEAPOT),
                   help="mesh to open (course format, OBJ, PLY, STL, VTP, VTK); default: the bundled teapot")
    p.add_argument("--settings", metavar="INI", help="settings file to use instead of the per-user one")
    p.add_argument("-o", "--output", metavar="PNG", help="where the no-window fallback writes its render")
    add_output_options(p)
    add_help_topic(p)
    usage = p.format_usage().removeprefix("usage: ").rstrip("\n")
    p.usage = "\n       ".join([usage.replace("%", "%%")]
                               + [f"%(prog)s {name} {args}" for name, (args, _) in SUBCOMMANDS.items()])
    return p


def main(argv: list[str] | None = None) -> int:
    """Open the window on the file `argv` names, or where none can open write the headless render."""
    argv = list(sys.argv[1:] if argv is None else argv)
    args = build_parser().parse_args(glue_negative_values(argv))
    ok, why = display_available()
    problem = platform_problem() if ok else why
    if problem is not None:
        return headless(args.file, args.output, problem, Output.from_args(args, prog="shading-lab"))
    gc.disable()     # until the window is up, then frozen (qt.window.start; docs/benchmarks.md)
    from ..qt.window import run  # PySide6 and PyVista are slow to load: only for the window
    return run(args.file, args.settings)
