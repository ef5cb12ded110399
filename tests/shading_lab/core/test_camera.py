"""shading_lab.core.camera: the course camera's matrices multiply to the depth flip, the orbit
camera looks at the origin with a level horizon, its projection puts the near and far planes and
the field of view where OpenGL wants them, the fitted eye frames the fitted box, and turning
and zooming move the eye as the angles say.  Expected values are worked by hand or by a
look-at written here."""
from __future__ import annotations

import math

import numpy as np
import pytest

from meshio_course.mesh import DEFAULT_MARGIN
from shading_lab.core import camera as C

FLIP = np.diag([1.0, 1.0, -1.0, 1.0])          # larger z nearer the viewer, by hand
EYES = [(0.0, 0.0, 5.0), (2.0, 3.0, 4.0), (-3.0, 1.0, 2.0), (0.5, -4.0, -1.0)]


def _look_at(eye):
    """Rows right, up, back of a camera at `eye` looking at the origin, world +y up."""
    eye = np.asarray(eye, dtype=float)
    back = eye / np.linalg.norm(eye)
    right = np.cross([0.0, 1.0, 0.0], back)
    right /= np.linalg.norm(right)
    return np.array([right, np.cross(back, right), back])


def _ndc(P, V, point):
    clip = P @ V @ np.append(point, 1.0)
    return clip[:3] / clip[3]


@pytest.mark.parametrize("c", [(0.0, 0.0, 5.0), (1.5, -2.0, 7.25)])
def test_course_view_then_projection_is_the_depth_flip_and_puts_c_at_the_origin(c):
    np.testing.assert_allclose(C.course_projection(c) @ C.course_view(c), FLIP, atol=1e-15)
    np.testing.assert_allclose(C.course_view(c) @ np.append(c, 1.0), [0, 0, 0, 1], atol=1e-15)


def test_orbit_up_is_y_except_on_the_y_axis():
    assert list(C.orbit_up((1.0, 2.0, 3.0))) == [0, 1, 0]
    assert list(C.orbit_up((0.0, 5.0, 0.0))) == [0, 0, 1]
    assert list(C.orbit_up((0.0, -0.2, 0.0))) == [0, 0, 1]


@pytest.mark.parametrize("eye", EYES)
def test_orbit_view_looks_from_the_eye_at_the_origin_with_a_level_horizon(eye):
    V = C.orbit_view(eye)
    R = V[:3, :3]
    np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
    assert np.linalg.det(R) == pytest.approx(1.0)
    np.testing.assert_allclose(V @ np.append(eye, 1.0), [0, 0, 0, 1], atol=1e-12)
    # the origin straight ahead, down -z at the eye's distance
    np.testing.assert_allclose(V @ [0, 0, 0, 1.0], [0, 0, -np.linalg.norm(eye), 1], atol=1e-12)
    np.testing.assert_allclose(R, _look_at(eye), atol=1e-12)


def test_orbit_view_from_above_keeps_a_frame_with_z_up():
    R = C.orbit_view((0.0, 4.0, 0.0))[:3, :3]
    assert np.isfinite(R).all()
    np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
    np.testing.assert_allclose(R @ [0.0, 0.0, 1.0], [0, 1, 0], atol=1e-12)     # +z reads as up


def test_orbit_projection_by_hand():
    # angle 90: f = 1/tan(45) = 1; aspect 2, near 1, far 3
    P = C.orbit_projection(2.0, 1.0, 3.0, angle=90.0)
    expect = np.array([[0.5, 0, 0, 0], [0, 1, 0, 0], [0, 0, -2.0, -3.0], [0, 0, -1.0, 0]])
    np.testing.assert_allclose(P, expect, atol=1e-15)


def test_orbit_projection_maps_the_planes_and_the_view_edges_to_the_ndc_cube():
    near, far, aspect, angle = 0.5, 9.0, 1.6, 30.0
    P = C.orbit_projection(aspect, near, far, angle)
    t = math.tan(math.radians(angle / 2))
    for depth, z in ((near, -1.0), (far, 1.0)):
        top_right = _ndc(P, np.eye(4), [depth * t * aspect, depth * t, -depth])
        np.testing.assert_allclose(top_right, [1.0, 1.0, z], atol=1e-12)


def test_orbit_clipping_holds_the_fitted_model():
    near, far = C.orbit_clipping((0.0, 3.0, 4.0))                 # distance 5
    assert 0 < near < 5 - math.sqrt(3) and far > 5 + math.sqrt(3)
    near, far = C.orbit_clipping((0.0, 0.0, 0.5))                 # inside the model
    assert near > 0 and far > 0.5 + math.sqrt(3)


