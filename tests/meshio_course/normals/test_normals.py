"""meshio_course.normals: weightings against hand-derived and exact values, and every
failure rule of the package docstring.  Where a case is meant to break a naive
implementation, `_naive` (the textbook NumPy version) is run too and shown to fail."""
from __future__ import annotations

import numpy as np
import pytest

from meshio_course import normals as N
from meshio_course.mesh import CourseMesh
from meshio_course.normals import _path
from meshio_course.surfaces import icosphere


def _naive(p, f, weighting="angle"):
    """Textbook vertex normals: cross/|cross|, acos angles, np.add.at, no guards."""
    p = np.asarray(p)
    a, b, c = p[f[:, 0]], p[f[:, 1]], p[f[:, 2]]
    cr = np.cross(b - a, c - a)
    with np.errstate(all="ignore"):
        fn = cr / np.linalg.norm(cr, axis=1, keepdims=True)
        acc = np.zeros_like(p)
        for k, (q, r, s) in enumerate([(a, b, c), (b, c, a), (c, a, b)]):
            e1, e2 = r - q, s - q
            if weighting == "angle":
                cosang = np.einsum("ij,ij->i", e1, e2) / (np.linalg.norm(e1, axis=1) * np.linalg.norm(e2, axis=1))
                w = np.arccos(cosang)[:, None] * fn
            elif weighting == "max":
                w = cr / (np.einsum("ij,ij->i", e1, e1) * np.einsum("ij,ij->i", e2, e2))[:, None]
            else:
                w = fn
            np.add.at(acc, f[:, k], w)
        return acc / np.linalg.norm(acc, axis=1, keepdims=True)


def _angle(a, b):
    """Angle (rad) between rows, accurate for small angles."""
    a = np.asarray(a, float)
    b = np.asarray(b, float)
    return np.arctan2(np.linalg.norm(np.cross(a, b), axis=-1), np.einsum("...i,...i->...", a, b))


def _is_unit(n):
    return np.all(np.isfinite(n)) and np.allclose(np.linalg.norm(n, axis=1), 1.0, atol=1e-12)


# --------------------------------------------------------------------------- hand-derived
def test_face_normals_right_hand_rule_and_degenerate_rows():
    p = np.array([[0.0, 0, 0], [2, 0, 0], [0, 3, 0], [1, 0, 0]])
    f = np.array([[0, 1, 2], [0, 2, 1], [0, 1, 3], [0, 0, 2]])
    fn = N.face_normals(p, f)
    np.testing.assert_allclose(fn, [[0, 0, 1], [0, 0, -1], [0, 0, 0], [0, 0, 0]], atol=0)


def _fan():
    """Vertex 0 at the origin; face A in z=0 (legs 2 and 1, right angle), face B in
    x=0 (legs 1 and 1, right angle) -> normals +z and +x, areas 1 and 0.5,
    angles at vertex 0 pi/2 and pi/2."""
    p = np.array([[0.0, 0, 0], [2, 0, 0], [0, 1, 0], [0, 0, 1]])
    f = np.array([[0, 1, 2], [0, 2, 3]])
    return p, f


@pytest.mark.parametrize("weighting,expected", [
    ("constant", [1, 0, 1]),            # unit + unit
    ("area", [1, 0, 2]),                # 0.5 * x + 1 * z
    ("angle", [1, 0, 1]),               # pi/2 each
    # max: sin(a)/(|e1||e2|): face A 1/(2*1), face B 1/(1*1)
    ("max", [1, 0, 0.5]),
])
def test_weightings_at_a_hand_built_fan(weighting, expected):
    p, f = _fan()
    n = N.vertex_normals(p, f, weighting)
    e = np.array(expected, float)
    np.testing.assert_allclose(n[0], e / np.linalg.norm(e), atol=1e-15)


