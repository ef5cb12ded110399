"""A shading state in ParaView: `apply_state` shows a source in a render view with ParaView's own
representation, light and camera properties, computing the lecture's formula as far as they
can express it, and names in one warning what they cannot.

Runs in ParaView's Python (pvpython, pvbatch, the GUI's Python shell): it imports
`paraview.simple` and, of Shading Lab, the core alone (state, cameras, VTK's lighting
numbers).  How each part of the state is expressed:

* material and light: the numbers of `core.vtk_lighting.vtk_values` (La folded into
  AmbientColor, Ld the light's colour times its intensity, Ls/Ld in SpecularColor) as
  Ambient, Diffuse, Specular, AmbientColor, DiffuseColor, SpecularColor, SpecularPower; the
  light kit off and one scene light (Positional with cone angle 180 at q, or Directional
  from q toward the origin), DiffuseColor and Intensity; `terms` zeroes strengths.
* interpolation: `phong` is ParaView's Gouraud (VTK's OpenGL2 mapper lights per fragment
  with interpolated, renormalised normals), `flat` is Flat.  True `gouraud` (the formula at
  the vertices) has no property: shown as phong, and warned.
* the model matrix is the representation's UserTransform; the view's FXAA, orientation
  axes and colour palette are off, its Background the state's.
* `orbit`: the perspective camera itself (30 degrees, at c, looking at the origin, the
  same up vector), the model fitted with aspect 1: the same picture.
* `course`: VTK's projection cannot be given as a property, so the course camera is a
  parallel one at c looking down -z (v = (c - p)/|c - p| as in the course, VTK taking v
  from the camera's position for parallel projections too) with ParallelScale 1, and the
  model fitted uniformly by the course's scale.  At aspect 1 that is the course picture;
  at any other aspect the course squeezes the model by the aspect (`fit_matrix`) and lets
  the window stretch it back, which ParaView's projection cannot: the silhouette is the
  same, the shading is computed on the unsqueezed model, and that is warned.  A viewer c
  off the z axis would shift a parallel camera's picture: warned.
* shininess above 128 (vtkProperty's limit), normals other than the file's, crease
  splitting: no property; warned.
"""
from __future__ import annotations

import numpy as np
from paraview import simple

from meshio_course.mesh import fit_matrix

from ..core.camera import ORBIT_VIEW_ANGLE, orbit_up
from ..core.state import ShadingState
from ..core.vtk_lighting import vtk_values

__all__ = ["apply_state", "unexpressed", "model_matrix"]

MAX_SPECULAR_POWER = 128.0


def unexpressed(state: ShadingState, size) -> list[str]:
    """What of `state` ParaView's properties cannot express at `size` (width, height)."""
    w, h = size
    out = []
    if state.interpolation == "gouraud":
        out.append("interpolation 'gouraud' (ParaView lights per fragment: shown as phong)")
    if state.shininess > MAX_SPECULAR_POWER:
        out.append(f"shininess {state.shininess:g} (SpecularPower stops at {MAX_SPECULAR_POWER:g})")
    if state.normals_source != "file":
        out.append(f"normals_source '{state.normals_source}' (the reader's normals are shown)")
    if state.crease_angle > 0:
        out.append(f"crease_angle {state.crease_angle:g} (no vertex splitting)")
    if state.camera == "course" and w != h:
        out.append(f"the course camera at {w}x{h} (no anisotropic projection: same silhouette, "
                   "shading on the unsqueezed model)")
    if state.camera == "course" and any(state.camera_position[:2]):
        out.append("the course camera with the viewer off the z axis (a parallel camera centres "
                   "its picture on the viewer)")
    return out


def model_matrix(bounds, state: ShadingState, size) -> np.ndarray:
    """The representation's UserTransform: the model fitted as the camera mode fits it, with
    the course's aspect correction taken out (ParaView's parallel projection keeps it)."""
    lo, hi = np.asarray(bounds[0::2], dtype=np.float64), np.asarray(bounds[1::2], dtype=np.float64)
    corners = np.array([lo, hi])
    if state.camera != "course":
        return fit_matrix(corners, 1.0)
    m = fit_matrix(corners, size[0] / size[1])
    s = m[2, 2]                                   # the uniform scale before the aspect correction
    return np.diag([s, s, s, 1.0]) @ np.block([[np.eye(3), -((lo + hi) / 2.0)[:, None]],
                                               [np.zeros((1, 3)), np.ones((1, 1))]])


def apply_state(state: ShadingState, source, view=None, size=(800, 600)) -> str | None:
    """Show `source` in `view` (the active render view by default) at `size` shaded as `state`
    says; returns one warning naming what ParaView cannot express, or None."""
    view = view if view is not None else simple.GetActiveViewOrCreate("RenderView")
    w, h = int(size[0]), int(size[1])
    view.ViewSize = [w, h]
    display = simple.Show(source, view)
    simple.Render(view)            # the first render of a session resets the camera: before ours
    display.ColorArrayName = ["POINTS", ""]          # the solid colour: no scalar colouring
    v = vtk_values(state)
    display.Representation = "Wireframe" if state.representation == "wireframe" else "Surface"
    display.Interpolation = "Flat" if state.interpolation == "flat" else "Gouraud"
    display.Ambient, display.Diffuse, display.Specular = v["ambient"], v["diffuse"], v["specular"]
    display.AmbientColor = list(v["ambient_color"])
    display.DiffuseColor = list(v["diffuse_color"])
    display.SpecularColor = list(v["specular_color"])
    display.SpecularPower = min(v["specular_power"], MAX_SPECULAR_POWER)
    display.UserTransform = model_matrix(source.GetDataInformation().GetBounds(), state, (w, h)).ravel().tolist()
    _light(view, v)
    _camera(view, state, (w, h))
    view.UseColorPaletteForBackground = 0
    view.Background = list(state.background)
    view.UseFXAA = 0
    view.OrientationAxesVisibility = 0
    missing = unexpressed(state, (w, h))
    return "ParaView cannot express " + "; ".join(missing) if missing else None


def _light(view, v) -> None:
    view.UseLight = 0                              # the light kit: off
    for old in list(view.AdditionalLights):
        simple.RemoveLight(old)
    light = simple.AddLight(view=view)
    light.Coords = "Scene"
    q = list(v["light_position"])
    if v["light_positional"]:
        light.Type = "Positional"
        light.ConeAngle = 180.0                    # not a spot light
    else:
        light.Type = "Directional"
        q = q if any(q) else [0.0, 0.0, 1.0]       # from q toward the origin; +z when q = 0
    light.Position = q
    light.FocalPoint = [0.0, 0.0, 0.0]
    light.DiffuseColor = list(v["light_color"])
    light.Intensity = v["light_intensity"]


def _camera(view, state: ShadingState, size) -> None:
    c = np.asarray(state.camera_position, dtype=np.float64)
    if state.camera == "course":
        view.CameraParallelProjection = 1
        view.CameraPosition = c.tolist()
        view.CameraFocalPoint = (c - [0.0, 0.0, 1.0]).tolist()
        view.CameraViewUp = [0.0, 1.0, 0.0]
        w, h = size
        view.CameraParallelScale = max(1.0, h / w)    # the course's window: [-1, 1] on its short side
    else:
        if not np.any(c):
            c = np.array([0.0, 0.0, 5.0])
        view.CameraParallelProjection = 0
        view.CameraViewAngle = ORBIT_VIEW_ANGLE
        view.CameraPosition = c.tolist()
        view.CameraFocalPoint = [0.0, 0.0, 0.0]
        view.CameraViewUp = orbit_up(c).tolist()
