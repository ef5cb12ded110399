"""`course-mesh info [FILE]`: the HW#21 report, as text or JSON, with an optional validation report.

Without FILE it reports the bundled teapot.  `--check` adds the validation figures and exits 1
when they show a problem (`report.PROBLEMS`); a winding that runs against the given normals
on most faces gets a warning line of its own.
"""
from __future__ import annotations

import argparse
from typing import Any

from ..convert import load_any, sniff
from ..mesh import CourseMesh
from ..report import PROBLEMS, check_mesh, problems, report_dict, report_lines, winding_warning
from ..resources import TEAPOT
from .output import Output, add_output_options

__all__ = ["add_parser", "index_base", "load_for_command", "EXIT_PROBLEMS"]

EXIT_PROBLEMS = 1           # --check found a problem (bad input is 2, as everywhere)


def index_base(text: str) -> int:
    """The `--index-base` option: 0 or 1."""
    if text not in ("0", "1"):
        raise argparse.ArgumentTypeError("expected 0 or 1")
    return int(text)


def load_for_command(path: str, out: Output, index_base: int | None = None) -> CourseMesh:
    """The mesh at `path`, read with a progress bar where one is shown, timed as the step
    "read"; a ValueError naming the file when it holds no triangle (nothing to show)."""
    out.detail(f"{path}: recognised as {sniff(path)}")
    with out.step("read"), out.progress(f"reading {path}") as tick:
        mesh = load_any(path, progress=tick, index_base=index_base)
    if mesh.n_faces == 0:
        raise ValueError(f"{path}: the file holds no triangle: nothing to show")
    for w in mesh.warnings:
        out.detail(f"{path}: {w}")
    return mesh


def info_command(args: argparse.Namespace) -> int:
    out = Output.from_args(args, prog="course-mesh")
    mesh = load_for_command(args.file, out, args.index_base)
    data: dict[str, Any] = {"file": args.file, **report_dict(mesh)}
    for line in report_lines(mesh):
        out.result(line)
    code = 0
    if args.check:
        with out.step("check"), out.progress(f"checking {args.file}", unit="step") as tick:
            check = check_mesh(mesh, progress=tick)
        found = problems(check)
        data.update(check=check, warnings=mesh.warnings, problems=found)
        out.result()
        out.result("Check:")
        for key, value in check.items():
            if key == "faces_wound_against_normals":
                value = "- (no normals given)" if value is None else f"{100 * value:.1f}%"
            out.result(f"  {key.replace('_', ' ')}: {value}")
        for w in mesh.warnings:
            out.result(f"  warning: {w}")
        flipped = winding_warning(check)
        if flipped:
            out.warn(f"{args.file}: {flipped}")
        if found:
            out.result(f"  problems: {', '.join(found)}")
            code = EXIT_PROBLEMS
    if args.json:
        out.json("info", data)
    return code


def add_parser(subparsers: Any) -> None:
    """Add `info` to the `course-mesh` subcommands."""
    p = subparsers.add_parser("info", help="the HW#21 report: bounding-box centre and lengths",
                              description="The HW#21 report of a mesh file (any supported format). "
                                          "--check exits 1 when it finds "
                                          + " or ".join(PROBLEMS.values()) + "; degenerate faces, unused "
                                          "vertices and boundary edges are reported, not counted as problems.")
    p.add_argument("file", nargs="?", default=str(TEAPOT),
                   help="any supported mesh file (default: the bundled teapot)")
    p.add_argument("--check", action="store_true", help="add a validation report; exit 1 on a problem")
    p.add_argument("--index-base", type=index_base, default=None, help="0 or 1 (default: detect)")
    add_output_options(p, json_help="print the values and counts as one JSON document")
    p.set_defaults(func=info_command)
