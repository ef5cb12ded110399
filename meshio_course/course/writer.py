"""The course format's writer: `write` (0-based, atomically) and `format_rows` (rows of
numbers as text, a block at a time)."""
from __future__ import annotations

import os
from typing import TextIO

import numpy as np

from ..files import atomic_path
from ..mesh import CourseMesh

__all__ = ["write", "format_rows"]


def format_rows(a: np.ndarray, fmt: str, out: TextIO, rows: int = 65536, prefix: str = "") -> None:
    """Write the rows of the 2-D array `a` to `out`, one line each: `prefix`, then each value
    in `fmt` (a %-format), separated by spaces."""
    line = prefix + " ".join([fmt] * a.shape[1]) + "\n"
    for i in range(0, a.shape[0], rows):
        block = a[i:i + rows]
        out.write((line * block.shape[0]) % tuple(block.ravel().tolist()))


def write(path: str | os.PathLike[str], mesh: CourseMesh, *, precision: int = 6, normals: bool = True) -> None:
    """Write `mesh` in the course format, 0-based, `precision` significant digits.

    Written to a temporary file in the same folder and renamed, so a failed write
    never leaves a partial file behind.
    """
    path = os.fspath(path)
    with atomic_path(path, ".tmp") as tmp:
        with open(tmp, "w", encoding="ascii", newline="\n") as f:
            f.write(f"{mesh.n_points} {mesh.n_faces}\n")
            format_rows(mesh.points, f"%.{precision}g", f)
            if normals:
                format_rows(mesh.normals, f"%.{precision}g", f)
            format_rows(mesh.faces, "%d", f)
