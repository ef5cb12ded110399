"""Numbers in the other formats' text: runs of whitespace-separated numbers read into float64.

`take(data, pos, end, cap)` reads the numbers of data[pos:end] (or the first `cap` of them
when `stop` is set) by the course format's token rules and engines (`meshio_course.course`:
the NumPy engine up to `SMALL_FILE` bytes, the compiled one beyond).  These formats have no
comments: a `#` or `/` is never part of their numbers, so the token that holds one is
refused like any token that is not a number, raising `TokenError` with its byte offset.
"""
from __future__ import annotations

import numpy as np

from ..course.stream import TokenError, Tokens, engine_for

__all__ = ["take", "TokenError", "token_offset", "integers"]

_SPACE = b" \t\n\v\f\r"


def token_offset(data: bytes, pos: int, k: int) -> int:
    """Byte offset of token number k (0-based) of data[pos:], or len(data) when there are fewer."""
    start, _ = engine_for(len(data) - pos).locate_token(np.frombuffer(data, np.uint8, offset=pos), k)
    return pos + int(start)


def _foreign(data: bytes, pos: int, end: int) -> int:
    """The first byte of the token that holds the first `#` or `/` of data[pos:end] (the
    engines read those as comments), or `end` when there is none."""
    hits = [i for i in (data.find(b"#", pos, end), data.find(b"/", pos, end)) if i >= 0]
    if not hits:
        return end
    at = min(hits)
    while at > pos and data[at - 1] not in _SPACE:
        at -= 1
    return at


def take(data: bytes, pos: int, end: int | None = None, cap: int | None = None,
         stop: bool = False) -> tuple[np.ndarray, int, int]:
    """(values, count, next_pos) for the numbers of data[pos:end].

    `values` holds the first min(count, cap) of them; `count` is how many there are (with
    `stop`, at most `cap`: reading ends after `cap` numbers, and next_pos is just past the
    last one).  Raises TokenError at the first token that is not a number.
    """
    end = len(data) if end is None else end
    most = (end - pos) // 2 + 1                 # numbers that fit in the bytes: never allocate more
    cap = most if cap is None else max(0, min(int(cap), most))
    foreign = _foreign(data, pos, end)
    tokens = Tokens(engine_for(end - pos), np.empty(cap, dtype=np.float64),
                    stop=cap if stop else np.iinfo(np.int64).max)
    buf = np.frombuffer(data, dtype=np.uint8, count=foreign)
    at = tokens.run(buf, pos)
    count = tokens.count
    if foreign < end and not (stop and count >= cap):
        raise TokenError(foreign, count)
    if stop:
        while at > pos and data[at - 1] in _SPACE:      # back to the end of the last number
            at -= 1
    else:
        at = end
    return tokens.out[:min(count, cap)], count, at


def integers(values: np.ndarray, block: int = 1 << 20) -> int:
    """Position of the first value that is not an integer of at most 2**53 in size, or -1
    (checked a block at a time, so the temporaries stay small)."""
    for start in range(0, values.size, block):
        v = values[start:start + block]
        ok = (v == np.floor(v)) & (np.abs(v) <= 2.0 ** 53)
        if not ok.all():
            return start + int(np.argmin(ok))
    return -1
