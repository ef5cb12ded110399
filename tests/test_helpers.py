"""The test helpers themselves: the silhouette mask and the test sphere."""
from __future__ import annotations

import numpy as np

from tests.helpers import erode, uv_sphere


def test_erode_masks_the_silhouette_by_two_pixels():
    m = np.zeros((10, 10), bool)
    m[2:8, 2:8] = True
    e = erode(m, 2)
    assert e.sum() == 4 and e[4:6, 4:6].all()


def test_uv_sphere_is_closed_and_outward():
    s = uv_sphere(12, 6)
    p, f = s.points, s.faces
    vol = np.einsum("ij,ij->i", p[f[:, 0]], np.cross(p[f[:, 1]], p[f[:, 2]])).sum() / 6
    assert 0.8 * 4 / 3 * np.pi < vol < 4 / 3 * np.pi      # positive: outward winding
    edges = np.sort(np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]), axis=1)
    _, counts = np.unique(edges, axis=0, return_counts=True)
    assert np.all(counts == 2)
