"""The scene's lights: the state's lights as vtkLights, and the light loop that replaces VTK's.

VTK's own shader can compute attenuation and spot falloff as the formula says (the tests
check it), but not the rest of the model: it multiplies diffuse and specular by the one
light colour (no separate Ls per light), has no Blinn-Phong, floors r.v at 1e-5, treats a
cone of exactly 90 degrees as no spot, and clamps the exponent at 128.  So the scene keeps
VTK for what it does exactly (rasterising, interpolating positions and normals, the normal
matrix, the back-face flip) and replaces the fragment shader's light calculation with the
loop below, which evaluates `core.phong`'s formula for up to MAX_LIGHTS lights.

The vtkLights mirror the state's lights (position, positional or directional, colour Ld,
attenuation, cone and exponent, on/off), so whatever reads the renderer's lights sees the
scene as it is; the loop reads its own uniforms (VTK declares custom uniforms itself),
set before every frame in view coordinates (the viewer at the origin, so
v = normalize(-vertexVC)).
"""
from __future__ import annotations

import math

import numpy as np
from vtkmodules.vtkRenderingCore import vtkActor, vtkCamera, vtkLight, vtkRenderer

from ..core.light import Light
from ..core.state import ShadingState
from .vtk_lighting import NO_SPOT_CONE

__all__ = ["SceneLights", "SHININESS_UNIFORM"]

SHININESS_UNIFORM = "shadingLabShininess"

_ONE_LIGHT = """
  if (shlCount > {i}) {{
    vec3 l = shlPosition{i};
    float weight = 1.0;
    if (shlPositional{i} != 0) {{
      vec3 toLight = shlPosition{i} - vertexVC.xyz;
      float d = length(toLight);
      l = d > 0.0 ? toLight / d : normalVCVSOutput;
      weight = 1.0 / (shlAttenuation{i}.x + shlAttenuation{i}.y * d + shlAttenuation{i}.z * d * d);
      if (shlSpot{i} != 0) {{
        float c = dot(-l, shlSpotAxis{i});
        weight *= c >= shlSpotCos{i} ? (shlSpotExponent{i} == 0.0 ? 1.0 : pow(max(c, 0.0), shlSpotExponent{i})) : 0.0;
      }}
    }}
    float ndotl = dot(normalVCVSOutput, l);
    if (ndotl > 0.0) {{
      shlDiffuse += weight * ndotl * shlLd{i};
      float base = 0.0;
      bool defined = true;
      if (shlBlinn != 0) {{
        vec3 halfway = l + shlV;
        float hl = length(halfway);
        defined = hl > 0.0;
        if (defined) {{ base = dot(normalVCVSOutput, halfway / hl); }}
      }} else {{
        base = dot(2.0 * ndotl * normalVCVSOutput - l, shlV);
      }}
      float s = !defined ? 0.0 : (specularPower == 0.0 ? 1.0 : (base > 0.0 ? pow(base, specularPower) : 0.0));
      shlSpecular += weight * s * shlLs{i};
    }}
  }}"""

# the loop, unrolled for the state's lights (VTK's custom uniforms are scalars and vectors,
# shlPosition0, ..., not arrays): a loop over all MAX_LIGHTS would cost a software rasterizer
# twice the fragment time of one light, so the shader is rebuilt when the count changes
def _loop(count: int) -> str:
    return ("\n  vec3 shlDiffuse = vec3(0.0);\n  vec3 shlSpecular = vec3(0.0);\n"
            "  vec3 shlV = normalize(-vertexVC.xyz);"
            + "".join(_ONE_LIGHT.format(i=i) for i in range(count))
            + "\n  fragOutput0 = vec4(ambientColor + shlDiffuse * diffuseColor + shlSpecular * specularColor,"
              " opacity);\n")


def _vtk_light(renderer) -> vtkLight:
    light = vtkLight()
    light.SetLightTypeToSceneLight()
    renderer.AddLight(light)
    return light


