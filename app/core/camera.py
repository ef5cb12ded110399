"""The two cameras' conventions and the model matrix, shared by the VTK scene, picking and the
tests' oracle.

`course` (the HW#21 picture): identity view and projection, up to the depth flip
DEPTH_FLIP = diag(1, 1, -1, 1): NDC = DEPTH_FLIP M p, so larger z is nearer the viewer
(an identity projection alone would make OpenGL's depth test keep the farthest fragment).
The viewer c is the state's `camera_position`, and v = (c - p)/|c - p| as the lecture says.
A renderer that puts the viewer at the origin of view space (VTK) gets the same picture
from the view `course_view(c)` = translate(-c) and the projection `course_projection(c)`
= DEPTH_FLIP translate(c): their product is DEPTH_FLIP.

`orbit`: perspective, vertical field of view ORBIT_VIEW_ANGLE, looking from c at the
origin with +y up (+z up when c lies on the y axis), near and far planes around the
fitted model (`orbit_clipping`).  `fitted_eye` places c along a direction at the distance
where the model's box just fits the view, whatever its aspect; `orbit_turn`
turns c about the origin (azimuth about +y, elevation kept short of the poles, so +y
stays up) and `orbit_zoom` moves it along its line of sight.

Model matrix: `fit_matrix` with the window's aspect in `course` (the box fills the
window, hence a non-uniform scale), with aspect 1 in `orbit`.
"""
from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

from meshio_course.mesh import fit_matrix, unit_rows

__all__ = ["DEPTH_FLIP", "ORBIT_VIEW_ANGLE", "model_matrix_for", "course_view", "course_projection",
           "orbit_up", "orbit_view", "orbit_projection", "orbit_clipping", "fitted_eye", "orbit_turn",
           "orbit_zoom", "zoom_in_view", "MAX_ELEVATION", "CLICK_SLOP", "TURN_DEGREES_PER_PIXEL",
           "ZOOM_PER_NOTCH"]

MAX_ELEVATION = 89.0      # degrees: turning stops short of looking straight down the y axis
# the mouse in every front-end: a press that moves at most CLICK_SLOP pixels is a click (a pick),
# a drag turns the orbit eye by TURN_DEGREES_PER_PIXEL, a wheel notch zooms by ZOOM_PER_NOTCH
CLICK_SLOP = 4
TURN_DEGREES_PER_PIXEL = 0.4
ZOOM_PER_NOTCH = 1.1

ORBIT_VIEW_ANGLE = 30.0
DEPTH_FLIP = np.diag([1.0, 1.0, -1.0, 1.0])


def model_matrix_for(points: ArrayLike, camera: str, aspect: float) -> np.ndarray:
    """The model matrix of the camera mode `camera` for a window of `aspect` (width / height)."""
    return fit_matrix(points, aspect if camera == "course" else 1.0)


def _translate(t) -> np.ndarray:
    m = np.eye(4)
    m[:3, 3] = t
    return m


def course_view(c: ArrayLike) -> np.ndarray:
    """The course camera's view matrix for a renderer with the viewer at the view origin."""
    return _translate(-np.asarray(c, dtype=np.float64))


def course_projection(c: ArrayLike) -> np.ndarray:
    """The course camera's projection to go with `course_view(c)`: their product is DEPTH_FLIP."""
    return DEPTH_FLIP @ _translate(np.asarray(c, dtype=np.float64))


def orbit_up(eye: ArrayLike) -> np.ndarray:
    """The orbit camera's up vector: +y, or +z when looking along the y axis."""
    e = unit_rows(np.asarray(eye, dtype=np.float64).reshape(1, 3))[0]      # NaN for 0: +y
    return np.array([0.0, 0.0, 1.0]) if abs(e[1]) > 0.999 else np.array([0.0, 1.0, 0.0])


