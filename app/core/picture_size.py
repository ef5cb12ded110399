"""A picture's size: at most `MAX_SIZE` pixels a side, and `picture_size`, which reads
WIDTHxHEIGHT for every command that takes `--size` (`shading-lab render`, its ParaView twin)."""
from __future__ import annotations

__all__ = ["MAX_SIZE", "picture_size"]

MAX_SIZE = 16384     # pixels on a side


def picture_size(text: str) -> tuple[int, int]:
    """(width, height) from `WIDTHxHEIGHT`, each 1 to MAX_SIZE pixels; otherwise ValueError
    with the one-line message a command shows."""
    try:
        w, h = text.lower().split("x")
        width, height = int(w), int(h)
    except ValueError:
        raise ValueError(f"--size: expected WIDTHxHEIGHT such as 800x600, got {text!r}") from None
    if not (1 <= width <= MAX_SIZE and 1 <= height <= MAX_SIZE):
        raise ValueError(f"--size: width and height must be between 1 and {MAX_SIZE}, got {text!r}")
    return width, height
