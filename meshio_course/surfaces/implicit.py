"""Implicit surfaces f(x, y, z) = 0: `ImplicitSurface`, its outward normal grad f / |grad f| (a
`NoNormalError` where the gradient vanishes: an implicit surface gives no direction to approach
a point from), projection onto the surface and tessellation by VTK's flying edges."""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkFiltersCore import vtkFlyingEdges3D

from .expressions import NoNormalError, fmt, lambdify, parse_expression, sympy

__all__ = ["ImplicitSurface"]


class ImplicitSurface:
    """f(x, y, z) = 0 with outward normal grad f / |grad f|.

    `bounds` ((x0, x1), (y0, y1), (z0, z1)) is the box `tessellate` samples.
    """

    def __init__(self, expr: str, name: str | None = None,
                 bounds: ArrayLike = ((-1.5, 1.5), (-1.5, 1.5), (-1.5, 1.5))):
        sp = sympy()
        self.text = expr
        self.name = name or expr
        self.bounds = np.asarray(bounds, dtype=np.float64).reshape(3, 2)
        self.expr, self.symbols = parse_expression(expr, ("x", "y", "z"), "implicit")
        self.grad_exprs = [sp.diff(self.expr, s) for s in self.symbols]
        self._f = lambdify(self.symbols, [self.expr])
        self._g = lambdify(self.symbols, self.grad_exprs)

    def __repr__(self):
        return f"ImplicitSurface({self.text!r})"

    @staticmethod
    def _xyz(points):
        p = np.asarray(points, dtype=np.float64)
        if p.shape[-1] != 3:
            raise ValueError(f"points must end in a dimension of 3, got shape {p.shape}")
        return p[..., 0], p[..., 1], p[..., 2]

    def f(self, points: ArrayLike) -> np.ndarray:
        """The residual f at `points` (..., 3)."""
        return self._f(*self._xyz(points))[..., 0]

    def gradient(self, points: ArrayLike) -> np.ndarray:
        return self._g(*self._xyz(points))

    def normal(self, points: ArrayLike) -> np.ndarray:
        """Unit normals at `points` (..., 3); `NoNormalError` where the gradient vanishes."""
        p = np.asarray(points, dtype=np.float64)
        g = self.gradient(p)
        gn = np.linalg.norm(g, axis=-1)
        # relative scale: a unit change of position against the size of the point
        scale = np.maximum(1.0, np.linalg.norm(p, axis=-1))
        bad = ~(gn > 1e-12 * scale) | ~np.isfinite(gn)
        if np.any(bad):
            q = p.reshape(-1, 3)[int(np.flatnonzero(bad.ravel())[0])]
            raise NoNormalError(f"no normal defined at {fmt(q)}: the gradient of "
                                f"{self.text} is zero (or undefined) there")
        return g / gn[..., None]

    def project(self, points: ArrayLike, iterations: int = 4) -> np.ndarray:
        """Move points onto f = 0 along the gradient (Newton steps)."""
        p = np.array(points, dtype=np.float64)
        for _ in range(iterations):
            g = self.gradient(p)
            g2 = np.einsum("...i,...i->...", g, g)
            with np.errstate(all="ignore"):
                step = np.where(g2[..., None] > 0, (self.f(p) / g2)[..., None] * g, 0.0)
            p -= step
        return p

    def tessellate(self, resolution: int = 64, project: bool = True) -> tuple[np.ndarray, np.ndarray]:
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
