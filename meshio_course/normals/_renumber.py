"""Renumbering for locality: the normals of a mesh computed in the order its faces first use
the vertices (`_first_use`), and written back to the caller's rows (`_vertex_normals_renumbered`).
A vertex's sum runs over its faces in face order whatever its number, so the bits do not change;
what changes is that consecutive faces touch neighbouring rows, which keeps the sums in cache."""
from __future__ import annotations

import numpy as np

from ..jit import njit
from ._accumulate import BLOCKS_PER_THREAD, _cuts, _vertex_normals_par, _vertex_normals_serial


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
    """The normals of a mesh whose path is renumbered (`_path.path_for`): computed on the mesh in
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
        spans = _spans(nf, born, _cuts(n, BLOCKS_PER_THREAD * nthreads))
        return _vertex_normals_par(pn, nf, s, es, mode, nthreads, old, spans)
    return _vertex_normals_serial(pn, nf, s, es, mode, old)
