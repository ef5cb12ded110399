"""The lecture's vectors at a clicked point, the 2x2 term view, overlays, and the leak check."""
from __future__ import annotations

import numpy as np
import pytest
from PySide6 import QtCore

from tests import oracle

from .conftest import compare_with_oracle, oracle_picture


def _unit(a):
    a = np.asarray(a, dtype=float)
    return a / np.linalg.norm(a)


def _arrow_direction(actor):
    m = actor.GetUserMatrix()
    d = np.array([m.GetElement(i, 0) for i in range(3)])
    return _unit(d), np.array([m.GetElement(i, 3) for i in range(3)])


def test_click_shows_vectors_and_readout(window, qtbot):
    view = window.view
    w, h = view.viewport_size()
    x, y = w // 2, int(h * 0.55)
    qtbot.mouseClick(view.plotter, QtCore.Qt.MouseButton.LeftButton, pos=QtCore.QPoint(x, y))
    qtbot.waitUntil(lambda: window.readout.probe is not None)
    got = window.readout.probe
    # the oracle, asked directly about the same pixel
    want = oracle.probe(view.mesh, window.state, (w, h), x, y)
    for k in ("p", "n", "l", "v", "r", "ambient", "diffuse", "specular", "color"):
        assert np.allclose(got[k], want[k], atol=1e-9), k
    # the vectors are what the lecture says they are (checked here from p, q, c and n)
    p, n = np.asarray(got["p"]), np.asarray(got["n"])
    assert np.allclose(got["l"], _unit(np.asarray(window.state.light_position) - p), atol=1e-9)
    assert np.allclose(got["v"], _unit(np.asarray(window.state.camera_position) - p), atol=1e-9)
    nl = float(np.dot(n, got["l"]))
    assert np.allclose(got["r"], 2 * nl * n - got["l"], atol=1e-9)
    Ka, Kd, Ks = (np.asarray(k) for k in window.state.coefficients())
    rv = max(float(np.dot(got["r"], got["v"])), 0.0)
    assert np.allclose(got["diffuse"], Kd * np.asarray(window.state.ld) * max(nl, 0), atol=1e-9)
    assert np.allclose(got["specular"], Ks * np.asarray(window.state.ls) * rv ** window.state.shininess
                       * (nl > 0), atol=1e-9)
    # the arrows start at p and point along l, v, n, r
    arrows = view.overlay.actors["vectors"][1:]
    assert len(arrows) == 4
    for actor, key in zip(arrows, ("l", "v", "n", "r")):
        d, start = _arrow_direction(actor)
        assert np.allclose(start, p, atol=1e-9) and np.allclose(d, _unit(got[key]), atol=1e-9), key
    assert window.readout.labels["p"].text() == "({:.3f}, {:.3f}, {:.3f})".format(*p)
    # the readout's colour is the picture's pixel (within the oracle's tolerance)
    assert view.viewport_size() == (w, h)          # showing the readout did not resize the view
    view.overlay.show_vectors(None)
    frame = view.image()
    assert np.abs(frame[y, x].astype(float) - 255 * np.asarray(got["color"])).max() <= 3.0


def test_click_on_background_clears_the_readout(window, qtbot):
    view = window.view
    window.view.pick(5, 5)
    assert window.readout.probe is None and view.overlay.actors["vectors"] == []