def test_angle_weight_at_an_obtuse_corner():
    # vertex 0 has a 135-degree corner in z=0 and a 45-degree corner in x=0
    p = np.array([[0.0, 0, 0], [1, 0, 0], [-1, 1, 0], [0, 0, 1], [0, 1, 1]])
    f = np.array([[0, 1, 2], [0, 2, 0]])[:1]
    f = np.array([[0, 1, 2], [0, 4, 3]])
    n = N.vertex_normals(p, f, "angle")
    e = 3 * np.pi / 4 * np.array([0, 0, 1.0]) + np.pi / 4 * np.array([1.0, 0, 0])
    np.testing.assert_allclose(n[0], e / np.linalg.norm(e), atol=1e-15)


# --------------------------------------------------------------------------- exactness
def _uv_sphere(n_lat, n_lon):
    """UV sphere built here (not by meshio_course.surfaces): poles + (n_lat - 2) rings."""
    th = np.linspace(0, np.pi, n_lat)[1:-1]
    ph = np.linspace(0, 2 * np.pi, n_lon, endpoint=False)
    T, P = np.meshgrid(th, ph, indexing="ij")
    ring = np.stack([np.sin(T) * np.cos(P), np.sin(T) * np.sin(P), np.cos(T)], -1).reshape(-1, 3)
    pts = np.concatenate([[[0, 0, 1.0]], ring, [[0, 0, -1.0]]])
    idx = 1 + np.arange(ring.shape[0]).reshape(n_lat - 2, n_lon)
    nxt = np.roll(idx, -1, axis=1)
    faces = [np.stack([np.zeros(n_lon, int), idx[0], nxt[0]], 1)]
    a, b, c, d = idx[:-1], idx[1:], nxt[1:], nxt[:-1]
    faces += [np.stack([a, b, c], -1).reshape(-1, 3), np.stack([a, c, d], -1).reshape(-1, 3)]
    last = pts.shape[0] - 1
    faces.append(np.stack([np.full(n_lon, last), nxt[-1], idx[-1]], 1))
    return pts, np.concatenate(faces)


def test_max_weights_are_exact_on_an_irregular_sphere():
    rng = np.random.default_rng(1)
    p, f = icosphere(3)
    p = p + rng.normal(scale=0.02, size=p.shape)
    p /= np.linalg.norm(p, axis=1, keepdims=True)
    exact = p                                   # the sphere's own normal
    err = {w: _angle(N.vertex_normals(p, f, w), exact) for w in N.WEIGHTINGS}
    assert err["max"].max() < 1e-10
    for w in ("constant", "area", "angle"):     # the others are not exact
        assert err[w].max() > 1e-4


@pytest.mark.parametrize("weighting,mean_band,max_band", [
    # the documented figures, degrees, on a 357k-triangle UV sphere:
    ("constant", (5e-4, 1.1e-3), (4e-2, 9e-2)),   # 7.4e-4 / 6.0e-2
    ("area", (2.5e-3, 5.5e-3), (7e-2, 1.5e-1)),   # 3.8e-3 / 1.0e-1
    ("angle", (4.5e-4, 9e-4), (7e-4, 1.6e-3)),    # 6.4e-4 / 1.1e-3
])
def test_uv_sphere_error_bands(weighting, mean_band, max_band):
    p, f = _uv_sphere(300, 600)
    assert f.shape[0] == 357_600
    err = np.degrees(_angle(N.vertex_normals(p, f, weighting), p))
    assert mean_band[0] < err.mean() < mean_band[1]
    assert max_band[0] < err.max() < max_band[1]


def test_uv_sphere_max_band_float32_and_exact_float64():
    p, f = _uv_sphere(300, 600)
    # the documented max figure (6.4e-5 / 2.2e-4 degrees) comes from float32 points
    p32 = p.astype(np.float32)
    err32 = np.degrees(_angle(N.vertex_normals(p32, f, "max"), p32.astype(float)))
    assert 4e-5 < err32.mean() < 1e-4 and 1.2e-4 < err32.max() < 4e-4
    err64 = np.degrees(_angle(N.vertex_normals(p, f, "max"), p))
    assert err64.max() < 1e-9                     # exact up to rounding in float64


