"""The checks every shading-state value goes through, and the one error they raise.

Each `check(name, value)` returns the clean value or raises `ShadingStateError` with a
one-line message that names the field (`ka`, `lights[2].spot_cutoff`) and what was expected.
Which check each option gets, with which bounds, is declared in `options.py`.
"""
from __future__ import annotations

import math
from typing import Any, Callable, Iterable

__all__ = ["ShadingStateError", "Check", "number", "vector", "choice", "flag", "attenuation", "direction",
           "ATTENUATION_RULE", "DIRECTION_RULE"]

# what `attenuation` and `direction` ask beyond each component's range, in words
ATTENUATION_RULE = "a > 0, c >= 0, and b >= 0 or b^2 < 4 a c"
DIRECTION_RULE = "not all zero"

Check = Callable[[str, Any], Any]


class ShadingStateError(ValueError):
    """A state field got a malformed or out-of-range value."""


def number(lo: float, hi: float) -> Check:
    """A finite number in [lo, hi] (not a bool), as a float."""
    def check(name: str, v: Any) -> float:
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise ShadingStateError(f"{name}: expected a number in [{lo:g}, {hi:g}], got {v!r}")
        try:
            v = float(v)
        except OverflowError:
            raise ShadingStateError(f"{name}: expected a number in [{lo:g}, {hi:g}], got a number "
                                    "too large to hold") from None
        if not math.isfinite(v) or not lo <= v <= hi:
            raise ShadingStateError(f"{name}: expected a number in [{lo:g}, {hi:g}], got {v!r}")
        return v
    return check


def vector(lo: float, hi: float, optional: bool = False) -> Check:
    """Three numbers in [lo, hi] (a sequence or the text "x,y,z"), as a tuple; None if `optional`."""
    def check(name: str, v: Any) -> tuple[float, ...] | None:
        if v is None and optional:
            return None
        if isinstance(v, str):
            try:
                v = [float(t) for t in v.split(",")]
            except ValueError:
                raise ShadingStateError(f"{name}: expected three numbers x,y,z, got {v!r}") from None
        try:
            t = tuple(v)
        except TypeError:
            raise ShadingStateError(f"{name}: expected three numbers, got {v!r}") from None
        if len(t) != 3:
            raise ShadingStateError(f"{name}: expected three numbers, got {len(t)}: {v!r}")
        return tuple(number(lo, hi)(f"{name}[{i}]", x) for i, x in enumerate(t))
    return check


def choice(options: Iterable[Any]) -> Check:
    """One of `options`."""
    options = tuple(options)

    def check(name: str, v: Any) -> Any:
        if v not in options:
            raise ShadingStateError(f"{name}: expected one of {', '.join(map(str, options))}, got {v!r}")
        return v
    return check


def flag(name: str, v: Any) -> bool:
    """True or False (nothing else)."""
    if not isinstance(v, bool):
        raise ShadingStateError(f"{name}: expected true or false, got {v!r}")
    return v


def attenuation(lo: float, hi: float) -> Check:
    """(a, b, c) in [lo, hi] with a + b d + c d^2 above 0 at every distance d >= 0."""
    def check(name: str, v: Any) -> tuple[float, ...]:
        a, b, c = vector(lo, hi)(name, v)
        if not (a > 0 and c >= 0 and (b >= 0 or (c > 0 and b * b < 4 * a * c))):
            raise ShadingStateError(f"{name}: a + b d + c d^2 must stay above 0 at every distance d >= 0 "
                                    f"({ATTENUATION_RULE}), got ({a:g}, {b:g}, {c:g})")
        return a, b, c
    return check


def direction(lo: float, hi: float) -> Check:
    """Three numbers in [lo, hi], not all zero."""
    def check(name: str, v: Any) -> tuple[float, ...]:
        s = vector(lo, hi)(name, v)
        if not math.hypot(*s) > 0:
            raise ShadingStateError(f"{name}: expected a direction ({DIRECTION_RULE}), got {s}")
        return s
    return check
