"""meshio_course: the course mesh format, mesh geometry and vertex normals (no Qt, no rendering).

    import meshio_course
    mesh = meshio_course.read("resources/teapot.obj")   # CourseMesh: points, normals, faces
    meshio_course.write("out.obj", mesh)

VTK/PyVista conversion lives in `meshio_course.convert` (imported on demand).
"""
from .format import CourseFormatError, ReadCancelled, read, write
from .mesh import CourseMesh, bounding_box, fit_matrix

__all__ = ["read", "write", "CourseMesh", "CourseFormatError", "ReadCancelled",
           "bounding_box", "fit_matrix", "load_any", "to_polydata", "from_polydata"]


def __getattr__(name):
    # the VTK-facing helpers import pyvista: load them only when asked for
    if name in ("load_any", "to_polydata", "from_polydata"):
        from . import convert
        return getattr(convert, name)
    raise AttributeError(f"module 'meshio_course' has no attribute {name!r}")
