"""shading_lab.render.overlays: where the overlay's actors are, read back from VTK and compared with
positions worked out here: the lecture's arrows start at p and point along their vectors, the
box's edges join the model box's corners moved into the world, the normal glyphs follow the
inverse transpose, the heat map measures a known angle, the light glyphs sit at q; and the
overlay never touches the renderer's other actors."""
from __future__ import annotations

import math

import numpy as np
import pytest
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkRenderingCore import vtkActor, vtkRenderer

from shading_lab.core.light import Light
from shading_lab.render.overlays import VECTOR_COLORS, Overlay
from tests.helpers import uv_sphere

M = np.array([[2.0, 0, 0, 1], [0, 3.0, 0, -1], [0, 0, 1.0, 0.5], [0, 0, 0, 1]])
PROBE = {"p": (0.1, 0.2, 0.3), "v": (0.0, 0.0, 2.0), "n": (0.0, 1.0, 0.0),
         "lights": [{"index": 0, "l": (1.0, 0.0, 0.0), "r": (-1.0, 0.0, 0.0), "h": (1.0, 1.0, 0.0)},
                    {"index": 1, "l": (0.0, 0.0, -3.0), "r": (0.0, 0.0, 3.0), "h": (0.0, 1.0, -1.0)}]}


@pytest.fixture
def overlay():
    renderer = vtkRenderer()
    surface = vtkActor()
    renderer.AddActor(surface)
    ov = Overlay(renderer)
    yield ov
    assert renderer.HasViewProp(surface), "the overlay removed an actor it does not own"


def _arrows(ov, kind):
    """{colour: (start, unit direction, length)} of the arrows among the overlay's `kind` actors."""
    out = {}
    for a in ov.actors[kind]:
        if a.GetUserMatrix() is None:
            continue
        m = np.array([[a.GetUserMatrix().GetElement(i, j) for j in range(4)] for i in range(4)])
        start, tip = m @ [0, 0, 0, 1.0], m @ [1.0, 0, 0, 1]       # the arrow source runs 0 .. +x
        d = (tip - start)[:3]
        out[tuple(round(c, 6) for c in a.GetProperty().GetColor())] = (start[:3], d / np.linalg.norm(d),
                                                                        np.linalg.norm(d))
    return out


def _lines(actor):
    pd = actor.GetMapper().GetInput()
    return vtk_to_numpy(pd.GetPoints().GetData()).reshape(-1, 2, 3)


def _color(name):
    return tuple(round(c, 6) for c in VECTOR_COLORS[name])


@pytest.mark.parametrize("light, halfway, expect", [
    (None, False, {"l": (1, 0, 0), "r": (-1, 0, 0)}),
    (1, False, {"l": (0, 0, -1), "r": (0, 0, 1)}),
    (0, True, {"l": (1, 0, 0), "h": (2 ** -0.5, 2 ** -0.5, 0)}),
])
def test_the_lectures_arrows_start_at_p_and_point_along_the_chosen_lights_vectors(overlay, light, halfway, expect):
    overlay.show_vectors(PROBE, length=0.5, light=light, halfway=halfway)
    arrows = _arrows(overlay, "vectors")
    expect = {**expect, "v": (0, 0, 1), "n": (0, 1, 0)}
    assert set(arrows) == {_color(k) for k in expect}
    for name, direction in expect.items():
        start, d, length = arrows[_color(name)]
        np.testing.assert_allclose(start, PROBE["p"], atol=1e-12)
        np.testing.assert_allclose(d, direction, atol=1e-12)
        assert length == pytest.approx(0.5)
    assert all(not a.GetProperty().GetLighting() for a in overlay.actors["vectors"])


def test_a_zero_vector_draws_no_arrow_and_no_probe_clears_them(overlay):
    overlay.show_vectors({**PROBE, "n": (0.0, 0.0, 0.0)})
    assert _color("n") not in _arrows(overlay, "vectors") and len(_arrows(overlay, "vectors")) == 3
    overlay.show_vectors(None)
    assert overlay.actors["vectors"] == [] and overlay.renderer.GetViewProps().GetNumberOfItems() == 1


def test_the_box_joins_the_world_corners_of_the_model_box(overlay):
    points = np.array([[0.0, 0.0, 0.0], [1.0, 2.0, 3.0], [0.5, 0.5, 0.5]])
    overlay.show_box(True, points, M)
    (actor,) = overlay.actors["box"]
    segments = _lines(actor)
    # world box: x in [1, 3], y in [-1, 5], z in [0.5, 3.5]; 12 edges, 4 along each axis
    lengths = sorted(np.round(np.linalg.norm(segments[:, 1] - segments[:, 0], axis=1), 9))
    assert lengths == [2.0] * 4 + [3.0] * 4 + [6.0] * 4
    corners = {(x, y, z) for x in (1.0, 3.0) for y in (-1.0, 5.0) for z in (0.5, 3.5)}
    assert {tuple(p) for p in segments.reshape(-1, 3)} == corners
    overlay.show_box(False)
    assert overlay.actors["box"] == []


