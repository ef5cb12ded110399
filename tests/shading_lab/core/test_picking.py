"""Picking (core.picking) against the independent oracle's probe, pixel by pixel (no VTK)."""
from __future__ import annotations

import numpy as np
import pytest

from shading_lab.core.geometry import shading_geometry
from shading_lab.core.picking import pick
from shading_lab.core.state import ShadingState
from tests import oracle
from tests.helpers import teapot, uv_sphere

SIZE = (48, 36)
KEYS = ("p", "n", "v", "l", "r", "h", "ambient", "diffuse", "specular", "color")


def _pixels(mask, count=25):
    ys, xs = np.nonzero(mask)
    pick_at = np.linspace(0, len(xs) - 1, count).astype(int)
    return list(zip(xs[pick_at], ys[pick_at]))


@pytest.mark.parametrize("interpolation", ["phong", "flat", "gouraud"])
@pytest.mark.parametrize("camera", ["course", "orbit"])
@pytest.mark.parametrize("mesh", ["sphere", "teapot"])
def test_pick_reports_what_the_oracle_reports(interpolation, camera, mesh):
    m = uv_sphere(16, 8) if mesh == "sphere" else teapot()
    st = ShadingState(interpolation=interpolation, camera=camera, specular="blinn" if mesh == "teapot" else "phong",
                      camera_position=(0.0, 0.6, 5.0) if camera == "orbit" else (0.0, 0.0, 5.0))
    points, faces, normals = shading_geometry(m, st)
    _, mask = oracle.render(m, st, SIZE)
    assert mask.any()
    for x, y in _pixels(mask):
        want = oracle.probe(m, st, SIZE, x, y)
        got = pick(points, faces, normals, st, SIZE, x, y)
        if want is None or got is None:      # a pixel centre on a silhouette edge: both may differ
            continue
        if got["face"] != want["face"]:      # a pixel centre on an edge between two triangles
            assert np.allclose(got["p"], want["p"], atol=1e-6)
            continue
        assert got["front"] == want["front"]
        for k in KEYS:
            assert np.allclose(got[k], want[k], atol=1e-9), (k, x, y)
        assert [e["index"] for e in got["lights"]] == [e["index"] for e in want["lights"]]
        for a, b in zip(got["lights"], want["lights"]):
            for k in ("l", "r", "h", "ambient", "diffuse", "specular", "ndotl", "att", "spot", "S"):
                assert np.allclose(a[k], b[k], atol=1e-9), (k, x, y)


def test_pick_misses_the_background_and_pixels_off_the_picture():
    m = uv_sphere(16, 8)
    st = ShadingState()
    points, faces, normals = shading_geometry(m, st)
    assert pick(points, faces, normals, st, SIZE, 0, 0) is None
    assert pick(points, faces, normals, st, SIZE, SIZE[0], 3) is None
    assert pick(points, faces, normals, st, SIZE, -1, 3) is None


def test_pick_takes_the_nearest_of_two_layers():
    # two squares one behind the other; the front one (larger z is nearer in course) wins
    sq = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], dtype=float)
    points = np.r_[sq + [0, 0, -0.5], sq + [0, 0, 0.5]]
    faces = np.array([[0, 1, 2], [0, 2, 3], [4, 5, 6], [4, 6, 7]])
    normals = np.tile([0.0, 0.0, 1.0], (8, 1))
    st = ShadingState()
    got = pick(points, faces, normals, st, (20, 20), 10, 10, model_matrix=np.eye(4))
    assert got["face"] in (2, 3) and got["p"][2] == pytest.approx(0.5)
