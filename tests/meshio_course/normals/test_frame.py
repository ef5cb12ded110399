"""Vertex normals at the ends of floating point, and the same bits however many threads run.

The promise (meshio_course/normals/__init__.py): never NaN or Inf, unit length, a ValueError
for invalid input, for any coordinates between the smallest subnormal and the largest finite
double; large meshes give the same result run after run and for any number of threads.
"""
from __future__ import annotations

import numpy as np
import pytest

from meshio_course.normals import WEIGHTINGS, _path, vertex_normals
from meshio_course.normals import _kernels as K
from meshio_course.teapot import tessellate_teapot


def assert_unit(p, f, weightings=WEIGHTINGS, label=""):
    for w in weightings:
        n = vertex_normals(p, f, w)
        assert np.isfinite(n).all(), (label, w)
        np.testing.assert_allclose(np.linalg.norm(n, axis=1), 1.0, rtol=0, atol=1e-12, err_msg=f"{label} {w}")


def test_triangles_near_the_largest_double():
    rng = np.random.default_rng(5)
    for _ in range(200):
        assert_unit(rng.uniform(-1, 1, (3, 3)) * 1.7e308, [[0, 1, 2]])


def test_isolated_vertices_near_the_largest_double():
    """Vertices no face touches take the direction from the box's centre (+z on the centre)."""
    for w in WEIGHTINGS:
        one = vertex_normals(np.array([[1.7e308, 1.7e308, 1.7e308]]), np.zeros((0, 3), int), w)
        np.testing.assert_array_equal(one, [[0.0, 0.0, 1.0]])
        two = vertex_normals(np.array([[1.7e308, 1.7e308, 1.7e308], [1.6e308, 1.7e308, 1.7e308]]),
                             np.zeros((0, 3), int), w)
        np.testing.assert_array_equal(two, [[1.0, 0.0, 0.0], [-1.0, 0.0, 0.0]])
    rng = np.random.default_rng(6)
    for _ in range(100):
        p = np.vstack([rng.uniform(-1, 1, (3, 3)), rng.uniform(0.9, 1, (2, 3)) * 1.7e308])
        assert_unit(p, [[0, 1, 2]])


def test_subnormal_points():
    p = np.array([[0, 0, 0], [5e-324, 0, 0], [0, 5e-324, 0]])
    for w in WEIGHTINGS:
        np.testing.assert_array_equal(vertex_normals(p, [[0, 1, 2]], w), np.tile([0.0, 0.0, 1.0], (3, 1)))


def test_an_outlier_at_1e100_among_8193_points_with_max_weights():
    rng = np.random.default_rng(0)
    for _ in range(20):
        p = rng.random((8193, 3))
        p[int(rng.integers(0, 8193))] = 1e100
        assert_unit(p, rng.integers(0, 8193, (8000, 3)), ["max"])


def test_cancelling_faces_of_size_1e_80_in_a_unit_mesh():
    """Two faces wound against each other: the vertices take the heaviest face's normal."""
    rng = np.random.default_rng(7)
    f = np.array([[0, 1, 2], [3, 4, 5], [3, 5, 4], [4, 5, 6]])
    for _ in range(300):
        assert_unit(np.vstack([rng.random((3, 3)), rng.random((4, 3)) * 1e-80]), f)


def test_mixed_magnitudes_in_one_mesh():
    rng = np.random.default_rng(7)
    f = np.array([[0, 1, 2], [3, 4, 5], [4, 5, 6]])
    for _ in range(300):
        p = np.vstack([rng.random((3, 3)), rng.random((4, 3)) * 10.0 ** -int(rng.integers(60, 300))])
        assert_unit(p, f)


