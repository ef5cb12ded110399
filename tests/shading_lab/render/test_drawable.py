"""shading_lab.render.drawable: what `DrawableMesh` hands VTK, read back from its vtkPolyData: the
faces as cells, each face's normal, normals pre-scaled so that the inverse transpose of M
makes them unit, world copies of points and normals, and Gouraud colours worked out by hand
for a diffuse-only state."""
from __future__ import annotations

import math

import numpy as np
import pytest
from vtkmodules.util.numpy_support import vtk_to_numpy

from shading_lab.core.state import ShadingState
from shading_lab.render.drawable import DrawableMesh

# two faces at a right angle along A B: A (0,0,0), B (1,0,0), C (0,2,0), D (0,0,1); ABC faces +z, BAD +y
POINTS = np.array([[0.0, 0, 0], [1.0, 0, 0], [0.0, 2, 0], [0.0, 0, 1]])
FACES = np.array([[0, 1, 2], [1, 0, 3]])
T = math.radians(60.0)
NORMALS = np.array([[0.0, 0, 1], [0.0, math.sin(T), math.cos(T)], [0.0, 1, 0], [0.0, 0, -1]])
M = np.array([[2.0, 0, 0, 1], [0, 0.5, 0, 0], [0, 0, 4.0, -1], [0, 0, 0, 1]])


def test_the_faces_become_the_polydatas_cells_and_flat_gets_each_faces_normal():
    d = DrawableMesh(POINTS, FACES, NORMALS)
    assert d.poly.GetNumberOfCells() == 0
    d.ensure_cells()
    for poly in (d.poly, d.gpoly):
        assert poly.GetNumberOfCells() == 2
        assert [[poly.GetCell(k).GetPointId(i) for i in range(3)] for k in range(2)] == FACES.tolist()
    d.ensure_cell_normals()
    np.testing.assert_allclose(vtk_to_numpy(d.poly.GetCellData().GetNormals()), [[0, 0, 1], [0, 1, 0]], atol=1e-15)
    np.testing.assert_array_equal(vtk_to_numpy(d.poly.GetPoints().GetData()), POINTS)


def test_placed_normals_come_out_unit_under_vtks_normal_matrix():
    d = DrawableMesh(POINTS, FACES, NORMALS)
    d.place(M)
    scaled = vtk_to_numpy(d.poly.GetPointData().GetNormals())
    assert scaled.dtype == np.float32
    mapped = scaled.astype(np.float64) @ np.linalg.inv(M[:3, :3])     # rows: (inv(L)^T n)^T = n^T inv(L)
    np.testing.assert_allclose(np.linalg.norm(mapped, axis=1), 1.0, atol=1e-6)
    np.testing.assert_allclose(np.cross(scaled, NORMALS), 0.0, atol=1e-6)      # only their lengths change


def test_world_copies_follow_the_model_matrix():
    d = DrawableMesh(POINTS, FACES, NORMALS)
    with pytest.raises(AssertionError, match="place"):
        d.world()
    d.place(M)
    points, normals = d.world()
    np.testing.assert_allclose(points, [[1, 0, -1], [3, 0, -1], [1, 1, -1], [1, 0, 3]], atol=1e-15)
    # the normal (0, sin 60, cos 60) under diag(2, 0.5, 4)'s inverse transpose: (0, 2 sin 60, cos 60 / 4)
    tilted = np.array([0.0, 2 * math.sin(T), math.cos(T) / 4])
    np.testing.assert_allclose(normals[1], tilted / np.linalg.norm(tilted), atol=1e-12)
    d.place(np.eye(4))                                                   # a new matrix: new copies
    np.testing.assert_allclose(d.world()[0], POINTS, atol=1e-15)


def test_gouraud_colours_are_the_formula_at_each_vertex_clamped_and_rounded():
    d = DrawableMesh(POINTS, FACES, NORMALS)
    d.place(np.eye(4))
    # diffuse only, white, Ld 0.5 from +z: colour = 0.5 n.l
    state = ShadingState(ka=0.0, kd=1.0, ks=0.0, color=(1.0, 1.0, 1.0),
                         lights=[{"position": (0.0, 0.0, 1.0), "positional": False, "la": (0, 0, 0),
                                  "ld": (0.5, 0.5, 0.5)}])
    eye = np.array([0.0, 0.0, 5.0])
    d.paint_gouraud(state, eye)
    rgb = vtk_to_numpy(d.gpoly.GetPointData().GetScalars())
    assert rgb.dtype == np.uint8
    # n.l = 1, cos 60 = 0.5, 0, -1: 0.5 * 255 = 127.5 -> 128; 63.75 -> 64; 0; 0
    np.testing.assert_array_equal(rgb[:, 0], [128, 64, 0, 0])
    assert (rgb == rgb[:, :1]).all() and d.eye_used is eye
    bright = ShadingState(ka=1.0, kd=1.0, ks=0.0, color=(1.0, 1.0, 1.0),
                          lights=[{"position": (0.0, 0.0, 1.0), "positional": False, "la": (1, 1, 1), "ld": (1, 1, 1)}])
    d.paint_gouraud(bright, eye)
    # vertex 0: 1 + 1 = 2, clamped to 1; vertex 3 faces away: the ambient 1 alone
    np.testing.assert_array_equal(vtk_to_numpy(d.gpoly.GetPointData().GetScalars())[[0, 3]], 255)
