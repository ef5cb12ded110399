"""The built-in surfaces by name (`BUILTINS`, `builtin`), and `known_normals`: the exact normals of a
mesh that samples a known surface (a sphere, the course teapot)."""
from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from ..mesh import unit_rows
from ..teapot import tessellate_teapot
from .expressions import SurfaceError
from .grids import SubdividedSphere
from .implicit import ImplicitSurface
from .parametric import ParametricSurface
from .patches import BezierSurface

__all__ = ["BUILTINS", "builtin", "known_normals"]


def _sphere_param():
    return ParametricSurface("cos(u)*sin(v), cos(u)*cos(v), sin(u)", "sphere (parametric)",
                             u_range=(-math.pi / 2, math.pi / 2), v_range=(0, 2 * math.pi),
                             periodic_v=True)


def _torus_param(R=1.0, r=0.4):
    return ParametricSurface(f"({R} + {r}*cos(v))*cos(u), ({R} + {r}*cos(v))*sin(u), {r}*sin(v)",
                             "torus (parametric)", u_range=(0, 2 * math.pi),
                             v_range=(0, 2 * math.pi), periodic_u=True, periodic_v=True)


def _ellipsoid_param(a=1.0, b=2.0, c=3.0):
    return ParametricSurface(f"{a}*cos(u)*sin(v), {b}*cos(u)*cos(v), {c}*sin(u)",
                             "ellipsoid 1:2:3 (parametric)", u_range=(-math.pi / 2, math.pi / 2),
                             v_range=(0, 2 * math.pi), periodic_v=True)


def _torus(R=1.0, r=0.4):
    return ImplicitSurface(
        f"(x**2 + y**2 + z**2 + {R}**2 - {r}**2)**2 - 4*{R}**2*(x**2 + y**2)", "torus (implicit)",
        bounds=((-R - r - 0.1, R + r + 0.1),) * 2 + ((-r - 0.1, r + 0.1),))


def _ellipsoid(a=1.0, b=2.0, c=3.0):
    return ImplicitSurface(
        f"x**2/{a * a} + y**2/{b * b} + z**2/{c * c} - 1", "ellipsoid 1:2:3 (implicit)",
        bounds=((-a * 1.1, a * 1.1), (-b * 1.1, b * 1.1), (-c * 1.1, c * 1.1)))


BUILTINS: dict[str, Callable[..., Any]] = {
    "sphere": lambda: ImplicitSurface("x**2 + y**2 + z**2 - 1", "sphere (implicit)"),
    "sphere-uv": _sphere_param,
    "torus": _torus,
    "torus-uv": _torus_param,
    "ellipsoid": _ellipsoid,
    "ellipsoid-uv": _ellipsoid_param,
    "cone": lambda: ImplicitSurface("x**2 + y**2 - z**2", "cone (implicit)",
                                    bounds=((-1, 1), (-1, 1), (-1, 1))),
    "cone-uv": lambda: ParametricSurface("v*cos(u), v*sin(u), v", "cone (parametric)",
                                         u_range=(0, 2 * math.pi), v_range=(0, 1),
                                         periodic_u=True),
    "teapot": lambda: BezierSurface(),
    "sphere-tetra": lambda: SubdividedSphere(),
}


def builtin(name: str, **kw: float) -> ImplicitSurface | ParametricSurface | BezierSurface | SubdividedSphere:
    """A built-in surface by name (see `BUILTINS`)."""
    try:
        return BUILTINS[name](**kw)
    except KeyError:
        raise SurfaceError(f"unknown surface {name!r}: expected one of "
                           f"{', '.join(BUILTINS)}") from None


def known_normals(points: ArrayLike) -> tuple[np.ndarray | None, str]:
    """Exact unit normals at a mesh's vertices where the surface is known, else (None, why).

    Known: a sphere (every point at the same distance from the box centre, to 1e-3)
    and the course teapot (the points of a Bezier tessellation `tessellate_teapot(steps)`
    for small steps, normals from the patches' derivatives; NaN on the collapsed rows).
    """
    p = np.asarray(points, dtype=np.float64)
    lo, hi = p.min(axis=0), p.max(axis=0)
    c = (lo + hi) / 2
    r = np.linalg.norm(p - c, axis=1)
    if r.mean() > 0 and r.std() / r.mean() < 1e-3:
        return (p - c) / r[:, None], "sphere"
    for steps in (4, 3, 5, 6, 8):
        tp, _, ex = tessellate_teapot(steps)
        if tp.shape == p.shape and np.allclose(tp, p, atol=1e-3 * float(np.ptp(p))):
            return unit_rows(ex, fallback=(np.nan, np.nan, np.nan)), "Bezier teapot"
        if tp.shape[0] > p.shape[0]:
            break
    return None, "no analytic surface is known for this mesh"
