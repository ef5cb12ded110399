"""The compiled normals kernels behind `meshio_course.normals`: the four weightings, face and
vertex normals, orientation and crease splitting.

Everything numba-compiled lives here, compiled once and cached on disk (`cache=True`);
the package's public functions (with their documentation) call in.  The weightings are
`_w_constant`, `_w_area`, `_w_angle` and `_w_max`: each gives the three corner weights
of one face from its edge vectors, and the face adds w_c * (e1 x e2) at corner c.
"""
from __future__ import annotations

import itertools
import math
import os
import threading
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np
from numba import njit

from ._numpy import CANCEL_TOL, DEGENERATE_TOL, radial, scale_of
from .reports import WEIGHTINGS, NormalsReport, OrientReport, edge_census, edges_sorted

_BLOCK = 65536           # faces per work item of the parallel path
_VBLOCK = 65536          # vertices per work item of its reduction

# face status codes
FACE_OK, FACE_DEGENERATE, FACE_REPEATED = 0, 1, 2
# vertex status codes
VERT_OK, VERT_ISOLATED, VERT_CANCELLED = 0, 1, 2


# --------------------------------------------------------------------------- input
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




@njit(cache=True, nogil=True)
def _bbox(p):
    """(lo, hi, first non-finite point or -1) in one pass (a NaN or an infinity turns the
    running x * 0 into NaN; only then is the bad point looked for)."""
    x0 = y0 = z0 = np.inf
    x1 = y1 = z1 = -np.inf
    check = 0.0
    for i in range(p.shape[0]):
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
    bad = -1
    if check != 0.0:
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


# --------------------------------------------------------------------------- kernels
# The corner weights of one face, given |e1 x e2| (cn), the squared edge lengths and
# the two corner dot products; the face's contribution at corner c is w_c * (e1 x e2).
@njit(cache=True, inline="always")
def _w_constant(cn, l01, l02, l12, d0, d1):
    w = 1.0 / cn
    return w, w, w


@njit(cache=True, inline="always")
def _w_area(cn, l01, l02, l12, d0, d1):
    return 1.0, 1.0, 1.0


# atan on [0, 1]: Cephes' rational approximation (range reduced at 0.66 through
# pi/4), within 2 ulp of math.atan; about twice as fast as libm's atan2 here.
_AP = (-8.750608600031904122785e-1, -1.615753718733365076637e1, -7.500855792314704667340e1,
       -1.228866684490136173410e2, -6.485021904942025371773e1)
_AQ = (2.485846490142306297962e1, 1.650270098316988542046e2, 4.328810604912902668951e2,
       4.853903996359136964868e2, 1.945506571482613964425e2)
_MOREBITS = 6.123233995736765886130e-17


@njit(cache=True, inline="always")
def _atan01(x):
    big = x > 0.66
    xr = (x - 1.0) / (x + 1.0) if big else x
    z = xr * xr
    num = (((_AP[0] * z + _AP[1]) * z + _AP[2]) * z + _AP[3]) * z + _AP[4]
    den = ((((z + _AQ[0]) * z + _AQ[1]) * z + _AQ[2]) * z + _AQ[3]) * z + _AQ[4]
    r = xr * (z * num / den) + xr
    return (math.pi / 4 + 0.5 * _MOREBITS + r) if big else r


@njit(cache=True, inline="always")
def _atan2p(y, x):
    """atan2(y, x) for y >= 0, in [0, pi]."""
    ax = abs(x)
    if y <= ax:
        a = _atan01(y / ax) if ax > 0 else 0.0
    else:
        a = math.pi / 2 - _atan01(ax / y)
    return math.pi - a if x < 0 else a


@njit(cache=True, inline="always")
def _w_angle(cn, l01, l02, l12, d0, d1):
    a0 = _atan2p(cn, d0)                     # atan2 form, never acos: exact for needles
    a1 = _atan2p(cn, d1)
    a2 = max(math.pi - a0 - a1, 0.0)
    w = 1.0 / cn
    return a0 * w, a1 * w, a2 * w


@njit(cache=True, inline="always")
def _w_max(cn, l01, l02, l12, d0, d1):
    # sin(angle) / (|e1| |e2|) * unit normal = (e1 x e2) / (|e1|^2 |e2|^2)
    return 1.0 / (l01 * l02), 1.0 / (l01 * l12), 1.0 / (l12 * l02)


