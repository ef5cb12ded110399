"""Bicubic Bezier patches (Newell's teapot): reading the patch file and evaluating S, dS/du, dS/dv.

Patch file layout (see resources/newell_teapot.txt): `#` comments, a line "P K" (control
points, patches), P lines "x y z", K lines of 16 zero-based control-point indices.
S(u, v) = sum_i sum_j B_i(u) B_j(v) P[4i + j], u, v in [0, 1].
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

__all__ = ["read_patches", "bernstein", "evaluate", "TEAPOT_PATCHES"]

TEAPOT_PATCHES = Path(__file__).resolve().parent.parent / "resources" / "newell_teapot.txt"


def read_patches(path=TEAPOT_PATCHES) -> tuple[np.ndarray, np.ndarray]:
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


def bernstein(t) -> tuple[np.ndarray, np.ndarray]:
    """Cubic Bernstein basis and its derivative at t: two arrays of shape t.shape + (4,)."""
    t = np.asarray(t, dtype=np.float64)[..., None]
    s = 1.0 - t
    b = np.concatenate([s ** 3, 3 * t * s ** 2, 3 * t ** 2 * s, t ** 3], axis=-1)
    db = np.concatenate([-3 * s ** 2, 3 * s ** 2 - 6 * t * s, 6 * t * s - 3 * t ** 2, 3 * t ** 2],
                        axis=-1)
    return b, db


def evaluate(control: np.ndarray, u, v) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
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