@pytest.mark.parametrize("camera, aspect", [("course", 2.0), ("course", 0.5), ("orbit", 2.0)])
def test_model_matrix_fills_the_window_and_keeps_a_sphere_round_on_screen(camera, aspect):
    rng = np.random.default_rng(3)
    points = rng.uniform([1.0, -2.0, 0.0], [5.0, 0.0, 3.0], size=(200, 3))
    M = C.model_matrix_for(points, camera, aspect)
    lo, hi = points.min(axis=0), points.max(axis=0)
    np.testing.assert_allclose(M @ np.append((lo + hi) / 2, 1.0), [0, 0, 0, 1], atol=1e-12)
    assert np.count_nonzero(M[:3, :3] - np.diag(np.diag(M[:3, :3]))) == 0
    sx, sy, sz = np.diag(M)[:3]
    if camera == "course":          # a unit of NDC x covers `aspect` times the pixels of one of y
        assert sx * aspect == pytest.approx(sy)
    else:
        assert sx == pytest.approx(sy) == pytest.approx(sz)
    half = (hi - lo) / 2 * np.array([sx, sy, sz])           # the box's half-sizes in NDC
    assert half.max() == pytest.approx(1.0 - DEFAULT_MARGIN)


@pytest.mark.parametrize("direction", [(0.0, 0.0, 1.0), (2.0, 3.0, 4.0), (-1.0, 0.2, -0.5), (0.0, 0.0, 0.0)])
@pytest.mark.parametrize("aspect", [1.0, 1.8, 0.6])
def test_fitted_eye_frames_the_fitted_box_with_its_centre_in_the_middle(direction, aspect):
    points = np.array([[0.0, 0.0, 0.0], [6.0, 2.0, 3.0]])
    M = C.model_matrix_for(points, "orbit", aspect)
    corners = np.array([[(0, 6)[k & 1], (0, 2)[k >> 1 & 1], (0, 3)[k >> 2 & 1], 1.0] for k in range(8)])
    world = (M @ corners.T).T[:, :3]
    margin = 1.05
    eye = C.fitted_eye(direction, aspect, world, margin=margin)
    want = np.asarray(direction, float) if any(direction) else np.array([0.0, 0.0, 1.0])
    np.testing.assert_allclose(np.cross(eye, want), 0.0, atol=1e-12)          # along the direction
    assert eye @ want > 0
    near, far = C.orbit_clipping(eye)
    P, V = C.orbit_projection(aspect, near, far), C.orbit_view(eye)
    centre = (M @ [3.0, 1.0, 1.5, 1.0])[:3]
    np.testing.assert_allclose(_ndc(P, V, centre)[:2], [0, 0], atol=1e-12)
    reach = max(np.abs(_ndc(P, V, w)[:2]).max() for w in world)
    assert reach == pytest.approx(1 / margin, rel=1e-9)         # inside, and touching the margin


def test_orbit_turn_by_hand():
    np.testing.assert_allclose(C.orbit_turn((0.0, 0.0, 5.0), 90.0, 0.0), [5, 0, 0], atol=1e-12)
    np.testing.assert_allclose(C.orbit_turn((0.0, 0.0, 5.0), 180.0, 0.0), [0, 0, -5], atol=1e-12)
    e = math.radians(30.0)
    np.testing.assert_allclose(C.orbit_turn((0.0, 0.0, 2.0), 0.0, 30.0), [0, 2 * math.sin(e), 2 * math.cos(e)],
                               atol=1e-12)


def test_orbit_turn_stops_short_of_the_pole_and_keeps_the_distance():
    up = C.orbit_turn((3.0, 0.0, 4.0), 0.0, 500.0)
    assert math.degrees(math.asin(up[1] / 5.0)) == pytest.approx(C.MAX_ELEVATION)
    assert np.linalg.norm(up) == pytest.approx(5.0)
    eye = np.array([2.0, 3.0, 4.0])
    there = C.orbit_turn(eye, 37.0, -12.0)
    assert np.linalg.norm(there) == pytest.approx(np.linalg.norm(eye))
    np.testing.assert_allclose(C.orbit_turn(C.orbit_turn(there, 0.0, 12.0), -37.0, 0.0), eye, atol=1e-12)


def test_orbit_zoom_moves_along_the_line_of_sight_within_its_limits():
    np.testing.assert_allclose(C.orbit_zoom((0.0, 3.0, 4.0), 0.5, 1.0, 10.0), [0, 1.5, 2.0], atol=1e-15)
    np.testing.assert_allclose(C.orbit_zoom((0.0, 3.0, 4.0), 0.01, 2.0, 10.0), [0, 1.2, 1.6], atol=1e-15)
    np.testing.assert_allclose(C.orbit_zoom((0.0, 3.0, 4.0), 100.0, 2.0, 10.0), [0, 6.0, 8.0], atol=1e-15)


def test_the_wheel_zooms_between_just_outside_the_model_and_ten_fitted_distances():
    corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], dtype=float)
    radius = math.sqrt(3.0)                                  # the cube's farthest corner
    eye = np.array([0.0, 0.0, 6.0])
    fit = float(np.linalg.norm(C.fitted_eye(eye, 1.5, corners)))
    near = C.zoom_in_view(eye, 1e-6, corners, 1.5)           # as near as it goes
    far = C.zoom_in_view(eye, 1e6, corners, 1.5)             # as far as it goes
    assert np.allclose(near, [0.0, 0.0, 1.05 * radius]) and np.allclose(far, [0.0, 0.0, 10.0 * fit])
    assert np.allclose(C.zoom_in_view(eye, 1.1, corners, 1.5), [0.0, 0.0, 6.6])    # within: as asked
