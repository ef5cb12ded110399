"""ShadingState: validation, notifications, JSON round trip, presets."""
from __future__ import annotations

import json

import pytest

from shading_lab.core.state import FIELDS, PRESETS, ShadingState, ShadingStateError


def test_defaults_and_coefficients():
    st = ShadingState()
    Ka, Kd, Ks = st.coefficients()
    assert Ka == pytest.approx(tuple(0.1 * c for c in st.color))
    assert Kd == pytest.approx(tuple(0.7 * c for c in st.color))
    assert Ks == pytest.approx((0.5, 0.5, 0.5))
    st.ks_color = (1.0, 0.0, 0.5)
    assert st.coefficients()[2] == pytest.approx((0.5, 0.0, 0.25))


@pytest.mark.parametrize("field,value", [("ka", 1.5), ("ka", -0.1), ("ka", "0.3"), ("ka", True),
                                         ("shininess", float("nan")), ("color", (1, 2)),
                                         ("color", (0.1, 0.2, 2.0)), ("light_position", "1,a,3"),
                                         ("interpolation", "smooth"), ("light_positional", 1),
                                         ("nonsense", 1)])
def test_bad_values_are_refused_with_the_field_named(field, value):
    st = ShadingState()
    before = st.to_dict()
    with pytest.raises(ShadingStateError) as e:
        st.update(**{field: value})
    assert field in str(e.value)
    assert st.to_dict() == before


def test_update_validates_everything_first_and_notifies_once():
    st = ShadingState()
    seen = []
    unsub = st.subscribe(seen.append)
    with pytest.raises(ShadingStateError):
        st.update(ka=0.2, kd=7)
    assert st.ka == 0.1 and seen == []
    st.update(ka=0.2, kd=0.3, ks=0.5)            # ks unchanged
    assert seen == [{"ka", "kd"}]
    st.light_position = "1,2,3"
    assert st.light_position == (1.0, 2.0, 3.0)
    unsub()
    st.ka = 0.9
    assert len(seen) == 2


def test_json_round_trip(tmp_path):
    st = ShadingState(ka=0.25, ld=(1, 0.5, 0.2), interpolation="gouraud", ks_color=(0.1, 0.2, 0.3))
    path = tmp_path / "s.json"
    st.save(path)
    assert ShadingState.load(path) == st
    assert ShadingState.from_dict(json.loads(st.to_json())) == st
    assert set(json.loads(path.read_text())) == set(FIELDS)


def test_load_errors_name_the_file(tmp_path):
    p = tmp_path / "bad.json"
    p.write_text('{"ka": 0.1,\n "kd": }')
    with pytest.raises(ShadingStateError, match=r"bad.json:2:"):
        ShadingState.load(p)
    p.write_text('{"ka": 3}')
    with pytest.raises(ShadingStateError, match=r"bad.json: ka"):
        ShadingState.load(p)
    with pytest.raises(ShadingStateError, match="cannot read"):
        ShadingState.load(tmp_path / "missing.json")
    p.write_text("[1, 2]")
    with pytest.raises(ShadingStateError, match="JSON object"):
        ShadingState.load(p)


def test_presets_keep_the_view_settings():
    st = ShadingState(interpolation="flat", camera="orbit")
    for name in PRESETS:
        st.apply_preset(name)
        assert st.interpolation == "flat" and st.camera == "orbit"
    st.apply_preset("plastic")
    assert st.shininess == 64.0
    with pytest.raises(ShadingStateError):
        st.apply_preset("nope")


@pytest.mark.parametrize("text, fragment", [
    ("[" * 100_000 + "]" * 100_000, "nested too deeply"),
    ('{"ka": 1' + "0" * 400 + "}", "ka: expected a number in [0, 1], got a number too large to hold"),
    ('{"ka": 1' + "0" * 5000 + "}", "a number with too many digits"),
    ('{"light_position": [1' + "0" * 400 + ", 0, 0]}", "light_position[0]: expected a number"),
])
def test_state_files_that_once_raised_get_one_line(tmp_path, text, fragment):
    path = tmp_path / "state.json"
    path.write_text(text)
    with pytest.raises(ShadingStateError) as info:
        ShadingState.load(path)
    message = str(info.value)
    assert message.startswith(f"{path}: ") and "\n" not in message and fragment in message
    assert len(message) < 200


def test_render_with_a_deeply_nested_state_file_exits_2_on_one_line(tmp_path, teapot_path):
    import subprocess
    import sys
    path = tmp_path / "state.json"
    path.write_text("[" * 100_000 + "]" * 100_000)
    r = subprocess.run([sys.executable, "-m", "shading_lab", "render", str(teapot_path), "-o",
                        str(tmp_path / "x.png"), "--state", str(path)], capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and "nested too deeply" in r.stderr
    assert not (tmp_path / "x.png").exists()
