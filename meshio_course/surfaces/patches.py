"""Bicubic Bezier patches as an exact surface: `BezierSurface` (Newell's teapot by default), its
outward normal dS/dv x dS/du, the limit normal on collapsed rows, and its tessellation; `course=True`
maps into the course teapot's coordinates.  The patch arithmetic is `meshio_course.bezier`."""
from __future__ import annotations

import os

import numpy as np
from numpy.typing import ArrayLike

from .. import bezier
from ..mesh import unit_rows
from ..teapot import COURSE_ROTATION, to_course_frame
from .parametric import ParametricSurface

__all__ = ["BezierSurface"]


class BezierSurface:
    """Newell's teapot (or any bicubic patch set): outward normal dS/dv x dS/du.

    `course=True` maps points with p' = 28.42557 R p + offset and normals with R,
    R: (x, y, z) -> (x, z, -y), the course coordinates of resources/teapot.obj.
    """

    def __init__(self, path: str | os.PathLike | None = None, name: str = "teapot"):
        self.name = name
        self.control, self.patches = bezier.read_patches(path or bezier.TEAPOT_PATCHES)

    def evaluate(self, patch: int, u: ArrayLike, v: ArrayLike) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        return bezier.evaluate(self.control[self.patches[patch]], u, v)

    def normal(self, patch: int, u: ArrayLike, v: ArrayLike, course: bool = True) -> np.ndarray:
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

    def tessellate(self, k: int = 8, course: bool = True) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """k x k cells per patch (`bezier.tessellate`), without the faces that collapse to a
        line.  Returns (points, faces, unit exact normals) with faces wound outward."""
        p, f, exact, where = bezier.tessellate(self.control, self.patches, int(k))
        f = f[(f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 0] != f[:, 2])]
        length = np.linalg.norm(exact, axis=1)
        n = unit_rows(exact, fallback=(0.0, 0.0, 0.0))
        for i in np.flatnonzero(length <= 1e-12 * max(float(length.max()), 1e-300)):
            n[i] = self.normal(int(where[i, 0]), where[i, 1], where[i, 2], course=False)
        if course:
            p = to_course_frame(p)
            n = n @ COURSE_ROTATION.T
        return p, f, n
