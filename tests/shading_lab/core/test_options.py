"""The declarations of the shading options: the state, the light and docs/shading.md all read them,
and a value outside a declared range is refused with the state's one-line message."""
from __future__ import annotations

import dataclasses

import pytest

from shading_lab.core.light import Light, make_light
from shading_lab.core.options import LIGHT_OPTIONS, STATE_OPTIONS, markdown_table
from shading_lab.core.state import FIELDS, ShadingState, ShadingStateError
from tests.helpers import ROOT

NUMBERS = [o for o in STATE_OPTIONS.values() if o.kind == "number"]
LIGHT_NUMBERS = [o for o in LIGHT_OPTIONS.values() if o.kind == "number"]


def test_the_table_in_docs_shading_md_is_the_generated_one():
    text = (ROOT / "docs" / "shading.md").read_text(encoding="utf-8")
    assert text.endswith("\n\n" + markdown_table()), "regenerate it: shading_lab.core.options.markdown_table()"
    assert text.count("| option | default |") == 2


def test_the_state_and_the_light_take_their_fields_and_defaults_from_the_declarations():
    assert list(FIELDS) == list(STATE_OPTIONS)
    state = ShadingState()
    for name, o in STATE_OPTIONS.items():
        if o.kind != "lights":
            assert getattr(state, name) == o.default == FIELDS[name][0]
            assert FIELDS[name][2] == o.help
    assert [f.name for f in dataclasses.fields(Light)] == list(LIGHT_OPTIONS)
    assert dataclasses.asdict(Light()) == {name: o.default for name, o in LIGHT_OPTIONS.items()}


def test_every_declaration_is_complete():
    for o in [*STATE_OPTIONS.values(), *LIGHT_OPTIONS.values()]:
        assert o.help.strip(), o.name
        if o.kind in ("number", "vector", "color", "attenuation", "direction"):
            assert o.lo is not None and o.hi is not None and o.lo < o.hi, o.name
            if o.default is not None:
                assert o.check(o.name, o.default) == o.default, o.name
        if o.kind == "choice":
            assert o.default in o.choices and len(o.labels()) == len(o.choices), o.name
        if o.scale == "log":
            assert o.log_from is not None and o.lo < o.log_from < o.hi, o.name


@pytest.mark.parametrize("o", NUMBERS, ids=lambda o: o.name)
def test_a_state_number_outside_its_range_is_refused(o):
    for bad in (o.lo - 1, o.hi + 1):
        with pytest.raises(ShadingStateError, match=rf"^{o.name}: expected a number in \[{o.lo:g}, {o.hi:g}\], "
                                                    rf"got {bad!r}$"):
            ShadingState(**{o.name: bad})
    assert getattr(ShadingState(**{o.name: o.hi}), o.name) == o.hi


@pytest.mark.parametrize("o", LIGHT_NUMBERS, ids=lambda o: o.name)
def test_a_light_number_outside_its_range_is_refused(o):
    with pytest.raises(ShadingStateError, match=rf"^lights\[0\]\.{o.name}: expected a number in "
                                                rf"\[{o.lo:g}, {o.hi:g}\], got {o.hi + 1!r}$"):
        ShadingState().set_light(0, **{o.name: o.hi + 1})


def test_a_colour_component_outside_its_range_is_refused():
    with pytest.raises(ShadingStateError, match=r"^lights\[0\]\.ld\[1\]: expected a number in \[0, 10\], got 11"):
        make_light({"ld": (1, 11, 1)}, "lights[0]")
    with pytest.raises(ShadingStateError, match=r"^color\[0\]: expected a number in \[0, 1\], got 2"):
        ShadingState(color=(2, 0, 0))


def test_a_log_slider_puts_lo_first_then_decades_evenly():
    from shading_lab.core.options import log_notch, log_value
    # shininess' slider: 0 at notch 0, then 1 to 1e5 over notches 1-1000 (five decades)
    assert log_notch(0.0, 0.0, 1e5, 1.0) == 0 and log_value(0, 0.0, 1e5, 1.0) == 0.0
    assert log_notch(0.5, 0.0, 1e5, 1.0) == 0                       # below the log range: lo's notch
    assert log_notch(1.0, 0.0, 1e5, 1.0) == 1 and log_value(1, 0.0, 1e5, 1.0) == 1.0
    assert log_notch(100.0, 0.0, 1e5, 1.0) == 401                   # 2 of 5 decades: 1 + 0.4 * 999
    assert log_notch(1e5, 0.0, 1e5, 1.0) == 1000 and log_notch(1e9, 0.0, 1e5, 1.0) == 1000
    assert abs(log_value(1000, 0.0, 1e5, 1.0) - 1e5) < 1e-9
    assert abs(log_value(500.5, 0.0, 1e5, 1.0) - 10 ** 2.5) < 1e-9  # halfway in notches: halfway in decades
    assert abs(log_value(11, 0.0, 100.0, 1.0, notches=21) - 10.0) < 1e-12
