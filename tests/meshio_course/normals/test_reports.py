"""meshio_course.normals.reports: the edge census counted by hand on small meshes (a tetrahedron,
one face flipped, an open pair, three faces on one edge), and what a NormalsReport says."""
from __future__ import annotations

import numpy as np
import pytest

from meshio_course.normals.reports import EdgeReport, NormalsReport, OrientReport, edge_census

TETRA = np.array([[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]])      # consistently wound


@pytest.mark.parametrize("faces, expect", [
    (TETRA, EdgeReport(0, 6, 0, 0)),
    (np.vstack([TETRA[:3], TETRA[3:, ::-1]]), EdgeReport(0, 6, 0, 3)),          # its three edges disagree
    (np.array([[0, 1, 2]]), EdgeReport(3, 0, 0, 0)),
    (np.array([[0, 1, 2], [2, 1, 3]]), EdgeReport(4, 1, 0, 0)),                  # 1-2 one way, then back
    (np.array([[0, 1, 2], [1, 2, 3]]), EdgeReport(4, 1, 0, 1)),                  # 1-2 the same way twice
    (np.array([[0, 1, 2], [1, 0, 3], [0, 1, 4]]), EdgeReport(6, 0, 1, 0)),       # three faces on 0-1
    (np.array([[0, 1, 2], [2, 2, 3], [3, 0, 3], [1, 1, 1]]), EdgeReport(3, 0, 0, 0)),     # repeated indices left out
    (np.array([[0, 0, 1]]), EdgeReport(0, 0, 0, 0)),
])
def test_the_edge_census_by_hand(faces, expect):
    assert edge_census(faces.astype(np.int64), 5) == expect


def test_a_clean_report_is_ok_and_says_nothing():
    r = NormalsReport("angle", 4, 4, boundary_edges=3)            # an open surface is no problem
    assert r.ok and r.lines() == []


def test_each_finding_has_its_line_and_makes_the_report_not_ok():
    findings = {"degenerate_faces": (2, "2 zero-area face(s) skipped"),
                "repeated_index_faces": (1, "1 face(s) with a repeated index skipped"),
                "isolated": (np.array([4, 7]), "2 vertex(es) touched by no valid face"),
                "cancelled": (np.array([3]), "1 vertex normal(s) cancelled"),
                "inconsistent_edges": (5, "5 edge(s) between oppositely wound faces"),
                "nonmanifold_edges": (1, "1 non-manifold edge(s)")}
    for name, (value, words) in findings.items():
        r = NormalsReport("max", 8, 6, **{name: value})
        assert not r.ok, name
        (line,) = r.lines()
        assert line.startswith(words), (name, line)
    everything = NormalsReport("max", 8, 6, **{k: v for k, (v, _) in findings.items()})
    assert [line[:12] for line in everything.lines()] == [w[:12] for _, w in findings.values()]


def test_an_orient_report_counts_its_flipped_faces():
    assert OrientReport(np.array([2, 5, 9]), 1, 1, 0, 0, 0).n_flipped == 3
