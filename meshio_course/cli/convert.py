"""`course-mesh convert IN OUT`: between the course format and PLY, STL, VTP, legacy VTK and
Wavefront OBJ (the input recognised by content, the output by `--to` or the extension)."""
from __future__ import annotations

import argparse
from typing import Any

from ..convert import FORMATS, format_for_path, load_any, save_any
from .info import index_base

__all__ = ["add_parser"]


def convert_command(args: argparse.Namespace) -> int:
    fmt = format_for_path(args.output, args.to)     # fail before reading a big file
    mesh = load_any(args.input, index_base=args.index_base)
    save_any(args.output, mesh, fmt)
    print(f"{args.output}: {mesh.n_points} points, {mesh.n_faces} faces ({fmt})")
    return 0


def add_parser(subparsers: Any) -> None:
    """Add `convert` to the `course-mesh` subcommands."""
    p = subparsers.add_parser("convert", help="convert between the course format and PLY/STL/VTP/VTK/OBJ")
    p.add_argument("input", help="any supported mesh file (recognised by content)")
    p.add_argument("output", help="output file; format from --to or the extension "
                                  "(.obj = Wavefront OBJ, .course/.txt = course format)")
    p.add_argument("--to", choices=sorted(FORMATS))
    p.add_argument("--index-base", type=index_base, default=None, help="course input: 0 or 1")
    p.set_defaults(func=convert_command)
