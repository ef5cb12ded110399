"""Level of detail in the window: dragging a slider or the orbit camera draws the stand-in,
letting go the full mesh."""
from __future__ import annotations

import numpy as np
from PySide6 import QtCore

from meshio_course.mesh import CourseMesh
from meshio_course.normals import vertex_normals
from meshio_course.teapot import tessellate_teapot

# frames of 262k triangles miss an interactive frame but keep a still one, on any machine
LARGE_NOT_HEAVY = (0.002, 3e-7)


def test_slider_drag_switches_the_stand_in_in_and_out(window, qtbot):
    window.budget.assume(*LARGE_NOT_HEAVY)
    points, faces, _ = tessellate_teapot(64)                 # 262k triangles: large for the view
    window.view.set_mesh(CourseMesh(points, faces, vertex_normals(points, faces, "angle")))
    scene = window.view.scene
    assert scene.wait_for_lod(timeout=120)
    slider = window.panel.sliders["ks"].slider
    slider.setValue(200)                                     # ks 0.2, still: the full mesh
    full = window.view.image()
    slider.sliderPressed.emit()                              # the user grabs the handle
    assert scene.lod_shown
    assert window.statusBar().frame.text().endswith(" LOD")
    slider.setValue(300)                                     # drags it, and back
    slider.setValue(200)
    assert window.state.ks == 0.2 and scene.lod_shown
    moving = window.view.image()
    assert not np.array_equal(moving, full)                  # what is drawn is the stand-in
    slider.sliderReleased.emit()
    assert not scene.lod_shown
    assert not window.statusBar().frame.text().endswith(" LOD")
    np.testing.assert_array_equal(window.view.image(), full)  # still: the full mesh, pixel for pixel


def test_camera_drag_switches_the_stand_in_in_and_out(window, qtbot):
    window.budget.assume(*LARGE_NOT_HEAVY)
    points, faces, _ = tessellate_teapot(64)
    window.view.set_mesh(CourseMesh(points, faces, vertex_normals(points, faces, "angle")))
    window.state.camera = "orbit"                            # course mode has no camera drag
    scene = window.view.scene
    assert scene.wait_for_lod(timeout=120)
    view = window.view
    w, h = view.viewport_size()
    qtbot.mousePress(view.plotter, QtCore.Qt.MouseButton.LeftButton, pos=QtCore.QPoint(w // 2, h // 2))
    qtbot.mouseMove(view.plotter, QtCore.QPoint(w // 2 + 30, h // 2))
    assert scene.lod_shown
    qtbot.mouseRelease(view.plotter, QtCore.Qt.MouseButton.LeftButton, pos=QtCore.QPoint(w // 2 + 30, h // 2))
    assert not scene.lod_shown
    assert scene.triangles_shown == len(faces)
