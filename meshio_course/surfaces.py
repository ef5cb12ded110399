"""Exact normals of implicit and parametric surfaces, their tessellation, and the built-ins.

Owns `ImplicitSurface` (f(x, y, z) = 0, normal = grad f / |grad f|),
`ParametricSurface` (S(u, v), normal = dS/du x dS/dv, or its opposite with
`orientation=-1`), `BezierSurface` (Newell's teapot, normal dS/dv x dS/du),
`parse` errors (`SurfaceError`), `NoNormalError`, `icosphere`, `SubdividedSphere` (Angel's
sphere by recursive subdivision of a tetrahedron), `BUILTINS` and `known_normals` (the exact
normals of a mesh that samples a known surface).
Derivatives are symbolic (sympy, loaded on first use: it is slow to load),
evaluated with NumPy; implicit surfaces are contoured with VTK's flying edges.

Singular points (one rule each):
* Parametric, dS/du x dS/dv = 0 (sphere poles, the teapot's collapsed rows):
  the limit of the unit normal, approached from inside the domain along eight
  directions at distances 1e-7 and 1e-5; when the directions disagree by more
  than 1e-2 rad (a cone point) `NoNormalError` is raised.
* Implicit, |grad f| <= 1e-12 * (|grad f| scale): `NoNormalError` (the cone's
  apex): an implicit surface gives no direction to approach a point from.
"""
from __future__ import annotations

import math
import re
from functools import cached_property

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkFiltersCore import vtkFlyingEdges3D

from . import bezier
from .teapot import COURSE_ROTATION, tessellate_teapot, to_course_frame

__all__ = ["SurfaceError", "NoNormalError", "ImplicitSurface", "ParametricSurface",
           "BezierSurface", "SubdividedSphere", "BUILTINS", "builtin", "icosphere", "known_normals"]


def _sympy():
    """sympy, imported on first use (it is slow to load)."""
    import sympy
    return sympy


class SurfaceError(ValueError):
    """A surface expression that cannot be used (one-line message)."""


class NoNormalError(ValueError):
    """The surface has no normal at the requested point (one-line message)."""


_FUNCS = ("sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh",
          "exp", "log", "sqrt", "Abs", "abs", "pi", "E", "cbrt")
_TOKEN = re.compile(r"\s*(?:(\d+\.?\d*(?:[eE][+-]?\d+)?|\.\d+(?:[eE][+-]?\d+)?)|([A-Za-z_]\w*)|"
                    r"(\*\*|[-+*/^(),]))")


def _parse(text: str, variables: tuple[str, ...], what: str):
    """Parse one expression string into sympy, allowing only numbers, operators,
    the variables and a fixed set of functions (no attribute access, no eval of names)."""
    sp = _sympy()
    from sympy.parsing.sympy_parser import convert_xor, parse_expr, standard_transformations
    if not isinstance(text, str) or not text.strip():
        raise SurfaceError(f"empty {what} expression")
    pos = 0
    s = text.strip()
    while pos < len(s):
        mt = _TOKEN.match(s, pos)
        if not mt or mt.end() == pos:
            raise SurfaceError(f"bad {what} expression {text!r}: unexpected character "
                               f"{s[pos]!r} at column {pos + 1}")
        name = mt.group(2)
        if name and name not in variables and name not in _FUNCS:
            allowed = ", ".join(variables)
            raise SurfaceError(f"bad {what} expression {text!r}: unknown name {name!r} "
                               f"(variables are {allowed})")
        pos = mt.end()
    depth = 0
    for ch in s:
        depth += (ch == "(") - (ch == ")")
        if depth < 0:
            break
    if depth:
        raise SurfaceError(f"bad {what} expression {text!r}: unbalanced parentheses")
    local = {v: sp.Symbol(v, real=True) for v in variables}
    local.update({"abs": sp.Abs, "Abs": sp.Abs, "cbrt": sp.cbrt, "E": sp.E, "pi": sp.pi})
    for fn in _FUNCS:
        local.setdefault(fn, getattr(sp, fn, None))
    try:
        expr = parse_expr(s, local_dict=local, global_dict={"Integer": sp.Integer,
                                                             "Float": sp.Float,
                                                             "Rational": sp.Rational,
                                                             "Symbol": sp.Symbol},
                          transformations=standard_transformations + (convert_xor,),
                          evaluate=True)
    except SurfaceError:
        raise
    except Exception as exc:  # sympy raises SyntaxError, TypeError, TokenError, ...
        msg = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        msg = re.sub(r"\s*\(<string>, line \d+\)", "", msg)
        raise SurfaceError(f"bad {what} expression {text!r}: {msg}") from None
    if isinstance(expr, tuple):
        raise SurfaceError(f"bad {what} expression {text!r}: expected one expression, "
                           f"found {len(expr)}")
    if not isinstance(expr, sp.Expr):
        raise SurfaceError(f"bad {what} expression {text!r}: not a numeric expression")
    return expr, [local[v] for v in variables]