def test_drag_is_not_a_click(window, qtbot):
    view = window.view
    w, h = view.viewport_size()
    qtbot.mousePress(view.plotter, QtCore.Qt.MouseButton.LeftButton, pos=QtCore.QPoint(w // 2, h // 2))
    qtbot.mouseMove(view.plotter, QtCore.QPoint(w // 2 + 40, h // 2))
    qtbot.mouseRelease(view.plotter, QtCore.Qt.MouseButton.LeftButton, pos=QtCore.QPoint(w // 2 + 40, h // 2))
    qtbot.wait(20)
    assert window.readout.probe is None


def test_quad_view_shows_the_terms_that_add_up(window, qtbot):
    window.panel.quad.setChecked(True)
    quad = window.quad
    assert quad is not None and [v.state.terms for v in quad.views] == ["ambient", "diffuse", "specular", "all"]
    qtbot.wait(50)
    window.panel.sliders["ks"].spin.setValue(0.6)      # the four follow the one state
    assert all(v.state.ks == 0.6 for v in quad.views)
    frames = [v.image().astype(float) for v in quad.views]
    assert len({f.shape for f in frames}) == 1
    bg = 255 * np.asarray(window.state.background)
    amb, dif, spec, total = frames
    # inside the surface (in every view), the sum view is the sum of the three terms
    _, inner = oracle_picture(quad.views[3])
    recon = np.clip(amb + dif + spec, 0, 255)
    diff = np.abs(recon - total)[inner]
    assert diff.mean() <= 1.5 and np.percentile(diff, 99) <= 4.0, (diff.mean(), np.percentile(diff, 99))
    assert np.abs(dif - bg)[inner].mean() > 20 and np.abs(spec[inner]).max() > 100
    window.panel.quad.setChecked(False)
    assert window.quad is None
    from shading_lab.qt.view import live_interactors
    assert len(live_interactors()) == 1


def test_overlays_box_normals_error(window):
    p = window.panel
    p.overlay_boxes["box"].setChecked(True)
    p.overlay_boxes["normals"].setChecked(True)
    ov = window.view.overlay
    assert len(ov.actors["box"]) == 1 and len(ov.actors["normals"]) == 1
    box = ov.actors["box"][0].GetMapper().GetInput()
    assert box.GetNumberOfLines() == 12
    # the box edges, in scene coordinates, are the model's box through the model matrix
    pts = np.array([box.GetPoint(i) for i in range(box.GetNumberOfPoints())])
    M = window.view.scene.model_matrix
    lo, hi = window.view.mesh.points.min(axis=0), window.view.mesh.points.max(axis=0)
    corners = np.array([[lo[0], lo[1], lo[2], 1], [hi[0], hi[1], hi[2], 1]]) @ M.T
    assert np.allclose(pts.min(axis=0), corners[:, :3].min(axis=0))
    assert np.allclose(pts.max(axis=0), corners[:, :3].max(axis=0))
    normals = ov.actors["normals"][0].GetMapper().GetInput()
    assert normals.GetNumberOfLines() == window.view.mesh.n_points
    p.overlay_boxes["error"].setChecked(True)
    assert ov.error_stats["surface"] == "Bezier teapot"
    # the file's angle-weighted normals against the patches' exact ones: within degrees on average
    # (4x4 quads per patch), off by tens of degrees at the creases (lid rim, spout and handle joins)
    assert 0 < ov.error_stats["mean_deg"] < 15 and ov.error_stats["max_deg"] < 90, ov.error_stats
    p.overlay_boxes["box"].setChecked(False)
    assert ov.actors["box"] == []


def test_error_heat_map_on_a_sphere_is_zero_for_exact_normals(window, sphere_path):
    window.open_path(sphere_path)
    window.panel.overlay_boxes["error"].setChecked(True)
    stats = window.view.overlay.error_stats
    assert stats["surface"] == "sphere" and stats["max_deg"] < 1e-3
    surface, bar = window.view.overlay.actors["error"]          # a coloured surface and its colour bar
    assert surface.GetMapper().GetInput().GetNumberOfPolys() == window.view.mesh.n_faces
    assert bar.GetLookupTable().GetRange() == (0.0, 10.0)
    window.panel.normals_source.setCurrentIndex(window.panel.normals_source.findData("constant"))
    assert window.view.overlay.error_stats["max_deg"] > 0.1


def test_orbit_drag_turns_the_camera_but_never_the_state(window, qtbot):
    window.panel.camera.setCurrentIndex(window.panel.camera.findData("orbit"))
    view = window.view
    w, h = view.viewport_size()
    c0, eye0 = window.state.camera_position, view.orbit_eye
    qtbot.mousePress(view.plotter, QtCore.Qt.MouseButton.LeftButton, pos=QtCore.QPoint(w // 2, h // 2))
    for dx in range(10, 120, 10):
        qtbot.mouseMove(view.plotter, QtCore.QPoint(w // 2 + dx, h // 2 + dx // 4))
    qtbot.mouseRelease(view.plotter, QtCore.Qt.MouseButton.LeftButton, pos=QtCore.QPoint(w // 2 + 120, h // 2))
    eye = view.orbit_eye
    assert not np.allclose(eye, eye0) and np.linalg.norm(eye) == pytest.approx(np.linalg.norm(eye0), rel=1e-9)
    assert window.state.camera_position == c0                 # the course picture cannot change
    assert np.allclose(view.scene.eye(), eye)
    mean, p99, _ = compare_with_oracle(view)                  # the oracle, from the view's eye
    assert mean <= 1.0 and p99 <= 3.0


def test_leak_check_sees_an_open_interactor(qtbot):
    """The autouse leak fixture's detector reports an interactor left open, and not a closed one."""
    from PySide6 import QtWidgets

    from shading_lab.qt.view import make_interactor

    from .conftest import find_leaks
    parent = QtWidgets.QWidget()
    qtbot.addWidget(parent)
    p = make_interactor(parent)
    assert any("QtInteractor" in text for text in find_leaks())
    p.close()
    assert not any("QtInteractor" in text for text in find_leaks())
