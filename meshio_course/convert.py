"""Other formats in and out: `load_any`, `save_any`, `sniff`, `to_polydata`, `from_polydata`.

Formats are recognised by content, not by extension (`sniff`): the course format,
Wavefront OBJ, PLY, STL, VTP and legacy VTK.  `load_any` turns any path into a
`CourseMesh` or raises `CourseFormatError` with one line naming the file.  Every write
goes to a temporary file in the target folder and is then renamed.

PyVista and VTK's readers are imported on first use: they are slow to load, which
reading the course format never needs.
"""
from __future__ import annotations

import os
import re
import stat
import struct

import numpy as np

from .files import atomic_path
from .format import UNIT_TOLERANCE, CourseFormatError, read, sniff_wavefront, write
from .mesh import CourseMesh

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


def to_polydata(mesh: CourseMesh):
    """A pyvista.PolyData of the mesh whose active point normals are `mesh.normals`."""
    pv = _pyvista()
    poly = pv.PolyData.from_regular_faces(np.asarray(mesh.points), np.asarray(mesh.faces))
    poly.point_data["Normals"] = np.asarray(mesh.normals)
    poly.point_data.active_normals_name = "Normals"
    return poly


def from_polydata(poly, path=None) -> CourseMesh:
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
    vtk_normals = poly.GetPointData().GetNormals()
    normals = None
    if vtk_normals is not None:
        normals = np.array(poly.point_data[vtk_normals.GetName()], dtype=np.float64)
        length = np.linalg.norm(normals, axis=1)
        bad = ~np.isfinite(length) | (length == 0)
        if bad.any():
            normals = None        # recomputed with angle weights below, for all vertices
        else:
            off = np.abs(length - 1.0) > UNIT_TOLERANCE
            normals[off] /= length[off, None]
    return CourseMesh(np.asarray(poly.points, dtype=np.float64), faces, normals,
                      path=os.fspath(path) if path else None)


def sniff(path) -> str:
    """The format of `path` by its content: course, obj, ply, stl, vtp or vtk."""
    path = os.fspath(path)
    try:
        size = os.path.getsize(path)
        with open(path, "rb") as f:
            head = f.read(4096)
    except OSError as e:
        raise CourseFormatError(path, None, None, f"cannot open: {e.strerror}") from None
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
        if size == 84 + 50 * count:
            return "stl"
    if stripped[:5].lower() == b"solid" and b"facet" in head:
        return "stl"
    if sniff_wavefront(head):
        return "obj"
    return "course"


def _vtk_reader(fmt: str):
    """VTK's reader for `fmt`, its module imported on first use (see the module's docstring)."""
    if fmt == "ply":
        from vtkmodules.vtkIOPLY import vtkPLYReader as reader
    elif fmt in ("stl", "obj"):
        from vtkmodules.vtkIOGeometry import vtkOBJReader, vtkSTLReader
        reader = vtkSTLReader if fmt == "stl" else vtkOBJReader
    elif fmt == "vtp":
        from vtkmodules.vtkIOXML import vtkXMLPolyDataReader as reader
    else:
        from vtkmodules.vtkIOLegacy import vtkPolyDataReader as reader
    return reader()


def _run_reader(fmt: str, path: str):
    """Run VTK's reader for `fmt`.  What VTK says while reading (errors and warnings, from the
    reader or from the helpers it uses) is caught instead of printed, and any of it turns
    into one CourseFormatError: a reader that complains has not read the whole file."""
    from vtkmodules.vtkCommonCore import vtkLogger, vtkOutputWindow, vtkStringOutputWindow
    reader = _vtk_reader(fmt)
    reader.SetFileName(path)
    previous = vtkOutputWindow.GetInstance()
    previous.Register(None)             # keep it alive while ours stands in
    caught = vtkStringOutputWindow()
    verbosity = vtkLogger.GetCurrentVerbosityCutoff()
    vtkOutputWindow.SetInstance(caught)
    vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)
    try:
        reader.Update()
    finally:
        vtkOutputWindow.SetInstance(previous)
        vtkLogger.SetStderrVerbosity(verbosity)
    said = [block.split("\n", 1)[1] for block in caught.GetOutput().split("\n\n")
            if "\n" in block.strip("\n") and ("ERROR" in block or "Warning" in block)]
    if said:
        text = " ".join(said[0].split())
        text = re.sub(r"^\w+ \(0x[0-9a-f]+\): ", "", text)       # drop "vtkSTLReader (0x..): "
        raise CourseFormatError(path, None, None, f"cannot be read as {fmt.upper()}: {text[:200]}")
    return reader.GetOutput()


_PLY_SIZES = {"char": 1, "int8": 1, "uchar": 1, "uint8": 1, "short": 2, "int16": 2, "ushort": 2,
              "uint16": 2, "int": 4, "int32": 4, "uint": 4, "uint32": 4, "float": 4, "float32": 4,
              "double": 8, "float64": 8}


