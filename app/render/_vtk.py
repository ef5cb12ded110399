"""Small bridges from NumPy to VTK that the rendering modules share: 4x4 matrices, triangle
or line polydata that read the NumPy arrays in place, and an image as a texture."""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike
from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkImageData, vtkPolyData
from vtkmodules.vtkCommonMath import vtkMatrix4x4
from vtkmodules.vtkRenderingCore import vtkTexture

__all__ = ["vtk_matrix", "vtk_points", "vtk_cells", "polydata", "still_texture"]


def vtk_matrix(m: ArrayLike) -> vtkMatrix4x4:
    out = vtkMatrix4x4()
    out.DeepCopy(np.asarray(m, dtype=np.float64).ravel().tolist())
    return out


def vtk_points(points: np.ndarray) -> vtkPoints:
    """vtkPoints over `points` (n, 3) float64, without a copy: keep the array alive."""
    pts = vtkPoints()
    pts.SetData(numpy_to_vtk(points, deep=False))
    return pts


def vtk_cells(cells: np.ndarray) -> tuple[vtkCellArray, np.ndarray]:
    """A vtkCellArray over `cells` (k, c) int64 (every cell with c points), without a copy of
    the connectivity; returns it with the offsets array, which the caller must keep alive."""
    k, c = cells.shape
    offsets = np.arange(0, c * k + 1, c, dtype=np.int64)
    out = vtkCellArray()
    out.SetData(numpy_to_vtkIdTypeArray(offsets, deep=False),
                numpy_to_vtkIdTypeArray(cells.reshape(-1), deep=False))
    return out, offsets


def polydata(points: ArrayLike, cells: ArrayLike, kind: str = "polys") -> vtkPolyData:
    """A vtkPolyData holding copies of `points` (n, 3) and `cells` (k, c): triangles
    (`kind="polys"`), lines (`"lines"`) or vertices (`"verts"`)."""
    p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    cl = np.asarray(cells, dtype=np.int64)
    k, c = cl.shape
    pts = vtkPoints()
    pts.SetData(numpy_to_vtk(p, deep=True))
    cell_array = vtkCellArray()
    cell_array.SetData(numpy_to_vtkIdTypeArray(np.arange(0, c * k + 1, c, dtype=np.int64), deep=True),
                       numpy_to_vtkIdTypeArray(cl.reshape(-1), deep=True))
    pd = vtkPolyData()
    pd.SetPoints(pts)
    {"polys": pd.SetPolys, "lines": pd.SetLines, "verts": pd.SetVerts}[kind](cell_array)
    return pd


def still_texture(image: np.ndarray) -> vtkTexture:
    """A texture of `image` ((h, w, 3) uint8, row 0 on top), pixel for pixel (no interpolation)."""
    h, w, _ = image.shape
    data = vtkImageData()
    data.SetDimensions(w, h, 1)
    data.GetPointData().SetScalars(numpy_to_vtk(np.ascontiguousarray(image[::-1]).reshape(-1, 3), deep=True))
    texture = vtkTexture()
    texture.SetInputData(data)
    texture.InterpolateOff()
    return texture
