"""The course format as a VTK algorithm: `CourseReader`, a reader of vtkPolyData in pieces.

VTK's data model only (no rendering), so it runs in any VTK with Python: pip's `vtk`,
ParaView's pvpython, pvbatch and pvserver (where the plugin `plugin/CourseFormat.py` adds
ParaView's proxy to it).  The output is what `meshio_course.read` gives: float64 points, the
faces as triangles, float64 point normals ("Normals", the active normals), plus the file's
index of each point and face (the global ids "GlobalPointIds" and "GlobalCellIds").

Pieces: the reader sets CAN_HANDLE_PIECE_REQUEST; asked for piece k of N it returns the
faces of its share and only the points they use, so memory per process falls with N and the
union of the pieces is the mesh.  Where the N pieces are the N processes of the run (pvbatch
or pvserver under MPI), the processes read the file together, each only about 1/N of its
bytes (`meshio_course.course.parallel.read_shared` over `collective.group_for`); otherwise
each piece is read alone (`meshio_course.course.pieces.read_piece`).

Messages: an error is one line, the `CourseFormatError` (path:line:col: what was expected
and found), and the output is empty (the request itself succeeds, so that VTK's executive
adds no report of its own); warnings are `read`'s, one line
each, prefixed with the path; both go to VTK's output window (ParaView's Output Messages)
from piece 0 only, since every piece checks the whole file.
"""
from __future__ import annotations

from typing import Any

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
from vtkmodules.util.vtkAlgorithm import VTKPythonAlgorithmBase
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkCommonExecutionModel import vtkAlgorithm, vtkStreamingDemandDrivenPipeline

from ..convert import sniff
from ..course.parallel import read_shared
from ..course.phases import Phases
from ..course.pieces import Piece, read_piece
from ..errors import CourseFormatError, MeshFileError, ReadCancelled
from .collective import group_for

__all__ = ["CourseReader", "EXTENSIONS", "INDEX_BASES", "polydata"]

# what the course format is saved as (".obj" is shared with Wavefront OBJ: the content tells)
EXTENSIONS = ("obj", "course")
# the IndexBase setting: -1 detects (read's default), 0 and 1 force one
INDEX_BASES = {-1: None, 0: 0, 1: 1}


def polydata(piece: Piece) -> vtkPolyData:
    """A vtkPolyData of a `meshio_course.course.pieces.Piece`: its points, triangles, normals and ids.

    VTK reads the piece's arrays in place (no copy: a 10M-triangle mesh would otherwise be
    in memory twice); each VTK array keeps its NumPy array alive for as long as it lives.
    """
    mesh = piece.mesh
    pd = vtkPolyData()
    pts = vtkPoints()
    pts.SetData(numpy_to_vtk(np.ascontiguousarray(mesh.points), deep=False))
    pd.SetPoints(pts)
    faces = np.ascontiguousarray(mesh.faces, dtype=np.int64)
    pd.SetPolys(_triangles(faces))
    normals = numpy_to_vtk(np.ascontiguousarray(mesh.normals), deep=False)
    normals.SetName("Normals")
    pd.GetPointData().SetNormals(normals)
    for data, ids, name in ((pd.GetPointData(), piece.point_ids, "GlobalPointIds"),
                            (pd.GetCellData(), piece.first_face + np.arange(faces.shape[0]), "GlobalCellIds")):
        arr = numpy_to_vtkIdTypeArray(np.ascontiguousarray(ids, dtype=np.int64), deep=False)
        arr.SetName(name)
        data.SetGlobalIds(arr)
    return pd


def _triangles(faces) -> vtkCellArray:
    """A vtkCellArray of the triangles `faces` (int64, contiguous), over their memory in place.

    `vtkCellArray.SetData` may hold arrays of its own over the memory of the arrays it is given
    (VTK 9.2, ParaView 5.11's, shallow-copies them into new ones), so the NumPy arrays are tied
    to the arrays it holds, not to the ones passed in, which are gone when this returns.
    """
    flat = faces.reshape(-1)
    offsets = np.arange(0, flat.shape[0] + 1, 3, dtype=np.int64)
    cells = vtkCellArray()
    cells.SetData(numpy_to_vtkIdTypeArray(offsets, deep=False), numpy_to_vtkIdTypeArray(flat, deep=False))
    cells.GetOffsetsArray()._numpy_reference = offsets
    cells.GetConnectivityArray()._numpy_reference = flat
    return cells


class CourseReader(VTKPythonAlgorithmBase):
    """Reads a course-format file (FileName) into vtkPolyData, in pieces when asked."""

    def __init__(self):
        VTKPythonAlgorithmBase.__init__(self, nInputPorts=0, nOutputPorts=1, outputType="vtkPolyData")
        self._file_name = ""
        self._index_base = -1

    def SetFileName(self, name: str | None) -> None:
        name = "" if name is None else str(name)
        if name != self._file_name:
            self._file_name = name
            self.Modified()

    def GetFileName(self) -> str:
        return self._file_name

    def SetIndexBase(self, base: int) -> None:
        """-1: detect (1-based when the indices run from 1 to n), 0 or 1: force."""
        base = int(base)
        if base not in INDEX_BASES:
            raise ValueError(f"IndexBase must be -1 (detect), 0 or 1, got {base}")
        if base != self._index_base:
            self._index_base = base
            self.Modified()

    def GetIndexBase(self) -> int:
        return self._index_base

    @staticmethod
    def CanReadFile(name: str) -> int:
        """1 when `name` holds the course format by its content (not PLY, STL, VTK, Wavefront OBJ)."""
        try:
            return int(sniff(name) == "course")
        except MeshFileError:
            return 0

    def RequestInformation(self, request: Any, inInfo: Any, outInfo: Any) -> int:
        outInfo.GetInformationObject(0).Set(vtkAlgorithm.CAN_HANDLE_PIECE_REQUEST(), 1)
        return 1

    def RequestData(self, request: Any, inInfo: Any, outInfo: Any) -> int:
        info = outInfo.GetInformationObject(0)
        sddp = vtkStreamingDemandDrivenPipeline
        piece = info.Get(sddp.UPDATE_PIECE_NUMBER()) if info.Has(sddp.UPDATE_PIECE_NUMBER()) else 0
        pieces = info.Get(sddp.UPDATE_NUMBER_OF_PIECES()) if info.Has(sddp.UPDATE_NUMBER_OF_PIECES()) else 1
        out = vtkPolyData.GetData(outInfo)
        phases = Phases(f"piece {piece}/{pieces}")
        try:
            if not self._file_name:
                raise CourseFormatError(None, None, None, "no file name given (FileName)")
            group = group_for(piece, pieces)
            base = INDEX_BASES[self._index_base]
            if group is not None:
                part = read_shared(self._file_name, group, index_base=base, progress=self._progress)
            else:
                part = read_piece(self._file_name, piece, pieces, index_base=base, progress=self._progress)
        except CourseFormatError as e:
            if piece == 0:
                vtkOutputWindow.GetInstance().DisplayErrorText(f"{e}\n")
            out.Initialize()
            return 1           # the one line above says it all: no second report from the executive
        except ReadCancelled:
            out.Initialize()
            return 1
        phases.mark("read")
        out.ShallowCopy(polydata(part))
        phases.mark("vtk output")
        phases.report()
        if piece == 0:
            for w in part.mesh.warnings:
                vtkOutputWindow.GetInstance().DisplayWarningText(f"{self._file_name}: {w}\n")
        return 1

    def _progress(self, done, total):
        self.UpdateProgress(done / total if total else 1.0)
        return not self.GetAbortExecute()
