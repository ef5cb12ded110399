"""Every shading option, declared once as data: its default, accepted range, step, scale, label,
tooltip and unit.

`STATE_OPTIONS` are the fields of the shading state, `LIGHT_OPTIONS` the fields of one light.
Everything else reads them: the checks (`Option.check`, messages from `validation.py`), the
state and the light (their defaults), `shading-lab render`'s options and help, the panels'
widgets (range, step, decimals, log scale, tooltip) and the table in docs/shading.md
(`markdown_table`, kept in step by a test).  No Qt, no VTK, no NumPy here.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property
from typing import Any, Callable, Literal

from . import validation

__all__ = ["Option", "STATE_OPTIONS", "LIGHT_OPTIONS", "MAX_LIGHTS", "INTERPOLATIONS", "NORMALS_SOURCES",
           "CAMERAS", "REPRESENTATIONS", "TERMS", "SPECULAR_MODELS", "markdown_table", "LOG_NOTCHES",
           "log_notch", "log_value"]

MAX_LIGHTS = 8

INTERPOLATIONS = ("flat", "gouraud", "phong")
NORMALS_SOURCES = ("file", "constant", "area", "angle", "max")
CAMERAS = ("course", "orbit")
REPRESENTATIONS = ("surface", "wireframe")
TERMS = ("all", "ambient", "diffuse", "specular")
SPECULAR_MODELS = ("phong", "blinn")

Kind = Literal["number", "vector", "color", "choice", "flag", "attenuation", "direction", "lights"]


@dataclass(frozen=True)
class Option:
    """One option: what it accepts and how a control shows it.

    `lo`, `hi`: the accepted range (per component for a vector); `panel_range`: the narrower range
    the panel's control offers where a control cannot usefully span the accepted one; `step`,
    `decimals`: the control's step and precision; `scale`: "log" for a slider that is logarithmic
    over [`log_from`, hi] with its first notch for lo; `tooltip`: the panel's text, where
    "{range}" stands for the accepted range."""

    name: str
    default: Any
    kind: Kind
    help: str
    label: str = ""
    tooltip: str = ""
    lo: float | None = None
    hi: float | None = None
    step: float | None = None
    decimals: int = 2
    scale: Literal["linear", "log"] = "linear"
    log_from: float | None = None
    unit: str = ""
    choices: tuple[Any, ...] = ()
    choice_labels: tuple[str, ...] = ()
    optional: bool = False
    panel_range: tuple[float, float] | None = None
    spec_key: str = ""          # the key of `--light SPEC` items (`att=`, `cutoff=`)

    @property
    def bounds(self) -> tuple[float, float]:
        """(lo, hi), the accepted range of a number or of each component of a vector."""
        if self.lo is None or self.hi is None:
            raise TypeError(f"{self.name}: a {self.kind} option has no range")
        return self.lo, self.hi

    @property
    def widget_range(self) -> tuple[float, float]:
        """The range the panel's control offers."""
        return self.panel_range if self.panel_range is not None else self.bounds

    def range_text(self) -> str:
        """The accepted values in words: `0-1`, `0-90 deg`, `one of phong, blinn`."""
        if self.kind == "choice":
            return "one of " + ", ".join(map(str, self.choices))
        if self.kind == "flag":
            return "true or false"
        if self.lo is None or self.hi is None:
            return ""
        text = _span(*self.bounds)
        if self.kind == "color":
            text += " per channel"
        elif self.kind in ("vector", "attenuation", "direction"):
            text += " per component"
        if self.kind == "attenuation":
            text += "; " + validation.ATTENUATION_RULE
        elif self.kind == "direction":
            text += ", " + validation.DIRECTION_RULE
        return text + (f" {self.unit}" if self.unit else "")

    def tip(self) -> str:
        """The panel's tooltip, with the accepted range filled in."""
        return (self.tooltip or f"{self.label or self.name}: {self.help}").replace("{range}", self.range_text())

    def labels(self) -> dict[Any, str]:
        """What a combo box shows for each choice."""
        return {c: (self.choice_labels[i] if i < len(self.choice_labels) else str(c))
                for i, c in enumerate(self.choices)}

    @cached_property
    def checker(self) -> Callable[[str, Any], Any]:
        """The check `check(name, value)` of this option (see validation.py)."""
        if self.kind == "choice":
            return validation.choice(self.choices)
        if self.kind == "flag":
            return validation.flag
        if self.kind == "lights":
            raise TypeError(f"{self.name}: the lights are checked by core/light.py (lights_from)")
        lo, hi = self.bounds
        if self.kind == "number":
            return validation.number(lo, hi)
        if self.kind == "attenuation":
            return validation.attenuation(lo, hi)
        if self.kind == "direction":
            return validation.direction(lo, hi)
        return validation.vector(lo, hi, optional=self.optional)        # vector, color

    def check(self, name: str, value: Any) -> Any:
        """The clean value, or ShadingStateError naming `name`."""
        return self.checker(name, value)


