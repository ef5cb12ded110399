"""The other formats, read in NumPy: PLY, STL, legacy VTK, VTP and Wavefront OBJ, one module each.

No count, size, offset or index a file gives is used before it is checked against the file's
length and the mesh it describes, so no input makes a reader read past its data, allocate
beyond the file's size, or crash: every refusal is one error of the format's class
(`meshio_course.errors`: `PlyError`, `StlError`, `VtkError`, `VtpError`, `ObjError`, each a
`MeshFileError`) naming the file (and, for text, the line and column).  `read(fmt, path,
data)` picks the reader; what they share is in `_common.py`, the text numbers in `_text.py`
(through `meshio_course.course`'s engines).  (`ply.write` writes PLY too.)

A reader's module is imported when a file of its format is first read, as f3d loads a reader
plugin only for a file that needs it: a start-up on a course file pays for none of them.
"""
from __future__ import annotations

import importlib
from types import ModuleType

from ..mesh import CourseMesh

__all__ = ["read", "reader", "MODULES"]

MODULES = {"ply": "ply", "stl": "stl", "vtk": "vtk_legacy", "vtp": "vtp", "obj": "obj"}


def reader(fmt: str) -> ModuleType:
    """The module that reads `fmt` (ply, stl, vtk, vtp or obj): it has `read(path, data)`."""
    return importlib.import_module(f".{MODULES[fmt]}", __name__)


def read(fmt: str, path: str, data: bytes) -> CourseMesh:
    """The mesh in `data` (the bytes of `path`), read as `fmt`: ply, stl, vtk, vtp or obj."""
    return reader(fmt).read(path, data)
