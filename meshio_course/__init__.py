"""meshio_course: the course mesh format, mesh geometry, vertex normals and exact surfaces.

    import meshio_course
    mesh = meshio_course.read("teapot.obj")          # CourseMesh: points, normals, faces
    meshio_course.write("out.obj", mesh)
    other = meshio_course.load_any("bunny.ply")      # any supported format, by content

No Qt and no rendering here, and nothing from the application (`shading_lab`) is
imported: the application builds on this package, never the other way round.
The names above load their modules (and NumPy) on first use, so that importing the
package, or a command that only needs its version, costs nothing (PEP 562).
"""
from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

if TYPE_CHECKING:        # the same names, for type checkers and editors
    from .convert import from_polydata, load_any, save_any, to_polydata  # noqa: F401
    from .course import open_mesh, read, warm_up, write  # noqa: F401
    from .errors import (  # noqa: F401
        CourseFormatError,
        MeshFileError,
        ObjError,
        PlyError,
        ReadCancelled,
        StlError,
        VtkError,
        VtpError,
    )
    from .mesh import CourseMesh, bounding_box, fit_matrix  # noqa: F401

__version__ = "0.2.0"

# public name -> the module that defines it
_HOMES = {"read": "course", "write": "course", "warm_up": "course", "open_mesh": "course",
          "MeshFileError": "errors", "CourseFormatError": "errors", "PlyError": "errors",
          "StlError": "errors", "VtkError": "errors", "VtpError": "errors", "ObjError": "errors",
          "ReadCancelled": "errors",
          "CourseMesh": "mesh", "bounding_box": "mesh", "fit_matrix": "mesh",
          "load_any": "convert", "save_any": "convert", "to_polydata": "convert", "from_polydata": "convert"}

__all__ = [*_HOMES, "__version__"]


def __getattr__(name: str):
    if name not in _HOMES:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(f".{_HOMES[name]}", __name__), name)
    globals()[name] = value
    return value


def __dir__():
    return sorted({*globals(), *_HOMES})
