"""The reflection model: the lecture's Phong formula with several lights, evaluated in NumPy.

Per colour channel, at a point p with unit normal n and the viewer at c (world frame):

    I = Ka sum_i La_i + sum_i att_i spot_i (Kd Ld_i max(l_i.n, 0) + Ks Ls_i S_i)

over the lights that are on, with Ka, Kd, Ks the strengths times their tints
(`ShadingState.coefficients`) and

* l_i = (q_i - p)/|q_i - p| for a positional light (l = n when p sits on the light),
  q_i/|q_i| for a directional one ("from q toward the origin"; `make_light`
  refuses q = 0 there, +z when a Light is built around that check);
* att_i = 1 / (a + b d + c d^2), d = |q_i - p|, for a positional light, 1 for a directional one;
* spot_i = max(-l_i.s, 0)^e inside the cone (-l_i.s >= cos theta), 0 outside, s the unit axis;
  1 for a light that is not a spot;
* S_i, the specular term, 0 wherever l_i.n <= 0, else `phong`: max(r.v, 0)^shininess with
  r = 2 (l.n) n - l, or `blinn`: max(n.h, 0)^shininess with h = (l + v)/|l + v| (and S = 0
  where l + v = 0, which has no halfway vector); 0^0 is 1 (shininess 0: the highlight fills
  the lit side);
* v = (c - p)/|c - p| (v = n when p sits on the viewer).

Only the terms that `state.terms` selects are added into the colour.  The oracle evaluates
this per pixel and the VTK scene per vertex for true Gouraud shading; VTK's fragment shader
(replaced by the scene's own light loop) computes it for flat and Phong shading.
"""
from __future__ import annotations

from typing import Any, Literal, overload

import numpy as np
from numpy.typing import ArrayLike

from .light import Light
from .state import ShadingState

__all__ = ["shade", "light_terms"]

_TINY = 1e-12


def _towards(target, p, n) -> np.ndarray:
    """Unit vectors from points p toward `target`; n where a point sits on the target."""
    d = np.asarray(target, dtype=np.float64) - p
    dist = np.linalg.norm(d, axis=1, keepdims=True)
    at = dist <= _TINY
    return np.where(at, n, d / np.where(at, 1.0, dist))


def _power(x, s) -> np.ndarray:
    with np.errstate(divide="ignore", invalid="ignore", over="ignore", under="ignore"):
        return np.nan_to_num(np.power(np.maximum(x, 0.0), s), nan=0.0)


def light_terms(light: Light, p: np.ndarray, n: np.ndarray, v: np.ndarray,
                state: ShadingState) -> dict[str, Any]:
    """One light's l, r, h, its factors and its unweighted terms at points p with unit normals n
    and unit view vectors v: l, r, h (k, 3); ndotl, att, spot, S (k,)."""
    q = np.asarray(light.position, dtype=np.float64)
    if light.positional:
        l = _towards(q, p, n)
        a, b, c = light.attenuation
        d = np.linalg.norm(q - p, axis=1)
        att = 1.0 / (a + b * d + c * d * d)
    else:
        qn = float(np.linalg.norm(q))
        l = np.broadcast_to(q / qn if qn > _TINY else np.array([0.0, 0.0, 1.0]), p.shape)
        att = np.ones(len(p))
    if light.spot:
        s = np.asarray(light.spot_direction, dtype=np.float64)
        cos_axis = -(l @ (s / np.linalg.norm(s)))
        inside = cos_axis >= np.cos(np.radians(light.spot_cutoff))
        spot = np.where(inside, _power(cos_axis, light.spot_exponent), 0.0)
    else:
        spot = np.ones(len(p))
    ndotl = np.einsum("ij,ij->i", n, l)
    r = 2.0 * ndotl[:, None] * n - l
    half = l + v
    hn = np.linalg.norm(half, axis=1, keepdims=True)
    h = np.divide(half, hn, out=np.zeros_like(half), where=hn > _TINY)
    base = np.einsum("ij,ij->i", r, v) if state.specular == "phong" else np.einsum("ij,ij->i", n, h)
    S = np.where(ndotl > 0, _power(base, state.shininess), 0.0)
    if state.specular == "blinn":
        S = np.where(hn[:, 0] > _TINY, S, 0.0)
    return {"l": l, "r": r, "h": h, "ndotl": ndotl, "att": att, "spot": spot, "S": S,
            "rdotv": np.einsum("ij,ij->i", r, v), "ndoth": np.einsum("ij,ij->i", n, h)}


@overload
def shade(p: ArrayLike, n: ArrayLike, state: ShadingState, eye: ArrayLike, *,
          split: Literal[False] = False) -> np.ndarray: ...
@overload
def shade(p: ArrayLike, n: ArrayLike, state: ShadingState, eye: ArrayLike, *,
          split: Literal[True]) -> dict[str, Any]: ...
def shade(p: ArrayLike, n: ArrayLike, state: ShadingState, eye: ArrayLike, *,
          split: bool = False) -> np.ndarray | dict[str, Any]:
    """The formula at points `p` (k, 3) with unit normals `n` (k, 3), the viewer at `eye`.

    Returns the colour (k, 3), not clamped; with `split=True` a dict with v, the summed
    ambient, diffuse and specular terms (k, 3) each (every term, whatever `state.terms`
    selects), the colour, and `lights`: for each light that is on, its index, l, r, h,
    ndotl, att, spot and its own ambient, diffuse and specular terms.  l, r, h, ndotl and
    rdotv of the first light that is on are at the top level too (zero when none is on).
    """
    p = np.asarray(p, dtype=np.float64).reshape(-1, 3)
    n = np.asarray(n, dtype=np.float64).reshape(-1, 3)
    assert isinstance(p, np.ndarray) and isinstance(n, np.ndarray)
    Ka, Kd, Ks = (np.asarray(k, dtype=np.float64) for k in state.coefficients())
    v = _towards(eye, p, n)
    ambient = np.zeros(p.shape)
    diffuse = np.zeros(p.shape)
    specular = np.zeros(p.shape)
    per_light = []
    for i, light in enumerate(state.lights):
        if not light.on:
            continue
        t = light_terms(light, p, n, v, state)
        weight = t["att"] * t["spot"]
        t["index"] = i
        t["ambient"] = np.broadcast_to(Ka * np.asarray(light.la), p.shape)
        t["diffuse"] = (Kd * np.asarray(light.ld))[None, :] * (weight * np.maximum(t["ndotl"], 0.0))[:, None]
        t["specular"] = (Ks * np.asarray(light.ls))[None, :] * (weight * t["S"])[:, None]
        ambient = ambient + t["ambient"]
        diffuse = diffuse + t["diffuse"]
        specular = specular + t["specular"]
        per_light.append(t)
    use_a, use_d, use_s = state.selected_terms()
    color = np.zeros(p.shape)
    for term, used in ((ambient, use_a), (diffuse, use_d), (specular, use_s)):
        if used:
            color = color + term
    if not split:
        return color
    out: dict[str, Any] = {"v": v, "ambient": ambient, "diffuse": diffuse, "specular": specular, "color": color,
           "lights": per_light}
    first = per_light[0] if per_light else {"l": np.zeros(p.shape), "r": np.zeros(p.shape),
                                            "h": np.zeros(p.shape), "ndotl": np.zeros(len(p)),
                                            "rdotv": np.zeros(len(p))}
    out.update({k: first[k] for k in ("l", "r", "h", "ndotl", "rdotv")})
    return out
