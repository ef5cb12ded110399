"""One piece of a course file: the faces of a share and only the points they use (`read_piece`).

Piece k of N holds the faces m*k//N .. m*(k+1)//N - 1, in file order, and the points those
faces use, in file order, with their normals; `point_ids` gives each point's index in the
file.  The N pieces hold every face exactly once; a point used by faces of several pieces is
in each of them, a point that no face uses is in none.  One piece (N = 1) is `read` itself.

Memory: the piece's arrays, one byte per point of the file and one chunk.  The file is
streamed several times instead of held: the tokens are counted, then the faces read (all of
them are checked, the piece's kept), then the points and normals (the piece's kept).  Where
the file has no normals, or zero, NaN or infinite ones at the piece's points, the faces
around those points and their points are collected in two more passes and the normals
computed with angle weights over every face around each point, as `read` computes them.

Errors and warnings are `read`'s: when a pass finds anything wrong (a bad header, count,
number, coordinate or index), `read` itself is asked to raise, and the warnings describe the
whole file in `read`'s words.
"""
from __future__ import annotations

import operator
import os
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..errors import ReadCancelled
from ..mesh import CourseMesh, given_faults, given_warnings, normalise_given, repeated_faces
from ..normals import vertex_normals
from . import numpy_engine
from .reader import check_index_base, read, settle_base
from .stream import TokenError, Tokens, chunks, engine_for

__all__ = ["Piece", "read_piece", "piece_of", "face_share", "used_points"]

_ALL = np.iinfo(np.int64).max
_INDICES = 1 << 20       # indices taken at a time (NumPy indexes with int64: a copy of each block)


@dataclass
class Piece:
    """A piece of a mesh: `mesh` (its points, normals and faces, indices into its own points,
    with the whole file's warnings), `point_ids` (each point's index in the file),
    `first_face` (the file's index of its first face), and the whole file's `n_points` and
    `n_faces`."""
    mesh: CourseMesh
    point_ids: np.ndarray
    first_face: int
    n_points: int
    n_faces: int


def face_share(m: int, piece: int, pieces: int) -> tuple[int, int]:
    """The faces [start, stop) of piece `piece` of `pieces` in a mesh of m faces."""
    piece, pieces = operator.index(piece), operator.index(pieces)
    if not (pieces >= 1 and 0 <= piece < pieces):
        raise ValueError(f"piece must be 0..pieces-1 with pieces >= 1, got {piece} of {pieces}")
    return m * piece // pieces, m * (piece + 1) // pieces


