"""Meshes by construction: a (u, v) grid of samples welded at poles and seams (`grid_tessellate`),
triangles split into four at their edge midpoints on the unit sphere (`subdivide`), and the two
spheres built that way (`icosphere`, `SubdividedSphere`)."""
from __future__ import annotations

import math
from collections.abc import Callable, Sequence

import numpy as np
from numpy.typing import ArrayLike

from ..mesh import unit_rows

__all__ = ["grid_tessellate", "subdivide", "icosphere", "SubdividedSphere"]


def grid_tessellate(evaluate: Callable[..., tuple[np.ndarray, ...]], u_range: Sequence[float],
                    v_range: Sequence[float], nu: int, nv: int, periodic_u: bool, periodic_v: bool,
                    orientation: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(points, faces, uv) of `evaluate` (S(u, v) first of what it returns) sampled on nu x nv
    points (periodic directions not repeated), two triangles a cell wound along `orientation`;
    rows or columns that collapse to one point become one vertex (`ParametricSurface.tessellate`)."""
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
    pts: list[np.ndarray] = []
    uvs: list[ArrayLike] = []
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
    points = np.concatenate(pts)
    uv = np.concatenate([np.asarray(x, np.float64).reshape(-1, 2) for x in uvs])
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
    return points, faces[keep], uv


def subdivide(p: np.ndarray, f: np.ndarray, levels: int) -> tuple[np.ndarray, np.ndarray]:
    """Split every triangle into four at its edge midpoints, pushed onto the unit sphere; shared
    edges share their midpoint.  Corner order (a, b, c) -> (a, ab, ca), (b, bc, ab), (c, ca, bc),
    (ab, bc, ca), so the winding is kept."""
    for _ in range(int(levels)):
        e = np.sort(np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]), axis=1)
        uniq, inv = np.unique(e, axis=0, return_inverse=True)
        inv = inv.ravel()
        mid = p[uniq[:, 0]] + p[uniq[:, 1]]
        mid = unit_rows(mid)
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

    def tessellate(self, level: int) -> tuple[np.ndarray, np.ndarray]:
        """(points on the unit sphere, outward faces) at subdivision `level` (0-8)."""
        if int(level) not in self.LEVELS:
            raise ValueError(f"subdivision level must be 0 to {self.LEVELS[-1]}, got {level!r}")
        s = math.sqrt(2.0) / 3.0
        p = np.array([[0.0, 0.0, 1.0], [0.0, 2.0 * s, -1.0 / 3.0],
                      [-math.sqrt(6.0) / 3.0, -s, -1.0 / 3.0], [math.sqrt(6.0) / 3.0, -s, -1.0 / 3.0]])
        f = np.array([[0, 1, 2], [3, 2, 1], [0, 3, 1], [0, 2, 3]], dtype=np.int64)
        return subdivide(p, f, level)

    @staticmethod
    def normal(points: ArrayLike) -> np.ndarray:
        p = np.asarray(points, dtype=np.float64)
        return unit_rows(p)


def icosphere(subdivisions: int = 3) -> tuple[np.ndarray, np.ndarray]:
    """Unit icosphere: (points on the unit sphere, outward faces)."""
    t = (1 + 5 ** 0.5) / 2
    p = np.array([[-1, t, 0], [1, t, 0], [-1, -t, 0], [1, -t, 0], [0, -1, t], [0, 1, t],
                  [0, -1, -t], [0, 1, -t], [t, 0, -1], [t, 0, 1], [-t, 0, -1], [-t, 0, 1]],
                 dtype=np.float64)
    f = np.array([[0, 11, 5], [0, 5, 1], [0, 1, 7], [0, 7, 10], [0, 10, 11], [1, 5, 9],
                  [5, 11, 4], [11, 10, 2], [10, 7, 6], [7, 1, 8], [3, 9, 4], [3, 4, 2],
                  [3, 2, 6], [3, 6, 8], [3, 8, 9], [4, 9, 5], [2, 4, 11], [6, 2, 10],
                  [8, 6, 7], [9, 8, 1]], dtype=np.int64)
    return subdivide(unit_rows(p), f, subdivisions)
