"""The piece reader: each piece equals the same piece cut from `read`, the pieces hold every
face once, a piece costs a fraction of the whole file's memory, and every warning and error
is `read`'s own (through the compiled and the NumPy tokenizers)."""
from __future__ import annotations

import os

import numpy as np
import pytest

import meshio_course as mc
from meshio_course.course.pieces import piece_of, read_piece, used_points
from meshio_course.teapot import build_teapot
from tests import corpus

# every test runs through both engines (conftest.py)
pytestmark = pytest.mark.usefixtures("tokenizer")


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    folder = tmp_path_factory.mktemp("corpus")
    big = build_teapot(10)
    paths = corpus.write_all(folder, corpus.GOOD)
    mc.write(folder / "big.obj", big)
    mc.write(folder / "big_no_normals.obj", big, normals=False)
    paths["big"], paths["big_no_normals"] = folder / "big.obj", folder / "big_no_normals.obj"
    paths.update(corpus.write_all(folder / "bad", corpus.BAD))
    return paths


def _same(piece, ref, exact_normals=True):
    np.testing.assert_array_equal(piece.point_ids, ref.point_ids)
    np.testing.assert_array_equal(piece.mesh.faces, ref.mesh.faces)
    np.testing.assert_array_equal(piece.mesh.points, ref.mesh.points)
    if exact_normals:
        np.testing.assert_array_equal(piece.mesh.normals, ref.mesh.normals)
    else:                      # computed over the faces around each point, summed in another order
        np.testing.assert_allclose(piece.mesh.normals, ref.mesh.normals, rtol=0, atol=1e-12)
    assert piece.mesh.warnings == ref.mesh.warnings
    assert (piece.first_face, piece.n_points, piece.n_faces) == (ref.first_face, ref.n_points, ref.n_faces)
    assert (piece.mesh.index_base, piece.mesh.normals_given) == (ref.mesh.index_base, ref.mesh.normals_given)


@pytest.mark.parametrize("name", sorted(corpus.GOOD) + ["big", "big_no_normals"])
@pytest.mark.parametrize("pieces", [1, 2, 3, 7])
def test_each_piece_is_the_piece_of_the_whole_mesh(files, name, pieces):
    whole = mc.read(files[name])
    exact = whole.normals_given and "broken" not in name
    for k in range(pieces):
        _same(read_piece(files[name], k, pieces), piece_of(whole, k, pieces), exact)


@pytest.mark.parametrize("pieces", [2, 5])
def test_the_pieces_hold_every_face_once_and_only_the_points_they_use(files, pieces):
    whole = mc.read(files["big"])
    parts = [read_piece(files["big"], k, pieces) for k in range(pieces)]
    faces = np.concatenate([p.point_ids[p.mesh.faces] for p in parts])
    np.testing.assert_array_equal(faces, whole.faces)              # in order, none lost or twice
    for p in parts:
        assert np.array_equal(np.unique(p.mesh.faces), np.arange(p.mesh.n_points))
        np.testing.assert_array_equal(p.mesh.points, whole.points[p.point_ids])


def test_more_pieces_than_faces_gives_empty_pieces(files):
    parts = [read_piece(files["tetra"], k, 6) for k in range(6)]
    assert [p.mesh.n_faces for p in parts] == [0, 1, 1, 0, 1, 1]
    assert parts[0].mesh.n_points == 0 and parts[1].mesh.n_points == 3


@pytest.mark.parametrize("name", sorted(corpus.BAD))
@pytest.mark.parametrize("pieces", [2, 3])
def test_the_same_errors_as_read(files, name, pieces):
    with pytest.raises(mc.CourseFormatError) as expected:
        mc.read(files[name])
    for k in range(pieces):
        with pytest.raises(mc.CourseFormatError) as got:
            read_piece(files[name], k, pieces)
        assert str(got.value) == str(expected.value)


def test_index_base_override_and_its_errors(files):
    with pytest.raises(mc.CourseFormatError) as expected:
        mc.read(files["one_based"], index_base=0)
    with pytest.raises(mc.CourseFormatError) as got:
        read_piece(files["one_based"], 1, 2, index_base=0)
    assert str(got.value) == str(expected.value)
    _same(read_piece(files["unclear_base"], 0, 2, index_base=1),
          piece_of(mc.read(files["unclear_base"], index_base=1), 0, 2))
    with pytest.raises(ValueError, match="index_base"):
        read_piece(files["tetra"], 0, 2, index_base=2)
    with pytest.raises(ValueError, match="piece"):
        read_piece(files["tetra"], 2, 2)


