"""The course format's tokenizer in NumPy alone: the streaming reader's tokenizer where numba
cannot be imported (ParaView's own Python, for one).

The same interface and the same rules as the compiled `_scan` (whitespace, `#` and `//`
comments to the end of the line, the number grammar, correctly rounded values, the token a
line and column names), vectorised over one chunk at a time, so memory stays near the chunk.
A token of digits with at most one dot and a leading sign (nearly every token of a mesh) is
parsed by columns: its digits make an exact integer w, and w / 10^k is correctly rounded
when w <= 2^53 (Clinger's fast path).  Every other token (an exponent, `nan`, `inf`, or
something that is not a number) goes to a regular expression and Python's float().
"""
from __future__ import annotations

import re

import numpy as np

__all__ = ["scan", "locate_token", "locate_offset", "index_stats", "to_indices_inplace",
           "count_tokens", "OK", "STOPPED", "BAD_TOKEN", "SLOW_FULL"]

# status codes returned by scan(), as in `_scan` (SLOW_FULL never happens here)
OK, STOPPED, BAD_TOKEN, SLOW_FULL = 0, 1, 2, 3

_POW10 = np.array([10.0 ** k for k in range(23)])
_NUMBER = re.compile(rb"[+-]?(?:(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?|(?i:infinity|inf|nan))")
_INTEGER = re.compile(rb"[+-]?\d+")
_EXACT = 2 ** 53
_PLAIN_LEN = 18           # a plain token of up to 18 digits fits an int64 exactly
_BLOCK = 1 << 22          # bytes (or values) per step where a whole file is walked
_ROWS = 1 << 16           # tokens per block of the digit matrix
_SCAN_BLOCK = 1 << 20     # bytes per block that scan() tokenizes at once


def _space(b: np.ndarray) -> np.ndarray:
    """Whitespace bytes: 9 to 13 and 32."""
    return (b == 32) | ((b - np.uint8(9)) < 5)


def _line_ends(b: np.ndarray) -> np.ndarray:
    return (b == 10) | (b == 13)


def _comment_mask(b, starts_comment) -> np.ndarray | None:
    """Bytes inside comments: from each position in `starts_comment` to the end of its line."""
    cpos = np.flatnonzero(starts_comment)
    if cpos.size == 0:
        return None
    epos = np.flatnonzero(_line_ends(b))
    stop = np.append(epos, b.size)[np.searchsorted(epos, cpos)]
    edge = np.zeros(b.size + 1, dtype=np.int32)
    np.add.at(edge, cpos, 1)
    np.add.at(edge, stop, -1)
    return np.cumsum(edge[:-1]) > 0