LOG_NOTCHES = 1000      # the notches of a logarithmic slider past its first (notch 0 is lo)


def log_notch(value: float, lo: float, hi: float, start: float, notches: int = LOG_NOTCHES) -> int:
    """The notch of a slider that is logarithmic over [start, hi], with notch 0 for lo (below
    start), for `value`: 0 at lo or below start, then 1 to `notches` log-spaced up to hi.  The
    window's and the web page's sliders both map through it."""
    if value <= lo or value < start:
        return 0
    t = math.log(min(value, hi) / start) / math.log(hi / start)
    return max(1, min(notches, 1 + round(t * (notches - 1))))


def log_value(notch: float, lo: float, hi: float, start: float, notches: int = LOG_NOTCHES) -> float:
    """The value at `notch` of that slider: the inverse of `log_notch`."""
    if notch < 1:
        return float(lo)
    t = (min(notch, notches) - 1) / (notches - 1)
    return start * (hi / start) ** t


def _span(lo: float, hi: float) -> str:
    return f"{lo:g}-{hi:g}" if lo >= 0 else f"{lo:g} to {hi:g}"


def _options(*options: Option) -> dict[str, Option]:
    return {o.name: o for o in options}


def _strength(name: str, default: float, help: str, what: str) -> Option:
    return Option(name, default, "number", help, lo=0.0, hi=1.0, step=0.01, decimals=3,
                  tooltip=f"{name}: {what} reflection coefficient, {{range}}")


def _color(name: str, default: Any, help: str, hi: float = 1.0, **more: Any) -> Option:
    return Option(name, default, "color", help, lo=0.0, hi=hi, **more)


def _scene_vector(name: str, default: Any, kind: Kind, help: str, **more: Any) -> Option:
    """A point, direction or triple in scene units: any size accepted, the panel offers +-100."""
    return Option(name, default, kind, help, lo=-1e6, hi=1e6, panel_range=(-100.0, 100.0), **more)


STATE_OPTIONS: dict[str, Option] = _options(
    _strength("ka", 0.1, "ambient reflection strength", "ambient"),
    _strength("kd", 0.7, "diffuse reflection strength", "diffuse"),
    _strength("ks", 0.5, "specular reflection strength", "specular"),
    Option("shininess", 32.0, "number", "specular exponent", lo=0.0, hi=1e5, step=1.0, decimals=1,
           scale="log", log_from=1.0,
           tooltip="the specular exponent, {range} (logarithmic slider; its left end is 0, where 0^0 = 1 "
                   "makes the highlight fill the lit side)"),
    Option("specular", "phong", "choice", "phong: max(r.v, 0)^shininess; blinn: max(n.h, 0)^shininess",
           choices=SPECULAR_MODELS,
           choice_labels=("Phong: (r.v)^shininess", "Blinn-Phong: (n.h)^shininess"),
           tooltip="the specular term: Phong's reflection vector r or Blinn's halfway vector h"),
    _color("color", (0.85, 0.55, 0.25), "material colour (RGB)", label="material colour",
           tooltip="the material's colour: the tint of the ambient and diffuse terms"),
    _color("ka_color", None, "ambient tint; None: the material colour", optional=True),
    _color("kd_color", None, "diffuse tint; None: the material colour", optional=True),
    _color("ks_color", None, "specular tint; None: white", optional=True),
    Option("lights", None, "lights", f"1 to {MAX_LIGHTS} lights (see core/light.py)"),
    Option("camera_position", (0.0, 0.0, 5.0), "vector",
           "viewer c in scene units: v = (c - p)/|c - p| in both cameras, and where the orbit camera stands",
           lo=-1e6, hi=1e6),
    Option("interpolation", "phong", "choice", "flat, gouraud (per vertex) or phong (per fragment)",
           choices=INTERPOLATIONS, choice_labels=("Flat", "Gouraud (per vertex)", "Phong (per pixel)"),
           tooltip="flat: one normal per face; Gouraud: the formula at the vertices, colours "
                   "interpolated; Phong: normals interpolated, the formula per pixel"),
    Option("normals_source", "file", "choice", "normals from the file or a weighting", label="normals",
           choices=NORMALS_SOURCES,
           choice_labels=("from file", "constant weights", "area weights", "angle weights", "Max's weights"),
           tooltip="the vertex normals shaded: the file's, or computed with a weighting"),
    Option("crease_angle", 0.0, "number", "split vertices along edges sharper than this (0: off)",
           label="crease angle", lo=0.0, hi=180.0, step=1.0, decimals=1, unit="deg",
           tooltip="split vertices along edges sharper than this angle, {range} (off: 0)"),
    Option("camera", "course", "choice", "course: identity view/projection (HW#21); orbit: perspective",
           choices=CAMERAS, choice_labels=("course (identity view, HW#21)", "orbit (perspective)"),
           tooltip="course: identity view and projection, the lecture's picture (HW#21); "
                   "orbit: a perspective camera you turn with the mouse"),
    Option("representation", "surface", "choice", "surface or wireframe", choices=REPRESENTATIONS,
           tooltip="the surface, or its edges only"),
    Option("terms", "all", "choice", "which Phong terms are shown", choices=TERMS,
           choice_labels=("all (ambient + diffuse + specular)", "ambient only", "diffuse only",
                          "specular only"),
           tooltip="show one term of the formula alone, or all three"),
    _color("background", (0.1, 0.1, 0.12), "background colour (RGB)", label="background",
           tooltip="the background colour behind the model"),
)

