"""The scene's vtkCamera placed as the core's cameras say (`core.camera`): `place_camera`.

`course`: the viewer c at the view origin, looking down -z, with the explicit projection
`course_projection(c)` (view x projection = the depth flip).  `orbit`: perspective from the
eye toward the origin, +y up (`orbit_up`), ORBIT_VIEW_ANGLE, clipped around the fitted model.
"""
from __future__ import annotations

import numpy as np
from vtkmodules.vtkRenderingCore import vtkCamera

from ..core.camera import ORBIT_VIEW_ANGLE, course_projection, orbit_clipping, orbit_up
from ..core.state import ShadingState
from ._vtk import vtk_matrix

__all__ = ["place_camera", "camera_pose", "DEFAULT_ORBIT_EYE"]

DEFAULT_ORBIT_EYE = (0.0, 0.0, 5.0)     # where the orbit eye stands when c is the origin


def place_camera(cam: vtkCamera, state: ShadingState, orbit_eye: np.ndarray | None = None) -> None:
    """Set `cam` to the state's camera; in `orbit` at `orbit_eye` when given, else at c."""
    c = np.asarray(state.camera_position, dtype=np.float64)
    if state.camera == "orbit" and orbit_eye is not None:
        c = orbit_eye
    if state.camera == "course":
        cam.SetParallelProjection(False)
        cam.SetPosition(*c)
        cam.SetFocalPoint(c[0], c[1], c[2] - 1.0)
        cam.SetViewUp(0.0, 1.0, 0.0)
        cam.SetExplicitProjectionTransformMatrix(vtk_matrix(course_projection(c)))
        cam.UseExplicitProjectionTransformMatrixOn()
        return
    cam.UseExplicitProjectionTransformMatrixOff()
    cam.SetParallelProjection(False)
    if not np.any(c):
        c = np.array(DEFAULT_ORBIT_EYE)
    cam.SetPosition(*c)
    cam.SetFocalPoint(0.0, 0.0, 0.0)
    cam.SetViewUp(*orbit_up(c))
    cam.SetViewAngle(ORBIT_VIEW_ANGLE)
    cam.SetClippingRange(*orbit_clipping(c))


def camera_pose(cam: vtkCamera) -> tuple:
    """(position, focal point, view up): what a host changing the camera would change."""
    return (cam.GetPosition(), cam.GetFocalPoint(), cam.GetViewUp())
