"""Level of detail (clustering, cache) and adaptive tessellation (the chosen level meets the bound)."""
from __future__ import annotations

import numpy as np
import pytest

from meshio_course.teapot import tessellate_teapot
from shading_lab.render.lod import INTERACTIVE_FRAME, FrameBudget, LodCache, Stopped, cluster


@pytest.fixture(scope="module")
def big_teapot():
    from meshio_course.normals import vertex_normals
    points, faces, _ = tessellate_teapot(48)          # 147k triangles
    return points, faces, vertex_normals(points, faces, "angle")


def test_the_budget_learns_this_machines_frame_time():
    """Frames of 10k and 1M triangles measured at 5 ms and 205 ms: t = 3 ms + 0.2 us per triangle."""
    b = FrameBudget()
    for n, s in [(10_000, 0.005), (1_000_000, 0.205), (10_000, 0.009), (1_000_000, 0.4)]:
        b.record(n, s)           # the slower repeats (the machine busy) do not count
    rate = 0.2 / 990_000
    assert b.rate == pytest.approx(rate, rel=1e-9)
    assert b.seconds_for(500_000) == pytest.approx(0.005 + rate * 490_000, rel=1e-9)
    target = b.stand_in_size(2_000_000)
    assert b.seconds_for(target) <= INTERACTIVE_FRAME and b.seconds_for(1.3 * target) > 0.8 * INTERACTIVE_FRAME
    assert b.stand_in_size(100_000) is None               # it draws in time by itself
    assert b.heavy(1_000_000) and not b.heavy(400_000)    # 0.2 s and 0.08 s against STILL_FRAME, 0.1 s
    # a machine four times slower gets a stand-in a quarter of the size
    slow = FrameBudget()
    for n, s in [(10_000, 0.012), (1_000_000, 0.81)]:
        slow.record(n, s)
    assert slow.stand_in_size(2_000_000) == pytest.approx(target / 4, rel=0.1)


def test_before_it_has_seen_two_sizes_the_budget_keeps_its_default_rate():
    b = FrameBudget(default_rate=1e-6)
    for _ in range(3):
        b.record(50_000, 0.06)
    assert b.rate == 1e-6 and b.seconds_for(50_000) == pytest.approx(0.06)


def test_frames_too_small_to_fit_a_line_still_correct_the_overhead():
    """The window's teapot (1k triangles) then a 40k stand-in measured at 39 ms: no line yet
    (40k is under FIT_TRIANGLES), but the 40k frames are what they are, and call for less."""
    b = FrameBudget()
    for n, s in [(1_024, 0.005)] * 3 + [(40_000, 0.039)] * 3:
        b.record(n, s)
    assert b.rate == 4e-7 and b.seconds_for(40_000) == pytest.approx(0.039)
    assert b.stand_in_size(40_000) is not None


def test_the_windows_first_frame_already_sizes_the_overhead():
    """A window shows the teapot once (21 ms) before a large file is opened: the stand-in made
    then must fit a 30 fps frame with that overhead, not with the default one."""
    b = FrameBudget()
    b.record(1_024, 0.021)
    assert b.seconds_for(1_024) == pytest.approx(0.021)
    target = b.triangles_for(INTERACTIVE_FRAME)
    assert b.seconds_for(target) <= INTERACTIVE_FRAME


