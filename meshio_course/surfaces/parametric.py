"""Parametric surfaces S(u, v): `ParametricSurface`, its normal dS/du x dS/dv (or the opposite), the
limit normal at singular points (poles, collapsed rows: approached from inside the domain along
eight directions at 1e-7 and 1e-5, a `NoNormalError` when they disagree by more than 1e-2 rad)."""
from __future__ import annotations

import math
from collections.abc import Sequence
from functools import cached_property
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from .expressions import NoNormalError, SurfaceError, fmt, lambdify, parse_expression, split_components, sympy
from .grids import grid_tessellate

__all__ = ["ParametricSurface"]


class ParametricSurface:
    """S(u, v) = (X, Y, Z); normal = orientation * dS/du x dS/dv, unit.

    `expr` is "X, Y, Z" (one string, top-level commas) or three strings;
    `u_range`, `v_range` the domain; `periodic_u/v` tell `tessellate` to wrap.
    """

    def __init__(self, expr: str | Sequence[str], name: str | None = None,
                 u_range: tuple[float, float] | None = None, v_range: tuple[float, float] | None = None,
                 periodic_u: bool = False, periodic_v: bool = False, orientation: int = 1):
        sp = sympy()
        parts = split_components(expr) if isinstance(expr, str) else list(expr)
        self.text = expr if isinstance(expr, str) else ", ".join(parts)
        if len(parts) != 3:
            raise SurfaceError(f"bad parametric expression {self.text!r}: expected 3 "
                               f"comma-separated components X, Y, Z, found {len(parts)}")
        self.name = name or self.text
        comps: list[Any] = []
        syms: list[Any] = []
        for part in parts:
            e, syms = parse_expression(part, ("u", "v"), "parametric")
            comps.append(e)
        self.exprs = comps
        self.symbols = syms
        u, v = syms
        self.du_exprs = [sp.diff(e, u) for e in comps]
        self.dv_exprs = [sp.diff(e, v) for e in comps]
        self._S = lambdify(syms, comps)
        self._Su = lambdify(syms, self.du_exprs)
        self._Sv = lambdify(syms, self.dv_exprs)
        inf = (-math.inf, math.inf)
        self.u_range = tuple(float(x) for x in (u_range if u_range is not None else inf))
        self.v_range = tuple(float(x) for x in (v_range if v_range is not None else inf))
        for r in (self.u_range, self.v_range):
            if len(r) != 2 or not r[0] < r[1]:
                raise SurfaceError(f"a parameter range must be (low, high) with low < high, got {r}")
        self.periodic_u = periodic_u
        self.periodic_v = periodic_v
        self.orientation = 1 if orientation >= 0 else -1

    def __repr__(self):
        return f"ParametricSurface({self.text!r})"

    def evaluate(self, u: ArrayLike, v: ArrayLike) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(S, dS/du, dS/dv), each of shape broadcast(u, v).shape + (3,)."""
        return self._S(u, v), self._Su(u, v), self._Sv(u, v)

    def _raw_normal(self, u, v):
        _, su, sv = self.evaluate(u, v)
        return self.orientation * np.cross(su, sv), su, sv

    def normal(self, u: ArrayLike, v: ArrayLike) -> np.ndarray:
        """Unit normals at (u, v); limit normals at singular points, else `NoNormalError`."""
        c, su, sv = self._raw_normal(u, v)
        cn = np.linalg.norm(c, axis=-1)
        ref = np.linalg.norm(su, axis=-1) * np.linalg.norm(sv, axis=-1)
        with np.errstate(all="ignore"):
            n = c / cn[..., None]
        singular = ~(cn > 1e-10 * np.maximum(ref, self.scale ** 2)) | ~np.isfinite(cn)
        if np.any(singular):
            ub, vb = np.broadcast_arrays(np.asarray(u, float), np.asarray(v, float))
            n = np.array(n, copy=True)
            flat = n.reshape(-1, 3)
            for k in np.flatnonzero(singular.ravel()):
                flat[k] = self.limit_normal(float(ub.ravel()[k]), float(vb.ravel()[k]))
            n = flat.reshape(n.shape)
        return n

    @cached_property
    def scale(self) -> float:
        """Typical size of a partial derivative: the surface's extent over the domain's."""
        ur = self.u_range if all(map(math.isfinite, self.u_range)) else (-1.0, 1.0)
        vr = self.v_range if all(map(math.isfinite, self.v_range)) else (-1.0, 1.0)
        u = np.linspace(ur[0], ur[1], 9)
        v = np.linspace(vr[0], vr[1], 9)
        U, V = np.meshgrid(u, v, indexing="ij")
        P = self._S(U, V).reshape(-1, 3)
        P = P[np.all(np.isfinite(P), axis=1)]
        ext = float(np.linalg.norm(P.max(0) - P.min(0))) if len(P) else 0.0
        dom = max(ur[1] - ur[0], vr[1] - vr[0], 1e-300)
        return ext / dom if ext > 0 else 1.0

    def _point(self, u, v):
        return np.asarray(self._S(u, v), np.float64).reshape(3)

    def _inside(self, u, v):
        ok = True
        if not self.periodic_u:
            ok = self.u_range[0] <= u <= self.u_range[1]
        if not self.periodic_v:
            ok = ok and self.v_range[0] <= v <= self.v_range[1]
        return ok

    def limit_normal(self, u0: float, v0: float) -> np.ndarray:
        """The limit of the unit normal at a singular (u0, v0), see the module rules."""
        # A point on a collapsed row or column (S constant along it: a pole, the
        # cone's apex) is approached from every point of that row: sample along it.
        s0 = self._point(u0, v0)
        size = max(1.0, float(np.max(np.abs(s0))))
        bases = [(u0, v0)]
        for along_v in (True, False):
            lo, hi = self.v_range if along_v else self.u_range
            x0 = v0 if along_v else u0
            lo = lo if math.isfinite(lo) else x0 - 3.0
            hi = hi if math.isfinite(hi) else x0 + 3.0
            ks = np.linspace(lo, hi, 17)
            pts = [self._point(u0, k) if along_v else self._point(k, v0) for k in ks]
            if all(np.max(np.abs(q - s0)) <= 1e-12 * size for q in pts):
                bases += [(u0, k) if along_v else (k, v0) for k in ks]
        def unit_at(uu, vv):
            if not self._inside(uu, vv):
                return None
            c, su, sv = self._raw_normal(uu, vv)
            cn = float(np.linalg.norm(c))
            if cn > 1e-14 * float(np.linalg.norm(su) * np.linalg.norm(sv)) and np.isfinite(cn):
                return c / cn
            return None

        got = {}
        for t in (1e-7, 1e-5):
            dirs = []
            for (ub, vb) in bases:
                for k in range(8):
                    th = 2 * math.pi * (k + 0.5) / 8
                    ct, st = math.cos(th), math.sin(th)
                    d1 = unit_at(ub + t * ct, vb + t * st)
                    d2 = unit_at(ub + 2 * t * ct, vb + 2 * t * st)
                    if d1 is None or d2 is None:
                        continue
                    d = 2 * d1 - d2               # Richardson: cancels the O(t) term
                    dirs.append(d / np.linalg.norm(d))
            got[t] = np.array(dirs)
        d = got[1e-7]
        if d.shape[0] == 0 or got[1e-5].shape[0] == 0:
            raise NoNormalError(f"no normal defined at (u, v) = {fmt((u0, v0))}: "
                                f"dS/du x dS/dv vanishes around it")
        allp = np.concatenate([d, got[1e-5]])
        mean = allp.mean(axis=0)
        mean /= max(np.linalg.norm(mean), 1e-300)
        spread = np.max(np.arccos(np.clip(allp @ mean, -1, 1)))
        if not spread < 1e-2:
            folded = np.all(np.abs(allp @ allp[0]) > 1 - 1e-4)
            if folded:
                raise NoNormalError(f"no normal defined at (u, v) = {fmt((u0, v0))}: the surface "
                                    f"folds over there (the normal flips sign across it); "
                                    f"restrict the parameter range to one side")
            raise NoNormalError(f"no normal defined at (u, v) = {fmt((u0, v0))}: the normal's "
                                f"limit depends on the direction of approach (a cone point)")
        n = d.mean(axis=0)
        return n / np.linalg.norm(n)

    def tessellate(self, nu: int, nv: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """A (u, v) grid of nu x nv samples (periodic directions not repeated), two
        triangles per cell wound along the normal; rows or columns that collapse to
        one point (poles) become one vertex.  Returns (points, faces, uv)."""
        if not all(map(math.isfinite, self.u_range + self.v_range)):
            raise ValueError("tessellate needs finite u_range and v_range")
        return grid_tessellate(self.evaluate, self.u_range, self.v_range, nu, nv,
                                self.periodic_u, self.periodic_v, self.orientation)

    def exact_normals(self, uv: np.ndarray) -> np.ndarray:
        return self.normal(uv[:, 0], uv[:, 1])