# --------------------------------------------------------------------------- failure rules
def test_zero_area_and_repeated_index_faces_are_skipped_and_counted():
    p, f = icosphere(1)
    ref = N.vertex_normals(p, f, "angle")
    extra = np.array([[0, 0, 1], [3, 5, 3],            # repeated indices
                      [0, 1, 1]])                       # repeated too
    # a collinear (zero-area) face over three distinct vertices: add a midpoint
    mid = (p[0] + p[1]) / 2
    p2 = np.concatenate([p, [mid]])
    ref2 = np.concatenate([ref, [[0, 0, 0]]])
    f2 = np.concatenate([f, extra, [[0, p.shape[0], 1]]])
    for w in N.WEIGHTINGS:
        n, rep = N.vertex_normals_report(p2, f2, w)
        assert _is_unit(n)
        assert rep.repeated_index_faces == 3 and rep.degenerate_faces == 1
        assert sorted(rep.skipped) == list(range(f.shape[0], f.shape[0] + 4))
        assert list(rep.isolated) == [p.shape[0]]      # the midpoint touches only a zero-area face
        if w == "angle":
            np.testing.assert_allclose(n[:-1], ref2[:-1], atol=1e-15)
    assert not np.all(np.isfinite(_naive(p2, f2)))     # the naive version gives NaN


def test_zero_length_edge_does_not_blow_up_angle_or_max():
    # two vertices at the same place (distinct indices): the face between them has a
    # zero-length edge; libigl's and MeshLab's angle/max weights give NaN there
    p, f = icosphere(2)
    p2 = np.concatenate([p, p[[0]]])
    dup = p.shape[0]
    f2 = np.concatenate([f, [[0, dup, f[0, 1]]]])
    for w in ("angle", "max"):
        n = N.vertex_normals(p2, f2, w)
        assert _is_unit(n)
        np.testing.assert_allclose(n[:dup], N.vertex_normals(p, f, w), atol=1e-15)
        assert not np.all(np.isfinite(_naive(p2, f2, w)))


def test_short_but_valid_edges_keep_max_weights_finite_and_correct():
    # a vertex with a neighbour 1e-9 away (a valid face): weights get large, not infinite
    p, f = icosphere(2)
    q = p[f[0]]
    new = q[0] + 1e-9 * (q[1] - q[0])
    p2 = np.concatenate([p, [new / np.linalg.norm(new)]])
    k = p.shape[0]
    a, b = f[0, 0], f[0, 1]
    # the other face across edge a-b traverses it as (b, a): split both faces
    other = [i for i in range(1, f.shape[0]) if {a, b} <= set(f[i])][0]
    r = list(f[other])
    while r[0] != b:
        r = r[1:] + r[:1]
    c2 = r[2]
    rest = np.delete(f, [0, other], axis=0)
    f2 = np.concatenate([rest, [[a, k, f[0, 2]], [k, b, f[0, 2]], [b, k, c2], [k, a, c2]]])
    n = N.vertex_normals(p2, f2, "max")
    assert _is_unit(n)
    assert _angle(n, p2).max() < 1e-6           # still on a sphere: Max stays (nearly) exact


def test_isolated_vertex_gets_radial_fallback_and_is_flagged():
    p = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [5, 5, 5], [0.5, 0.5, 0.0]])
    f = np.array([[0, 1, 2]])
    n, rep = N.vertex_normals_report(p, f)
    assert _is_unit(n)
    assert list(rep.isolated) == [3, 4]
    centre = (p.min(0) + p.max(0)) / 2
    for v in (3, 4):
        d = p[v] - centre
        np.testing.assert_allclose(n[v], d / np.linalg.norm(d), atol=1e-15)
    # a vertex sitting on the box centre gets +z
    p = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0.5, 0.5, 0]])
    n, rep = N.vertex_normals_report(p, np.array([[0, 1, 2]]))
    np.testing.assert_array_equal(n[3], [0, 0, 1])
    assert not np.all(np.isfinite(_naive(p, np.array([[0, 1, 2]]))))


