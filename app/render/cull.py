"""The faces that can put a fragment on screen: `covering_faces`, and `VisibleCells`, the
polydata of a surface that holds only those.

The rasterizer samples a triangle at pixel centres only (multisampling is off in every view
this project draws): a triangle whose projection contains no pixel centre produces no
fragment, so leaving it out changes neither a colour nor a depth.  A mesh of many more
triangles than the view has pixels is mostly such triangles (a 10M-triangle teapot at
800x600 puts a fragment through about one in five), and the scene draws only the rest.

The test is conservative: a triangle is kept when a pixel centre lies inside it or within
MARGIN pixels of it (the GPU snaps vertices to a subpixel grid and transforms in float32,
moving an edge by far less), when it is large on screen, or when a corner is at or behind
the eye (the clipper decides those).  Every point is transformed by the matrix VTK uses
(projection x view x model), so the kept set is exactly what matters for the picture.  The
kept faces index the surface's own points, normals and colours (shared, not copied: VTK
keeps their buffers on the GPU), so only the index buffer changes from view to view.

The kernels (`_cull_kernels.py`) are compiled with numba, loaded on the first large mesh:
a small mesh never pays numba's import.
"""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonDataModel import vtkPolyData

from ._vtk import vtk_cells

__all__ = ["covering_faces", "VisibleCells", "MARGIN", "CULL_FACES"]

MARGIN = 1.0 / 64     # pixels: an edge may move this far between here and the rasterizer
CULL_FACES = 200_000  # below this a mesh is drawn whole (the test would cost more than it saves)


def covering_faces(points: ArrayLike, faces: ArrayLike, mvp: ArrayLike, width: int, height: int,
                   margin: float = MARGIN) -> np.ndarray:
    """Indices (ascending) of the faces that can cover a pixel centre of a `width` x `height`
    view whose clip coordinates are `mvp` @ (x, y, z, 1)."""
    from . import _cull_kernels  # numba: loaded on first use

    points = np.ascontiguousarray(points, dtype=np.float64)
    faces = np.ascontiguousarray(faces, dtype=np.int64)
    mvp = np.ascontiguousarray(mvp, dtype=np.float64)
    n = len(points)
    xs, ys, ok = np.empty(n), np.empty(n), np.empty(n, dtype=np.bool_)
    _cull_kernels._project(points, mvp, float(width), float(height), xs, ys, ok)
    keep = np.empty(len(faces), dtype=np.int64)
    count = _cull_kernels._covering(faces, xs, ys, ok, float(width), float(height), float(margin), keep)
    return keep[:count].copy()


class VisibleCells:
    """The lit and the Gouraud polydata of one surface cut down to the faces one view can see.

    `update(key, ...)` recomputes the kept faces when `key` (the view and the surface's
    version) changed, and always takes the surface's current point normals, colours and
    cell normals, so the polydata it holds are never stale."""

    def __init__(self):
        self.key = None
        self.keep = None
        self.poly, self.gpoly = vtkPolyData(), vtkPolyData()
        self._keep_alive = ()
        self._cell_normals = None       # (the full array it was cut from, the cut)

    def update(self, key: object, points: np.ndarray, faces: np.ndarray, mvp: np.ndarray, size: tuple[int, int],
               poly: vtkPolyData, gpoly: vtkPolyData, cell_normals: np.ndarray | None = None) -> None:
        """`points`, `faces` and `cell_normals` (NumPy, or None) are those of `poly` and
        `gpoly`, the surface's full polydata; `mvp` the view's clip matrix at `size`."""
        if key != self.key:
            self.keep = covering_faces(points, faces, mvp, size[0], size[1])
            kept = np.ascontiguousarray(faces[self.keep])
            cells, offsets = vtk_cells(kept)
            self._keep_alive = (kept, offsets)
            pts = poly.GetPoints()
            for out in (self.poly, self.gpoly):
                out.SetPoints(pts)
                out.SetPolys(cells)
                out.Modified()
            self._cell_normals = None
            self.key = key
        self.poly.GetPointData().SetNormals(poly.GetPointData().GetNormals())
        self.gpoly.GetPointData().SetScalars(gpoly.GetPointData().GetScalars())
        if cell_normals is None:
            self.poly.GetCellData().SetNormals(None)
        elif self._cell_normals is None or self._cell_normals[0] is not cell_normals:
            cut = numpy_to_vtk(np.ascontiguousarray(cell_normals[self.keep]), deep=True)
            cut.SetName("Normals")
            self._cell_normals = (cell_normals, cut)
            self.poly.GetCellData().SetNormals(cut)
