"""The rows a shared read (`parallel.read_shared`) moves between its processes: each share's
faces from the ranges that hold them (`send_faces`), and the points or normals a share uses
from the ranges that own them (`fetch`), with as few copies as the collective operations of a
`collective.Group` allow, since these rows are most of a process's memory.
"""
from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from .collective import Group
from .ranges import split_by_owner

__all__ = ["send_faces", "fetch"]

_BAND = 2                # an owner sends a band of rows where it is at most this many times the rows asked
_PICK = 1 << 18          # rows picked out of a band at a time


def send_faces(group: Group, parts: list[np.ndarray], narrow: bool,
               release: Callable[[np.ndarray], None]) -> np.ndarray:
    """This process's share of the faces (rows of three indices), from the processes whose
    ranges hold them, `parts` (views of this range's buffer) being what this one sends to
    each; its own part stays where it is.  Where `narrow` (every index fits in an int32), the
    faces travel in half the bytes: each part sent is narrowed and `release`d before the next,
    and a share made of received parts alone stays narrow (the caller widens it once it has
    given back what it can); else the parts are `release`d once sent."""
    rank = group.rank
    own = parts[rank]
    sent = parts
    if narrow:
        sent = []
        for d, part in enumerate(parts):
            sent.append(np.zeros(0, np.int32) if d == rank else part.astype(np.int32))
            if d != rank:
                release(part)
    got = group.alltoall(sent)
    if not narrow:
        for d, part in enumerate(parts):
            if d != rank:
                release(part)
    got[rank] = own.reshape(-1)
    return _joined(got, np.int64)


def fetch(group: Group, ids: np.ndarray, owned: Sequence[tuple[int, int]], table: np.ndarray
          ) -> tuple[list[np.ndarray], list[np.ndarray], np.ndarray]:
    """(the ids each process asked of this one, the ids this one asked of each, the rows of
    `ids`) from the processes that own them (`owned`: each process's rows; `table`: this
    process's).  An owner sends the band of its rows that an asker's ids span (a view: no
    copy, no gather on the owner) where that band is at most `_BAND` times the rows asked,
    else the rows asked; the asker, which knows its ids, picks its rows out of a band (none to
    pick where its ids are the whole band: then the rows are the band itself, a view on this
    process)."""
    lo = owned[group.rank][0]
    split = split_by_owner(ids, owned)
    asked = group.alltoall(split)
    rows = group.alltoall([table[a[0] - lo:a[-1] - lo + 1] if _banded(a) else table[a - lo] for a in asked])
    picked = [_picked(r.reshape(-1, 3), s - s[0], in_place=d != group.rank and r.flags.writeable)
              if _banded(s) and s[-1] - s[0] + 1 > s.size else r
              for d, (r, s) in enumerate(zip(rows, split))]
    return asked, split, _joined(picked, np.float64)


def _banded(ids: np.ndarray) -> bool:
    """Whether sorted `ids` are sent as the band of rows they span (see `fetch`)."""
    return bool(ids.size) and int(ids[-1]) - int(ids[0]) + 1 <= _BAND * ids.size


def _picked(band: np.ndarray, rows: np.ndarray, in_place: bool) -> np.ndarray:
    """The `rows` (sorted, distinct) of `band`, flat.  Where `in_place` (the band is this
    process's own copy), they are moved to the band's front a block at a time, so that no
    second array of the band's size is made: row k comes from rows[k] >= k, so a block
    overwrites only rows that earlier blocks have picked already."""
    if not in_place:
        return band[rows].reshape(-1)
    for a in range(0, rows.size, _PICK):
        block = rows[a:a + _PICK]
        band[a:a + block.size] = band[block]
    return band[:rows.size].reshape(-1)


def _joined(parts: list[np.ndarray], dtype: Any) -> np.ndarray:
    """The flat `parts` joined as rows of three (the one part that is not empty itself, where
    there is one: no copy)."""
    full = [p for p in parts if p.size]
    if len(full) == 1:
        return full[0].reshape(-1, 3)
    return np.concatenate(full).reshape(-1, 3) if full else np.zeros((0, 3), dtype)
