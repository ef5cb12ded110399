"""The four weightings of the compiled kernels: `_w_constant`, `_w_area`, `_w_angle` and `_w_max`
give the three corner weights of one face from its shape (`_geometry._shape`), and the face adds
w_c * (e1 x e2) at corner c; `_weights_mode` picks one by its number in `WEIGHTINGS`.

The angle weighting's atan2 is written out (`_atan01`, Cephes' rational approximation): see
docs/normals.md, "The hand-written atan", for the measurement that keeps it."""
from __future__ import annotations

import math

from ..jit import njit
from .reports import WEIGHTINGS


# The corner weights of one face, given |e1 x e2| (cn), the squared edge lengths and
# the two corner dot products; the face's contribution at corner c is w_c * (e1 x e2).
@njit(cache=True, inline="always")
def _w_constant(cn, l01, l02, l12, d0, d1):
    w = 1.0 / cn
    return w, w, w


@njit(cache=True, inline="always")
def _w_area(cn, l01, l02, l12, d0, d1):
    return 1.0, 1.0, 1.0


# atan on [0, 1]: Cephes' rational approximation (range reduced at 0.66 through
# pi/4), within 2 ulp of math.atan; faster than libm's atan2 (docs/normals.md).
_AP = (-8.750608600031904122785e-1, -1.615753718733365076637e1, -7.500855792314704667340e1,
       -1.228866684490136173410e2, -6.485021904942025371773e1)
_AQ = (2.485846490142306297962e1, 1.650270098316988542046e2, 4.328810604912902668951e2,
       4.853903996359136964868e2, 1.945506571482613964425e2)
_MOREBITS = 6.123233995736765886130e-17


@njit(cache=True, inline="always")
def _atan01(x):
    big = x > 0.66
    xr = (x - 1.0) / (x + 1.0) if big else x
    z = xr * xr
    num = (((_AP[0] * z + _AP[1]) * z + _AP[2]) * z + _AP[3]) * z + _AP[4]
    den = ((((z + _AQ[0]) * z + _AQ[1]) * z + _AQ[2]) * z + _AQ[3]) * z + _AQ[4]
    r = xr * (z * num / den) + xr
    return (math.pi / 4 + 0.5 * _MOREBITS + r) if big else r


@njit(cache=True, inline="always")
def _atan2p(y, x):
    """atan2(y, x) for y >= 0, in [0, pi]."""
    ax = abs(x)
    if y <= ax:
        a = _atan01(y / ax) if ax > 0 else 0.0
    else:
        a = math.pi / 2 - _atan01(ax / y)
    return math.pi - a if x < 0 else a


@njit(cache=True, inline="always")
def _w_angle(cn, l01, l02, l12, d0, d1):
    a0 = _atan2p(cn, d0)                     # atan2 form, never acos: exact for needles
    a1 = _atan2p(cn, d1)
    a2 = max(math.pi - a0 - a1, 0.0)
    w = 1.0 / cn
    return a0 * w, a1 * w, a2 * w


@njit(cache=True, inline="always")
def _w_max(cn, l01, l02, l12, d0, d1):
    # sin(angle) / (|e1| |e2|) * unit normal = (e1 x e2) / (|e1|^2 |e2|^2)
    return 1.0 / (l01 * l02), 1.0 / (l01 * l12), 1.0 / (l12 * l02)


_MODE = {w: i for i, w in enumerate(WEIGHTINGS)}


@njit(cache=True, inline="always")
def _weights_mode(mode, cn, l01, l02, l12, d0, d1):
    if mode == 0:
        return _w_constant(cn, l01, l02, l12, d0, d1)
    if mode == 1:
        return _w_area(cn, l01, l02, l12, d0, d1)
    if mode == 2:
        return _w_angle(cn, l01, l02, l12, d0, d1)
    return _w_max(cn, l01, l02, l12, d0, d1)
