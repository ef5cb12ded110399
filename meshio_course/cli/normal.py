"""`course-mesh normal`: the exact normal of an implicit or parametric surface at a point.

The lecture's two exercises: the gradient of f(x, y, z) (implicit) and dS/du x dS/dv of
S(u, v) (parametric), with limit normals at singular points.  Bad input raises
ValueError with a one-line message.
"""
from __future__ import annotations

import argparse
import sys
from typing import Any, TextIO

import numpy as np

from ..surfaces import ImplicitSurface, ParametricSurface
from .args import parse_numbers

__all__ = ["add_parser", "normal_command"]


def _v(x, unit: bool = False) -> str:
    """(a, b, c) with 6 significant digits; a unit vector's rounding noise (< 1e-12) prints as 0."""
    vals = [float(c) for c in np.ravel(x)]
    if unit:
        vals = [0.0 if abs(c) < 1e-12 else c for c in vals]
    return "(" + ", ".join(f"{c + 0.0:.6g}" for c in vals) + ")"


def normal_command(args: argparse.Namespace, out: TextIO | None = None) -> int:
    """Print the exact normal of an implicit or parametric surface at a point."""
    out = out or sys.stdout
    if (args.implicit is None) == (args.parametric is None):
        raise ValueError("give exactly one of --implicit EXPR or --parametric \"X, Y, Z\"")
    if args.implicit is not None:
        surf = ImplicitSurface(args.implicit)
        p = np.array(parse_numbers(args.at, 3, "--at for --implicit (x,y,z)"))
        f = float(surf.f(p))
        g = surf.gradient(p)
        n = surf.normal(p)
        print(f"surface: f(x, y, z) = {surf.expr}", file=out)
        print(f"point (x, y, z): {_v(p)}", file=out)
        print(f"residual f: {f + 0.0:.6g}" + ("" if abs(f) <= 1e-12 * max(1.0, float(np.abs(p).max()))
                                             else "  (not on the surface: normal of the level set f = "
                                                  f"{f:.6g})"), file=out)
        print(f"gradient: {_v(g)}", file=out)
        print(f"unit normal: {_v(n, unit=True)}", file=out)
        return 0
    ranges: dict[str, Any] = {}
    for key in ("u_range", "v_range"):
        text = getattr(args, key, None)
        if text is not None:
            ranges[key] = parse_numbers(text, 2, f"--{key.replace('_', '-')}")
    param = ParametricSurface(args.parametric, **ranges)
    u, v = parse_numbers(args.at, 2, "--at for --parametric (u,v)")
    S, su, sv = param.evaluate(u, v)
    c = np.cross(su, sv)
    n = param.normal(u, v)
    print(f"surface: S(u, v) = ({', '.join(str(e) for e in param.exprs)})", file=out)
    print(f"parameters (u, v): {_v((u, v))}", file=out)
    print(f"S: {_v(S)}", file=out)
    print(f"dS/du: {_v(su)}", file=out)
    print(f"dS/dv: {_v(sv)}", file=out)
    print(f"dS/du x dS/dv: {_v(c)}", file=out)
    ref = max(float(np.linalg.norm(su) * np.linalg.norm(sv)), param.scale ** 2)
    note = "" if np.linalg.norm(c) > 1e-10 * ref else "  (limit: dS/du x dS/dv vanishes here)"
    print(f"unit normal: {_v(n, unit=True)}{note}", file=out)
    return 0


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
    p.set_defaults(func=normal_command)
