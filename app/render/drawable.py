"""A drawable mesh: `DrawableMesh`, one version of the surface (the full mesh or a stand-in) as
VTK draws it.

Its arrays, the lit and the Gouraud vtkPolyData (sharing points and cells, which VTK reads in
place from the NumPy arrays), normals pre-scaled for the model matrix (`place`), and what only
some modes need, made on first use.  `scene.ShadingScene` holds one for the full mesh and one
for its interaction stand-in.  No Qt here.
"""
from __future__ import annotations

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonDataModel import vtkPolyData

from meshio_course.normals import face_normals

from ..core.geometry import normal_matrix, normals_to_world, points_to_world
from ..core.phong import shade
from ..core.state import ShadingState
from ._vtk import vtk_cells, vtk_points

__all__ = ["DrawableMesh"]


class DrawableMesh:
    """One drawable version of the surface (the full mesh, or a stand-in): its arrays, the lit
    and the Gouraud vtkPolyData (sharing points and cells, which VTK reads in place from the NumPy arrays), and what
    only some modes need, made on first use: the cells (when drawn whole, not culled), face
    normals (flat) and world-space copies of points and normals (the per-vertex formula of
    gouraud).  A 10M-triangle mesh drawn culled thus costs its arrays and one float32 array
    of pre-scaled normals."""

    def __init__(self, points: np.ndarray, faces: np.ndarray, normals: np.ndarray):
        self.points = np.ascontiguousarray(points, dtype=np.float64)
        self.faces = np.ascontiguousarray(faces, dtype=np.int64)
        self.normals = normals
        pts = vtk_points(self.points)
        self._keep: tuple = ()
        self.poly, self.gpoly = vtkPolyData(), vtkPolyData()
        for poly in (self.poly, self.gpoly):
            poly.SetPoints(pts)
        self.model: np.ndarray | None = None
        self._world: tuple[np.ndarray, np.ndarray] | None = None
        self.cell_normals: np.ndarray | None = None       # (m, 3) face normals once flat has asked for them
        self.eye_used: np.ndarray | None = None
        self.key: tuple[int, int] | None = None

    def ensure_cells(self) -> None:
        """The faces as the polydata's cells, made when the surface is first drawn whole (a
        culled surface draws the cells of `cull.VisibleCells` instead)."""
        if self._keep:
            return
        cells, offsets = vtk_cells(self.faces)
        self._keep = (offsets,)
        for poly in (self.poly, self.gpoly):
            poly.SetPolys(cells)
            poly.Modified()

    def ensure_cell_normals(self) -> None:
        """Each face's geometric normal as cell data (what `flat` shades with)."""
        if self.cell_normals is not None:
            return
        self.cell_normals = face_normals(self.points, self.faces)
        cn = numpy_to_vtk(self.cell_normals, deep=False)
        cn.SetName("Normals")
        self.poly.GetCellData().SetNormals(cn)
        self.poly.Modified()

    def place(self, M: np.ndarray) -> None:
        """Follow the model matrix: normals pre-scaled so that VTK's normal matrix (the
        inverse transpose of M) maps them to unit vectors."""
        mapped = normal_matrix(M) @ self.normals.T           # (3, n): the shape BLAS is quick at
        length = np.sqrt(np.einsum("ij,ij->j", mapped, mapped))
        length[length <= 1e-300] = 1.0
        # float32, as VTK would convert them for the GPU anyway: the same bits, half the memory;
        # VTK reads them in place (numpy_to_vtk keeps the array alive with the VTK array)
        scaled = numpy_to_vtk((self.normals / length[:, None]).astype(np.float32), deep=False)
        scaled.SetName("Normals")
        self.poly.GetPointData().SetNormals(scaled)
        self.poly.Modified()
        self.model = M
        self._world = None
        self.eye_used = None

    def world(self) -> tuple[np.ndarray, np.ndarray]:
        """(points, unit normals) in world space, for the per-vertex formula."""
        if self._world is None:
            assert self.model is not None, "place() the mesh first"
            self._world = (points_to_world(self.model, self.points),
                           normals_to_world(self.model, self.normals))
        return self._world

    def paint_gouraud(self, state: ShadingState, eye: np.ndarray) -> None:
        """True Gouraud: the formula at each vertex (world frame, the viewer at `eye`), clamped
        to [0, 1], as the unlit polydata's 8-bit colours (the GPU interpolates them)."""
        col = np.clip(shade(*self.world(), state, eye), 0.0, 1.0)
        rgb = np.rint(col * 255.0).astype(np.uint8)
        arr = numpy_to_vtk(rgb, deep=True)
        arr.SetName("GouraudColors")
        self.gpoly.GetPointData().SetScalars(arr)
        self.gpoly.Modified()
        self.eye_used = eye
