"""ShadingScene: the state drives vtkProperty, the scene lights and the camera (no pixels here)."""
from __future__ import annotations

import numpy as np
import pytest

from meshio_course.mesh import CourseMesh, fit_matrix
from shading_lab.core.state import ShadingState
from shading_lab.render.scene import ShadingScene
from shading_lab.render.vtk_lighting import vtk_values
from tests.helpers import uv_sphere


def test_mapping_sums_la_over_the_lights_that_are_on():
    st = ShadingState(ka=0.2, kd=0.6, ks=0.5, color=(0.8, 0.4, 0.2), ks_color=(0.5, 1.0, 1.0),
                      lights=[{"la": (0.5, 0.5, 1.0)}, {"la": (0.25, 0.0, 0.0)},
                              {"la": (9.0, 9.0, 9.0), "on": False}])
    v = vtk_values(st)
    assert v["ambient"] == 0.2 and v["diffuse"] == 0.6 and v["specular"] == 0.5
    assert np.allclose(v["ambient_color"], [0.8 * 0.75, 0.4 * 0.5, 0.2 * 1.0])     # tint * sum La
    assert np.allclose(v["diffuse_color"], [0.8, 0.4, 0.2])                          # the tints: the
    assert np.allclose(v["specular_color"], [0.5, 1.0, 1.0])                         # loop adds Ld, Ls


def test_the_vtk_lights_mirror_the_state_lights():
    st = ShadingState(lights=[{"position": (1, 2, 3), "ld": (0.5, 0.25, 0.0), "attenuation": (1, 0.5, 0.1)},
                              {"position": (0, 1, 0), "positional": False, "on": False},
                              {"position": (0, 0, 2), "spot": True, "spot_direction": (0, 0, -1),
                               "spot_cutoff": 20, "spot_exponent": 4}])
    sc = ShadingScene(st)
    vl = sc.lights.vtk_lights
    assert sc.renderer.GetLights().GetNumberOfItems() == 3 and all(x.GetLightType() == 3 for x in vl)
    assert vl[0].GetPosition() == pytest.approx((1, 2, 3)) and vl[0].GetPositional()
    assert np.array(vl[0].GetDiffuseColor()) * vl[0].GetIntensity() == pytest.approx([0.5, 0.25, 0.0])
    assert vl[0].GetAttenuationValues() == pytest.approx((1, 0.5, 0.1)) and vl[0].GetConeAngle() == 180
    assert not vl[1].GetPositional() and not vl[1].GetSwitch()
    assert vl[2].GetConeAngle() == 20 and vl[2].GetExponent() == 4
    assert vl[2].GetFocalPoint() == pytest.approx((0, 0, 1))
    st.update(lights=[{"on": False}])
    assert sc.renderer.GetLights().GetNumberOfItems() == 1
    assert vl[0].GetSwitch() and vl[0].GetIntensity() == 0      # VTK keeps its lit path: no light
    sc.close()
    assert sc.renderer.GetLights().GetNumberOfItems() == 0


@pytest.mark.parametrize("terms,expect", [("ambient", (0.1, 0, 0)), ("diffuse", (0, 0.7, 0)),
                                          ("specular", (0, 0, 0.5)), ("all", (0.1, 0.7, 0.5))])
def test_terms_isolation_zeroes_the_other_strengths(terms, expect):
    v = vtk_values(ShadingState(terms=terms))
    assert (v["ambient"], v["diffuse"], v["specular"]) == pytest.approx(expect)


