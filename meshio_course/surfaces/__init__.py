"""Exact normals of implicit and parametric surfaces, their tessellation, and the built-ins.

Owns `ImplicitSurface` (f(x, y, z) = 0, normal = grad f / |grad f|),
`ParametricSurface` (S(u, v), normal = dS/du x dS/dv, or its opposite with
`orientation=-1`), `BezierSurface` (Newell's teapot, normal dS/dv x dS/du),
`parse_expression` and its errors (`SurfaceError`), `NoNormalError`, `icosphere`,
`SubdividedSphere` (Angel's sphere by recursive subdivision of a tetrahedron), `BUILTINS` and
`known_normals` (the exact normals of a mesh that samples a known surface).
Derivatives are symbolic (sympy, loaded on first use: it is slow to load),
evaluated with NumPy; implicit surfaces are contoured with VTK's flying edges.

Singular points (one rule each):
* Parametric, dS/du x dS/dv = 0 (sphere poles, the teapot's collapsed rows):
  the limit of the unit normal, approached from inside the domain along eight
  directions at distances 1e-7 and 1e-5; when the directions disagree by more
  than 1e-2 rad (a cone point) `NoNormalError` is raised.
* Implicit, |grad f| <= 1e-12 * (|grad f| scale): `NoNormalError` (the cone's
  apex): an implicit surface gives no direction to approach a point from.

The modules: the expression strings and the errors (`expressions`), implicit surfaces
(`implicit`), parametric ones (`parametric`), Bezier patches (`patches`), grids and subdivision
meshes (`grids`), the built-ins and `known_normals` (`catalogue`).
"""
from __future__ import annotations

from .catalogue import BUILTINS, builtin, known_normals
from .expressions import NoNormalError, SurfaceError
from .grids import SubdividedSphere, icosphere
from .implicit import ImplicitSurface
from .parametric import ParametricSurface
from .patches import BezierSurface

__all__ = ["SurfaceError", "NoNormalError", "ImplicitSurface", "ParametricSurface",
           "BezierSurface", "SubdividedSphere", "BUILTINS", "builtin", "icosphere", "known_normals"]
