"""The lights in the shading state and its JSON: several lights, the old single-light files,
one-line errors naming the light and the field."""
from __future__ import annotations

import json

import pytest

from shading_lab.core.light import Light
from shading_lab.core.state import MAX_LIGHTS, ShadingState, ShadingStateError

# a state file as the program wrote it before there were several lights
OLD_FILE = {"ka": 0.2, "kd": 0.6, "ks": 0.4, "shininess": 12.0, "color": [0.5, 0.6, 0.7], "ka_color": None,
            "kd_color": None, "ks_color": None, "la": [0.1, 0.2, 0.3], "ld": [0.9, 0.8, 0.7],
            "ls": [0.4, 0.5, 0.6], "light_position": [-1.0, 2.0, 3.0], "light_positional": False,
            "camera_position": [0.0, 0.0, 5.0], "interpolation": "gouraud", "normals_source": "file",
            "crease_angle": 0.0, "camera": "course", "representation": "surface", "terms": "all",
            "background": [0.1, 0.1, 0.12]}


def test_a_state_file_from_before_several_lights_loads_unchanged(tmp_path):
    path = tmp_path / "old.json"
    path.write_text(json.dumps(OLD_FILE))
    st = ShadingState.load(path)
    assert len(st.lights) == 1
    assert st.lights[0] == Light(position=(-1.0, 2.0, 3.0), positional=False, la=(0.1, 0.2, 0.3),
                                 ld=(0.9, 0.8, 0.7), ls=(0.4, 0.5, 0.6))
    assert (st.ka, st.shininess, st.interpolation) == (0.2, 12.0, "gouraud")
    assert st.la == (0.1, 0.2, 0.3) and st.light_position == (-1.0, 2.0, 3.0) and st.light_positional is False


def test_lights_round_trip_through_json(tmp_path):
    st = ShadingState(specular="blinn", lights=[
        {"position": (1, 2, 3), "attenuation": (1, 0.2, 0.05)},
        {"position": (0, 3, 0), "spot": True, "spot_direction": (0, -1, 0), "spot_cutoff": 40, "spot_exponent": 3},
        {"positional": False, "on": False, "ld": (0.1, 0.2, 0.3)}])
    st.save(tmp_path / "s.json")
    data = json.loads((tmp_path / "s.json").read_text())
    assert [x["position"] for x in data["lights"]] == [[1, 2, 3], [0, 3, 0], [2, 2, 4]]
    assert "la" not in data and "light_position" not in data
    assert ShadingState.load(tmp_path / "s.json") == st


def test_light_zero_aliases_change_light_zero_and_notify_both_names():
    st = ShadingState(lights=[{}, {"position": (5, 5, 5)}])
    seen = []
    st.subscribe(seen.append)
    st.update(ld=(0.5, 0.5, 0.5), light_position=(0, 1, 2))
    assert st.lights[0].ld == (0.5, 0.5, 0.5) and st.lights[0].position == (0, 1, 2)
    assert st.lights[1].position == (5, 5, 5)
    assert seen == [{"lights", "ld", "light_position"}]
    st.set_light(1, on=False)
    assert seen[-1] == {"lights"} and st.lights[1].on is False


@pytest.mark.parametrize("lights, fragment", [
    ([{"attenuation": (0, 0, 1)}], "lights[0].attenuation: a + b d + c d^2 must stay above 0"),
    ([{}, {"attenuation": (1, -1, 0)}], "lights[1].attenuation"),
    ([{"attenuation": (1, 0, -0.1)}], "lights[0].attenuation"),
    ([{"attenuation": (1, -2, 1)}], "lights[0].attenuation"),          # b^2 = 4ac: zero at d = 1
    ([{}, {}, {"spot_cutoff": 120}], "lights[2].spot_cutoff: expected a number in [0, 90]"),
    ([{"spot": True, "positional": False}], "lights[0].spot: a spotlight must be positional"),
    ([{"spot_direction": (0, 0, 0)}], "lights[0].spot_direction: expected a direction"),
    ([{}, {"positional": False, "position": (0, 0, 0)}], "lights[1].position: a directional light shines"),
    ([{"colour": (1, 1, 1)}], "lights[0]: unknown field 'colour'"),
    ([{"ld": (1, 1)}], "lights[0].ld: expected three numbers"),
    ([{}] * (MAX_LIGHTS + 1), f"lights: expected 1 to {MAX_LIGHTS} lights, got {MAX_LIGHTS + 1}"),
    ([], "lights: expected 1 to 8 lights, got 0"),
    ("lamp", "lights: expected a list"),
])
def test_bad_lights_get_one_line_naming_the_light_and_the_field(lights, fragment):
    with pytest.raises(ShadingStateError) as e:
        ShadingState(lights=lights)
    assert fragment in str(e.value) and "\n" not in str(e.value)


def test_attenuation_that_stays_positive_is_accepted():
    st = ShadingState(lights=[{"attenuation": (1, -1, 0.3)}])          # b^2 < 4ac: above 0 everywhere
    assert st.lights[0].attenuation == (1.0, -1.0, 0.3)


def test_a_bad_light_in_a_state_file_names_the_file_light_and_field(tmp_path):
    path = tmp_path / "bad.json"
    path.write_text(json.dumps({"lights": [{}, {"spot_exponent": "lots"}]}))
    with pytest.raises(ShadingStateError) as e:
        ShadingState.load(path)
    assert str(e.value).startswith(f"{path}: lights[1].spot_exponent: expected a number")


def test_a_directional_light_at_the_origin_in_a_state_file_is_refused(tmp_path):
    """l = q/|q| is undefined at q = (0, 0, 0): the file is refused, not drawn as if lit from +z."""
    path = tmp_path / "zero.json"
    path.write_text(json.dumps({"lights": [{"position": [0, 0, 0], "positional": False}]}))
    with pytest.raises(ShadingStateError) as e:
        ShadingState.load(path)
    assert str(e.value).startswith(f"{path}: lights[0].position: a directional light")
    path.write_text(json.dumps({"light_position": [0, 0, 0], "light_positional": False}))
    with pytest.raises(ShadingStateError, match="lights.0..position: a directional light"):
        ShadingState.load(path)
    assert ShadingState(lights=[{"position": (0, 0, 0)}]).lights[0].positional     # a point light may sit there
