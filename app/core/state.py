"""The shading state: one plain, evented object that Qt widgets edit and the scene listens to.

No Qt, no VTK, no NumPy here.  Every field is declared (default, range, meaning) in
`options.py` and validated on assignment; a change notifies subscribers with the set of
field names that changed.  `update(**fields)` changes several at once with a single
notification.  The state round-trips through JSON.

The names follow the lecture's formula (written out in `phong.py`): the material's
coefficients are the scalar strengths `ka`, `kd`, `ks` times the RGB tints `ka_color`,
`kd_color`, `ks_color` (`None` means: the material `color` for ambient and diffuse,
white for specular); the light's colours are `la`, `ld`, `ls`.
"""
from __future__ import annotations

import dataclasses
import json
import os
from typing import Any, Callable

from meshio_course.files import atomic_path

from .light import Light, lights_from, make_light
from .options import (
    CAMERAS,
    INTERPOLATIONS,
    LIGHT_OPTIONS,
    MAX_LIGHTS,
    NORMALS_SOURCES,
    REPRESENTATIONS,
    SPECULAR_MODELS,
    STATE_OPTIONS,
    TERMS,
)
from .validation import ShadingStateError

__all__ = ["ShadingState", "ShadingStateError", "FIELDS", "LIGHT0_ALIASES", "PRESETS", "INTERPOLATIONS",
           "NORMALS_SOURCES", "CAMERAS", "REPRESENTATIONS", "TERMS", "TERM_SELECTION", "SPECULAR_MODELS",
           "Light", "MAX_LIGHTS"]

# which of (ambient, diffuse, specular) each `terms` value shows
TERM_SELECTION = {"all": (True, True, True), "ambient": (True, False, False),
                  "diffuse": (False, True, False), "specular": (False, False, True)}

# name -> (default, check, one-line documentation), read from the declarations in options.py
FIELDS: dict[str, tuple[Any, Callable[[str, Any], Any], str]] = {
    name: ((Light(),), lights_from, o.help) if o.kind == "lights" else (o.default, o.checker, o.help)
    for name, o in STATE_OPTIONS.items()}

# the fields of light 0 under their names from before there were several lights: a state file
# written with them loads unchanged, and `state.la`, `state.update(light_position=...)` work
LIGHT0_ALIASES = {"la": "la", "ld": "ld", "ls": "ls", "light_position": "position",
                  "light_positional": "positional"}

PRESETS: dict[str, dict[str, Any]] = {
    "lecture": {},  # the defaults are the lecture's picture
    "matte clay": {"ka": 0.15, "kd": 0.85, "ks": 0.0, "color": (0.75, 0.45, 0.35)},
    "plastic": {"ka": 0.1, "kd": 0.6, "ks": 0.8, "shininess": 64.0, "color": (0.2, 0.4, 0.9)},
    "metal": {"ka": 0.05, "kd": 0.35, "ks": 0.9, "shininess": 200.0, "color": (0.75, 0.75, 0.78),
              "ks_color": (0.9, 0.85, 0.7)},
    "coloured lights": {"la": (0.2, 0.2, 0.6), "ld": (1.0, 0.7, 0.4), "ls": (0.6, 0.8, 1.0)},
}


