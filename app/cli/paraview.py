"""`shading-lab paraview [FILE] -o out.png`: the picture of `shading-lab render`, drawn by ParaView.

Runs `[mpiexec -n N] pvbatch .../shading_lab/paraview/pvrender.py FILE -o OUT --state S --size
WxH` in ParaView's own Python (not this one), serially or on N MPI ranks, each reading and
drawing a piece; `--print` prints that command line instead.  The state file is checked
here first; what ParaView cannot express of it is the script's one warning.  Run as root,
Open MPI is allowed to (OMPI_ALLOW_RUN_AS_ROOT) unless the environment says otherwise.
pvbatch runs in a session of its own, so that Ctrl-C reaches this command alone, which stops
pvbatch (and the MPI ranks) before it ends with the kit's one line `interrupted`, exit 130; the
script writes its picture atomically, so none is left half-written.  `-v` prints the command line
it runs, `-q` nothing but errors.
"""
from __future__ import annotations

import argparse
import os
import shlex
import shutil
import signal
import subprocess
import sys

from meshio_course.cli.args import OneLineParser
from meshio_course.cli.interrupt import defer_interrupts
from meshio_course.cli.output import Output, add_output_options
from meshio_course.resources import TEAPOT

from ..core.state import ShadingState, ShadingStateError
from ..paraview import SCRIPT
from .args import UsageError, parse_size

__all__ = ["build_parser", "command", "main", "STOP_S"]

STOP_S = 0.5      # how long pvbatch has to end on SIGTERM after Ctrl-C before it is killed


def build_parser() -> OneLineParser:
    p = OneLineParser(prog="shading-lab paraview", error_name="shading-lab",
                      description="Render a mesh under a shading state with ParaView's pvbatch "
                                  "(serially or on MPI ranks) and save a PNG.")
    p.add_argument("file", metavar="FILE", nargs="?", default=str(TEAPOT),
                   help="mesh: the course format (read by the plugin) or any format ParaView reads "
                        "(default: the bundled teapot)")
    p.add_argument("-o", "--output", required=True, help="picture to write (.png)")
    p.add_argument("--state", help="a shading state JSON file (default: the default state)")
    p.add_argument("--size", default="800x600", help="WIDTHxHEIGHT in pixels (default 800x600)")
    p.add_argument("-n", "--ranks", type=int, default=1, help="MPI ranks (default 1: no mpiexec)")
    p.add_argument("--pvbatch", default="pvbatch", help="ParaView's pvbatch (default: pvbatch on PATH)")
    p.add_argument("--mpiexec", default="mpiexec", help="MPI's launcher (default: mpiexec on PATH)")
    p.add_argument("--print", dest="print_only", action="store_true",
                   help="print the command line instead of running it")
    add_output_options(p)
    return p


def _run(cmd: list[str], env: dict[str, str], keep: bool) -> tuple[int, bytes]:
    """pvbatch's exit status, and with `keep` what it wrote on stderr (held back, so that the
    stack of a crash for want of a display is not shown where one line says so; else its stderr
    is the command's, as it comes); on Ctrl-C its process group is stopped (SIGTERM, then
    SIGKILL after STOP_S) and the interrupt goes on."""
    proc = None
    try:
        with defer_interrupts():        # Ctrl-C once pvbatch is started, so that it can be stopped
            proc = subprocess.Popen(cmd, env=env, start_new_session=True,
                                    stderr=subprocess.PIPE if keep else None)
        _, err = proc.communicate()
        return proc.returncode, err or b""
    except KeyboardInterrupt:
        if proc is not None:
            _stop(proc)
        raise


def _stop(proc: subprocess.Popen) -> None:
    for sig in (signal.SIGTERM, signal.SIGKILL):
        try:
            os.killpg(proc.pid, sig)
            proc.wait(STOP_S)
            return
        except subprocess.TimeoutExpired:
            continue
        except ProcessLookupError:
            return


def command(args: argparse.Namespace) -> list[str]:
    """The command line that draws the picture."""
    cmd = [args.pvbatch, str(SCRIPT), os.path.abspath(args.file), "-o", os.path.abspath(args.output),
           "--size", args.size]
    if args.state:
        cmd += ["--state", os.path.abspath(args.state)]
    if args.ranks > 1:
        cmd = [args.mpiexec, "-n", str(args.ranks)] + cmd
    return cmd


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    try:
        args = build_parser().parse_args(argv)
    except SystemExit as e:
        return int(e.code or 0)
    try:
        parse_size(args.size)
        if args.ranks < 1:
            raise UsageError(f"--ranks: expected a positive number, got {args.ranks}")
        if not args.output.lower().endswith(".png"):
            raise UsageError(f"{args.output}: expected a .png picture")
        if args.state:
            ShadingState.load(args.state)
    except (UsageError, ShadingStateError) as e:
        print(f"shading-lab: error: {e}", file=sys.stderr)
        return 2
    out = Output.from_args(args, prog="shading-lab")
    cmd = command(args)
    if args.print_only:
        print(shlex.join(cmd))
        return 0
    if shutil.which(cmd[0]) is None:
        print(f"shading-lab: error: {cmd[0]} not found: install ParaView (Debian: apt-get install "
              "paraview openmpi-bin) or name it with --pvbatch / --mpiexec", file=sys.stderr)
        return 2
    env = dict(os.environ)
    if os.geteuid() == 0:
        env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
        env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    out.detail(f"running: {shlex.join(cmd)}")
    status, err = _run(cmd, env, keep=not env.get("DISPLAY"))
    if status not in (0, 2) and not env.get("DISPLAY"):
        print("shading-lab: error: pvbatch failed and no DISPLAY is set: a ParaView built for X only "
              "(Debian's) needs one (xvfb-run, or DISPLAY)", file=sys.stderr)
        return 2
    sys.stderr.buffer.write(err)
    sys.stderr.flush()
    return status
