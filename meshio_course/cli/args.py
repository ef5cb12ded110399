"""Command-line helpers shared by `course-mesh` and `shading-lab`: one-line usage errors, negative
numbers after an option, comma-separated numbers (with multiples of pi); the quiet end when the
reader of the output leaves (`quiet_broken_pipe`) lives with the other ends in `interrupt.py`."""
from __future__ import annotations

import argparse
import math
import re
from typing import Any, NoReturn

from .interrupt import quiet_broken_pipe

__all__ = ["OneLineParser", "glue_negative_values", "parse_numbers", "quiet_broken_pipe"]


class OneLineParser(argparse.ArgumentParser):
    """argparse that reports a usage error in one line (`NAME: error: ...`, NAME the program
    or `error_name`), exit 2."""

    def __init__(self, *args: Any, error_name: str | None = None, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.error_name = error_name or self.prog

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"{self.error_name}: error: {message} (see --help)\n")


_NEGATIVE = re.compile(r"^-(\.?\d|pi)", re.IGNORECASE)      # a negative number or multiple of pi
# a multiple of pi: [sign][number][*]pi[/number], such as pi, -pi/2, 2*pi, 0.5pi, 3pi/4
_PI = re.compile(r"^([+-]?)((?:\d+\.?\d*|\.\d+)\*?)?pi(?:/([+-]?(?:\d+\.?\d*|\.\d+)))?$")


def glue_negative_values(argv: list[str]) -> list[str]:
    """`--at -1,0,0` -> `--at=-1,0,0`: argparse takes a value that starts with '-' for an option."""
    out: list[str] = []
    for a in argv:
        if out and out[-1].startswith("--") and "=" not in out[-1] and _NEGATIVE.match(a):
            out[-1] = f"{out[-1]}={a}"
        else:
            out.append(a)
    return out


def _number(t: str) -> float:
    """A number, or a multiple of pi such as pi/2, -pi/2, 2*pi."""
    s = t.lower()
    if "pi" not in s:
        return float(t)
    m = _PI.match(s)
    if m is None:
        raise ValueError(t)
    sign, num, den = m.groups()
    value = float(num.rstrip("*")) if num else 1.0
    if den is not None and float(den) == 0.0:
        raise ValueError(t)
    return (-1.0 if sign == "-" else 1.0) * value * math.pi / (float(den) if den else 1.0)


def parse_numbers(text: str, n: int, what: str) -> tuple[float, ...]:
    """`n` finite comma-separated numbers from `text`; ValueError naming `what` otherwise."""
    parts = [t for t in text.replace(" ", "").split(",")]
    if len(parts) != n or any(not t for t in parts):
        raise ValueError(f"{what} expects {n} comma-separated numbers, got {text!r}")
    try:
        vals = tuple(_number(t) for t in parts)
    except ValueError:
        raise ValueError(f"{what} expects {n} comma-separated numbers, got {text!r}") from None
    if not all(math.isfinite(v) for v in vals):
        raise ValueError(f"{what} expects finite numbers, got {text!r}")
    return vals
