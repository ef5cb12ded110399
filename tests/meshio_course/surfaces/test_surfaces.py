"""meshio_course.surfaces: exact normals against hand-derived values (both lecture exercises),
singular-point limits, "no normal defined", bad expressions, tessellation."""
from __future__ import annotations

import math

import numpy as np
import pytest

from meshio_course import surfaces as S


# --------------------------------------------------------------------------- exercises
def test_implicit_exercise_gradient_by_hand():
    # f = x^3 - x y^2 + 2 z^2 + 2 x y - 4 y z; grad = (3x^2 - y^2 + 2y, -2xy + 2x - 4z, 4z - 4y)
    s = S.ImplicitSurface("x**3 - x*y**2 + 2*z**2 + 2*x*y - 4*y*z")
    p = np.array([1.0, 1.0, 1.0])
    assert s.f(p) == 0.0
    np.testing.assert_array_equal(s.gradient(p), [4.0, -4.0, 0.0])
    np.testing.assert_allclose(s.normal(p), [2 ** -0.5, -(2 ** -0.5), 0.0], atol=1e-15)


def test_parametric_exercise_cross_product_by_hand():
    # S_u = (2uv^2 + 3, v, 2u) = (5, 1, 2), S_v = (2u^2 v, 3v^2 + u, 6v) = (2, 4, 6)
    s = S.ParametricSurface("u**2*v**2 + 3*u, v**3 + u*v + 2, u**2 + 3*v**2")
    P, su, sv = s.evaluate(1.0, 1.0)
    np.testing.assert_array_equal(P, [4, 4, 4])
    np.testing.assert_array_equal(su, [5, 1, 2])
    np.testing.assert_array_equal(sv, [2, 4, 6])
    c = np.array([-2.0, -26.0, 18.0])
    np.testing.assert_allclose(s.normal(1.0, 1.0), c / np.linalg.norm(c), atol=1e-15)


def test_caret_means_power():
    s = S.ImplicitSurface("x^2 + y^2 + z^2 - 1")
    np.testing.assert_array_equal(s.gradient([0.0, 0.6, 0.8]), [0.0, 1.2, 1.6])


# --------------------------------------------------------------------------- built-ins
def test_sphere_both_ways_gives_the_radial_normal():
    rng = np.random.default_rng(0)
    u = rng.uniform(-1.5, 1.5, 50)
    v = rng.uniform(0, 2 * np.pi, 50)
    par = S.builtin("sphere-uv")
    P = par.evaluate(u, v)[0]
    # dS/du x dS/dv = cos(u) S: the unit normal is S itself
    np.testing.assert_allclose(par.normal(u, v), P, atol=1e-14)
    np.testing.assert_allclose(S.builtin("sphere").normal(P), P, atol=1e-14)


@pytest.mark.parametrize("u", [math.pi / 2, -math.pi / 2])
def test_sphere_poles_get_their_limit_normal(u):
    par = S.builtin("sphere-uv")
    for v in (0.0, 1.0, 4.0):
        n = par.normal(u, v)
        np.testing.assert_allclose(n, [0, 0, math.copysign(1, u)], atol=1e-6)


def test_limit_at_an_exactly_vanishing_cross_product():
    # S = (u, v^3, v): dS/dv = (0, 3v^2, 1) never vanishes, but S = (u v, v, u^2)
    # at (0, 0) has dS/du = (v, 0, 2u) = 0; the limit normal is along -y... derived:
    # dS/du x dS/dv = (v, 0, 2u) x (u, 1, 0) = (-2u, 2u^2, v); along u = 0, v -> 0+: (0, 0, 1)
    s = S.ParametricSurface("u*v, v, u**2", u_range=(-1, 1), v_range=(0, 1))
    np.testing.assert_allclose(s.normal(0.3, 0.0), np.array([-0.6, 0.18, 0]) / np.hypot(0.6, 0.18),
                               atol=1e-12)          # regular point, hand-derived
    with pytest.raises(S.NoNormalError):            # at the origin the limit depends on the path
        s.normal(0.0, 0.0)


def test_cone_apex_has_no_normal_both_ways():
    with pytest.raises(S.NoNormalError, match="no normal defined"):
        S.builtin("cone").normal([0.0, 0.0, 0.0])
    with pytest.raises(S.NoNormalError, match="no normal defined"):
        S.builtin("cone-uv").normal(0.7, 0.0)
    # elsewhere: f = x^2 + y^2 - z^2 at (1, 0, 1): grad (2, 0, -2)
    np.testing.assert_allclose(S.builtin("cone").normal([1.0, 0, 1]), [2 ** -0.5, 0, -(2 ** -0.5)])
    # and the parametric cone's outward normal agrees with it
    np.testing.assert_allclose(S.builtin("cone-uv").normal(0.0, 1.0), [2 ** -0.5, 0, -(2 ** -0.5)],
                               atol=1e-15)
    assert issubclass(S.NoNormalError, ValueError)


