"""The lights of the shading state: `Light` (one light, immutable) and `make_light` (its checks).

A light has a position q (positional: a point at q; directional: shining from q toward the
origin), the colours La, Ld, Ls, an on/off switch, distance attenuation (a, b, c) with
att = 1 / (a + b d + c d^2), d = |q - p|, and optionally a spotlight cone: direction s,
cutoff angle theta (0-90 degrees) and exponent e.  How they enter the formula: `phong.py`.
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Any

from .validation import ShadingStateError, flag, number, vector

__all__ = ["Light", "LIGHT_FIELDS", "MAX_LIGHTS", "make_light", "lights_from"]

MAX_LIGHTS = 8


@dataclass(frozen=True)
class Light:
    position: tuple[float, float, float] = (2.0, 2.0, 4.0)
    positional: bool = True
    la: tuple[float, float, float] = (1.0, 1.0, 1.0)
    ld: tuple[float, float, float] = (1.0, 1.0, 1.0)
    ls: tuple[float, float, float] = (1.0, 1.0, 1.0)
    on: bool = True
    attenuation: tuple[float, float, float] = (1.0, 0.0, 0.0)
    spot: bool = False
    spot_direction: tuple[float, float, float] = (-2.0, -2.0, -4.0)
    spot_cutoff: float = 30.0
    spot_exponent: float = 1.0

    def to_dict(self) -> dict[str, Any]:
        return {k: (list(v) if isinstance(v, tuple) else v) for k, v in dataclasses.asdict(self).items()}


def _attenuation(name, v):
    a, b, c = vector(-1e6, 1e6)(name, v)
    if not (a > 0 and c >= 0 and (b >= 0 or (c > 0 and b * b < 4 * a * c))):
        raise ShadingStateError(f"{name}: a + b d + c d^2 must stay above 0 at every distance d >= 0 "
                                f"(a > 0, c >= 0, and b >= 0 or b^2 < 4ac), got ({a:g}, {b:g}, {c:g})")
    return a, b, c


def _direction(name, v):
    s = vector(-1e6, 1e6)(name, v)
    if not math.hypot(*s) > 0:
        raise ShadingStateError(f"{name}: expected a direction (not all zero), got {s}")
    return s


# field -> (check, one-line documentation)
LIGHT_FIELDS = {
    "position": (vector(-1e6, 1e6), "q in scene units (the fitted model spans [-1, 1])"),
    "positional": (flag, "true: a point light at q; false: directional, from q toward the origin"),
    "la": (vector(0, 10), "ambient colour La"),
    "ld": (vector(0, 10), "diffuse colour Ld"),
    "ls": (vector(0, 10), "specular colour Ls"),
    "on": (flag, "whether the light shines"),
    "attenuation": (_attenuation, "(a, b, c): att = 1 / (a + b d + c d^2) for a positional light"),
    "spot": (flag, "a spotlight (positional lights only)"),
    "spot_direction": (_direction, "the cone's axis s"),
    "spot_cutoff": (number(0, 90), "the cone's half-angle theta in degrees"),
    "spot_exponent": (number(0, 1e5), "the falloff exponent e: spot = max(-l.s, 0)^e"),
}


def make_light(value, where: str = "light") -> Light:
    """A checked Light from a Light or a mapping of its fields (missing ones get defaults);
    errors name `where` and the field (`lights[1].spot_cutoff: ...`)."""
    if isinstance(value, Light):
        value = dataclasses.asdict(value)
    if not isinstance(value, dict):
        raise ShadingStateError(f"{where}: expected an object of light fields, got {type(value).__name__}")
    unknown = [k for k in value if k not in LIGHT_FIELDS]
    if unknown:
        raise ShadingStateError(f"{where}: unknown field {unknown[0]!r}; known: {', '.join(LIGHT_FIELDS)}")
    clean = {k: LIGHT_FIELDS[k][0](f"{where}.{k}", v) for k, v in value.items()}
    light = Light(**clean)
    if light.spot and not light.positional:
        raise ShadingStateError(f"{where}.spot: a spotlight must be positional (a point at q)")
    return light


def lights_from(name: str, value) -> tuple[Light, ...]:
    """The `lights` field: 1 to MAX_LIGHTS lights."""
    if isinstance(value, (str, bytes, dict)) or not hasattr(value, "__len__"):
        raise ShadingStateError(f"{name}: expected a list of 1 to {MAX_LIGHTS} lights, got {value!r}")
    if not 1 <= len(value) <= MAX_LIGHTS:
        raise ShadingStateError(f"{name}: expected 1 to {MAX_LIGHTS} lights, got {len(value)}")
    return tuple(make_light(v, f"{name}[{i}]") for i, v in enumerate(value))
