"""Vertex normals in NumPy alone: `vertex_normals` where numba cannot be imported (ParaView's
own Python, for one), under the rules of the compiled kernels (`_kernels`), and what both
share: the two tolerances, `scale_of` and `radial`.

The same frame (edge vectors from each face's first corner, scaled by an exact power of
two), the same weightings, degenerate test, isolated and cancelled vertices.  Results differ
only in the last bits: angles (NumPy's arctan2 for the kernel's rational approximation,
both within 2 ulp) and the order of the sums (faces are taken a block at a time, so memory
stays near the output).
"""
from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

from .reports import WEIGHTINGS

__all__ = ["vertex_normals", "face_status", "sums", "corner_terms", "add_in_order", "from_sums", "scale_of",
           "scale_of_box", "box_scale", "sample", "radial", "DEGENERATE_TOL", "CANCEL_TOL",
           "FACE_OK", "FACE_DEGENERATE", "FACE_REPEATED"]

DEGENERATE_TOL = 1e-13   # |e1 x e2| <= tol * (|e1|^2 + |e2|^2): zero area
# face status codes, the compiled kernels' too (`_frame`)
FACE_OK, FACE_DEGENERATE, FACE_REPEATED = 0, 1, 2
CANCEL_TOL = 1e-6        # |sum a n| <= tol * sum |a n|: cancelled
_BLOCK = 1 << 20         # faces per step