def _split_components(text: str) -> list[str]:
    """Split "X, Y, Z" at top-level commas."""
    parts, depth, cur = [], 0, []
    for ch in text:
        if ch == "(":
            depth += 1
        elif ch == ")":
            depth -= 1
        if ch == "," and depth == 0:
            parts.append("".join(cur))
            cur = []
        else:
            cur.append(ch)
    parts.append("".join(cur))
    return parts


def _lambdify(syms, exprs):
    fns = [_sympy().lambdify(syms, e, modules="numpy") for e in exprs]

    def call(*args):
        args = np.broadcast_arrays(*[np.asarray(a, dtype=np.float64) for a in args])
        with np.errstate(all="ignore"):
            out = [np.broadcast_to(np.asarray(fn(*args), dtype=np.float64), args[0].shape)
                   for fn in fns]
        return np.stack(out, axis=-1)
    return call


def _unit(v, axis=-1):
    n = np.linalg.norm(v, axis=axis, keepdims=True)
    with np.errstate(all="ignore"):
        return v / n


def _fmt(p) -> str:
    return "(" + ", ".join(f"{float(c):.6g}" for c in np.ravel(p)) + ")"


# --------------------------------------------------------------------------- implicit
class ImplicitSurface:
    """f(x, y, z) = 0 with outward normal grad f / |grad f|.

    `bounds` ((x0, x1), (y0, y1), (z0, z1)) is the box `tessellate` samples.
    """

    def __init__(self, expr: str, name: str | None = None,
                 bounds=((-1.5, 1.5), (-1.5, 1.5), (-1.5, 1.5))):
        sp = _sympy()
        self.text = expr
        self.name = name or expr
        self.bounds = np.asarray(bounds, dtype=np.float64).reshape(3, 2)
        self.expr, self.symbols = _parse(expr, ("x", "y", "z"), "implicit")
        self.grad_exprs = [sp.diff(self.expr, s) for s in self.symbols]
        self._f = _lambdify(self.symbols, [self.expr])
        self._g = _lambdify(self.symbols, self.grad_exprs)

    def __repr__(self):
        return f"ImplicitSurface({self.text!r})"

    @staticmethod
    def _xyz(points):
        p = np.asarray(points, dtype=np.float64)
        if p.shape[-1] != 3:
            raise ValueError(f"points must end in a dimension of 3, got shape {p.shape}")
        return p[..., 0], p[..., 1], p[..., 2]

    def f(self, points) -> np.ndarray:
        """The residual f at `points` (..., 3)."""
        return self._f(*self._xyz(points))[..., 0]

    def gradient(self, points) -> np.ndarray:
        return self._g(*self._xyz(points))

    def normal(self, points) -> np.ndarray:
        """Unit normals at `points` (..., 3); `NoNormalError` where the gradient vanishes."""
        p = np.asarray(points, dtype=np.float64)
        g = self.gradient(p)
        gn = np.linalg.norm(g, axis=-1)
        # relative scale: a unit change of position against the size of the point
        scale = np.maximum(1.0, np.linalg.norm(p, axis=-1))
        bad = ~(gn > 1e-12 * scale) | ~np.isfinite(gn)
        if np.any(bad):
            q = p.reshape(-1, 3)[int(np.flatnonzero(bad.ravel())[0])]
            raise NoNormalError(f"no normal defined at {_fmt(q)}: the gradient of "
                                f"{self.text} is zero (or undefined) there")
        return g / gn[..., None]

    def project(self, points, iterations: int = 4) -> np.ndarray:
        """Move points onto f = 0 along the gradient (Newton steps)."""
        p = np.array(points, dtype=np.float64)
        for _ in range(iterations):
            g = self.gradient(p)
            g2 = np.einsum("...i,...i->...", g, g)
            with np.errstate(all="ignore"):
                step = np.where(g2[..., None] > 0, (self.f(p) / g2)[..., None] * g, 0.0)
            p -= step
        return p

    def tessellate(self, resolution: int = 64, project: bool = True):
        """Sample f on a resolution^3 grid over `bounds`, contour f = 0 with VTK's
        flying edges, wind faces along the gradient and (optionally) project the
        vertices onto the surface.  Returns (points, faces)."""
        n = int(resolution)
        if n < 4:
            raise ValueError("resolution must be at least 4")
        axes = [np.linspace(b[0], b[1], n) for b in self.bounds]
        Z, Y, X = np.meshgrid(axes[2], axes[1], axes[0], indexing="ij")   # x fastest
        vals = self._f(X, Y, Z)[..., 0]
        img = vtkImageData()
        img.SetDimensions(n, n, n)
        img.SetOrigin(*[a[0] for a in axes])
        img.SetSpacing(*[(a[-1] - a[0]) / (n - 1) for a in axes])
        arr = numpy_to_vtk(np.ascontiguousarray(vals.ravel()), deep=True)
        arr.SetName("f")
        img.GetPointData().SetScalars(arr)
        fe = vtkFlyingEdges3D()
        fe.SetInputData(img)
        fe.SetValue(0, 0.0)
        fe.ComputeNormalsOff()
        fe.ComputeGradientsOff()
        fe.ComputeScalarsOff()
        fe.Update()
        out = fe.GetOutput()
        pts = vtk_to_numpy(out.GetPoints().GetData()).astype(np.float64)
        faces = vtk_to_numpy(out.GetPolys().GetConnectivityArray()).astype(np.int64).reshape(-1, 3)
        if project:
            pts = self.project(pts)
        # wind along the gradient
        a, b, c = pts[faces[:, 0]], pts[faces[:, 1]], pts[faces[:, 2]]
        fn = np.cross(b - a, c - a)
        g = self.gradient((a + b + c) / 3.0)
        if np.sum(np.einsum("ij,ij->i", fn, g) < 0) > faces.shape[0] / 2:
            faces = faces[:, [0, 2, 1]]
        return pts, faces


