"""shading_lab.core.geometry: the world transforms (points by M, normals by its inverse transpose,
so they stay perpendicular to the surface under any scale or shear) and `shading_geometry`'s
choice of normals (the file's, a weighting's, split along creases, repaired), checked against
normals worked by hand on a two-face mesh."""
from __future__ import annotations

import math

import numpy as np
import pytest

from meshio_course.mesh import CourseMesh
from shading_lab.core.geometry import normal_matrix, normals_to_world, points_to_world, shading_geometry
from shading_lab.core.state import ShadingState

M = np.array([[2.0, 0, 0, 1], [0, 3.0, 0, 2], [0, 0, 4.0, 3], [0, 0, 0, 1]])

# Two faces meeting at a right angle along the edge AB: A (0,0,0), B (1,0,0), C (0,2,0), D (0,0,1).
# ABC lies in z = 0 (normal +z, |e1 x e2| = 2), BAD in y = 0 (normal +y, |e1 x e2| = 1).
POINTS = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.0, 2, 0], [0.0, 0, 1]])
FACES = np.array([[0, 1, 2], [1, 0, 3]])


def _unit(*v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


# the normals at A and at B under each weighting, by hand
# constant: +y + +z; area: |e1 x e2| times each (2 for ABC, 1 for BAD); angle: the corner angles
# (A: 90 and 90 degrees; B: atan(2) in ABC, 45 in BAD); max: (e1 x e2) / (|e1|^2 |e2|^2)
# (A: 2/(1*4) and 1/(1*1); B: 2/(1*5) and 1/(1*2))
BY_HAND = {
    "constant": (_unit(0, 1, 1), _unit(0, 1, 1)),
    "area": (_unit(0, 1, 2), _unit(0, 1, 2)),
    "angle": (_unit(0, 1, 1), _unit(0, math.pi / 4, math.atan(2.0))),
    "max": (_unit(0, 1, 0.5), _unit(0, 0.5, 0.4)),
}


def test_points_and_normal_matrix_by_hand():
    np.testing.assert_allclose(points_to_world(M, [[1.0, 1.0, 1.0], [0, 0, 0]]), [[3, 5, 7], [1, 2, 3]])
    np.testing.assert_allclose(normal_matrix(M), np.diag([1 / 2, 1 / 3, 1 / 4]), atol=1e-15)


def test_a_sphere_scaled_to_an_ellipsoid_gets_the_ellipsoids_normals():
    """x^2/a^2 + y^2/b^2 + z^2/c^2 = 1 at q = S p has the gradient (qx/a^2, qy/b^2, qz/c^2) = S^-1 p."""
    rng = np.random.default_rng(5)
    p = rng.normal(size=(50, 3))
    p /= np.linalg.norm(p, axis=1, keepdims=True)
    q = points_to_world(M, p) - M[:3, 3]
    expect = q / np.array([2.0, 3.0, 4.0]) ** 2
    np.testing.assert_allclose(normals_to_world(M, p), expect / np.linalg.norm(expect, axis=1, keepdims=True),
                               atol=1e-12)


def test_world_normals_stay_perpendicular_to_sheared_tangents():
    L = np.array([[1.0, 0.7, -0.2], [0.1, 2.0, 0.5], [0.3, -0.4, 0.6]])
    S = np.eye(4)
    S[:3, :3], S[:3, 3] = L, (4.0, -1.0, 2.0)
    tangents = np.array([[1.0, 0, 0], [0, 1.0, 0]])              # the plane z = 0, normal +z
    n = normals_to_world(S, [[0.0, 0.0, 1.0]])[0]
    assert np.linalg.norm(n) == pytest.approx(1.0)
    np.testing.assert_allclose((L @ tangents.T).T @ n, 0.0, atol=1e-12)
    assert n @ (L @ [0.0, 0.0, 1.0]) > 0                          # the same side as before


@pytest.mark.parametrize("weighting", list(BY_HAND))
def test_each_weighting_gives_the_normals_worked_by_hand(weighting):
    mesh = CourseMesh(POINTS, FACES, np.tile([1.0, 0, 0], (4, 1)))      # the file's normals, ignored
    points, faces, normals = shading_geometry(mesh, ShadingState(normals_source=weighting))
    np.testing.assert_array_equal(points, POINTS)
    np.testing.assert_array_equal(faces, FACES)
    a, b = BY_HAND[weighting]
    np.testing.assert_allclose(normals, [a, b, (0, 0, 1), (0, 1, 0)], atol=1e-12)


def test_the_file_source_takes_the_files_normals_scaled_to_unit_length_and_repairs_broken_ones():
    # A three long, B zero, C within the readers' unit tolerance (1e-5) but not unit, D NaN
    given = np.array([[0.0, 0.0, 3.0], [0.0, 0.0, 0.0], [0.0, 0.0, 1.0 + 5e-6], [0.0, np.nan, 1.0]])
    mesh = CourseMesh(POINTS, FACES, given)
    _, _, normals = shading_geometry(mesh, ShadingState(normals_source="file"))
    # B and D broken: recomputed with angle weights
    np.testing.assert_allclose(normals, [(0, 0, 1), BY_HAND["angle"][1], (0, 0, 1), (0, 1, 0)], atol=1e-12)
    np.testing.assert_array_equal(mesh.normals[:2], given[:2])               # the mesh is left as it was


def test_creases_split_the_right_angle_and_give_each_face_its_own_normal():
    mesh = CourseMesh(POINTS, FACES, np.tile([1.0, 0, 0], (4, 1)), weighting="max")
    points, faces, normals = shading_geometry(mesh, ShadingState(normals_source="file", crease_angle=45.0))
    assert len(points) == 6                                         # A and B once for each face
    np.testing.assert_array_equal(points[faces], POINTS[FACES])     # the same two triangles
    np.testing.assert_allclose(normals[faces[0]], [(0, 0, 1)] * 3, atol=1e-12)
    np.testing.assert_allclose(normals[faces[1]], [(0, 1, 0)] * 3, atol=1e-12)


def test_a_crease_angle_wider_than_the_edge_keeps_it_smooth_with_the_meshs_own_weighting():
    mesh = CourseMesh(POINTS, FACES, np.tile([1.0, 0, 0], (4, 1)), weighting="max")
    points, faces, normals = shading_geometry(mesh, ShadingState(normals_source="file", crease_angle=100.0))
    assert len(points) == 4
    np.testing.assert_allclose(normals[:2], BY_HAND["max"], atol=1e-12)
