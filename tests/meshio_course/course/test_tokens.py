"""The token rules' one `line_col`: a line ends at LF, CR LF or a lone CR, in every reader."""
from __future__ import annotations

import pytest

import meshio_course as mc
from meshio_course.course.tokens import line_col, token_text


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
