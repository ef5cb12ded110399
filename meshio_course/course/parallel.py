"""A course file read by a group of processes, each reading only its share of the bytes
(`read_shared`): piece `rank` of `size`, the same `Piece` as `pieces.read_piece` gives.

Each process tokenizes one byte range (`ranges.byte_range`: about 1/size of the file, cut at
line starts) and the group agrees, by collective operations (`collective.Group`), on where
each range's tokens fall: the counts give every token's index, the header's two numbers come
from the range that holds them, and each range owns the vertex, normal and face rows whose
first token it holds.  Then three exchanges: the faces go to the processes whose share of m
holds them (the same contiguous shares as `read_piece`, so the global ids stay; 4 bytes an
index where every index fits), each process asks the owners for the points (and normals) its
faces use (the band of the owner's rows they span, where that is at most twice their number),
and, where the file has no normals or broken ones, each process sends the angle-weighted sums
over its faces at those points to their owners, which add them up in rank order and send back
the normals.

Every check of `read` is made on the ranges and agreed on; where anything is wrong (or a
case this path does not take: a normal whose sums cancel), process 0 runs `read` itself and
the group raises its error, the same one line in every process; or, if `read` finds nothing
wrong, each process cuts its piece from `read`.  The engines, chunks and warnings are
`read`'s and `read_piece`'s.
"""
from __future__ import annotations

import mmap
import os
from collections.abc import Callable
from typing import Any, BinaryIO

import numpy as np

from ..errors import CourseFormatError, ReadCancelled
from ..mesh import CourseMesh, given_faults, given_warnings, normalise_given, repeated_faces
from ..normals.partial import add_in_order, corner_terms, from_sums, radial, sample, scale_of_box, sums
from .collective import Group
from .exchange import fetch, send_faces
from .phases import Phases
from .pieces import Piece, face_share, piece_of, used_points
from .ranges import Layout, byte_range, next_values, transfers
from .reader import check_head, check_index_base, open_mesh, read, settle_base
from .stream import TokenError, Tokens, chunks, engine_for

__all__ = ["read_shared"]

_ALL = np.iinfo(np.int64).max
_ROWS = 1 << 18          # rows checked at a time
_INT32 = np.iinfo(np.int32).max


class _Refused(Exception):
    """Something is wrong in the file (or a case for `read`): `read` says what."""


class _Window:
    """The next `left` bytes of an open file, as `stream.chunks` reads them."""

    def __init__(self, f: BinaryIO, left: int):
        self.f, self.left = f, left

    def readinto(self, view: memoryview) -> int:
        got = self.f.readinto(view[:self.left]) if self.left > 0 else 0    # type: ignore[attr-defined]
        self.left -= got
        return got


def _agree(group: Group, path: str, work: Callable[[], Any], phases: Phases | None = None,
           name: str = "") -> list[Any]:
    """Every process's result of `work()`, once all have one; an error, a cancel or a refusal
    in any process is raised in all (the first process's error, by rank).  With `phases`, the
    work is the phase `name`, the wait for the others `name` + " wait"."""
    status: Any = None
    value = None
    try:
        value = work()
        if phases is not None:
            phases.mark(name)
    except CourseFormatError as e:
        status = ("error", (e.path, e.line, e.col, e.message, e.kind))
    except ReadCancelled:
        status = ("cancel",)
    except _Refused:
        status = ("refuse",)
    except Exception as e:                     # a fault here must not leave the others waiting
        status = ("fault", f"{type(e).__name__}: {e}")
    got = group.allgather((status, value if status is None else None))
    if phases is not None:
        phases.mark(name + " wait")
    kinds = [s for s, _ in got if s is not None]
    for s in kinds:
        if s[0] == "error":
            raise CourseFormatError(*s[1])
    for s in kinds:
        if s[0] == "fault":
            raise RuntimeError(f"a process reading {path} failed: {s[1]}")
    if any(s[0] == "cancel" for s in kinds):
        raise ReadCancelled(path)
    if kinds:
        raise _Refused
    return [v for _, v in got]