# --------------------------------------------------------------------------- parametric
class ParametricSurface:
    """S(u, v) = (X, Y, Z); normal = orientation * dS/du x dS/dv, unit.

    `expr` is "X, Y, Z" (one string, top-level commas) or three strings;
    `u_range`, `v_range` the domain; `periodic_u/v` tell `tessellate` to wrap.
    """

    def __init__(self, expr, name: str | None = None, u_range=None, v_range=None,
                 periodic_u: bool = False, periodic_v: bool = False, orientation: int = 1):
        sp = _sympy()
        parts = _split_components(expr) if isinstance(expr, str) else list(expr)
        self.text = expr if isinstance(expr, str) else ", ".join(parts)
        if len(parts) != 3:
            raise SurfaceError(f"bad parametric expression {self.text!r}: expected 3 "
                               f"comma-separated components X, Y, Z, found {len(parts)}")
        self.name = name or self.text
        comps = []
        syms = None
        for part in parts:
            e, syms = _parse(part, ("u", "v"), "parametric")
            comps.append(e)
        self.exprs = comps
        self.symbols = syms
        u, v = syms
        self.du_exprs = [sp.diff(e, u) for e in comps]
        self.dv_exprs = [sp.diff(e, v) for e in comps]
        self._S = _lambdify(syms, comps)
        self._Su = _lambdify(syms, self.du_exprs)
        self._Sv = _lambdify(syms, self.dv_exprs)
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

    def evaluate(self, u, v):
        """(S, dS/du, dS/dv), each of shape broadcast(u, v).shape + (3,)."""
        return self._S(u, v), self._Su(u, v), self._Sv(u, v)

    def _raw_normal(self, u, v):
        _, su, sv = self.evaluate(u, v)
        return self.orientation * np.cross(su, sv), su, sv

    def normal(self, u, v) -> np.ndarray:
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
        u = np.linspace(*ur, 9)
        v = np.linspace(*vr, 9)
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
            raise NoNormalError(f"no normal defined at (u, v) = {_fmt((u0, v0))}: "
                                f"dS/du x dS/dv vanishes around it")
        allp = np.concatenate([d, got[1e-5]])
        mean = allp.mean(axis=0)
        mean /= max(np.linalg.norm(mean), 1e-300)
        spread = np.max(np.arccos(np.clip(allp @ mean, -1, 1)))
        if not spread < 1e-2:
            folded = np.all(np.abs(allp @ allp[0]) > 1 - 1e-4)
            if folded:
                raise NoNormalError(f"no normal defined at (u, v) = {_fmt((u0, v0))}: the surface "
                                    f"folds over there (the normal flips sign across it); "
                                    f"restrict the parameter range to one side")
            raise NoNormalError(f"no normal defined at (u, v) = {_fmt((u0, v0))}: the normal's "
                                f"limit depends on the direction of approach (a cone point)")
        n = d.mean(axis=0)
        return n / np.linalg.norm(n)

    def tessellate(self, nu: int, nv: int):
        """A (u, v) grid of nu x nv samples (periodic directions not repeated), two
        triangles per cell wound along the normal; rows or columns that collapse to
        one point (poles) become one vertex.  Returns (points, faces, uv)."""
        if not all(map(math.isfinite, self.u_range + self.v_range)):
            raise ValueError("tessellate needs finite u_range and v_range")
        return _grid_tessellate(self.evaluate, self.u_range, self.v_range, nu, nv,
                                self.periodic_u, self.periodic_v, self.orientation)

    def exact_normals(self, uv) -> np.ndarray:
        return self.normal(uv[:, 0], uv[:, 1])


