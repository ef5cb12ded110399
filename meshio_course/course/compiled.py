"""The compiled engine: numba kernels that apply the token rules (`tokens`) to text bytes.

`scan` turns tokens into float64 values (correctly rounded on the fast paths: Clinger's for
up to 2**53 and 10**+-22, two-double arithmetic for 16 to 19 significant digits; tokens they
cannot round for certain are handed back to Python's float()), `locate_token` finds a token
for an error message, `index_stats` and `to_indices_inplace` turn face values into indices.
Imported on the first large read (numba is slow to load); compiled once and cached on disk.
The kernels a large read spends its time in release the GIL, so a window reading in a
thread stays live.  `numpy_engine` has the same interface without numba.
"""
from __future__ import annotations

import math

import numpy as np

from ..jit import njit
from .tokens import BAD_TOKEN, OK, SLOW_FULL, STOPPED

__all__ = ["scan", "locate_token", "index_stats", "to_indices_inplace"]

KIND_INT, KIND_FLOAT, KIND_SPECIAL = 0, 1, 2


@njit(cache=True, inline="always")
def _is_space(c):
    return c == 32 or (9 <= c <= 13)


@njit(cache=True, inline="always")
def _is_line_end(c):
    return c == 10 or c == 13


@njit(cache=True, inline="always")
def _lower(c):
    if 65 <= c <= 90:
        return c + 32
    return c


@njit(cache=True)
def _match_word(buf, i, end, word):
    # case-insensitive match of the ASCII `word` (uint8 array) at buf[i:]
    k = word.shape[0]
    if i + k > end:
        return False
    for j in range(k):
        if _lower(buf[i + j]) != word[j]:
            return False
    return True


@njit(cache=True, inline="always")
def _two_product(a, b):
    """(p, e) with p = fl(a * b) and p + e = a * b exactly (Dekker, Veltkamp's split)."""
    p = a * b
    c = 134217729.0 * a                  # 2**27 + 1
    ahi = c - (c - a)
    alo = a - ahi
    c = 134217729.0 * b
    bhi = c - (c - b)
    blo = b - bhi
    return p, ((ahi * bhi - p) + ahi * blo + alo * bhi) + alo * blo


@njit(cache=True)
def _wide(w, e10, pow10):
    """(value, ok) for w * 10**e10 with 2**53 < w < 2**64 and |e10| <= 22: w split into the
    nearest double and its exact remainder, the product or quotient carried in two doubles,
    and the sum rounded once.  ok is False when the result might lie within the carried error
    of a rounding midpoint (or sits on a power of two); Python's float() then decides."""
    hi = float(w)
    hu = np.uint64(hi)
    lo = float(np.int64(w - hu)) if w >= hu else -float(np.int64(hu - w))
    big = pow10[abs(e10)]
    if e10 >= 0:
        head, err = _two_product(hi, big)
        tail = err + lo * big
    else:
        head = hi / big
        a, aerr = _two_product(head, big)
        tail = ((hi - a) - aerr + lo) / big     # (hi - a) - aerr: the division's exact remainder
    value = head + tail
    rest = tail - (value - head)                 # head + tail == value + rest exactly
    m, e = math.frexp(value)
    half = math.ldexp(1.0, e - 54)               # half a unit in the last place of value
    ok = m != 0.5 and abs(rest) < half * (1.0 - 2.0 ** -40)
    return value, ok


