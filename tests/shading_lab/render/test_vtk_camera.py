"""shading_lab.render.vtk_camera: the vtkCamera that `place_camera` sets, read back through VTK's
own matrices: in `course` VTK's projection times view is the depth flip (by hand), in `orbit`
VTK looks from the eye at the origin with +y up and projects as a 30-degree perspective written
here; a camera switched from course to orbit drops the explicit projection."""
from __future__ import annotations

import math

import numpy as np
import pytest
from vtkmodules.vtkRenderingCore import vtkCamera

from shading_lab.core.state import ShadingState
from shading_lab.render.vtk_camera import camera_pose, place_camera

FLIP = np.diag([1.0, 1.0, -1.0, 1.0])


def _np(m):
    return np.array([[m.GetElement(i, j) for j in range(4)] for i in range(4)])


def _composite(cam, aspect):
    return _np(cam.GetCompositeProjectionTransformMatrix(aspect, -1.0, 1.0))


@pytest.mark.parametrize("c", [(0.0, 0.0, 5.0), (1.0, -2.0, 3.5)])
@pytest.mark.parametrize("aspect", [1.0, 1.6])
def test_the_course_camera_is_the_depth_flip_whatever_c_and_aspect(c, aspect):
    cam = vtkCamera()
    place_camera(cam, ShadingState(camera="course", camera_position=c))
    np.testing.assert_allclose(cam.GetPosition(), c)
    np.testing.assert_allclose(_composite(cam, aspect), FLIP, atol=1e-12)


def _perspective(angle, aspect, near, far):
    f = 1.0 / math.tan(math.radians(angle) / 2)
    return np.array([[f / aspect, 0, 0, 0], [0, f, 0, 0],
                     [0, 0, (far + near) / (near - far), 2 * far * near / (near - far)], [0, 0, -1.0, 0]])


@pytest.mark.parametrize("eye", [(2.0, 3.0, 4.0), (-3.0, 1.0, -2.0)])
def test_the_orbit_camera_looks_at_the_origin_with_y_up_in_a_30_degree_view(eye):
    cam = vtkCamera()
    place_camera(cam, ShadingState(camera="orbit", camera_position=eye))
    d = np.linalg.norm(eye)
    near, far = cam.GetClippingRange()
    assert 0 < near < d - math.sqrt(3) and far > d + math.sqrt(3)        # the fitted model inside
    view = _np(cam.GetViewTransformMatrix())
    np.testing.assert_allclose(view @ [0, 0, 0, 1.0], [0, 0, -d, 1], atol=1e-12)
    np.testing.assert_allclose(view @ np.append(eye, 1.0), [0, 0, 0, 1], atol=1e-12)
    right = view[0, :3]
    assert abs(right[1]) < 1e-12 and view[1, :3] @ [0, 1.0, 0] > 0          # level horizon, +y up
    np.testing.assert_allclose(_composite(cam, 1.5), _perspective(30.0, 1.5, near, far) @ view, atol=1e-12)


def test_an_orbit_eye_given_wins_over_c_and_c_at_the_origin_stands_back_on_z():
    cam = vtkCamera()
    place_camera(cam, ShadingState(camera="orbit", camera_position=(1.0, 1.0, 1.0)), orbit_eye=np.array([0, 6.0, 0]))
    np.testing.assert_allclose(cam.GetPosition(), (0, 6, 0))
    np.testing.assert_allclose(cam.GetViewUp(), (0, 0, 1), atol=1e-12)      # looking down y: z is up
    place_camera(cam, ShadingState(camera="orbit", camera_position=(0.0, 0.0, 0.0)))
    assert cam.GetPosition()[:2] == (0.0, 0.0) and cam.GetPosition()[2] > math.sqrt(3)
    assert camera_pose(cam) == (cam.GetPosition(), cam.GetFocalPoint(), cam.GetViewUp())


def test_a_course_camera_switched_to_orbit_drops_the_explicit_projection():
    cam = vtkCamera()
    place_camera(cam, ShadingState(camera="course"))
    place_camera(cam, ShadingState(camera="orbit", camera_position=(0.0, 0.0, 5.0)))
    assert not cam.GetUseExplicitProjectionTransformMatrix()
    near, far = cam.GetClippingRange()
    np.testing.assert_allclose(_composite(cam, 1.0),
                               _perspective(30.0, 1.0, near, far) @ _np(cam.GetViewTransformMatrix()), atol=1e-12)
    place_camera(cam, ShadingState(camera="course", camera_position=(0.0, 1.0, 4.0)))
    np.testing.assert_allclose(_composite(cam, 2.0), FLIP, atol=1e-12)
