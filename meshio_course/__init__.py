"""meshio_course: the course mesh format, mesh geometry, vertex normals and exact surfaces.

    import meshio_course
    mesh = meshio_course.read("teapot.obj")          # CourseMesh: points, normals, faces
    meshio_course.write("out.course", mesh)
    other = meshio_course.load_any("bunny.ply")      # any supported format, by content

No Qt and no rendering here, and nothing from the application (`shading_lab`) is
imported: the application builds on this package, never the other way round.

The names below are loaded on first use (PEP 562): `import meshio_course` itself loads
nothing, so that a command can take over Ctrl-C (`meshio_course.cli.interrupt`) before
NumPy, the slowest part of its start-up, loads.
"""
import importlib

TYPE_CHECKING = False        # typing itself is not loaded: see above
if TYPE_CHECKING:
    from .convert import from_polydata, load_any, save_any, to_polydata
    from .course import read, warm_up, write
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
    from .files import open_mesh
    from .mesh import CourseMesh, bounding_box, fit_matrix

__version__ = "0.2.0"

# public name -> the module that defines it
_HOMES = {**dict.fromkeys(("read", "write", "warm_up"), "course"), "open_mesh": "files",
          **dict.fromkeys(("MeshFileError", "CourseFormatError", "PlyError", "StlError", "VtkError",
                           "VtpError", "ObjError", "ReadCancelled"), "errors"),
          **dict.fromkeys(("CourseMesh", "bounding_box", "fit_matrix"), "mesh"),
          **dict.fromkeys(("load_any", "save_any", "to_polydata", "from_polydata"), "convert")}

# what `import meshio_course` loaded before its names were loaded on first use
_SUBMODULES = {"convert", "course", "errors", "mesh", "normals", "files", "formats"}

__all__ = ["read", "write", "warm_up", "open_mesh",
           "MeshFileError", "CourseFormatError", "PlyError", "StlError", "VtkError", "VtpError", "ObjError",
           "ReadCancelled", "CourseMesh", "bounding_box", "fit_matrix",
           "load_any", "save_any", "to_polydata", "from_polydata", "__version__"]


def __getattr__(name: str) -> object:
    """A public name, or a submodule that importing the package used to load, loaded on first use."""
    home = _HOMES.get(name)
    if home is not None:
        value = getattr(importlib.import_module(f".{home}", __name__), name)
        globals()[name] = value
        return value
    if name in _SUBMODULES:
        return importlib.import_module(f".{name}", __name__)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(__all__) | {"__version__"})
