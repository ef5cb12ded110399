"""The rest of the reflection model: several lights, distance attenuation, spotlights and
Blinn-Phong, VTK's pictures against the NumPy oracle in all three interpolations, and behaviour
checks that could not pass by accident (thresholds: tests/helpers.py)."""
from __future__ import annotations

import numpy as np
import pytest

from meshio_course.mesh import CourseMesh
from shading_lab.core.state import ShadingState
from shading_lab.render.headless import HeadlessView, render_image
from tests.helpers import compare_with_oracle, teapot, uv_sphere

INTERPOLATIONS = ("flat", "gouraud", "phong")
LIGHTS = {
    "warm point": {"position": (2.0, 1.5, 3.0), "la": (0.05, 0.03, 0.0), "ld": (0.8, 0.6, 0.3),
                   "ls": (1.0, 0.9, 0.6)},
    "blue from the left": {"position": (-3.0, 0.5, 1.0), "positional": False, "la": (0.0, 0.0, 0.1),
                           "ld": (0.2, 0.3, 0.9), "ls": (0.3, 0.3, 1.0)},
    "spot from above": {"position": (0.3, 2.5, 1.5), "spot": True, "spot_direction": (-0.3, -2.5, -1.5),
                        "spot_cutoff": 25.0, "spot_exponent": 6.0, "ld": (0.9, 0.9, 0.9), "ls": (0.5, 0.5, 0.5),
                        "attenuation": (0.5, 0.1, 0.05)},
}


def _cone_edge(state, width_deg=0.75):
    """Pixels within `width_deg` of a spotlight's cone edge: there the formula jumps from lit to
    unlit, and which side a pixel falls on depends on float32 rounding."""
    def exclude(det):
        p = det["position"]
        out = np.zeros(p.shape[:2], bool)
        for light in state.lights:
            if not (light.on and light.spot):
                continue
            to_p = p - np.asarray(light.position)
            s = np.asarray(light.spot_direction) / np.linalg.norm(light.spot_direction)
            with np.errstate(invalid="ignore"):
                angle = np.degrees(np.arccos(np.clip((to_p @ s) / np.linalg.norm(to_p, axis=2), -1, 1)))
            out |= np.abs(angle - light.spot_cutoff) < width_deg
        return out
    return exclude


@pytest.mark.parametrize("interp", INTERPOLATIONS)
@pytest.mark.parametrize("which", [*LIGHTS, "all three"])
def test_each_light_alone_and_all_together(interp, which):
    lights = list(LIGHTS.values()) if which == "all three" else [LIGHTS[which]]
    st = ShadingState(interpolation=interp, ka=0.3, kd=0.7, ks=0.6, shininess=20.0, lights=lights)
    compare_with_oracle(f"lights_{which.replace(' ', '_')}_{interp}", uv_sphere(48, 24), st,
                        exclude=_cone_edge(st))


@pytest.mark.parametrize("interp", INTERPOLATIONS)
def test_several_lights_on_the_teapot_with_one_off(interp):
    lights = [*LIGHTS.values(), {"position": (0, 0, 5), "ld": (5, 5, 5), "on": False}]
    st = ShadingState(interpolation=interp, lights=lights, specular="blinn")
    compare_with_oracle(f"teapot_lights_{interp}", teapot(), st, exclude=_cone_edge(st))


@pytest.mark.parametrize("interp", INTERPOLATIONS)
@pytest.mark.parametrize("distance", [1.5, 3.0, 6.0])
def test_attenuation_at_several_distances(interp, distance):
    st = ShadingState(interpolation=interp, ka=0.05, kd=0.9, ks=0.4,
                      lights=[{"position": (0.0, 0.0, distance), "attenuation": (0.2, 0.3, 0.15),
                               "ld": (3.0, 3.0, 3.0), "ls": (2.0, 2.0, 2.0)}])
    compare_with_oracle(f"attenuation_{distance}_{interp}", uv_sphere(48, 24), st)


@pytest.mark.parametrize("interp", INTERPOLATIONS)
@pytest.mark.parametrize("cutoff, exponent", [(12.0, 0.0), (20.0, 30.0), (90.0, 2.0)])
def test_a_spot_and_its_cone_edge(interp, cutoff, exponent):
    """A spot aimed at the sphere's front: the cone's edge crosses the lit side; 90 degrees is a
    spot too (VTK's own shader would not make it one)."""
    st = ShadingState(interpolation=interp, ka=0.1, lights=[
        {"position": (0.0, 0.0, 3.0), "spot": True, "spot_direction": (0.1, 0.0, -1.0),
         "spot_cutoff": cutoff, "spot_exponent": exponent}])
    compare_with_oracle(f"spot_{cutoff}_{exponent}_{interp}", uv_sphere(64, 32), st, size=(200, 150),
                        exclude=_cone_edge(st))


@pytest.mark.parametrize("interp", INTERPOLATIONS)
@pytest.mark.parametrize("specular", ["phong", "blinn"])
@pytest.mark.parametrize("shininess", [0.0, 8.0, 300.0])
def test_blinn_and_phong_in_every_interpolation(interp, specular, shininess):
    st = ShadingState(interpolation=interp, specular=specular, shininess=shininess, ks=0.8, ka=0.05)
    compare_with_oracle(f"{specular}_{shininess}_{interp}", uv_sphere(48, 24), st)


@pytest.mark.parametrize("camera", ["course", "orbit"])
def test_several_lights_in_both_cameras(camera):
    st = ShadingState(camera=camera, camera_position=(2.0, 1.0, 4.0) if camera == "orbit" else (0, 0, 5),
                      lights=list(LIGHTS.values()))
    compare_with_oracle(f"lights_camera_{camera}", teapot(), st, exclude=_cone_edge(st))