def read_shared(path: str | os.PathLike[str], group: Group, *, index_base: int | None = None,
                progress: Callable[[int, int], object] | None = None) -> Piece:
    """Piece `group.rank` of `group.size` of the course file at `path`, every process of the
    group calling this at once.  index_base and progress as for `read` (progress counts this
    process's bytes).  Raises what `read` raises on the same file, in every process."""
    check_index_base(index_base)
    path = os.fspath(path)
    if group.size == 1:
        return piece_of(read(path, index_base=index_base, progress=progress), 0, 1)
    try:
        return _Shared(path, group, index_base, progress).read()
    except _Refused:
        return _ask_read(path, group, index_base)


def _ask_read(path: str, group: Group, index_base: int | None) -> Piece:
    """What `read` says of the file: process 0 reads it, the group raises its error; where it
    finds none, each process cuts its piece from `read`."""
    whole, error = None, None
    if group.rank == 0:
        try:
            whole = read(path, index_base=index_base)
        except CourseFormatError as e:
            error = (e.path, e.line, e.col, e.message, e.kind)
    said = group.allgather(error)[0]
    if said is not None:
        raise CourseFormatError(*said)
    if whole is None:
        whole = read(path, index_base=index_base)
    return piece_of(whole, group.rank, group.size)


class _Shared:
    """One process's part of a shared read."""

    def __init__(self, path: str, group: Group, index_base: int | None,
                 progress: Callable[[int, int], object] | None):
        self.path, self.group, self.index_base, self.progress = path, group, index_base, progress
        self.rank, self.size = group.rank, group.size
        self.phases = Phases(f"rank {self.rank}/{self.size}")

    def report(self, done: int, total: int, may_stop: bool = True) -> None:
        """Progress; a cancel stops this process only where `may_stop` (inside an agreed step or
        after the last exchange: elsewhere the others would wait for it)."""
        if self.progress is not None and self.progress(done, max(1, total)) is False and may_stop:
            raise ReadCancelled(self.path)

    def read(self) -> Piece:
        group, r, ph = self.group, self.rank, self.phases
        size = _agree(group, self.path, lambda: check_head(self.path) if r == 0 else _size(self.path), ph, "head")[0]
        ranges = _agree(group, self.path, lambda: self.tokenize(size), ph, "tokenize")
        layout = Layout.of_counts([c for c, _, _, _ in ranges])
        n, m, with_normals, fstart = self.header(layout, ranges)
        sections = self.sections(layout, ranges, n, m, with_normals, fstart)
        ph.mark("sections")
        facts = _agree(group, self.path, lambda: self.check(*sections), ph, "check")
        try:
            return self.finish(layout, sections, facts, n, m, with_normals, fstart)
        finally:
            ph.report()

    # -- the byte range --------------------------------------------------------
    def tokenize(self, size: int):
        """(count, first non-integer, last non-integer, first two values) of this range's
        tokens, the values kept in one buffer (self.values: its first `count` values, then
        room for the two values after the range), which the sections are views of.  The buffer
        is sized for the most tokens the range's bytes can hold (a token and a separator in
        each two bytes), but only the pages written are ever resident."""
        engine = self.engine = engine_for(size)
        self.phases.mark("engine")
        count, first_bad, last_bad = 0, -1, -1
        with open_mesh(self.path) as f:
            start, stop = byte_range(f, size, self.rank, self.size)
            self.span = stop - start
            f.seek(start)
            buf = self.values = self.buffer(self.span // 2 + 3)
            first = True
            for arr, done in chunks(_Window(f, stop - start), stop - start, bom=start == 0):   # type: ignore[arg-type]
                # the first non-integer matters among the range's first two tokens only
                state = Tokens(engine, buf[count:], stop=_ALL, marks=(0 if count < 2 else _ALL, _ALL), last=True)
                try:
                    state.run(arr)
                except TokenError:
                    raise _Refused from None
                if state.count:
                    if first_bad < 0 and state.marks[2] >= 0:
                        first_bad = count + int(state.marks[2])
                    if state.marks[4] >= 0:
                        last_bad = count + int(state.marks[4])
                    count += state.count
                self.report(done, 2 * self.span)
                if first:
                    self.phases.mark("first chunk")     # the engine's first call: numba loads its code
                    first = False
        self.count = count
        firsts = [float(x) for x in buf[:min(2, count)]]
        return count, first_bad, last_bad, firsts

    def buffer(self, count: int) -> np.ndarray:
        """An empty float64 array of `count` values: over private anonymous memory where the
        system has it (and the array is large), so that `release` can give parts of it back."""
        self.map = None
        if count >= 1 << 17 and hasattr(mmap, "MADV_DONTNEED") and hasattr(mmap, "MAP_PRIVATE"):
            self.map = mmap.mmap(-1, 8 * count, flags=mmap.MAP_PRIVATE | mmap.MAP_ANONYMOUS)
            return np.frombuffer(self.map, dtype=np.float64)
        return np.empty(count)

    def release(self, flat: np.ndarray, keep: np.ndarray | None = None) -> None:
        """Give the memory of `flat`, a view of this range's buffer no longer needed, back to
        the system (the whole pages inside it; they read as zeros afterwards), except the
        memory of `keep` where that is a view of the same buffer still in use."""
        if self.map is None or not flat.size:
            return
        base = self.values.__array_interface__["data"][0]
        a = flat.__array_interface__["data"][0] - base
        b = a + flat.nbytes
        spans = [(a, b)]
        if keep is not None and keep.size and np.may_share_memory(keep, flat):
            k = keep.__array_interface__["data"][0] - base
            spans = [(a, min(max(a, k), b)), (max(a, min(k + keep.nbytes, b)), b)]
        for x, y in spans:
            x = -(-x // mmap.PAGESIZE) * mmap.PAGESIZE
            y = y // mmap.PAGESIZE * mmap.PAGESIZE
            if y > x:
                self.map.madvise(mmap.MADV_DONTNEED, x, y - x)

    def header(self, layout: Layout, ranges) -> tuple[int, int, bool, int]:
        """(n, m, with_normals, first face token), checked as `read` checks them."""
        if layout.total < 2:
            raise _Refused
        head = next_values([[]] + [f for _, _, _, f in ranges], 0)
        for k in range(2):
            h = layout.holder(k)
            first_bad = ranges[h][1]
            v = head[k]
            if 0 <= first_bad <= k - layout.starts[h] or not (
                    np.isfinite(v) and 0 <= v <= 2.0 ** 53 and v == int(v)):
                raise _Refused
        n, m = int(head[0]), int(head[1])
        self.n_points = n
        body = layout.total - 2
        if body not in (3 * n + 3 * m, 6 * n + 3 * m):
            raise _Refused
        with_normals = body == 6 * n + 3 * m
        fstart = 2 + (6 * n if with_normals else 3 * n)
        for h, (_, _, last_bad, _) in enumerate(ranges):
            if last_bad >= 0 and layout.starts[h] + last_bad >= fstart:
                raise _Refused                          # a face index not written as an integer
        return n, m, with_normals, fstart

    def sections(self, layout: Layout, ranges, n: int, m: int, with_normals: bool, fstart: int):
        """This range's rows of the three sections: (rows, flat values) for points, normals,
        faces, the values views of the range's buffer (the two values after the range, which
        its last row may need, written after its own)."""
        r = self.rank
        spans = [(2, n), (2 + 3 * n, n if with_normals else 0), (fstart, m)]
        rows = [layout.rows(r, first, count) for first, count in spans]
        tail = next_values([f for _, _, _, f in ranges], r)
        self.values[self.count:self.count + len(tail)] = tail
        t = int(layout.starts[r])
        flats = [self.values[first + 3 * lo - t:first + 3 * hi - t] for (first, _), (lo, hi) in zip(spans, rows)]
        return rows, flats

    def check(self, rows, flats):
        """This range's share of the whole file's checks and counts: the points' box (and its
        sample's), the faces' smallest and largest index and repeats, the normals' counts."""
        (plo, _), _, _ = rows
        points, normals, faces = (f.reshape(-1, 3) for f in flats)
        inf = np.full(3, np.inf)
        # each coordinate's smallest and largest, over the flat values (a reduction along the
        # first axis of the rows is slower); a NaN makes both NaN, an infinity
        # one of them infinite, so the box tells whether every coordinate is finite
        box = tuple(np.array([red(flats[0][k::3]) for k in range(3)]) for red in (np.min, np.max)) \
            if points.size else (inf, -inf)
        if points.size and not (np.isfinite(box[0]).all() and np.isfinite(box[1]).all()):
            raise _Refused
        step = sample(int(self.n_points))
        picked = points[(-plo) % step::step]
        sbox = (picked.min(axis=0), picked.max(axis=0)) if picked.size else (inf, -inf)
        lo, hi = (float(faces.min()), float(faces.max())) if faces.size else (np.inf, -np.inf)
        if faces.size and not (-9.0e15 < lo and hi < 9.0e15):
            raise _Refused      # integral already: a face token not written as an integer was refused
        repeated = 0
        for a in range(0, faces.shape[0], _ROWS):           # in blocks: no array of the range's size
            repeated += repeated_faces(faces[a:a + _ROWS])
        off_count = broken_count = 0
        for a in range(0, normals.shape[0], _ROWS):      # this range's own rows: the counts add up
            off, broken = normalise_given(normals[a:a + _ROWS])
            off_count += int(np.count_nonzero(off))
            broken_count += int(np.count_nonzero(broken))
        return box, sbox, lo, hi, repeated, off_count, broken_count

    # -- the exchanges -------------------------------------------------------------
    def finish(self, layout, sections, facts, n, m, with_normals, fstart) -> Piece:
        r, size, ph = self.rank, self.size, self.phases
        rows, flats = sections
        lo = min(f[2] for f in facts)
        hi = max(f[3] for f in facts)
        repeated, off, broken = (sum(f[k] for f in facts) for k in (4, 5, 6))
        base, said = settle_base(n, m, lo, hi, self.index_base)
        if m and (lo - base < 0 or hi - base >= n):
            raise _Refused                              # every process decides so, from the same facts
        share = face_share(m, r, size)
        owned_faces = layout.all_rows(fstart, m)
        send, receive = transfers(owned_faces, [face_share(m, d, size) for d in range(size)], r)
        faces = flats[2]
        self.engine.to_indices_inplace(faces, base)          # in the same memory
        faces = faces.view(np.int64).reshape(-1, 3)
        flats[2] = np.empty(0)
        ph.mark("faces cast")
        mine = send_faces(self.group, [faces[a - rows[2][0]:b - rows[2][0]] for a, b in send], n <= _INT32,
                          self.release)
        del faces
        ph.mark("faces exchange")
        ids, local = used_points(mine, inplace=True)
        del mine
        ph.mark("point ids")
        points_rows = layout.all_rows(2, n)
        asked, split, points = fetch(self.group, ids, points_rows, flats[0].reshape(-1, 3))
        cuts = np.cumsum([0] + [a.shape[0] for a in split])
        need = not with_normals or broken > 0
        if not need:
            self.release(flats[0], keep=points)
        ph.mark("points exchange")
        if with_normals:
            normals = fetch(self.group, ids, layout.all_rows(2 + 3 * n, n), flats[1].reshape(-1, 3))[2]
            self.release(flats[1], keep=normals)
            ph.mark("normals exchange")
        self.report(self.span, 2 * self.span, may_stop=False)
        local = local.astype(np.int64, copy=False)          # after the pages given back above
        if need:
            box_lo = np.min([f[0][0] for f in facts], axis=0)
            box_hi = np.max([f[0][1] for f in facts], axis=0)
            s = scale_of_box(np.min([f[1][0] for f in facts], axis=0), np.max([f[1][1] for f in facts], axis=0))
            computed = self.angle_normals(ids, points, local, share[0], s, (box_lo + box_hi) / 2.0,
                                          cuts, asked, points_rows[r][0], flats[0].reshape(-1, 3))
            if with_normals:
                bad = given_faults(normals)[1]
                normals[bad] = computed[bad]
            else:
                normals = computed
            ph.mark("normals computed")
        self.report(1, 1)
        warnings = said + given_warnings(repeated, off, broken)
        part = CourseMesh(points, local, normals, index_base=base, normals_given=with_normals,
                          warnings=warnings, path=self.path, weighting="angle")
        ph.mark("mesh")
        return Piece(part, ids, share[0], n, m)

    def angle_normals(self, ids, points, local, first_face, s, centre, cuts, asked, lo, table) -> np.ndarray:
        """The angle-weighted normals at this piece's points `ids`: the sums over its faces sent
        to the points' owners (`cuts`: where each owner's points start), which add up every
        process's sums in rank order and send back the normals.  At a point the faces of several
        processes use, the owner adds the terms of each of its corners instead, in the whole
        mesh's order, so that every normal has the serial NumPy bits."""
        acc = sums(points, local, s, "angle", first_face)
        parts = self.group.alltoall([np.ascontiguousarray(acc[:, a:b].T) for a, b in zip(cuts[:-1], cuts[1:])])
        users = np.zeros(table.shape[0], np.int64)
        for a in asked:
            users[a - lo] += 1
        told = self.group.alltoall([(users[a - lo] > 1).astype(np.uint8) for a in asked])
        shared = np.concatenate(told).astype(bool) if told else np.zeros(0, bool)
        near = np.flatnonzero(shared[local].any(axis=1)) if local.size else np.zeros(0, np.int64)
        vertex, block, terms = corner_terms(points, local[near], s, shared, first_face + near)
        owner = np.searchsorted(cuts, vertex, side="right") - 1
        rows = np.column_stack([ids[vertex].astype(np.float64), block.astype(np.float64), terms])
        sent = self.group.alltoall([rows[owner == d] for d in range(self.size)])
        total = np.zeros((4, table.shape[0]))
        for a, part in zip(asked, parts):
            total[:, a - lo] += part.reshape(-1, 4).T
        got = np.concatenate([g.reshape(-1, 6) for g in sent])
        vertices, exact = add_in_order(got[:, 0].astype(np.int64) - lo, got[:, 1].astype(np.int64), got[:, 2:])
        total[:, vertices] = exact
        wanted = np.unique(np.concatenate(asked)) - lo if asked else np.zeros(0, np.int64)
        normals, isolated, cancelled = from_sums(total[:, wanted])
        if isolated.size:
            normals[isolated] = radial(table[wanted[isolated]], centre)
        result = np.zeros((table.shape[0], 3))
        result[wanted] = normals
        _agree(self.group, self.path, lambda: _no_cancelled(cancelled))
        back = self.group.alltoall([result[a - lo] for a in asked])
        return np.concatenate(back).reshape(-1, 3) if back else np.zeros((0, 3))


def _size(path: str) -> int:
    with open_mesh(path) as f:
        return os.fstat(f.fileno()).st_size


def _no_cancelled(cancelled: np.ndarray) -> None:
    if cancelled.size:
        raise _Refused                  # read's heaviest-face rule needs all faces around them