_MODE = {w: i for i, w in enumerate(WEIGHTINGS)}


@njit(cache=True, inline="always")
def _weights_mode(mode, cn, l01, l02, l12, d0, d1):
    if mode == 0:
        return _w_constant(cn, l01, l02, l12, d0, d1)
    if mode == 1:
        return _w_area(cn, l01, l02, l12, d0, d1)
    if mode == 2:
        return _w_angle(cn, l01, l02, l12, d0, d1)
    return _w_max(cn, l01, l02, l12, d0, d1)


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


@njit(cache=True, inline="always")
def _add(acc, v, w, cx, cy, cz, cn):
    """acc[v] += w * (cx, cy, cz, cn)."""
    acc[v, 0] += w * cx
    acc[v, 1] += w * cy
    acc[v, 2] += w * cz
    acc[v, 3] += w * cn


@njit(cache=True, inline="always")
def _sum_plain(p, faces, s, mode, acc, v0, v1, ranged):
    """The first pass: add the faces on the plain path into acc (n, 4) at their corners (with
    `ranged`, only those in v0..v1-1; faces with none there are passed over): xyz = sum
    w (e1 x e2), [3] = sum w |e1 x e2|.  Each vertex sums its faces in face order whatever the
    range, so ranges summed apart equal one sum over all.  Returns (faces skipped, or -1 - f
    for the first face f with an index out of range, nothing after it added; faces left to
    `_accumulate_scaled`).  Area weights take a lean loop of their own (the most used)."""
    bad = 0
    scaled = 0
    n = p.shape[0]
    hi = hj = hk = True
    for f in range(faces.shape[0]):
        i = faces[f, 0]
        j = faces[f, 1]
        k = faces[f, 2]
        if not (0 <= i < n and 0 <= j < n and 0 <= k < n):
            return -1 - f, scaled                        # index out of range: the caller raises
        if ranged and not (v0 <= min(i, j, k) and max(i, j, k) < v1):    # not all its own
            hi = v0 <= i < v1
            hj = v0 <= j < v1
            hk = v0 <= k < v1
            if not (hi or hj or hk):
                continue
        elif ranged:
            hi = hj = hk = True
        ax, ay, az, bx, by, bz = _edges(p, i, j, k, s)
        size = _size(ax, ay, az, bx, by, bz)
        if not _SAFE_LO < size < _SAFE_HI:
            scaled += 1                                  # left to _accumulate_scaled
            continue
        if mode == 1:
            cx = ay * bz - az * by
            cy = az * bx - ax * bz
            cz = ax * by - ay * bx
            cn = math.sqrt(cx * cx + cy * cy + cz * cz)
            if not cn > DEGENERATE_TOL * size:
                bad += 1
                continue
            w0 = w1 = w2 = 1.0
        else:
            ok, cx, cy, cz, cn, l01, l02, l12, d0, d1 = _shape(ax, ay, az, bx, by, bz)
            if not ok:
                bad += 1
                continue
            w0, w1, w2 = _weights_mode(mode, cn, l01, l02, l12, d0, d1)
        if hi:
            _add(acc, i, w0, cx, cy, cz, cn)
        if hj:
            _add(acc, j, w1, cx, cy, cz, cn)
        if hk:
            _add(acc, k, w2, cx, cy, cz, cn)
    return bad, scaled


@njit(cache=True, nogil=True, fastmath={"contract"})   # FMA only: no reassociation
def _accumulate_all(p, faces, s, mode, acc):
    """`_sum_plain` into every vertex (the serial kernel of meshes below PARALLEL_MIN_FACES)."""
    if mode == 1:
        return _sum_plain(p, faces, s, 1, acc, 0, 0, False)
    return _sum_plain(p, faces, s, mode, acc, 0, 0, False)


@njit(cache=True, nogil=True, fastmath={"contract"})   # FMA only: no reassociation
def _accumulate_range(p, faces, s, mode, acc, v0, v1):
    """`_sum_plain` into vertices v0..v1-1 only (larger meshes, on any number of threads)."""
    if mode == 1:
        return _sum_plain(p, faces, s, 1, acc, v0, v1, True)
    return _sum_plain(p, faces, s, mode, acc, v0, v1, True)