def _grid_tessellate(evaluate, u_range, v_range, nu, nv, periodic_u, periodic_v, orientation):
    nu, nv = int(nu), int(nv)
    if nu < 2 or nv < 2:
        raise ValueError("a grid needs at least 2 samples per direction")
    u = np.linspace(u_range[0], u_range[1], nu, endpoint=not periodic_u)
    v = np.linspace(v_range[0], v_range[1], nv, endpoint=not periodic_v)
    U, V = np.meshgrid(u, v, indexing="ij")
    P = evaluate(U, V)[0]
    diag = float(np.linalg.norm(P.reshape(-1, 3).max(0) - P.reshape(-1, 3).min(0))) or 1.0
    tol = 1e-12 * diag
    row_c = np.array([np.max(np.abs(P[i] - P[i, 0])) <= tol for i in range(nu)])
    col_c = np.array([np.max(np.abs(P[:, j] - P[0, j])) <= tol for j in range(nv)])
    idx = np.full((nu, nv), -1, np.int64)
    pts, uvs = [], []
    k = 0
    for j in np.flatnonzero(col_c):          # a collapsed column: one vertex
        idx[:, j] = k
        pts.append(P[0, j][None])
        uvs.append([(u[0], v[j])])
        k += 1
    for i in range(nu):
        if row_c[i]:                          # a collapsed row (pole): one vertex
            if (idx[i] >= 0).any():
                idx[i, :] = idx[i][idx[i] >= 0][0]
                continue
            idx[i, :] = k
            pts.append(P[i, 0][None])
            uvs.append([(u[i], v[0])])
            k += 1
            continue
        new = np.flatnonzero(idx[i] < 0)
        idx[i, new] = k + np.arange(new.size)
        pts.append(P[i, new])
        uvs.append(np.stack([np.full(new.size, u[i]), v[new]], 1))
        k += new.size
    pts = np.concatenate(pts)
    uvs = np.concatenate([np.asarray(x, np.float64).reshape(-1, 2) for x in uvs])
    iu = np.arange(nu if periodic_u else nu - 1)
    iv = np.arange(nv if periodic_v else nv - 1)
    I, J = np.meshgrid(iu, iv, indexing="ij")
    I1 = (I + 1) % nu
    J1 = (J + 1) % nv
    a, b, c, d = idx[I, J], idx[I1, J], idx[I1, J1], idx[I, J1]
    t1 = np.stack([a, b, c], -1).reshape(-1, 3)
    t2 = np.stack([a, c, d], -1).reshape(-1, 3)
    faces = np.concatenate([t1, t2])
    if orientation < 0:
        faces = faces[:, [0, 2, 1]]
    keep = (faces[:, 0] != faces[:, 1]) & (faces[:, 1] != faces[:, 2]) & (faces[:, 0] != faces[:, 2])
    return pts, faces[keep], uvs


# --------------------------------------------------------------------------- teapot


