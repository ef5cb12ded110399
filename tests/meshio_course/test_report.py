"""`check_mesh`'s figures are the normals package's: a degenerate face by the normals' one rule
(`vertex_normals_report` counts the same faces), edges by its edge census (`edge_report`)."""
from __future__ import annotations

import numpy as np
import pytest

import meshio_course as mc
from meshio_course.normals import edge_report, face_status, vertex_normals_report
from meshio_course.normals.reports import NormalsReport
from meshio_course.report import check_mesh
from meshio_course.teapot import build_teapot
from tests import corpus


def _sliver() -> mc.CourseMesh:
    """A sliver of height 1e-13 beside a good triangle: zero area by the normals' relative rule
    (|e1 x e2| <= 1e-13 (|e1|^2 + |e2|^2)), not by a rule relative to the mesh's size."""
    points = [[0, 0, 0], [1, 0, 0], [0.5, 1e-13, 0], [0, 1, 0]]
    return mc.CourseMesh(points, [[0, 1, 2], [0, 1, 3]])


def _meshes() -> dict[str, mc.CourseMesh]:
    teapot = build_teapot(6)
    tetra = mc.CourseMesh(corpus.TETRA_POINTS, corpus.TETRA_FACES)
    fan = mc.CourseMesh([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [0, -1, 0]],
                        [[0, 1, 2], [0, 1, 3], [0, 1, 4], [0, 0, 2]])         # a fold and a repeat
    tiny = mc.CourseMesh(teapot.points * 1e-150, teapot.faces)
    return {"sliver": _sliver(), "teapot": teapot, "tetra": tetra, "fan": fan, "tiny": tiny}


def test_the_sliver_is_one_degenerate_face_for_check_mesh_as_for_the_normals():
    mesh = _sliver()
    assert vertex_normals_report(mesh.points, mesh.faces)[1].degenerate_faces == 1
    assert check_mesh(mesh)["zero_area_faces"] == 1


@pytest.mark.parametrize("name", sorted(_meshes()))
def test_check_mesh_counts_faces_and_edges_as_the_normals_do(name):
    mesh = _meshes()[name]
    report: NormalsReport = vertex_normals_report(mesh.points, mesh.faces)[1]
    edges = edge_report(mesh.points, mesh.faces)
    check = check_mesh(mesh)
    assert (check["zero_area_faces"], check["faces_repeating_an_index"]) == (
        report.degenerate_faces, report.repeated_index_faces)
    assert (check["boundary_edges"], check["non_manifold_edges"]) == (
        edges.boundary_edges, edges.nonmanifold_edges)
    np.testing.assert_array_equal(np.flatnonzero(face_status(mesh.points, mesh.faces)), report.skipped)
