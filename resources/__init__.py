"""The bundled data, installed as the package `meshio_course.resources`.

`TEAPOT`: the course's teapot (`make teapot` regenerates it from the patches);
`TEAPOT_PATCHES`: Newell's 32 bicubic Bezier patches (1975, public domain).
Both are paths to real files: wheels install unzipped.
"""
from __future__ import annotations

from pathlib import Path

__all__ = ["TEAPOT", "TEAPOT_PATCHES"]

_HERE = Path(__file__).resolve().parent
TEAPOT = _HERE / "teapot.obj"
TEAPOT_PATCHES = _HERE / "newell_teapot.txt"
