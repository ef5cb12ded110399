"""meshio_course.report: the HW#21 lines for a box worked out by hand, and `check_mesh`'s figures on
a tetrahedron with known defects added (an unused vertex, a repeated index, a zero-area face
folding an edge three ways, flipped faces), with the problems and the winding warning they give.

`check_mesh`'s figures are the normals package's: a degenerate face by the normals' one rule
(`vertex_normals_report` counts the same faces), edges by its edge census (`edge_report`)."""
from __future__ import annotations

import numpy as np
import pytest

import meshio_course as mc
from meshio_course.mesh import CourseMesh
from meshio_course.normals import edge_report, face_status, vertex_normals_report
from meshio_course.normals.reports import NormalsReport
from meshio_course.report import check_mesh, problems, report_dict, report_lines, winding_warning
from meshio_course.teapot import build_teapot
from tests import corpus

# a regular tetrahedron, each face wound outward (worked by hand: (e1 x e2) . centroid > 0)
TETRA = np.array([[1.0, 1, 1], [1.0, -1, -1], [-1.0, 1, -1], [-1.0, -1, 1]])
OUTWARD = np.array([[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]])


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



def test_the_hw21_lines_by_hand():
    points = np.array([[-1.0, 0.0, 0.5], [3.0, 2.0, -0.5], [0.0, 1.0, 0.0], [1.0, 1.0 / 3.0, 0.0]])
    mesh = CourseMesh(points, np.array([[0, 1, 2], [1, 2, 3]]))
    assert report_lines(mesh) == ["Center: (1, 1, 0)", "Box length in x-direction: 4",
                                  "Box length in y-direction: 2", "Box length in z-direction: 1"]
    mesh = CourseMesh(points / 3.0, mesh.faces)
    assert report_lines(mesh)[0] == "Center: (0.333333, 0.333333, 0)"
    assert report_dict(mesh) == {"center": pytest.approx([1 / 3, 1 / 3, 0.0]), "lengths": pytest.approx([4 / 3,
                                 2 / 3, 1 / 3]), "n_points": 4, "n_faces": 2}


def test_a_closed_outward_tetrahedron_has_nothing_to_report():
    steps = []
    check = check_mesh(CourseMesh(TETRA, OUTWARD, TETRA), progress=lambda done, total: steps.append((done, total)))
    assert check == {"n_points": 4, "n_faces": 4, "index_base": 0, "normals_given": True,
                     "faces_repeating_an_index": 0, "zero_area_faces": 0, "unused_vertices": 0,
                     "boundary_edges": 0, "non_manifold_edges": 0, "faces_wound_against_normals": 0.0}
    assert problems(check) == [] and winding_warning(check) is None
    assert steps == [(1, 4), (2, 4), (3, 4), (4, 4)]


def test_each_added_defect_is_counted_once():
    points = np.vstack([TETRA, [[1.0, 0.0, 0.0], [9.0, 9.0, 9.0]]])     # 4: midpoint of 0 and 1; 5: unused
    faces = np.vstack([OUTWARD, [[0, 4, 1], [2, 2, 3]]])                 # zero area; a repeated index
    normals = np.vstack([TETRA, [[1.0, 0, 0], [0, 0, 1.0]]])
    check = check_mesh(CourseMesh(points, faces, normals))
    # edge 0-1 now has three faces; 0-4 and 4-1 one each; the repeated face adds no edge
    assert {k: check[k] for k in ("faces_repeating_an_index", "zero_area_faces", "unused_vertices",
                                  "boundary_edges", "non_manifold_edges")} == {
        "faces_repeating_an_index": 1, "zero_area_faces": 1, "unused_vertices": 1,
        "boundary_edges": 2, "non_manifold_edges": 1}
    assert check["faces_wound_against_normals"] == 0.0
    assert problems(check) == ["non-manifold edges"]
    faces[3] = faces[3, ::-1]
    check = check_mesh(CourseMesh(points, faces, normals))
    assert check["faces_wound_against_normals"] == 0.25                 # one of the four faces with a normal


@pytest.mark.parametrize("flipped, share", [(1, 0.25), (2, 0.5), (3, 0.75)])
def test_faces_wound_against_the_normals_are_a_share_and_most_of_them_warn(flipped, share):
    faces = OUTWARD.copy()
    faces[:flipped] = faces[:flipped, ::-1]
    check = check_mesh(CourseMesh(TETRA, faces, TETRA))
    assert check["faces_wound_against_normals"] == share
    assert check["boundary_edges"] == 0                                   # flipping keeps the edges
    assert problems(check) == ["faces wound against the given normals"]
    warning = winding_warning(check)
    assert (warning is None) if share <= 0.5 else warning.startswith("faces wound against normals: 75.0%")


def test_without_given_normals_the_winding_is_not_judged():
    check = check_mesh(CourseMesh(TETRA, OUTWARD[:, ::-1]))
    assert check["normals_given"] is False and check["faces_wound_against_normals"] is None
    assert problems(check) == [] and winding_warning(check) is None
