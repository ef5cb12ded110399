"""The course format reader and writer: every reader rule and every error it names."""
from __future__ import annotations

import os

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import meshio_course as mc
from meshio_course import CourseFormatError
from tests.corpus import TETRA_FACES, TETRA_POINTS, tetra_text

# every test runs through both engines (conftest.py)
pytestmark = pytest.mark.usefixtures("tokenizer")


def write_text(tmp_path, text, name="m.obj"):
    p = tmp_path / name
    p.write_bytes(text.encode() if isinstance(text, str) else text)
    return p


def error_of(path, **kw) -> CourseFormatError:
    with pytest.raises(CourseFormatError) as info:
        mc.read(path, **kw)
    err = info.value
    assert "\n" not in str(err)
    assert str(path) in str(err)
    return err


# -- reader rules ---------------------------------------------------------------------

def test_reads_arrays_with_documented_types(tmp_path):
    m = mc.read(write_text(tmp_path, tetra_text()))
    assert m.points.dtype == np.float64 and m.points.shape == (4, 3)
    assert m.normals.dtype == np.float64 and m.normals.shape == (4, 3)
    assert np.issubdtype(m.faces.dtype, np.integer) and m.faces.shape == (4, 3)
    np.testing.assert_array_equal(m.points, TETRA_POINTS)
    np.testing.assert_array_equal(m.faces, TETRA_FACES)
    assert m.normals_given and m.index_base == 0 and m.warnings == []


def test_any_whitespace_comments_and_bom(tmp_path):
    text = tetra_text().replace("\n", "\r\n").replace(" ", "\t  ")
    text = "\ufeff# a course file\n// the lecture's comment style\n\n" + text.replace(
        "4 4", "4 4   // n m", 1) + "\n\n# trailing comment\n"
    m = mc.read(write_text(tmp_path, text))
    np.testing.assert_array_equal(m.faces, TETRA_FACES)
    # tokens may also be spread over lines arbitrarily
    flat = " ".join(tetra_text().split())
    np.testing.assert_array_equal(mc.read(write_text(tmp_path, flat, "flat.obj")).points, TETRA_POINTS)


@pytest.mark.parametrize("token, value", [
    ("1", 1.0), ("-2.5", -2.5), ("+.5", 0.5), ("5.", 5.0), ("1e3", 1000.0), ("1E-3", 1e-3),
    ("-1.25e+02", -125.0), ("0.1", 0.1), ("3.141592653589793238462643", 3.141592653589793),
    ("1e-310", 1e-310), ("123456789012345678901234", 1.2345678901234568e23),
    ("2.2250738585072011e-308", 2.2250738585072011e-308), ("0.30000000000000004", 0.30000000000000004),
])
def test_any_float_notation_is_correctly_rounded(tmp_path, token, value):
    text = f"1 0\n{token} 0 0\n"
    m = mc.read(write_text(tmp_path, text))
    assert m.points[0, 0] == value == float(token)


def test_float_parsing_matches_python_on_random_tokens(tmp_path):
    rng = np.random.default_rng(1)
    vals = rng.standard_normal(3000) * 10.0 ** rng.integers(-30, 30, 3000)
    fmts = ["%.17g", "%.6g", "%.3e", "%.20f", "%r"]
    tokens = [(fmts[i % len(fmts)] % v) if fmts[i % len(fmts)] != "%r" else repr(float(v))
              for i, v in enumerate(vals)]
    text = "1000 0\n" + "\n".join(" ".join(tokens[i:i + 3]) for i in range(0, 3000, 3)) + "\n"
    m = mc.read(write_text(tmp_path, text))
    np.testing.assert_array_equal(m.points.ravel(), np.array([float(t) for t in tokens]))


def test_index_base_detected_and_overridden(tmp_path):
    one = write_text(tmp_path, tetra_text(base=1), "one.obj")
    m = mc.read(one)
    assert m.index_base == 1
    np.testing.assert_array_equal(m.faces, TETRA_FACES)
    assert mc.read(write_text(tmp_path, tetra_text(base=0), "zero.obj")).index_base == 0
    # override: the same 1-based file read as 0-based is out of range at the face holding 4
    err = error_of(one, index_base=0)
    assert "out of range" in err.message and "0..3" in err.message


def test_unclear_base_warns_and_reads_zero_based(tmp_path):
    text = "4 1\n" + "0 0 0\n" * 4 + "1 2 3\n"
    m = mc.read(write_text(tmp_path, text))
    assert m.index_base == 0 and any("index base" in w for w in m.warnings)
    np.testing.assert_array_equal(m.faces, [[1, 2, 3]])