# --------------------------------------------------------------------------- behaviour
def _plane(size=2.0, n=40):
    """A square in z = 0 facing +z, fine enough for Gouraud to follow the light."""
    t = np.linspace(-size / 2, size / 2, n)
    x, y = np.meshgrid(t, t)
    pts = np.c_[x.ravel(), y.ravel(), np.zeros(x.size)]
    idx = np.arange(n * n).reshape(n, n)
    a, b, c, d = idx[:-1, :-1], idx[:-1, 1:], idx[1:, 1:], idx[1:, :-1]
    faces = np.concatenate([np.stack([a, b, c], -1).reshape(-1, 3), np.stack([a, c, d], -1).reshape(-1, 3)])
    return CourseMesh(pts, faces, np.tile([0.0, 0.0, 1.0], (len(pts), 1)))


@pytest.mark.parametrize("interp", INTERPOLATIONS)
def test_doubling_the_distance_with_c_alone_quarters_the_diffuse_term(interp):
    """att = 1/(a + c d^2) with a negligible: the point under the light at d, then at 2d."""
    plane = _plane()
    centre = []
    for d in (1.2, 2.4):
        st = ShadingState(interpolation=interp, ka=0.0, ks=0.0, kd=1.0, color=(1, 1, 1),
                          lights=[{"position": (0.0, 0.0, d), "attenuation": (1e-9, 0.0, 1.0),
                                   "ld": (0.8 * 1.2 ** 2,) * 3}])
        img = render_image(plane, st, (121, 121), model_matrix=np.eye(4)).astype(float)
        centre.append(img[60, 60, 0])
    assert centre[0] == pytest.approx(0.8 * 255, abs=1.5)            # 0.8 at d = 1.2
    assert centre[1] == pytest.approx(0.2 * 255, abs=1.5)            # a quarter at 2d
    assert centre[0] / centre[1] == pytest.approx(4.0, rel=0.03)


@pytest.mark.parametrize("interp", ["flat", "phong"])
def test_a_point_outside_the_cone_gets_only_the_ambient_term(interp):
    st = ShadingState(interpolation=interp, ka=0.3, color=(1.0, 1.0, 1.0), lights=[
        {"position": (0.0, 0.0, 3.0), "spot": True, "spot_direction": (0.0, 0.0, -1.0), "spot_cutoff": 8.0,
         "la": (0.5, 0.25, 1.0)}])
    s = uv_sphere(64, 32)
    img, det = compare_with_oracle(f"outside_cone_{interp}", s, st, exclude=_cone_edge(st))
    p = det["position"]
    to_p = p - np.array([0.0, 0.0, 3.0])
    with np.errstate(invalid="ignore"):
        angle = np.degrees(np.arccos(np.clip(-to_p[..., 2] / np.linalg.norm(to_p, axis=2), -1, 1)))
    outside = det["mask"] & (angle > 9.0)
    inside = det["mask"] & (angle < 7.0) & (det["front"])
    assert outside.sum() > 1000 and inside.sum() > 50
    ambient = 0.3 * np.array([0.5, 0.25, 1.0])
    assert np.abs(img[outside] - ambient).max() <= 1.0 / 255 + 1e-9
    assert (img[inside].sum(axis=1) > ambient.sum() + 0.3).all()        # the cone is lit


def test_blinn_highlight_is_wider_than_phong_at_the_same_exponent():
    sizes = {}
    for specular in ("phong", "blinn"):
        st = ShadingState(specular=specular, shininess=32.0, terms="specular", ks=1.0)
        img = render_image(uv_sphere(96, 48), st, (200, 150)).astype(float) / 255
        sizes[specular] = int((img.max(axis=2) > 0.5).sum())
    assert sizes["phong"] > 20
    assert sizes["blinn"] > 2.5 * sizes["phong"]        # n.h is about cos(angle/2): about 4x wider


def test_an_unlit_scene_shows_only_the_background():
    st = ShadingState(lights=[{"on": False}], background=(0.2, 0.3, 0.4))
    img = render_image(uv_sphere(24, 12), st, (80, 60))
    assert np.abs(img[2, 2].astype(int) - [51, 76, 102]).max() <= 1      # the background
    assert tuple(img[30, 40]) == (0, 0, 0)                # no light on: no ambient, no diffuse


def test_vtks_own_attenuation_and_spot_falloff_follow_the_formula():
    """Before the scene's own light loop replaced VTK's: VTK's shader, given the mirrored
    vtkLight, already computes att = 1/(a + b d + c d^2) and the spot factor as the formula does
    (diffuse only: VTK's specular differs, which is one reason for the replacement)."""
    st = ShadingState(ka=0.0, ks=0.0, kd=1.0, color=(1, 1, 1), lights=[
        {"position": (0.2, 0.3, 2.5), "attenuation": (0.3, 0.2, 0.1), "spot": True,
         "spot_direction": (-0.2, -0.3, -2.5), "spot_cutoff": 35.0, "spot_exponent": 5.0, "ld": (2.0, 2.0, 2.0)}])
    s = uv_sphere(64, 32)
    from tests import oracle
    with HeadlessView(st, (160, 120)) as view:
        view.scene.actor.GetShaderProperty().ClearFragmentShaderReplacement("//VTK::Light::Impl", True)
        view.scene.set_mesh(s)
        vtk_img = view.grab().astype(float) / 255
    det = oracle.render_details(s, st, (160, 120))
    from tests.helpers import interior
    inner = interior(det, "phong") & ~_cone_edge(st)(det)
    d = np.abs(vtk_img - det["image"])[inner]
    assert inner.sum() > 2000 and d.mean() <= 1 / 255 and d.max() <= 3 / 255
