"""What the Phong model predicts, checked on VTK's pictures (no oracle needed).

Raising ka brightens the unlit side by ka*La; ks = 0 removes every highlight; the
brightest pixel sits where r.v = 1; Gouraud loses a mid-facet highlight that Phong
keeps; the course camera fits the teapot's box to the window and keeps spheres
round; the nearer surface hides the farther one.
"""
from __future__ import annotations

import numpy as np
import pytest

from meshio_course.mesh import CourseMesh, fit_matrix
from shading_lab.core.state import ShadingState
from shading_lab.render.headless import render_image
from tests import oracle
from tests.helpers import erode, save_failure, teapot, uv_sphere

SQ = (120, 120)


def _f(img):
    return img.astype(np.float64) / 255.0


def _mask(mesh, st, size):
    return erode(oracle.render(mesh, st, size)[1], 2)


@pytest.mark.parametrize("interp", ["flat", "gouraud", "phong"])
def test_ka_brightens_the_unlit_side_by_ka_la(interp):
    s = uv_sphere(24, 12)
    common = dict(interpolation=interp, light_position=(0.0, 0.0, -6.0), la=(0.5, 1.0, 0.8),
                  color=(0.9, 0.6, 0.3))
    lo = _f(render_image(s, ShadingState(ka=0.1, **common), SQ))
    hi = _f(render_image(s, ShadingState(ka=0.4, **common), SQ))
    inner = _mask(s, ShadingState(**common), SQ)
    expected = 0.3 * np.array([0.9, 0.6, 0.3]) * np.array([0.5, 1.0, 0.8])
    d = (hi - lo)[inner]
    assert np.abs(d - expected).max() <= 1.5 / 255, (d.min(axis=0) * 255, d.max(axis=0) * 255, expected * 255)
    # and the unlit side is exactly the ambient term
    assert np.abs(lo[inner] - 0.1 * np.array([0.9, 0.6, 0.3]) * np.array([0.5, 1.0, 0.8])).max() <= 1 / 255


@pytest.mark.parametrize("interp", ["gouraud", "phong"])
def test_ks_zero_removes_every_highlight(interp):
    s = uv_sphere(24, 12)
    base = dict(interpolation=interp, light_position=(1.0, 1.0, 3.0), shininess=16.0)
    st0 = ShadingState(ks=0.0, **base)
    Ka, Kd, _ = (np.array(k) for k in st0.coefficients())
    ceiling = Ka * np.array(st0.la) + Kd * np.array(st0.ld)          # ambient + full diffuse
    inner = _mask(s, st0, SQ)
    without = _f(render_image(s, st0, SQ))[inner]
    with_hl = _f(render_image(s, ShadingState(ks=0.8, **base), SQ))[inner]
    assert np.all(without <= ceiling + 1 / 255)
    assert np.any(with_hl > ceiling + 0.2, axis=1).sum() > 5           # the test can see a highlight
    spec_only = _f(render_image(s, ShadingState(ks=0.0, terms="specular", **base), SQ))[inner]
    assert spec_only.max() == 0.0


def _highlight_point(q, c, radius):
    """Where r = v on the sphere of `radius` at the origin (world), by fixed-point iteration."""
    n = np.array([0.0, 0.0, 1.0])
    for _ in range(200):
        p = radius * n
        l = (q - p) / np.linalg.norm(q - p)
        v = (c - p) / np.linalg.norm(c - p)
        n = (l + v) / np.linalg.norm(l + v)
    p = radius * n
    l = (q - p) / np.linalg.norm(q - p)
    r = 2 * np.dot(l, n) * n - l
    assert np.dot(r, (c - p) / np.linalg.norm(c - p)) > 1 - 1e-9
    return p


def test_brightest_pixel_sits_where_r_dot_v_is_one():
    s = uv_sphere(96, 48)
    q, c = np.array([1.5, 1.0, 3.0]), np.array([-0.5, 0.3, 4.0])
    st = ShadingState(interpolation="phong", terms="specular", ks=1.0, shininess=400.0,
                      light_position=tuple(q), camera_position=tuple(c))
    size = (160, 160)
    img = _f(render_image(s, st, size)).sum(axis=2)
    radius = fit_matrix(s.points, 1.0)[0, 0]          # uniform scale of the unit sphere
    p = _highlight_point(q, c, radius)
    col, row = (p[0] + 1) * size[0] / 2 - 0.5, (1 - p[1]) * size[1] / 2 - 0.5
    r, k = np.unravel_index(np.argmax(img), img.shape)
    assert abs(k - col) <= 1.5 and abs(r - row) <= 1.5, ((k, r), (col, row))