@pytest.mark.parametrize("kind", ["one scale", "each point its own", "offset", "near overflow"])
def test_random_meshes_between_the_smallest_subnormal_and_the_largest_double(kind):
    rng = np.random.default_rng(["one scale", "each point its own", "offset", "near overflow"].index(kind))
    for _ in range(250):
        n = int(rng.integers(3, 12))
        if kind == "one scale":
            p = rng.standard_normal((n, 3)) * 10.0 ** rng.uniform(-323, 308.2)
        elif kind == "each point its own":
            p = rng.standard_normal((n, 3)) * 10.0 ** rng.uniform(-323, 308, (n, 1))
        elif kind == "offset":
            off = 10.0 ** rng.uniform(-300, 308)
            p = off + rng.standard_normal((n, 3)) * off * 10.0 ** rng.uniform(-15, 0)
        else:
            p = np.clip(rng.standard_normal((n, 3)), -1.05, 1.05) * 1.7e308
        assert_unit(p, rng.integers(0, n, (int(rng.integers(1, 12)), 3)), label=kind)


def test_non_finite_points_are_a_value_error():
    for bad in (np.nan, np.inf):
        with pytest.raises(ValueError, match="points must be finite"):
            vertex_normals(np.array([[0, 0, 0], [1, 0, 0], [0, bad, 0]]), [[0, 1, 2]])


@pytest.fixture(scope="module")
def large_mesh():
    p, f, _ = tessellate_teapot(64)          # 262,144 triangles: the lanes path
    assert f.shape[0] >= _path.PARALLEL_MIN_FACES
    return p, f


@pytest.mark.parametrize("weighting", WEIGHTINGS)
def test_large_meshes_give_the_same_bits_for_any_threads_and_every_run(large_mesh, weighting, monkeypatch):
    p, f = large_mesh
    results = []
    for threads in (1, 2, 3, 2, 1):
        monkeypatch.setattr(_path, "FORCE_THREADS", threads)
        results.append(vertex_normals(p, f, weighting))
    for r in results[1:]:
        assert np.array_equal(r, results[0])
    monkeypatch.setattr(_path, "FORCE_THREADS", None)
    assert np.array_equal(vertex_normals(p, f, weighting), results[0])


def test_lanes_of_a_scrambled_mesh_cover_every_vertex(large_mesh, monkeypatch):
    """Faces in random order: every lane's window spans the whole mesh; the result still agrees
    with the serial sum to rounding."""
    p, f = large_mesh
    rng = np.random.default_rng(1)
    f = f[rng.permutation(len(f))]
    lanes = K.vertex_normals(p, f, "angle")
    monkeypatch.setattr(_path, "PARALLEL_MIN_FACES", 10 ** 12)
    serial = K.vertex_normals(p, f, "angle")
    np.testing.assert_allclose(lanes, serial, rtol=0, atol=1e-12)


@pytest.mark.parametrize("n", [0, 1, 2, 4095, 4096, 4097, 8193, 50_001])
def test_the_compiled_scale_is_numpy_s_at_every_magnitude(n):
    """`_frame._scale` (the kernels') and `_numpy.scale_of` (the NumPy engine's and ParaView's)
    are one rule: the same power of two for any size, magnitude and non-finite sample point."""
    from meshio_course.normals import _frame, _numpy
    rng = np.random.default_rng(n)
    for e in (-1074, -1022, -300, -8, 0, 1, 7, 300, 1000, 1023):
        p = rng.uniform(-1, 1, (n, 3)) * 2.0 ** e
        assert _frame._scale(p) == _numpy.scale_of(p), (n, e)
        if n:
            p[0, 1] = np.inf
            assert _frame._scale(p) == _numpy.scale_of(p) == 1.0, (n, e)
            p[0, 1] = np.nan
            assert _frame._scale(p) == _numpy.scale_of(p) == 1.0, (n, e)
    big = np.array([[-1.7e308, 0, 0], [1.7e308, 1, 1]])          # a side past the largest double
    assert _frame._scale(big) == _numpy.scale_of(big) == 2.0 ** -1022   # clamped
