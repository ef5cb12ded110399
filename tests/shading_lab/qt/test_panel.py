"""The lighting panel: every slider and choice edits the one state, the state moves the widgets,
and the picture on screen follows the formula (the NumPy oracle)."""
from __future__ import annotations

import json
import math

import numpy as np
import pytest
from PySide6 import QtGui

from shading_lab.core.state import PRESETS, ShadingState

from .conftest import compare_with_oracle

TOL_MEAN, TOL_P99 = 1.0, 3.0   # in 1/255, interior pixels (silhouette masked by 2 px)


def _check_picture(view):
    mean, p99, frame = compare_with_oracle(view)
    assert mean <= TOL_MEAN and p99 <= TOL_P99, (mean, p99)
    return frame


@pytest.mark.parametrize("name, position, expected, vtk_getter", [
    ("ka", 600, 0.6, lambda s: s.property.GetAmbient()),
    ("kd", 250, 0.25, lambda s: s.property.GetDiffuse()),
    ("ks", 0, 0.0, lambda s: s.property.GetSpecular()),
    # shininess: position 0 is 0, positions 1..1000 logarithmic over 1..100000
    ("shininess", 450, 10 ** (5 * 449 / 999), lambda s: s.property.GetSpecularPower()),
])
def test_slider_moves_state_vtk_and_pixels(window, name, position, expected, vtk_getter):
    view = window.view
    before = view.image()
    w = window.panel.sliders[name]
    w.slider.setValue(position)                       # as a drag does: valueChanged
    assert getattr(window.state, name) == pytest.approx(expected, rel=1e-3, abs=1e-3)
    assert w.spin.value() == pytest.approx(expected, rel=1e-3, abs=1e-3)
    assert vtk_getter(view.scene) == pytest.approx(min(expected, 128), rel=1e-3, abs=1e-3)
    after = _check_picture(view)
    assert np.abs(after.astype(int) - before.astype(int)).max() > 10   # the picture did change