@njit(cache=True, nogil=True, fastmath={"contract"})   # the same size expression as the first pass
def _accumulate_scaled(p, faces, s, es, mode, acc, v0, v1):
    """The second pass: add the faces off the plain path (in face order) at their corners in
    v0..v1-1, each computed in a frame of its own (`_geometry_scaled`) with its weights
    corrected.  The indices were checked by the first pass."""
    for f in range(faces.shape[0]):
        i = faces[f, 0]
        j = faces[f, 1]
        k = faces[f, 2]
        hi = v0 <= i < v1
        hj = v0 <= j < v1
        hk = v0 <= k < v1
        if not (hi or hj or hk):
            continue
        ax, ay, az, bx, by, bz = _edges(p, i, j, k, s)
        if _SAFE_LO < _size(ax, ay, az, bx, by, bz) < _SAFE_HI:
            continue
        ok, cx, cy, cz, cn, l01, l02, l12, d0, d1, g = _geometry_scaled(p, i, j, k, es, mode)
        if not ok:
            continue
        w0, w1, w2 = _weights_mode(mode, cn, l01, l02, l12, d0, d1)
        if hi:
            _add(acc, i, w0 * g, cx, cy, cz, cn)
        if hj:
            _add(acc, j, w1 * g, cx, cy, cz, cn)
        if hk:
            _add(acc, k, w2 * g, cx, cy, cz, cn)


def _accumulate(p, faces, s, es, mode, acc, v0, v1, ranged=True):
    """Both passes for vertices v0..v1-1 (every vertex when not `ranged`); returns how many
    faces the first pass did not add (skipped, or left to the second), or -1 - f for a face
    with an index out of range."""
    if ranged:
        bad, scaled = _accumulate_range(p, faces, s, mode, acc, v0, v1)
    else:
        bad, scaled = _accumulate_all(p, faces, s, mode, acc)
    if bad < 0:
        return bad
    if scaled:
        _accumulate_scaled(p, faces, s, es, mode, acc, v0, v1)
    return bad + scaled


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


@njit(cache=True, nogil=True)
def _finalize_slow(x, y, z, w, out, v, vstatus):
    """Finalize one vertex off the fast path: rescaled, cancelled or isolated.  Returns
    1 when the vertex is flagged."""
    m = max(abs(x), abs(y), abs(z))
    if w > 0.0 and m > 0.0:
        x /= m
        y /= m
        z /= m
        ln = math.sqrt(x * x + y * y + z * z)
        if ln > CANCEL_TOL * (w / m):
            out[v, 0] = x / ln
            out[v, 1] = y / ln
            out[v, 2] = z / ln
            return 0
    vstatus[v] = VERT_CANCELLED if w > 0.0 else VERT_ISOLATED   # filled in afterwards
    out[v, 0] = 0.0
    out[v, 1] = 0.0
    out[v, 2] = 1.0
    return 1


@njit(cache=True, nogil=True)
def _finalize_range(acc, out, vstatus, v0, v1, dest):
    """Normalise the sums of vertices v0..v1-1 into out (row v, or row dest[v] of a renumbered
    mesh: `_first_use`; `dest` empty for none); returns how many were flagged."""
    flagged = 0
    renumbered = dest.shape[0] > 0
    for u in range(max(v0, 0), min(v1, acc.shape[0])):
        v = dest[u] if renumbered else u
        x = acc[u, 0]
        y = acc[u, 1]
        z = acc[u, 2]
        w = acc[u, 3]
        ln2 = x * x + y * y + z * z
        if w > 0.0 and ln2 > 1e-280 and ln2 < 1e280:     # fast path: no over/underflow
            ln = math.sqrt(ln2)
            if ln > CANCEL_TOL * w:
                inv = 1.0 / ln
                out[v, 0] = x * inv
                out[v, 1] = y * inv
                out[v, 2] = z * inv
                continue
        flagged += _finalize_slow(x, y, z, w, out, v, vstatus)
    return flagged


_SAME = np.zeros(0, np.int64)      # `dest` of a mesh in its own numbering


