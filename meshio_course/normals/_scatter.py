"""The sums of a mesh whose faces come in no useful order (shuffled faces), in two passes: each
face's terms computed and stored in face order (`_face_terms`: the three points gathered, nothing
written at the vertices; on threads, by runs of faces), then added at the corners in face order
(`_add_terms`: the sums written, nothing gathered).  Each loop is short and asks for the rows it
will need a few faces ahead (`_prefetch`), so its scattered loads are in flight together, where
the one loop of `_accumulate` waits on each.  Every vertex sums the same terms in the same order
as `_vertex_normals_serial`: the same bits."""
from __future__ import annotations

import math

import numpy as np

from ..jit import njit
from ._accumulate import (
    _SAME,
    BLOCKS_PER_THREAD,
    _accumulate_scaled,
    _cuts,
    _finalize_range,
    _run_blocks,
)
from ._geometry import _SAFE_HI, _SAFE_LO, _edges, _shape, _size
from ._llvm import _add, _prefetch, _prefetch_write
from ._numpy import DEGENERATE_TOL
from ._weights import _weights_mode

_SKIPPED, _SCALED = -1.0, -2.0      # terms[f, 3] of a face not added (no area; a frame of its own)
AHEAD = 12                          # faces ahead whose rows are asked for (`_prefetch`)




@njit(cache=True, inline="always")
def _terms(p: np.ndarray, faces: np.ndarray, s: float, mode: int, terms: np.ndarray, lo: int,
           hi: int) -> tuple[int, int, int]:
    """terms[f] = (cx, cy, cz, cn, w0, w1, w2) for faces lo..hi-1 (no weights for area, where
    they are 1), as `_accumulate`'s first pass computes them, or terms[f, 3] = _SKIPPED /
    _SCALED.  Returns (faces skipped, faces scaled, -1 - f for the first face f with an index
    out of range, else 0; nothing after it computed)."""
    bad = 0
    scaled = 0
    n = p.shape[0]
    for f in range(lo, hi):
        if f + AHEAD < hi:
            _prefetch(p, faces[f + AHEAD, 0])
            _prefetch(p, faces[f + AHEAD, 1])
            _prefetch(p, faces[f + AHEAD, 2])
        i = faces[f, 0]
        j = faces[f, 1]
        k = faces[f, 2]
        if not (0 <= i < n and 0 <= j < n and 0 <= k < n):
            return bad, scaled, -1 - f
        ax, ay, az, bx, by, bz = _edges(p, i, j, k, s)
        size = _size(ax, ay, az, bx, by, bz)
        if not _SAFE_LO < size < _SAFE_HI:
            scaled += 1
            terms[f, 3] = _SCALED
            continue
        if mode == 1:
            cx = ay * bz - az * by
            cy = az * bx - ax * bz
            cz = ax * by - ay * bx
            cn = math.sqrt(cx * cx + cy * cy + cz * cz)
            if not cn > DEGENERATE_TOL * size:
                bad += 1
                terms[f, 3] = _SKIPPED
                continue
        else:
            ok, cx, cy, cz, cn, l01, l02, l12, d0, d1 = _shape(ax, ay, az, bx, by, bz)
            if not ok:
                bad += 1
                terms[f, 3] = _SKIPPED
                continue
            w0, w1, w2 = _weights_mode(mode, cn, l01, l02, l12, d0, d1)
            terms[f, 4] = w0
            terms[f, 5] = w1
            terms[f, 6] = w2
        terms[f, 0] = cx
        terms[f, 1] = cy
        terms[f, 2] = cz
        terms[f, 3] = cn
    return bad, scaled, 0


@njit(cache=True, nogil=True, fastmath={"contract"})   # FMA only: no reassociation
def _face_terms(p: np.ndarray, faces: np.ndarray, s: float, mode: int, terms: np.ndarray, lo: int,
                hi: int) -> tuple[int, int, int]:
    """`_terms`, with each weighting compiled on a loop of its own."""
    if mode == 0:
        return _terms(p, faces, s, 0, terms, lo, hi)
    if mode == 1:
        return _terms(p, faces, s, 1, terms, lo, hi)
    return _terms(p, faces, s, mode, terms, lo, hi)


@njit(cache=True, inline="always")
def _add_all(faces: np.ndarray, terms: np.ndarray, mode: int, acc: np.ndarray) -> None:
    """Add every face's terms at its corners, in face order (faces not added passed over)."""
    m = faces.shape[0]
    for f in range(m):
        if f + AHEAD < m:
            _prefetch_write(acc, faces[f + AHEAD, 0])
            _prefetch_write(acc, faces[f + AHEAD, 1])
            _prefetch_write(acc, faces[f + AHEAD, 2])
        cn = terms[f, 3]
        if not cn > 0.0:
            continue
        cx = terms[f, 0]
        cy = terms[f, 1]
        cz = terms[f, 2]
        if mode == 1:
            w0 = w1 = w2 = 1.0
        else:          # three weights, even if equal: each corner's own product (an FMA)
            w0 = terms[f, 4]
            w1 = terms[f, 5]
            w2 = terms[f, 6]
        _add(acc, faces[f, 0], w0, cx, cy, cz, cn)
        _add(acc, faces[f, 1], w1, cx, cy, cz, cn)
        _add(acc, faces[f, 2], w2, cx, cy, cz, cn)


@njit(cache=True, nogil=True, fastmath={"contract"})   # FMA only: no reassociation
def _add_terms(faces: np.ndarray, terms: np.ndarray, mode: int, acc: np.ndarray) -> None:
    """`_add_all`, with each weighting compiled on a loop of its own."""
    if mode == 1:
        _add_all(faces, terms, 1, acc)
    else:
        _add_all(faces, terms, mode, acc)


def _width(mode: int) -> int:
    """Columns of a face's terms: the cross product and its length, then its weights."""
    return 4 if mode == 1 else 7


def _vertex_normals_scattered(p: np.ndarray, faces: np.ndarray, s: float, es: int, mode: int,
                              nthreads: int) -> tuple[np.ndarray, np.ndarray, int, int]:
    """The normals of a mesh with incoherent faces: the faces' terms on `nthreads` threads (runs
    of faces), added at the corners on one, then the faces off the plain path
    (`_accumulate_scaled`) and the normalisation.  The same bits as `_vertex_normals_serial`."""
    n = p.shape[0]
    m = faces.shape[0]
    out = np.empty((n, 3), np.float64)
    vstatus = np.zeros(n, np.uint8)
    terms = np.empty((m, _width(mode)), np.float64)
    nblocks = 1 if nthreads == 1 else BLOCKS_PER_THREAD * nthreads   # runs of faces
    cuts = _cuts(m, nblocks)
    found = np.zeros((nblocks, 3), np.int64)

    def job(t: int) -> None:
        found[t] = _face_terms(p, faces, s, mode, terms, cuts[t], cuts[t + 1])
    _run_blocks(nthreads, nblocks, job)
    if found[:, 2].min() < 0:                      # the first face out of range, whichever run
        return out, vstatus, int(found[:, 2][found[:, 2] < 0].max()), 0
    acc = np.zeros((n, 4), np.float64)
    _add_terms(faces, terms, mode, acc)
    bad, scaled = int(found[:, 0].sum()), int(found[:, 1].sum())
    if scaled:
        _accumulate_scaled(p, faces, s, es, mode, acc, 0, n)
    return out, vstatus, bad + scaled, _finalize_range(acc, out, vstatus, 0, n, _SAME)