LIGHT_OPTIONS: dict[str, Option] = _options(
    _scene_vector("position", (2.0, 2.0, 4.0), "vector", "q in scene units (the fitted model spans [-1, 1])",
                  label="q (model box units)", step=0.1,
                  tooltip="q in scene units: the fitted model spans [-1, 1]; a directional light shines "
                          "from q toward the origin"),
    Option("positional", True, "flag", "true: a point light at q; false: directional, from q toward the origin",
           choices=(True, False), choice_labels=("positional (point at q)", "directional (from q)"),
           tooltip="positional: a point at q; directional: parallel light from q toward the origin"),
    _color("la", (1.0, 1.0, 1.0), "ambient colour La", label="La (ambient)", spec_key="la",
           tooltip="La: the light's ambient colour ({range}); the ambient term adds Ka La over the lights "
                   "that are on", hi=10.0),
    _color("ld", (1.0, 1.0, 1.0), "diffuse colour Ld", label="Ld (diffuse)", spec_key="ld",
           tooltip="Ld: the light's diffuse colour ({range})", hi=10.0),
    _color("ls", (1.0, 1.0, 1.0), "specular colour Ls", label="Ls (specular)", spec_key="ls",
           tooltip="Ls: the light's specular colour ({range})", hi=10.0),
    Option("on", True, "flag", "whether the light shines", label="on",
           tooltip="whether this light shines (an off light adds nothing, not even La)"),
    _scene_vector("attenuation", (1.0, 0.0, 0.0), "attenuation",
                  "(a, b, c): att = 1 / (a + b d + c d^2) for a positional light", step=0.05, decimals=3,
                  label="attenuation", spec_key="att",
                  tooltip="att = 1 / (a + b d + c d^2), d the distance to q in scene units; {range}"),
    Option("spot", False, "flag", "a spotlight (positional lights only)", label="spotlight",
           tooltip="a cone of light around the axis s (positional lights only)"),
    _scene_vector("spot_direction", (-2.0, -2.0, -4.0), "direction", "the cone's axis s", label="axis s",
                  step=0.1, spec_key="spot", tooltip="the cone's axis s, any length"),
    Option("spot_cutoff", 30.0, "number", "the cone's half-angle theta in degrees", label="cutoff",
           lo=0.0, hi=90.0, step=1.0, decimals=1, unit="deg", spec_key="cutoff",
           tooltip="the cone's half-angle theta, {range}: outside the cone a point gets only the ambient "
                   "term"),
    Option("spot_exponent", 1.0, "number", "the falloff exponent e: spot = max(-l.s, 0)^e", label="spot exponent",
           lo=0.0, hi=1e5, panel_range=(0.0, 1000.0), step=1.0, decimals=2, spec_key="exponent",
           tooltip="the falloff inside the cone: spot = max(-l.s, 0)^e"),
)


def markdown_table() -> str:
    """The options as Markdown tables (docs/shading.md holds this text; a test compares them)."""
    def rows(options: dict[str, Option], prefix: str) -> list[str]:
        out = ["| option | default | accepted | step | meaning |", "|---|---|---|---|---|"]
        for o in options.values():
            if o.kind == "lights":
                continue
            default = "true" if o.default is True else "false" if o.default is False else \
                "none" if o.default is None else \
                ",".join(f"{x:g}" for x in o.default) if isinstance(o.default, tuple) else \
                f"{o.default:g}" if isinstance(o.default, float) else str(o.default)
            accepted = o.range_text() + (" (log slider)" if o.scale == "log" else "")
            if o.panel_range is not None:
                accepted += f" (panel {_span(*o.panel_range)})"
            step = "" if o.step is None else f"{o.step:g}"
            meaning = o.help.replace("|", "\\|")
            out.append(f"| `{prefix}{o.name}` | {default} | {accepted} | {step} | {meaning} |")
        return out
    return "\n".join(["Shading state:", "", *rows(STATE_OPTIONS, ""), "",
                      "Each light (`lights[i].`):", "", *rows(LIGHT_OPTIONS, "")]) + "\n"
