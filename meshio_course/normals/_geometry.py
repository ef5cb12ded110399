"""One face's shape in the mesh frame, or in a frame of its own where the mesh frame would under-
or overflow: `_shape` (e1 x e2, its length, squared edges, corner dot products), `_geometry`
(plain or scaled), and the per-face kernels built on it (`_face_status`, `_face_normals_kernel`)."""
from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

from ..jit import njit
from ._frame import _exponent, _frame, _prepare
from ._numpy import DEGENERATE_TOL, FACE_DEGENERATE, FACE_REPEATED

# Faces whose squared edges (in the frame of `_frame`) sum to between these bounds take the plain
# path: there even a sliver at the degenerate limit has a cross product whose square neither
# under- nor overflows.  The others (faces 1e-60 of the mesh's size or smaller, edges that
# overflowed) are computed in a frame of their own (`_geometry_scaled`), in a second pass.
_SAFE_LO, _SAFE_HI = 2.0 ** -400, 2.0 ** 400


@njit(cache=True, inline="always")
def _shape(ax, ay, az, bx, by, bz):
    """The face's e1 x e2, its length, squared edge lengths, corner dot products, and whether
    it has area, from its edge vectors e1 = (ax, ay, az), e2 = (bx, by, bz)."""
    cx = ay * bz - az * by
    cy = az * bx - ax * bz
    cz = ax * by - ay * bx
    cn = math.sqrt(cx * cx + cy * cy + cz * cz)
    l01 = ax * ax + ay * ay + az * az
    l02 = bx * bx + by * by + bz * bz
    dx = bx - ax
    dy = by - ay
    dz = bz - az
    l12 = dx * dx + dy * dy + dz * dz
    d0 = ax * bx + ay * by + az * bz                 # e01 . e02, corner 0
    d1 = -(ax * dx + ay * dy + az * dz)              # e10 . e12, corner 1
    # zero area, relative to the edges (a repeated index gives cn = 0 exactly)
    ok = cn > DEGENERATE_TOL * (l01 + l02)
    return ok, cx, cy, cz, cn, l01, l02, l12, d0, d1


@njit(cache=True)
def _geometry_scaled(p, i, j, k, es, mode):
    """`_geometry` of a face in a frame of its own: its edges (halved where the difference of two
    huge coordinates overflows) scaled by the power of two that takes the longest near 1; the
    last value is the factor its weights are corrected by (`_frame_factor`)."""
    ax = p[j, 0] - p[i, 0]
    ay = p[j, 1] - p[i, 1]
    az = p[j, 2] - p[i, 2]
    bx = p[k, 0] - p[i, 0]
    by = p[k, 1] - p[i, 1]
    bz = p[k, 2] - p[i, 2]
    half = 0
    if not (math.isfinite(ax) and math.isfinite(ay) and math.isfinite(az) and math.isfinite(bx)
            and math.isfinite(by) and math.isfinite(bz)):
        ax = p[j, 0] * 0.5 - p[i, 0] * 0.5
        ay = p[j, 1] * 0.5 - p[i, 1] * 0.5
        az = p[j, 2] * 0.5 - p[i, 2] * 0.5
        bx = p[k, 0] * 0.5 - p[i, 0] * 0.5
        by = p[k, 1] * 0.5 - p[i, 1] * 0.5
        bz = p[k, 2] * 0.5 - p[i, 2] * 0.5
        half = 1
    m = max(abs(ax), abs(ay), abs(az), abs(bx), abs(by), abs(bz))
    et = 0
    if m > 0.0 and math.isfinite(m):               # else a point repeated: no area below
        et = -math.frexp(m)[1]
        ax = math.ldexp(ax, et)
        ay = math.ldexp(ay, et)
        az = math.ldexp(az, et)
        bx = math.ldexp(bx, et)
        by = math.ldexp(by, et)
        bz = math.ldexp(bz, et)
    ok, cx, cy, cz, cn, l01, l02, l12, d0, d1 = _shape(ax, ay, az, bx, by, bz)
    # the scaled edges times 2**u are the edges in the mesh frame (scale 2**es)
    return ok, cx, cy, cz, cn, l01, l02, l12, d0, d1, _frame_factor(mode, es + half - et)