def _vertex_normals_serial(p, faces, s, es, mode, dest=_SAME):
    """One thread, every vertex: the same sums, term for term, as `_vertex_normals_par`.
    Vertex v's normal goes to row v, or to row dest[v] (`_vertex_normals_renumbered`)."""
    n = p.shape[0]
    out = np.empty((n, 3), np.float64)
    vstatus = np.zeros(n, np.uint8)
    acc = np.zeros((n, 4), np.float64)
    bad = _accumulate(p, faces, s, es, mode, acc, 0, n, ranged=False)
    if bad < 0:
        return out, vstatus, bad, 0
    return out, vstatus, bad, _finalize_range(acc, out, vstatus, 0, n, dest)


_POOL = None
_POOL_LOCK = threading.Lock()


def _pool(workers):
    global _POOL
    with _POOL_LOCK:
        if _POOL is None or _POOL._max_workers < workers:
            _POOL = ThreadPoolExecutor(max_workers=workers, thread_name_prefix="normals")
        return _POOL


def _run_blocks(nthreads, nblocks, job):
    """Run job(block) for every block; threads take the next free block (so a thread the OS
    preempts just does fewer).  The calling thread works too."""
    counter = itertools.count()

    def worker():
        while True:
            b = next(counter)          # atomic under the GIL
            if b >= nblocks:
                return
            job(b)
    futures = [_pool(nthreads - 1).submit(worker) for _ in range(1, nthreads)]
    worker()
    for fut in futures:
        fut.result()


def _cuts(n, nthreads):
    """The runs of vertices the threads own: thread t owns cuts[t]..cuts[t+1]-1."""
    return (np.arange(nthreads + 1, dtype=np.int64) * n) // nthreads


def _vertex_normals_par(p, faces, s, es, mode, nthreads, dest=_SAME, spans=None):
    """`_vertex_normals_serial` on `nthreads` threads: each owns a run of vertices (`_cuts`) and
    sums, over all faces in face order (or faces spans[t]..spans[t+1]-1 of a renumbered mesh,
    which hold every face that touches its run), the contributions to its own (the others it
    passes over), into one shared buffer; then blocks of vertices are normalised.  Every vertex
    sums the same terms in the same order as the serial kernel: the same bits for any threads."""
    n = p.shape[0]
    out = np.empty((n, 3), np.float64)
    vstatus = np.zeros(n, np.uint8)
    acc = np.zeros((n, 4), np.float64)
    cuts = _cuts(n, nthreads)
    bads = np.zeros(nthreads, np.int64)

    def acc_job(t):
        ft = faces if spans is None else faces[spans[t, 0]:spans[t, 1]]
        bads[t] = _accumulate(p, ft, s, es, mode, acc, cuts[t], cuts[t + 1])
    _run_blocks(nthreads, nthreads, acc_job)
    if bads.min() < 0:
        return out, vstatus, int(bads.min()), 0
    nvb = (n + _VBLOCK - 1) // _VBLOCK
    flags = np.zeros(max(nvb, 1), np.int64)

    def fin_job(b):
        flags[b] = _finalize_range(acc, out, vstatus, b * _VBLOCK, (b + 1) * _VBLOCK, dest)
    _run_blocks(nthreads, nvb, fin_job)
    return out, vstatus, int(bads.sum()), int(flags.sum())


# --------------------------------------------------------------------------- locality
# A vertex's sum runs over its faces in face order whatever the vertices' numbering, so the
# normals of a mesh renumbered internally are the same bits; what the numbering changes is the
# speed.  Faces that use vertices far apart in memory (points sorted by a coordinate, shuffled)
# make every gather and every sum a cache miss; renumbered in the order the faces first use
# them, the same faces touch neighbouring rows.  Below RENUMBER_MIN_FACES the points and sums
# fit in cache and numbering does not matter; set it to a huge number to never renumber.
RENUMBER_MIN_FACES = 65536
_WINDOWS, _WINDOW = 16, 512     # the sample `_poor_locality` judges by


def _poor_locality(faces, n):
    """Whether renumbering pays: in most of 16 windows of 512 consecutive faces, the faces are
    coherent (they touch at most one vertex per face, as strips and grids do: shuffled faces
    touch three, and no numbering helps them) and scattered (the vertices they touch fall in
    more than half as many runs of 16 consecutive numbers, where a mesh in a good order packs
    them into a few runs)."""
    m = faces.shape[0]
    if m < RENUMBER_MIN_FACES or n < 2:
        return False
    return 2 * _scattered_windows(faces, n, np.linspace(0, m - _WINDOW, _WINDOWS).astype(np.int64),
                                  _WINDOW) > _WINDOWS


