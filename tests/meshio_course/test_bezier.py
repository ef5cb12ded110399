"""meshio_course.bezier: the cubic Bernstein basis by hand, patches whose surface is known in closed
form (control points on a grid give S(u, v) = (u, v, u v)), the tessellation of a flat patch and
of two patches sharing an edge, wound along dS/dv x dS/du; and the patch file's reader."""
from __future__ import annotations

import numpy as np
import pytest

from meshio_course.bezier import bernstein, evaluate, read_patches, tessellate


def test_the_bernstein_basis_and_its_derivative_by_hand():
    b, db = bernstein([0.0, 0.5, 1.0])
    np.testing.assert_allclose(b, [[1, 0, 0, 0], [1 / 8, 3 / 8, 3 / 8, 1 / 8], [0, 0, 0, 1]], atol=1e-15)
    np.testing.assert_allclose(db, [[-3, 3, 0, 0], [-0.75, -0.75, 0.75, 0.75], [0, 0, -3, 3]], atol=1e-15)
    t = np.linspace(0, 1, 11)
    b, db = bernstein(t)
    np.testing.assert_allclose(b.sum(axis=1), 1.0, atol=1e-15)          # a partition of unity
    np.testing.assert_allclose(db.sum(axis=1), 0.0, atol=1e-14)


def _grid_patch(z=lambda i, j: 0.0, dx=0.0):
    """Control point 4i + j at (dx + i/3, j/3, z(i, j)): row i goes with u, column j with v."""
    return np.array([[dx + i / 3, j / 3, z(i, j)] for i in range(4) for j in range(4)])


def test_control_points_on_a_grid_give_the_bilinear_surface_u_v_uv():
    control = _grid_patch(lambda i, j: (i / 3) * (j / 3))
    u = np.array([0.0, 0.2, 0.5, 0.9, 1.0])
    v = np.array([0.3, 1.0, 0.0, 0.6, 0.25])
    s, su, sv = evaluate(control, u, v)
    np.testing.assert_allclose(s, np.stack([u, v, u * v], axis=1), atol=1e-15)
    np.testing.assert_allclose(su, np.stack([np.ones(5), np.zeros(5), v], axis=1), atol=1e-14)
    np.testing.assert_allclose(sv, np.stack([np.zeros(5), np.ones(5), u], axis=1), atol=1e-14)


def test_a_flat_patch_tessellates_to_its_grid_wound_along_dsdv_x_dsdu():
    control = _grid_patch()
    points, faces, exact, where = tessellate(control, np.arange(16)[None, :], 2)
    t = [0.0, 0.5, 1.0]
    np.testing.assert_allclose(points, [(u, v, 0.0) for v in t for u in t], atol=1e-15)    # u fastest
    assert faces.shape == (8, 3) and sorted(np.unique(faces)) == list(range(9))
    e = np.cross(points[faces[:, 1]] - points[faces[:, 0]], points[faces[:, 2]] - points[faces[:, 0]])
    # dS/dv x dS/du = (0, 1, 0) x (1, 0, 0) = (0, 0, -1); each triangle a quarter cell: |e| = 0.25
    np.testing.assert_allclose(e, np.tile([0.0, 0.0, -0.25], (8, 1)), atol=1e-15)
    np.testing.assert_allclose(exact, np.tile([0.0, 0.0, -1.0], (9, 1)), atol=1e-14)
    np.testing.assert_allclose(where, [(0, u, v) for v in t for u in t], atol=1e-15)


def test_two_patches_sharing_an_edge_share_its_points():
    control = np.vstack([_grid_patch(), _grid_patch(dx=1.0)])
    patches = np.array([np.arange(16), np.arange(16, 32)])
    points, faces, _, where = tessellate(control, patches, 2)
    assert len(points) == 9 + 9 - 3 and len(faces) == 16
    shared = np.flatnonzero(np.isclose(points[:, 0], 1.0))
    assert len(shared) == 3 and (where[shared, 0] == 0).all()          # kept from the first patch
    edges = np.sort(np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), axis=1)
    _, counts = np.unique(edges, axis=0, return_counts=True)
    assert counts.max() == 2                                             # one surface, no seam
    with pytest.raises(ValueError, match="steps must be >= 1"):
        tessellate(control, patches, 0)


def test_the_patch_file_is_read_with_its_comments_and_checked(tmp_path):
    path = tmp_path / "p.txt"
    body = "\n".join(f"{i} {i / 2} -{i}" for i in range(16))
    path.write_text(f"# a test patch\n16 1  # points, patches\n{body}\n" + " ".join(map(str, range(16))) + "\n")
    cp, patches = read_patches(path)
    assert cp.shape == (16, 3) and cp[3].tolist() == [3.0, 1.5, -3.0] and patches.tolist() == [list(range(16))]
    path.write_text(f"16 1\n{body}\n1 2 3\n")
    with pytest.raises(ValueError, match="expected 66 tokens for 16 points and 1 patches, found 53"):
        read_patches(path)
    path.write_text(f"16 1\n{body}\n" + " ".join(map(str, range(1, 17))) + "\n")
    with pytest.raises(ValueError, match="out of range 0..15"):
        read_patches(path)


def test_the_bundled_file_is_newells_teapot():
    cp, patches = read_patches()
    assert cp.shape == (306, 3) and patches.shape == (32, 16)            # Newell's 306 points, 32 patches