def test_progress_rises_to_the_end_and_cancels(files):
    seen = []
    read_piece(files["big_no_normals"], 1, 2, progress=lambda done, total: seen.append((done, total)))
    assert len(seen) > 4 and seen == sorted(seen) and seen[-1][0] == seen[-1][1]
    assert seen[-1][1] >= 3 * os.path.getsize(files["big_no_normals"])
    calls = []
    with pytest.raises(mc.ReadCancelled):
        read_piece(files["big"], 0, 2, progress=lambda done, total: calls.append(done) or len(calls) < 3)
    assert len(calls) == 3


def _tetra_with(head: str) -> str:
    return head + corpus.tetra_text().split("\n", 1)[1]


# files whose header, tokens and normals reach across small chunks (256 bytes)
EDGES = {
    "header_after_many_chunks": "# comment\n" * 200 + corpus.tetra_text(),
    "header_split_across_chunks": _tetra_with("4\n" + "# comment\n" * 100 + "4\n"),
    "comments_glued_to_tokens": _tetra_with("4 4#c\n").replace("1 0 0\n", "1 0 0//c\n", 1),
    "digits_16_to_19": _tetra_with("4 4\n").replace("1 0 0\n", "1.0000000000000001110 0 -12345678901234567e-16\n", 1),
    "normals_at_the_ends_of_floats": "3 1\n0 0 0\n1 0 0\n0 1 0\n" + "# pad\n" * 60
                                     + "1e-161 0 0\n1.7e308 0.577 0.577\n3e-320 4e-320 0\n0 1 2\n",
}
# bad input found only after the first chunk, where `read`'s first look does not reach
LATE_BAD = {
    "word": "# pad\n" * 60 + corpus.BAD["word"],
    "nan_header_split": "nan\n" + "# pad\n" * 60 + "1\n0 0 0\n",
    "fraction_header_split": "3\n" + "# pad\n" * 60 + "1.5\n0 0 0\n1 0 0\n0 1 0\n0 1 2\n",
    "nan_coordinate": "# pad\n" * 60 + corpus.BAD["nan_coordinate"],
    "index_out_of_range": corpus.BAD["index_out_of_range"].replace("\n", "\n# pad\n" * 8),
    "float_index": corpus.BAD["float_index"].replace("\n", "\n# pad 0.5 // 1e3\n" * 8),
}


@pytest.fixture
def small_chunks(monkeypatch):
    from meshio_course.course import stream as fmt
    monkeypatch.setattr(fmt, "CHUNK", 256)


@pytest.mark.parametrize("name", sorted(EDGES))
def test_pieces_stream_files_whose_parts_cross_chunks(tmp_path, small_chunks, monkeypatch, name):
    path = corpus.write_all(tmp_path, {name: EDGES[name]})[name]
    whole = mc.read(path)
    expected = [piece_of(whole, k, 2) for k in range(2)]
    import meshio_course.course.pieces as pieces
    monkeypatch.setattr(pieces, "piece_of", lambda *a: pytest.fail("fell back to read"))
    for k in range(2):
        _same(read_piece(path, k, 2), expected[k])


@pytest.mark.parametrize("name", sorted(LATE_BAD))
def test_bad_input_beyond_the_first_chunk_gives_reads_error(tmp_path, small_chunks, name):
    path = corpus.write_all(tmp_path, {name: LATE_BAD[name]})[name]
    with pytest.raises(mc.CourseFormatError) as expected:
        mc.read(path)
    for k in range(2):
        with pytest.raises(mc.CourseFormatError) as got:
            read_piece(path, k, 2)
        assert str(got.value) == str(expected.value)


@pytest.mark.parametrize("spread", [2000, 10 ** 9])      # a band of points (the mask), scattered (a sort)
@pytest.mark.parametrize("inplace", [False, True])
@pytest.mark.parametrize("dtype", [np.int64, np.int32])
@pytest.mark.parametrize("block", [None, 7])                # indices in blocks of a few
def test_used_points_are_uniques_ids_and_searchsorteds_faces(spread, inplace, dtype, block, monkeypatch):
    if block:
        import meshio_course.course.pieces as pieces
        monkeypatch.setattr(pieces, "_INDICES", block)
    rng = np.random.default_rng(7)
    faces = (5000 + rng.integers(0, spread, size=(1000, 3))).astype(dtype)
    ids = np.unique(faces)
    local = np.searchsorted(ids, faces)
    given = faces.copy()
    got_ids, got_local = used_points(given, inplace=inplace)
    np.testing.assert_array_equal(got_ids, ids)
    np.testing.assert_array_equal(got_local, local)
    assert got_ids.dtype == np.int64 and got_local.dtype == dtype
    if not inplace:
        np.testing.assert_array_equal(given, faces)
    empty_ids, empty_local = used_points(np.zeros((0, 3), np.int64))
    assert empty_ids.shape == (0,) and empty_local.shape == (0, 3)
