"""A shading state in ParaView: `apply_state` shows a source in a render view with ParaView's own
representation, light and camera properties, computing the lecture's formula as far as they
can express it, and names in one warning what they cannot.

Runs in ParaView's Python (pvpython, pvbatch, the GUI's Python shell): it imports
`paraview.simple` and, of Shading Lab, the core alone (state, cameras, VTK's lighting
numbers).  How each part of the state is expressed:

* material and light 0: the numbers of `render.vtk_lighting.vtk_one_light` (La folded into
  AmbientColor, Ld the light's colour times its intensity, Ls/Ld in SpecularColor) as
  Ambient, Diffuse, Specular, AmbientColor, DiffuseColor, SpecularColor, SpecularPower; the
  light kit off and one scene light (Positional with cone angle 180 at q, or Directional
  from q toward the origin), DiffuseColor and Intensity; `terms` zeroes strengths.
* interpolation: `phong` is ParaView's Gouraud (VTK's OpenGL2 mapper lights per fragment
  with interpolated, renormalised normals), `flat` is Flat.  True `gouraud` (the formula at
  the vertices) has no property: shown as phong, and warned.
* the model matrix is the representation's UserTransform (`core.camera.model_matrix_for`);
  the view's FXAA, orientation axes and colour palette are off, its Background the state's.
* `orbit`: the perspective camera itself (30 degrees, at c, looking at the origin, the
  same up vector), the model fitted with aspect 1: the same picture.
* `course`: identity view and projection up to the depth flip, with the model fitted to
  the window's aspect.  A projection is no property; the camera is a parallel one at c
  looking down -z with parallel scale 1 (VTK takes v = (c - p)/|c - p| from the camera's
  position for parallel projections too, as the course does), and the UserTransform is the
  fitted model matrix followed by the course frame (`_course_frame`), so that VTK's own
  projection is the course's: x_ndc = x, y_ndc = y, whatever the aspect and c.  Culling,
  depth and, under MPI, the compositing's crop of each rank's picture to its geometry's
  footprint all see where the model is drawn.  The representation's ShaderReplacements
  (vertex-shader lines after VTK's own) take the position and normal VTK lights with back
  out of the frame, and, the model matrix scaling unevenly off aspect 1, make each vertex's
  normal unit before it is interpolated (the VTK scene pre-scales its normals for the same
  end).  The picture is the course's.
* shininess above 128, where vtkProperty stops SpecularPower: a fragment-shader line sets
  VTK's `specularPower` to it (as the VTK scene does with a uniform).
* normals other than the file's and crease splitting, the wireframe representation
  (ParaView's Wireframe lights its lines otherwise than the VTK scene), lights after the
  first, light 0's attenuation and spotlight cone, and Blinn-Phong (VTK's shader, which
  ParaView's representations use, computes r.v): warned.
"""
from __future__ import annotations

import json
from typing import Any

import numpy as np
from paraview import simple

from ..core.camera import ORBIT_VIEW_ANGLE, model_matrix_for, orbit_up
from ..core.state import ShadingState
from ..render.vtk_lighting import MAX_SPECULAR_POWER, NO_SPOT_CONE, vtk_one_light

__all__ = ["apply_state", "unexpressed", "shader_replacements"]


def unexpressed(state: ShadingState) -> list[str]:
    """What of `state` ParaView cannot express."""
    out = []
    if state.interpolation == "gouraud":
        out.append("interpolation 'gouraud' (ParaView lights per fragment: shown as phong)")
    if state.normals_source != "file":
        out.append(f"normals_source '{state.normals_source}' (the reader's normals are shown)")
    if state.crease_angle > 0:
        out.append(f"crease_angle {state.crease_angle:g} (no vertex splitting)")
    if state.representation == "wireframe":
        out.append("representation 'wireframe' (ParaView's Wireframe lights its lines otherwise)")
    if len(state.lights) > 1:
        out.append(f"lights 1 to {len(state.lights) - 1} (only light 0 is drawn)")
    first = state.lights[0]
    if first.positional and tuple(first.attenuation) != (1.0, 0.0, 0.0):
        out.append("light 0's attenuation (drawn without it)")
    if first.positional and first.spot:
        out.append("light 0's spotlight cone (drawn as a point light)")
    if state.specular == "blinn":
        out.append("specular 'blinn' (ParaView's shader uses r.v: shown as phong)")
    return out


