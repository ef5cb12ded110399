"""The scene's interaction stand-ins (render/stand_ins.py through ShadingScene): drawn only
while interacting, never for small meshes, following the budget during a drag."""
from __future__ import annotations

import numpy as np

from shading_lab.render.lod import FrameBudget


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