class BezierSurface:
    """Newell's teapot (or any bicubic patch set): outward normal dS/dv x dS/du.

    `course=True` maps points with p' = 28.42557 R p + offset and normals with R,
    R: (x, y, z) -> (x, z, -y), the course coordinates of resources/teapot.obj.
    """

    def __init__(self, path=None, name: str = "teapot"):
        self.name = name
        self.control, self.patches = bezier.read_patches(path or bezier.TEAPOT_PATCHES)

    def evaluate(self, patch: int, u, v):
        return bezier.evaluate(self.control[self.patches[patch]], u, v)

    def normal(self, patch: int, u, v, course: bool = True) -> np.ndarray:
        """Unit normal(s) at (u, v) of `patch`; limits on collapsed rows."""
        _, su, sv = self.evaluate(patch, u, v)
        c = np.cross(sv, su)
        cn = np.linalg.norm(c, axis=-1)
        ref = np.linalg.norm(su, axis=-1) * np.linalg.norm(sv, axis=-1)
        cp = self.control[self.patches[patch]]
        scale = float(np.linalg.norm(cp.max(0) - cp.min(0)))
        with np.errstate(all="ignore"):
            n = c / cn[..., None]
        singular = ~(cn > 1e-10 * np.maximum(ref, scale ** 2))
        if np.any(singular):
            ub, vb = np.broadcast_arrays(np.asarray(u, float), np.asarray(v, float))
            n = np.array(n, copy=True).reshape(-1, 3)
            for k in np.flatnonzero(singular.ravel()):
                n[k] = self._limit(patch, float(ub.ravel()[k]), float(vb.ravel()[k]))
            n = n.reshape(c.shape)
        return n @ COURSE_ROTATION.T if course else n

    def _limit(self, patch, u0, v0):
        surf = ParametricSurface.__new__(ParametricSurface)
        surf.periodic_u = surf.periodic_v = False
        surf.u_range = surf.v_range = (0.0, 1.0)
        surf.orientation = 1
        surf._point = lambda uu, vv: np.asarray(self.evaluate(patch, uu, vv)[0], float).reshape(3)
        surf._raw_normal = lambda uu, vv: (lambda s: (np.cross(s[2], s[1]), s[1], s[2]))(
            self.evaluate(patch, uu, vv))
        return ParametricSurface.limit_normal(surf, u0, v0)

    def tessellate(self, k: int = 8, course: bool = True):
        """k x k cells per patch (`bezier.tessellate`), without the faces that collapse to a
        line.  Returns (points, faces, unit exact normals) with faces wound outward."""
        p, f, exact, where = bezier.tessellate(self.control, self.patches, int(k))
        f = f[(f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 0] != f[:, 2])]
        length = np.linalg.norm(exact, axis=1)
        n = exact / np.where(length > 0, length, 1.0)[:, None]
        for i in np.flatnonzero(length <= 1e-12 * max(float(length.max()), 1e-300)):
            n[i] = self.normal(int(where[i, 0]), where[i, 1], where[i, 2], course=False)
        if course:
            p = to_course_frame(p)
            n = n @ COURSE_ROTATION.T
        return p, f, n


# --------------------------------------------------------------------------- built-ins
def _subdivide(p, f, levels: int):
    """Split every triangle into four at its edge midpoints, pushed onto the unit sphere; shared
    edges share their midpoint.  Corner order (a, b, c) -> (a, ab, ca), (b, bc, ab), (c, ca, bc),
    (ab, bc, ca), so the winding is kept."""
    for _ in range(int(levels)):
        e = np.sort(np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]), axis=1)
        uniq, inv = np.unique(e, axis=0, return_inverse=True)
        inv = inv.ravel()
        mid = p[uniq[:, 0]] + p[uniq[:, 1]]
        mid /= np.linalg.norm(mid, axis=1, keepdims=True)
        m = f.shape[0]
        a = inv[:m] + p.shape[0]
        b = inv[m:2 * m] + p.shape[0]
        c = inv[2 * m:] + p.shape[0]
        p = np.concatenate([p, mid])
        f = np.concatenate([np.stack([f[:, 0], a, c], 1), np.stack([f[:, 1], b, a], 1),
                            np.stack([f[:, 2], c, b], 1), np.stack([a, b, c], 1)])
    return p, f