@njit(cache=True, nogil=True)
def _scattered_windows(faces, n, starts, size):
    """How many of the windows faces[start:start+size] are coherent and scattered
    (`_poor_locality`); vertices and runs are told apart by marks, window by window."""
    seen = np.zeros(n, np.uint8)
    seen_run = np.zeros((n >> 4) + 1, np.uint8)
    votes = 0
    for q in range(starts.shape[0]):
        mark = q % 255 + 1
        touched = 0
        runs = 0
        for f in range(starts[q], starts[q] + size):
            for k in range(3):
                v = faces[f, k]
                if 0 <= v < n and seen[v] != mark:
                    seen[v] = mark
                    touched += 1
                    if seen_run[v >> 4] != mark:
                        seen_run[v >> 4] = mark
                        runs += 1
        votes += touched <= size and 2 * runs > touched
    return votes


@njit(cache=True, nogil=True)
def _first_use(p, faces, new, old, born, nf, pn):
    """Number the vertices in the order the faces first use them (those no face uses last, in
    their own order): new[v] is vertex v's new number, old[c] the vertex numbered c, born[c]
    the face that first used it (m for none), nf the faces and pn the points renumbered.
    Returns how many vertices faces use, or -1 - f for the first face f with an index out of
    range."""
    n = p.shape[0]
    m = faces.shape[0]
    c = 0
    for f in range(m):
        for k in range(3):
            v = faces[f, k]
            if not 0 <= v < n:
                return -1 - f
            w = new[v]
            if w < 0:
                w = c
                new[v] = c
                old[c] = v
                born[c] = f
                c += 1
            nf[f, k] = w
    used = c
    for v in range(n):
        if new[v] < 0:
            new[v] = c
            old[c] = v
            born[c] = m
            c += 1
    for c in range(n):                  # a gather of its own: no branch to stall the loads
        v = old[c]
        pn[c, 0] = p[v, 0]
        pn[c, 1] = p[v, 1]
        pn[c, 2] = p[v, 2]
    return used


@njit(cache=True, nogil=True)
def _spans(nf, born, cuts):
    """Faces lo..hi-1 that hold every face touching vertices cuts[t]..cuts[t+1]-1 of a mesh in
    first-use numbering: none before the face that first used cuts[t] (an earlier face uses
    only vertices numbered before it), none after the last face with a corner below cuts[t+1]
    (found from the end)."""
    m = nf.shape[0]
    nt = cuts.shape[0] - 1
    spans = np.zeros((nt, 2), np.int64)
    for t in range(nt):
        lo = born[cuts[t]] if cuts[t] < born.shape[0] else m
        hi = m
        while hi > lo and min(nf[hi - 1, 0], nf[hi - 1, 1], nf[hi - 1, 2]) >= cuts[t + 1]:
            hi -= 1
        spans[t, 0] = lo
        spans[t, 1] = max(lo, hi)
    return spans


def _vertex_normals_renumbered(p, faces, s, es, mode, nthreads):
    """The normals of a mesh with poor locality (`_poor_locality`): computed on the mesh in
    first-use numbering (`_first_use`), by the serial or the parallel kernel, and written back
    to the caller's rows.  The same bits as the mesh's own numbering: every vertex sums the
    same faces in face order."""
    n = p.shape[0]
    idx = np.int32 if n < 2 ** 31 else np.int64
    new = np.full(n, -1, idx)
    old = np.empty(n, idx)
    born = np.empty(n, idx)
    nf = np.empty(faces.shape, idx)
    pn = np.empty_like(p)
    used = _first_use(p, faces, new, old, born, nf, pn)
    if used < 0:
        return np.empty((n, 3), np.float64), np.zeros(n, np.uint8), used, 0
    if nthreads > 1:
        spans = _spans(nf, born, _cuts(n, nthreads))
        return _vertex_normals_par(pn, nf, s, es, mode, nthreads, old, spans)
    return _vertex_normals_serial(pn, nf, s, es, mode, old)