def _runs(tok: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(starts, ends) of the runs of True in `tok`."""
    t = np.zeros(tok.size + 2, dtype=bool)
    t[1:-1] = tok
    edges = np.flatnonzero(t[1:] != t[:-1])
    return edges[0::2], edges[1::2]


def _tokens(b: np.ndarray):
    """(starts, ends, separator mask) of the tokens of `b` as `scan` sees them: a `#` or `//`
    anywhere begins a comment."""
    sep = _space(b)
    slash = b == 47
    cand = b == 35
    cand[:-1] |= slash[:-1] & slash[1:]
    inside = _comment_mask(b, cand)
    if inside is not None:
        sep |= inside
    starts, ends = _runs(~sep)
    return starts, ends, sep


def count_tokens(buf) -> int:
    """How many tokens a whole chunk holds, as `scan` splits them (numbers or not)."""
    b = np.asarray(buf)
    return int(_tokens(b)[0].size) if b.size else 0


def _parse(b, starts, ends, sep, pow10):
    """(values, not-integer flags, index of the first bad token or -1) of the tokens."""
    k = starts.size
    values = np.empty(k, dtype=np.float64)
    nonint = np.zeros(k, dtype=bool)
    if k == 0:
        return values, nonint, -1
    length = ends - starts
    dot = b == 46
    # bytes a plain token may hold: digits, dots, and a sign where the token starts
    plain_byte = ((b - np.uint8(48)) < 10) | dot | sep
    lead = (b == 43) | (b == 45)
    lead[1:] &= sep[:-1]
    plain_byte |= lead
    odd = length > _PLAIN_LEN
    opos = np.flatnonzero(~plain_byte)
    if opos.size:
        odd[np.searchsorted(starts, opos, side="right") - 1] = True
    bad = _parse_plain(b, starts, ends, ~odd, np.flatnonzero(dot & ~sep), values, nonint, pow10)
    for t in np.flatnonzero(odd):
        if 0 <= bad < t:
            break
        text = b[starts[t]:ends[t]].tobytes()
        if _NUMBER.fullmatch(text) is None:
            bad = t if bad < 0 else min(bad, t)
            break
        values[t] = float(text)
        nonint[t] = _INTEGER.fullmatch(text) is None
    return values, nonint, int(bad)


def _parse_plain(b, starts, ends, plain, dpos, values, nonint, pow10) -> int:
    """Parse the tokens flagged `plain` (digits, at most one dot, a leading sign) into values;
    returns the first invalid one (no digit, or two dots) or -1.

    With the dots (at `dpos`) taken out of the bytes, a token's digits are the digits of the
    integer w; right-aligned in a (tokens, width) byte matrix, w is that matrix's product
    with the powers of ten, exact in float64 while w < 2^53.  The value is w / 10^frac,
    frac the digits after the dot: one correctly rounded division.
    """
    where = np.flatnonzero(plain)
    if where.size == 0:
        return -1
    start, end = starts[where], ends[where]
    tok_of_dot = np.searchsorted(starts, dpos, side="right") - 1
    ndot = np.bincount(tok_of_dot, minlength=starts.size)[where]
    frac = np.zeros(starts.size, dtype=np.int64)
    frac[tok_of_dot] = ends[tok_of_dot] - dpos - 1
    frac = frac[where]
    first = b.take(start)
    signed = (first == 43) | (first == 45)
    ndig = end - start - ndot - signed
    width = int((end - start).max())
    stripped = np.concatenate([np.full(width, 32, dtype=np.uint8), np.delete(b, dpos)])
    new_end = end - np.searchsorted(dpos, end) + width
    windows = np.lib.stride_tricks.sliding_window_view(stripped, width)
    powers = 10.0 ** np.arange(width - 1, -1, -1)
    w = np.empty(where.size)
    for a in range(0, where.size, _ROWS):           # a block of tokens at a time: bounded memory
        digits = windows[new_end[a:a + _ROWS] - width] - np.uint8(48)
        digits[(digits >= 10) | (np.arange(width)[None, :] < (width - ndig[a:a + _ROWS])[:, None])] = 0
        w[a:a + _ROWS] = digits.astype(np.float64) @ powers
    v = w / pow10[np.minimum(frac, 22)]
    v[first == 45] *= -1.0
    values[where] = v
    nonint[where] = ndot > 0
    for t in np.flatnonzero(w >= _EXACT):          # beyond the fast path: Python rounds it
        values[where[t]] = float(b[start[t]:end[t]].tobytes())
    invalid = np.flatnonzero((ndig <= 0) | (ndot > 1))
    return int(where[invalid[0]]) if invalid.size else -1


def scan(buf, pos, end, out, count, stop, pow10, slow_idx, slow_start, slow_end, n_slow, marks):
    """Tokenize buf[pos:end] (a whole chunk: it ends on a line break or at the end of the
    file), storing values in out[count...] while count < out.size; as `_scan.scan`.

    Returns (status, pos, count, n_slow, err_pos); `marks` is int64[4] as in `_scan.scan`.
    On BAD_TOKEN, pos is the bad token's first byte, like err_pos.  The slow-token arrays
    are not used: every value is final when this returns.  The chunk is taken a block of
    lines at a time (no token or comment crosses a line break), so memory stays near a block.
    """
    for a, z in _blocks(np.asarray(buf[pos:end]), _SCAN_BLOCK):
        status, next_pos, count, err = _scan_block(np.asarray(buf[pos + a:pos + z]), pos + a,
                                                   out, count, stop, pow10, marks)
        if status != OK:
            return status, next_pos, count, n_slow, err
    return OK, end, count, n_slow, -1


def _scan_block(b, base, out, count, stop, pow10, marks):
    """`scan` on one block of whole lines starting at offset `base`: (status, pos, count, err)."""
    if b.size == 0:
        return OK, base + b.size, count, -1
    starts, ends, sep = _tokens(b)
    status, next_pos = OK, base + b.size
    room = stop - count
    if starts.size > room:
        status, next_pos = STOPPED, base + int(starts[room])
        b, sep = b[:starts[room]], sep[:starts[room]]
        starts, ends = starts[:room], ends[:room]
    values, nonint, bad = _parse(b, starts, ends, sep, pow10)
    if bad >= 0:
        return BAD_TOKEN, base + int(starts[bad]), count + bad, base + int(starts[bad])
    k = starts.size
    cap = out.shape[0]
    if count < cap:
        kept = min(cap, count + k) - count
        out[count:count + kept] = values[:kept]
    flagged = np.flatnonzero(nonint) + count
    for j in (0, 1):
        if marks[2 + j] < 0:
            hit = flagged[flagged >= marks[j]]
            if hit.size:
                marks[2 + j] = hit[0]
    return status, next_pos, count + k, -1


def _blocks(buf: np.ndarray, size: int = 0):
    """(start, end) of blocks of about `size` (default _BLOCK) bytes of `buf`, each ending after
    a line break (the last at the end of the buffer)."""
    n = buf.shape[0]
    size = size or _BLOCK
    start = 0
    while start < n:
        end = min(n, start + size)
        if end < n:
            tail = max(start, end - 4096)           # the last line break is nearly always near
            cut = np.flatnonzero(_line_ends(buf[tail:end]))
            if not cut.size:
                tail = start
                cut = np.flatnonzero(_line_ends(buf[start:end]))
            if cut.size:
                end = tail + int(cut[-1]) + 1
            else:
                more = np.flatnonzero(_line_ends(buf[end:]))
                end = end + int(more[0]) + 1 if more.size else n
        yield start, end
        start = end


def _breaks(b: np.ndarray, follow: int) -> np.ndarray:
    """Positions of line breaks in `b`: LF, or CR not followed by LF (`follow` is the byte after
    the end of `b`, -1 at the end of the file)."""
    nxt = np.empty(b.size, dtype=np.int16)
    nxt[:-1] = b[1:]
    if b.size:
        nxt[-1] = follow
    return np.flatnonzero((b == 10) | ((b == 13) & (nxt != 10)))


def locate_token(buf, target):
    """(line, col, start, end) of token number `target` (0-based, header included) in buf,
    as `_scan.locate_token` counts them: a `#` or `//` anywhere begins a comment."""
    n = buf.shape[0]
    line, line_start, count = 1, 0, 0
    for a, z in _blocks(buf):
        b = buf[a:z]
        breaks = _breaks(b, int(buf[z]) if z < n else -1)
        starts, ends, _ = _tokens(b)
        if count + starts.size > target:
            s = int(starts[target - count])
            before = breaks[breaks < s]
            if before.size:
                line, line_start = line + before.size, a + int(before[-1]) + 1
            return line, a + s - line_start + 1, a + s, a + int(ends[target - count])
        count += starts.size
        if breaks.size:
            line, line_start = line + breaks.size, a + int(breaks[-1]) + 1
    return line, n - line_start + 1, n, n


def locate_offset(buf, offset):
    """(line, col) of byte `offset` in buf, 1-based."""
    n = buf.shape[0]
    line, line_start = 1, 0
    for a, z in _blocks(buf[:min(offset, n)]):
        b = buf[a:z]
        breaks = _breaks(b, int(buf[z]) if z < n else -1)
        if breaks.size:
            line, line_start = line + breaks.size, a + int(breaks[-1]) + 1
    return line, offset - line_start + 1


def index_stats(values):
    """(first non-integral position or -1, min, max) of float64 index values (NaN ignored in
    the min and max, as the compiled kernel does)."""
    bad, lo, hi = -1, np.inf, -np.inf
    for a in range(0, values.shape[0], _BLOCK):
        v = values[a:a + _BLOCK]
        lo = min(lo, float(np.fmin.reduce(v)))
        hi = max(hi, float(np.fmax.reduce(v)))
        if bad < 0:
            off = np.flatnonzero(~((v == np.floor(v)) & (np.abs(v) < 9.0e15)))
            if off.size:
                bad = a + int(off[0])
    return bad, lo, hi


def to_indices_inplace(values, base):
    """Reinterpret the float64 buffer as int64 indices minus `base`, in place, block by block."""
    ints = values.view(np.int64)
    for a in range(0, values.shape[0], _BLOCK):
        ints[a:a + _BLOCK] = values[a:a + _BLOCK].astype(np.int64) - base