def orbit_view(eye: ArrayLike) -> np.ndarray:
    """4x4 look-at matrix from `eye` to the origin (OpenGL: the camera looks down -z)."""
    eye = np.asarray(eye, dtype=np.float64)
    back = unit_rows(eye.reshape(1, 3))[0] if np.any(eye) else np.array([0.0, 0.0, 1.0])  # camera +z
    right = unit_rows(np.cross(orbit_up(eye), back).reshape(1, 3))[0]
    up = np.cross(back, right)
    v = np.eye(4)
    v[0, :3], v[1, :3], v[2, :3] = right, up, back
    v[:3, 3] = -v[:3, :3] @ eye
    return v


def orbit_projection(aspect: float, near: float, far: float, angle: float = ORBIT_VIEW_ANGLE) -> np.ndarray:
    """OpenGL's perspective matrix for a vertical field of view `angle` (degrees)."""
    f = 1.0 / math.tan(math.radians(angle) / 2.0)
    p = np.zeros((4, 4))
    p[0, 0], p[1, 1] = f / aspect, f
    p[2, 2], p[2, 3] = (near + far) / (near - far), 2.0 * near * far / (near - far)
    p[3, 2] = -1.0
    return p


def orbit_clipping(eye: ArrayLike) -> tuple[float, float]:
    """Near and far planes that hold the fitted model (inside the sphere of radius sqrt(3))."""
    d = float(np.linalg.norm(eye))
    r = math.sqrt(3.0) * 1.01
    return max(d - r, d * 1e-3, 1e-4), d + r


def fitted_eye(direction: ArrayLike, aspect: float, corners: ArrayLike, angle: float = ORBIT_VIEW_ANGLE,
               margin: float = 1.05) -> np.ndarray:
    """The eye along `direction` from which every point of `corners` (k, 3; the model's box in
    world coordinates) lies inside the view of `aspect` (width / height), the view cone opened
    by `margin`: the nearest such eye, so the model fills the view along its tighter side."""
    d = np.asarray(direction, dtype=np.float64).reshape(1, 3)
    d = unit_rows(d)[0] if np.any(d) else np.array([0.0, 0.0, 1.0])
    frame = orbit_view(d)[:3, :3]              # rows: right, up, back (toward the eye)
    local = np.asarray(corners, dtype=np.float64) @ frame.T
    tan_v = math.tan(math.radians(angle) / 2.0) / margin
    tan_h = tan_v * aspect
    distance = np.max(local[:, 2] + np.maximum(np.abs(local[:, 0]) / tan_h, np.abs(local[:, 1]) / tan_v))
    return d * max(float(distance), 1e-6)


def _angles(eye):
    x, y, z = (float(c) for c in eye)
    r = math.sqrt(x * x + y * y + z * z)
    return r, math.degrees(math.atan2(x, z)), math.degrees(math.asin(max(-1.0, min(1.0, y / r))))


def orbit_turn(eye: ArrayLike, d_azimuth: float, d_elevation: float) -> np.ndarray:
    """`eye` turned about the origin by `d_azimuth` degrees about +y and `d_elevation` degrees up,
    the elevation kept within +-MAX_ELEVATION."""
    r, az, el = _angles(eye)
    az = math.radians(az + d_azimuth)
    el = math.radians(max(-MAX_ELEVATION, min(MAX_ELEVATION, el + d_elevation)))
    return r * np.array([math.cos(el) * math.sin(az), math.sin(el), math.cos(el) * math.cos(az)])


def orbit_zoom(eye: ArrayLike, factor: float, nearest: float, farthest: float) -> np.ndarray:
    """`eye` moved along its line of sight to `factor` times its distance, kept in [nearest, farthest]."""
    e = np.asarray(eye, dtype=np.float64)
    r = float(np.linalg.norm(e))
    return e / r * min(max(r * factor, nearest), farthest)


def zoom_in_view(eye: ArrayLike, factor: float, corners: ArrayLike, aspect: float) -> np.ndarray:
    """`orbit_zoom` by `factor` between just outside the model (1.05 times its farthest corner)
    and ten times the distance where it fits a view of `aspect`: the wheel in every front-end."""
    c = np.asarray(corners, dtype=np.float64)
    radius = float(np.linalg.norm(c, axis=1).max())
    fit = float(np.linalg.norm(fitted_eye(eye, aspect, c)))
    return orbit_zoom(eye, factor, 1.05 * radius, 10.0 * fit)
