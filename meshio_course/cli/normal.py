"""`course-mesh normal`: the exact normal of an implicit or parametric surface at a point.

The lecture's two exercises: the gradient of f(x, y, z) (implicit) and dS/du x dS/dv of
S(u, v) (parametric), with limit normals at singular points.  Bad input raises
ValueError with a one-line message.  `meshio_course.surfaces` (SymPy and VTK) is loaded on
first use: the other subcommands never need it.
"""
from __future__ import annotations

import argparse
from typing import Any, TextIO

import numpy as np

from .args import parse_numbers
from .output import Output, add_output_options

__all__ = ["add_parser", "normal_command"]


def _v(x, unit: bool = False) -> str:
    """(a, b, c) with 6 significant digits; a unit vector's rounding noise (< 1e-12) prints as 0."""
    vals = [float(c) for c in np.ravel(x)]
    if unit:
        vals = [0.0 if abs(c) < 1e-12 else c for c in vals]
    return "(" + ", ".join(f"{c + 0.0:.6g}" for c in vals) + ")"


def normal_command(args: argparse.Namespace, out: TextIO | None = None) -> int:
    """Print the exact normal of an implicit or parametric surface at a point (text, or with
    --json one document; `out` replaces stdout)."""
    if (args.implicit is None) == (args.parametric is None):
        raise ValueError("give exactly one of --implicit EXPR or --parametric \"X, Y, Z\"")
    lines, fields = _implicit(args) if args.implicit is not None else _parametric(args)
    o = Output.from_args(args, prog="course-mesh", stdout=out)
    for line in lines:
        o.result(line)
    if getattr(args, "json", False):
        o.json("normal", fields)
    return 0


def _floats(x) -> list[float]:
    return [float(c) + 0.0 for c in np.ravel(x)]


def _implicit(args: argparse.Namespace) -> tuple[list[str], dict[str, Any]]:
    from ..surfaces import ImplicitSurface
    surf = ImplicitSurface(args.implicit)
    p = np.array(parse_numbers(args.at, 3, "--at for --implicit (x,y,z)"))
    f = float(surf.f(p))
    g = surf.gradient(p)
    n = surf.normal(p)
    on_surface = abs(f) <= 1e-12 * max(1.0, float(np.abs(p).max()))
    lines = [f"surface: f(x, y, z) = {surf.expr}",
             f"point (x, y, z): {_v(p)}",
             f"residual f: {f + 0.0:.6g}" + ("" if on_surface else "  (not on the surface: normal of the "
                                                                     f"level set f = {f:.6g})"),
             f"gradient: {_v(g)}",
             f"unit normal: {_v(n, unit=True)}"]
    fields = {"kind": "implicit", "expression": str(surf.expr), "point": _floats(p), "residual": f + 0.0,
              "on_surface": on_surface, "gradient": _floats(g), "unit_normal": _floats(n)}
    return lines, fields


def _parametric(args: argparse.Namespace) -> tuple[list[str], dict[str, Any]]:
    ranges: dict[str, Any] = {}
    for key in ("u_range", "v_range"):
        text = getattr(args, key, None)
        if text is not None:
            ranges[key] = parse_numbers(text, 2, f"--{key.replace('_', '-')}")
    from ..surfaces import ParametricSurface
    param = ParametricSurface(args.parametric, **ranges)
    u, v = parse_numbers(args.at, 2, "--at for --parametric (u,v)")
    S, su, sv = param.evaluate(u, v)
    c = np.cross(su, sv)
    n = param.normal(u, v)
    ref = max(float(np.linalg.norm(su) * np.linalg.norm(sv)), param.scale ** 2)
    limit = not np.linalg.norm(c) > 1e-10 * ref
    lines = [f"surface: S(u, v) = ({', '.join(str(e) for e in param.exprs)})",
             f"parameters (u, v): {_v((u, v))}",
             f"S: {_v(S)}",
             f"dS/du: {_v(su)}",
             f"dS/dv: {_v(sv)}",
             f"dS/du x dS/dv: {_v(c)}",
             f"unit normal: {_v(n, unit=True)}" + ("  (limit: dS/du x dS/dv vanishes here)" if limit else "")]
    fields = {"kind": "parametric", "expressions": [str(e) for e in param.exprs], "parameters": [u, v],
              "point": _floats(S), "du": _floats(su), "dv": _floats(sv), "cross": _floats(c),
              "unit_normal": _floats(n), "limit": bool(limit)}
    return lines, fields


def add_parser(subparsers: Any) -> None:
    """Add `normal` to the `course-mesh` subcommands."""
    p = subparsers.add_parser("normal", help="exact normal of an implicit or parametric surface",
                              description="Exact normal from symbolic derivatives: the gradient "
                                          "of f(x,y,z) or dS/du x dS/dv of S(u,v).")
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument("--implicit", metavar="EXPR", help='f(x, y, z), e.g. "x**2 + y**2 + z**2 - 1"')
    g.add_argument("--parametric", metavar='"X, Y, Z"', help='S(u, v), e.g. "u, v, u*v"')
    p.add_argument("--at", required=True, metavar="x,y,z | u,v", help="the point or parameters")
    p.add_argument("--u-range", metavar="LO,HI", help="parametric: the domain of u (default "
                   "unbounded); decides which side a singular point's limit comes from")
    p.add_argument("--v-range", metavar="LO,HI", help="parametric: the domain of v")
    add_output_options(p, json_help="print the point, derivatives and normal as one JSON document")
    p.set_defaults(func=normal_command)
