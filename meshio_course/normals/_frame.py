"""Input checks and the mesh frame of the compiled normals kernels: the arrays taken in
(`_prepare`), the bounding box and its power-of-two scale (`_frame`, `_exponent`), the vertex
status codes (the face status codes are `_numpy`'s), and the isolated vertices' radial normal
(`_fix_isolated`)."""
from __future__ import annotations

import math

import numpy as np

from ..jit import njit
from ._numpy import box_scale, radial, sample

# vertex status codes
VERT_OK, VERT_ISOLATED, VERT_CANCELLED = 0, 1, 2


def _prepare(points, faces, check_faces=True):
    p = np.asarray(points)
    if p.ndim != 2 or p.shape[1] != 3:
        raise ValueError(f"points must have shape (n, 3), got {p.shape}")
    if not np.issubdtype(p.dtype, np.number):
        raise ValueError(f"points must be numeric, got dtype {p.dtype}")
    p = np.ascontiguousarray(p, dtype=np.float64)
    f = np.asarray(faces)
    if f.size == 0:
        f = f.reshape(0, 3)
    if f.ndim != 2 or f.shape[1] != 3:
        raise ValueError(f"faces must have shape (m, 3), got {f.shape}")
    if f.dtype.kind not in "iu":
        if f.dtype.kind == "f" and np.all(f == np.round(f)):
            f = f.astype(np.int64)
        else:
            raise ValueError(f"faces must hold integer indices, got dtype {f.dtype}")
    f = np.ascontiguousarray(f, dtype=np.int64)
    if check_faces:
        bad_face = _check_faces(f, p.shape[0])
        if bad_face >= 0:
            _raise_range(f, p.shape[0], bad_face)
    return p, f


def _raise_range(f, n, bad_face):
    found = [int(x) for x in f[bad_face] if not 0 <= x < n][0]
    raise ValueError(f"face {bad_face} index out of range: found {found}, expected 0..{n - 1}")


@njit(cache=True, nogil=True)
def _check_faces(f, n):
    """The first face with an index out of 0..n-1, or -1."""
    for t in range(f.shape[0]):
        if not (0 <= f[t, 0] < n and 0 <= f[t, 1] < n and 0 <= f[t, 2] < n):
            return t
    return -1




@njit(cache=True, inline="always")
def _extent(p, step):
    """(x0, y0, z0, x1, y1, z1, finite) of every `step`-th point: the box of those points, and
    whether they are all finite (a NaN or an infinity turns the running x * 0 into NaN)."""
    x0 = y0 = z0 = np.inf
    x1 = y1 = z1 = -np.inf
    check = 0.0
    for i in range(0, p.shape[0], step):
        x = p[i, 0]
        y = p[i, 1]
        z = p[i, 2]
        check += x * 0.0 + y * 0.0 + z * 0.0
        x0 = min(x0, x)
        x1 = max(x1, x)
        y0 = min(y0, y)
        y1 = max(y1, y)
        z0 = min(z0, z)
        z1 = max(z1, z)
    return x0, y0, z0, x1, y1, z1, check == 0.0


@njit(cache=True, nogil=True)
def _bbox(p):
    """(lo, hi, first non-finite point or -1) in one pass (only where a point is not finite is
    the bad one looked for)."""
    x0, y0, z0, x1, y1, z1, finite = _extent(p, 1)
    bad = -1
    if not finite:
        for i in range(p.shape[0]):
            if not (math.isfinite(p[i, 0]) and math.isfinite(p[i, 1]) and math.isfinite(p[i, 2])):
                bad = i
                break
    return np.array([x0, y0, z0]), np.array([x1, y1, z1]), bad


def _frame(p):
    """(centre, s): the bounding box's centre and an exact power of two s that takes its largest
    side into [0.5, 1) (clamped to 2**-1022 .. 2**1023: a subnormal mesh then still has edges
    far from underflow).  Taken over every point and in halves, so no box overflows.  Raises
    ValueError for a non-finite point."""
    if p.shape[0] == 0:
        return np.zeros(3), 1.0
    lo, hi, bad = _bbox(p)
    if bad >= 0:
        raise ValueError(f"points must be finite: point {bad} is {p[bad].tolist()}")
    centre = lo * 0.5 + hi * 0.5
    half = float(np.max(hi * 0.5 - lo * 0.5))
    if not half > 0:
        return centre, 1.0
    return centre, math.ldexp(1.0, min(1023, max(-1022, -math.frexp(half)[1] - 1)))


def _fix_isolated(p, out, vstatus):
    """Isolated vertices: the unit vector from the bounding-box centre, +z on the centre."""
    iso = np.flatnonzero(vstatus == VERT_ISOLATED)
    if iso.size == 0:
        return
    centre, _ = _frame(p)
    out[iso] = radial(p[iso], centre)


_box_scale = njit(cache=True, inline="always")(box_scale)
_sample = njit(cache=True, inline="always")(sample)


@njit(cache=True, nogil=True)
def _scale(p):
    """`_numpy.scale_of` in one compiled pass: the same sample, the same `box_scale`, the same
    bits, without NumPy's cost per call (docs/normals.md, "What a call costs besides the sums")."""
    n = p.shape[0]
    if n == 0:
        return 1.0
    x0, y0, z0, x1, y1, z1, finite = _extent(p, _sample(n))
    return _box_scale(x0, y0, z0, x1, y1, z1) if finite else 1.0


def _exponent(s: float) -> int:
    """k for the power of two s = 2**k."""
    return math.frexp(s)[1] - 1
