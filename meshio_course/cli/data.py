"""`course-mesh data`: the bundled files, with their paths, so that a script can find them."""
from __future__ import annotations

import argparse
from typing import Any

from ..resources import BUNDLED
from .output import Output, add_output_options

__all__ = ["add_parser"]


def data_command(args: argparse.Namespace) -> int:
    out = Output.from_args(args, prog="course-mesh")
    files = [{"name": path.name, "path": str(path), "format": fmt, "description": words}
             for path, fmt, words in BUNDLED]
    for f in files:
        out.result(f"{f['path']}  ({f['format']}: {f['description']})")
    if args.json:
        out.json("data", {"files": files})
    return 0


def add_parser(subparsers: Any) -> None:
    """Add `data` to the `course-mesh` subcommands."""
    p = subparsers.add_parser("data", help="list the bundled files with their paths",
                              description="The bundled files, one line each: path (format: what it is). "
                                          "In Python: meshio_course.resources.TEAPOT.")
    add_output_options(p, json_help="print the list as one JSON document")
    p.set_defaults(func=data_command)
