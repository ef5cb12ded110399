"""The NumPy vertex normals (what runs where numba cannot be imported) against the compiled
kernels: every weighting, the degenerate, isolated and cancelled cases, extreme scales, and the
same errors; and the switch between the two."""
from __future__ import annotations

import importlib.util

import numpy as np
import pytest

from meshio_course import normals as N
from meshio_course.normals import _kernels as K
from meshio_course.normals import _numpy as P
from meshio_course.surfaces import icosphere
from meshio_course.teapot import build_teapot
from tests.helpers import teapot, uv_sphere

TOL = 1e-12     # the two differ only in the last bits of the angles and the summation order


def _cases():
    square = np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
    tp = teapot()
    rng = np.random.default_rng(3)
    noisy = rng.standard_normal((60, 3))
    yield "teapot", tp.points, tp.faces
    yield "sphere", uv_sphere(24, 12).points, uv_sphere(24, 12).faces
    yield "icosphere", icosphere(3)[0], icosphere(3)[1]
    yield "isolated", np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [5, 5, 5], [0.5, 0.5, 0]]), \
        np.array([[0, 1, 2]])
    yield "cancelled", square, np.array([[0, 1, 2], [0, 3, 2]])
    yield "degenerate", np.array([[0.0, 0, 0], [1, 0, 0], [2, 0, 0], [0, 1, 0]]), \
        np.array([[0, 1, 2], [0, 1, 3], [1, 1, 3]])
    yield "sliver", np.array([[0.0, 0, 0], [1, 0, 0], [0.5, 1e-6, 0], [0.5, -1, 0]]), \
        np.array([[0, 1, 2], [0, 3, 1]])
    yield "tiny", tp.points * 1e-150, tp.faces
    yield "huge", tp.points * 1e150, tp.faces
    yield "offset", tp.points + 1e8, tp.faces
    yield "random", noisy, rng.integers(0, 60, (200, 3))
    yield "no faces", noisy[:5], np.zeros((0, 3), np.int64)


@pytest.mark.slow
@pytest.mark.parametrize("weighting", N.WEIGHTINGS)
@pytest.mark.parametrize("name, points, faces", list(_cases()), ids=[c[0] for c in _cases()])
def test_numpy_normals_equal_the_compiled_ones(name, points, faces, weighting):
    expect = K.vertex_normals(points, faces, weighting)
    got = P.vertex_normals(points, faces, weighting)
    assert np.all(np.isfinite(got))
    np.testing.assert_allclose(got, expect, rtol=0, atol=TOL)


def test_blocks_of_faces_sum_like_one(monkeypatch):
    m = build_teapot(12)
    whole = P.vertex_normals(m.points, m.faces, "angle")
    monkeypatch.setattr(P, "_BLOCK", 1000)         # only the order of the sums changes
    np.testing.assert_allclose(P.vertex_normals(m.points, m.faces, "angle"), whole, rtol=0, atol=1e-15)


@pytest.mark.parametrize("points, faces", [
    (np.zeros((3, 3)), np.array([[0, 1, 3]])),
    (np.zeros((3, 3)), np.array([[-1, 1, 2]])),
    (np.array([[0.0, 0, 0], [1, 0, 0], [np.nan, 0, 0]]), np.array([[0, 0, 1]])),
])
def test_the_same_errors(points, faces):
    with pytest.raises(ValueError) as compiled:
        K.vertex_normals(points, faces, "angle")
    with pytest.raises(ValueError) as numpy_:
        P.vertex_normals(points, faces, "angle")
    assert str(numpy_.value) == str(compiled.value)


def test_without_numba_vertex_normals_run_the_numpy_path(monkeypatch):
    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec",
                        lambda name, *a: None if name == "numba" else real(name, *a))
    N._vertex_kernels.cache_clear()                  # decided once a process: ask again
    try:
        assert N._vertex_kernels() is P
    finally:
        monkeypatch.undo()
        N._vertex_kernels.cache_clear()
    assert N._vertex_kernels() is K


def test_the_choice_of_kernels_is_made_once_a_process(monkeypatch):
    N._vertex_kernels.cache_clear()
    assert N._vertex_kernels() is K
    asked = []
    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec", lambda name, *a: asked.append(name) or real(name, *a))
    N.vertex_normals(np.eye(3), [[0, 1, 2]], "area")
    assert asked == []
