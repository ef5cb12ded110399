"""The lights in the shading state, its JSON and `shading-lab render`: several lights, the old
single-light files, one-line errors naming the light and the field; the subdivided sphere."""
from __future__ import annotations

import json

import numpy as np
import pytest
from PIL import Image

from meshio_course.surfaces import SubdividedSphere
from shading_lab.cli import render as render_command
from shading_lab.core.light import Light
from shading_lab.core.state import MAX_LIGHTS, ShadingState, ShadingStateError
from shading_lab.render.headless import render_image
from shading_lab.render.tessellation import mesher
from tests.helpers import TEAPOT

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


# --------------------------------------------------------------------------- the command
def _run(argv, capsys):
    rc = render_command.main(argv)
    return rc, capsys.readouterr().err


def test_repeated_light_options_make_several_lights(tmp_path, capsys):
    out = tmp_path / "two.png"
    rc, err = _run([str(TEAPOT), "-o", str(out), "--size", "64x48",
                    "--light", "2,2,4:ld=0.8,0.6,0.4", "--light=-3,1,2:directional:ld=0.2,0.3,0.9:la=0,0,0",
                    "--light", "0,3,1:spot=0,-3,-1:cutoff=20:exponent=4:att=1,0.1,0.01", "--specular", "blinn"],
                   capsys)
    assert rc == 0 and err == ""
    st = ShadingState(specular="blinn", lights=[
        {"position": (2, 2, 4), "ld": (0.8, 0.6, 0.4)},
        {"position": (-3, 1, 2), "positional": False, "ld": (0.2, 0.3, 0.9), "la": (0, 0, 0)},
        {"position": (0, 3, 1), "spot": True, "spot_direction": (0, -3, -1), "spot_cutoff": 20,
         "spot_exponent": 4, "attenuation": (1, 0.1, 0.01)}])
    import meshio_course
    expect = render_image(meshio_course.read(TEAPOT), st, (64, 48))
    assert (np.asarray(Image.open(out)) == expect).all()


def test_light_options_change_the_state_files_lights_and_keep_the_rest(tmp_path, capsys):
    state = tmp_path / "s.json"
    ShadingState(lights=[{"ld": (0.3, 0.3, 0.3)}, {"position": (0, 4, 0)}]).save(state)
    out = tmp_path / "x.png"
    rc, _ = _run([str(TEAPOT), "-o", str(out), "--size", "32x24", "--state", str(state), "--light", "1,1,1",
                  "--ls", "0.2,0.2,0.2"], capsys)
    assert rc == 0
    st = ShadingState(lights=[{"ld": (0.3, 0.3, 0.3), "position": (1, 1, 1), "ls": (0.2, 0.2, 0.2)},
                              {"position": (0, 4, 0)}])
    import meshio_course
    assert (np.asarray(Image.open(out)) == render_image(meshio_course.read(TEAPOT), st, (32, 24))).all()


@pytest.mark.parametrize("spec, fragment", [
    ("1,2", "lights[0].position: expected three numbers"),
    ("1,2,3:cutoff=95", "lights[0].spot_cutoff: expected a number in [0, 90]"),
    ("1,2,3:att=0,0,1", "lights[0].attenuation"),
    ("1,2,3:glow=1", "--light 1 (lights[0]): unknown item 'glow=1'"),
    ("1,2,3:directional:spot=0,0,-1", "lights[0].spot: a spotlight must be positional"),
    ("1,2,3:exponent=x", "spot_exponent: expected a number"),
])
def test_bad_light_options_get_one_line(tmp_path, capsys, spec, fragment):
    rc, err = _run([str(TEAPOT), "-o", str(tmp_path / "x.png"), "--light", spec], capsys)
    assert rc == 2 and err.startswith("shading-lab: error: ") and err.count("\n") == 1
    assert fragment in err
    assert not (tmp_path / "x.png").exists()


def test_too_many_light_options(tmp_path, capsys):
    rc, err = _run([str(TEAPOT), "-o", str(tmp_path / "x.png")] + ["--light", "1,1,1"] * 9, capsys)
    assert rc == 2 and "at most 8 lights" in err


def test_render_a_built_in_surface(tmp_path, capsys):
    out = tmp_path / "s.png"
    rc, err = _run(["--surface", "sphere-tetra", "--level", "2", "-o", str(out), "--size", "48x36",
                    "--interp", "flat"], capsys)
    assert rc == 0 and err == ""
    expect = render_image(mesher("sphere-tetra")(2), ShadingState(interpolation="flat"), (48, 36))
    assert (np.asarray(Image.open(out)) == expect).all()
    rc, err = _run(["--surface", "sphere-tetra", "--level", "12", "-o", str(out)], capsys)
    assert rc == 2 and "subdivision level must be 0 to 8" in err


# --------------------------------------------------------------------------- the subdivided sphere
@pytest.mark.slow
@pytest.mark.parametrize("level", range(0, 9))
def test_the_subdivided_tetrahedron_is_a_closed_outward_sphere(level):
    p, f = SubdividedSphere().tessellate(level)
    assert len(f) == 4 * 4 ** level and len(p) == 2 * 4 ** level + 2       # Euler: V = F/2 + 2
    np.testing.assert_allclose(np.linalg.norm(p, axis=1), 1.0, atol=1e-12)
    fn = np.cross(p[f[:, 1]] - p[f[:, 0]], p[f[:, 2]] - p[f[:, 0]])
    assert (np.einsum("ij,ij->i", fn, p[f].mean(axis=1)) > 0).all()
    edges = np.sort(np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]), axis=1)
    _, counts = np.unique(edges, axis=0, return_counts=True)
    assert (counts == 2).all()
    if level == 0:         # Angel's tetrahedron: (0, 0, 1) and three points at z = -1/3
        assert sorted(np.round(p[:, 2], 6)) == [-0.333333] * 3 + [1.0]


def test_the_subdivided_sphere_mesh_has_the_exact_normals():
    m = mesher("sphere-tetra")(3)
    np.testing.assert_allclose(m.normals, m.points, atol=1e-12)
