"""The course format's token rules, written once: what a token is, comments, the number
grammar, and the line and column of a byte offset.

- Tokens are separated by whitespace: the bytes 9 to 13 (tab, LF, vertical tab, form feed,
  CR) and 32 (space), as `bytes.split()` splits.
- `#` and `//` start a comment that runs to the end of the line, also right after a token
  (`1#x` is the token `1`).  A single `/` is part of a token.
- A number is `NUMBER`: an optional sign, digits with at most one dot (at least one digit),
  an optional exponent `e`/`E` with an optional sign and at least one digit; or `nan`,
  `inf`, `infinity` in any case, signed or not.  Values are correctly rounded (as Python's
  `float`).  A number written as an integer (`INTEGER`) is the only kind a face index may be.
- A line ends at LF, at CR LF, or at a lone CR: the one rule every reader's messages follow
  (`line_col`), and where a chunk (`stream`) or a process's byte range (`ranges`) may be cut
  (`first_line_end`, `last_line_end`).

The engines that apply these rules (`compiled`, `numpy_engine`) share the status codes below.
"""
from __future__ import annotations

import re

import numpy as np

__all__ = ["NUMBER", "INTEGER", "COMMENT", "TOKEN_OR_COMMENT", "ONLY_NUMBER_CHARS",
           "NOT_INTEGER_CHARS", "POW10", "OK", "STOPPED", "BAD_TOKEN", "SLOW_FULL", "line_col",
           "first_line_end", "last_line_end", "token_text"]

NUMBER = re.compile(rb"[+-]?(?:(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?|(?i:infinity|inf|nan))")
INTEGER = re.compile(rb"[+-]?\d+")
COMMENT = re.compile(rb"(?:#|//)[^\r\n]*")
# a token ends at whitespace, '#' or '//'; a comment runs to the end of its line
TOKEN_OR_COMMENT = re.compile(rb"(?:#|//)[^\r\n]*|(?:[^\s#/]|/(?!/))+")
# text of only these bytes holds numbers written plainly (no nan, inf or stray characters)
ONLY_NUMBER_CHARS = re.compile(rb"[0-9eE.+\-\s]*")
# a byte that cannot be part of an integer's text
NOT_INTEGER_CHARS = re.compile(rb"[^0-9+\-\s]")

POW10 = np.array([10.0 ** k for k in range(23)])

# status codes of an engine's scan()
OK = 0          # reached the end of the buffer
STOPPED = 1     # stored `stop` tokens; pos is the next token's first byte
BAD_TOKEN = 2   # a token that is not a number: err_pos is its first byte
SLOW_FULL = 3   # the slow-token list is full: fix those and call again from pos


def line_col(data: bytes, offset: int) -> tuple[int, int]:
    """(line, column), both 1-based, of byte `offset` of `data` (clamped to the data); a line
    ends at LF, CR LF or a lone CR, and an offset between the CR and LF of a CR LF is on
    the line the CR ends."""
    offset = max(0, min(offset, len(data)))
    line = data.count(b"\n", 0, offset) + data.count(b"\r", 0, offset) \
        - data.count(b"\r\n", 0, offset) + 1
    cr = data.rfind(b"\r", 0, offset)
    if cr == offset - 1 and data[offset:offset + 1] == b"\n":
        cr = data.rfind(b"\r", 0, cr)                # the CR of the CR LF that offset splits
        line -= 1
    start = max(data.rfind(b"\n", 0, offset), cr) + 1
    return line, offset - start + 1


def first_line_end(data: bytes | bytearray, stop: int) -> int:
    """The offset just after the first line end in data[:stop] (an LF, a CR LF, a lone CR; the
    LF of a CR LF may be the byte at `stop`), or -1 where data[:stop] ends no line."""
    lf, cr = data.find(b"\n", 0, stop), data.find(b"\r", 0, stop)
    if cr < 0 or 0 <= lf < cr:
        return lf + 1 if lf >= 0 else -1
    return cr + (2 if data[cr + 1:cr + 2] == b"\n" else 1)


def last_line_end(data: bytes | bytearray, stop: int) -> int:
    """The offset just after the last LF or CR in data[:stop] (0 where there is none): where
    text may be cut so that no token or comment crosses the cut (a CR LF cut between its two
    bytes leaves the LF, a blank, to the text after)."""
    return max(data.rfind(b"\n", 0, stop), data.rfind(b"\r", 0, stop)) + 1


_TOKEN = re.compile(rb"(?:[^\s#/]|/(?!/))+")


def token_text(data: bytes, start: int, most: int = 24) -> str:
    """The text of the token that starts at byte `start` of `data`, at most `most` bytes of
    it, for a message."""
    found = _TOKEN.match(data[start:start + most + 1])
    return (found.group()[:most] if found else b"").decode("utf-8", "replace")