@njit(cache=True, inline="always")
def _frame_factor(mode, u):
    """What a face's weights are multiplied by when its shape was taken with edges 2**-u of
    their size in the mesh frame: area weights go as edge**2, max weights as edge**-2,
    constant and angle weights not at all.  Clamped, so that no weight overflows."""
    if mode == 1:
        return math.ldexp(1.0, max(-1074, 2 * u))
    if mode == 3:
        return math.ldexp(1.0, min(960, -2 * u))
    return 1.0


@njit(cache=True, inline="always")
def _size(ax, ay, az, bx, by, bz):
    """|e1|^2 + |e2|^2, the one expression every loop sorts faces by (`_SAFE_LO`, `_SAFE_HI`)."""
    return ax * ax + ay * ay + az * az + bx * bx + by * by + bz * bz


@njit(cache=True, inline="always")
def _edges(p, i, j, k, s):
    return ((p[j, 0] - p[i, 0]) * s, (p[j, 1] - p[i, 1]) * s, (p[j, 2] - p[i, 2]) * s,
            (p[k, 0] - p[i, 0]) * s, (p[k, 1] - p[i, 1]) * s, (p[k, 2] - p[i, 2]) * s)


@njit(cache=True, inline="always")
def _geometry(p, i, j, k, s, es, mode):
    """`_shape` of face (i, j, k) from its edges scaled by s = 2**es, and the factor its weights
    take (1), or `_geometry_scaled` for a face off the plain path.  (The accumulation loops
    spell this out and leave the scaled faces to a pass of their own: faster code.)"""
    ax, ay, az, bx, by, bz = _edges(p, i, j, k, s)
    g = 1.0
    if _SAFE_LO < _size(ax, ay, az, bx, by, bz) < _SAFE_HI:
        ok, cx, cy, cz, cn, l01, l02, l12, d0, d1 = _shape(ax, ay, az, bx, by, bz)
    else:
        ok, cx, cy, cz, cn, l01, l02, l12, d0, d1, g = _geometry_scaled(p, i, j, k, es, mode)
    return ok, cx, cy, cz, cn, l01, l02, l12, d0, d1, g


@njit(cache=True)
def _face_status(p, faces, s, es):
    m = faces.shape[0]
    status = np.zeros(m, np.uint8)
    for f in range(m):
        i = faces[f, 0]
        j = faces[f, 1]
        k = faces[f, 2]
        if i == j or j == k or i == k:
            status[f] = FACE_REPEATED
            continue
        ok, cx, cy, cz, cn, l01, l02, l12, d0, d1, g = _geometry(p, i, j, k, s, es, 0)
        if not ok:
            status[f] = FACE_DEGENERATE
    return status


@njit(cache=True)
def _face_normals_kernel(p, faces, s, es):
    m = faces.shape[0]
    out = np.zeros((m, 3), np.float64)
    for f in range(m):
        ok, cx, cy, cz, cn, l01, l02, l12, d0, d1, g = _geometry(p, faces[f, 0], faces[f, 1],
                                                                 faces[f, 2], s, es, 0)
        if ok:
            out[f, 0] = cx / cn
            out[f, 1] = cy / cn
            out[f, 2] = cz / cn
    return out


def face_normals(points: ArrayLike, faces: ArrayLike) -> np.ndarray:
    """Unit face normals (m, 3), (0, 0, 0) for a degenerate face (`meshio_course.normals`)."""
    p, f = _prepare(points, faces)
    _, s = _frame(p)
    return _face_normals_kernel(p, f, s, _exponent(s))
