"""The page's picked-point readout: the text of what one click on the view shows (the window's
readout), `readout_lines(probe, state)`: p, n, v, then for each light that is on l, r (Phong) or
h (Blinn-Phong), its attenuation and spot factors and its three terms, then the terms summed over
the lights and the colour I.  The probe itself comes from `render.scene_pick.ScenePicker`, as in
the window.  No trame import here.
"""
from __future__ import annotations

from typing import Any

import numpy as np

from ..core.state import ShadingState

__all__ = ["readout_lines", "HINT"]

HINT = "Click the surface to see p and the vectors l, v, n, r there."     # the window's hint


def _v(a: Any) -> str:
    return "(" + ", ".join(f"{float(x):.3f}" for x in np.asarray(a, dtype=float).ravel()) + ")"


def readout_lines(probe: dict[str, Any] | None, state: ShadingState) -> list[str]:
    """The readout's lines for `probe` (the hint when the click missed the surface)."""
    if probe is None:
        return [HINT]
    out = [f"p = {_v(probe['p'])}", f"n = {_v(probe['n'])}", f"v = {_v(probe['v'])}"]
    half = state.specular == "blinn"
    for light in probe["lights"]:
        i = light["index"]
        out += [f"light {i}: l = {_v(light['l'])}",
                f"  {'h' if half else 'r'} = {_v(light['h'] if half else light['r'])}",
                f"  att = {light['att']:.3f}, spot = {light['spot']:.3f}",
                f"  ambient {_v(light['ambient'])}, diffuse {_v(light['diffuse'])}, "
                f"specular {_v(light['specular'])}"]
    if not probe["lights"]:
        out.append("(no light is on)")
    out += [f"ambient = {_v(probe['ambient'])}", f"diffuse = {_v(probe['diffuse'])}",
            f"specular = {_v(probe['specular'])}", f"I = {_v(probe['color'])}"]
    return out
