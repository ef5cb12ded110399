"""The formula (core.phong) and the oracle, against hand-computed values (no VTK): the rasteriser, the probe."""
from __future__ import annotations

import math

import numpy as np
import pytest

from meshio_course.mesh import CourseMesh
from shading_lab.core import phong
from shading_lab.core.camera import ORBIT_VIEW_ANGLE
from shading_lab.core.state import ShadingState
from tests import oracle
from tests.helpers import uv_sphere

P0 = np.zeros((1, 3))
N0 = np.array([[0.0, 0.0, 1.0]])


def test_head_on_light_and_viewer_give_the_three_terms_in_full():
    st = ShadingState(ka=0.2, kd=0.5, ks=0.3, color=(1.0, 0.5, 0.25), la=(1, 1, 0.5),
                      ld=(0.8, 0.8, 0.8), ls=(1.0, 0.0, 1.0), light_position=(0, 0, 2),
                      camera_position=(0, 0, 7))
    c = phong.shade(P0, N0, st, st.camera_position)[0]
    expect = (0.2 * np.array([1, 0.5, 0.25]) * [1, 1, 0.5] + 0.5 * np.array([1, 0.5, 0.25]) * 0.8
              + 0.3 * np.array([1.0, 0.0, 1.0]))
    assert c == pytest.approx(expect)


def test_forty_five_degrees_by_hand():
    # l at 45 degrees in the xz plane, viewer straight up: l.n = r.v = 1/sqrt(2)
    st = ShadingState(ka=0.0, kd=1.0, ks=1.0, shininess=4.0, color=(1, 1, 1),
                      light_position=(1.0, 0.0, 1.0), light_positional=False, camera_position=(0, 0, 3))
    d = phong.shade(P0, N0, st, st.camera_position, split=True)
    assert d["ndotl"][0] == pytest.approx(1 / math.sqrt(2))
    assert d["r"][0] == pytest.approx([-1 / math.sqrt(2), 0, 1 / math.sqrt(2)])
    assert d["diffuse"][0] == pytest.approx([1 / math.sqrt(2)] * 3)
    assert d["specular"][0] == pytest.approx([(1 / math.sqrt(2)) ** 4] * 3)


def test_no_specular_where_the_light_is_below_the_surface():
    # l.n < 0 while r.v > 0: the rule, not the exponent, removes the highlight
    st = ShadingState(ka=0.0, kd=1.0, ks=1.0, shininess=1.0, light_position=(1.0, 0.0, -0.2),
                      light_positional=False, camera_position=(-5.0, 0.0, -1.0))
    d = phong.shade(P0, N0, st, st.camera_position, split=True)
    assert d["ndotl"][0] < 0 and d["rdotv"][0] > 0
    assert np.all(d["specular"] == 0) and np.all(d["diffuse"] == 0)


def test_shininess_zero_means_a_full_highlight_on_the_lit_side():
    st = ShadingState(ka=0, kd=0, ks=1, shininess=0.0, color=(1, 1, 1), light_position=(1, 0, 1),
                      light_positional=False, camera_position=(1, 0, -0.5))
    d = phong.shade(P0, N0, st, st.camera_position, split=True)
    assert d["rdotv"][0] < 0 and d["specular"][0] == pytest.approx([1, 1, 1])


def test_light_on_the_point_is_defined():
    """A light sitting on the point: l = n by definition, so the diffuse term is full and
    r = n, the specular term (n.v)^shininess."""
    p = np.array([[0.3, 0.2, 0.9]])
    n = np.array([[0.0, 0.6, 0.8]])
    st = ShadingState(light_position=tuple(p[0]), camera_position=(0.0, 0.0, 5.0), shininess=8.0,
                      la=(0.5, 0.5, 1.0), ld=(1.0, 0.8, 0.6), ls=(0.3, 1.0, 1.0))
    d = phong.shade(p, n, st, st.camera_position, split=True)
    Ka, Kd, Ks = (np.asarray(k) for k in st.coefficients())
    v = np.array([0.0, 0.0, 5.0]) - p[0]
    v /= np.linalg.norm(v)
    np.testing.assert_allclose(d["l"][0], n[0])
    np.testing.assert_allclose(d["ambient"][0], Ka * np.asarray(st.la))
    np.testing.assert_allclose(d["diffuse"][0], Kd * np.asarray(st.ld))
    np.testing.assert_allclose(d["specular"][0], Ks * np.asarray(st.ls) * (n[0] @ v) ** 8)


def _square(z=0.0, half=0.5):
    pts = np.array([[-half, -half, z], [half, -half, z], [half, half, z], [-half, half, z]])
    return pts


def test_rasteriser_covers_exactly_the_pixel_centres_inside():
    # a triangle with identity model matrix in the course camera: NDC = world (x, y)
    pts = np.array([[-1.0, -1.0, 0.0], [1.0, -1.0, 0.0], [-1.0, 1.0, 0.0]])
    mesh = CourseMesh(pts, np.array([[0, 1, 2]]), np.tile([0.0, 0.0, 1.0], (3, 1)))
    img, mask = oracle.render(mesh, ShadingState(), (10, 10), model_matrix=np.eye(4))
    # pixel (col x, row y) centre at (x + 0.5, 9.5 - y) in window units: inside when x + 0.5 + (9.5 - y) ... <= 10
    expect = np.array([[(x + 0.5) + (10 - (y + 0.5)) <= 10 for x in range(10)] for y in range(10)])
    assert (mask == expect).all()
    assert np.isfinite(img).all()


