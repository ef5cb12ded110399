"""The shared read, N processes simulated as threads (`collective.in_threads`): each piece is
the piece cut from `read` (the same points, faces, ids and warnings; given normals bit for
bit, computed ones the NumPy normals of the whole mesh bit for bit), without falling back to
`read` on a good file; each process reads only about its share of the bytes; every bad file
gives `read`'s error in every process."""
from __future__ import annotations

import io

import numpy as np
import pytest

import meshio_course as mc
from meshio_course.course import exchange, parallel
from meshio_course.course.collective import in_threads
from meshio_course.course.parallel import read_shared
from meshio_course.course.pieces import piece_of, read_piece
from meshio_course.normals import _numpy as numpy_normals
from meshio_course.teapot import build_teapot
from tests import corpus

from .test_pieces import EDGES, LATE_BAD

pytestmark = pytest.mark.usefixtures("tokenizer")


def _spread(mesh: mc.CourseMesh, base: int = 0, normals: bool = True) -> str:
    """The mesh with one token per line, comments between them and glued to them, CR LF ends."""
    rows = [f"{mesh.n_points}\r\n# the header, spread\r\n{mesh.n_faces} // m\r\n"]
    cols = [mesh.points] + ([mesh.normals] if normals else [])
    for block in cols:
        rows += [f"{float(x)!r}\r\n" for x in block.reshape(-1)]
    rows += [f"{i + base}#c\r\n" for i in mesh.faces.reshape(-1)]
    return "".join(rows)


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    folder = tmp_path_factory.mktemp("shared")
    big = build_teapot(10)
    paths = corpus.write_all(folder, corpus.GOOD)
    mc.write(folder / "big.obj", big)
    mc.write(folder / "big_no_normals.obj", big, normals=False)
    more = {"spread_one_based": _spread(big, 1), "spread_no_normals": _spread(big, 0, normals=False)}
    paths.update(corpus.write_all(folder, more))
    paths["big"], paths["big_no_normals"] = folder / "big.obj", folder / "big_no_normals.obj"
    paths.update(corpus.write_all(folder / "bad", corpus.BAD))
    return paths


@pytest.fixture
def no_fallback(monkeypatch):
    monkeypatch.setattr(parallel, "_ask_read", lambda *a: pytest.fail("fell back to read"))


def _check(piece, ref, whole):
    np.testing.assert_array_equal(piece.point_ids, ref.point_ids)
    np.testing.assert_array_equal(piece.mesh.faces, ref.mesh.faces)
    np.testing.assert_array_equal(piece.mesh.points, ref.mesh.points)
    if whole.normals_given and not any("recomputed" in w for w in whole.warnings):
        np.testing.assert_array_equal(piece.mesh.normals, ref.mesh.normals)
    else:                  # computed: NumPy's sums here, the compiled kernels' in `read`
        np.testing.assert_allclose(piece.mesh.normals, ref.mesh.normals, rtol=0, atol=1e-12)
    assert piece.mesh.warnings == ref.mesh.warnings
    assert (piece.first_face, piece.n_points, piece.n_faces) == (ref.first_face, ref.n_points, ref.n_faces)
    assert (piece.mesh.index_base, piece.mesh.normals_given) == (ref.mesh.index_base, ref.mesh.normals_given)


@pytest.mark.parametrize("name", sorted(corpus.GOOD) + ["big", "big_no_normals", "spread_one_based",
                                                        "spread_no_normals"])
@pytest.mark.parametrize("ranks", [2, 3, 7])
def test_each_piece_is_the_piece_of_the_whole_mesh(files, no_fallback, name, ranks):
    whole = mc.read(files[name])
    parts = in_threads(ranks, lambda g: read_shared(files[name], g))
    for k in range(ranks):
        _check(parts[k], piece_of(whole, k, ranks), whole)


