"""The bookkeeping of a course file read in byte ranges by several processes, in plain NumPy:
where each range starts (`line_start`, `byte_range`), which tokens each holds once their
counts are known (`Layout`), which rows of a section a range owns (`owned_rows`), and who
sends what to whom (`transfers`, `split_by_owner`).

A range is cut at a line start (after LF, after CR LF, after a lone CR: `tokens`' rule): no
token or comment crosses a line break, so each range tokenizes alone.  A section's row (a
vertex, a normal or a face: three tokens) belongs to the range that holds its first token,
and takes the (at most two) tokens after that range's end from the ranges after it.
"""
from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import BinaryIO

import numpy as np

from .tokens import first_line_end

__all__ = ["line_start", "byte_range", "Layout", "owned_rows", "transfers", "split_by_owner", "next_values"]

_LOOK = 1 << 12          # bytes looked at first for a line break (then twice as many each time)


def line_start(f: BinaryIO, size: int, offset: int) -> int:
    """The first line start at or after byte `offset` of the open file `f` of `size` bytes
    (0 and `size` count as line starts)."""
    if offset <= 0:
        return 0
    if offset >= size:
        return size
    pos = offset - 1                      # the byte before a line start ends a line
    look = _LOOK
    while pos < size:
        f.seek(pos)
        block = f.read(look + 1)          # one byte more: the LF of a CR LF at the end
        end = first_line_end(block, look)
        if end < 0:
            pos += look
            look = min(2 * look, 1 << 20)
            continue
        return min(size, pos + end)
    return size


def byte_range(f: BinaryIO, size: int, rank: int, ranks: int) -> tuple[int, int]:
    """The bytes [start, stop) that range `rank` of `ranks` tokenizes: about size/ranks of them,
    both ends moved forward to line starts (a range may be empty where lines are long)."""
    return (line_start(f, size, size * rank // ranks), line_start(f, size, size * (rank + 1) // ranks))


def owned_rows(t0: int, t1: int, first: int, rows: int) -> tuple[int, int]:
    """The rows [lo, hi) of a section of `rows` rows of three tokens, starting at token
    `first`, whose first token lies in the tokens [t0, t1)."""
    def row_at(t: int) -> int:
        return int(min(rows, max(0, -(-(t - first) // 3))))
    return row_at(t0), row_at(t1)


def next_values(firsts: Sequence[Sequence[float]], rank: int, k: int = 2) -> list[float]:
    """The k values just after range `rank`'s tokens, from the first values of the ranges
    after it (each range publishes its first two: enough, since a row needs two more at most)."""
    out: list[float] = []
    for vals in firsts[rank + 1:]:
        out.extend(vals)
        if len(out) >= k:
            break
    return out[:k]


@dataclass
class Layout:
    """Where the tokens of each range fall in the file, from every range's count: `starts`
    (the index of each range's first token, header included) and `total`; then, once the
    header is known, `n`, `m`, `with_normals`, the sections' first tokens and each range's rows."""
    starts: np.ndarray
    total: int

    @classmethod
    def of_counts(cls, counts: Sequence[int]) -> Layout:
        c = np.asarray(counts, dtype=np.int64)
        return cls(np.concatenate([[0], np.cumsum(c)]).astype(np.int64), int(c.sum()))

    def holder(self, token: int) -> int:
        """The range that holds token `token` (0-based, header included)."""
        return int(np.searchsorted(self.starts, token, side="right") - 1)

    def rows(self, rank: int, first: int, rows: int) -> tuple[int, int]:
        return owned_rows(int(self.starts[rank]), int(self.starts[rank + 1]), first, rows)

    def all_rows(self, first: int, rows: int) -> list[tuple[int, int]]:
        return [self.rows(r, first, rows) for r in range(self.starts.shape[0] - 1)]


def transfers(owned: Sequence[tuple[int, int]], wanted: Sequence[tuple[int, int]],
              rank: int) -> tuple[list[tuple[int, int]], list[tuple[int, int]]]:
    """(send, receive): for each other range, the rows [a, b) that `rank` sends to it (its
    own rows that range wants) and those it receives from it (empty: a == b)."""
    def meet(x: tuple[int, int], y: tuple[int, int]) -> tuple[int, int]:
        a, b = max(x[0], y[0]), min(x[1], y[1])
        return (a, b) if a < b else (a, a)
    send = [meet(owned[rank], wanted[d]) for d in range(len(wanted))]
    receive = [meet(owned[s], wanted[rank]) for s in range(len(owned))]
    return send, receive


def split_by_owner(ids: np.ndarray, owned: Sequence[tuple[int, int]]) -> list[np.ndarray]:
    """Sorted `ids`, split by the range that owns each (ranges own contiguous, ascending rows)."""
    bounds = np.array([lo for lo, _ in owned[1:]], dtype=np.int64)
    cuts = np.searchsorted(ids, bounds, side="left")
    return np.split(ids, cuts)