class SubdividedSphere:
    """The unit sphere by recursive subdivision of a regular tetrahedron (Angel and Shreiner):
    level k has 4 * 4^k triangles, wound outward; the exact normal at a point is the point."""

    LEVELS = range(0, 9)

    def __init__(self, name: str = "sphere (subdivided tetrahedron)"):
        self.name = name

    def tessellate(self, level: int):
        """(points on the unit sphere, outward faces) at subdivision `level` (0-8)."""
        if int(level) not in self.LEVELS:
            raise ValueError(f"subdivision level must be 0 to {self.LEVELS[-1]}, got {level!r}")
        s = math.sqrt(2.0) / 3.0
        p = np.array([[0.0, 0.0, 1.0], [0.0, 2.0 * s, -1.0 / 3.0],
                      [-math.sqrt(6.0) / 3.0, -s, -1.0 / 3.0], [math.sqrt(6.0) / 3.0, -s, -1.0 / 3.0]])
        f = np.array([[0, 1, 2], [3, 2, 1], [0, 3, 1], [0, 2, 3]], dtype=np.int64)
        return _subdivide(p, f, level)

    @staticmethod
    def normal(points) -> np.ndarray:
        p = np.asarray(points, dtype=np.float64)
        return p / np.linalg.norm(p, axis=-1, keepdims=True)


def icosphere(subdivisions: int = 3):
    """Unit icosphere: (points on the unit sphere, outward faces)."""
    t = (1 + 5 ** 0.5) / 2
    p = np.array([[-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0], [0, -1, t], [0, 1, t],
                  [0, -1, -t], [0, 1, -t], [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1]],
                 dtype=np.float64)
    f = np.array([[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9],
                  [5, 11, 4], [11, 10, 2], [10, 7, 6], [7, 1, 8], [3, 9, 4], [3, 4, 2],
                  [3, 2, 6], [3, 6, 8], [3, 8, 9], [4, 9, 5], [2, 4, 11], [6, 2, 10],
                  [8, 6, 7], [9, 8, 1]], dtype=np.int64)
    p /= np.linalg.norm(p, axis=1, keepdims=True)
    return _subdivide(p, f, subdivisions)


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


BUILTINS = {
    "sphere": lambda: ImplicitSurface("x**2 + y**2 + z**2 - 1", "sphere (implicit)"),
    "sphere-uv": _sphere_param,
    "torus": lambda R=1.0, r=0.4: ImplicitSurface(
        f"(x**2 + y**2 + z**2 + {R}**2 - {r}**2)**2 - 4*{R}**2*(x**2 + y**2)", "torus (implicit)",
        bounds=((-R - r - 0.1, R + r + 0.1),) * 2 + ((-r - 0.1, r + 0.1),)),
    "torus-uv": _torus_param,
    "ellipsoid": lambda a=1.0, b=2.0, c=3.0: ImplicitSurface(
        f"x**2/{a * a} + y**2/{b * b} + z**2/{c * c} - 1", "ellipsoid 1:2:3 (implicit)",
        bounds=((-a * 1.1, a * 1.1), (-b * 1.1, b * 1.1), (-c * 1.1, c * 1.1))),
    "ellipsoid-uv": _ellipsoid_param,
    "cone": lambda: ImplicitSurface("x**2 + y**2 - z**2", "cone (implicit)",
                                    bounds=((-1, 1), (-1, 1), (-1, 1))),
    "cone-uv": lambda: ParametricSurface("v*cos(u), v*sin(u), v", "cone (parametric)",
                                         u_range=(0, 2 * math.pi), v_range=(0, 1),
                                         periodic_u=True),
    "teapot": lambda: BezierSurface(),
    "sphere-tetra": lambda: SubdividedSphere(),
}


def builtin(name: str, **kw):
    """A built-in surface by name (see `BUILTINS`)."""
    try:
        return BUILTINS[name](**kw)
    except KeyError:
        raise SurfaceError(f"unknown surface {name!r}: expected one of "
                           f"{', '.join(BUILTINS)}") from None


def known_normals(points) -> tuple[np.ndarray | None, str]:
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
            length = np.linalg.norm(ex, axis=1, keepdims=True)
            n = np.divide(ex, length, out=np.full_like(ex, np.nan), where=length > 0)
            return n, "Bezier teapot"
        if tp.shape[0] > p.shape[0]:
            break
    return None, "no analytic surface is known for this mesh"