def test_gouraud_loses_a_mid_facet_highlight_that_phong_keeps():
    s = uv_sphere(8, 4)
    tri = s.points[s.faces[0]]
    d = tri.mean(axis=0) / np.linalg.norm(tri.mean(axis=0))       # face centre direction
    M = fit_matrix(s.points, 1.0)
    target = 5.0 * d
    st = dict(terms="specular", ks=1.0, shininess=60.0, light_position=tuple(target),
              camera_position=tuple(target), ls=(1.0, 1.0, 1.0))
    phong = _f(render_image(s, ShadingState(interpolation="phong", **st), SQ))
    gouraud = _f(render_image(s, ShadingState(interpolation="gouraud", **st), SQ))
    # phong: the highlight at the facet's centre
    centre = M[:3, :3] @ tri.mean(axis=0)
    col, row = int((centre[0] + 1) * SQ[0] / 2), int((1 - centre[1]) * SQ[1] / 2)
    assert phong[row - 3:row + 4, col - 3:col + 4].max() > 0.85
    assert gouraud.max() < 0.25, gouraud.max()


@pytest.mark.parametrize("size", [(160, 120), (200, 100), (90, 160)])
def test_course_camera_fits_the_teapot_box_to_the_window(size):
    t = teapot()
    st = ShadingState(ka=0.6, background=(0.0, 0.0, 0.0))
    img = render_image(t, st, size)
    covered = img.max(axis=2) > 0
    rows, cols = np.nonzero(covered)
    M = fit_matrix(t.points, size[0] / size[1])
    lo, hi = t.points.min(axis=0), t.points.max(axis=0)
    corners = np.array([[x, y, z, 1.0] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
    ndc = (corners @ M.T)[:, :3]
    w, h = size
    # within 2 px: the extreme points are thin tips (spout, handle) that cover little
    assert abs(cols.min() - (ndc[:, 0].min() + 1) * w / 2) <= 2.0
    assert abs(cols.max() + 1 - (ndc[:, 0].max() + 1) * w / 2) <= 2.0
    assert abs(rows.min() - (1 - ndc[:, 1].max()) * h / 2) <= 2.0
    assert abs(rows.max() + 1 - (1 - ndc[:, 1].min()) * h / 2) <= 2.0
    # the box touches the cube [-1, 1]^3 within the margin on its tightest side
    assert np.isclose(np.abs(ndc).max(), 0.95)


def test_sphere_stays_round_in_a_wide_window():
    s = uv_sphere(48, 24)
    img = render_image(s, ShadingState(ka=0.6, background=(0.0, 0.0, 0.0)), (200, 100))
    rows, cols = np.nonzero(img.max(axis=2) > 0)
    assert abs((cols.max() - cols.min()) - (rows.max() - rows.min())) <= 1


def test_the_front_occludes_the_back():
    # a small bright square in front (z = +0.5) of a large dark one (z = -0.5)
    sq = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]], dtype=float)
    pts = np.r_[np.c_[0.4 * sq, np.full(4, 0.5)], np.c_[sq, np.full(4, -0.5)]]
    faces = np.array([[0, 1, 2], [0, 2, 3], [4, 5, 6], [4, 6, 7]])
    normals = np.r_[np.tile([0.0, 0.0, 1.0], (4, 1)), np.tile([1.0, 0.0, 0.0], (4, 1))]
    mesh = CourseMesh(pts, faces, normals)
    for order in (faces, faces[::-1]):                 # drawing order must not matter
        m = CourseMesh(pts, order, normals)
        st = ShadingState(interpolation="phong", light_position=(0.0, 0.0, 5.0), ks=0.0)
        img = _f(render_image(m, st, SQ))
        centre = img[55:65, 55:65]
        bright = np.array(st.coefficients()[0]) + np.array(st.coefficients()[1])
        if not np.allclose(centre, bright, atol=2 / 255):
            save_failure("front_occludes_back", img, oracle.render(mesh, st, SQ)[0])
        assert np.allclose(centre, bright, atol=2 / 255), centre[0, 0] * 255
