"""The lecture's Phong reflection model: the one formula, evaluated in NumPy.

Per colour channel, at a point p with unit normal n, the light at q and the viewer at c,
all in world (scene) coordinates:

    I = Ka La + Kd Ld max(l.n, 0) + Ks Ls max(r.v, 0)^shininess,   r = 2 (l.n) n - l,

with Ka, Kd, Ks the state's strengths times their tints (`ShadingState.coefficients`),
the specular term 0 where l.n <= 0 and 0^0 taken as 1 (shininess 0: the highlight fills
the lit side).  l = (q - p)/|q - p| for a positional light (l = n when p sits on the
light) or q/|q| for a directional one ("from q toward the origin"; +z when q = 0);
v = (c - p)/|c - p| (v = n when p sits on the viewer).  Only the terms that
`state.terms` selects are added into the colour.

The oracle evaluates this per pixel; the VTK scene evaluates it per vertex for true
Gouraud shading (VTK's own shader computes it per fragment for flat and Phong).
"""
from __future__ import annotations

import numpy as np

from .state import ShadingState

__all__ = ["shade", "light_vectors"]

_TINY = 1e-12


def _towards(target, p, n) -> np.ndarray:
    """Unit vectors from points p toward `target`; n where a point sits on the target."""
    d = np.asarray(target, dtype=np.float64) - p
    dist = np.linalg.norm(d, axis=1, keepdims=True)
    at = dist <= _TINY
    return np.where(at, n, d / np.where(at, 1.0, dist))


def light_vectors(p, n, state: ShadingState) -> np.ndarray:
    """l at points p (k, 3) with unit normals n (k, 3)."""
    q = np.asarray(state.light_position, dtype=np.float64)
    if state.light_positional:
        return _towards(q, p, n)
    qn = float(np.linalg.norm(q))
    return np.broadcast_to(q / qn if qn > _TINY else np.array([0.0, 0.0, 1.0]), p.shape)


def shade(p, n, state: ShadingState, eye, *, split: bool = False):
    """The formula at points `p` (k, 3) with unit normals `n` (k, 3), the viewer at `eye`.

    Returns the colour (k, 3), not clamped; with `split=True` a dict with l, v, r,
    ndotl, rdotv, the ambient, diffuse and specular terms (k, 3) each (every term,
    whatever `state.terms` selects) and the colour.
    """
    p = np.asarray(p, dtype=np.float64).reshape(-1, 3)
    n = np.asarray(n, dtype=np.float64).reshape(-1, 3)
    Ka, Kd, Ks = (np.asarray(k, dtype=np.float64) for k in state.coefficients())
    La, Ld, Ls = (np.asarray(x, dtype=np.float64) for x in (state.la, state.ld, state.ls))
    l = light_vectors(p, n, state)
    v = _towards(eye, p, n)
    ndotl = np.einsum("ij,ij->i", n, l)
    r = 2.0 * ndotl[:, None] * n - l
    rdotv = np.einsum("ij,ij->i", r, v)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore", under="ignore"):
        spec = np.where(ndotl > 0, np.power(np.maximum(rdotv, 0.0), state.shininess), 0.0)
    spec = np.nan_to_num(spec, nan=0.0)
    ambient = np.broadcast_to(Ka * La, p.shape)
    diffuse = (Kd * Ld)[None, :] * np.maximum(ndotl, 0.0)[:, None]
    specular = (Ks * Ls)[None, :] * spec[:, None]
    use_a, use_d, use_s = state.selected_terms()
    color = np.zeros(p.shape)
    for used, term in ((use_a, ambient), (use_d, diffuse), (use_s, specular)):
        if used:
            color = color + term
    if not split:
        return color
    return {"l": l, "v": v, "r": r, "ndotl": ndotl, "rdotv": rdotv, "ambient": np.array(ambient),
            "diffuse": diffuse, "specular": specular, "color": color}