def used_points(faces: np.ndarray, *, inplace: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """(ids, local) of the faces of a piece (int64 or int32 indices >= 0, m x 3): the sorted
    indices of the points they use (`np.unique(faces)`, as int64), and the faces in the
    piece's own numbering (`np.searchsorted(ids, faces)`, in the faces' dtype; written over
    `faces` where `inplace`).  A mask over the span of indices the faces use, where that span
    is at most a few times the faces' corners (a share's faces use a band of the points in
    most meshes); a sort otherwise."""
    if faces.size == 0:
        return np.zeros(0, np.int64), np.zeros(faces.shape, np.int64)
    lo, hi = int(faces.min()), int(faces.max())
    if hi - lo >= 4 * faces.size:
        ids = np.unique(faces).astype(np.int64, copy=False)
        if inplace:
            faces[...] = np.searchsorted(ids, faces)
            return ids, faces
        return ids, np.searchsorted(ids, faces).astype(faces.dtype, copy=False)
    local = faces if inplace else faces.copy()
    local -= lo
    used = np.zeros(hi - lo + 1, dtype=bool)
    flat = local.reshape(-1)
    blocks = [flat[a:a + _INDICES] for a in range(0, flat.size, _INDICES)]
    for block in blocks:
        used[block] = True
    ids = np.flatnonzero(used)
    ids += lo
    number = np.cumsum(used, dtype=local.dtype)
    number -= 1
    for block in blocks:        # in range: "clip" writes in place, unbuffered
        np.take(number, block, out=block, mode="clip")
    return ids, local


def piece_of(mesh: CourseMesh, piece: int, pieces: int) -> Piece:
    """The piece cut from a whole mesh: what `read_piece` returns, computed from `read`."""
    a, b = face_share(mesh.n_faces, piece, pieces)
    faces = mesh.faces[a:b]
    if pieces > 1:
        ids, local = used_points(faces)
    else:
        ids, local = np.arange(mesh.n_points), faces
    part = CourseMesh(mesh.points[ids], local, mesh.normals[ids],
                      index_base=mesh.index_base, normals_given=mesh.normals_given,
                      warnings=mesh.warnings, path=mesh.path, weighting=mesh.weighting)
    return Piece(part, ids, a, mesh.n_points, mesh.n_faces)


class _Refused(Exception):
    """Something in the file is wrong: `read` says what."""


class _Stream:
    """The file read chunk by chunk as often as asked, through the reader's chunks and engine;
    a token that is not a number is refused at once (`read` then locates it and says what it
    is), so no pass reads the whole file; progress counts every pass."""

    def __init__(self, path, progress, passes):
        self.path = path
        self.size = os.path.getsize(path)
        self.progress = progress
        self.total = max(1, self.size) * passes
        self.done = 0
        self.engine = engine_for(self.size)
        self.first: list[int] = []       # the index (header included) of each chunk's first token
        self.count: list[int] = []       # how many tokens each chunk holds
        self.buffer = np.empty(0)

    def chunks(self, upto=_ALL, report=True):
        """(chunk index, bytes, index of its first token), up to the chunk holding token `upto`."""
        start = self.done
        with open(self.path, "rb") as f:
            for c, (arr, done) in enumerate(chunks(f, self.size)):
                if c < len(self.first) and self.first[c] >= upto:
                    break
                yield c, arr, (self.first[c] if c < len(self.first) else None)
                if report:
                    self.done = start + done
                self._report()
        if report:
            self.done = start + self.size
            self._report()

    def _report(self):
        if self.progress is not None and self.progress(min(self.done, self.total), self.total) is False:
            raise ReadCancelled(self.path)

    def count_tokens(self):
        total = 0
        for _, arr, _ in self.chunks():
            k = numpy_engine.count_tokens(arr)
            self.first.append(total)
            self.count.append(k)
            total += k
        self.buffer = np.empty(max(self.count, default=0))
        return total

    def run(self, state, arr):
        try:
            state.run(arr)
        except TokenError:
            raise _Refused from None

    def values(self, c, arr, integers_from=_ALL):
        """The values of chunk c's tokens, and whether one at or after local index
        `integers_from` is not written as an integer."""
        state = Tokens(self.engine, self.buffer, stop=_ALL, marks=(max(0, integers_from), _ALL))
        self.run(state, arr)
        if state.count != self.count[c]:
            raise _Refused
        return self.buffer[:state.count], bool(state.marks[2] >= 0)


def _rows(stream, start, stop, integers=False):
    """(first row, rows (k, 3)) of the tokens [start, stop) of the file, three by three."""
    carry = np.empty(0)
    row = 0
    for c, arr, t0 in stream.chunks(upto=stop):
        t1 = t0 + stream.count[c]
        if t1 <= start:
            continue
        vals, nonint = stream.values(c, arr, start - t0 if integers else _ALL)
        if nonint:
            raise _Refused
        vals = vals[max(0, start - t0):max(0, stop - t0)]
        both = np.concatenate([carry, vals]) if carry.size else vals
        k = both.shape[0] // 3 * 3
        carry = both[k:].copy()
        yield row, both[:k].reshape(-1, 3)
        row += k // 3


class _Faces:
    """The face section: the whole file's checks and counts, the share's faces."""

    def __init__(self, stream, fstart, m, share):
        self.lo, self.hi, self.repeated = np.inf, -np.inf, 0
        a, b = share
        self.mine = np.empty((b - a, 3))
        for row, f in _rows(stream, fstart, fstart + 3 * m, integers=True):
            if not np.all((f == np.floor(f)) & (np.abs(f) < 9.0e15)):
                raise _Refused
            if f.size:
                self.lo, self.hi = min(self.lo, float(f.min())), max(self.hi, float(f.max()))
            self.repeated += repeated_faces(f)
            x, y = max(row, a), min(row + f.shape[0], b)
            if x < y:
                self.mine[x - a:y - a] = f[x - row:y - row]


def _around(stream, fstart, m, base, needy):
    """The faces (file indices) that use a point flagged in `needy`."""
    found = []
    for _, f in _rows(stream, fstart, fstart + 3 * m):
        f = f.astype(np.int64) - base
        found.append(f[needy[f].any(axis=1)])
    return np.concatenate(found) if found else np.zeros((0, 3), np.int64)


class _Points:
    """The point section (and the normal section after it), in one pass: every coordinate
    checked, the box of all points, the wanted points' rows; for normals the whole file's
    counts of normals off unit length and of broken ones."""

    def __init__(self, stream, n, wanted, normals=False):
        want = np.zeros(n, dtype=bool)
        want[wanted] = True
        self.lo, self.hi = np.full(3, np.inf), np.full(3, -np.inf)
        self.off = self.broken = 0
        k = int(np.count_nonzero(want))
        self.points, self.normals = np.empty((k, 3)), (np.empty((k, 3)) if normals else None)
        kept = [0, 0]
        for row, r in _rows(stream, 2, 2 + (6 if normals else 3) * n):
            for part, first, out in ((0, 0, self.points), (1, n, self.normals)):
                a, b = max(row, first), min(row + r.shape[0], first + n)
                if out is None or a >= b:
                    continue
                rows = r[a - row:b - row]
                (self._check if part == 0 else self._count)(rows)
                sel = rows[want[a - first:b - first]]
                out[kept[part]:kept[part] + sel.shape[0]] = sel
                kept[part] += sel.shape[0]

    def _check(self, r):
        if not np.isfinite(r).all():
            raise _Refused
        if r.size:
            self.lo, self.hi = np.minimum(self.lo, r.min(axis=0)), np.maximum(self.hi, r.max(axis=0))

    def _count(self, r):
        off, broken = given_faults(r)
        self.broken += int(np.count_nonzero(broken))
        self.off += int(np.count_nonzero(off))


def read_piece(path: str | os.PathLike[str], piece: int, pieces: int, *, index_base: int | None = None,
               progress: Callable[[int, int], object] | None = None) -> Piece:
    """Piece `piece` (0-based) of `pieces` of the course file at `path`, as a `Piece`.

    index_base and progress as for `read` (progress counts the bytes of every pass).  Raises
    what `read` raises on the same file.
    """
    face_share(0, piece, pieces)
    piece, pieces = operator.index(piece), operator.index(pieces)
    check_index_base(index_base)
    path = os.fspath(path)
    if pieces == 1:
        return piece_of(read(path, index_base=index_base, progress=progress), 0, 1)
    try:                    # the file's start (opening, binary, header, first numbers): read's checks
        read(path, index_base=index_base, progress=lambda done, total: False)
    except ReadCancelled:
        pass
    try:
        return _read_piece(path, piece, pieces, index_base, progress)
    except _Refused:
        return piece_of(read(path, index_base=index_base), piece, pieces)   # read raises


def _read_piece(path, piece, pieces, index_base, progress):
    stream = _Stream(path, progress, passes=4)
    count = stream.count_tokens()
    n, m = _header(stream)
    if count - 2 not in (3 * n + 3 * m, 6 * n + 3 * m):
        raise _Refused
    with_normals = count - 2 == 6 * n + 3 * m
    fstart = 2 + (6 * n if with_normals else 3 * n)
    share = face_share(m, piece, pieces)
    faces = _Faces(stream, fstart, m, share)
    base, said = settle_base(n, m, faces.lo, faces.hi, index_base)
    if m and (faces.lo - base < 0 or faces.hi - base >= n):
        raise _Refused
    mine = faces.mine.reshape(-1)
    numpy_engine.to_indices_inplace(mine, base)          # in the same memory, block by block
    mine = mine.view(np.int64).reshape(-1, 3)
    ids, local = used_points(mine, inplace=True)
    if with_normals:
        pts = _Points(stream, n, ids, normals=True)
        points, normals = pts.points, pts.normals
        _, broken = normalise_given(normals)
        if broken.any():
            needy = ids[broken]
            normals[broken] = _angle_normals(stream, fstart, m, n, base, needy, pts, (ids, points))
        counts = (pts.off, pts.broken)
    else:
        needy = np.zeros(n, dtype=bool)
        needy[ids] = True
        ring = _around(stream, fstart, m, base, needy)
        near = np.union1d(ids, ring)
        pts = _Points(stream, n, near)
        normals = _normals_at(ids, near, pts.points, ring, pts.lo, pts.hi)
        points = pts.points[np.searchsorted(near, ids)]
        counts = (0, 0)
    stream.done = stream.total
    stream._report()
    warnings = said + given_warnings(faces.repeated, *counts)
    del mine
    part = CourseMesh(points, local, normals, index_base=base,
                      normals_given=with_normals, warnings=warnings, path=path, weighting="angle")
    return Piece(part, ids, share[0], n, m)


def _header(stream):
    """(n, m): the first two tokens, however many chunks comments push them across, checked as
    `read` checks them."""
    head = np.zeros(2)
    state = Tokens(stream.engine, head, stop=2)
    for _, arr, _ in stream.chunks(upto=2, report=False):
        stream.run(state, arr)
    if state.count < 2 or state.not_integer(1) or not all(
            np.isfinite(v) and 0 <= v <= 2.0 ** 53 and v == int(v) for v in head):
        raise _Refused
    return int(head[0]), int(head[1])


def _angle_normals(stream, fstart, m, n, base, needy_ids, pts, known):
    """Angle-weighted normals at the points `needy_ids`: the faces around them, their points
    (those not in `known` read once more), then the normals over those faces alone."""
    needy = np.zeros(n, dtype=bool)
    needy[needy_ids] = True
    ring = _around(stream, fstart, m, base, needy)
    near = np.union1d(needy_ids, ring)
    ids, points = known
    missing = np.setdiff1d(near, ids)
    coords = np.empty((near.shape[0], 3))
    have = np.isin(near, ids)
    coords[have] = points[np.searchsorted(ids, near[have])]
    if missing.size:
        coords[~have] = _Points(stream, n, missing).points
    return _normals_at(needy_ids, near, coords, ring, pts.lo, pts.hi)


def _normals_at(targets, near, coords, ring, lo, hi):
    """Angle-weighted normals at `targets` from the faces `ring` over the points `near`
    (coordinates `coords`); the whole file's box corners are added (unused) so that a point
    with no valid face gets the same radial normal as in the whole mesh."""
    p = np.concatenate([coords, [lo, hi]]) if coords.size else coords
    normals = vertex_normals(p, np.searchsorted(near, ring), "angle")
    return normals[np.searchsorted(near, targets)]
