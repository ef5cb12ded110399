"""What the `shading-lab` commands share in reading their arguments: `UsageError` (a bad value
found after parsing) and `parse_size` (WIDTHxHEIGHT).

The parser itself (`OneLineParser`, one-line usage errors) and `glue_negative_values` come from
`meshio_course.cli.args`, the library's public command-line kit that `course-mesh` uses too.
"""
from __future__ import annotations

from ..core.picture_size import picture_size

__all__ = ["UsageError", "parse_size"]


class UsageError(Exception):
    """A usage error found after parsing (a bad size, scale or value)."""


def parse_size(text: str) -> tuple[int, int]:
    """(width, height) from `WIDTHxHEIGHT` (`core.picture_size`); UsageError otherwise."""
    try:
        return picture_size(text)
    except ValueError as exc:
        raise UsageError(str(exc)) from None
