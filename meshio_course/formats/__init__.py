"""The other formats, read in NumPy: PLY, STL, legacy VTK, VTP and Wavefront OBJ, one module each.

No count, size, offset or index a file gives is used before it is checked against the file's
length and the mesh it describes, so no input makes a reader read past its data, allocate
beyond the file's size, or crash: every refusal is one `CourseFormatError` naming the file
(and, for text, the line and column).  `read(fmt, path, data)` picks the reader; what they
share is in `_common.py`, the text tokenizer in `_text.py`.  (`ply.write` writes PLY too.)
"""
from __future__ import annotations

from ..mesh import CourseMesh
from . import obj, ply, stl, vtk_legacy, vtp

__all__ = ["read", "READERS"]

READERS = {"ply": ply, "stl": stl, "vtk": vtk_legacy, "vtp": vtp, "obj": obj}


def read(fmt: str, path: str, data: bytes) -> CourseMesh:
    """The mesh in `data` (the bytes of `path`), read as `fmt`: ply, stl, vtk, vtp or obj."""
    return READERS[fmt].read(path, data)
