"""The lecture's formula in VTK's lighting terms: `vtk_values(state)`, the vtkProperty and
vtkLight numbers under which VTK's own shader computes it.  Numbers only (no VTK here): the
VTK scene (`render.scene`) and ParaView's representations (`paraview.state`) both apply them.

How the formula I = Ka La + Kd Ld max(l.n,0) + Ks Ls max(r.v,0)^s reaches VTK's shader
(VTK computes  Ambient*AmbientColor + Diffuse*DiffuseColor*lightColor*df
+ Specular*SpecularColor*lightColor*sf  with lightColor = light colour * intensity):

* La: VTK ignores a light's ambient colour, so it is folded in: AmbientColor = tint*La.
* Ld: the light's colour * intensity = Ld (colour Ld/max(Ld), intensity max(Ld)).
* Ls: the light colour multiplies specular too, so SpecularColor = tint*Ls/Ld per
  channel; where a channel has Ld = 0 but Ls > 0 the ratio does not exist and the
  light turns white (intensity 1) with Ld folded into DiffuseColor and Ls into
  SpecularColor instead.  Both give exactly the formula.
"""
from __future__ import annotations

import numpy as np

from .state import ShadingState

__all__ = ["vtk_values"]


def vtk_values(state: ShadingState) -> dict:
    """The vtkProperty and vtkLight settings that make VTK compute the state's formula."""
    Ka, Kd, Ks = (np.asarray(k, dtype=np.float64) for k in state.coefficients())
    ta = np.asarray(state.ka_color or state.color, dtype=np.float64)
    td = np.asarray(state.kd_color or state.color, dtype=np.float64)
    ts = np.asarray(state.ks_color or (1.0, 1.0, 1.0), dtype=np.float64)
    La, Ld, Ls = (np.asarray(x, dtype=np.float64) for x in (state.la, state.ld, state.ls))
    strengths = tuple(k if used else 0.0 for k, used in
                      zip((state.ka, state.kd, state.ks), state.selected_terms()))
    peak = float(Ld.max())
    ratio_ok = bool(np.all((Ld > 0) | (Ls == 0)))
    if ratio_ok and peak > 0:
        light_color, intensity = Ld / peak, peak
        diffuse_color = td
        specular_color = ts * np.divide(Ls, Ld, out=np.zeros(3), where=Ld > 0)
    else:  # fold both light colours into the material, white light
        light_color, intensity = np.ones(3), 1.0
        diffuse_color = td * Ld
        specular_color = ts * Ls
    return {
        "ambient": strengths[0], "diffuse": strengths[1], "specular": strengths[2],
        "ambient_color": tuple(ta * La), "diffuse_color": tuple(diffuse_color),
        "specular_color": tuple(specular_color), "specular_power": float(state.shininess),
        "light_color": tuple(light_color), "light_intensity": float(intensity),
        "light_position": tuple(state.light_position), "light_positional": bool(state.light_positional),
    }
