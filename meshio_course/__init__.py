"""meshio_course: the course mesh format, mesh geometry, vertex normals and exact surfaces.

    import meshio_course
    mesh = meshio_course.read("teapot.obj")          # CourseMesh: points, normals, faces
    meshio_course.write("out.obj", mesh)
    other = meshio_course.load_any("bunny.ply")      # any supported format, by content

No Qt and no rendering here, and nothing from the application (`shading_lab`) is
imported: the application builds on this package, never the other way round.
"""
from .convert import from_polydata, load_any, save_any, to_polydata
from .course import open_mesh, read, warm_up, write
from .errors import (
    CourseFormatError,
    MeshFileError,
    ObjError,
    PlyError,
    ReadCancelled,
    StlError,
    VtkError,
    VtpError,
)
from .mesh import CourseMesh, bounding_box, fit_matrix

__version__ = "0.2.0"

__all__ = ["read", "write", "warm_up", "open_mesh",
           "MeshFileError", "CourseFormatError", "PlyError", "StlError", "VtkError", "VtpError", "ObjError",
           "ReadCancelled", "CourseMesh", "bounding_box", "fit_matrix",
           "load_any", "save_any", "to_polydata", "from_polydata", "__version__"]
