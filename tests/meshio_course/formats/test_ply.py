"""The PLY writer: normals whose squared length underflows keep their direction."""
from __future__ import annotations

import numpy as np

import meshio_course
from meshio_course.formats import ply
from meshio_course.mesh import CourseMesh


def test_tiny_given_normals_are_scaled_before_float32_not_recomputed(tmp_path):
    points = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0.0]])
    tiny = 4.9e-324
    normals = np.array([[0, 0, tiny], [0, 0, -tiny], [tiny, tiny, 0]])
    path = tmp_path / "tiny.ply"
    ply.write(str(path), CourseMesh(points, [[0, 1, 2]], normals))
    back = meshio_course.load_any(path)
    s = np.sqrt(0.5)
    np.testing.assert_allclose(back.normals, [[0, 0, 1], [0, 0, -1], [s, s, 0]], atol=1e-7)
    assert not any("recomputed" in w for w in back.warnings), back.warnings


def test_a_zero_normal_is_written_as_zero_and_recomputed_by_the_reader(tmp_path):
    points = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0.0]])
    path = tmp_path / "zero.ply"
    ply.write(str(path), CourseMesh(points, [[0, 1, 2]], [[0, 0, 0], [0, 0, 2.0], [0, 0, 1.0]]))
    back = meshio_course.load_any(path)
    np.testing.assert_allclose(back.normals, [[0, 0, 1]] * 3, atol=1e-7)
    assert any("recomputed" in w for w in back.warnings)
