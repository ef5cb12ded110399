"""The Lighting dock's controls take their range, step, decimals, scale and tooltip from the one
declaration of each option (core/options.py), and a refused value is refused with the state's
own message. Reads both sides, changes nothing."""
from __future__ import annotations

import pytest

from shading_lab.core.options import LIGHT_OPTIONS, STATE_OPTIONS
from shading_lab.core.state import ShadingState
from shading_lab.qt.panels.lighting_dock import COLORS, COMBOS, SLIDERS, LightingPanel


@pytest.fixture
def panel(qtbot):
    p = LightingPanel(ShadingState())
    qtbot.addWidget(p)
    yield p
    p.detach()


def _spin_matches(spin, option, prefix=""):
    lo, hi = option.widget_range
    assert (spin.minimum(), spin.maximum()) == (lo, hi), option.name
    assert spin.singleStep() == option.step and spin.decimals() == option.decimals, option.name
    assert spin.suffix() == (f" {option.unit}" if option.unit else "") and spin.prefix() == prefix
    assert spin.toolTip() == option.tip() and option.tip().strip()


def test_each_slider_is_its_declaration(panel):
    for name in SLIDERS:
        o, w = STATE_OPTIONS[name], panel.sliders[name]
        assert (w.lo, w.hi) == o.widget_range == (o.lo, o.hi)
        assert w.log_from == (o.log_from if o.scale == "log" else None)
        _spin_matches(w.spin, o)
        assert w.toolTip() == w.slider.toolTip() == o.tip()
        assert w.spin.what == name


def test_the_range_in_a_tooltip_is_the_accepted_range():
    assert STATE_OPTIONS["ka"].tip() == "ka: ambient reflection coefficient, 0-1"
    assert STATE_OPTIONS["shininess"].tip().startswith("the specular exponent, 0-100000 ")
    assert "0-90 deg" in LIGHT_OPTIONS["spot_cutoff"].tip()
    assert "0-10 per channel" in LIGHT_OPTIONS["la"].tip()


def test_each_choice_and_colour_is_its_declaration(panel):
    for name in COMBOS:
        o, c = STATE_OPTIONS[name], panel.combos[name]
        assert [c.itemData(i) for i in range(c.count())] == list(o.choices)
        assert [c.itemText(i) for i in range(c.count())] == list(o.labels().values())
        assert c.toolTip() == o.tip()
    for name in COLORS:
        assert panel.colors[name].toolTip() == STATE_OPTIONS[name].tip()
    _spin_matches(panel.crease, STATE_OPTIONS["crease_angle"])


def test_each_light_control_is_its_declaration(panel):
    box = panel.lights
    for spins, name in ((box.position, "position"), (box.attenuation, "attenuation"),
                        (box.spot_axis, "spot_direction")):
        for s, axis in zip(spins, "xyz" if name != "attenuation" else "abc"):
            _spin_matches(s, LIGHT_OPTIONS[name], prefix=f"{axis} ")
    _spin_matches(box.cutoff, LIGHT_OPTIONS["spot_cutoff"])
    _spin_matches(box.exponent, LIGHT_OPTIONS["spot_exponent"])
    for name in ("la", "ld", "ls"):
        assert box.colors[name].toolTip() == LIGHT_OPTIONS[name].tip()
    assert box.on.toolTip() == LIGHT_OPTIONS["on"].tip() and box.spot.toolTip() == LIGHT_OPTIONS["spot"].tip()
    assert [box.kind.itemData(i) for i in range(box.kind.count())] == [True, False]
    assert box.kind.toolTip() == LIGHT_OPTIONS["positional"].tip()


def test_a_panel_range_is_never_wider_than_the_accepted_one():
    for o in [*STATE_OPTIONS.values(), *LIGHT_OPTIONS.values()]:
        if o.panel_range is not None:
            assert o.lo <= o.panel_range[0] < o.panel_range[1] <= o.hi, o.name


def test_an_edit_the_state_refuses_reports_the_states_message(panel):
    errors = []
    panel.error.connect(errors.append)
    panel.lights.error.connect(errors.append)
    panel.lights.attenuation[0].setValue(0.0)        # a = 0: the denominator vanishes at d = 0
    assert errors and errors[-1].startswith("lights[0].attenuation: a + b d + c d^2 must stay above 0")
    assert panel.lights.attenuation[0].value() == 1.0     # the box shows the state again