def test_normal_glyphs_start_at_the_world_points_along_the_world_normals(overlay):
    points = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
    normals = np.array([[1.0, 0.0, 0.0], [2 ** -0.5, 2 ** -0.5, 0.0]])
    overlay.show_normals(True, points, normals, M, length=0.1)
    segments = _lines(overlay.actors["normals"][0])
    np.testing.assert_allclose(segments[:, 0], [[3, -1, 0.5], [1, 2, 0.5]], atol=1e-12)
    # under diag(2, 3, 1) a normal (1, 1, 0) becomes (1/2, 1/3, 0), scaled to unit length
    tilted = np.array([3.0, 2.0, 0.0]) / math.sqrt(13.0)
    np.testing.assert_allclose(segments[:, 1] - segments[:, 0], [[0.1, 0, 0], 0.1 * tilted], atol=1e-12)


def _tilted(normals, degrees):
    """Each unit normal turned by its `degrees` toward a tangent of its own."""
    out = []
    for n, a in zip(normals, degrees):
        t = np.cross(n, (1.0, 0, 0) if abs(n[2]) > 0.9 else (0, 0, 1.0))
        out.append(n + math.tan(math.radians(a)) * t / np.linalg.norm(t))
    out = np.array(out)
    return out / np.linalg.norm(out, axis=1, keepdims=True)


def test_the_heat_map_measures_normals_turned_by_a_known_angle_on_a_sphere(overlay):
    s = uv_sphere()
    degrees = np.where(s.points[:, 2] > 1e-9, 6.0, 2.0)          # the upper half 6, the rest 2
    stats = overlay.show_error(True, s.points, _tilted(s.points, degrees), M, s.faces)
    assert stats["surface"] == "sphere"
    upper = np.count_nonzero(s.points[:, 2] > 1e-9)
    assert stats["max_deg"] == pytest.approx(6.0, abs=1e-6)
    assert stats["mean_deg"] == pytest.approx((6.0 * upper + 2.0 * (len(degrees) - upper)) / len(degrees), abs=1e-6)
    surface = overlay.actors["error"][0].GetMapper().GetInput()
    np.testing.assert_allclose(vtk_to_numpy(surface.GetPointData().GetScalars()), degrees, atol=1e-6)
    np.testing.assert_allclose(vtk_to_numpy(surface.GetPoints().GetData()), s.points @ M[:3, :3].T + M[:3, 3],
                               atol=1e-12)
    assert overlay.show_error(True, s.points, s.points, M, s.faces)["max_deg"] == pytest.approx(0.0, abs=1e-5)


def test_no_heat_map_where_no_exact_surface_is_known(overlay):
    # not all at one distance from the box centre (the corners of a box would be: "sphere")
    points = np.array([[0.0, 0, 0], [1.0, 0, 0], [0, 2.0, 0.3], [0, 0, 1.0]])
    stats = overlay.show_error(True, points, np.tile([0, 0, 1.0], (4, 1)), M, np.array([[0, 1, 2], [1, 0, 3]]))
    assert stats["surface"] is None and stats["why"]
    assert overlay.actors["error"] == []


def test_light_glyphs_sit_at_q_in_ld_and_a_directional_arrow_points_at_the_origin(overlay):
    lights = [Light(position=(1.0, 2.0, 3.0), ld=(0.2, 0.4, 1.5)),
              Light(position=(0.0, 3.0, 0.0), spot=True, spot_direction=(0.0, -2.0, 0.0), on=False),
              Light(position=(0.0, 0.0, 4.0), positional=False, ld=(0.5, 0.5, 0.5))]
    overlay.show_lights(True, lights, scale=2.0)
    balls = [a for a in overlay.actors["lights"] if a.GetUserMatrix() is None]
    sources = [a.GetMapper().GetInputAlgorithm() for a in balls]
    assert [tuple(s.GetCenter()) for s in sources] == [(1.0, 2.0, 3.0), (0.0, 3.0, 0.0)]
    assert [s.GetRadius() for s in sources] == pytest.approx([0.12, 0.12])
    assert balls[0].GetProperty().GetColor() == pytest.approx((0.2, 0.4, 1.0))     # Ld, clipped to 1
    arrows = _arrows(overlay, "lights")
    assert len(arrows) == 2
    (spot_start, spot_d, _), = [v for k, v in arrows.items() if k != (0.5, 0.5, 0.5)]
    np.testing.assert_allclose(spot_start, (0, 3, 0), atol=1e-12)
    np.testing.assert_allclose(spot_d, (0, -1, 0), atol=1e-12)
    start, d, length = arrows[(0.5, 0.5, 0.5)]
    np.testing.assert_allclose(np.cross(start, (0, 0, 1)), 0, atol=1e-12)       # on q's ray
    assert start[2] > 0 and length == pytest.approx(1.0)
    np.testing.assert_allclose(d, -start / np.linalg.norm(start), atol=1e-12)     # toward the origin
    overlay.show_lights(False, lights)
    assert overlay.actors["lights"] == []


def test_clear_removes_every_overlay_actor_and_only_those(overlay):
    s = uv_sphere()
    overlay.show_vectors(PROBE)
    overlay.show_box(True, s.points, M)
    overlay.show_normals(True, s.points, s.normals, M)
    overlay.show_error(True, s.points, s.normals, M, s.faces)
    assert overlay.renderer.GetViewProps().GetNumberOfItems() > 8
    overlay.clear()
    assert overlay.renderer.GetViewProps().GetNumberOfItems() == 1 and overlay.probe is None