@njit(cache=True, nogil=True)
def scan(buf: np.ndarray, pos: int, end: int, out: np.ndarray, count: int, stop: int,
         pow10: np.ndarray, slow_idx: np.ndarray, slow_start: np.ndarray, slow_end: np.ndarray,
         n_slow: int, marks: np.ndarray) -> tuple[int, int, int, int, int]:
    """Tokenize buf[pos:end], storing values in out[count...] while count < out.size.

    Returns (status, pos, count, n_slow, err_pos).  `marks` is int64[4] or int64[5]:
    marks[0], marks[1]: thresholds (token indices); marks[2], marks[3]: the first
    token at or after each threshold whose text is not an integer (-1: none yet);
    marks[4], where there is one: the last such token of all (-1: none yet).
    Slow tokens (fast path inexact) get out[...] = nan and their byte range listed.
    """
    cap = out.shape[0]
    nan_word = np.array([110, 97, 110], dtype=np.uint8)                    # nan
    inf_word = np.array([105, 110, 102], dtype=np.uint8)                   # inf
    infinity_word = np.array([105, 110, 102, 105, 110, 105, 116, 121], dtype=np.uint8)
    max_slow = slow_idx.shape[0]
    i = pos
    while i < end:
        c = buf[i]
        if _is_space(c):
            i += 1
            continue
        if c == 35 or (c == 47 and i + 1 < end and buf[i + 1] == 47):      # '#' or '//'
            while i < end and not _is_line_end(buf[i]):
                i += 1
            continue
        if count >= stop:
            return STOPPED, i, count, n_slow, -1
        if n_slow >= max_slow:
            return SLOW_FULL, i, count, n_slow, -1
        start = i
        neg = False
        if c == 43 or c == 45:                                              # '+' '-'
            neg = c == 45
            i += 1
        kind = KIND_INT
        value = 0.0
        slow = False
        if i < end and (_lower(buf[i]) == 110 or _lower(buf[i]) == 105):    # nan / inf
            kind = KIND_SPECIAL
            if _match_word(buf, i, end, infinity_word):
                i += 8
                value = np.inf
            elif _match_word(buf, i, end, inf_word):
                i += 3
                value = np.inf
            elif _match_word(buf, i, end, nan_word):
                i += 3
                value = np.nan
            else:
                return BAD_TOKEN, i, count, n_slow, start
            if neg:
                value = -value
        else:
            w = np.uint64(0)
            sig = 0            # significant digits kept in w
            drop = 0           # integer digits dropped after 19 significant ones
            frac = 0           # fraction digits kept in w
            digits = 0
            while i < end and 48 <= buf[i] <= 57:
                d = buf[i] - 48
                digits += 1
                if sig < 19:
                    if sig > 0 or d != 0:
                        sig += 1
                    w = w * np.uint64(10) + np.uint64(d)
                else:
                    drop += 1
                    if d != 0:
                        slow = True
                i += 1
            if i < end and buf[i] == 46:                                    # '.'
                kind = KIND_FLOAT
                i += 1
                while i < end and 48 <= buf[i] <= 57:
                    d = buf[i] - 48
                    digits += 1
                    if sig < 19:
                        if sig > 0 or d != 0:
                            sig += 1
                        w = w * np.uint64(10) + np.uint64(d)
                        frac += 1
                    elif d != 0:
                        slow = True
                    i += 1
            if digits == 0:
                return BAD_TOKEN, i, count, n_slow, start
            e10 = 0
            if i < end and (buf[i] == 101 or buf[i] == 69):                 # 'e' 'E'
                kind = KIND_FLOAT
                i += 1
                eneg = False
                if i < end and (buf[i] == 43 or buf[i] == 45):
                    eneg = buf[i] == 45
                    i += 1
                edigits = 0
                while i < end and 48 <= buf[i] <= 57:
                    if e10 < 100000:
                        e10 = e10 * 10 + (buf[i] - 48)
                    edigits += 1
                    i += 1
                if edigits == 0:
                    return BAD_TOKEN, i, count, n_slow, start
                if eneg:
                    e10 = -e10
            e10 += drop - frac
            if not slow:
                if w == 0:
                    value = 0.0
                elif w <= np.uint64(9007199254740992) and -22 <= e10 <= 22:
                    value = float(w)
                    if e10 >= 0:
                        value = value * pow10[e10]
                    else:
                        value = value / pow10[-e10]
                elif -22 <= e10 <= 22:
                    value, exact = _wide(w, e10, pow10)
                    slow = not exact
                else:
                    slow = True
            if neg:
                value = -value
        # a token ends at whitespace, a comment, or the end of the buffer
        if i < end and not _is_space(buf[i]) and buf[i] != 35 and not (
                buf[i] == 47 and i + 1 < end and buf[i + 1] == 47):
            return BAD_TOKEN, i, count, n_slow, start
        if count < cap:
            out[count] = np.nan if slow else value
        if slow:
            slow_idx[n_slow] = count
            slow_start[n_slow] = start
            slow_end[n_slow] = i
            n_slow += 1
        if kind != KIND_INT:
            if count >= marks[0] and marks[2] < 0:
                marks[2] = count
            if count >= marks[1] and marks[3] < 0:
                marks[3] = count
            if marks.shape[0] > 4:
                marks[4] = count
        count += 1
    return OK, i, count, n_slow, -1


@njit(cache=True)
def locate_token(buf: np.ndarray, target: int) -> tuple[int, int]:
    """(start, end) of token number `target` (0-based, header included) in buf, or
    (buf.size, buf.size) when there are fewer tokens."""
    count = 0
    i = 0
    n = buf.shape[0]
    while i < n:
        c = buf[i]
        if _is_space(c):
            i += 1
            continue
        if c == 35 or (c == 47 and i + 1 < n and buf[i + 1] == 47):
            while i < n and not _is_line_end(buf[i]):
                i += 1
            continue
        start = i
        # a token ends where scan() ends it: at whitespace, '#' or '//'
        while i < n and not _is_space(buf[i]) and buf[i] != 35 and not (
                buf[i] == 47 and i + 1 < n and buf[i + 1] == 47):
            i += 1
        if count == target:
            return start, i
        count += 1
    return n, n


@njit(cache=True, nogil=True)
def index_stats(values: np.ndarray) -> tuple[int, float, float]:
    """(first non-integral position or -1, min, max) of float64 index values."""
    bad = -1
    lo = np.inf
    hi = -np.inf
    for k in range(values.shape[0]):
        x = values[k]
        if x < lo:
            lo = x
        if x > hi:
            hi = x
        if bad < 0 and not (x == np.floor(x) and abs(x) < 9.0e15):
            bad = k
    return bad, lo, hi


@njit(cache=True, nogil=True)
def to_indices_inplace(values: np.ndarray, base: int) -> None:
    """Reinterpret the float64 buffer as int64 indices minus `base`, in place."""
    ints = values.view(np.int64)
    for k in range(values.shape[0]):
        ints[k] = np.int64(values[k]) - base
