"""Where shading methods break: extreme shininess, a light behind the surface or on a
vertex, zero-length normals in the file, a non-uniform model scale, back faces.

Each case: VTK agrees with the oracle on the interior (thresholds in
tests/helpers.py), the oracle's picture is finite, and nothing is darker
than the ambient term (no black speckles) or brighter than the formula allows on
the dark side (no light leaking).
"""
from __future__ import annotations

import numpy as np
import pytest

from meshio_course.mesh import CourseMesh, fit_matrix
from shading_lab.core.state import ShadingState
from tests import oracle
from tests.helpers import compare_with_oracle, erode, hemisphere_bowl, interior, uv_sphere

INTERPS = ["flat", "gouraud", "phong"]
SQ = (120, 120)


def _ambient(st):
    return np.array(st.coefficients()[0]) * np.array(st.la)


@pytest.mark.parametrize("interp", INTERPS)
@pytest.mark.parametrize("shininess", [0.0, 1e4])
def test_extreme_shininess(interp, shininess):
    st = ShadingState(interpolation=interp, shininess=shininess, ks=0.6, kd=0.3)
    img, det = compare_with_oracle(f"shininess_{shininess:g}_{interp}", uv_sphere(32, 16), st, SQ)
    assert np.isfinite(det["image"]).all()
    inner = interior(det, interp)
    assert (img[inner] >= _ambient(st) - 1 / 255).all()
    if shininess == 0:
        # 0^0 = 1: the specular term fills the lit side, so lit pixels carry ks*Ls in full
        lit = inner & (det["image"].sum(axis=2) > _ambient(st).sum() + 0.7)
        assert lit.sum() > 100


@pytest.mark.parametrize("interp", INTERPS)
def test_light_behind_the_surface_leaks_nothing(interp):
    st = ShadingState(interpolation=interp, light_position=(0.3, 0.2, -6.0), ks=1.0, shininess=2.0)
    s = uv_sphere(24, 12)
    img, det = compare_with_oracle(f"light_behind_{interp}", s, st, SQ)
    # the visible hemisphere's interior (away from the terminator at the silhouette) is ambient only
    inner = erode(det["mask"], 6)
    assert np.abs(img[inner] - _ambient(st)).max() <= 1 / 255


@pytest.mark.parametrize("interp", INTERPS)
def test_light_at_a_vertex(interp):
    s = uv_sphere(24, 12)
    M = fit_matrix(s.points, 1.0)
    vertex = M[:3, :3] @ s.points[1] + M[:3, 3]         # a vertex of the first ring, in world frame
    st = ShadingState(interpolation=interp, light_position=tuple(vertex), ks=0.5)
    img, det = compare_with_oracle(f"light_at_vertex_{interp}", s, st, SQ)
    assert np.isfinite(det["image"]).all()
    # the probe at the vertex's pixel is finite too
    col, row = int((vertex[0] + 1) * SQ[0] / 2), int((1 - vertex[1]) * SQ[1] / 2)
    pr = oracle.probe(s, st, SQ, col, row)
    assert pr is not None
    for values in [pr, *pr["lights"]]:
        assert all(np.isfinite(np.asarray(v, dtype=float)).all() for k, v in values.items() if k != "lights")


@pytest.mark.parametrize("interp", ["gouraud", "phong"])
def test_zero_length_normals_in_the_file(interp):
    s = uv_sphere(24, 12)
    n = s.normals.copy()
    n[::5] = 0.0                       # every fifth normal missing
    n[7] = np.nan
    bad = CourseMesh(s.points, s.faces, n)
    st = ShadingState(interpolation=interp, normals_source="file")
    img, det = compare_with_oracle(f"zero_normals_{interp}", bad, st, SQ)
    inner = interior(det, interp)
    assert (img[inner] >= _ambient(st) - 1 / 255).all()                 # no black speckles
    # the repaired normals are close to the true ones: the picture stays near the clean sphere's
    clean = oracle.render(s, st, SQ)[0]
    assert np.abs(det["image"] - clean)[inner].mean() < 4 / 255


@pytest.mark.parametrize("interp", INTERPS)
def test_non_uniform_model_scale_uses_the_inverse_transpose(interp):
    s = uv_sphere(32, 16)
    M = np.diag([0.9, 0.35, 0.6, 1.0])
    st = ShadingState(interpolation=interp, light_position=(2.0, 3.0, 3.0), ks=0.7, shininess=20.0)
    img, det = compare_with_oracle(f"nonuniform_{interp}", s, st, SQ, model_matrix=M)
    # normals pushed through M itself (the classic mistake) would give a visibly different picture:
    A = M[:3, :3]
    wrong = CourseMesh(s.points, s.faces, s.normals @ (A.T @ A).T)
    if interp != "flat":                                  # flat uses the faces' own normals
        bad = oracle.render(wrong, st, SQ, model_matrix=M)[0]
        inner = interior(det, interp)
        assert np.abs(img - bad)[inner].max() > 10 / 255


@pytest.mark.parametrize("interp", INTERPS)
def test_back_faces_inside_an_open_bowl(interp):
    bowl = hemisphere_bowl(24, 8)
    st = ShadingState(interpolation=interp, light_position=(0.5, 1.0, 4.0), ks=0.5)
    img, det = compare_with_oracle(f"bowl_{interp}", bowl, st, SQ)
    assert (~det["front"][det["mask"]]).sum() > 1000          # we do look at back faces
    inner = interior(det, interp)
    assert (img[inner] >= _ambient(st) - 1 / 255).all()
    if interp == "phong":
        # two-sided lighting: the inside faces the light, so most of it is lit above ambient
        assert (img[inner].sum(axis=1) > _ambient(st).sum() + 0.1).mean() > 0.5
