"""What reading a mesh file raises: `MeshFileError` (one line, `path:line:col: message`), one
class beneath it per format, and `ReadCancelled` (a progress callback said stop).

Catch `MeshFileError` for any refused file; the format's class says which reader refused it
(its `format`), and `kind`, one of `KINDS`, what sort of problem it is, so that a front-end can
say it in its own words (the window's Korean) without reading the English message.
"""
from __future__ import annotations

import os

__all__ = ["KINDS", "MeshFileError", "CourseFormatError", "PlyError", "StlError", "VtkError", "VtpError",
           "ObjError", "ReadCancelled"]


# what sort of problem a refused file has (`MeshFileError.kind`)
KINDS = {
    "missing": "there is no such file",
    "folder": "the path is a folder",
    "unreadable": "the file cannot be opened (permissions, a device, a pipe)",
    "empty": "the file is empty",
    "binary": "binary data where text was expected",
    "format": "the file is in another format than the one being read",
    "header": "the header (the counts at the top) is missing or not what was expected",
    "number": "a number was expected",
    "count": "the data does not hold as many values as announced (cut short, or extra data)",
    "index": "a face names a vertex that does not exist, or an index that is not a whole number",
    "corners": "a face has fewer than 3 corners",
    "finite": "a coordinate is NaN or infinite",
    "memory": "not enough memory to load the file",
    "invalid": "the file breaks another rule of its format",
}


class MeshFileError(ValueError):
    """A mesh file that cannot be read: carries `path`, `line`, `col` (None where unknown),
    `message` and `kind` (one of KINDS), and reads `path:line:col: message`."""

    format = ""      # the reader that refused the file, as load_any names formats ("" where none is known)

    def __init__(self, path: str | os.PathLike[str] | None, line: int | None, col: int | None,
                 message: str, kind: str = "invalid"):
        if kind not in KINDS:
            raise ValueError(f"unknown kind {kind!r}: expected one of {', '.join(KINDS)}")
        self.path = os.fspath(path) if path is not None else "<input>"
        self.line = line
        self.col = col
        self.message = message
        self.kind = kind
        where = self.path
        if line is not None:
            where += f":{line}"
            if col is not None:
                where += f":{col}"
        super().__init__(f"{where}: {message}")


class CourseFormatError(MeshFileError):
    """Bad course-format input (or a path that is no mesh file at all)."""

    format = "course"


class PlyError(MeshFileError):
    """Bad PLY input."""

    format = "ply"


class StlError(MeshFileError):
    """Bad STL input."""

    format = "stl"


class VtkError(MeshFileError):
    """Bad legacy VTK input."""

    format = "vtk"


class VtpError(MeshFileError):
    """Bad VTP (VTK XML PolyData) input."""

    format = "vtp"


class ObjError(MeshFileError):
    """Bad Wavefront OBJ input."""

    format = "obj"


class ReadCancelled(Exception):
    """The progress callback asked the reader to stop."""
