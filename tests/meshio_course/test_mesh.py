"""The container, its bounding box, the fit matrix, welding, and normals that never go stale."""
from __future__ import annotations

import numpy as np
import pytest

import meshio_course as mc
from meshio_course.mesh import CourseMesh, bounding_box, fit_matrix, weld

BOX = np.array([[-1.0, 2.0, 10.0], [3.0, 4.0, 11.0], [0.0, 3.0, 10.5]])


def test_bounding_box_centre_and_lengths():
    c, lengths = bounding_box(BOX)
    np.testing.assert_array_equal(c, [1.0, 3.0, 10.5])
    np.testing.assert_array_equal(lengths, [4.0, 2.0, 1.0])
    with pytest.raises(ValueError):
        bounding_box(np.zeros((0, 3)))


@pytest.mark.parametrize("aspect", [0.5, 1.0, 4 / 3, 2.0])
def test_fit_matrix_puts_the_box_inside_the_window_with_the_margin(aspect):
    corners = np.array([[x, y, z] for x in (-1, 3) for y in (2, 4) for z in (10, 11)], float)
    M = fit_matrix(corners, aspect, margin=0.05)
    ndc = corners @ M[:3, :3].T + M[:3, 3]
    assert np.abs(ndc).max() == pytest.approx(0.95)          # the tightest side touches the margin
    assert (np.abs(ndc) <= 0.95 + 1e-12).all()
    # uniform in model space: one scale for x, y, z once the aspect correction is undone
    sx, sy, sz = np.diag(M)[:3]
    assert sx * max(aspect, 1.0) == pytest.approx(sz)
    assert sy / min(aspect, 1.0) == pytest.approx(sz)
    # a circle stays a circle in pixels: x spans `aspect` times as many pixels per NDC unit
    assert (sx * aspect) == pytest.approx(sy)


def test_fit_matrix_rejects_bad_aspect():
    for bad in (0, -1, float("nan"), float("inf")):
        with pytest.raises(ValueError):
            fit_matrix(BOX, bad)


def test_weld_keeps_first_occurrence_order():
    p = np.array([[0, 0, 0], [1, 0, 0], [0, 0, 1e-13], [1, 0, 0], [2, 2, 2]], float)
    first, ids = weld(p)
    np.testing.assert_array_equal(first, [0, 1, 4])
    np.testing.assert_array_equal(ids, [0, 1, 0, 1, 2])


def test_arrays_are_read_only_and_normals_never_stale():
    pts = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)
    faces = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    m = CourseMesh(pts, faces)
    before = m.normals.copy()
    with pytest.raises(ValueError):
        m.points[0, 0] = 5.0                    # in-place edits cannot bypass the bookkeeping
    moved = pts.copy()
    moved[3] = [0, 0, 5]                        # stretch the tetrahedron along z
    m.points = moved
    after = m.normals
    assert not np.allclose(after, before)
    from meshio_course.normals import vertex_normals
    np.testing.assert_allclose(after, vertex_normals(moved, faces, "angle"))


def test_given_normals_replaced_when_points_change(teapot_path):
    m = mc.read(teapot_path)
    given = m.normals.copy()
    m.points = m.points * np.array([1.0, 3.0, 1.0])   # a non-uniform stretch changes every normal
    assert not np.allclose(m.normals, given, atol=1e-3)
