"""A mesh too large for this machine's frames ("heavy", by the window's FrameBudget): its
stand-in is drawn on every change, and the full mesh's still frame, rendered in a thread
of its own, replaces it pixel for pixel; a stale frame is never shown; loading one makes
the stand-in in the loader's thread, and a cancel keeps the model on screen."""
from __future__ import annotations

import numpy as np

import meshio_course as mc
from meshio_course.mesh import CourseMesh
from meshio_course.normals import vertex_normals
from meshio_course.teapot import tessellate_teapot
from shading_lab.render.headless import render_image

# on any machine: a frame of the 25k-triangle teapot would take 0.25 s (heavy), its stand-in
# (about 500 triangles, the smallest allowed: 2000) takes a few milliseconds
HEAVY = (0.002, 1e-5)


def _teapot(steps=32):
    points, faces, _ = tessellate_teapot(steps)
    return CourseMesh(points, faces, vertex_normals(points, faces, "angle"))


def _quiet(window):
    """No overlays drawn on the picture (so it can be compared with render_image)."""
    flags = dict(window.view.overlay_flags, lights=False)
    window.view.set_overlays(flags)


def _reference(window, mesh):
    return render_image(mesh, window.state, window.view.viewport_size())


def test_heavy_mesh_shows_its_stand_in_then_the_exact_full_frame(window, qtbot):
    window.budget.assume(*HEAVY)
    _quiet(window)
    mesh = _teapot()
    with qtbot.waitSignal(window.view.still_shown, timeout=120000):
        window.show_mesh(mesh, "teapot")
        assert window.view.heavy and window.view.mesh is mesh
        assert window.view.scene.mesh.n_faces < mesh.n_faces / 4          # the stand-in is drawn
        assert window.view.stand_in_shown
        assert window.statusBar().frame.text().endswith(" LOD")
    assert not window.view.stand_in_shown
    np.testing.assert_array_equal(window.view.image(), _reference(window, mesh))


def test_a_change_draws_the_stand_in_and_only_the_latest_full_frame_shows(window, qtbot):
    window.budget.assume(*HEAVY)
    _quiet(window)
    mesh = _teapot()
    with qtbot.waitSignal(window.view.still_shown, timeout=120000):
        window.show_mesh(mesh, "teapot")
    shown = []
    window.view.still_shown.connect(lambda: shown.append(window.state.ks))
    with qtbot.waitSignal(window.view.still_shown, timeout=120000):
        for ks in (0.1, 0.2, 0.3, 0.4):                 # a burst: each drops the still frame
            window.state.ks = ks
            assert window.view.stand_in_shown
    qtbot.wait(300)                                     # any stale frame would arrive by now
    assert shown == [0.4] or shown[-1] == 0.4
    np.testing.assert_array_equal(window.view.image(), _reference(window, mesh))


