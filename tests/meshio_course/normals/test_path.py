"""The path a mesh's vertex normals take (`_path.path_for`: threads, renumbered or not) is decided by
the data alone, the same on every call; and the normals do not depend on the vertices' order:
the same bits in the file's order, sorted by coordinate and shuffled, once the permutation is
undone.

The promise (meshio_course/normals/__init__.py): every vertex sums its faces in face order, so
renumbering the vertices (as the caller may, or as the kernels do internally for locality)
changes no bit.  The mesh is the teapot at 40 steps (102,400 triangles), large enough for the
kernels to renumber the sorted and shuffled orders and to leave the file's order as it is.
"""
from __future__ import annotations

import numpy as np
import pytest

from meshio_course.normals import WEIGHTINGS, _kernels, _numpy, _path, vertex_normals, vertex_normals_report
from meshio_course.teapot import tessellate_teapot

STEPS = 40


def permuted(p, f, perm):
    """The mesh with vertex perm[i] renumbered i (faces keep their order and corners)."""
    inv = np.empty_like(perm)
    inv[perm] = np.arange(perm.size)
    return p[perm], inv[f]


@pytest.fixture(scope="module")
def orders():
    p, f, _ = tessellate_teapot(STEPS)
    assert f.shape[0] >= _path.RENUMBER_MIN_FACES
    rng = np.random.default_rng(3)
    perms = {"file": np.arange(p.shape[0]),
             "sorted": np.lexsort((p[:, 2], p[:, 1], p[:, 0])),
             "random": rng.permutation(p.shape[0])}
    return {name: (*permuted(p, f, perm), perm) for name, perm in perms.items()}


def test_the_kernels_renumber_the_scattered_orders_only(orders):
    chosen = {name: _path.path_for(f, p.shape[0]).renumbered for name, (p, f, _) in orders.items()}
    assert chosen == {"file": False, "sorted": True, "random": True}
    p, f, _ = orders["file"]
    shuffled_faces = f[np.random.default_rng(4).permutation(f.shape[0])]
    path = _path.path_for(shuffled_faces, p.shape[0])
    assert not path.renumbered                     # no numbering helps those
    assert path.scattered                          # their sums take two passes


def test_faces_in_no_order_over_packed_vertices_take_the_plain_path():
    """A triangle soup (no face shares a vertex, each face's own three in a row) is incoherent,
    but every window touches packed vertices: one pass is best there."""
    m = _path.RENUMBER_MIN_FACES
    f = np.arange(3 * m).reshape(m, 3)
    loc = _path.locality(f, 3 * m)
    assert not loc.coherent and not loc.scattered
    path = _path.path_for(f, 3 * m)
    assert not path.renumbered and not path.scattered