def test_scene_follows_the_state_and_calls_back():
    st = ShadingState()
    sc = ShadingScene(st)
    calls = []
    sc.render_callback = lambda: calls.append(1)
    sc.set_mesh(uv_sphere(12, 6))
    n0 = len(calls)
    st.update(ka=0.3, shininess=500.0, light_position=(1.0, 2.0, 3.0), light_positional=False)
    assert len(calls) == n0 + 1
    p = sc.property
    assert p.GetAmbient() == pytest.approx(0.3)
    assert p.GetSpecularPower() == 128.0           # VTK's clamp; the shader gets the real value:
    uni = sc.actor.GetShaderProperty().GetFragmentCustomUniforms()
    from vtkmodules.vtkCommonCore import reference
    val = reference(0.0)
    assert uni.GetUniformf("shadingLabShininess", val) and float(val) == pytest.approx(500.0)
    light = sc.lights.vtk_lights[0]
    assert light.GetPosition() == pytest.approx((1.0, 2.0, 3.0))
    assert not light.GetPositional() and light.GetLightType() == 3      # scene light
    assert sc.renderer.GetLights().GetNumberOfItems() == 1
    st.interpolation = "gouraud"
    assert sc.gouraud_actor.GetVisibility() and not sc.actor.GetVisibility()
    st.interpolation = "flat"
    assert sc.property.GetInterpolation() == 0 and sc.actor.GetVisibility()
    st.representation = "wireframe"
    assert sc.property.GetRepresentation() == 1
    sc.close()
    k = len(calls)
    st.ka = 0.5
    assert len(calls) == k and sc.renderer.GetActors().GetNumberOfItems() == 0


def test_set_mesh_failure_keeps_the_previous_mesh():
    sc = ShadingScene(ShadingState())
    good = uv_sphere(12, 6)
    sc.set_mesh(good)
    with pytest.raises(ValueError):          # the container itself refuses a face past the points
        CourseMesh(np.zeros((3, 3)), np.array([[0, 1, 5]]), np.zeros((3, 3)))
    bad = CourseMesh(np.full((3, 3), np.nan), np.array([[0, 1, 2]]), np.zeros((3, 3)))
    with pytest.raises(ValueError):
        sc.set_mesh(bad)
    assert sc.mesh is good
    assert sc._poly.GetNumberOfPoints() == good.n_points
    sc.close()


def test_course_camera_is_identity_up_to_the_depth_flip():
    st = ShadingState(camera="course", camera_position=(0.5, -1.0, 4.0))
    sc = ShadingScene(st)
    s = uv_sphere(12, 6)
    sc.set_mesh(s)
    sc.set_viewport_size(300, 150)
    cam = sc.renderer.GetActiveCamera()
    m = cam.GetCompositeProjectionTransformMatrix(2.0, -1, 1)
    total = np.array([[m.GetElement(i, j) for j in range(4)] for i in range(4)])
    assert np.allclose(total, np.diag([1, 1, -1, 1]))
    assert np.allclose(sc.model_matrix, fit_matrix(s.points, 2.0))
    assert cam.GetPosition() == pytest.approx((0.5, -1.0, 4.0))     # v = normalize(c - p)
    st.camera = "orbit"
    assert np.allclose(sc.model_matrix, fit_matrix(s.points, 1.0))
    assert not cam.GetUseExplicitProjectionTransformMatrix()
    assert cam.GetViewAngle() == 30.0
    sc.close()


def test_adding_and_removing_lights_draws_what_a_fresh_scene_draws():
    from shading_lab.render.headless import HeadlessView
    three = [{"position": (2, 2, 4)}, {"position": (-3, 1, 2), "ld": (0.2, 0.6, 1.0)},
             {"position": (0, -3, 1), "positional": False, "ls": (1.0, 0.3, 0.3)}]
    mesh = uv_sphere(24, 12)

    def fresh(lights):
        view = HeadlessView(ShadingState(lights=lights), (120, 90))
        view.scene.set_mesh(mesh)
        image = view.grab()
        view.close()
        return image
    view = HeadlessView(ShadingState(), (120, 90))
    view.scene.set_mesh(mesh)
    one = view.grab()
    view.scene.state.update(lights=three)
    assert np.array_equal(view.grab(), fresh(three))
    view.scene.state.update(lights=three[:1])
    assert np.array_equal(view.grab(), one)
    view.close()
    assert not np.array_equal(one, fresh(three))
