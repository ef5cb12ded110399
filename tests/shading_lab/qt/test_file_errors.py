"""shading_lab.qt.file_errors: `LoadError.of` keeps the reader's one line (naming the file) and what
the reader said about it (kind, format, line, column); in English the summary is that line, in
Korean the window's own words with the same line and column."""
from __future__ import annotations

import pytest

from meshio_course.errors import CourseFormatError, PlyError
from shading_lab.qt import language
from shading_lab.qt.file_errors import LoadError, lead, status_text, summary


@pytest.fixture
def english(qapp):
    language.set_language("en")
    yield
    language.set_language("en")


def test_a_readers_error_keeps_its_line_and_what_it_said(english):
    exc = CourseFormatError("/data/teapot.obj", 4, 5, "expected a number, found 'x'", "number")
    e = LoadError.of("/data/teapot.obj", exc)
    assert str(e) == "/data/teapot.obj:4:5: expected a number, found 'x'"
    assert (e.kind, e.format, e.line, e.col) == ("number", "course", 4, 5)
    assert lead(e) == "Could not open teapot.obj"
    assert summary(e) == str(e)                                   # English: the reader's own line
    assert status_text(e) == "Could not open teapot.obj - /data/teapot.obj:4:5: expected a number, found 'x'"
    ply = LoadError.of("/d/m.ply", PlyError("/d/m.ply", None, None, "not a PLY file", "format"))
    assert (ply.kind, ply.format, ply.line, ply.col) == ("format", "ply", None, None)


def test_another_error_gets_the_path_its_first_line_and_the_kind_given(english):
    e = LoadError.of("/d/big.course", MemoryError("cannot allocate\nsecond line"), "memory")
    assert str(e) == "/d/big.course: cannot allocate" and e.kind == "memory" and e.format == ""
    assert str(LoadError.of("/d/x.stl", RuntimeError())) == "/d/x.stl: RuntimeError"
    named = LoadError.of("/d/x.stl", OSError("x.stl: permission denied"))
    assert str(named) == "x.stl: permission denied" and named.kind == "unexpected"   # already names it


def test_in_korean_the_summary_says_where_in_the_windows_words(english):
    e = LoadError.of("/data/teapot.obj", CourseFormatError("/data/teapot.obj", 4, 5, "expected a number", "number"))
    assert language.set_language("ko")
    said = summary(e)
    assert said != str(e) and "4" in said and "5" in said and "expected a number" not in said
    assert "teapot.obj" in lead(e) and not lead(e).startswith("Could not open")
    assert status_text(e).endswith(said)
    without_col = LoadError.of("/d/m.obj", CourseFormatError("/d/m.obj", 7, None, "bad", "count"))
    assert "7" in summary(without_col) and summary(without_col) != summary(e)
