"""meshio_course.surfaces.grids: the subdivided tetrahedron (Angel's sphere) is a closed,
outward-wound unit sphere at every level."""
from __future__ import annotations

import numpy as np
import pytest

from meshio_course.surfaces import SubdividedSphere


@pytest.mark.slow
@pytest.mark.parametrize("level", range(0, 9))
def test_the_subdivided_tetrahedron_is_a_closed_outward_sphere(level):
    p, f = SubdividedSphere().tessellate(level)
    assert len(f) == 4 * 4 ** level and len(p) == 2 * 4 ** level + 2       # Euler: V = F/2 + 2
    np.testing.assert_allclose(np.linalg.norm(p, axis=1), 1.0, atol=1e-12)
    fn = np.cross(p[f[:, 1]] - p[f[:, 0]], p[f[:, 2]] - p[f[:, 0]])
    assert (np.einsum("ij,ij->i", fn, p[f].mean(axis=1)) > 0).all()
    edges = np.sort(np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]), axis=1)
    _, counts = np.unique(edges, axis=0, return_counts=True)
    assert (counts == 2).all()
    if level == 0:         # Angel's tetrahedron: (0, 0, 1) and three points at z = -1/3
        assert sorted(np.round(p[:, 2], 6)) == [-0.333333] * 3 + [1.0]