def sample(n: int) -> int:
    """The step of the sample of a mesh's n points that fixes the frame's scale: every
    `sample(n)`-th point, from the first."""
    return max(1, n // 4096)


def box_scale(x0: float, y0: float, z0: float, x1: float, y1: float, z1: float) -> float:
    """The frame's scale, an exact power of two that takes the box's largest side into [0.5, 1)
    (clamped to 2**-1022 .. 2**1023), from the box (x0, y0, z0)-(x1, y1, z1) of the sampled
    points; 1.0 where a corner is not finite (no points, or one that is not).  Plain scalar
    arithmetic in halves, so no side overflows; the compiled kernels run the same function
    (`_frame._scale`)."""
    if not (math.isfinite(x0) and math.isfinite(y0) and math.isfinite(z0)
            and math.isfinite(x1) and math.isfinite(y1) and math.isfinite(z1)):
        return 1.0
    half = max(x1 * 0.5 - x0 * 0.5, y1 * 0.5 - y0 * 0.5, z1 * 0.5 - z0 * 0.5)
    if not (half > 0 and math.isfinite(half)):
        return 1.0
    return math.ldexp(1.0, min(1023, max(-1022, -math.frexp(half)[1] - 1)))


def scale_of_box(lo: ArrayLike, hi: ArrayLike) -> float:
    """The frame's scale (an exact power of two, as `scale_of` of the points) from the box
    [lo, hi] of the sampled points (all infinite: no points)."""
    (x0, y0, z0), (x1, y1, z1) = (float(v) for v in np.asarray(lo)), (float(v) for v in np.asarray(hi))
    return box_scale(x0, y0, z0, x1, y1, z1)


def scale_of(p: np.ndarray) -> float:
    """An exact power of two that takes the largest side of a sample of the points' box into
    [0.5, 1) (`box_scale`).  The compiled kernels' plain path uses it and computes a face the
    sample misjudges in a frame of its own, so a sample will do."""
    if p.shape[0] == 0:
        return 1.0
    # the sample as three rows: NumPy reduces an (n, 3) array along its first axis in n
    # calls of a 3-long inner loop, far slower than along rows
    q = p[:: sample(p.shape[0])].T.copy()
    x0, y0, z0 = q.min(axis=1).tolist()
    x1, y1, z1 = q.max(axis=1).tolist()
    return box_scale(x0, y0, z0, x1, y1, z1)


def radial(points: np.ndarray, centre: ArrayLike) -> np.ndarray:
    """Unit vectors from `centre` to `points` (the isolated vertices' normals), +z on it;
    taken in halves, so no difference overflows at 1.7e308."""
    d = points * 0.5 - np.asarray(centre) * 0.5
    m = np.max(np.abs(d), axis=1, keepdims=True)
    ok = m[:, 0] > 0
    d = np.where(ok[:, None], d / np.where(m > 0, m, 1.0), 0.0)
    ln = np.linalg.norm(d, axis=1, keepdims=True)
    return np.where(ok[:, None], d / np.where(ln > 0, ln, 1.0), [0.0, 0.0, 1.0])


def _arrays(points, faces):
    p = np.ascontiguousarray(points, dtype=np.float64)
    if p.ndim != 2 or p.shape[1] != 3:
        raise ValueError(f"points must have shape (n, 3), got {p.shape}")
    f = np.asarray(faces)
    f = np.ascontiguousarray(f.reshape(0, 3) if f.size == 0 else f, dtype=np.int64)
    if f.ndim != 2 or f.shape[1] != 3:
        raise ValueError(f"faces must have shape (m, 3), got {f.shape}")
    bad = np.flatnonzero(((f < 0) | (f >= p.shape[0])).any(axis=1))
    if bad.size:
        found = [int(x) for x in f[bad[0]] if not 0 <= x < p.shape[0]][0]
        raise ValueError(f"face {bad[0]} index out of range: found {found}, "
                         f"expected 0..{p.shape[0] - 1}")
    return p, f


def _faces(p, f, s, mode):
    """Per face: ok (not degenerate), e1 x e2, |e1 x e2| and the three corner weights."""
    a = (p[f[:, 1]] - p[f[:, 0]]) * s
    b = (p[f[:, 2]] - p[f[:, 0]]) * s
    c = np.cross(a, b)
    cn = np.sqrt(np.einsum("ij,ij->i", c, c))
    l01 = np.einsum("ij,ij->i", a, a)
    l02 = np.einsum("ij,ij->i", b, b)
    d = b - a
    l12 = np.einsum("ij,ij->i", d, d)
    ok = cn > DEGENERATE_TOL * (l01 + l02)
    with np.errstate(divide="ignore", invalid="ignore"):
        if mode == "constant":
            w = np.repeat((1.0 / cn)[:, None], 3, axis=1)
        elif mode == "area":
            w = np.ones((f.shape[0], 3))
        elif mode == "angle":
            a0 = np.arctan2(cn, np.einsum("ij,ij->i", a, b))
            a1 = np.arctan2(cn, -np.einsum("ij,ij->i", a, d))
            a2 = np.maximum(math.pi - a0 - a1, 0.0)
            w = np.stack([a0, a1, a2], axis=1) / cn[:, None]
        else:
            w = 1.0 / np.stack([l01 * l02, l01 * l12, l12 * l02], axis=1)
    return ok, c, cn, w


def vertex_normals(points: ArrayLike, faces: ArrayLike, weighting: str = "angle") -> np.ndarray:
    """Unit vertex normals (n, 3), as `meshio_course.normals.vertex_normals` computes them."""
    if weighting not in WEIGHTINGS:
        raise ValueError(f"unknown weighting {weighting!r}: expected one of {', '.join(WEIGHTINGS)}")
    p, f = _arrays(points, faces)
    s = scale_of(p)
    acc = sums(p, f, s, weighting)
    out, isolated, cancelled = from_sums(acc)
    if isolated.size or cancelled.size:
        if not np.isfinite(p).all():
            bad = int(np.argmin(np.isfinite(p).all(axis=1)))
            raise ValueError(f"points must be finite: point {bad} is {p[bad].tolist()}")
    if isolated.size:
        out[isolated] = radial(p[isolated], (p.min(axis=0) + p.max(axis=0)) / 2.0)
    if cancelled.size:
        _heaviest_face(p, f, s, weighting, cancelled, out)
    return out


def face_status(points: ArrayLike, faces: ArrayLike) -> np.ndarray:
    """Per face (m,) uint8: FACE_REPEATED (a repeated index), FACE_DEGENERATE (zero area, the
    test of `_faces`) or FACE_OK, as the compiled kernels' `_face_status` gives them."""
    p, f = _arrays(points, faces)
    s = scale_of(p)
    status = np.full(f.shape[0], FACE_DEGENERATE, np.uint8)
    for lo in range(0, f.shape[0], _BLOCK):
        fb = f[lo:lo + _BLOCK]
        status[lo:lo + fb.shape[0]][_faces(p, fb, s, "area")[0]] = FACE_OK
    status[(f[:, 0] == f[:, 1]) | (f[:, 1] == f[:, 2]) | (f[:, 0] == f[:, 2])] = FACE_REPEATED
    return status


def sums(p: np.ndarray, f: np.ndarray, s: float, weighting: str = "angle", first_face: int = 0) -> np.ndarray:
    """The weighted sums (4, n) behind the vertex normals: x, y, z of the sum of weighted face
    normals and the sum of the weights' magnitudes, over the faces `f` (face `first_face` of
    a whole mesh onwards), a block of faces at a time with the blocks cut where the whole
    mesh's blocks are cut, so that a share of a mesh's faces sums its blocks as the whole does
    (the sums of shares added up are the whole's at every vertex whose faces one share holds)."""
    n = p.shape[0]
    acc = np.zeros((4, n))
    lo = 0
    while lo < f.shape[0]:
        hi = min(f.shape[0], (first_face + lo) // _BLOCK * _BLOCK + _BLOCK - first_face)
        fb = f[lo:hi]
        ok, c, cn, w = _faces(p, fb, s, weighting)
        corners = fb[ok].ravel()                       # face by face, corner by corner
        wk = w[ok].ravel()
        for axis in range(3):
            acc[axis] += np.bincount(corners, np.repeat(c[ok, axis], 3) * wk, minlength=n)
        acc[3] += np.bincount(corners, np.repeat(cn[ok], 3) * wk, minlength=n)
        lo = hi
    return acc


def corner_terms(p: np.ndarray, f: np.ndarray, s: float, want: np.ndarray, face_index: np.ndarray,
                 weighting: str = "angle") -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(vertex, block, terms (k, 4)) of each corner of the faces `f` (the whole mesh's faces
    `face_index`, in order) at a vertex flagged in `want`, in the order `sums` adds them: the
    terms `sums` adds for that corner, and the whole mesh's block of its face."""
    vertex, block, terms = [np.zeros(0, np.int64)], [np.zeros(0, np.int64)], [np.zeros((0, 4))]
    for lo in range(0, f.shape[0], _BLOCK):
        fb = f[lo:lo + _BLOCK]
        ok, c, cn, w = _faces(p, fb, s, weighting)
        corners = fb[ok].ravel()
        wk = w[ok].ravel()
        t = np.stack([np.repeat(c[ok, axis], 3) * wk for axis in range(3)] + [np.repeat(cn[ok], 3) * wk], axis=1)
        keep = want[corners]
        vertex.append(corners[keep])
        block.append(np.repeat(face_index[lo:lo + _BLOCK][ok] // _BLOCK, 3)[keep])
        terms.append(t[keep])
    return np.concatenate(vertex), np.concatenate(block), np.concatenate(terms)


def add_in_order(vertex: np.ndarray, block: np.ndarray, terms: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(vertices, sums (4, k)): the terms of `corner_terms` (of several shares, in face order)
    added up as `sums` adds them for the whole mesh: one after the other within a block, then
    block after block."""
    if vertex.size == 0:
        return np.zeros(0, np.int64), np.zeros((4, 0))
    order = np.argsort(vertex, kind="stable")
    v, b, t = vertex[order], block[order], terms[order]
    new = np.r_[True, (v[1:] != v[:-1]) | (b[1:] != b[:-1])]
    group = np.cumsum(new) - 1
    starts = np.flatnonzero(new)
    block_sums = _in_turn(group, np.arange(v.size) - starts[group], t, starts.size)
    gv = v[starts]
    first = np.r_[True, gv[1:] != gv[:-1]]
    point = np.cumsum(first) - 1
    heads = np.flatnonzero(first)
    totals = _in_turn(point, np.arange(gv.size) - heads[point], block_sums, heads.size)
    return gv[heads], np.ascontiguousarray(totals.T)


def _in_turn(group: np.ndarray, pos: np.ndarray, values: np.ndarray, groups: int) -> np.ndarray:
    """Per group, its values added one after the other from 0 (`pos`: each value's place in
    its group)."""
    out = np.zeros((groups, values.shape[1]))
    for k in range(int(pos.max()) + 1 if pos.size else 0):
        sel = pos == k
        out[group[sel]] += values[sel]
    return out


def from_sums(acc: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(normals, isolated, cancelled) from `sums`: the unit normals where the sums give one
    (+z elsewhere), the vertices with no weight (their normal is `radial`) and those whose
    sum cancelled (their normal is their heaviest face's).  The sums are taken C-contiguous, as
    `sums` makes them (NumPy's sums over a row may round otherwise in another layout)."""
    acc = np.ascontiguousarray(acc)
    n = acc.shape[1]
    xyz, total = acc[:3].T, acc[3]
    out = np.tile([0.0, 0.0, 1.0], (n, 1))
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        ln2 = np.einsum("ij,ij->i", xyz, xyz)
        root = np.sqrt(ln2)
        fast = (total > 0) & (ln2 > 1e-280) & (ln2 < 1e280) & (root > CANCEL_TOL * total)
        out[fast] = xyz[fast] * (1.0 / root[fast])[:, None]
        m = np.max(np.abs(xyz), axis=1)
        scaled = xyz / np.where(m > 0, m, 1.0)[:, None]     # off the fast path: rescaled first
        ln = np.sqrt(np.einsum("ij,ij->i", scaled, scaled))
        rescued = ~fast & (total > 0) & (m > 0) & (ln * m > CANCEL_TOL * total)
        out[rescued] = scaled[rescued] / ln[rescued, None]
    isolated = np.flatnonzero(~(total > 0))
    cancelled = np.flatnonzero((total > 0) & ~fast & ~rescued)
    return out, isolated, cancelled


def _heaviest_face(p, f, s, weighting, vertices, out) -> None:
    """Cancelled vertices take the unit normal of their heaviest incident face (the first
    of equal ones)."""
    best = np.full(p.shape[0], -1.0)
    want = np.zeros(p.shape[0], dtype=bool)
    want[vertices] = True
    for lo in range(0, f.shape[0], _BLOCK):
        fb = f[lo:lo + _BLOCK]
        ok, c, cn, w = _faces(p, fb, s, weighting)
        for k in np.flatnonzero(ok & want[fb].any(axis=1)):
            for corner in range(3):
                v = fb[k, corner]
                weight = w[k, corner] * cn[k]
                if want[v] and weight > best[v]:
                    best[v] = weight
                    out[v] = c[k] / cn[k]
