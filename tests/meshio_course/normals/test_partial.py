"""The normals of a shared-out mesh: sums over shares, added up, give the NumPy normals' bits at
every point whose faces lie in one share, and differ in the last bits only at the others;
the scale from a sample's box is `scale_of`'s."""
from __future__ import annotations

import numpy as np
import pytest

from meshio_course.normals import _numpy
from meshio_course.normals.partial import add_in_order, corner_terms, from_sums, sample, scale_of_box, sums
from meshio_course.teapot import build_teapot


@pytest.fixture(scope="module")
def mesh():
    return build_teapot(8)


@pytest.mark.parametrize("block, cut", [(256, 3 * 256), (256, 700), (1 << 20, 900)])
def test_shares_sum_to_the_serial_bits_at_the_points_of_one_share(mesh, monkeypatch, block, cut):
    monkeypatch.setattr(_numpy, "_BLOCK", block)
    p, f = mesh.points, mesh.faces
    s = _numpy.scale_of(p)
    serial = _numpy.vertex_normals(p, f)
    total = sums(p, f[:cut], s, "angle", 0) + sums(p, f[cut:], s, "angle", cut)
    got = from_sums(total)[0]
    shared = np.intersect1d(f[:cut], f[cut:])
    alone = np.setdiff1d(np.arange(p.shape[0]), shared)
    np.testing.assert_array_equal(got[alone], serial[alone])
    np.testing.assert_allclose(got[shared], serial[shared], rtol=0, atol=1e-15)


def test_shares_cut_inside_a_block_differ_only_in_the_last_bits(mesh):
    p, f = mesh.points, mesh.faces
    s = _numpy.scale_of(p)
    cut = f.shape[0] // 2
    total = sums(p, f[:cut], s) + sums(p, f[cut:], s, "angle", cut)
    np.testing.assert_allclose(from_sums(total)[0], _numpy.vertex_normals(p, f), rtol=0, atol=1e-15)


@pytest.mark.parametrize("block, cut", [(256, 700), (1 << 20, 900)])
def test_corner_terms_of_shares_added_in_order_are_the_serial_bits(mesh, monkeypatch, block, cut):
    monkeypatch.setattr(_numpy, "_BLOCK", block)
    p, f = mesh.points, mesh.faces
    s = _numpy.scale_of(p)
    shared = np.intersect1d(f[:cut], f[cut:])
    want = np.zeros(p.shape[0], dtype=bool)
    want[shared] = True
    first = corner_terms(p, f[:cut], s, want, np.arange(cut))
    second = corner_terms(p, f[cut:], s, want, np.arange(cut, f.shape[0]))
    vertices, exact = add_in_order(*(np.concatenate([a, b]) for a, b in zip(first, second)))
    np.testing.assert_array_equal(vertices, shared)
    np.testing.assert_array_equal(exact, sums(p, f, s)[:, shared])


def test_from_sums_does_not_depend_on_the_layout(mesh):
    p, f = mesh.points, mesh.faces
    acc = sums(p, f, _numpy.scale_of(p))
    ids = np.arange(0, p.shape[0], 3)
    np.testing.assert_array_equal(from_sums(acc[:, ids])[0], from_sums(acc)[0][ids])


def test_scale_of_box_is_scale_of_the_sample(mesh):
    p = mesh.points * 1e-7
    q = p[::sample(p.shape[0])]
    assert scale_of_box(q.min(axis=0), q.max(axis=0)) == _numpy.scale_of(p)
    assert scale_of_box(np.full(3, np.inf), np.full(3, -np.inf)) == 1.0
