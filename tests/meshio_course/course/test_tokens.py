"""The token rules' one line end (LF, CR LF or a lone CR), in every reader: `line_col`, and where
text is cut into chunks and ranges (`first_line_end`, `last_line_end`)."""
from __future__ import annotations

import itertools

import pytest

import meshio_course as mc
from meshio_course.course.tokens import first_line_end, last_line_end, line_col, token_text


@pytest.mark.parametrize("data, offset, expected", [
    (b"ab\ncd", 4, (2, 2)),            # LF
    (b"ab\r\ncd", 5, (2, 2)),          # CR LF: one line end
    (b"ab\rcd", 4, (2, 2)),            # a lone CR
    (b"a\r\rb", 3, (3, 1)),            # two lone CRs: two line ends
    (b"a\r\n\r\nb", 5, (3, 1)),        # two CR LFs
    (b"ab\r\ncd", 3, (1, 4)),          # between the CR and the LF: the line the CR ends
    (b"ab", 0, (1, 1)),
    (b"ab\n", 99, (2, 1)),             # past the end: clamped
])
def test_line_col_counts_lf_crlf_and_a_lone_cr(data, offset, expected):
    assert line_col(data, offset) == expected


def test_the_cuts_are_line_starts_as_line_col_counts_them():
    """Over every text of up to six bytes of `a`, LF and CR: the first line end is where
    line_col's line 2 starts, and the last cut leaves no LF or CR after it."""
    for k in range(7):
        for data in map(bytes, itertools.product(b"a\n\r", repeat=k)):
            starts = [i for i in range(1, len(data) + 1) if line_col(data, i)[1] == 1]
            for stop in range(len(data) + 1):
                first = first_line_end(data, stop)
                ahead = [i for i in starts if i <= stop or (i == stop + 1 and data[stop - 1:stop + 1] == b"\r\n")]
                assert first == (ahead[0] if ahead else -1), (data, stop)
                last = last_line_end(data, stop)
                assert not set(data[last:stop]) & set(b"\r\n") and (last == 0 or data[last - 1] in b"\r\n")


@pytest.mark.parametrize("eol", ["\n", "\r\n", "\r"])
def test_every_reader_names_the_same_line_whatever_the_line_end(tmp_path, eol):
    course = tmp_path / "m.obj"
    course.write_bytes(eol.join(["3 1", "0 0 0", "1 0 0", "0 x 0", "0 1 2", ""]).encode())
    with pytest.raises(mc.CourseFormatError) as err:
        mc.read(course)
    assert (err.value.line, err.value.col) == (4, 3)
    if eol == "\r":
        return                          # a PLY header's lines end at LF (or CR LF)
    ply = tmp_path / "m.ply"
    header = ["ply", "format ascii 1.0", "element vertex 3", "property float x", "property float y",
              "property float z", "element face 1", "property list uchar int vertex_indices", "end_header"]
    ply.write_bytes(eol.join(header + ["0 0 0", "1 0 0", "0 x 0", "3 0 1 2", ""]).encode())
    with pytest.raises(mc.PlyError) as err:
        mc.load_any(ply)
    assert (err.value.line, err.value.col) == (12, 3)


def test_token_text_ends_where_a_token_ends():
    assert token_text(b"abc def", 0) == "abc"
    assert token_text(b"1.5x#c", 0) == "1.5x"
    assert token_text(b"a/b//c", 0) == "a/b"
    assert token_text(b"x" * 40, 0) == "x" * 24
    assert token_text(b"ab", 2) == ""
