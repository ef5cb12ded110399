"""The bundled data, installed as the package `meshio_course.resources`.

`TEAPOT`: the course's teapot in the course format, `teapot.course` (`make teapot` regenerates
it from the patches); `TEAPOT_OBJ`: the same file under the name the course gave it,
`teapot.obj` (kept for scripts that name it; `.obj` is also Wavefront's extension, so
`.course` is the name to use); `TEAPOT_PATCHES`: Newell's 32 bicubic Bezier patches (1975,
public domain).  All are paths to real files: wheels install unzipped.  `BUNDLED`: each
file with its format and what it is (`course-mesh data` lists them).
"""
from __future__ import annotations

from pathlib import Path

__all__ = ["TEAPOT", "TEAPOT_OBJ", "TEAPOT_PATCHES", "BUNDLED"]

_HERE = Path(__file__).resolve().parent
TEAPOT = _HERE / "teapot.course"
TEAPOT_OBJ = _HERE / "teapot.obj"
TEAPOT_PATCHES = _HERE / "newell_teapot.txt"
BUNDLED = [(TEAPOT, "course", "the course's teapot, 529 points and 1024 faces"),
           (TEAPOT_OBJ, "course", "the same teapot under the course's name for it"),
           (TEAPOT_PATCHES, "patches", "Newell's 32 bicubic Bezier patches, the teapot's source")]
