"""The accumulation of vertex normals: every face adds w_c * (e1 x e2) at its corners, in face
order, then each vertex's sum is normalised.  Serially (`_vertex_normals_serial`), or on threads
that each own a run of vertices (`_vertex_normals_par`): every vertex sums the same terms in the
same order either way, so the normals are the same bits for any number of threads.  Cancelled
vertices take their heaviest face's normal (`_fix_cancelled`)."""
from __future__ import annotations

import itertools
import math
import threading
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from ..jit import njit
from ._frame import VERT_CANCELLED, VERT_ISOLATED
from ._geometry import _SAFE_HI, _SAFE_LO, _edges, _geometry, _geometry_scaled, _shape, _size
from ._llvm import _add
from ._numpy import CANCEL_TOL, DEGENERATE_TOL
from ._weights import _weights_mode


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
    """Run job(block) for every block; threads take the next free block, the calling thread too,
    and it returns once every block is done.  A worker the OS preempts just does fewer, and one
    that wakes after the last block was taken finds none and touches nothing, so it is not
    waited for."""
    if nblocks <= 0:
        return
    counter = itertools.count()
    lock = threading.Lock()
    done = [0]
    finished = threading.Event()
    errors = []

    def worker():
        while True:
            b = next(counter)          # atomic under the GIL
            if b >= nblocks:
                return
            try:
                job(b)
            except BaseException as exc:   # raised in the caller, below
                errors.append(exc)
            with lock:
                done[0] += 1
                if done[0] == nblocks:
                    finished.set()
    for _ in range(1, nthreads):
        _pool(nthreads - 1).submit(worker)
    worker()
    finished.wait()
    if errors:
        raise errors[0]


def _cuts(n, nblocks):
    """The runs of vertices the blocks own: block t owns cuts[t]..cuts[t+1]-1."""
    return (np.arange(nblocks + 1, dtype=np.int64) * n) // nblocks


# Blocks of vertices per thread on a renumbered mesh (whose blocks' faces lie in narrow spans):
# a thread the OS preempts then holds up a quarter of its share, not all of it.
BLOCKS_PER_THREAD = 4


def _vertex_normals_par(p, faces, s, es, mode, nthreads, dest=_SAME, spans=None):
    """`_vertex_normals_serial` on `nthreads` threads: blocks of vertices (`_cuts`), taken by the
    threads in turn, each summing, over all faces in face order (or over faces spans[t, 0] to
    spans[t, 1] - 1 of a renumbered mesh, which hold every face that touches block t), the
    contributions to its own vertices (the others it passes over), into one
    shared buffer, and normalises them.  Every vertex sums the same terms in the same order as
    the serial kernel: the same bits for any threads and any blocks."""
    n = p.shape[0]
    out = np.empty((n, 3), np.float64)
    vstatus = np.zeros(n, np.uint8)
    acc = np.zeros((n, 4), np.float64)
    nblocks = nthreads if spans is None else spans.shape[0]
    cuts = _cuts(n, nblocks)
    bads = np.zeros(nblocks, np.int64)
    flags = np.zeros(nblocks, np.int64)

    def job(t):
        ft = faces if spans is None else faces[spans[t, 0]:spans[t, 1]]
        bads[t] = _accumulate(p, ft, s, es, mode, acc, cuts[t], cuts[t + 1])
        if bads[t] >= 0:           # the block owns its vertices: their sums are complete
            flags[t] = _finalize_range(acc, out, vstatus, cuts[t], cuts[t + 1], dest)
    _run_blocks(nthreads, nblocks, job)
    if bads.min() < 0:
        return out, vstatus, int(bads.min()), 0
    return out, vstatus, int(bads.sum()), int(flags.sum())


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