def _course_frame(state: ShadingState, size):
    """(F, aspect, cx, cy): with F after the fitted model matrix, VTK's parallel camera at c
    looking down -z with parallel scale 1 draws the model where the course's identity
    projection does: x_ndc = (aspect x + cx - cx) / aspect = x, y_ndc = y."""
    aspect = size[0] / size[1]
    cx, cy = (float(t) for t in state.camera_position[:2])
    frame = np.array([[aspect, 0.0, 0.0, cx], [0.0, 1.0, 0.0, cy], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]])
    return frame, aspect, cx, cy


def shader_replacements(state: ShadingState, size: tuple[int, int]) -> list[dict]:
    """ShaderReplacements entries: for the course camera, the positions and normals that light
    the model taken back out of the course frame (`_course_frame`), each vertex normal made
    unit (the model matrix scales unevenly); and a shininess above 128."""
    out = []
    if state.camera == "course":
        _, aspect, cx, cy = _course_frame(state, size)
        out.append({"type": "vertex", "original": "//VTK::PositionVC::Impl", "replace_all": False,
                    "replacement": "//VTK::PositionVC::Impl\n"
                                   f"  vertexVCVSOutput.x = vertexVCVSOutput.x / {aspect!r} - {cx!r};\n"
                                   f"  vertexVCVSOutput.y = vertexVCVSOutput.y - {cy!r};\n"})
        out.append({"type": "vertex", "original": "//VTK::Normal::Impl", "replace_all": False,
                    "replacement": "//VTK::Normal::Impl\n"
                                   f"  normalVCVSOutput.x = normalVCVSOutput.x * {aspect!r};\n"
                                   "  normalVCVSOutput = normalize(normalVCVSOutput);\n"})
    if state.shininess > MAX_SPECULAR_POWER:
        out.append({"type": "fragment", "original": "//VTK::Normal::Impl", "replace_all": False,
                    "replacement": f"//VTK::Normal::Impl\n  specularPower = {float(state.shininess)!r};\n"})
    return out


def apply_state(state: ShadingState, source: Any, view: Any = None,
                size: tuple[int, int] = (800, 600)) -> str | None:
    """Show `source` in `view` (the active render view by default) at `size` shaded as `state`
    says; returns one warning naming what ParaView cannot express, or None."""
    view = view if view is not None else simple.GetActiveViewOrCreate("RenderView")
    w, h = int(size[0]), int(size[1])
    view.ViewSize = [w, h]
    display = simple.Show(source, view)
    simple.Render(view)            # the first render of a session resets the camera: before ours
    display.ColorArrayName = ["POINTS", ""]          # the solid colour: no scalar colouring
    v = vtk_one_light(state)
    display.Representation = "Wireframe" if state.representation == "wireframe" else "Surface"
    display.Interpolation = "Flat" if state.interpolation == "flat" else "Gouraud"
    display.Ambient, display.Diffuse, display.Specular = v["ambient"], v["diffuse"], v["specular"]
    display.AmbientColor = list(v["ambient_color"])
    display.DiffuseColor = list(v["diffuse_color"])
    display.SpecularColor = list(v["specular_color"])
    display.SpecularPower = min(v["specular_power"], MAX_SPECULAR_POWER)
    lo, hi = np.asarray(source.GetDataInformation().GetBounds(), dtype=np.float64).reshape(3, 2).T
    model = model_matrix_for(np.array([lo, hi]), state.camera, w / h)
    if state.camera == "course":
        model = _course_frame(state, (w, h))[0] @ model
    display.UserTransform = model.ravel().tolist()
    replacements = shader_replacements(state, (w, h))
    display.UseShaderReplacements = int(bool(replacements))
    display.ShaderReplacements = json.dumps(replacements)
    _light(view, v)
    _camera(view, state, (w, h))
    view.UseColorPaletteForBackground = 0
    view.Background = list(state.background)
    view.UseFXAA = 0
    view.OrientationAxesVisibility = 0
    missing = unexpressed(state)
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
        light.ConeAngle = NO_SPOT_CONE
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
        view.CameraParallelScale = 1.0
    else:
        if not np.any(c):
            c = np.array([0.0, 0.0, 5.0])
        view.CameraParallelProjection = 0
        view.CameraViewAngle = ORBIT_VIEW_ANGLE
        view.CameraPosition = c.tolist()
        view.CameraFocalPoint = [0.0, 0.0, 0.0]
        view.CameraViewUp = orbit_up(c).tolist()