def test_orbit_drag_draws_the_stand_in_and_release_the_full_frame(window, qtbot):
    from PySide6 import QtCore
    window.budget.assume(*HEAVY)
    _quiet(window)
    window.state.camera = "orbit"
    mesh = _teapot()
    with qtbot.waitSignal(window.view.still_shown, timeout=120000):
        window.show_mesh(mesh, "teapot")
    view = window.view
    w, h = view.viewport_size()
    qtbot.mousePress(view.plotter, QtCore.Qt.MouseButton.LeftButton, pos=QtCore.QPoint(w // 2, h // 2))
    qtbot.mouseMove(view.plotter, QtCore.QPoint(w // 2 + 40, h // 2))
    assert view.stand_in_shown
    with qtbot.waitSignal(view.still_shown, timeout=120000):
        qtbot.mouseRelease(view.plotter, QtCore.Qt.MouseButton.LeftButton, pos=QtCore.QPoint(w // 2 + 40, h // 2))
    reference = render_image(mesh, window.state, view.viewport_size(), orbit_eye=view.orbit_eye)
    np.testing.assert_array_equal(view.image(), reference)


def test_quad_view_of_a_heavy_mesh_shares_one_stand_in(window, qtbot):
    window.budget.assume(*HEAVY)
    mesh = _teapot()
    window.show_mesh(mesh, "teapot")
    window.set_quad_view(True)
    views = window.quad.views
    assert all(v.heavy and v.mesh is mesh for v in views)
    assert len({id(v.stand_in_mesh) for v in views}) == 1
    qtbot.waitUntil(lambda: all(v.scene.still_shown for v in views), timeout=240000)
    window.set_quad_view(False)


def test_loading_a_heavy_file_makes_the_stand_in_in_the_loader(window, qtbot, tmp_path):
    window.budget.assume(*HEAVY)
    path = tmp_path / "teapot32.obj"
    mc.write(path, _teapot())
    window.loader.threshold_bytes = 1                  # in the background, with the dialog
    with qtbot.waitSignal(window.loader.loaded, timeout=120000) as sig:
        assert window.open_path(path)
    mesh, plan, _ = sig.args
    stand_in = plan.stand_in
    assert stand_in is not None and stand_in.n_faces < mesh.n_faces / 4
    assert window.view.full_mesh is mesh and window.view.scene.mesh is stand_in


def test_cancelling_a_heavy_load_keeps_the_model_on_screen(window, qtbot, tmp_path):
    window.budget.assume(*HEAVY)
    before = window.view.mesh
    path = tmp_path / "teapot32.obj"
    mc.write(path, _teapot())
    window.loader.threshold_bytes = 1
    window.loader.prepare = lambda mesh, stop: window.loader.cancel()      # cancelled while preparing
    with qtbot.waitSignal(window.loader.cancelled, timeout=120000):
        assert window.open_path(path)
    assert window.view.mesh is before and not window.view.heavy


def test_preparing_a_heavy_mesh_leaves_when_the_load_is_cancelled(window):
    window.budget.assume(*HEAVY)
    mesh = _teapot()
    assert window._prepare(mesh, lambda: False) is not None
    assert window._prepare(mesh, lambda: True) is None


def test_picking_a_heavy_mesh_reports_the_full_meshs_point_and_normal(window, qtbot):
    from tests import oracle
    window.budget.assume(*HEAVY)
    _quiet(window)
    mesh = _teapot()
    with qtbot.waitSignal(window.view.still_shown, timeout=120000):
        window.show_mesh(mesh, "teapot")
    view = window.view
    w, h = view.viewport_size()
    full = oracle.probe(mesh, window.state, (w, h), w // 2, h // 2)
    stand_in = oracle.probe(view.stand_in_mesh, window.state, (w, h), w // 2, h // 2)
    assert full is not None and stand_in is not None
    assert not np.allclose(full["n"], stand_in["n"], atol=1e-4)       # the two surfaces differ there
    got = view.pick(w // 2, h // 2)
    assert got is not None
    for k in ("p", "n", "l", "v", "ambient", "diffuse", "specular"):
        assert np.allclose(got[k], full[k], atol=1e-9), k


def test_a_heavy_load_checks_the_mesh_once(window, qtbot, tmp_path, monkeypatch):
    from shading_lab.render import mesh_plan
    calls = []
    check = mesh_plan.check_drawable
    monkeypatch.setattr(mesh_plan, "check_drawable", lambda mesh: (calls.append(mesh), check(mesh)))
    window.budget.assume(*HEAVY)
    window.set_quad_view(True)
    path = tmp_path / "teapot32.obj"
    mc.write(path, _teapot())
    window.loader.threshold_bytes = 1                  # in the background: planned in the loader
    with qtbot.waitSignal(window.loader.loaded, timeout=120000):
        assert window.open_path(path)
    views = window.quad.views                          # the main view is hidden behind them
    qtbot.waitUntil(lambda: all(v.scene.still_shown for v in views), timeout=240000)
    assert len(calls) == 1 and calls[0] is window.view.mesh
    window.set_quad_view(False)