def test_the_three_readers_warn_alike_of_off_and_broken_normals(tmp_path, no_fallback):
    """Normals off unit length and broken ones at the start, middle and end of the section (so
    that ranks and pieces hold different numbers of them): `read`, `read_piece` and `read_shared`
    give the same warnings, the shared read's per-range counts adding up to the whole file's."""
    mesh = build_teapot(10)
    n = mesh.n_points
    normals = mesh.normals.copy()
    off, broken = [0, 1, n // 2, n - 2], [2, n // 3, n // 2 + 1, n - 1]
    normals[off] *= 3.0
    normals[broken] = [[0.0, 0.0, 0.0], [np.nan, 0.0, 1.0], [np.inf, 1.0, 1.0], [0.0, 0.0, 0.0]]
    path = tmp_path / "faults.obj"
    mc.write(path, mc.CourseMesh(mesh.points, mesh.faces, normals))
    repeated = mc.read(path).warnings[0]
    expected = [repeated, "4 normal(s) were not unit length (normalised)",
                "4 normal(s) were zero, NaN or infinite (recomputed with angle weights)"]
    assert "repeat a vertex index" in repeated and mc.read(path).warnings == expected
    for k in (2, 3, 7):
        assert [read_piece(path, j, k).mesh.warnings for j in range(k)] == [expected] * k
        assert [p.mesh.warnings for p in in_threads(k, lambda g: read_shared(path, g))] == [expected] * k


@pytest.mark.parametrize("name", sorted(EDGES))
def test_files_whose_parts_cross_chunks_and_ranges(tmp_path, monkeypatch, no_fallback, name):
    from meshio_course.course import stream
    monkeypatch.setattr(stream, "CHUNK", 256)
    path = corpus.write_all(tmp_path, {name: EDGES[name]})[name]
    whole = mc.read(path)
    for ranks in (2, 5):
        parts = in_threads(ranks, lambda g: read_shared(path, g))
        for k in range(ranks):
            _check(parts[k], piece_of(whole, k, ranks), whole)


def test_given_normals_are_bits_and_pieces_hold_every_face_once(files, no_fallback):
    whole = mc.read(files["big"])
    parts = in_threads(4, lambda g: read_shared(files["big"], g))
    faces = np.concatenate([p.point_ids[p.mesh.faces] for p in parts])
    np.testing.assert_array_equal(faces, whole.faces)
    for p in parts:
        np.testing.assert_array_equal(p.mesh.normals, whole.normals[p.point_ids])


@pytest.mark.parametrize("name", ["big", "big_no_normals"])
def test_faces_travel_as_int32_or_int64(files, no_fallback, monkeypatch, name):
    """Faces travel in 4 bytes an index where every index fits, else in 8 (forced here):
    the same pieces, the faces int64 both ways."""
    whole = mc.read(files[name])
    sent = []
    real = parallel.send_faces

    def send_faces(group, parts, narrow, release):
        sent.append(narrow)
        return real(group, parts, narrow, release)

    monkeypatch.setattr(parallel, "send_faces", send_faces)
    for wide in (False, True):
        if wide:
            monkeypatch.setattr(parallel, "_INT32", whole.n_points - 1)
        parts = in_threads(3, lambda g: read_shared(files[name], g))
        for k in range(3):
            _check(parts[k], piece_of(whole, k, 3), whole)
            assert parts[k].mesh.faces.dtype == np.int64
    assert sent == [True] * 3 + [False] * 3


@pytest.mark.parametrize("block", [1 << 20, 1000])
def test_computed_normals_are_the_serial_numpy_bits(files, no_fallback, monkeypatch, block):
    monkeypatch.setattr(numpy_normals, "_BLOCK", block)      # shares that cut the sums' blocks
    whole = mc.read(files["big_no_normals"])
    serial = numpy_normals.vertex_normals(whole.points, whole.faces)
    for ranks in (2, 3):
        parts = in_threads(ranks, lambda g: read_shared(files["big_no_normals"], g))
        users = np.bincount(np.concatenate([p.point_ids for p in parts]), minlength=whole.n_points)
        assert (users > 1).sum() > 10                        # points the faces of several pieces use
        for p in parts:
            np.testing.assert_array_equal(p.mesh.normals, serial[p.point_ids])


def _renumbered(mesh: mc.CourseMesh, order: np.ndarray, n: int) -> mc.CourseMesh:
    """The mesh with point k moved to index order[k] of n points (the others unused, at the origin)."""
    points, normals = np.zeros((n, 3)), np.tile([0.0, 0.0, 1.0], (n, 1))
    points[order], normals[order] = mesh.points, mesh.normals
    return mc.CourseMesh(points, order[mesh.faces], normals)


@pytest.mark.parametrize("layout", ["shuffled", "gaps"])
@pytest.mark.parametrize("rows", [None, 5])             # rows picked out of a band a few at a time
def test_points_fetched_as_bands_or_rows(tmp_path, no_fallback, monkeypatch, layout, rows):
    """An owner sends a band of its rows where the ids asked span at most twice their number,
    else the rows asked: both ways, and bands with gaps, give the same pieces."""
    if rows:
        monkeypatch.setattr(exchange, "_PICK", rows)
    mesh = build_teapot(10)
    n = mesh.n_points
    rng = np.random.default_rng(5)
    order = rng.permutation(n) if layout == "shuffled" else 2 * np.arange(n)
    path = tmp_path / "mesh.obj"
    mc.write(path, _renumbered(mesh, order, int(order.max()) + 1))
    seen = []
    real = exchange._banded

    def banded(ids):
        seen.append(real(ids))
        return seen[-1]

    monkeypatch.setattr(exchange, "_banded", banded)
    whole = mc.read(path)
    for ranks in (2, 3):
        parts = in_threads(ranks, lambda g: read_shared(path, g))
        for k in range(ranks):
            _check(parts[k], piece_of(whole, k, ranks), whole)
    assert any(seen) and (layout == "gaps" or not all(seen)), seen


class _Counting(io.RawIOBase):
    def __init__(self, f, tally):
        self.f, self.tally = f, tally

    def readinto(self, b):
        got = self.f.readinto(b)
        self.tally[0] += got
        return got

    def read(self, k=-1):
        data = self.f.read(k)
        self.tally[0] += len(data)
        return data

    def seek(self, *a):
        return self.f.seek(*a)

    def fileno(self):
        return self.f.fileno()

    def readable(self):
        return True

    def close(self):
        self.f.close()


def test_each_process_reads_about_its_share_of_the_bytes(files, monkeypatch):
    tallies = {}
    real = parallel.open_mesh

    def counting(path):
        import threading
        tally = tallies.setdefault(threading.get_ident(), [0])
        return _Counting(real(path), tally)

    monkeypatch.setattr(parallel, "open_mesh", counting)
    size = files["big"].stat().st_size
    in_threads(2, lambda g: read_shared(files["big"], g))
    read_bytes = sorted(t[0] for t in tallies.values())
    assert len(read_bytes) == 2 and sum(read_bytes) < 1.1 * size
    assert max(read_bytes) < 0.6 * size, read_bytes


@pytest.mark.parametrize("name", sorted(corpus.BAD))
def test_the_same_errors_as_read_in_every_process(files, name):
    with pytest.raises(mc.CourseFormatError) as expected:
        mc.read(files[name])
    for ranks in (2, 3):
        got = in_threads(ranks, lambda g: _error(files[name], g))
        assert got == [str(expected.value)] * ranks


@pytest.mark.parametrize("name", sorted(LATE_BAD))
def test_bad_input_in_any_range_gives_reads_error(tmp_path, monkeypatch, name):
    from meshio_course.course import stream
    monkeypatch.setattr(stream, "CHUNK", 256)
    path = corpus.write_all(tmp_path, {name: LATE_BAD[name]})[name]
    with pytest.raises(mc.CourseFormatError) as expected:
        mc.read(path)
    assert in_threads(4, lambda g: _error(path, g)) == [str(expected.value)] * 4


def _error(path, group, **kw):
    try:
        read_shared(path, group, **kw)
    except mc.CourseFormatError as e:
        return str(e)
    return None


def test_index_base_override_errors_and_cancel(files):
    with pytest.raises(mc.CourseFormatError) as expected:
        mc.read(files["one_based"], index_base=0)
    assert in_threads(2, lambda g: _error(files["one_based"], g, index_base=0)) == [str(expected.value)] * 2
    whole = mc.read(files["unclear_base"], index_base=1)
    parts = in_threads(2, lambda g: read_shared(files["unclear_base"], g, index_base=1))
    for k in range(2):
        _check(parts[k], piece_of(whole, k, 2), whole)
    with pytest.raises(ValueError, match="index_base"):
        in_threads(2, lambda g: read_shared(files["tetra"], g, index_base=2))
    with pytest.raises(mc.ReadCancelled):       # one process cancels: every process stops
        in_threads(2, lambda g: read_shared(files["big"], g, progress=lambda d, t: g.rank == 0))