def _check_ply(path: str) -> None:
    """Refuse a PLY file shorter than its header announces (checked before VTK reads it)."""
    with open(path, "rb") as f:
        data = f.read(1 << 16)
        end = data.find(b"end_header")
        if end < 0:
            raise CourseFormatError(path, None, None, "PLY header without 'end_header'")
        body_start = data.index(b"\n", end) + 1 if b"\n" in data[end:] else len(data)
        header = data[:end].decode("ascii", "replace").split("\n")
        f.seek(0, os.SEEK_END)
        size = f.tell()
    fmt, elements = "ascii", []
    for line in header:
        w = line.split()
        if not w:
            continue
        if w[0] == "format" and len(w) > 1:
            fmt = w[1]
        elif w[0] == "element" and len(w) == 3:
            elements.append([w[1], int(w[2]) if w[2].isdigit() else 0, 0])
        elif w[0] == "property" and elements:
            e = elements[-1]
            if len(w) >= 5 and w[1] == "list":
                least = 3 if e[0] == "face" else 0       # a face has at least three corners
                e[2] += _PLY_SIZES.get(w[2], 1) + least * _PLY_SIZES.get(w[3], 1)
            elif len(w) >= 3:
                e[2] += _PLY_SIZES.get(w[1], 1)
    counts = ", ".join(f"{n} '{name}'" for name, n, _ in elements) + " elements"
    if fmt.startswith("binary"):
        need = sum(n * b for _, n, b in elements)
        have = size - body_start
        if have < need:
            raise CourseFormatError(path, None, None, f"truncated PLY: the header announces {counts} "
                                    f"(at least {need} bytes), the file has {have} after the header")
    else:
        with open(path, "rb") as f:
            f.seek(body_start)
            lines = sum(1 for line in f if line.strip())
        need = sum(n for _, n, _ in elements)
        if lines < need:
            raise CourseFormatError(path, None, None, f"truncated PLY: the header announces {counts} "
                                    f"({need} lines), the file has {lines}")


def _check_regular_file(path: str) -> None:
    """Refuse what cannot be a mesh file: a missing path, a folder, a device, a FIFO."""
    try:
        mode = os.stat(path).st_mode
    except FileNotFoundError:
        raise CourseFormatError(path, None, None, "no such file") from None
    except OSError as e:
        raise CourseFormatError(path, None, None, f"cannot open: {e.strerror}") from None
    if stat.S_ISDIR(mode):
        raise CourseFormatError(path, None, None, "is a folder, not a mesh file")
    if not stat.S_ISREG(mode):
        raise CourseFormatError(path, None, None, "not a regular file (a device, pipe or socket): "
                                "expected a mesh file")


def load_any(path, *, progress=None, index_base=None) -> CourseMesh:
    """Read a mesh in any supported format, recognised by content; CourseFormatError (one line,
    naming the file) for anything that is not a readable mesh."""
    path = os.fspath(path)
    _check_regular_file(path)
    try:
        return _load(path, progress, index_base)
    except MemoryError:
        raise CourseFormatError(path, None, None, "not enough memory to load this file") from None
    except RecursionError:
        raise CourseFormatError(path, None, None, "the file is nested too deeply to read") from None


def _load(path: str, progress, index_base) -> CourseMesh:
    fmt = sniff(path)
    if fmt == "course":
        return read(path, progress=progress, index_base=index_base)
    if fmt == "ply":
        _check_ply(path)          # VTK's PLY reader crashes on a truncated binary file
    out = _run_reader(fmt, path)
    if out is None or out.GetNumberOfPoints() == 0:
        raise CourseFormatError(path, None, None, f"no points could be read (read as {fmt.upper()})")
    if fmt == "stl":
        out = _pyvista().wrap(out).clean(polys_to_lines=False)   # STL repeats each corner: weld them
    try:
        mesh = from_polydata(out, path)
    except ValueError as e:
        raise CourseFormatError(path, None, None, f"{e} (read as {fmt.upper()})") from None
    if progress is not None:
        progress(1, 1)
    return mesh


def format_for_path(path, explicit: str | None = None) -> str:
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


def save_any(path, mesh: CourseMesh, fmt: str | None = None) -> None:
    """Write `mesh` as `fmt` (default: by extension), atomically."""
    path = os.fspath(path)
    fmt = format_for_path(path, fmt)
    if fmt == "course":
        write(path, mesh)
        return
    with atomic_path(path, FORMATS[fmt]) as tmp:
        poly = to_polydata(mesh)
        if fmt == "ply":          # vtkPLYWriter writes float32 normals only
            poly.point_data["Normals"] = np.asarray(mesh.normals, dtype=np.float32)
            poly.point_data.active_normals_name = "Normals"
        poly.save(tmp, recompute_normals=False)  # keep winding and normals