def test_ka_brightens_the_unlit_side_by_ka_la(window):
    """Only ambient light reaches a pixel the light does not see: its value is ka*La*colour."""
    # light behind: the front is unlit; a coloured La shows the mapping keeps it (VTK drops it)
    window.state.update(light_position=(0.0, 0.0, -10.0), ks=0.0, la=(1.0, 0.6, 0.3))
    view = window.view
    for ka in (0.2, 0.8):
        window.panel.sliders["ka"].spin.setValue(ka)
        frame = view.image()
        h, w, _ = frame.shape
        centre = frame[h // 2 - 3:h // 2 + 3, w // 2 - 3:w // 2 + 3].reshape(-1, 3).astype(float)
        expected = 255 * ka * np.asarray(window.state.la) * np.asarray(window.state.color)
        assert np.abs(centre - expected).max() <= 2.0, (ka, centre.mean(axis=0), expected)


def test_spin_box_moves_slider_and_state(window):
    w = window.panel.sliders["shininess"]
    w.spin.setValue(100.0)
    assert window.state.shininess == 100.0
    assert w.slider.value() == 1 + round(999 * math.log(100) / math.log(100000))


def test_state_moves_widgets_two_way(window):
    p = window.panel
    window.state.update(ka=0.33, shininess=500.0, light_position=(1.0, -2.0, 3.5), interpolation="flat",
                        normals_source="max", crease_angle=40.0, camera="orbit", light_positional=False)
    assert p.sliders["ka"].spin.value() == pytest.approx(0.33)
    assert p.sliders["ka"].slider.value() == 330
    assert p.sliders["shininess"].spin.value() == pytest.approx(500.0)
    assert [s.value() for s in p.lights.position] == [1.0, -2.0, 3.5]
    assert p.interpolation.currentData() == "flat"
    assert p.normals_source.currentData() == "max"
    assert p.crease.value() == 40.0
    assert p.camera.currentData() == "orbit"
    assert p.lights.kind.currentData() is False


def test_preset_moves_sliders(window):
    p = window.panel
    p.preset.setCurrentText("metal")
    p.apply_preset_button.click()
    metal = PRESETS["metal"]
    assert window.state.ks == metal["ks"]
    assert p.sliders["ks"].spin.value() == pytest.approx(metal["ks"])
    assert p.sliders["shininess"].spin.value() == pytest.approx(metal["shininess"])
    p.preset.setCurrentText("lecture")
    p.apply_preset_button.click()
    assert p.sliders["ks"].spin.value() == pytest.approx(ShadingState().ks)


def test_state_json_save_and_load_through_dialogs(window, tmp_path, qtbot):
    p = window.panel
    window.state.update(ka=0.42, color=(0.1, 0.2, 0.3))
    dlg = p.save_state_dialog()
    target = tmp_path / "mine.json"
    dlg.selectFile(str(target))
    dlg.accept()
    data = json.loads(target.read_text())
    assert data["ka"] == 0.42 and data["color"] == [0.1, 0.2, 0.3]
    window.state.update(ka=0.9)
    dlg = p.load_state_dialog()
    dlg.selectFile(str(target))
    dlg.accept()
    assert window.state.ka == 0.42 and p.sliders["ka"].spin.value() == pytest.approx(0.42)
    # a broken file: a message, the state untouched
    bad = tmp_path / "bad.json"
    bad.write_text('{"ka": 7}')
    assert p.load_state_file(str(bad)) is False
    assert "ka" in window.last_message.text() and "bad.json" in window.last_message.text()
    assert window.state.ka == 0.42


@pytest.mark.parametrize("field, value", [("interpolation", "flat"), ("interpolation", "gouraud"),
                                          ("normals_source", "constant"), ("terms", "specular"),
                                          ("camera", "orbit")])
def test_choices_change_state_and_picture(window, field, value):
    combo = window.panel.combos[field]
    before = window.view.image()
    combo.setCurrentIndex(combo.findData(value))
    assert getattr(window.state, field) == value
    after = _check_picture(window.view)
    assert np.abs(after.astype(int) - before.astype(int)).max() > 10


def test_colour_picker_sets_material_colour(window, qtbot):
    button = window.panel.colors["color"]
    dlg = button.open_dialog()
    dlg.setCurrentColor(QtGui.QColor(0, 128, 255))
    dlg.accept()
    assert window.state.color == pytest.approx((0.0, 128 / 255, 1.0), abs=1e-3)
    assert window.view.scene.property.GetDiffuseColor() == pytest.approx((0.0, 128 / 255, 1.0), abs=1e-3)
    _check_picture(window.view)


def test_light_position_and_wireframe(window):
    p = window.panel
    p.lights.position[0].setValue(-3.0)
    assert window.state.light_position[0] == -3.0
    assert window.view.scene.lights.vtk_lights[0].GetPosition()[0] == -3.0
    _check_picture(window.view)
    r = p.representation
    r.setCurrentIndex(r.findData("wireframe"))
    assert window.view.scene.property.GetRepresentation() == 1   # VTK_WIREFRAME


@pytest.mark.parametrize("name, rgb", [("la", (0, 0, 255)), ("ld", (255, 128, 0)), ("ls", (0, 255, 0))])
def test_light_colour_pickers_set_the_light_and_the_picture(window, name, rgb):
    """La, Ld and Ls through their colour dialogs: the state takes the colour and the picture
    still follows the formula (the oracle), so VTK got each light colour where it belongs."""
    window.state.update(ka=0.4)                   # make the ambient term visible too
    before = window.view.image()
    dlg = window.panel.lights.colors[name].open_dialog()
    dlg.setCurrentColor(QtGui.QColor(*rgb))
    dlg.accept()
    assert getattr(window.state, name) == pytest.approx(tuple(c / 255 for c in rgb), abs=1e-3)
    after = _check_picture(window.view)
    assert np.abs(after.astype(int) - before.astype(int)).max() > 10


@pytest.mark.parametrize("axis, value", [(1, -2.5), (2, 0.5)])
def test_light_y_and_z_spin_boxes(window, axis, value):
    window.panel.lights.position[axis].setValue(value)
    assert window.state.light_position[axis] == value
    assert window.view.scene.lights.vtk_lights[0].GetPosition()[axis] == value
    _check_picture(window.view)


def test_directional_light_and_crease_angle(window):
    p = window.panel
    p.lights.kind.setCurrentIndex(p.lights.kind.findData(False))
    assert window.state.light_positional is False
    assert not window.view.scene.lights.vtk_lights[0].GetPositional()
    _check_picture(window.view)
    cells = window.view.scene._poly.GetNumberOfPoints()
    p.crease.setValue(40.0)                       # the spout and handle seams split
    assert window.state.crease_angle == 40.0
    assert window.view.scene._poly.GetNumberOfPoints() > cells
    _check_picture(window.view)


@pytest.mark.parametrize("field, value", [("interpolation", "phong"), ("normals_source", "area"),
                                          ("normals_source", "angle"), ("normals_source", "max")])
def test_other_choices_match_the_oracle(window, field, value):
    combo = window.panel.combos[field]
    if getattr(window.state, field) == value:     # start elsewhere so that the choice changes
        combo.setCurrentIndex(combo.findData("flat" if field == "interpolation" else "constant"))
    combo.setCurrentIndex(combo.findData(value))
    assert getattr(window.state, field) == value
    _check_picture(window.view)