def face_orders(f):
    """The teapot's faces (patch by patch, rows of STEPS cells, two triangles a cell) by columns, by
    tiles of 16 x 16 cells, and rows of all patches interleaved (more than one new vertex per
    face in a window of 512 faces)."""
    cell = np.arange(f.shape[0]) // 2
    patch, row, col = cell // STEPS ** 2, cell % STEPS ** 2 // STEPS, cell % STEPS
    return {"columns": np.lexsort((row, col, patch)),
            "tiles": np.lexsort((col, row, col // 16, row // 16, patch)),
            "interleaved": np.lexsort((col, patch, row))}


def test_coherent_faces_in_any_order_are_renumbered_when_their_vertices_are_scattered(orders):
    for name, order in face_orders(orders["file"][1]).items():
        for vertices in ("file", "sorted", "random"):
            p, f, _ = orders[vertices]
            loc = _path.locality(f[order], p.shape[0])
            assert loc.coherent, (name, vertices)
            assert _path.path_for(f[order], p.shape[0]).renumbered == (vertices != "file"), (name, vertices)
    p, f, _ = orders["file"]
    interleaved = f[face_orders(f)["interleaved"]]
    loc = _path.locality(interleaved, p.shape[0])
    assert loc.touched > loc.faces                # the old rule's limit: at most one vertex a face


@pytest.fixture(scope="module")
def large():
    """A mesh above PARALLEL_MIN_FACES, with its vertices sorted (so renumbered) and not."""
    p, f, _ = tessellate_teapot(64)
    assert f.shape[0] >= _path.PARALLEL_MIN_FACES
    return {"file": (p, f), "sorted": permuted(p, f, np.lexsort((p[:, 2], p[:, 1], p[:, 0])))}


@pytest.mark.parametrize("vertices", ["file", "sorted"])
def test_the_same_input_takes_the_same_path_on_every_call(large, vertices, monkeypatch):
    """The kernels that run, call after call, are the ones path_for names, and path_for answers
    from the arrays' values alone (a copy gets the same answer; a clock that jumps changes
    nothing)."""
    p, f = large[vertices]
    ran = []

    def spy(name, fn):
        def run(*args):
            ran.append(name)
            return fn(*args)
        monkeypatch.setattr(_kernels, fn.__name__, run)
    spy("renumbered", _kernels._vertex_normals_renumbered)
    spy("parallel", _kernels._vertex_normals_par)
    spy("serial", _kernels._vertex_normals_serial)
    ticks = iter(np.random.default_rng(5).random(10_000) * 1e3)
    monkeypatch.setattr("time.perf_counter", lambda: float(next(ticks)))
    monkeypatch.setattr("time.monotonic", lambda: float(next(ticks)))
    path = _path.path_for(f, p.shape[0])
    first = vertex_normals(p, f, "area")
    for _ in range(11):
        assert np.array_equal(vertex_normals(p, f, "area"), first)
        assert _path.path_for(f.copy(), p.shape[0]) == path
    want = "renumbered" if path.renumbered else ("parallel" if path.threads > 1 else "serial")
    assert ran == [want] * 12
    assert path.renumbered == (vertices == "sorted")
    assert path.threads == (_path.THREADS if _path.THREADS >= _path.PARALLEL_MIN_CPUS else 1)


@pytest.mark.parametrize("threads", [1, 2])
@pytest.mark.parametrize("weighting", WEIGHTINGS)
def test_the_same_bits_in_every_vertex_order(orders, weighting, threads, monkeypatch):
    monkeypatch.setattr(_path, "FORCE_THREADS", threads)
    results = {}
    for name, (p, f, perm) in orders.items():
        n = vertex_normals(p, f, weighting)
        back = np.empty_like(n)
        back[perm] = n
        results[name] = back
    for name in ("sorted", "random"):
        assert np.array_equal(results[name], results["file"]), (weighting, threads, name)
    p, f, _ = orders["file"]
    np.testing.assert_allclose(results["random"], _numpy.vertex_normals(p, f, weighting),
                               rtol=0, atol=1e-12)


def test_renumbered_meshes_keep_every_rule(orders):
    """Isolated and cancelled vertices and bad indices, on a shuffled (renumbered) mesh."""
    p, f, perm = orders["random"]
    assert _path.path_for(f, p.shape[0]).renumbered
    n = p.shape[0]
    p2 = np.concatenate([p, [[5.0, 0, 0]]])                 # vertex n: on no face
    f2 = np.concatenate([f, f[:1][:, [0, 2, 1]]])           # face 0 again, wound oppositely
    normals, rep = vertex_normals_report(p2, f2, "area")
    assert list(rep.isolated) == [n]
    d = p2[n] - (p2.min(0) + p2.max(0)) / 2
    np.testing.assert_allclose(normals[n], d / np.linalg.norm(d), atol=1e-15)
    assert np.isfinite(normals).all()
    bad = f.copy()
    bad[77777, 2] = -4
    with pytest.raises(ValueError, match="face 77777 index out of range: found -4"):
        vertex_normals(p, bad, "angle")


@pytest.fixture(scope="module")
def shuffled(orders):
    """The teapot's faces shuffled, in each vertex order (the scattered path)."""
    order = np.random.default_rng(6).permutation(orders["file"][1].shape[0])
    return {name: (p, f[order], perm) for name, (p, f, perm) in orders.items()}


@pytest.mark.parametrize("threads", [1, 2])
@pytest.mark.parametrize("weighting", WEIGHTINGS)
def test_shuffled_faces_give_the_serial_kernels_bits_in_every_vertex_order(shuffled, weighting, threads,
                                                                           monkeypatch):
    """The two passes of the scattered path add the same terms in the same order as the one pass
    of the serial kernel: the same bits, on any threads, in every vertex order."""
    monkeypatch.setattr(_path, "FORCE_THREADS", threads)
    results = {}
    for name, (p, f, perm) in shuffled.items():
        assert _path.path_for(f, p.shape[0]).scattered, name
        n = vertex_normals(p, f, weighting)
        back = np.empty_like(n)
        back[perm] = n
        results[name] = back
    p, f, _ = shuffled["file"]
    monkeypatch.setattr(_path, "FORCE_RENUMBER", False)       # the plain path, one pass
    monkeypatch.setattr(_path, "FORCE_THREADS", 1)
    assert not _path.path_for(f, p.shape[0]).scattered
    plain = vertex_normals(p, f, weighting)
    for name in shuffled:
        assert np.array_equal(results[name], plain), (weighting, threads, name)


@pytest.mark.parametrize("threads", [1, 2])
def test_the_scattered_path_keeps_every_rule(shuffled, threads, monkeypatch):
    """Isolated and cancelled vertices, repeated indices and the first bad index, on shuffled
    faces: the same normals and report as the plain path."""
    p, f, _ = shuffled["random"]
    n = p.shape[0]
    p2 = np.concatenate([p, [[5.0, 0, 0], [6.0, 0, 0], [6.0, 1, 0], [6.0, 0, 1]]])  # n: on no face
    extra = [[n + 1, n + 2, n + 3], [n + 1, n + 3, n + 2], [0, 0, 1]]     # cancelling; repeated
    f2 = np.concatenate([f[:50000], extra, f[50000:]])
    monkeypatch.setattr(_path, "FORCE_THREADS", threads)
    assert _path.path_for(f2, n + 4).scattered
    normals, rep = vertex_normals_report(p2, f2, "area")
    assert list(rep.isolated) == [n]
    assert list(rep.cancelled) == [n + 1, n + 2, n + 3]
    monkeypatch.setattr(_path, "FORCE_RENUMBER", False)
    monkeypatch.setattr(_path, "FORCE_THREADS", 1)
    plain, plain_rep = vertex_normals_report(p2, f2, "area")
    assert np.array_equal(normals, plain)
    assert repr(rep) == repr(plain_rep)
    monkeypatch.undo()
    monkeypatch.setattr(_path, "FORCE_THREADS", threads)
    bad = f.copy()
    bad[90000, 1] = n
    bad[77777, 2] = -4
    assert _path.path_for(bad, n).scattered
    with pytest.raises(ValueError, match="face 77777 index out of range: found -4"):
        vertex_normals(p, bad, "angle")


def test_shuffled_faces_take_every_cpu(large, orders):
    """The scattered path's threads split the faces, so it takes them on two CPUs as well, and
    from its first size on (the teapot at 40 steps, below PARALLEL_MIN_FACES)."""
    for p, f in (large["file"], orders["file"][:2]):
        shuffled_faces = f[np.random.default_rng(7).permutation(f.shape[0])]
        assert _path.path_for(shuffled_faces, p.shape[0]) == _path.Path(_path.THREADS, False, True)
    assert orders["file"][1].shape[0] < _path.PARALLEL_MIN_FACES
