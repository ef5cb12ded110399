"""The page's lighting panel (`web.panel`): one control per option declaration, in their order,
each showing a state value and giving it back unchanged; the logarithmic slider's notches."""
from __future__ import annotations

import pytest

from shading_lab.core.light import Light
from shading_lab.core.options import LIGHT_OPTIONS, STATE_OPTIONS
from shading_lab.core.state import ShadingState
from shading_lab.web import panel


def test_every_option_has_one_control_in_declaration_order():
    assert [c.option.name for c in panel.controls()] == [n for n, o in STATE_OPTIONS.items() if o.kind != "lights"]
    assert [c.option.name for c in panel.light_controls()] == list(LIGHT_OPTIONS)
    kinds = {c.option.name: c.widget for c in panel.controls()}
    assert kinds["ks"] == "slider" and kinds["shininess"] == "log" and kinds["specular"] == "select"
    assert {c.widget for c in panel.light_controls()} <= {"slider", "switch", "text"}


def test_what_a_control_shows_goes_back_to_the_same_state():
    state, light = ShadingState(ka_color=(0.2, 0.3, 0.4)), Light()
    for controls, owner in ((panel.controls(), state), (panel.light_controls(), light)):
        for c in controls:
            value = getattr(owner, c.option.name)
            assert c.option.check(c.option.name, panel.from_page(c.option, panel.to_page(c.option, value))) == value


def test_an_empty_optional_colour_is_none_and_a_bad_text_is_the_states_to_refuse():
    o = STATE_OPTIONS["ks_color"]
    assert panel.from_page(o, " ") is None and panel.to_page(o, None) == ""
    with pytest.raises(ValueError):
        ShadingState(color=panel.from_page(STATE_OPTIONS["color"], "1, 2"))


def test_the_select_entries_are_the_declared_choices():
    c = next(c for c in panel.controls() if c.option.name == "interpolation")
    assert [i["value"] for i in c.items()] == ["flat", "gouraud", "phong"]


def test_the_log_slider_spans_lo_to_hi_and_inverts():
    o = STATE_OPTIONS["shininess"]
    assert panel.log_position(o, 0.0) == 0 and panel.log_value(o, 0) == 0.0
    assert panel.log_position(o, o.hi) == panel.LOG_NOTCHES and panel.log_value(o, panel.LOG_NOTCHES) == o.hi
    for value in (1.0, 8.0, 32.0, 128.0, 5000.0):
        back = panel.log_value(o, panel.log_position(o, value))
        assert abs(back - value) / value < 0.01
