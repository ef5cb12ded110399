"""The lecture's formula in VTK's lighting terms: numbers only (no VTK import here).

It lives in the render layer, beside the scene it feeds; ParaView's module (`paraview/`) imports
it too, the one render module it may, so it must stay free of VTK imports (the layer test says so).

VTK's shader computes  Ambient*AmbientColor + sum over lights of
Diffuse*DiffuseColor*lightColor*df + Specular*SpecularColor*lightColor*sf,  with
lightColor = the light's colour * intensity, and it ignores a light's ambient colour.

* `vtk_values(state)`: the vtkProperty numbers of the VTK scene, whose fragment shader
  runs its own light loop (`light_loop.py`) with each light's Ld and Ls as uniforms:
  strengths with term isolation applied, AmbientColor = tint * sum of La over the lights
  that are on, DiffuseColor and SpecularColor = the tints.
* `vtk_one_light(state)`: the property and light numbers under which VTK's own shader
  (ParaView's representations, `paraview/state.py`) computes the formula for light 0:
  AmbientColor = tint * La; the light's colour * intensity = Ld (colour Ld/max(Ld),
  intensity max(Ld)); the light colour multiplies specular too, so SpecularColor =
  tint * Ls/Ld per channel; where a channel has Ld = 0 but Ls > 0 the ratio does not exist
  and the light turns white (intensity 1) with Ld folded into DiffuseColor and Ls into
  SpecularColor instead.  Both give exactly the formula.
"""
from __future__ import annotations

import numpy as np

from ..core.state import ShadingState

__all__ = ["vtk_values", "vtk_one_light", "MAX_SPECULAR_POWER", "NO_SPOT_CONE"]

# vtkProperty stops SpecularPower here: a larger shininess needs a shader of one's own
MAX_SPECULAR_POWER = 128.0
# the cone angle of a vtkLight that is no spot light (VTK's test is cone angle < 90)
NO_SPOT_CONE = 180.0


def _tints(state: ShadingState):
    return tuple(np.asarray(t, dtype=np.float64) for t in
                 (state.ka_color or state.color, state.kd_color or state.color, state.ks_color or (1.0, 1.0, 1.0)))


def _strengths(state: ShadingState) -> tuple[float, float, float]:
    use_a, use_d, use_s = state.selected_terms()
    return (state.ka if use_a else 0.0, state.kd if use_d else 0.0, state.ks if use_s else 0.0)


def vtk_values(state: ShadingState) -> dict:
    """The vtkProperty settings of the state's material for the scene's own light loop."""
    ta, td, ts = _tints(state)
    la = sum((np.asarray(light.la, dtype=np.float64) for light in state.lights if light.on), np.zeros(3))
    ambient, diffuse, specular = _strengths(state)
    return {"ambient": ambient, "diffuse": diffuse, "specular": specular,
            "ambient_color": tuple(ta * la), "diffuse_color": tuple(td), "specular_color": tuple(ts),
            "specular_power": float(state.shininess)}


def vtk_one_light(state: ShadingState) -> dict:
    """The vtkProperty and vtkLight settings that make VTK's own shader compute the formula
    for light 0 alone (its La, Ld, Ls, position; a light that is off gives Ld = Ls = 0)."""
    ta, td, ts = _tints(state)
    light = state.lights[0]
    on = 1.0 if light.on else 0.0
    La, Ld, Ls = (np.asarray(x, dtype=np.float64) * on for x in (light.la, light.ld, light.ls))
    ambient, diffuse, specular = _strengths(state)
    peak = float(Ld.max())
    if bool(np.all((Ld > 0) | (Ls == 0))) and peak > 0:
        light_color, intensity = Ld / peak, peak
        diffuse_color = td
        specular_color = ts * np.divide(Ls, Ld, out=np.zeros(3), where=Ld > 0)
    else:  # fold both light colours into the material, white light
        light_color, intensity = np.ones(3), 1.0
        diffuse_color = td * Ld
        specular_color = ts * Ls
    return {
        "ambient": ambient, "diffuse": diffuse, "specular": specular,
        "ambient_color": tuple(ta * La), "diffuse_color": tuple(diffuse_color),
        "specular_color": tuple(specular_color), "specular_power": float(state.shininess),
        "light_color": tuple(light_color), "light_intensity": float(intensity),
        "light_position": tuple(light.position), "light_positional": bool(light.positional),
    }
