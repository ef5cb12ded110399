"""Bicubic Bezier patches (Newell's teapot): reading the patch file, evaluating S, dS/du, dS/dv,
and the one tessellator of a patch set.

Patch file layout (see resources/newell_teapot.txt): `#` comments, a line "P K" (control
points, patches), P lines "x y z", K lines of 16 zero-based control-point indices.
S(u, v) = sum_i sum_j B_i(u) B_j(v) P[4i + j], u, v in [0, 1].
"""
from __future__ import annotations

import os

import numpy as np
from numpy.typing import ArrayLike

from .mesh import weld
from .resources import TEAPOT_PATCHES

__all__ = ["read_patches", "bernstein", "evaluate", "tessellate", "TEAPOT_PATCHES"]


def read_patches(path: str | os.PathLike[str] = TEAPOT_PATCHES) -> tuple[np.ndarray, np.ndarray]:
    """Return (control_points (P, 3) float64, patches (K, 16) int64)."""
    tokens = []
    with open(path, encoding="utf-8") as f:
        for line in f:
            tokens.extend(line.split("#", 1)[0].split())
    if len(tokens) < 2:
        raise ValueError(f"{path}: empty patch file")
    n_cp, n_patch = int(tokens[0]), int(tokens[1])
    need = 2 + 3 * n_cp + 16 * n_patch
    if len(tokens) != need:
        raise ValueError(f"{path}: expected {need} tokens for {n_cp} points and {n_patch} patches, "
                         f"found {len(tokens)}")
    cp = np.array(tokens[2:2 + 3 * n_cp], dtype=np.float64).reshape(n_cp, 3)
    patches = np.array(tokens[2 + 3 * n_cp:], dtype=np.int64).reshape(n_patch, 16)
    if patches.min() < 0 or patches.max() >= n_cp:
        raise ValueError(f"{path}: control-point index out of range 0..{n_cp - 1}")
    return cp, patches


def bernstein(t: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """Cubic Bernstein basis and its derivative at t: two arrays of shape t.shape + (4,)."""
    t = np.asarray(t, dtype=np.float64)[..., None]
    s = 1.0 - t
    b = np.concatenate([s ** 3, 3 * t * s ** 2, 3 * t ** 2 * s, t ** 3], axis=-1)
    db = np.concatenate([-3 * s ** 2, 3 * s ** 2 - 6 * t * s, 6 * t * s - 3 * t ** 2, 3 * t ** 2],
                        axis=-1)
    return b, db


def evaluate(control: np.ndarray, u: ArrayLike, v: ArrayLike) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Evaluate one patch, `control` (16, 3) or (4, 4, 3) row-major, at broadcast (u, v).

    Returns S, dS/du, dS/dv, each of shape broadcast(u, v).shape + (3,).  The row
    index i goes with u and the column index j with v.
    """
    c = np.asarray(control, dtype=np.float64).reshape(4, 4, 3)
    u, v = np.broadcast_arrays(np.asarray(u, dtype=np.float64), np.asarray(v, dtype=np.float64))
    bu, dbu = bernstein(u)
    bv, dbv = bernstein(v)
    s = np.einsum("...i,...j,ijk->...k", bu, bv, c)
    su = np.einsum("...i,...j,ijk->...k", dbu, bv, c)
    sv = np.einsum("...i,...j,ijk->...k", bu, dbv, c)
    return s, su, sv


def tessellate(control: np.ndarray, patches: np.ndarray, steps: int,
               weld_tol: float = 1e-9) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Sample every patch at u, v in {0, 1/steps, ..., 1} and triangulate, welded.

    Points are emitted patch by patch with u varying fastest; a point an earlier patch
    (or row) already emitted keeps its index (equal to `weld_tol` of the model size).
    Each cell gives two triangles, wound so that their normals point along
    dS/dv x dS/du (out of the teapot); faces at collapsed rows repeat an index and are
    kept.  Returns (points, faces, exact, where): `exact` is dS/dv x dS/du at each
    point's first emission (not normalised; zero on collapsed rows) and `where` its
    (patch, u, v).
    """
    if steps < 1:
        raise ValueError(f"steps must be >= 1, got {steps}")
    t = np.linspace(0.0, 1.0, steps + 1)
    vv, uu = np.meshgrid(t, t, indexing="ij")           # u varies fastest
    uc = (t[:-1] + t[1:]) / 2
    vc, ucg = np.meshgrid(uc, uc, indexing="ij")
    samples: list[np.ndarray] = []
    exact: list[np.ndarray] = []
    centre_normals: list[np.ndarray] = []
    where: list[np.ndarray] = []
    for k, patch in enumerate(patches):
        s, su, sv = evaluate(control[patch], uu.ravel(), vv.ravel())
        samples.append(s)
        exact.append(np.cross(sv, su))
        where.append(np.stack([np.full(uu.size, float(k)), uu.ravel(), vv.ravel()], axis=1))
        _, su_c, sv_c = evaluate(control[patch], ucg.ravel(), vc.ravel())
        centre_normals.append(np.cross(sv_c, su_c))
    sampled = np.concatenate(samples)
    first, ids = weld(sampled, weld_tol)
    pts = sampled[first]
    per_patch = (steps + 1) ** 2
    faces = []
    for k in range(len(patches)):
        grid = ids[k * per_patch:(k + 1) * per_patch].reshape(steps + 1, steps + 1)  # [v, u]
        a, b = grid[:-1, :-1], grid[:-1, 1:]             # (v, u), (v, u+1)
        c, d = grid[1:, 1:], grid[1:, :-1]               # (v+1, u+1), (v+1, u)
        # the two triangles of each cell side by side, cells in emission order
        tri = np.stack([np.stack([c, d, a], -1), np.stack([a, b, c], -1)], 2).reshape(-1, 3)
        # wind outward: compare with dS/dv x dS/du at the cell centres
        e = np.cross(pts[tri[:, 1]] - pts[tri[:, 0]], pts[tri[:, 2]] - pts[tri[:, 0]])
        cell_e = e[0::2] + e[1::2]
        if np.sum(np.einsum("ij,ij->i", cell_e, centre_normals[k])) < 0:
            tri = tri[:, ::-1]
        faces.append(tri)
    return pts, np.concatenate(faces), np.concatenate(exact)[first], np.concatenate(where)[first]