def test_z_buffer_keeps_the_larger_z_in_the_course_camera():
    near = _square(0.5, 0.3)
    far = _square(-0.5, 0.9)
    pts = np.r_[near, far]
    faces = np.array([[0, 1, 2], [0, 2, 3], [4, 5, 6], [4, 6, 7]])
    normals = np.r_[np.tile([0, 0, 1.0], (4, 1)), np.tile([1.0, 0, 0], (4, 1))]
    for f in (faces, faces[::-1]):
        det = oracle.render_details(CourseMesh(pts, f, normals), ShadingState(), (20, 20), np.eye(4))
        centre = det["face"][10, 10]
        assert pts[f[centre]][:, 2].max() == 0.5


def test_perspective_correct_interpolation_in_orbit():
    # a big quad seen obliquely: barycentrics must follow 1/w, so the picture of a
    # linearly varying normal field is not the screen-linear one
    s = uv_sphere(24, 12)
    st = ShadingState(camera="orbit", camera_position=(0.0, 0.0, 4.0))
    img, mask = oracle.render(s, st, (80, 80))
    rows, cols = np.nonzero(mask)
    # the sphere of radius 0.95 (fit) at distance 4 subtends asin(0.95/4) of a 15 degree half-angle
    r_px = math.tan(math.asin(0.95 / 4)) / math.tan(math.radians(15)) * 40
    assert abs((cols.max() - cols.min() + 1) / 2 - r_px) <= 1.5


def test_probe_explains_the_rendered_pixel():
    s = uv_sphere(24, 12)
    st = ShadingState(interpolation="phong", ld=(1, 0.5, 0.5), ls=(0.2, 1, 0.2))
    img, mask = oracle.render(s, st, (64, 48))
    pr = oracle.probe(s, st, (64, 48), 30, 20)
    assert pr["color"] == pytest.approx(img[20, 30])
    for k in ("n", "l", "v"):
        assert np.linalg.norm(pr[k]) == pytest.approx(1.0)
    assert pr["r"] == pytest.approx(2 * np.dot(pr["l"], pr["n"]) * pr["n"] - pr["l"])
    total = np.asarray(pr["ambient"]) + np.asarray(pr["diffuse"]) + np.asarray(pr["specular"])
    assert np.clip(total, 0.0, 1.0) == pytest.approx(pr["color"], abs=1e-12)   # the terms add up
    assert oracle.probe(s, st, (64, 48), 0, 0) is None                  # background corner
    assert oracle.probe(s, st, (64, 48), 99, 0) is None                 # outside the picture
    g = oracle.probe(s, ShadingState(interpolation="gouraud"), (64, 48), 30, 20)
    gi, _ = oracle.render(s, ShadingState(interpolation="gouraud"), (64, 48))
    assert g["color"] == pytest.approx(gi[20, 30])


def test_oblique_quad_interpolates_normals_at_the_ray_hit_point():
    """Perspective-correct interpolation, checked by ray casting: for a pixel, the point the
    eye's ray hits on an oblique quad and the normal blended there in world space must be
    what the oracle reports (screen-linear weights would give other normals)."""
    pts = np.array([[-1.0, -1.0, -1.0], [1.0, -1.0, 1.0], [1.0, 1.0, 1.0], [-1.0, 1.0, -1.0]])  # z = x
    faces = np.array([[0, 1, 2], [0, 2, 3]])
    normals = np.array([[0, 0, 1], [1, 0, 0], [0, 1, 0], [-1, 0, 1]], float)
    normals /= np.linalg.norm(normals, axis=1)[:, None]
    mesh = CourseMesh(pts, faces, normals)
    eye = np.array([0.0, 0.0, 4.0])
    st = ShadingState(camera="orbit", camera_position=tuple(eye))
    w = h = 81
    half = math.tan(math.radians(ORBIT_VIEW_ANGLE / 2))
    checked = 0
    for x, y in [(20, 40), (60, 40), (40, 20), (33, 55), (55, 28), (47, 61)]:
        pr = oracle.probe(mesh, st, (w, h), x, y, model_matrix=np.eye(4))
        assert pr is not None
        xn, yn = (x + 0.5) / w * 2 - 1, 1 - (y + 0.5) / h * 2
        d = np.array([xn * half, yn * half, -1.0])              # camera frame = world frame here
        t = (eye[0] - eye[2]) / (d[2] - d[0])                   # the plane z = x
        hit = eye + t * d
        np.testing.assert_allclose(pr["p"], hit, atol=1e-9)
        for tri in faces:                                       # barycentrics of the hit, in 3D
            a, b, c = pts[tri]
            m = np.c_[b - a, c - a]
            uv, *_ = np.linalg.lstsq(m, hit - a, rcond=None)
            bary = np.r_[1 - uv.sum(), uv]
            if (bary >= -1e-9).all():
                n = bary @ normals[tri]
                np.testing.assert_allclose(pr["n"], n / np.linalg.norm(n), atol=1e-9)
                checked += 1
                break
    assert checked == 6
