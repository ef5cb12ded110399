"""The lighting panel of the page, made from the option declarations (`core/options.py`).

Each option becomes one control bound to a trame state key: a number a slider (a logarithmic
option a slider over its exponent, beside an exact field), a choice a select, a flag a switch,
a colour or vector a text field `x, y, z`.  `to_page(option, value)` gives what the control
shows for a state value and `from_page(option, shown)` what the state is given back (the state
checks it: a bad value is refused there, with its one-line message).  No trame import here:
`session.py` builds the widgets from `controls()`.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from ..core import options as core_options
from ..core.options import LIGHT_OPTIONS, LOG_NOTCHES, STATE_OPTIONS, Option

__all__ = ["Control", "controls", "light_controls", "to_page", "from_page", "LOG_NOTCHES",
           "log_position", "log_value", "STATE_PREFIX", "LIGHT_PREFIX"]

STATE_PREFIX = "s_"     # trame key of a state field: s_ka, s_interpolation, ...
LIGHT_PREFIX = "l_"     # trame key of a field of the light being edited: l_position, ...


@dataclass(frozen=True)
class Control:
    """One control: its trame key, the declaration it shows, and its widget kind
    (slider, log, select, switch, text)."""

    key: str
    option: Option
    widget: str

    @property
    def label(self) -> str:
        return self.option.label or self.option.name

    def items(self) -> list[dict[str, Any]]:
        """A select's entries: what it shows and the value it stands for."""
        return [{"title": text, "value": _choice_key(value)} for value, text in self.option.labels().items()]


def _widget(o: Option) -> str:
    if o.kind == "choice":
        return "select"
    if o.kind == "flag":
        return "switch"
    if o.kind == "number":
        return "log" if o.scale == "log" else "slider"
    return "text"


def controls() -> list[Control]:
    """The shading state's controls in declaration order (the lights have their own)."""
    return [Control(STATE_PREFIX + n, o, _widget(o)) for n, o in STATE_OPTIONS.items() if o.kind != "lights"]


def light_controls() -> list[Control]:
    """The controls of the light being edited."""
    return [Control(LIGHT_PREFIX + n, o, _widget(o)) for n, o in LIGHT_OPTIONS.items()]


def _choice_key(value: Any) -> Any:
    return value if isinstance(value, str) else str(value).lower()     # a flag's choices: "true"/"false"


def to_page(o: Option, value: Any) -> Any:
    """What the control of `o` shows for the state value `value`."""
    if o.kind in ("number", "flag", "choice"):
        return value
    if value is None:
        return ""
    return ", ".join(f"{float(x):g}" for x in value)


def from_page(o: Option, shown: Any) -> Any:
    """The value handed to the state for what the control of `o` shows (checked there)."""
    if o.kind == "number":
        try:
            return float(shown)
        except (TypeError, ValueError):
            return shown        # the state's check says what was expected
    if o.kind == "flag":
        return bool(shown)
    if o.kind == "choice":
        return shown
    text = "" if shown is None else str(shown).strip()
    if o.optional and text.lower() in ("", "none"):
        return None
    return text


def log_position(o: Option, value: float) -> int:
    """The notch of `o`'s logarithmic slider for `value`, as the window's (`core.options.log_notch`)."""
    lo, hi = o.widget_range
    return core_options.log_notch(value, lo, hi, o.log_from or 1.0)


def log_value(o: Option, notch: float) -> float:
    """The value at notch `notch` of `o`'s logarithmic slider (the inverse of `log_position`),
    rounded to the option's decimals."""
    lo, hi = o.widget_range
    return round(core_options.log_value(float(notch), lo, hi, o.log_from or 1.0), o.decimals)