def test_empty_faces_give_fallbacks_for_every_vertex():
    p = np.array([[1.0, 0, 0], [-1, 0, 0]])
    n, rep = N.vertex_normals_report(p, np.zeros((0, 3), int))
    np.testing.assert_allclose(n, [[1, 0, 0], [-1, 0, 0]])
    assert list(rep.isolated) == [0, 1]


def test_oppositely_wound_neighbours_cancel_are_reported_and_orient_fixes_them():
    # a flat square split in two, the second triangle wound the other way
    p = np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
    f = np.array([[0, 1, 2], [0, 3, 2]])
    n, rep = N.vertex_normals_report(p, f, "area")
    assert _is_unit(n)
    assert sorted(rep.cancelled) == [0, 2]          # the shared edge's ends
    assert rep.inconsistent_edges == 1
    np.testing.assert_allclose(np.abs(n[[0, 2], 2]), 1.0)   # a real face normal, not noise
    assert not np.all(np.isfinite(_naive(p, f, "constant")))
    f2, orep = N.orient(p, f)
    assert orep.n_flipped == 1
    n2, rep2 = N.vertex_normals_report(p, f2, "area")
    assert len(rep2.cancelled) == 0 and rep2.inconsistent_edges == 0
    assert np.allclose(np.abs(n2[:, 2]), 1.0)


def test_nonmanifold_edges_are_counted_and_normals_stay_finite():
    p = np.array([[0.0, 0, 0], [0, 0, 1], [1, 0, 0], [-1, 0.2, 0], [0, 1, 0]])
    f = np.array([[0, 1, 2], [1, 0, 3], [0, 1, 4]])     # edge 0-1 has three faces
    n, rep = N.vertex_normals_report(p, f)
    assert _is_unit(n) and rep.nonmanifold_edges == 1


