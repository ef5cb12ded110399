"""The checks every shading-state value goes through, and the one error they raise.

Each `check(name, value)` returns the clean value or raises `ShadingStateError` with a
one-line message that names the field (`ka`, `lights[2].spot_cutoff`) and what was expected.
"""
from __future__ import annotations

import math
from typing import Iterable

__all__ = ["ShadingStateError", "number", "vector", "choice", "flag"]


class ShadingStateError(ValueError):
    """A state field got a malformed or out-of-range value."""


def number(lo: float, hi: float):
    def check(name, v):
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


def vector(lo: float, hi: float, optional: bool = False):
    def check(name, v):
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


def choice(options: Iterable[str]):
    options = tuple(options)

    def check(name, v):
        if v not in options:
            raise ShadingStateError(f"{name}: expected one of {', '.join(options)}, got {v!r}")
        return v
    return check


def flag(name, v):
    if not isinstance(v, bool):
        raise ShadingStateError(f"{name}: expected true or false, got {v!r}")
    return v