class ShadingState:
    """All that decides how the surface is shaded, with change notifications."""

    __slots__ = ("_values", "_subscribers")

    def __init__(self, **fields: Any):
        object.__setattr__(self, "_values", {k: d for k, (d, _, _) in FIELDS.items()})
        object.__setattr__(self, "_subscribers", [])
        if fields:
            self.update(**fields)

    # -- fields ---------------------------------------------------------------
    def __getattr__(self, name):
        if name in LIGHT0_ALIASES:
            return getattr(self._values["lights"][0], LIGHT0_ALIASES[name])
        try:
            return self._values[name]
        except KeyError:
            raise AttributeError(f"ShadingState has no field {name!r}") from None

    def __setattr__(self, name, value):
        self.update(**{name: value})

    def update(self, **fields: Any) -> set[str]:
        """Validate all of `fields` first, then apply them; notify once. Returns what changed:
        field names, with `lights` and the changed light-0 aliases when a light changed."""
        clean = {}
        for name, value in fields.items():
            if name not in FIELDS and name not in LIGHT0_ALIASES:
                raise ShadingStateError(f"unknown field {name!r}; known: {', '.join([*FIELDS, *LIGHT0_ALIASES])}")
            if name in FIELDS:
                clean[name] = FIELDS[name][1](name, value)
        aliases = {LIGHT0_ALIASES[k]: LIGHT_OPTIONS[LIGHT0_ALIASES[k]].check(k, v)
                   for k, v in fields.items() if k in LIGHT0_ALIASES}
        if aliases:
            lights = clean.get("lights", self._values["lights"])
            first = make_light({**dataclasses.asdict(lights[0]), **aliases}, "lights[0]")
            clean["lights"] = (first,) + tuple(lights[1:])
        changed = {k for k, v in clean.items() if self._values[k] != v}
        before = self._values["lights"][0]
        self._values.update(clean)
        if "lights" in changed:
            after = self._values["lights"][0]
            changed |= {k for k, f in LIGHT0_ALIASES.items() if getattr(before, f) != getattr(after, f)}
        if changed:
            self._notify(changed)
        return changed

    def set_light(self, index: int, **fields: Any) -> set[str]:
        """Change fields of light `index` (see core/light.py); one notification."""
        lights = list(self._values["lights"])
        if not 0 <= index < len(lights):
            raise ShadingStateError(f"lights[{index}]: there are {len(lights)} light(s)")
        lights[index] = make_light({**dataclasses.asdict(lights[index]), **fields}, f"lights[{index}]")
        return self.update(lights=lights)

    def reset(self) -> None:
        self.update(**{k: d for k, (d, _, _) in FIELDS.items()})

    def apply_preset(self, name: str) -> None:
        if name not in PRESETS:
            raise ShadingStateError(f"unknown preset {name!r}; known: {', '.join(PRESETS)}")
        values = {k: d for k, (d, _, _) in FIELDS.items()}
        # a preset is about the material and light only: keep the view settings
        for k in ("camera", "normals_source", "crease_angle", "interpolation",
                  "representation", "terms", "camera_position"):
            values[k] = self._values[k]
        values.update(PRESETS[name])
        self.update(**values)

    # -- derived, per channel ---------------------------------------------------
    def coefficients(self) -> tuple[tuple[float, float, float], ...]:
        """(Ka, Kd, Ks) as RGB triples: the strengths times their tints."""
        ka = self.ka_color or self.color
        kd = self.kd_color or self.color
        ks = self.ks_color or (1.0, 1.0, 1.0)
        return (tuple(self.ka * c for c in ka), tuple(self.kd * c for c in kd),
                tuple(self.ks * c for c in ks))

    def selected_terms(self) -> tuple[bool, bool, bool]:
        """Whether the ambient, diffuse and specular terms are shown (term isolation)."""
        return TERM_SELECTION[self.terms]

    # -- notifications ----------------------------------------------------------
    def subscribe(self, callback: Callable[[set[str]], None]) -> Callable[[], None]:
        """Call `callback(changed_names)` after each change; returns an unsubscribe function."""
        self._subscribers.append(callback)

        def unsubscribe():
            if callback in self._subscribers:
                self._subscribers.remove(callback)
        return unsubscribe

    def _notify(self, changed: set[str]) -> None:
        for cb in list(self._subscribers):
            cb(set(changed))

    # -- serialisation ----------------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        out = {k: (list(v) if isinstance(v, tuple) else v) for k, v in self._values.items()}
        out["lights"] = [light.to_dict() for light in self._values["lights"]]
        return out

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> "ShadingState":
        """A state from a JSON object: today's `lights` list, or a file from before there were
        several lights (`la`, `ld`, `ls`, `light_position`, `light_positional` for light 0)."""
        if not isinstance(data, dict):
            raise ShadingStateError(f"expected a JSON object of state fields, got {type(data).__name__}")
        return cls(**data)

    def copy(self) -> "ShadingState":
        return ShadingState(**self._values)

    def to_json(self) -> str:
        return json.dumps(self.to_dict(), indent=2, sort_keys=True)

    def save(self, path: str | os.PathLike) -> None:
        """Write the state as JSON atomically (temporary file, then rename)."""
        with atomic_path(path, ".json") as tmp:
            with open(tmp, "w", encoding="utf-8") as f:
                f.write(self.to_json() + "\n")

    @classmethod
    def load(cls, path: str | os.PathLike) -> "ShadingState":
        """Read a state JSON file; errors name the file."""
        path = os.fspath(path)
        try:
            with open(path, encoding="utf-8") as f:
                data = json.load(f)
        except OSError as e:
            raise ShadingStateError(f"{path}: cannot read: {e.strerror}") from None
        except json.JSONDecodeError as e:
            raise ShadingStateError(f"{path}:{e.lineno}:{e.colno}: not valid JSON: {e.msg}") from None
        except UnicodeDecodeError:
            raise ShadingStateError(f"{path}: not a JSON text file (binary data)") from None
        except RecursionError:
            raise ShadingStateError(f"{path}: nested too deeply: expected a JSON object of state "
                                    "fields") from None
        except ValueError:           # an integer of more digits than Python converts (4300)
            raise ShadingStateError(f"{path}: a number with too many digits: expected a JSON object "
                                    "of state fields") from None
        try:
            return cls.from_dict(data)
        except ShadingStateError as e:
            raise ShadingStateError(f"{path}: {e}") from None

    def __eq__(self, other):
        return isinstance(other, ShadingState) and self._values == other._values

    def __repr__(self):
        return "ShadingState(" + ", ".join(f"{k}={v!r}" for k, v in self._values.items()) + ")"
