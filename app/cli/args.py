"""What the `shading-lab` commands share in reading their arguments: `UsageError` (a bad value
found after parsing) and `parse_size` (WIDTHxHEIGHT).

The parser itself (`OneLineParser`, one-line usage errors) and `glue_negative_values` come from
`meshio_course.cli.args`, the library's public command-line kit that `course-mesh` uses too.
"""
from __future__ import annotations

from ..render.headless import MAX_SIZE

__all__ = ["UsageError", "parse_size"]


class UsageError(Exception):
    """A usage error found after parsing (a bad size, scale or value)."""


def parse_size(text: str) -> tuple[int, int]:
    """(width, height) from `WIDTHxHEIGHT`, each 1 to MAX_SIZE pixels; UsageError otherwise."""
    try:
        w, h = text.lower().split("x")
        width, height = int(w), int(h)
    except ValueError:
        raise UsageError(f"--size: expected WIDTHxHEIGHT such as 800x600, got {text!r}") from None
    if not (1 <= width <= MAX_SIZE and 1 <= height <= MAX_SIZE):
        raise UsageError(f"--size: width and height must be between 1 and {MAX_SIZE}, got {text!r}")
    return width, height
