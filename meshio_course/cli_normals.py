"""`course-mesh normal` (the lecture's two exercises) and `course-mesh bench` (issue 3).

`register(subparsers)` adds both subcommands; each handler takes the parsed
args and returns an exit code.  Bad input raises ValueError with a one-line
message (cli.py prints `course-mesh: error: <msg>` and exits 2).  `BENCHES`
maps `bench WHAT` to its handler, so other benchmarks can be added to it.
"""
from __future__ import annotations

import sys

__all__ = ["register", "normal_command", "bench_command", "BENCHES", "parse_point"]


def parse_point(text: str, n: int, what: str) -> tuple[float, ...]:
    parts = [t for t in text.replace(" ", "").split(",")]
    label = what if what.startswith("--") and "(" not in what else f"--at for {what}"
    if len(parts) != n or any(not t for t in parts):
        raise ValueError(f"{label} expects {n} comma-separated numbers, got {text!r}")
    try:
        vals = tuple(float(_num(t)) for t in parts)
    except ValueError:
        raise ValueError(f"{label} expects {n} comma-separated numbers, got {text!r}") from None
    import math
    if not all(math.isfinite(v) for v in vals):
        raise ValueError(f"--at must be finite numbers, got {text!r}")
    return vals


def _num(t: str) -> float:
    """A number, or pi-multiples such as pi/2, -pi/2, 2*pi."""
    import math
    s = t.lower()
    if "pi" in s:
        s2 = s.replace("pi", "")
        sign = -1.0 if s2.startswith("-") else 1.0
        s2 = s2.lstrip("+-")
        num, _, den = s2.partition("/")
        num = num.rstrip("*") or "1"
        return sign * float(num) * math.pi / (float(den) if den else 1.0)
    return float(t)


def _v(x, unit: bool = False) -> str:
    """(a, b, c) with 6 significant digits; a unit vector's rounding noise (< 1e-12) prints as 0."""
    import numpy as np
    vals = [float(c) for c in np.ravel(x)]
    if unit:
        vals = [0.0 if abs(c) < 1e-12 else c for c in vals]
    return "(" + ", ".join(f"{c + 0.0:.6g}" for c in vals) + ")"


def normal_command(args, out=None) -> int:
    """Print the exact normal of an implicit or parametric surface at a point."""
    import numpy as np
    from .surfaces import ImplicitSurface, ParametricSurface
    out = out or sys.stdout
    if (args.implicit is None) == (args.parametric is None):
        raise ValueError("give exactly one of --implicit EXPR or --parametric \"X, Y, Z\"")
    if args.implicit is not None:
        surf = ImplicitSurface(args.implicit)
        p = np.array(parse_point(args.at, 3, "--implicit (x,y,z)"))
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
    ranges = {}
    for key in ("u_range", "v_range"):
        text = getattr(args, key, None)
        if text is not None:
            ranges[key] = parse_point(text, 2, f"--{key.replace('_', '-')}")
    surf = ParametricSurface(args.parametric, **ranges)
    u, v = parse_point(args.at, 2, "--parametric (u,v)")
    S, su, sv = surf.evaluate(u, v)
    c = np.cross(su, sv)
    n = surf.normal(u, v)
    print(f"surface: S(u, v) = ({', '.join(str(e) for e in surf.exprs)})", file=out)
    print(f"parameters (u, v): {_v((u, v))}", file=out)
    print(f"S: {_v(S)}", file=out)
    print(f"dS/du: {_v(su)}", file=out)
    print(f"dS/dv: {_v(sv)}", file=out)
    print(f"dS/du x dS/dv: {_v(c)}", file=out)
    ref = max(float(np.linalg.norm(su) * np.linalg.norm(sv)), surf.scale ** 2)
    note = "" if np.linalg.norm(c) > 1e-10 * ref else "  (limit: dS/du x dS/dv vanishes here)"
    print(f"unit normal: {_v(n, unit=True)}{note}", file=out)
    return 0


def _bench_normals(args) -> int:
    from .study import run_study
    run_study(out_dir=args.out, quick=args.quick, peers=not args.no_peers,
              log=lambda s: print(s, flush=True))
    return 0


BENCHES = {"normals": _bench_normals}


def bench_command(args) -> int:
    handler = BENCHES.get(args.what)
    if handler is None:
        raise ValueError(f"unknown benchmark {args.what!r}: expected one of {', '.join(BENCHES)}")
    return handler(args)


def register(subparsers) -> None:
    """Add `normal` and `bench` to a `course-mesh` argparse subparsers object."""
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

    b = subparsers.add_parser("bench", help="benchmarks and their charts under docs/")
    b.add_argument("what", choices=sorted(BENCHES), help="which benchmark")
    b.add_argument("--out", default="docs", help="folder for the charts and tables (default docs)")
    b.add_argument("--quick", action="store_true", help="small resolutions only (seconds)")
    b.add_argument("--no-peers", action="store_true", help="skip the peer libraries")
    b.set_defaults(func=bench_command)