@njit(cache=True)
def _fix_cancelled(p, faces, s, es, mode, vstatus, out):
    """Cancelled vertices take the unit normal of their heaviest incident face."""
    n = p.shape[0]
    best = np.full(n, -1.0)
    for f in range(faces.shape[0]):
        i = faces[f, 0]
        j = faces[f, 1]
        k = faces[f, 2]
        ok, cx, cy, cz, cn, l01, l02, l12, d0, d1, g = _geometry(p, i, j, k, s, es, mode)
        if not ok:
            continue
        w0, w1, w2 = _weights_mode(mode, cn, l01, l02, l12, d0, d1)
        for c in range(3):
            v = faces[f, c]
            if vstatus[v] != VERT_CANCELLED:
                continue
            w = (w0 if c == 0 else (w1 if c == 1 else w2)) * g * cn
            if w > best[v]:
                best[v] = w
                out[v, 0] = cx / cn
                out[v, 1] = cy / cn
                out[v, 2] = cz / cn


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


# --------------------------------------------------------------------------- public API
def face_normals(points, faces):
    p, f = _prepare(points, faces)
    _, s = _frame(p)
    return _face_normals_kernel(p, f, s, _exponent(s))


def _exponent(s: float) -> int:
    """k for the power of two s = 2**k."""
    return math.frexp(s)[1] - 1


# Meshes with fewer faces run the serial kernel (a thread launch costs more than
# it saves there); set to a huge number to force serial everywhere.
PARALLEL_MIN_FACES = 200_000


FORCE_THREADS = None     # an int overrides the choice (benchmarks)
THREADS = max(1, min(8, len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity")
                   else (os.cpu_count() or 1)))


_RATE = {}               # (weighting mode, renumbered, threads) -> smoothed seconds per face
_CALLS = [0]


def _threads_for(m, mode=1, renumbered=False):
    """Threads for a mesh of m faces: 1 below PARALLEL_MIN_FACES; above it, whichever of
    serial and THREADS threads has been faster on this machine lately for this weighting and
    path (each is tried first, then the slower one again every 8th call).  On a shared
    machine a preempted worker can make the parallel path slower than the serial one, so
    this is measured, not assumed."""
    if FORCE_THREADS:
        return int(FORCE_THREADS)
    if m < PARALLEL_MIN_FACES or THREADS == 1:
        return 1
    for t in (THREADS, 1):
        if (mode, renumbered, t) not in _RATE:
            return t
    best, other = sorted((THREADS, 1), key=lambda t: _RATE[mode, renumbered, t])
    _CALLS[0] += 1
    return other if _CALLS[0] % 8 == 0 else best


def _record(key, m, seconds):
    if m >= PARALLEL_MIN_FACES and not FORCE_THREADS:
        r = seconds / m
        _RATE[key] = r if key not in _RATE else 0.7 * _RATE[key] + 0.3 * r


def _compute(points, faces, weighting, want_status=False):
    if weighting not in _MODE:
        raise ValueError(f"unknown weighting {weighting!r}: expected one of {', '.join(WEIGHTINGS)}")
    p, f = _prepare(points, faces, check_faces=False)    # the kernels check the indices
    s = scale_of(p)
    es = _exponent(s)
    mode = _MODE[weighting]
    renumber = _poor_locality(f, p.shape[0])
    nt = _threads_for(f.shape[0], mode, renumber)
    t0 = time.perf_counter()
    if renumber:
        out, vstatus, bad, flagged = _vertex_normals_renumbered(p, f, s, es, mode, nt)
    elif nt > 1:
        out, vstatus, bad, flagged = _vertex_normals_par(p, f, s, es, mode, nt)
    else:
        out, vstatus, bad, flagged = _vertex_normals_serial(p, f, s, es, mode)
    _record((mode, renumber, nt), f.shape[0], time.perf_counter() - t0)
    if bad < 0:
        _raise_range(f, p.shape[0], -1 - bad)
    if bad or flagged:
        _frame(p)                # a non-finite point leaves a face out or a vertex alone: raises
    if flagged:
        _fix_isolated(p, out, vstatus)
    if flagged and (vstatus == VERT_CANCELLED).any():
        _fix_cancelled(p, f, s, es, mode, vstatus, out)
    status = _face_status(p, f, s, es) if want_status else None
    return p, f, out, status, vstatus


