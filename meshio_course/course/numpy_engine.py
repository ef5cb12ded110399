"""The NumPy engine: the token rules (`tokens`) applied without numba, with the compiled
engine's interface.  It reads every small file (numba is slow to load, and a small file
needs none of its speed) and every file where numba cannot be imported (ParaView's Python).

`scan` takes a chunk a block of whole lines at a time (no token or comment crosses a line
break, so memory stays near a block): comments are blanked, the block is split on
whitespace by `bytes.split`, and the tokens are parsed by Python's `float`, which is
correctly rounded; the grammar (`tokens.NUMBER`) is checked token by token only where the
block holds a byte other than digits, signs, dots, exponents and whitespace, or where
`float` refuses a token.  Token positions (an error's place, where a stop falls) come from
a vectorised split of the block's bytes.
"""
from __future__ import annotations

import itertools

import numpy as np

from .tokens import (
    BAD_TOKEN,
    COMMENT,
    INTEGER,
    NOT_INTEGER_CHARS,
    NUMBER,
    OK,
    ONLY_NUMBER_CHARS,
    STOPPED,
    TOKEN_OR_COMMENT,
)

__all__ = ["scan", "locate_token", "index_stats", "to_indices_inplace", "count_tokens"]

_BLOCK = 1 << 22          # bytes (or values) per step where a whole file is walked
_SCAN_BLOCK = 1 << 20     # bytes per block that scan() tokenizes at once
_BYTES_PER_TOKEN = 64     # a first block's size per token wanted, when scan() stops early
_FIRST_BLOCK = 256        # the smallest first block (blocks then double, up to _SCAN_BLOCK)
_LOOK = 8                 # tokens looked at one by one before a search (a non-integer, a position)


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


def count_tokens(buf: np.ndarray) -> int:
    """How many tokens a whole chunk holds, as `scan` splits them (numbers or not)."""
    b = np.asarray(buf)
    return int(_tokens(b)[0].size) if b.size else 0


def _first_bad(tokens, start: int = 0) -> int:
    """Index of the first of `tokens` (from `start`) that is not a number, or -1."""
    return next((k for k in range(start, len(tokens)) if NUMBER.fullmatch(tokens[k]) is None), -1)


def _first_nonint(tokens, start: int) -> int:
    """Index of the first of tokens[start:] (numbers) not written as an integer, or -1: the
    first few looked at one by one (a section of coordinates shows one at once), the rest
    searched as one text."""
    for k in range(start, min(start + _LOOK, len(tokens))):
        if INTEGER.fullmatch(tokens[k]) is None:
            return k
    rest = start + _LOOK
    if rest >= len(tokens) or NOT_INTEGER_CHARS.search(b" ".join(tokens[rest:])) is None:
        return -1
    return next(k for k in range(rest, len(tokens)) if INTEGER.fullmatch(tokens[k]) is None)


def _last_nonint(tokens) -> int:
    """Index of the last of `tokens` (numbers) not written as an integer, or -1: the last few
    looked at one by one, the rest searched as one text (as `_first_nonint`, from the end)."""
    rest = max(0, len(tokens) - _LOOK)
    for k in range(len(tokens) - 1, rest - 1, -1):
        if INTEGER.fullmatch(tokens[k]) is None:
            return k
    if rest == 0 or NOT_INTEGER_CHARS.search(b" ".join(tokens[:rest])) is None:
        return -1
    return next(k for k in range(rest - 1, -1, -1) if INTEGER.fullmatch(tokens[k]) is None)


def _token_start(b: np.ndarray, raw: bytes, k: int) -> int:
    """Offset of token k (0-based; there are more than k) of the block `b`, whose bytes are
    `raw`: the first few tokens walked by a regular expression, later ones found by columns."""
    if k >= _LOOK:
        return int(_tokens(b)[0][k])
    words = (m for m in TOKEN_OR_COMMENT.finditer(raw) if not m.group().startswith((b"#", b"//")))
    return next(itertools.islice(words, k, None)).start()


