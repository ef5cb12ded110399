"""The reflection model in NumPy (core/phong.py), checked against values worked out by hand:
one point, one light, simple angles."""
from __future__ import annotations

import math

import numpy as np
import pytest

from shading_lab.core.light import Light
from shading_lab.core.phong import shade
from shading_lab.core.state import ShadingState

P, N = np.zeros((1, 3)), np.array([[0.0, 0.0, 1.0]])
EYE = (0.0, 0.0, 5.0)
WHITE = (1.0, 1.0, 1.0)


def _state(**light):
    return ShadingState(ka=0.1, kd=0.6, ks=0.3, shininess=8.0, color=WHITE, ka_color=WHITE,
                        lights=[Light(**light)])


def test_a_light_straight_above_gives_every_term_whole():
    colour = shade(P, N, _state(position=(0.0, 0.0, 2.0)), EYE)
    assert colour == pytest.approx(np.full((1, 3), 0.1 + 0.6 + 0.3))


def test_a_light_behind_the_surface_leaves_the_ambient_term():
    colour = shade(P, N, _state(position=(0.0, 0.0, -2.0)), EYE)
    assert colour == pytest.approx(np.full((1, 3), 0.1))


def test_diffuse_follows_the_cosine_and_specular_the_reflection():
    q = (math.sin(math.radians(60)), 0.0, math.cos(math.radians(60)))     # l.n = 0.5
    t = shade(P, N, _state(position=q, positional=False), EYE, split=True)
    assert t["ndotl"] == pytest.approx([0.5])
    assert t["diffuse"][0] == pytest.approx([0.6 * 0.5] * 3)
    r = 2 * 0.5 * np.array([0.0, 0.0, 1.0]) - np.array(q)                  # r = 2 (l.n) n - l
    assert t["r"][0] == pytest.approx(r)
    assert t["specular"][0] == pytest.approx([0.3 * max(r[2], 0.0) ** 8] * 3)


def test_blinn_uses_the_halfway_vector():
    q = (1.0, 0.0, 1.0)
    t = shade(P, N, ShadingState(specular="blinn", ks=1.0, shininess=4.0, ks_color=WHITE,
                                 lights=[Light(position=q, positional=False)]), EYE, split=True)
    h = np.array([1.0, 0.0, 1.0]) / math.sqrt(2) + np.array([0.0, 0.0, 1.0])
    h /= np.linalg.norm(h)
    assert t["specular"][0] == pytest.approx([h[2] ** 4] * 3)


def test_attenuation_divides_by_a_plus_b_d_plus_c_d_squared():
    t = shade(P, N, _state(position=(0.0, 0.0, 2.0), attenuation=(1.0, 0.5, 0.25)), EYE, split=True)
    assert t["lights"][0]["att"] == pytest.approx([1 / (1 + 0.5 * 2 + 0.25 * 4)])


def test_outside_the_spot_cone_only_the_ambient_term_is_left():
    st = _state(position=(0.0, 0.0, 2.0), spot=True, spot_direction=(1.0, 0.0, -1.0), spot_cutoff=30.0)
    assert shade(P, N, st, EYE) == pytest.approx(np.full((1, 3), 0.1))      # 45 degrees off the axis


def test_shininess_zero_fills_the_lit_side():
    st = ShadingState(ks=1.0, shininess=0.0, ks_color=WHITE, lights=[Light(position=(3.0, 0.0, 0.1))])
    t = shade(P, N, st, (5.0, 0.0, 0.01), split=True)          # r points away from the viewer
    assert t["rdotv"][0] < 0 and t["specular"][0] == pytest.approx([1.0] * 3)   # 0^0 = 1


@pytest.mark.parametrize("terms, expected", [("all", 1.0), ("ambient", 0.1), ("diffuse", 0.6), ("specular", 0.3)])
def test_terms_select_what_is_added(terms, expected):
    st = _state(position=(0.0, 0.0, 2.0))
    st.terms = terms
    assert shade(P, N, st, EYE) == pytest.approx(np.full((1, 3), expected))