def vertex_normals(points, faces, weighting):
    return _compute(points, faces, weighting)[2]


def edge_report(points, faces):
    p, f = _prepare(points, faces)
    return edge_census(f, p.shape[0])


def vertex_normals_report(points, faces, weighting):
    p, f, out, status, vstatus = _compute(points, faces, weighting, want_status=True)
    e = edge_census(f, p.shape[0])
    rep = NormalsReport(weighting=weighting, n_points=p.shape[0], n_faces=f.shape[0],
                        degenerate_faces=int((status == FACE_DEGENERATE).sum()),
                        repeated_index_faces=int((status == FACE_REPEATED).sum()),
                        skipped=np.flatnonzero(status != FACE_OK),
                        isolated=np.flatnonzero(vstatus == VERT_ISOLATED),
                        cancelled=np.flatnonzero(vstatus == VERT_CANCELLED),
                        boundary_edges=e.boundary_edges, nonmanifold_edges=e.nonmanifold_edges,
                        inconsistent_edges=e.inconsistent_edges)
    return out, rep


# --------------------------------------------------------------------------- orient
@njit(cache=True)
def _orient_bfs(m, adj_ptr, adj_face, adj_same):
    """Propagate a consistent winding across manifold edges.

    adj_same[k] is True when the neighbour traverses the shared edge in the same
    direction (so its flip parity differs).  Returns (flip, component, conflicts).
    """
    flip = np.zeros(m, np.bool_)
    comp = np.full(m, -1, np.int64)
    conflict = np.zeros(m, np.bool_)
    stack = np.empty(m, np.int64)
    nc = 0
    for seed in range(m):
        if comp[seed] >= 0:
            continue
        comp[seed] = nc
        top = 0
        stack[top] = seed
        top += 1
        while top > 0:
            top -= 1
            f = stack[top]
            for k in range(adj_ptr[f], adj_ptr[f + 1]):
                g = adj_face[k]
                want = flip[f] ^ adj_same[k]
                if comp[g] < 0:
                    comp[g] = nc
                    flip[g] = want
                    stack[top] = g
                    top += 1
                elif flip[g] != want:
                    conflict[f] = True
        nc += 1
    return flip, comp, nc, conflict


def _runs_of(sorted_keys):
    """(start, count) of each run of equal values in `sorted_keys`."""
    if not sorted_keys.size:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    start = np.flatnonzero(np.r_[True, sorted_keys[1:] != sorted_keys[:-1]])
    return start, np.diff(np.r_[start, sorted_keys.size])



def orient(points, faces):
    p, f = _prepare(points, faces)
    n, m = p.shape[0], f.shape[0]
    if m == 0:
        return f.copy(), OrientReport(np.zeros(0, np.int64), 0, 0, 0, 0, 0)
    valid = (f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 0] != f[:, 2])
    key, order, fwd = edges_sorted(f, n)
    corner_face = np.repeat(np.arange(m), 3)
    ok_corner = valid[corner_face]
    order = order[ok_corner[order]]
    start, count = _runs_of(key[order])
    two = start[count == 2]
    fa = corner_face[order[two]]
    fb = corner_face[order[two + 1]]
    same = fwd[order[two]] == fwd[order[two + 1]]
    # symmetric CSR adjacency
    src = np.r_[fa, fb]
    dst = np.r_[fb, fa]
    sm = np.r_[same, same]
    o = np.argsort(src, kind="stable")
    src, dst, sm = src[o], dst[o], sm[o]
    ptr = np.zeros(m + 1, np.int64)
    np.cumsum(np.bincount(src, minlength=m), out=ptr[1:])
    flip, comp, nc, conflict = _orient_bfs(m, ptr, dst, sm)
    # boundary per component: an edge with one face
    one = start[count == 1]
    has_boundary = np.zeros(nc, bool)
    has_boundary[comp[corner_face[order[one]]]] = True
    non_orientable = np.zeros(nc, bool)
    non_orientable[comp[conflict]] = True
    nf = f.copy()
    nf[flip] = nf[flip][:, [0, 2, 1]]
    # signed volume per closed component (in a local frame, float64)
    centre, s = _frame(p)
    q = (p * 0.5 - centre * 0.5) * s          # halves: no overflow; the volume's sign is all we need
    a, b, c = q[nf[:, 0]], q[nf[:, 1]], q[nf[:, 2]]
    vol6 = np.einsum("ij,ij->i", a, np.cross(b, c))
    vol6[~valid] = 0.0
    cvol = np.bincount(comp, weights=vol6, minlength=nc)
    closed = ~has_boundary & ~non_orientable
    invert = closed & (cvol < 0)
    inv_faces = invert[comp] & valid
    nf[inv_faces] = nf[inv_faces][:, [0, 2, 1]]
    final_flip = (flip ^ inv_faces) & valid
    nonman = int((count > 2).sum())
    return nf, OrientReport(flipped=np.flatnonzero(final_flip), components=int(nc),
                            closed_components=int(closed.sum()),
                            inverted_components=int(invert.sum()),
                            non_orientable_components=int(non_orientable.sum()),
                            nonmanifold_edges=nonman)