class SceneLights:
    """The lights of one renderer and the light loop of one actor's shader, kept in step with
    the state by `apply(state)`; `before_render(camera)` sets the loop's uniforms."""

    def __init__(self, renderer: vtkRenderer, actor: vtkActor):
        self.renderer = renderer
        self.actor = actor
        self.vtk_lights: list[vtkLight] = []
        self._state_lights: tuple[Light, ...] = ()
        self._blinn = 0
        sp = actor.GetShaderProperty()
        sp.AddFragmentShaderReplacement(
            "//VTK::Normal::Impl", True,
            "//VTK::Normal::Impl\n  specularPower = " + SHININESS_UNIFORM + ";\n", False)
        self._loop_lights = 0          # how many lights the shader's loop is unrolled for
        self._uniforms = sp.GetFragmentCustomUniforms()

    def apply(self, state: ShadingState) -> None:
        """Mirror the state's lights as vtkLights and remember what the loop needs."""
        lights = state.lights
        want = len(lights)
        if want != self._loop_lights:
            sp = self.actor.GetShaderProperty()
            if self._loop_lights:
                sp.ClearFragmentShaderReplacement("//VTK::Light::Impl", True)
            sp.AddFragmentShaderReplacement("//VTK::Light::Impl", True, _loop(want), False)
            self._loop_lights = want
        while len(self.vtk_lights) < want:
            self.vtk_lights.append(_vtk_light(self.renderer))
        while len(self.vtk_lights) > want:
            self.renderer.RemoveLight(self.vtk_lights.pop())
        for vl, light in zip(self.vtk_lights, lights):
            ld = np.asarray(light.ld, dtype=np.float64)
            peak = float(ld.max())
            vl.SetColor(*(ld / peak if peak > 0 else np.ones(3)))
            vl.SetIntensity(peak)
            vl.SetPositional(light.positional)
            q = np.asarray(light.position, dtype=np.float64)
            vl.SetPosition(*(q if light.positional or np.any(q) else (0.0, 0.0, 1.0)))
            axis = np.asarray(light.spot_direction, dtype=np.float64)
            vl.SetFocalPoint(*(q + axis if light.spot else (0.0, 0.0, 0.0)))
            vl.SetAttenuationValues(*light.attenuation)
            vl.SetConeAngle(light.spot_cutoff if light.spot else NO_SPOT_CONE)
            vl.SetExponent(light.spot_exponent)
            vl.SetSwitch(light.on)
        if not any(light.on for light in lights):
            # VTK drops its lighting path (and with it the normals the loop reads) when no
            # light is on: keep the first one on at zero intensity; the loop has no light then
            self.vtk_lights[0].SetSwitch(True)
            self.vtk_lights[0].SetIntensity(0.0)
        self._state_lights = lights
        self._blinn = int(state.specular == "blinn")
        self._uniforms.SetUniformf(SHININESS_UNIFORM, float(state.shininess))

    def before_render(self, camera: vtkCamera) -> None:
        """Set the loop's uniforms in the view coordinates of `camera` (before every frame)."""
        view = np.array([[camera.GetViewTransformMatrix().GetElement(i, j) for j in range(4)]
                         for i in range(4)])
        rot = view[:3, :3]
        on = [light for light in self._state_lights if light.on]
        rows: dict[str, list] = {"position": [], "positional": [], "ld": [], "ls": [], "att": [], "spot": [],
                "axis": [], "cos": [], "exp": []}
        for light in on:
            q = np.asarray(light.position, dtype=np.float64)
            if light.positional:
                rows["position"].append(rot @ q + view[:3, 3])
            else:
                qn = float(np.linalg.norm(q))
                rows["position"].append(rot @ (q / qn if qn > 1e-12 else np.array([0.0, 0.0, 1.0])))
            s = np.asarray(light.spot_direction, dtype=np.float64)
            rows["positional"].append(int(light.positional))
            rows["ld"].append(light.ld)
            rows["ls"].append(light.ls)
            rows["att"].append(light.attenuation)
            rows["spot"].append(int(light.spot))
            rows["axis"].append(rot @ (s / np.linalg.norm(s)))
            rows["cos"].append(math.cos(math.radians(light.spot_cutoff)))
            rows["exp"].append(light.spot_exponent)
        u = self._uniforms
        u.SetUniformi("shlCount", len(on))
        u.SetUniformi("shlBlinn", self._blinn)
        for i in range(self._loop_lights):
            used = i < len(on)
            for name, key in (("shlPosition", "position"), ("shlLd", "ld"), ("shlLs", "ls"),
                              ("shlAttenuation", "att"), ("shlSpotAxis", "axis")):
                u.SetUniform3f(f"{name}{i}", [float(x) for x in rows[key][i]] if used else [0.0, 0.0, 0.0])
            for name, key in (("shlPositional", "positional"), ("shlSpot", "spot")):
                u.SetUniformi(f"{name}{i}", rows[key][i] if used else 0)
            for name, key in (("shlSpotCos", "cos"), ("shlSpotExponent", "exp")):
                u.SetUniformf(f"{name}{i}", float(rows[key][i]) if used else 0.0)

    def close(self) -> None:
        for vl in self.vtk_lights:
            self.renderer.RemoveLight(vl)
        self.vtk_lights = []
