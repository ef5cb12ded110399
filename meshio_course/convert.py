"""Other formats in and out: `load_any`, `save_any`, `sniff`, `to_polydata`, `from_polydata`.

Formats are recognised by content, not by extension (`sniff`): the course format,
Wavefront OBJ, PLY, STL, VTP and legacy VTK.  `load_any` turns any path into a
`CourseMesh` or raises a `MeshFileError` (of the format's class) with one line naming the file: the other
formats are read by the project's own NumPy readers (`meshio_course.formats`), which check
every count and index before using it, so no file can crash the process.  PLY is written by
`formats.ply`, the others by VTK's writers, all through `atomic_path`.

PyVista and VTK's writers are imported on first use: they are slow to load, which reading
never needs.
"""
from __future__ import annotations

import os
import re
import struct
from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np

from . import formats
from .course import read, sniff_wavefront, write
from .errors import MeshFileError, ReadCancelled
from .files import atomic_path, open_mesh
from .mesh import CourseMesh, settle_given

if TYPE_CHECKING:
    import pyvista as pv

__all__ = ["to_polydata", "from_polydata", "sniff", "load_any", "save_any", "FORMATS",
           "format_for_path"]

# output formats: name -> file extension used for the temporary file
FORMATS = {"course": ".obj", "obj": ".obj", "ply": ".ply", "stl": ".stl", "vtp": ".vtp", "vtk": ".vtk"}
_EXT_FORMAT = {".ply": "ply", ".stl": "stl", ".vtp": "vtp", ".vtk": "vtk", ".obj": "obj",
               ".course": "course", ".txt": "course"}


def _pyvista():
    """PyVista, imported on first use (see the module's docstring)."""
    import pyvista
    return pyvista


def to_polydata(mesh: CourseMesh | str | os.PathLike[str]) -> pv.PolyData:
    """A pyvista.PolyData of the mesh whose active point normals are `mesh.normals`; `mesh` may
    also be a path, read by `load_any` (any supported format)."""
    if not isinstance(mesh, CourseMesh):
        mesh = load_any(mesh)
    pv = _pyvista()
    poly = pv.PolyData.from_regular_faces(np.asarray(mesh.points), np.asarray(mesh.faces))
    poly.point_data["Normals"] = np.asarray(mesh.normals)
    poly.point_data.active_normals_name = "Normals"
    return poly


def from_polydata(poly: pv.DataSet, path: str | os.PathLike[str] | None = None) -> CourseMesh:
    """A CourseMesh from any vtkPolyData/pyvista mesh (triangulated; active normals kept)."""
    pv = _pyvista()
    poly = pv.wrap(poly)
    if not isinstance(poly, pv.PolyData):
        poly = poly.extract_surface()
    if poly.n_cells and not poly.is_all_triangles:
        poly = poly.triangulate()
    if poly.n_lines or poly.n_verts:
        poly = poly.extract_cells_by_type(pv.CellType.TRIANGLE).extract_surface()
    faces = poly.regular_faces if poly.n_cells else np.zeros((0, 3), np.int64)
    points = np.asarray(poly.points, dtype=np.float64)
    vtk_normals = poly.GetPointData().GetNormals()
    given = None
    if vtk_normals is not None:
        given = np.array(poly.point_data[vtk_normals.GetName()], dtype=np.float64)
    normals, warnings = settle_given(points, faces, given)      # the readers' own repair
    return CourseMesh(points, faces, normals, warnings=warnings, path=os.fspath(path) if path else None)


def sniff(path: str | os.PathLike[str]) -> str:
    """The format of `path` by its content: course, obj, ply, stl, vtp or vtk."""
    path = os.fspath(path)
    with open_mesh(path) as f:
        size = os.fstat(f.fileno()).st_size
        head = f.read(4096)
    return _sniff_head(head, size)


def _sniff_head(head: bytes, size: int) -> str:
    if head.startswith(b"\xef\xbb\xbf"):
        head = head[3:]
    stripped = head.lstrip()
    if head.startswith(b"ply"):
        return "ply"
    if stripped.startswith(b"<?xml") or stripped.startswith(b"<VTKFile"):
        return "vtp"
    if head.startswith(b"# vtk DataFile"):
        return "vtk"
    if len(head) >= 84:
        (count,) = struct.unpack("<I", head[80:84])
        if size == 84 + 50 * count or _truncated_binary_stl(head, size, count):
            return "stl"
    if stripped[:5].lower() == b"solid" and (b"facet" in head or b"endsolid" in head.lower()):
        return "stl"
    if sniff_wavefront(head):
        return "obj"
    return "course"


_TEXT_HEADER = re.compile(rb"[\x20-\x7e\t\r\n\x00]*")
_CONTROL = re.compile(rb"[\x00-\x08\x0e-\x1f\x7f]")


