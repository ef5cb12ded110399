"""Numbers in the other formats' text: runs of whitespace-separated numbers read into float64.

`take(data, pos, end, cap)` reads the numbers of data[pos:end] (or the first `cap` of them
when `stop` is set) with the course format's number grammar: up to `format.SMALL_FILE` bytes by
Python's `bytes.split` and `float`, larger runs by the compiled tokenizer (`_scan`, imported
on first use: numba is slow to load).  A token that is not a number raises `TokenError` with
its byte offset; `#` and `/` are never part of these formats' numbers.  `line_col` turns an
offset into the line and column an error names.
"""
from __future__ import annotations

import re

import numpy as np

from .. import format as course_format
from ..format import _NUMBER, _ONLY_NUMBER_CHARS

__all__ = ["take", "TokenError", "line_col", "token_offset", "integers"]

_TOKEN = re.compile(rb"\S+")


class TokenError(Exception):
    """A token that is not a number: `offset` is its first byte, `count` the numbers before it."""

    def __init__(self, offset: int, count: int):
        super().__init__(offset, count)
        self.offset = offset
        self.count = count


def _scan():
    """The compiled tokenizer, imported on first use (see the module's docstring)."""
    from .. import _scan
    return _scan


def line_col(data: bytes, offset: int) -> tuple[int, int]:
    """(line, column), both 1-based, of byte `offset` of `data`."""
    offset = max(0, min(offset, len(data)))
    start = data.rfind(b"\n", 0, offset) + 1
    return data.count(b"\n", 0, offset) + 1, offset - start + 1


def token_offset(data: bytes, pos: int, k: int) -> int:
    """Byte offset of token number k (0-based) of data[pos:], or len(data) when there are fewer."""
    if len(data) - pos <= course_format.SMALL_FILE:
        for j, match in enumerate(_TOKEN.finditer(data, pos)):
            if j == k:
                return match.start()
        return len(data)
    _, _, start, _ = _scan().locate_token(np.frombuffer(data, np.uint8, offset=pos), k)
    return pos + int(start)


def _foreign(data: bytes, pos: int, end: int) -> int:
    """Offset of the first `#` or `/` in data[pos:end] (the compiled tokenizer reads them as
    comments), or -1."""
    hits = [i for i in (data.find(b"#", pos, end), data.find(b"/", pos, end)) if i >= 0]
    return min(hits) if hits else -1


def _take_small(data: bytes, pos: int, end: int, cap: int, stop: bool):
    chunk = data[pos:end]
    tokens = chunk.split()
    if stop:
        tokens = tokens[:cap]
    bad = None
    if _ONLY_NUMBER_CHARS.fullmatch(chunk) is None:
        bad = next((k for k, t in enumerate(tokens) if _NUMBER.fullmatch(t) is None), None)
    if bad is None:
        try:
            values = np.array([float(t) for t in tokens[:cap]], dtype=np.float64)
        except ValueError:          # only number characters, but not a number: '-', '1..2'
            bad = next(k for k, t in enumerate(tokens) if _NUMBER.fullmatch(t) is None)
    if bad is not None:
        raise TokenError(token_offset(data, pos, bad), bad)
    if not stop:
        return values, len(tokens), end
    if not tokens:
        return values, 0, pos
    last = token_offset(data, pos, len(tokens) - 1)
    return values, len(tokens), last + len(tokens[-1])


def _take_compiled(data: bytes, pos: int, end: int, cap: int, stop: bool):
    s = _scan()
    buf = np.frombuffer(data, dtype=np.uint8)
    out = np.empty(cap, dtype=np.float64)
    slow_idx = np.empty(1 << 16, np.int64)
    slow_start = np.empty(1 << 16, np.int64)
    slow_end = np.empty(1 << 16, np.int64)
    marks = np.array([0, 0, -1, -1], dtype=np.int64)
    count, i = 0, pos
    limit = cap if stop else np.iinfo(np.int64).max
    while True:
        status, i, count, n_slow, err = s.scan(buf, i, end, out, count, limit, s._POW10,
                                               slow_idx, slow_start, slow_end, 0, marks)
        if n_slow:                  # tokens the compiled fast path cannot round: Python's float
            keep = slow_idx[:n_slow] < cap
            out[slow_idx[:n_slow][keep]] = [float(data[a:b]) for a, b in
                                            zip(slow_start[:n_slow][keep].tolist(),
                                                slow_end[:n_slow][keep].tolist())]
        if status == s.BAD_TOKEN:
            raise TokenError(int(err), int(count))
        if status != s.SLOW_FULL:
            break
    i = int(i)
    foreign = _foreign(data, pos, i)
    if foreign >= 0:
        raise TokenError(foreign, -1)
    return out[:min(count, cap)], int(count), i if stop else end


def take(data: bytes, pos: int, end: int | None = None, cap: int | None = None,
         stop: bool = False):
    """(values, count, next_pos) for the numbers of data[pos:end].

    `values` holds the first min(count, cap) of them; `count` is how many there are (with
    `stop`, at most `cap`: reading ends after `cap` numbers, and next_pos is just past the
    last one).  Raises TokenError at the first token that is not a number.
    """
    end = len(data) if end is None else end
    most = (end - pos) // 2 + 1                 # numbers that fit in the bytes: never allocate more
    cap = most if cap is None else max(0, min(int(cap), most))
    if end - pos <= course_format.SMALL_FILE:            # the course reader's threshold
        return _take_small(data, pos, end, cap, stop)
    return _take_compiled(data, pos, end, cap, stop)


def integers(values: np.ndarray, block: int = 1 << 20) -> int:
    """Position of the first value that is not an integer of at most 2**53 in size, or -1
    (checked a block at a time, so the temporaries stay small)."""
    for start in range(0, values.size, block):
        v = values[start:start + block]
        ok = (v == np.floor(v)) & (np.abs(v) <= 2.0 ** 53)
        if not ok.all():
            return start + int(np.argmin(ok))
    return -1
