"""ShadingScene: the state drives vtkProperty, the scene light and the camera (no pixels here)."""
from __future__ import annotations

import numpy as np
import pytest

from tests.helpers import uv_sphere

from shading_lab.core.vtk_lighting import vtk_values
from shading_lab.render.scene import ShadingScene
from shading_lab.core.state import ShadingState
from meshio_course.mesh import CourseMesh, fit_matrix


def test_mapping_folds_la_and_carries_ls_over_ld():
    st = ShadingState(ka=0.2, kd=0.6, ks=0.5, color=(0.8, 0.4, 0.2), la=(0.5, 0.5, 1.0),
                      ld=(1.0, 0.5, 0.25), ls=(0.5, 0.5, 0.5))
    v = vtk_values(st)
    assert v["ambient"] == 0.2 and v["diffuse"] == 0.6 and v["specular"] == 0.5
    assert np.allclose(v["ambient_color"], [0.4, 0.2, 0.2])                     # tint * La
    assert np.allclose(np.array(v["light_color"]) * v["light_intensity"], [1.0, 0.5, 0.25])  # = Ld
    assert np.allclose(np.array(v["specular_color"]) * np.array(v["light_color"]) * v["light_intensity"],
                       [0.5, 0.5, 0.5])                                           # VTK's product = Ls
    assert np.allclose(np.array(v["diffuse_color"]) * np.array(v["light_color"]) * v["light_intensity"],
                       [0.8, 0.2, 0.05])                                          # tint * Ld


def test_mapping_falls_back_to_a_white_light_when_ld_has_a_zero_channel():
    st = ShadingState(ld=(0.0, 1.0, 1.0), ls=(1.0, 1.0, 1.0), color=(0.5, 0.5, 0.5), ks_color=(1, 1, 1))
    v = vtk_values(st)
    assert v["light_intensity"] == 1.0 and v["light_color"] == (1.0, 1.0, 1.0)
    assert np.allclose(v["diffuse_color"], [0.0, 0.5, 0.5])
    assert np.allclose(v["specular_color"], [1.0, 1.0, 1.0])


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
    assert sc.light.GetPosition() == pytest.approx((1.0, 2.0, 3.0))
    assert not sc.light.GetPositional() and sc.light.GetLightType() == 3      # scene light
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
