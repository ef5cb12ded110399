"""The course file streamed through an engine: `chunks` (a file in pieces that end on a line
break), `Tokens` (an engine's scan carried across chunks), and `engine_for` (which engine
reads a file of a given size).

Files up to `SMALL_FILE` bytes are read by the NumPy engine (numba is slow to load, and a
small file needs none of its speed); larger ones by the compiled engine, imported on the
first large read, or by the NumPy engine where numba cannot be imported (ParaView's own
Python).  The choice depends on the size alone, so the same file takes the same path every
time.  The other formats' text numbers (`meshio_course.formats`) go through the same choice.
"""
from __future__ import annotations

import importlib.util
import io
from collections.abc import Iterator
from types import ModuleType
from typing import BinaryIO, cast

import numpy as np

from . import numpy_engine
from .tokens import BAD_TOKEN, POW10, SLOW_FULL, last_line_end

__all__ = ["CHUNK", "SMALL_FILE", "engine_for", "chunks", "Tokens", "TokenError"]

CHUNK = 8 << 20
# files up to this size are read by the NumPy engine (numba is slow to load)
SMALL_FILE = 1 << 20
_SLOW_CAP = 1 << 16


class TokenError(Exception):
    """A token that is not a number: `offset` is its first byte (in the buffer scanned),
    `count` the numbers before it."""

    def __init__(self, offset: int, count: int):
        super().__init__(offset, count)
        self.offset = offset
        self.count = count


def engine_for(nbytes: int) -> ModuleType:
    """The engine that reads `nbytes` of text: `numpy_engine` up to SMALL_FILE bytes or where
    numba cannot be imported, else `compiled` (imported now, on first use)."""
    if nbytes <= SMALL_FILE or importlib.util.find_spec("numba") is None:
        return numpy_engine
    from . import compiled
    return compiled


def chunks(f: BinaryIO, total: int, *, bom: bool = True) -> Iterator[tuple[np.ndarray, int]]:
    """Yield (uint8 view, done_bytes) pieces of the open file `f` of `total` bytes, each
    ending on a line break (the last: at the end of the file); a UTF-8 byte-order mark is
    blanked (`bom`: `f` is at the file's start), so offsets stay columns.

    One reusable buffer: each view is only valid until the next piece is asked for.
    """
    buf = bytearray(min(CHUNK, total + 4096))
    keep = 0                   # bytes of an unfinished line carried to the front
    done = 0
    first = bom
    while True:
        if keep == len(buf):   # a line longer than the buffer: move to a bigger one
            bigger = bytearray(2 * len(buf))
            bigger[:keep] = buf
            buf = bigger
        got = cast(io.BufferedIOBase, f).readinto(memoryview(buf)[keep:])
        size = keep + got
        arr = np.frombuffer(buf, dtype=np.uint8, count=size)
        if first and size >= 3 and bytes(arr[:3]) == b"\xef\xbb\xbf":
            buf[:3] = b"   "  # the byte-order mark: blank it, keeping offsets = columns
        first = False
        if got == 0:
            if size:
                done += size
                yield arr, done
            return
        cut = last_line_end(buf, size)
        if cut == 0:
            keep = size
            continue
        done += cut
        yield arr[:cut], done
        rest = size - cut
        buf[:rest] = buf[cut:size]
        keep = rest


class Tokens:
    """An engine's scan carried across chunks: values go to `out` (as many as fit), `count`
    counts the tokens, reading stops after `stop` of them.  `marks` holds two thresholds
    (token indices) and, once found, the first token at or after each that is not written
    as an integer (-1: none yet); with `last`, a fifth mark, the last such token of all."""

    def __init__(self, engine: ModuleType, out: np.ndarray, stop: int,
                 marks: tuple[int, int] = (0, 0), *, last: bool = False):
        self.engine = engine
        self.out = out
        self.stop = stop
        self.count = 0
        self.marks = np.array([marks[0], marks[1], -1, -1] + [-1] * last, dtype=np.int64)
        slow = 0 if engine is numpy_engine else _SLOW_CAP     # the NumPy engine rounds every token
        self.slow_idx = np.empty(slow, dtype=np.int64)
        self.slow_start = np.empty(slow, dtype=np.int64)
        self.slow_end = np.empty(slow, dtype=np.int64)

    def not_integer(self, k: int) -> bool:
        """Whether a token up to index `k`, from the first threshold on, is not an integer."""
        return bool(0 <= self.marks[2] <= k)

    def run(self, arr: np.ndarray, pos: int = 0) -> int:
        """Scan the chunk `arr` from byte `pos`; the position reading stopped at.  Raises
        TokenError (offset in `arr`, tokens before it) at a token that is not a number."""
        engine = self.engine
        end = arr.shape[0]
        while True:
            status, pos, self.count, n_slow, err = engine.scan(
                arr, pos, end, self.out, self.count, self.stop, POW10,
                self.slow_idx, self.slow_start, self.slow_end, 0, self.marks)
            cap = self.out.shape[0]
            for j in range(n_slow):       # tokens the compiled fast path cannot round
                k = self.slow_idx[j]
                if k < cap:
                    self.out[k] = float(bytes(arr[self.slow_start[j]:self.slow_end[j]]))
            if status == BAD_TOKEN:
                raise TokenError(int(err), int(self.count))
            if status != SLOW_FULL:
                return int(pos)
