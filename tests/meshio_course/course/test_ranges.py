"""The shared read's bookkeeping: ranges cut at line starts (LF, CR LF, lone CR, long lines),
that cover the file once; rows owned by the range holding their first token; the tokens after
a range; and who sends which rows to whom."""
from __future__ import annotations

import io

import numpy as np
import pytest

from meshio_course.course import ranges
from meshio_course.course.ranges import (
    Layout,
    byte_range,
    line_start,
    next_values,
    owned_rows,
    split_by_owner,
    transfers,
)


@pytest.mark.parametrize("text, offset, expected", [
    (b"ab\ncd\n", 0, 0), (b"ab\ncd\n", 1, 3), (b"ab\ncd\n", 3, 3), (b"ab\ncd\n", 4, 6),
    (b"ab\r\ncd", 3, 4), (b"ab\r\ncd", 4, 4), (b"ab\rcd", 3, 3), (b"ab\rcd", 2, 3),
    (b"abcdef", 2, 6), (b"ab\n", 9, 3),
])
def test_line_start(text, offset, expected):
    assert line_start(io.BytesIO(text), len(text), offset) == expected


def test_a_line_start_found_past_a_long_line(monkeypatch):
    monkeypatch.setattr(ranges, "_LOOK", 4)
    text = b"x" * 100 + b"\r\n" + b"y\n"
    assert line_start(io.BytesIO(text), len(text), 3) == 102


@pytest.mark.parametrize("ranks", [1, 2, 3, 8, 40])
def test_ranges_cover_the_file_once_and_start_lines(ranks):
    text = b"".join(f"{k} {k * 0.5}\r\n".encode() if k % 3 else f"{k}\n".encode() for k in range(50))
    cuts = [byte_range(io.BytesIO(text), len(text), r, ranks) for r in range(ranks)]
    assert cuts[0][0] == 0 and cuts[-1][1] == len(text)
    assert all(a[1] == b[0] for a, b in zip(cuts, cuts[1:]))
    for start, _ in cuts:
        assert start == 0 or start == len(text) or (text[start - 1:start] in b"\r\n"
                                                    and text[start - 1:start + 1] != b"\r\n")


def test_owned_rows_by_their_first_token():
    # a section of 4 rows from token 2: rows start at tokens 2, 5, 8, 11
    assert owned_rows(0, 3, 2, 4) == (0, 1)       # row 0's first token (2) is here
    assert owned_rows(3, 6, 2, 4) == (1, 2)
    assert owned_rows(6, 20, 2, 4) == (2, 4)
    assert owned_rows(20, 30, 2, 4) == (4, 4)
    layout = Layout.of_counts([3, 3, 0, 14])
    assert layout.all_rows(2, 4) == [(0, 1), (1, 2), (2, 2), (2, 4)]
    assert layout.total == 20 and [layout.holder(t) for t in (0, 2, 3, 6, 19)] == [0, 0, 1, 3, 3]


def test_the_values_after_a_range_come_from_the_ranges_after_it():
    firsts = [[1.0, 2.0], [3.0], [], [4.0, 5.0]]
    assert next_values(firsts, 0) == [3.0, 4.0]
    assert next_values(firsts, 2) == [4.0, 5.0]
    assert next_values(firsts, 3) == []


def test_transfers_and_split_by_owner():
    owned = [(0, 4), (4, 4), (4, 10)]
    wanted = [(0, 3), (3, 6), (6, 10)]
    send, receive = transfers(owned, wanted, 0)
    assert send == [(0, 3), (3, 4), (6, 6)] and receive == [(0, 3), (4, 4), (4, 4)]
    send, receive = transfers(owned, wanted, 2)
    assert send == [(4, 4), (4, 6), (6, 10)] and receive == [(6, 6), (6, 6), (6, 10)]
    parts = split_by_owner(np.array([0, 3, 4, 5, 9]), owned)
    assert [p.tolist() for p in parts] == [[0, 3], [], [4, 5, 9]]