@pytest.mark.parametrize("imp,par", [("torus", "torus-uv"), ("ellipsoid", "ellipsoid-uv")])
def test_parametric_and_implicit_forms_agree(imp, par):
    rng = np.random.default_rng(1)
    ps = S.builtin(par)
    u = rng.uniform(*ps.u_range, 40)
    v = rng.uniform(*ps.v_range, 40)
    P = ps.evaluate(u, v)[0]
    isurf = S.builtin(imp)
    assert np.abs(isurf.f(P)).max() < 1e-12
    np.testing.assert_allclose(ps.normal(u, v), isurf.normal(P), atol=1e-12)


def test_teapot_normal_is_dSdv_cross_dSdu_and_maps_to_course_coordinates():
    tp = S.builtin("teapot")
    patch, u, v, h = 3, 0.37, 0.61, 1e-6
    # independent derivatives: central differences of S
    d_u = (tp.evaluate(patch, u + h, v)[0] - tp.evaluate(patch, u - h, v)[0]) / (2 * h)
    d_v = (tp.evaluate(patch, u, v + h)[0] - tp.evaluate(patch, u, v - h)[0]) / (2 * h)
    raw = np.cross(d_v, d_u)
    raw /= np.linalg.norm(raw)
    np.testing.assert_allclose(tp.normal(patch, u, v, course=False), raw, atol=1e-8)
    # course coordinates: (x, y, z) -> (x, z, -y)
    np.testing.assert_allclose(tp.normal(patch, u, v), [raw[0], raw[2], -raw[1]], atol=1e-8)
    # a body point (patch 4..7 are the body) points away from the vertical axis
    P = tp.evaluate(4, 0.5, 0.5)[0]
    assert np.dot(tp.normal(4, 0.5, 0.5, course=False)[:2], P[:2]) > 0


def test_teapot_collapsed_rows_get_vertical_limit_normals():
    tp = S.builtin("teapot")
    for patch in range(20, 24):                     # lid knob top
        for v in (0.0, 0.3, 1.0):
            np.testing.assert_allclose(tp.normal(patch, 0.0, v), [0, 1, 0], atol=1e-6)
    for patch in range(28, 32):                     # bottom centre
        np.testing.assert_allclose(tp.normal(patch, 0.0, 0.5), [0, -1, 0], atol=1e-6)


def test_teapot_tessellation_matches_the_course_file(teapot_path):
    p, f, n = S.builtin("teapot").tessellate(4, course=True)
    assert p.shape == (529, 3)
    tok = teapot_path.read_text().split()
    cnt = int(tok[0])
    q = np.array(tok[2:2 + 3 * cnt], float).reshape(-1, 3)
    # same point set to the file's 6 significant digits
    d = np.linalg.norm(p[:, None, :] - q[None, :, :], axis=2).min(axis=1)
    assert d.max() < 1e-3
    assert np.allclose(np.linalg.norm(n, axis=1), 1.0)


def test_parametric_tessellation_welds_poles_and_seam_and_winds_outward():
    s = S.builtin("sphere-uv")
    p, f, uv = s.tessellate(10, 16)
    assert p.shape[0] == 8 * 16 + 2                   # rings + two poles
    assert f.shape[0] == 2 * 16 * 8                   # 2*nv*(nu-2)
    a, b, c = p[f[:, 0]], p[f[:, 1]], p[f[:, 2]]
    assert np.all(np.einsum("ij,ij->i", np.cross(b - a, c - a), a + b + c) > 0)
    np.testing.assert_allclose(s.exact_normals(uv), p, atol=1e-6)


def test_implicit_tessellation_with_flying_edges():
    s = S.builtin("sphere")
    p, f = s.tessellate(24)
    assert f.shape[0] > 500
    np.testing.assert_allclose(np.linalg.norm(p, axis=1), 1.0, atol=1e-10)   # projected
    a, b, c = p[f[:, 0]], p[f[:, 1]], p[f[:, 2]]
    assert np.mean(np.einsum("ij,ij->i", np.cross(b - a, c - a), a + b + c) > 0) > 0.99


# --------------------------------------------------------------------------- bad input
@pytest.mark.parametrize("expr,match", [
    ("x**2 +", "bad implicit expression"),
    ("x**2 + q", "unknown name 'q'"),
    ("__import__('os').system('true')", "unknown name|unexpected character"),
    ("x.real", "unexpected character"),
    ("(x + 1", "unbalanced parentheses"),
    ("", "empty"),
    ("x, y", "expected one expression|bad implicit"),
])
def test_bad_implicit_expressions(expr, match):
    with pytest.raises(S.SurfaceError, match=match) as exc:
        S.ImplicitSurface(expr)
    assert "\n" not in str(exc.value)
    assert isinstance(exc.value, ValueError)


def test_bad_parametric_expressions():
    with pytest.raises(S.SurfaceError, match="expected 3 comma-separated"):
        S.ParametricSurface("u, v")
    with pytest.raises(S.SurfaceError, match="unknown name 'x'"):
        S.ParametricSurface("u, v, x")
