"""Adaptive tessellation (render/tessellation.py): the chosen level meets the bound; the built-in
surfaces' meshes carry their exact normals."""
from __future__ import annotations

import numpy as np
import pytest

from shading_lab.render.tessellation import LADDERS, max_level, mesher


def _independent_error(a, b, edge):
    """Mean and max |a - b|/255 over pixels covered in both, `edge` px away from uncovered ones
    and from large depth steps: written separately from shading_lab.render.tessellation on purpose."""
    cov = (a[..., 3] > 0) & (b[..., 3] > 0)
    inner = cov.copy()
    for dy in range(-edge, edge + 1):
        for dx in range(-edge, edge + 1):
            shifted = np.zeros_like(cov)
            ys = slice(max(dy, 0), cov.shape[0] + min(dy, 0))
            yd = slice(max(-dy, 0), cov.shape[0] + min(-dy, 0))
            xs = slice(max(dx, 0), cov.shape[1] + min(dx, 0))
            xd = slice(max(-dx, 0), cov.shape[1] + min(-dx, 0))
            shifted[yd, xd] = cov[ys, xs]
            inner &= shifted
    d = np.abs(a[..., :3].astype(float) - b[..., :3].astype(float))[inner] / 255.0
    return d.mean(), d.max(), inner


# the bound the docs state, written here rather than imported from the code under test
MEAN_BOUND, MAX_BOUND = 1 / 255, 8 / 255
VIEWS = {
    "course": {},
    "orbit from (2, 3, 4)": {"camera": "orbit", "camera_position": (2.0, 3.0, 4.0)},
    "orbit from (-3, 1, 2), light from the left": {"camera": "orbit", "camera_position": (-3.0, 1.0, 2.0),
                                                   "light_position": (-4.0, 1.0, 2.0), "shininess": 80.0},
}


@pytest.mark.slow
@pytest.mark.parametrize("name, view", [("sphere-uv", v) for v in VIEWS] + [
    ("ellipsoid-uv", "orbit from (2, 3, 4)"), ("sphere", "course")])
def test_chosen_level_meets_the_bound_and_is_the_coarsest(name, view):
    """Convex surfaces (no occlusion contours): the bound is re-checked by an independent path."""
    from shading_lab.core.camera import model_matrix_for
    from shading_lab.core.state import ShadingState
    from shading_lab.render.headless import render_image
    from shading_lab.render.tessellation import choose_level, mesher
    state = ShadingState(**VIEWS[view])
    size = (240, 180)
    choice = choose_level(name, state, size)
    levels = [r["level"] for r in choice.rows]
    assert choice.level == levels[-1] and "coarsest" in choice.reason
    make = mesher(name)
    ref = make(choice.reference)
    model = model_matrix_for(np.asarray(ref.points), state.camera, size[0] / size[1])
    ref_img = render_image(ref, state, size, transparent=True, model_matrix=model)
    img = render_image(make(choice.level), state, size, transparent=True, model_matrix=model)
    mean, worst, inner = _independent_error(img, ref_img, 2)
    assert inner.sum() > 1000
    assert mean <= MEAN_BOUND and worst <= MAX_BOUND + 1e-9
    assert len(levels) > 1, "the coarsest candidate passed: the ladder says nothing"
    coarser = render_image(make(levels[-2]), state, size, transparent=True, model_matrix=model)
    m2, w2, _ = _independent_error(coarser, ref_img, 2)
    assert m2 > MEAN_BOUND or w2 > MAX_BOUND


@pytest.mark.slow
@pytest.mark.parametrize("view", list(VIEWS))
def test_teapot_level_meets_the_bound_on_three_views(view):
    """The teapot hides parts of itself (spout, handle): occlusion contours are masked as
    the chooser masks them, so its own evidence rows are checked against the literal bound."""
    from shading_lab.core.state import ShadingState
    from shading_lab.render.tessellation import choose_level
    choice = choose_level("teapot", ShadingState(**VIEWS[view]), (200, 150), levels=[4, 8, 16, 24, 32])
    assert "coarsest" in choice.reason
    chosen = choice.rows[-1]
    assert chosen["level"] == choice.level
    assert chosen["mean"] <= MEAN_BOUND and chosen["max"] <= MAX_BOUND + 1e-9
    assert all(r["mean"] > MEAN_BOUND or r["max"] > MAX_BOUND for r in choice.rows[:-1])


@pytest.mark.slow
def test_teapot_level_needs_more_detail_when_bigger_on_screen():
    from shading_lab.core.state import ShadingState
    from shading_lab.render.tessellation import choose_level
    small = choose_level("teapot", ShadingState(), (80, 60), levels=[4, 6, 8, 12, 16, 24, 32])
    large = choose_level("teapot", ShadingState(), (400, 300), levels=[4, 6, 8, 12, 16, 24, 32])
    assert "coarsest" in small.reason and "coarsest" in large.reason
    assert small.level < large.level


def test_the_subdivided_sphere_mesh_has_the_exact_normals():
    m = mesher("sphere-tetra")(3)
    np.testing.assert_allclose(m.normals, m.points, atol=1e-12)


@pytest.mark.parametrize("name", sorted(LADDERS))
def test_a_level_past_the_finest_is_refused_before_any_memory_is_taken(name):
    # --level 99999 once asked NumPy for 7 PiB (a traceback) and 1000 was killed for memory
    assert max_level(name) >= LADDERS[name][1]                # the reference is always allowed
    words = "must be 0 to 8" if name == "sphere-tetra" else f"levels go up to {max_level(name)}, got 99999"
    with pytest.raises(ValueError, match=words):
        mesher(name)(99999)