def test_missing_normals_are_computed_with_angle_weights(tmp_path):
    m = mc.read(write_text(tmp_path, tetra_text(normals=False)))
    assert not m.normals_given
    # angle-weighted normal at a tetrahedron corner: independent computation
    p, f = TETRA_POINTS, TETRA_FACES
    expect = np.zeros((4, 3))
    for tri in f:
        a, b, c = p[tri]
        n = np.cross(b - a, c - a)
        n /= np.linalg.norm(n)
        for k in range(3):
            u, v = p[tri[(k + 1) % 3]] - p[tri[k]], p[tri[(k + 2) % 3]] - p[tri[k]]
            ang = np.arccos(u @ v / np.linalg.norm(u) / np.linalg.norm(v))
            expect[tri[k]] += ang * n
    expect /= np.linalg.norm(expect, axis=1)[:, None]
    np.testing.assert_allclose(m.normals, expect, atol=1e-12)


def test_non_unit_normals_normalised_and_broken_ones_recomputed(tmp_path):
    rows = tetra_text(normals=False).split("\n")
    normals = ["0 0 -5", "0 0 0", "nan 0 1", "1e999 1 1"]
    text = "\n".join(rows[:5] + normals + rows[5:])
    m = mc.read(write_text(tmp_path, text))
    np.testing.assert_allclose(m.normals[0], [0, 0, -1])
    assert np.isfinite(m.normals).all()
    np.testing.assert_allclose(np.linalg.norm(m.normals, axis=1), 1.0)
    assert any("3 normal(s) were zero, NaN or infinite" in w for w in m.warnings)
    assert any("1 normal(s) were not unit length" in w for w in m.warnings)
    ref = mc.read(write_text(tmp_path, tetra_text(normals=False), "ref.obj"))
    np.testing.assert_allclose(m.normals[1:], ref.normals[1:], atol=1e-12)


def test_repeated_index_faces_kept_counted_no_nan(tmp_path):
    text = "3 2\n0 0 0\n1 0 0\n0 1 0\n0 1 2\n0 0 1\n"
    m = mc.read(write_text(tmp_path, text))
    assert m.n_faces == 2
    assert any("1 face(s) repeat a vertex index" in w for w in m.warnings)
    assert np.isfinite(m.normals).all()


def test_empty_mesh_and_zero_faces(tmp_path):
    m = mc.read(write_text(tmp_path, "0 0\n"))
    assert m.n_points == 0 and m.n_faces == 0
    m = mc.read(write_text(tmp_path, "2 0\n0 0 0\n1 1 1\n", "pts.obj"))
    assert m.n_points == 2 and m.n_faces == 0


def test_progress_reports_and_cancels(tmp_path):
    path = write_text(tmp_path, tetra_text())
    seen = []
    mc.read(path, progress=lambda done, total: seen.append((done, total)))
    assert seen and seen[-1][0] == seen[-1][1] == os.path.getsize(path)
    with pytest.raises(mc.ReadCancelled):
        mc.read(path, progress=lambda done, total: False)


# -- errors -----------------------------------------------------------------------------

def test_empty_file(tmp_path):
    for text in ("", "   \n\n"):
        err = error_of(write_text(tmp_path, text))
        assert "empty file" in err.message and err.line == 1


@pytest.mark.parametrize("header, what", [("-1 2", "number of vertices"), ("2.5 1", "number of vertices"),
                                          ("3 x", "expected a number"), ("3 1e2", "number of faces")])
def test_bad_header(tmp_path, header, what):
    err = error_of(write_text(tmp_path, header + "\n0 0 0\n"))
    assert what in err.message and err.line == 1


def test_too_few_tokens_says_expected_and_found(tmp_path):
    text = tetra_text(normals=False).rsplit("\n", 2)[0] + "\n"   # drop the last face line
    err = error_of(write_text(tmp_path, text))
    assert "expected 36 (with normals) or 24 (without)" in err.message
    assert "found 21" in err.message


def test_huge_header_fails_at_once_without_allocating(tmp_path):
    import tracemalloc
    path = write_text(tmp_path, "1000000000 2000000000\n" + "0 0 0\n" * 50)
    tracemalloc.start()
    err = error_of(path)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert peak < 10 << 20
    assert "found 150" in err.message and "not enough numbers" in err.message


def test_extra_tokens_after_faces(tmp_path):
    err = error_of(write_text(tmp_path, tetra_text() + "7 8\n"))
    assert "extra data" in err.message and err.line == 14 and err.col == 1