def _truncated_binary_stl(head: bytes, size: int, count: int) -> bool:
    """A binary STL cut short: an 80-byte header of text or zeros, a count that announces more
    triangles than the file holds, and binary bytes after it (no course file has those), so
    that the STL reader can say what is missing."""
    return (0 < count and 84 < size < 84 + 50 * count and _TEXT_HEADER.fullmatch(head[:80]) is not None
            and _CONTROL.search(head[84:]) is not None)


def load_any(path: str | os.PathLike[str], *, progress: Callable[[int, int], object] | None = None,
             index_base: int | None = None) -> CourseMesh:
    """Read a mesh in any supported format, recognised by content; a MeshFileError (one line,
    naming the file, of the format's class) for anything that is not a readable mesh."""
    path = os.fspath(path)
    try:
        return _load(path, progress, index_base)
    except MemoryError:
        raise MeshFileError(path, None, None, "not enough memory to load this file", "memory") from None
    except RecursionError:
        raise MeshFileError(path, None, None, "the file is nested too deeply to read") from None


def _load(path: str, progress, index_base) -> CourseMesh:
    fmt = sniff(path)
    named = _EXT_FORMAT.get(os.path.splitext(path)[1].lower(), "course")
    if fmt == "course" and named not in ("course", "obj") and os.path.isfile(path) and os.path.getsize(path) == 0:
        # nothing to recognise: the course reader's words ('n m' expected) would not fit a .ply
        raise MeshFileError(path, None, None, f"empty file: expected a mesh in {named.upper()} format", "empty")
    if fmt == "course":
        return read(path, progress=progress, index_base=index_base)
    with open_mesh(path) as f:
        data = f.read()
    mesh = formats.read(fmt, path, data)
    if progress is not None and progress(len(data), len(data)) is False:
        raise ReadCancelled(path)
    return mesh


def format_for_path(path: str | os.PathLike[str], explicit: str | None = None) -> str:
    """Output format: `explicit`, or from the extension (.obj means Wavefront OBJ)."""
    if explicit:
        if explicit not in FORMATS:
            raise ValueError(f"unknown output format {explicit!r}; known: {', '.join(FORMATS)}")
        return explicit
    ext = os.path.splitext(os.fspath(path))[1].lower()
    if ext not in _EXT_FORMAT:
        raise ValueError(f"{path}: cannot tell the output format from the extension {ext!r}; "
                         f"use one of {', '.join(sorted(_EXT_FORMAT))} or --to")
    return _EXT_FORMAT[ext]


def _vtk_writer(fmt: str):
    """VTK's writer for `fmt` (stl, obj, vtp or vtk), set to write binary where the format has
    it (imported on first use, see the module's docstring)."""
    if fmt == "stl":
        from vtkmodules.vtkIOGeometry import vtkSTLWriter
        stl = vtkSTLWriter()
        stl.SetFileTypeToBinary()
        return stl
    if fmt == "obj":
        from vtkmodules.vtkIOGeometry import vtkOBJWriter
        return vtkOBJWriter()
    if fmt == "vtp":
        from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
        vtp = vtkXMLPolyDataWriter()
        vtp.SetDataModeToBinary()
        return vtp
    from vtkmodules.vtkIOLegacy import vtkPolyDataWriter
    legacy = vtkPolyDataWriter()
    legacy.SetFileTypeToBinary()
    return legacy


# the formats whose files hold coordinates as float32 (PLY as this package writes it, STL always)
FLOAT32_FORMATS = ("ply", "stl")


def _check_float32(path: str, fmt: str, mesh: CourseMesh) -> None:
    """ValueError where a coordinate lies beyond float32's range: written, it would become an
    infinity that no reader takes back."""
    big = float(np.abs(mesh.points).max()) if mesh.n_points else 0.0
    top = float(np.finfo(np.float32).max)
    if big > top:
        raise ValueError(f"{path}: a coordinate of {big:.3g} is beyond the {top:.3g} that {fmt.upper()} stores "
                         "(float32); write the course format, VTP or legacy VTK instead")


def save_any(path: str | os.PathLike[str], mesh: CourseMesh, fmt: str | None = None) -> None:
    """Write `mesh` as `fmt` (default: by extension), atomically."""
    path = os.fspath(path)
    fmt = format_for_path(path, fmt)
    if fmt == "course":
        write(path, mesh)
        return
    if fmt in FLOAT32_FORMATS:
        _check_float32(path, fmt, mesh)
    if fmt == "ply":          # vtkPLYWriter adds '.ply' to a name without it: written here
        with atomic_path(path, FORMATS[fmt]) as tmp:
            formats.reader("ply").write(tmp, mesh)
        return
    writer = _vtk_writer(fmt)
    writer.SetInputData(to_polydata(mesh))
    with atomic_path(path, FORMATS[fmt]) as tmp:
        writer.SetFileName(tmp)      # the path may have no extension: the writer is chosen here
        if writer.Write() != 1:
            raise OSError(f"VTK's {fmt.upper()} writer failed")
