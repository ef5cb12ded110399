"""VTK's pictures against the NumPy oracle, pixel by pixel (thresholds: tests/helpers.py).

Sphere and teapot, each interpolation mode, three parameter sets (the lecture's
default, coloured lights La != Ld != Ls, a sharp highlight with a coloured
directional light), in the `course` camera; the orbit camera on a subset.
"""
from __future__ import annotations

import pytest

from shading_lab.core.state import ShadingState
from tests.helpers import compare_with_oracle, teapot, uv_sphere

PARAMS = {
    "lecture": {},
    "coloured": {"ka": 0.3, "ks": 0.8, "shininess": 8.0, "la": (0.2, 0.2, 0.6),
                 "ld": (1.0, 0.7, 0.4), "ls": (0.6, 0.8, 1.0), "color": (0.9, 0.9, 0.8)},
    "sharp": {"ka": 0.05, "kd": 0.5, "ks": 1.0, "shininess": 300.0, "light_position": (-3.0, 1.0, 2.0),
              "light_positional": False, "ld": (0.0, 1.0, 1.0), "ls": (1.0, 1.0, 1.0),
              "ks_color": (1.0, 0.8, 0.6)},
}
MESHES = {}


def _mesh(name):
    if name not in MESHES:
        MESHES[name] = uv_sphere(24, 12) if name == "sphere" else teapot()
    return MESHES[name]


@pytest.mark.parametrize("params", list(PARAMS))
@pytest.mark.parametrize("interp", ["flat", "gouraud", "phong"])
@pytest.mark.parametrize("mesh", ["sphere", "teapot"])
def test_course_camera_matches_oracle(mesh, interp, params):
    st = ShadingState(interpolation=interp, camera="course", **PARAMS[params])
    compare_with_oracle(f"course_{mesh}_{interp}_{params}", _mesh(mesh), st)


@pytest.mark.parametrize("interp", ["flat", "gouraud", "phong"])
@pytest.mark.parametrize("mesh", ["sphere", "teapot"])
def test_orbit_camera_matches_oracle(mesh, interp):
    st = ShadingState(interpolation=interp, camera="orbit", camera_position=(2.0, 1.5, 3.5),
                      **PARAMS["coloured"])
    compare_with_oracle(f"orbit_{mesh}_{interp}", _mesh(mesh), st, size=(160, 120))


def test_wide_window_keeps_the_match():
    # 2:1 window: the fit matrix is non-uniform (x squeezed), normals via the inverse transpose
    st = ShadingState(interpolation="phong", **PARAMS["coloured"])
    compare_with_oracle("course_teapot_wide", _mesh("teapot"), st, size=(200, 100))


def test_terms_isolated_match_oracle():
    for t in ("ambient", "diffuse", "specular"):
        for interp in ("gouraud", "phong"):
            st = ShadingState(interpolation=interp, terms=t, **PARAMS["coloured"])
            compare_with_oracle(f"terms_{t}_{interp}", _mesh("sphere"), st)


def test_gouraud_follows_the_orbit_camera_and_course_stays_fixed():
    import numpy as np

    from shading_lab.render.headless import HeadlessView
    from tests import oracle
    from tests.helpers import MAX_TOL, interior
    mesh = _mesh("sphere")
    st = ShadingState(interpolation="gouraud", camera="orbit", camera_position=(0.0, 0.0, 4.0),
                      ks=0.9, shininess=10.0, light_position=(2.0, 2.0, 2.0))
    with HeadlessView(st, (120, 90)) as view:
        view.scene.set_mesh(mesh)
        view.grab()
        cam = view.scene.renderer.GetActiveCamera()
        cam.Azimuth(40.0)                       # what the interactor does on a drag
        cam.Elevation(20.0)
        cam.OrthogonalizeViewUp()
        img = view.grab().astype(float) / 255
        eye = np.array(cam.GetPosition())
        det = oracle.render_details(mesh, st, (120, 90), eye=eye)
        inner = interior(det, "gouraud")
        assert np.abs(img - det["image"])[inner].max() <= MAX_TOL
        # course: a drag must not move the HW#21 picture
        st.camera = "course"
        first = view.grab()
        cam.Azimuth(30.0)
        assert (view.grab() == first).all()