def test_ambiguous_token_count(tmp_path):
    rows = tetra_text().split("\n")
    err = error_of(write_text(tmp_path, "\n".join(rows[:8] + rows[9:])))   # 3 of 4 normal lines
    assert "expected 36" in err.message and "found 33" in err.message


def test_non_numeric_token_names_line_and_column(tmp_path):
    text = tetra_text().replace("0 1 0\n", "0 abc 0\n", 1)
    err = error_of(write_text(tmp_path, text))
    assert (err.line, err.col) == (4, 3)
    assert "coordinate y of vertex 2" in err.message and "'abc'" in err.message


@pytest.mark.parametrize("token, kind", [("nan", "NaN"), ("-inf", "infinite"), ("1e400", "infinite")])
def test_nan_or_infinite_coordinates(tmp_path, token, kind):
    text = tetra_text().replace("1 0 0\n", f"1 {token} 0\n", 1)
    err = error_of(write_text(tmp_path, text))
    assert err.line == 3 and kind in err.message and "vertex 1" in err.message


def test_non_integer_index(tmp_path):
    text = tetra_text().replace("0 1 3\n", "0 1.5 3\n", 1)
    err = error_of(write_text(tmp_path, text))
    assert "expected an integer vertex index" in err.message and err.line == 11 and err.col == 3
    text = tetra_text().replace("0 1 3\n", "0 1.0 3\n", 1)   # integral value, float syntax
    assert "integer" in error_of(write_text(tmp_path, text, "b.obj")).message


def test_index_out_of_range_names_the_face_line(tmp_path):
    text = tetra_text().replace("1 2 3\n", "1 2 9\n")
    err = error_of(write_text(tmp_path, text))
    assert err.line == 13 and "face 3" in err.message and "out of range" in err.message


def test_wavefront_obj_is_recognised(tmp_path):
    text = "# Blender\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n"
    err = error_of(write_text(tmp_path, text))
    assert "Wavefront OBJ" in err.message and "convert" in err.message


@pytest.mark.parametrize("blob", [bytes(range(256)) * 8, b"\x89PNG\r\n\x1a\n" + bytes(100),
                                  b"4 4\n\x00\x01\x02garbage"])
def test_binary_garbage(tmp_path, blob):
    err = error_of(write_text(tmp_path, blob))
    assert "binary" in err.message


def test_missing_file_is_a_format_error(tmp_path):
    err = error_of(tmp_path / "nope.obj")
    assert "no such file" in err.message


# -- writer -------------------------------------------------------------------------------

def test_write_is_zero_based_six_digits_and_reads_back(tmp_path):
    m = mc.read(write_text(tmp_path, tetra_text(base=1)))
    out = tmp_path / "out.obj"
    mc.write(out, m)
    lines = out.read_text().splitlines()
    assert lines[0] == "4 4" and lines[-1] == "1 2 3"
    again = mc.read(out)
    np.testing.assert_array_equal(again.faces, m.faces)
    np.testing.assert_allclose(again.normals, m.normals, atol=1e-6)


def test_failed_write_leaves_no_partial_file(tmp_path):
    class Broken(mc.CourseMesh):
        @property
        def normals(self):
            raise RuntimeError("disk full")
    m = Broken(TETRA_POINTS, TETRA_FACES)
    out = tmp_path / "out.obj"
    out.write_text("previous content")
    with pytest.raises(RuntimeError):
        mc.write(out, m)
    assert out.read_text() == "previous content"
    assert sorted(os.listdir(tmp_path)) == ["out.obj"]


finite = st.floats(min_value=-1e6, max_value=1e6, allow_nan=False, allow_infinity=False)


@settings(max_examples=40, deadline=None)
@given(st.integers(1, 12).flatmap(lambda n: st.tuples(
    st.lists(st.tuples(finite, finite, finite), min_size=n, max_size=n),
    st.lists(st.tuples(*[st.integers(0, n - 1)] * 3), min_size=0, max_size=20))))
