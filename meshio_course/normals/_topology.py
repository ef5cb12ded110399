"""Topology of the compiled side: `orient` (a consistent winding across manifold edges, outward
on closed components) and `split_creases` (vertices duplicated along sharp edges)."""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ..jit import njit
from ._frame import _frame, _prepare
from ._geometry import face_normals
from .reports import OrientReport, edges_sorted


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



def orient(points: ArrayLike, faces: ArrayLike) -> tuple[np.ndarray, OrientReport]:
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


def split_creases(points: ArrayLike, faces: ArrayLike,
                  feature_angle: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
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
