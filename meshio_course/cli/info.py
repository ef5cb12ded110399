"""`course-mesh info FILE`: the HW#21 report, as text or JSON, with an optional validation report."""
from __future__ import annotations

import argparse
import json
from typing import Any

from ..convert import load_any
from ..report import check_mesh, report_dict, report_lines

__all__ = ["add_parser", "index_base"]


def index_base(text: str) -> int:
    """The `--index-base` option: 0 or 1."""
    if text not in ("0", "1"):
        raise argparse.ArgumentTypeError("expected 0 or 1")
    return int(text)


def info_command(args: argparse.Namespace) -> int:
    mesh = load_any(args.file, index_base=args.index_base)
    if args.json:
        data = report_dict(mesh)
        if args.check:
            data["check"] = check_mesh(mesh)
            data["warnings"] = mesh.warnings
        print(json.dumps(data, indent=2))
        return 0
    for line in report_lines(mesh):
        print(line)
    if args.check:
        print()
        print("Check:")
        for key, value in check_mesh(mesh).items():
            if key == "faces_wound_against_normals" and value is not None:
                value = f"{100 * value:.1f}%"
            print(f"  {key.replace('_', ' ')}: {value}")
        for w in mesh.warnings:
            print(f"  warning: {w}")
    return 0


def add_parser(subparsers: Any) -> None:
    """Add `info` to the `course-mesh` subcommands."""
    p = subparsers.add_parser("info", help="the HW#21 report: bounding-box centre and lengths")
    p.add_argument("file")
    p.add_argument("--json", action="store_true", help="print the values and counts as JSON")
    p.add_argument("--check", action="store_true", help="add a validation report")
    p.add_argument("--index-base", type=index_base, default=None, help="0 or 1 (default: detect)")
    p.set_defaults(func=info_command)