def test_round_trip_property(tmp_path_factory, data):
    points, faces = data
    folder = tmp_path_factory.mktemp("rt")
    n = np.random.default_rng(len(points)).standard_normal((len(points), 3)) + 0.1
    n /= np.linalg.norm(n, axis=1)[:, None]
    m = mc.CourseMesh(np.array(points, float), np.array(faces, np.int64).reshape(-1, 3), n)
    mc.write(folder / "a.obj", m)
    back = mc.read(folder / "a.obj", index_base=0)
    expect = np.array([[float(f"{x:.6g}") for x in row] for row in m.points]).reshape(-1, 3)
    np.testing.assert_array_equal(back.points, expect)
    np.testing.assert_array_equal(back.faces, m.faces)
    np.testing.assert_allclose(back.normals, m.normals, atol=2e-6)
    mc.write(folder / "b.obj", back)
    assert (folder / "a.obj").read_text() == (folder / "b.obj").read_text()


# -- the teapot --------------------------------------------------------------------------

EXCERPT_POINTS = [[40.6266, 28.3457, -1.10804], [40.0714, 30.4443, -1.10804],
                  [40.7155, 31.1438, -1.10804], [42.0257, 30.4443, -1.10804]]
EXCERPT_NORMALS = [[-0.966742, -0.255752, 9.97231e-09], [-0.966824, 0.255443, 3.11149e-08],
                   [-0.092052, 0.995754, 4.45989e-08], [0.68205, 0.731305, 0]]


def test_teapot_reproduces_the_course_excerpt(teapot_path):
    m = mc.read(teapot_path)
    assert (m.n_points, m.n_faces) == (529, 1024)
    np.testing.assert_allclose(m.points[:4], EXCERPT_POINTS, rtol=6e-6)
    np.testing.assert_allclose(m.normals[:4], EXCERPT_NORMALS, atol=1e-6)
    # the bundled file is what the generator makes (no hand edits)
    from meshio_course.teapot import build_teapot
    fresh = build_teapot()
    np.testing.assert_allclose(m.points, fresh.points, rtol=1e-5, atol=1e-4)
    np.testing.assert_array_equal(m.faces, fresh.faces)


def test_teapot_faces_wound_outward(teapot_path):
    from meshio_course.teapot import tessellate_teapot
    points, faces, exact = tessellate_teapot()
    ok = np.linalg.norm(exact, axis=1) > 1e-9
    fn = np.cross(points[faces[:, 1]] - points[faces[:, 0]], points[faces[:, 2]] - points[faces[:, 0]])
    # each vertex's exact outward direction against the faces around it
    votes = np.zeros(len(points))
    for k in range(3):
        np.add.at(votes, faces[:, k], np.einsum("ij,ij->i", fn, exact[faces[:, k]]))
    assert (votes[ok] > 0).all()


def test_chunk_boundaries_do_not_change_the_result(tmp_path, teapot_path, monkeypatch):
    from meshio_course.course import stream as fmt
    whole = mc.read(teapot_path)
    text = "# comment that spans // the buffer\n" + teapot_path.read_text().replace("\n", "  \r\n")
    path = write_text(tmp_path, text)
    for chunk in (7, 64, 1000):          # lines longer than the buffer, and tokens across it
        monkeypatch.setattr(fmt, "CHUNK", chunk)
        m = mc.read(path)
        np.testing.assert_array_equal(m.points, whole.points)
        np.testing.assert_array_equal(m.faces, whole.faces)
        np.testing.assert_array_equal(m.normals, whole.normals)


def test_a_large_read_reports_rising_progress_and_stops_when_told(tmp_path, monkeypatch):
    from meshio_course.course import stream as fmt
    from meshio_course.teapot import build_teapot
    monkeypatch.setattr(fmt, "CHUNK", 1 << 16)               # many chunks from a 1.6 MB file
    path = tmp_path / "big.obj"
    mc.write(path, build_teapot(24))
    total = os.path.getsize(path)
    assert total > 4 * fmt.CHUNK                             # streamed, chunk by chunk
    seen = []
    mc.read(path, progress=lambda done, size: seen.append(done))
    assert len(seen) > 10 and seen == sorted(seen) and seen[-1] == total
    calls = []

    def stop_after_three(done, size):
        calls.append(done)
        return len(calls) < 3
    with pytest.raises(mc.ReadCancelled):
        mc.read(path, progress=stop_after_three)
    assert len(calls) == 3 and calls[-1] < total / 4          # it stopped, it did not read on


def test_a_header_count_too_large_for_any_file_says_so(tmp_path):
    # 2^60 got "expected a non-negative integer", which it is
    path = tmp_path / "h.course"
    path.write_text("1152921504606846976 1\n0 0 0\n")
    with pytest.raises(mc.CourseFormatError, match=r"larger than any file can hold \(2\^53 at most\)") as e:
        mc.read(path)
    assert (e.value.line, e.value.col, e.value.kind) == (1, 1, "header")
