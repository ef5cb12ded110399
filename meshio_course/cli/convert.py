"""`course-mesh convert [IN] OUT`: between the course format and PLY, STL, VTP, legacy VTK and
Wavefront OBJ (the input recognised by content, the output by `--to` or the extension).

An output that is the input itself (the same file, also through a link) is refused before
anything is read.  `.obj` is the course's own extension and Wavefront's: a course file
written to a `.obj` name without `--to` is refused, naming both choices (`.course` is
the course format's unambiguous extension).  With one file named, the input is the bundled
teapot.
"""
from __future__ import annotations

import argparse
import os
from typing import Any

from ..convert import FORMATS, format_for_path, save_any, sniff
from ..resources import TEAPOT
from .info import index_base, load_for_command
from .output import Output, add_output_options

__all__ = ["add_parser", "refuse_overwriting_input", "output_format"]


def refuse_overwriting_input(inputs: list[str], output: str) -> None:
    """A ValueError (one line) when `output` is one of `inputs`: the same file by
    os.path.samefile, which follows links."""
    if not os.path.exists(output):
        return
    for path in inputs:
        try:
            same = os.path.samefile(path, output)
        except OSError:
            continue            # an input that does not exist is reported by its reader
        if same:
            raise ValueError(f"{output}: this is the input {path}: refusing to write over it "
                             "(write to another file)")


def output_format(input_path: str, output: str, explicit: str | None) -> str:
    """The output's format: `explicit`, else by extension; a course input to a `.obj` name
    needs `--to` (ValueError)."""
    fmt = format_for_path(output, explicit)
    if explicit is None and os.path.splitext(output)[1].lower() == ".obj" and sniff(input_path) == "course":
        raise ValueError(f"{output}: .obj names both the course format and Wavefront OBJ: give --to course "
                         "or --to obj (or name the output .course)")
    return fmt


def convert_command(args: argparse.Namespace) -> int:
    out = Output.from_args(args, prog="course-mesh")
    if args.output is None:                 # one file named: it is the output
        args.input, args.output = str(TEAPOT), args.input
    refuse_overwriting_input([args.input], args.output)
    fmt = output_format(args.input, args.output, args.to)     # fail before reading a big file
    mesh = load_for_command(args.input, out, args.index_base)
    with out.step("write"):
        save_any(args.output, mesh, fmt)
    out.result(f"{args.output}: {mesh.n_points} points, {mesh.n_faces} faces ({fmt})")
    if args.json:
        out.json("convert", {
            "input": {"file": args.input, "format": sniff(args.input), "n_points": mesh.n_points,
                      "n_faces": mesh.n_faces, "warnings": mesh.warnings},
            "output": {"file": args.output, "format": fmt, "bytes": os.path.getsize(args.output)}})
    return 0


def add_parser(subparsers: Any) -> None:
    """Add `convert` to the `course-mesh` subcommands."""
    p = subparsers.add_parser("convert", help="convert between the course format and PLY/STL/VTP/VTK/OBJ",
                              description="Convert a mesh file. The output is never the input; a course "
                                          "file written to a .obj name needs --to.")
    p.add_argument("input", help="any supported mesh file, recognised by content (default, when only "
                                 "one file is named: the bundled teapot)")
    p.add_argument("output", nargs="?", help="output file; format from --to or the extension "
                                             "(.course = course format, .obj = Wavefront OBJ, .ply, .stl, "
                                             ".vtp, .vtk)")
    p.add_argument("--to", choices=sorted(FORMATS))
    p.add_argument("--index-base", type=index_base, default=None, help="course input: 0 or 1")
    add_output_options(p, json_help="print what was read and written as one JSON document")
    p.set_defaults(func=convert_command)