def _values(text: bytes, tokens) -> tuple[np.ndarray, int]:
    """(values, index of the first bad token or -1) of `tokens`, split from `text` (values
    up to the bad one)."""
    bad = -1
    if ONLY_NUMBER_CHARS.fullmatch(text) is None:
        bad = _first_bad(tokens)
    good = tokens if bad < 0 else tokens[:bad]
    try:
        return np.fromiter(map(float, good), np.float64, len(good)), bad
    except ValueError:          # only number characters, but not a number: '-', '1..2', 'e5'
        bad = _first_bad(tokens)
        return np.fromiter(map(float, tokens[:bad]), np.float64, bad), bad


def scan(buf: np.ndarray, pos: int, end: int, out: np.ndarray, count: int, stop: int,
         pow10: np.ndarray, slow_idx: np.ndarray, slow_start: np.ndarray, slow_end: np.ndarray,
         n_slow: int, marks: np.ndarray) -> tuple[int, int, int, int, int]:
    """Tokenize buf[pos:end] (a whole chunk: it ends on a line break or at the end of the
    file), storing values in out[count...] while count < out.size; as `compiled.scan`.

    Returns (status, pos, count, n_slow, err_pos); `marks` is int64[4] or [5] as in `compiled.scan`.
    On BAD_TOKEN, pos is the bad token's first byte, like err_pos.  The slow-token arrays
    are not used (SLOW_FULL never happens): every value is final when this returns.
    """
    size = min(_SCAN_BLOCK, max(_FIRST_BLOCK, _BYTES_PER_TOKEN * (stop - count)))
    for a, z in _blocks(np.asarray(buf[pos:end]), size, _SCAN_BLOCK):
        status, next_pos, count, err = _scan_block(np.asarray(buf[pos + a:pos + z]), pos + a,
                                                   out, count, stop, marks)
        if status != OK:
            return status, next_pos, count, n_slow, err
    return OK, end, count, n_slow, -1


def _scan_block(b, base, out, count, stop, marks):
    """`scan` on one block of whole lines starting at offset `base`: (status, pos, count, err)."""
    raw = text = b.tobytes()
    if b"#" in text or b"//" in text:
        text = COMMENT.sub(b" ", text)
    tokens = text.split()
    status, next_pos = OK, base + b.size
    room = stop - count
    if len(tokens) > room:
        status, next_pos = STOPPED, base + _token_start(b, raw, room)
        del tokens[room:]
    values, bad = _values(text, tokens)
    if bad >= 0:
        at = base + _token_start(b, raw, bad)
        return BAD_TOKEN, at, count + bad, at
    k = len(tokens)
    cap = out.shape[0]
    if count < cap:
        kept = min(cap, count + k) - count
        out[count:count + kept] = values[:kept]
    for j in (0, 1):
        if marks[2 + j] < 0 and count + k > marks[j]:
            hit = _first_nonint(tokens, max(0, int(marks[j]) - count))
            if hit >= 0:
                marks[2 + j] = count + hit
    if marks.shape[0] > 4:
        hit = _last_nonint(tokens)
        if hit >= 0:
            marks[4] = count + hit
    return status, next_pos, count + k, -1


def _blocks(buf: np.ndarray, size: int = 0, most: int = 0):
    """(start, end) of blocks of about `size` (default _BLOCK) bytes of `buf`, each ending after
    a line break (the last at the end of the buffer); with `most`, each block twice the size
    of the one before, up to `most`."""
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
        size = min(most, 2 * size) if most else size


def locate_token(buf: np.ndarray, target: int) -> tuple[int, int]:
    """(start, end) of token number `target` (0-based, header included) in buf, or
    (buf.size, buf.size) when there are fewer tokens; as `compiled.locate_token`."""
    n = buf.shape[0]
    count = 0
    for a, z in _blocks(buf):
        starts, ends, _ = _tokens(buf[a:z])
        if count + starts.size > target:
            return a + int(starts[target - count]), a + int(ends[target - count])
        count += starts.size
    return n, n


def index_stats(values: np.ndarray) -> tuple[int, float, float]:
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


def to_indices_inplace(values: np.ndarray, base: int) -> None:
    """Reinterpret the float64 buffer as int64 indices minus `base`, in place, block by block."""
    ints = values.view(np.int64)
    for a in range(0, values.shape[0], _BLOCK):
        ints[a:a + _BLOCK] = values[a:a + _BLOCK].astype(np.int64) - base
