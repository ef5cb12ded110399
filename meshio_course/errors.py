"""What reading a mesh file raises: `MeshFileError` (one line, `path:line:col: message`), one
class beneath it per format, and `ReadCancelled` (a progress callback said stop).

Catch `MeshFileError` for any refused file; the format's class says which reader refused it.
"""
from __future__ import annotations

import os

__all__ = ["MeshFileError", "CourseFormatError", "PlyError", "StlError", "VtkError", "VtpError",
           "ObjError", "ReadCancelled"]


class MeshFileError(ValueError):
    """A mesh file that cannot be read: carries `path`, `line`, `col` (None where unknown)
    and `message`, and reads `path:line:col: message`."""

    def __init__(self, path: str | os.PathLike[str] | None, line: int | None, col: int | None,
                 message: str):
        self.path = os.fspath(path) if path is not None else "<input>"
        self.line = line
        self.col = col
        self.message = message
        where = self.path
        if line is not None:
            where += f":{line}"
            if col is not None:
                where += f":{col}"
        super().__init__(f"{where}: {message}")


class CourseFormatError(MeshFileError):
    """Bad course-format input (or a path that is no mesh file at all)."""


class PlyError(MeshFileError):
    """Bad PLY input."""


class StlError(MeshFileError):
    """Bad STL input."""


class VtkError(MeshFileError):
    """Bad legacy VTK input."""


class VtpError(MeshFileError):
    """Bad VTP (VTK XML PolyData) input."""


class ObjError(MeshFileError):
    """Bad Wavefront OBJ input."""


class ReadCancelled(Exception):
    """The progress callback asked the reader to stop."""