def test_cluster_hits_the_budget_and_keeps_the_shape(big_teapot):
    points, faces, normals = big_teapot
    p, f, n = cluster(points, faces, normals, 20_000)
    assert 0.7 * 20_000 <= len(f) <= 1.3 * 20_000
    assert f.min() >= 0 and f.max() < len(p)
    assert not ((f[:, 0] == f[:, 1]) | (f[:, 1] == f[:, 2]) | (f[:, 0] == f[:, 2])).any()
    np.testing.assert_allclose(np.linalg.norm(n, axis=1), 1.0, atol=1e-12)
    lo, hi = points.min(0), points.max(0)
    size = (hi - lo).max()
    np.testing.assert_allclose(p.min(0), lo, atol=0.02 * size)
    np.testing.assert_allclose(p.max(0), hi, atol=0.02 * size)
    # every stand-in vertex lies near the original surface: its nearest original point is close
    sample = p[:: max(1, len(p) // 300)]
    d = np.array([np.linalg.norm(points - s, axis=1).min() for s in sample])
    assert d.max() < 0.01 * size
    # and faces keep their orientation: stand-in face normals agree with the clustered normals
    fn = np.cross(p[f[:, 1]] - p[f[:, 0]], p[f[:, 2]] - p[f[:, 0]])
    agree = np.einsum("ij,ij->i", fn, n[f].sum(1)) > 0
    assert agree.mean() > 0.97


def test_cache_computes_once_in_the_background(big_teapot, monkeypatch):
    import threading

    import shading_lab.render.lod as lod
    points, faces, normals = big_teapot
    runs, ready = [], threading.Event()
    real = lod.cluster

    def counting(*args):
        runs.append(threading.current_thread().name)
        return real(*args)
    monkeypatch.setattr(lod, "cluster", counting)
    cache = LodCache()
    try:
        assert cache.request("k", points, faces, normals, 10_000, done=lambda key: ready.set()) is None
        assert cache.request("k", points, faces, normals, 10_000) is None      # pending: not twice
        assert ready.wait(60)
        first = cache.get("k")
        assert first is not None and len(first[1]) < len(faces)
        again = cache.request("k", points, faces, normals, 10_000)
        assert again is first                                                 # served from the cache
        assert len(runs) == 1 and runs[0].startswith("lod")                   # once, off this thread
    finally:
        cache.close()


# -- adaptive tessellation ----------------------------------------------------------------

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


def test_teapot_level_needs_more_detail_when_bigger_on_screen():
    from shading_lab.core.state import ShadingState
    from shading_lab.render.tessellation import choose_level
    small = choose_level("teapot", ShadingState(), (80, 60), levels=[4, 6, 8, 12, 16, 24, 32])
    large = choose_level("teapot", ShadingState(), (400, 300), levels=[4, 6, 8, 12, 16, 24, 32])
    assert "coarsest" in small.reason and "coarsest" in large.reason
    assert small.level < large.level


# -- the scene switches the stand-in in and out --------------------------------------------

def test_scene_uses_the_stand_in_only_while_interacting(big_teapot):
    from meshio_course.mesh import CourseMesh
    from shading_lab.core.state import ShadingState
    from shading_lab.render.headless import HeadlessView, render_image
    points, faces, normals = big_teapot
    mesh = CourseMesh(points, faces, normals)
    state = ShadingState()
    size = (200, 150)
    with HeadlessView(state, size) as view:
        scene = view.scene
        scene.lod_budget = FrameBudget()                  # the default rate: 147k triangles need one
        scene.set_mesh(mesh)
        before = view.grab()
        assert scene.wait_for_lod(timeout=120)
        assert not scene.lod_shown                        # computed, but not used while still
        scene.set_interacting(True)
        assert scene.lod_shown
        target = scene.lod_budget.stand_in_size(len(faces))
        assert scene._poly.GetNumberOfCells() < len(faces) / 2
        assert 0.6 * target <= scene._poly.GetNumberOfCells() <= 1.5 * target
        moving = view.grab()
        # the stand-in looks like the teapot: same place, similar shading
        cover_full, cover_lod = before.sum(2) > before[0, 0].sum(), moving.sum(2) > moving[0, 0].sum()
        assert (cover_full != cover_lod).mean() < 0.02
        state.ks = 0.2                                    # a slider drag while interacting
        assert scene.lod_shown
        scene.set_interacting(False)
        assert not scene.lod_shown
        still = view.grab()
    # the still frame is the full-mesh render, pixel for pixel
    state_full = state.copy()
    reference = render_image(mesh, state_full, size)
    np.testing.assert_array_equal(still, reference)
    assert not np.array_equal(moving, before)


def test_small_meshes_never_get_a_stand_in(teapot_path):
    import meshio_course as mc
    from shading_lab.core.state import ShadingState
    from shading_lab.render.headless import HeadlessView
    with HeadlessView(ShadingState(), (200, 150)) as view:
        view.scene.set_mesh(mc.read(teapot_path))
        assert not view.scene.wait_for_lod(timeout=5)
        view.scene.set_interacting(True)
        assert not view.scene.lod_shown


@pytest.mark.parametrize("after", [0, 1, 3])
def test_cluster_stops_between_its_steps_when_asked(big_teapot, after):
    points, faces, normals = big_teapot
    asked = []

    def stop():
        asked.append(1)
        return len(asked) > after
    with pytest.raises(Stopped):
        cluster(points, faces, normals, 20_000, stop)
    assert len(asked) == after + 1          # it left at the first question answered yes


def test_while_interacting_the_stand_in_follows_the_budget(big_teapot):
    """Frames that come out dearer than the budget thought while the user drags: a stand-in is
    made and put on screen during the same drag, not only at the next one."""
    from meshio_course.mesh import CourseMesh
    from shading_lab.core.state import ShadingState
    from shading_lab.render.scene import ShadingScene
    points, faces, normals = big_teapot
    scene = ShadingScene(ShadingState())
    scene.lod_budget = budget = FrameBudget()
    budget.assume(0.001, 1e-9)                  # every frame in time: no stand-in
    scene.set_mesh(CourseMesh(points, faces, normals))
    scene.set_interacting(True)
    assert not scene.lod_shown
    budget.assume(0.004, 4e-7)                  # now about 57k triangles a frame
    scene.refresh_lod()
    assert scene.wait_for_lod(timeout=120)
    scene.refresh_lod()
    assert scene.lod_shown and scene.triangles_shown < len(faces) / 2
    scene.set_interacting(False)
    assert not scene.lod_shown and scene.triangles_shown == len(faces)
    scene.close()


def test_a_mesh_a_little_too_slow_for_the_frame_gets_a_stand_in():
    b = FrameBudget()
    b.assume(0.018, 4e-7)                 # 40k triangles: 34 ms, just over a 30 fps frame
    target = b.stand_in_size(40_000)
    assert target is not None and b.seconds_for(target) < INTERACTIVE_FRAME
