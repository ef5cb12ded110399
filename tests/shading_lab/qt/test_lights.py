"""The Lights box of the lighting dock, the specular switch, the light glyphs and the readout per
light: every control edits the one state and the picture on screen follows the formula (the
NumPy oracle)."""
from __future__ import annotations

import numpy as np
import pytest
from PySide6 import QtCore, QtGui

from shading_lab.core.state import MAX_LIGHTS
from tests import oracle

from .conftest import compare_with_oracle

TOL_MEAN, TOL_P99 = 1.0, 3.0   # in 1/255, interior pixels (silhouette masked by 2 px)


def _check_picture(view):
    mean, p99, frame = compare_with_oracle(view)
    assert mean <= TOL_MEAN and p99 <= TOL_P99, (mean, p99)
    return frame


def test_add_select_and_remove_lights(window):
    box = window.panel.lights
    for n in range(2, MAX_LIGHTS + 1):
        assert box.add_light()
        assert len(window.state.lights) == n and box.list.currentRow() == n - 1
    assert not box.add_button.isEnabled() and not box.add_light()
    assert len(window.state.lights) == MAX_LIGHTS
    box.list.setCurrentRow(3)
    assert box.remove_light() and len(window.state.lights) == MAX_LIGHTS - 1
    while len(window.state.lights) > 1:
        box.remove_light()
    assert not box.remove_button.isEnabled() and not box.remove_light()
    assert box.list.count() == 1


def test_the_selected_lights_controls_edit_that_light_and_the_picture(window):
    box = window.panel.lights
    box.add_light()                                      # light 1, mirrored to the left
    assert window.state.lights[1].position == (-2.0, 2.0, 4.0)
    dlg = box.colors["ld"].open_dialog()
    dlg.setCurrentColor(QtGui.QColor(60, 120, 255))
    dlg.accept()
    assert window.state.lights[1].ld == pytest.approx((60 / 255, 120 / 255, 1.0), abs=1e-3)
    assert window.state.lights[0].ld == (1.0, 1.0, 1.0)
    box.position[1].setValue(-1.5)
    box.attenuation[2].setValue(0.1)
    assert window.state.lights[1].position == (-2.0, -1.5, 4.0)
    assert window.state.lights[1].attenuation == (1.0, 0.0, 0.1)
    _check_picture(window.view)
    box.list.setCurrentRow(0)                            # the controls now show light 0
    assert box.position[1].value() == 2.0 and box.attenuation[2].value() == 0.0
    box.on.setChecked(False)
    assert window.state.lights[0].on is False and "off" in box.list.item(0).text()
    _check_picture(window.view)


def test_a_spotlight_from_the_box(window):
    box = window.panel.lights
    for s, v in zip(box.position, (0.0, 0.0, 3.0)):
        s.setValue(v)
    assert not box.cutoff.isEnabled()
    box.spot.setChecked(True)
    assert box.cutoff.isEnabled()
    for s, v in zip(box.spot_axis, (0.0, 0.0, -1.0)):
        s.setValue(v)
    box.cutoff.setValue(15.0)
    box.exponent.setValue(4.0)
    light = window.state.lights[0]
    assert light.spot and light.spot_direction == (0.0, 0.0, -1.0) and light.spot_cutoff == 15.0
    assert light.spot_exponent == 4.0
    vl = window.view.scene.lights.vtk_lights[0]
    assert vl.GetConeAngle() == 15.0 and vl.GetExponent() == 4.0
    frame = window.view.image()
    # the cone lights the middle and leaves the rim with the ambient term alone
    w, h = window.view.viewport_size()
    assert frame[h // 2, w // 2].sum() > frame.reshape(-1, 3).min(axis=0).sum() + 60
    _check_picture(window.view)
    box.kind.setCurrentIndex(box.kind.findData(False))     # directional: the cone goes with it
    assert not window.state.lights[0].positional and not window.state.lights[0].spot
    assert not box.spot.isEnabled()


def test_the_specular_switch(window):
    combo = window.panel.specular
    combo.setCurrentIndex(combo.findData("blinn"))
    assert window.state.specular == "blinn"
    window.state.update(shininess=64.0)
    _check_picture(window.view)


def test_a_glyph_for_each_light(window):
    box = window.panel.lights
    actors = window.view.overlay.actors["lights"]
    assert len(actors) == 1                                   # the default positional light: a ball
    box.add_light()
    box.kind.setCurrentIndex(box.kind.findData(False))       # light 1 directional: an arrow
    box.add_light()
    box.spot.setChecked(True)                                 # light 2 a spot: a ball and an arrow
    assert len(window.view.overlay.actors["lights"]) == 4
    window.panel.overlay_boxes["lights"].setChecked(False)
    assert window.view.overlay.actors["lights"] == []


def test_the_readout_shows_each_light(window, qtbot):
    window.panel.overlay_boxes["lights"].setChecked(False)
    window.state.update(lights=[{"position": (2.0, 2.0, 4.0)},
                                {"position": (-3.0, 1.0, 2.0), "ld": (0.3, 0.5, 0.9), "attenuation": (1, 0.2, 0.0)},
                                {"on": False}], specular="blinn")
    view = window.view
    w, h = view.viewport_size()
    x, y = w // 2, int(h * 0.55)
    qtbot.mouseClick(view.plotter, QtCore.Qt.MouseButton.LeftButton, pos=QtCore.QPoint(x, y))
    qtbot.waitUntil(lambda: window.readout.probe is not None)
    readout = window.readout
    assert [readout.light.itemData(i) for i in range(readout.light.count())] == [0, 1]   # the ones that are on
    want = oracle.probe(view.mesh, window.state, (w, h), x, y)
    readout.light.setCurrentIndex(1)
    second = want["lights"][1]
    assert readout.labels["l"].text() == "(" + ", ".join(f"{v:.3f}" for v in second["l"]) + ")"
    assert readout.labels["h"].text() == "(" + ", ".join(f"{v:.3f}" for v in second["h"]) + ")"
    assert readout.labels["factors"].text() == f"{second['att']:.3f}, {second['spot']:.3f}"
    assert second["att"] < 1.0
    total = sum(np.asarray(x["diffuse"]) for x in want["lights"])
    assert np.allclose(readout.probe["diffuse"], total, atol=1e-12)
    assert view.vector_light == 1
    l_arrow = view.overlay.actors["vectors"][1:]
    assert len(l_arrow) == 4                                  # l, v, n and h (Blinn-Phong)
