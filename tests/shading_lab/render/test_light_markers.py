"""The edge markers toward lights outside the view: where the tip goes and which way it points,
computed here by hand for a few clip-space points."""
from __future__ import annotations

import numpy as np
import pytest

from shading_lab.core.light import Light
from shading_lab.render.light_markers import MARGIN_PX, edge_marker, glyph_point

W, H = 800, 600


def test_a_point_in_the_view_has_no_marker():
    assert edge_marker(np.array([0.5, -0.5, 0.0, 1.0]), W, H) is None
    assert edge_marker(np.array([0.0, 0.0, 0.0, 1.0]), W, H) is None


def test_a_point_to_the_right_points_right_at_the_right_edge():
    tip, u = edge_marker(np.array([3.0, 0.0, 0.0, 1.0]), W, H)
    np.testing.assert_allclose(u, [1.0, 0.0])
    np.testing.assert_allclose(tip, [W - MARGIN_PX, H / 2])


def test_the_lectures_light_in_the_course_view_points_to_the_upper_right_corner():
    # course camera: clip = the scene point (identity view and projection); q = (2, 2, 4)
    tip, u = edge_marker(np.array([2.0, 2.0, 4.0, 1.0]), W, H)
    d = np.array([2.0 * W / 2, 2.0 * H / 2])
    np.testing.assert_allclose(u, d / np.linalg.norm(d))
    assert tip[1] == pytest.approx(H - MARGIN_PX)          # the ray meets the top edge first (W > H)
    assert W / 2 < tip[0] < W - MARGIN_PX


def test_a_point_behind_the_eye_points_to_its_side_not_the_mirror_side():
    # behind the eye w < 0: dividing by w would flip it; the side is that of x, y
    tip, u = edge_marker(np.array([1.0, 1.0, -3.0, -2.0]), W, H)
    assert u[0] > 0 and u[1] > 0


def test_a_point_straight_behind_has_no_side():
    assert edge_marker(np.array([0.0, 0.0, 3.0, -2.0]), W, H) is None


def test_a_directional_lights_glyph_is_its_arrow_at_1_8_along_q():
    np.testing.assert_allclose(glyph_point(Light(position=(0.0, 3.0, 4.0), positional=False)), [0, 1.08, 1.44])
    np.testing.assert_allclose(glyph_point(Light(position=(2.0, 2.0, 4.0))), [2, 2, 4])