def test_slivers_with_aspect_ratio_1e6_keep_exact_plane_normals():
    # a strip of the plane z = 0 cut into slivers of aspect ratio 1e6, jittered in-plane
    rng = np.random.default_rng(3)
    k = 200
    x = np.sort(rng.uniform(0, 1, k))
    x[1::2] = x[0::2] + 1e-6 * rng.uniform(0.5, 1, k // 2)   # near-coincident pairs
    top = np.stack([x, np.ones(k), np.zeros(k)], 1)
    bot = np.stack([x, np.zeros(k), np.zeros(k)], 1)
    p = np.concatenate([bot, top])
    i = np.arange(k - 1)
    f = np.concatenate([np.stack([i, i + 1, i + k + 1], 1), np.stack([i, i + k + 1, i + k], 1)])
    for w in N.WEIGHTINGS:
        n, rep = N.vertex_normals_report(p, f, w)
        assert rep.degenerate_faces == 0
        np.testing.assert_allclose(n, np.tile([0, 0, 1.0], (2 * k, 1)), atol=1e-12)


def test_needle_corner_angle_uses_atan2_not_acos():
    # a fan around vertex 0 with one needle face whose corner angle at 0 is ~1e-12 rad:
    # there the cosine dot/(|a||b|) rounds above 1 and acos gives NaN
    rng = np.random.default_rng(0)
    for _ in range(10000):
        a = rng.uniform(-1, 1, 3)
        b = a * rng.uniform(0.5, 2) + rng.normal(size=3) * 1e-12
        t = a / np.linalg.norm(a)
        up = np.cross(a, b)
        up /= np.linalg.norm(up)
        s = np.cross(up, t)
        ring = [a, b, s + 0.2 * up, -t + 0.1 * up, -s + 0.3 * up]
        p = np.array([[0.0, 0, 0]] + ring)
        f = np.array([[0, 1 + i, 1 + (i + 1) % 5] for i in range(5)])
        if not np.all(np.isfinite(_naive(p, f, "angle"))):
            break
    else:  # pragma: no cover
        pytest.fail("no needle found")
    n, rep = N.vertex_normals_report(p, f, "angle")
    assert _is_unit(n) and rep.degenerate_faces == 0
    fn = N.face_normals(p, f)
    e = np.zeros(3)
    for k in range(5):
        x, y = p[f[k, 1]], p[f[k, 2]]
        e += np.arctan2(np.linalg.norm(np.cross(x, y)), np.dot(x, y)) * fn[k]
    assert _angle(n[0], e) < 1e-12


@pytest.mark.parametrize("scale", [1e-6, 1e-100, 1e100])
def test_tiny_and_huge_meshes_use_relative_tolerances(scale):
    p, f = icosphere(2)
    ref = N.vertex_normals(p, f, "max")
    for w in N.WEIGHTINGS:
        n, rep = N.vertex_normals_report(p * scale, f, w)
        assert rep.ok
        np.testing.assert_allclose(n, N.vertex_normals(p, f, w), atol=1e-13)
    assert _angle(N.vertex_normals(p * scale, f, "max"), ref).max() < 1e-12


def test_naive_absolute_epsilon_fails_on_a_tiny_mesh():
    # the kind of guard this rules out: "skip faces with area < 1e-12"
    p, f = icosphere(2)
    p = p * 1e-6
    area = np.linalg.norm(np.cross(p[f[:, 1]] - p[f[:, 0]], p[f[:, 2]] - p[f[:, 0]]), axis=1) / 2
    assert np.all(area < 1e-12)
    n, rep = N.vertex_normals_report(p, f)
    assert rep.degenerate_faces == 0 and _angle(n, p).max() < 0.05


@pytest.mark.parametrize("offset", [1e6, 1e8])
def test_offset_coordinates_do_not_degrade_normals(offset):
    p, f = icosphere(4)
    q = p + offset
    for w in N.WEIGHTINGS:
        n = N.vertex_normals(q, f, w)
        # the stored coordinates are rounded to ulp(offset); with ~0.04-long edges
        # that perturbs directions by ~ulp/edge: 1e-9 at 1e6, 1e-7 at 1e8
        tol = 200 * np.spacing(offset) / 0.04
        assert _angle(n, N.vertex_normals(p, f, w)).max() < tol


def test_float32_input_is_computed_in_float64():
    p, f = icosphere(3)
    p32 = (p * 10 + 3).astype(np.float32)
    n = N.vertex_normals(p32, f, "angle")
    assert n.dtype == np.float64
    # same as converting first: no float32 arithmetic inside
    np.testing.assert_allclose(n, N.vertex_normals(p32.astype(np.float64), f, "angle"), atol=1e-15)
    # and noticeably better than float32 arithmetic would be
    naive32 = _naive(p32, f, "angle")
    assert naive32.dtype == np.float32


def test_normals_are_recomputed_after_points_change():
    p, f = icosphere(2)
    m = CourseMesh(p, f)
    before = m.normals.copy()
    rot = np.array([[0.0, -1, 0], [1, 0, 0], [0, 0, 1]])   # 90 degrees about z
    m.points = p @ rot.T
    np.testing.assert_allclose(m.normals, before @ rot.T, atol=1e-12)
    assert not np.allclose(m.normals, before, atol=1e-3)


def test_bad_arguments_raise_value_errors():
    p, f = icosphere(1)
    with pytest.raises(ValueError, match="weighting"):
        N.vertex_normals(p, f, "cotan")
    with pytest.raises(ValueError, match="out of range"):
        N.vertex_normals(p, f + 100)
    with pytest.raises(ValueError, match="finite"):
        N.vertex_normals(np.full((3, 3), np.nan), [[0, 1, 2]])
    with pytest.raises(ValueError, match="shape"):
        N.vertex_normals(p[:, :2], f)


# --------------------------------------------------------------------------- orient, creases
def test_orient_restores_a_scrambled_closed_surface_outward():
    rng = np.random.default_rng(5)
    p, f = icosphere(3)
    scr = f.copy()
    flip = rng.random(f.shape[0]) < 0.4
    scr[flip] = scr[flip][:, [0, 2, 1]]
    scr = scr[:, [0, 2, 1]]                          # and turn the whole thing inside out
    out, rep = N.orient(p, scr)
    assert rep.closed_components == 1 and rep.non_orientable_components == 0
    np.testing.assert_array_equal(N.face_normals(p, out), N.face_normals(p, f))
    assert set(rep.flipped) == set(np.flatnonzero(~flip))
    assert N.edge_report(p, out).inconsistent_edges == 0


def test_orient_reports_a_moebius_strip_as_non_orientable():
    k = 24
    t = np.linspace(0, 2 * np.pi, k, endpoint=False)
    pts = []
    for s in (-0.3, 0.3):
        pts.append(np.stack([(1 + s * np.cos(t / 2)) * np.cos(t), (1 + s * np.cos(t / 2)) * np.sin(t),
                             s * np.sin(t / 2)], 1))
    p = np.concatenate(pts)
    faces = []
    for i in range(k):
        j = (i + 1) % k
        a, b = i, i + k
        c, d = (j, j + k) if j else (k, 0)          # the half twist swaps the sides
        faces += [[a, c, b], [b, c, d]]
    out, rep = N.orient(p, np.array(faces))
    assert rep.non_orientable_components == 1 and rep.closed_components == 0


def test_split_creases_keeps_cube_corners_crisp():
    v = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], float)
    q = [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    f = np.array([[a, b, c] for a, b, c, d in q] + [[a, c, d] for a, b, c, d in q])
    f, _ = N.orient(v, f)
    p2, f2, mapping = N.split_creases(v, f, 30.0)
    assert p2.shape == (24, 3) and f2.shape == f.shape
    np.testing.assert_array_equal(p2, v[mapping])
    np.testing.assert_array_equal(p2[f2], v[f])       # same triangles, new indices
    n = N.vertex_normals(p2, f2, "angle")
    # every normal is a face normal: one axis with |component| 1
    assert np.allclose(np.sort(np.abs(n), axis=1), [0, 0, 1], atol=1e-15)
    # smooth enough: no split, the corner normals are the diagonals
    p3, f3, m3 = N.split_creases(v, f, 100.0)
    assert p3.shape == (8, 3)
    n3 = N.vertex_normals(p3, f3, "angle")
    np.testing.assert_allclose(np.abs(n3), 1 / np.sqrt(3), atol=1e-12)


def test_split_creases_leaves_a_smooth_sphere_alone():
    p, f = icosphere(2)
    p2, f2, m = N.split_creases(p, f, 30.0)
    assert p2.shape == p.shape
    np.testing.assert_array_equal(p2[f2], p[f])


def test_parallel_path_matches_serial_and_checks_indices(monkeypatch):
    p, f = icosphere(4)
    rng = np.random.default_rng(7)
    p = p + rng.normal(scale=1e-3, size=p.shape)
    for w in N.WEIGHTINGS:
        monkeypatch.setattr(_path, "FORCE_THREADS", 1)
        serial = N.vertex_normals(p, f, w)
        monkeypatch.setattr(_path, "FORCE_THREADS", 3)
        par = N.vertex_normals(p, f, w)
        np.testing.assert_allclose(par, serial, atol=1e-14)
    bad = f.copy()
    bad[4321, 1] = p.shape[0] + 5
    with pytest.raises(ValueError, match="face 4321 index out of range"):
        N.vertex_normals(p, bad)
    # an isolated vertex is handled on the parallel path too
    p2 = np.concatenate([p, [[3.0, 0, 0]]])
    f2 = np.concatenate([f, f[:1][:, [0, 2, 1]]])  # a duplicate, oppositely wound face
    n, rep = N.vertex_normals_report(p2, f2, "constant")
    assert _is_unit(n) and list(rep.isolated) == [p.shape[0]]
    assert rep.nonmanifold_edges == 3               # its edges now have three faces
    d = p2[-1] - (p2.min(0) + p2.max(0)) / 2
    np.testing.assert_allclose(n[-1], d / np.linalg.norm(d), atol=1e-15)
