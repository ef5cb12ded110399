"""shading_lab.render.light_loop: the vtkLights mirror the state's lights (colour times intensity is
Ld, position, cone, switch; one kept on at zero intensity when all are off), and the light
loop's uniforms hold the lights that are on in view coordinates, worked out by hand for a
camera on +z and one on +x."""
from __future__ import annotations

import math

import numpy as np
import pytest
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 -- the OpenGL actor, whose shader takes uniforms
from vtkmodules.vtkCommonCore import reference
from vtkmodules.vtkRenderingCore import vtkActor, vtkCamera, vtkRenderer

from shading_lab.core.state import ShadingState
from shading_lab.render.light_loop import SHININESS_UNIFORM, SceneLights

LIGHTS = [{"position": (2.0, 2.0, 4.0), "ld": (0.8, 0.4, 0.2), "attenuation": (1.0, 0.1, 0.01)},
          {"position": (9.0, 9.0, 9.0), "on": False},
          {"position": (0.0, 3.0, 4.0), "positional": False, "ls": (0.3, 0.2, 0.1)},
          {"position": (0.0, 3.0, 0.0), "spot": True, "spot_direction": (1.0, -2.0, 0.0), "spot_cutoff": 30.0,
           "spot_exponent": 5.0}]


@pytest.fixture
def lights():
    renderer = vtkRenderer()
    scene = SceneLights(renderer, vtkActor())
    yield scene
    scene.close()
    assert renderer.GetLights().GetNumberOfItems() == 0


def _camera(position):
    cam = vtkCamera()
    cam.SetPosition(*position)
    cam.SetFocalPoint(0.0, 0.0, 0.0)
    cam.SetViewUp(0.0, 1.0, 0.0)
    return cam


def _uniform(lights, name, kind):
    u = lights.actor.GetShaderProperty().GetFragmentCustomUniforms()
    if kind == "3f":
        v = [0.0, 0.0, 0.0]
        assert u.GetUniform3f(name, v), name
        return v
    r = reference(0 if kind == "i" else 0.0)
    assert (u.GetUniformi if kind == "i" else u.GetUniformf)(name, r), name
    return r.get()


def test_the_vtk_lights_mirror_the_states_lights(lights):
    lights.apply(ShadingState(lights=LIGHTS, shininess=40.0))
    assert lights.renderer.GetLights().GetNumberOfItems() == 4
    first, off, directional, spot = lights.vtk_lights
    np.testing.assert_allclose(np.array(first.GetDiffuseColor()) * first.GetIntensity(), (0.8, 0.4, 0.2))
    assert first.GetPosition() == (2.0, 2.0, 4.0) and first.GetPositional()
    assert first.GetAttenuationValues() == (1.0, 0.1, 0.01) and first.GetConeAngle() == 180.0
    assert not off.GetSwitch() and first.GetSwitch()
    assert not directional.GetPositional() and directional.GetPosition() == (0.0, 3.0, 4.0)
    assert spot.GetFocalPoint() == (1.0, 1.0, 0.0) and spot.GetConeAngle() == 30.0 and spot.GetExponent() == 5.0
    assert _uniform(lights, SHININESS_UNIFORM, "f") == 40.0
    lights.apply(ShadingState(lights=LIGHTS[:2]))
    assert lights.renderer.GetLights().GetNumberOfItems() == 2 and len(lights.vtk_lights) == 2


def test_with_every_light_off_one_stays_on_at_zero_intensity(lights):
    lights.apply(ShadingState(lights=[{"on": False}, {"on": False, "position": (1.0, 0.0, 0.0)}]))
    assert lights.vtk_lights[0].GetSwitch() and lights.vtk_lights[0].GetIntensity() == 0.0
    lights.before_render(_camera((0.0, 0.0, 5.0)))
    assert _uniform(lights, "shlCount", "i") == 0


@pytest.mark.parametrize("eye, to_view", [
    ((0.0, 0.0, 5.0), lambda q: (q[0], q[1], q[2] - 5.0)),          # view = translate(0, 0, -5)
    ((5.0, 0.0, 0.0), lambda q: (-q[2], q[1], q[0] - 5.0)),         # right = -z, up = y, back = x
])
def test_the_loops_uniforms_hold_the_lights_that_are_on_in_view_coordinates(lights, eye, to_view):
    lights.apply(ShadingState(lights=LIGHTS, specular="blinn"))
    lights.before_render(_camera(eye))
    assert _uniform(lights, "shlCount", "i") == 3 and _uniform(lights, "shlBlinn", "i") == 1
    # slot 0: the first light; slot 1: the directional one (the light that is off takes no slot)
    np.testing.assert_allclose(_uniform(lights, "shlPosition0", "3f"), to_view((2.0, 2.0, 4.0)), atol=1e-6)
    assert _uniform(lights, "shlPositional0", "i") == 1
    np.testing.assert_allclose(_uniform(lights, "shlLd0", "3f"), (0.8, 0.4, 0.2), atol=1e-6)
    np.testing.assert_allclose(_uniform(lights, "shlAttenuation0", "3f"), (1.0, 0.1, 0.01), atol=1e-6)
    rotated = np.subtract(to_view((0.0, 0.6, 0.8)), to_view((0.0, 0.0, 0.0)))       # a direction: no shift
    np.testing.assert_allclose(_uniform(lights, "shlPosition1", "3f"), rotated, atol=1e-6)
    assert _uniform(lights, "shlPositional1", "i") == 0
    np.testing.assert_allclose(_uniform(lights, "shlLs1", "3f"), (0.3, 0.2, 0.1), atol=1e-6)
    axis = np.subtract(to_view((5 ** -0.5, -2 * 5 ** -0.5, 0.0)), to_view((0.0, 0.0, 0.0)))
    np.testing.assert_allclose(_uniform(lights, "shlSpotAxis2", "3f"), axis, atol=1e-6)
    assert _uniform(lights, "shlSpot2", "i") == 1
    assert _uniform(lights, "shlSpotCos2", "f") == pytest.approx(math.sqrt(3) / 2, abs=1e-6)
    assert _uniform(lights, "shlSpotExponent2", "f") == pytest.approx(5.0)
    np.testing.assert_allclose(_uniform(lights, "shlPosition3", "3f"), 0.0)                 # the unused slot
    assert _uniform(lights, "shlSpot3", "i") == 0