# --------------------------------------------------------------------------- creases
@njit(cache=True)
def _find(parent, x):
    r = x
    while parent[r] != r:
        r = parent[r]
    while parent[x] != r:
        nx = parent[x]
        parent[x] = r
        x = nx
    return r


@njit(cache=True)
def _union_corners(parent, ca, cb):
    for k in range(ca.shape[0]):
        ra = _find(parent, ca[k])
        rb = _find(parent, cb[k])
        if ra != rb:
            if ra < rb:
                parent[rb] = ra
            else:
                parent[ra] = rb


def split_creases(points, faces, feature_angle):
    if not np.isfinite(feature_angle) or not 0 <= feature_angle <= 180:
        raise ValueError(f"feature_angle must be in [0, 180] degrees, got {feature_angle!r}")
    p, f = _prepare(points, faces)
    n, m = p.shape[0], f.shape[0]
    fn = face_normals(p, f)
    degenerate = ~np.any(fn != 0, axis=1)
    key, order, fwd = edges_sorted(f, n)
    corner_face = np.repeat(np.arange(m), 3)
    start, count = _runs_of(key[order])
    two = start[count == 2]
    c1, c2 = order[two], order[two + 1]          # corner ids = 3*face + local index
    f1, f2 = corner_face[c1], corner_face[c2]
    cosang = np.einsum("ij,ij->i", fn[f1], fn[f2])
    smooth = (cosang >= np.cos(np.radians(feature_angle)) - 1e-12) | degenerate[f1] | degenerate[f2]
    c1, c2 = c1[smooth], c2[smooth]
    # corner c is the edge (a=f[c], b=f[next(c)]); pair the matching vertex corners
    def nxt(c):
        return (c // 3) * 3 + (c % 3 + 1) % 3
    fr = f.ravel()
    same_start = fr[c1] == fr[c2]
    a1, b1 = c1, nxt(c1)
    a2 = np.where(same_start, c2, nxt(c2))
    b2 = np.where(same_start, nxt(c2), c2)
    parent = np.arange(3 * m, dtype=np.int64)
    _union_corners(parent, np.r_[a1, b1], np.r_[a2, b2])
    roots = _all_roots(parent)
    # new vertex per distinct root; keep unused vertices too
    uniq, inv = np.unique(roots, return_inverse=True)
    mapping = fr[uniq]
    new_faces = inv.reshape(m, 3).astype(np.int64)
    used = np.zeros(n, bool)
    used[fr] = True
    unused = np.flatnonzero(~used)
    if unused.size:
        mapping = np.r_[mapping, unused]
    return p[mapping].copy(), new_faces, mapping.astype(np.int64)


@njit(cache=True)
def _all_roots(parent):
    out = np.empty(parent.shape[0], np.int64)
    for c in range(parent.shape[0]):
        out[c] = _find(parent, c)
    return out


def warm_up():
    p = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    t = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    s = scale_of(p)
    for w in WEIGHTINGS:
        vertex_normals(p, t, w)
        _vertex_normals_renumbered(p, t, s, _exponent(s), _MODE[w], 1)
        _vertex_normals_renumbered(p, t, s, _exponent(s), _MODE[w], 2)
    face_normals(p, t)
    orient(p, t)
    split_creases(p, t, 30.0)
