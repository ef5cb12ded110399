"""One light's data and checks: `Light` (immutable) and `make_light`, `lights_from`.

A light has a position q (positional: a point at q; directional: shining from q toward the
origin), the colours La, Ld, Ls, an on/off switch, distance attenuation (a, b, c) with
att = 1 / (a + b d + c d^2), d = |q - p|, and optionally a spotlight cone: direction s,
cutoff angle theta (0-90 degrees) and exponent e.  Defaults and ranges: `options.LIGHT_OPTIONS`.
How they enter the formula: `phong.py`.
"""
from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Any

from .options import LIGHT_OPTIONS, MAX_LIGHTS
from .validation import ShadingStateError

__all__ = ["Light", "MAX_LIGHTS", "make_light", "lights_from"]

_D = {name: o.default for name, o in LIGHT_OPTIONS.items()}


@dataclass(frozen=True)
class Light:
    """One light; every field is declared (default, range, meaning) in `options.LIGHT_OPTIONS`."""

    position: tuple[float, float, float] = _D["position"]
    positional: bool = _D["positional"]
    la: tuple[float, float, float] = _D["la"]
    ld: tuple[float, float, float] = _D["ld"]
    ls: tuple[float, float, float] = _D["ls"]
    on: bool = _D["on"]
    attenuation: tuple[float, float, float] = _D["attenuation"]
    spot: bool = _D["spot"]
    spot_direction: tuple[float, float, float] = _D["spot_direction"]
    spot_cutoff: float = _D["spot_cutoff"]
    spot_exponent: float = _D["spot_exponent"]

    def to_dict(self) -> dict[str, Any]:
        return {k: (list(v) if isinstance(v, tuple) else v) for k, v in dataclasses.asdict(self).items()}


assert [f.name for f in dataclasses.fields(Light)] == list(LIGHT_OPTIONS), "Light and LIGHT_OPTIONS disagree"


def make_light(value: Any, where: str = "light") -> Light:
    """A checked Light from a Light or a mapping of its fields (missing ones get defaults);
    errors name `where` and the field (`lights[1].spot_cutoff: ...`)."""
    if isinstance(value, Light):
        value = dataclasses.asdict(value)
    if not isinstance(value, dict):
        raise ShadingStateError(f"{where}: expected an object of light fields, got {type(value).__name__}")
    unknown = [k for k in value if k not in LIGHT_OPTIONS]
    if unknown:
        raise ShadingStateError(f"{where}: unknown field {unknown[0]!r}; known: {', '.join(LIGHT_OPTIONS)}")
    clean = {k: LIGHT_OPTIONS[k].check(f"{where}.{k}", v) for k, v in value.items()}
    light = Light(**clean)
    if light.spot and not light.positional:
        raise ShadingStateError(f"{where}.spot: a spotlight must be positional (a point at q)")
    if not light.positional and not any(light.position):
        raise ShadingStateError(f"{where}.position: a directional light shines from q toward the origin, "
                                "so q must not be (0, 0, 0)")
    return light


def lights_from(name: str, value: Any) -> tuple[Light, ...]:
    """The `lights` field: 1 to MAX_LIGHTS lights."""
    if isinstance(value, (str, bytes, dict)) or not hasattr(value, "__len__"):
        raise ShadingStateError(f"{name}: expected a list of 1 to {MAX_LIGHTS} lights, got {value!r}")
    if not 1 <= len(value) <= MAX_LIGHTS:
        raise ShadingStateError(f"{name}: expected 1 to {MAX_LIGHTS} lights, got {len(value)}")
    return tuple(make_light(v, f"{name}[{i}]") for i, v in enumerate(value))
