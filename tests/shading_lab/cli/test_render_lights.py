"""`shading-lab render`'s lights: repeated --light options make several lights, they change a
state file's lights and keep the rest, bad ones get one line; --surface draws a built-in surface."""
from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from shading_lab.cli import render as render_command
from shading_lab.core.state import ShadingState
from shading_lab.render.headless import render_image
from shading_lab.render.tessellation import mesher
from tests.helpers import TEAPOT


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
