"""`shading-lab render` refuses what it would otherwise ignore: each such option gets one line naming
it, exit 2, and no picture (`--level` without `--surface`, a cone without a spotlight, a directional
light at the origin, a level the surface cannot take, an output that is a folder)."""
from __future__ import annotations

import json

import pytest

from shading_lab.cli import render as render_command


def _refused(argv, capsys, tmp_path):
    rc = render_command.main(argv)
    err = capsys.readouterr().err
    assert rc == 2, err
    assert err.startswith("shading-lab: error: ") and err.count("\n") == 1, err
    assert not [p for p in tmp_path.rglob("*") if p.is_file() and p.suffix in (".png", ".jpg", ".tif")]
    return err


def test_level_without_surface_is_an_error(tmp_path, capsys):
    err = _refused(["-o", str(tmp_path / "x.png"), "--level", "3"], capsys, tmp_path)
    assert "--level" in err and "--surface" in err


def test_a_surface_and_a_file_together_is_an_error(tmp_path, capsys):
    mesh = tmp_path / "m.obj"
    mesh.write_text("3 1\n0 0 0\n1 0 0\n0 1 0\n0 1 2\n")
    err = _refused([str(mesh), "--surface", "torus", "-o", str(tmp_path / "x.png")], capsys, tmp_path)
    assert "--surface" in err and "m.obj" in err


@pytest.mark.parametrize("spec, named", [("0,0,3:cutoff=20:exponent=5", "cutoff= and exponent="),
                                         ("0,0,3:exponent=5", "exponent="),
                                         ("0,0,3:cutoff=20:off", "cutoff=")])
def test_a_cone_without_a_spotlight_is_an_error(tmp_path, capsys, spec, named):
    err = _refused(["-o", str(tmp_path / "x.png"), f"--light={spec}"], capsys, tmp_path)
    assert f"--light 1 (lights[0]): {named} shape a spotlight's cone" in err and "spot=" in err


def test_a_cone_on_a_spotlight_from_the_state_file_is_accepted(tmp_path, capsys):
    state = tmp_path / "s.json"
    state.write_text(json.dumps({"lights": [{"position": [0, 0, 3], "spot": True, "spot_direction": [0, 0, -1]}]}))
    out = tmp_path / "x.png"
    rc = render_command.main(["-o", str(out), "--size", "32x24", "--state", str(state), "--light", "0,0,3:cutoff=20"])
    assert rc == 0 and out.exists(), capsys.readouterr().err


def test_a_directional_light_at_the_origin_is_an_error_from_both_paths(tmp_path, capsys):
    err = _refused(["-o", str(tmp_path / "x.png"), "--light", "0,0,0:directional"], capsys, tmp_path)
    assert "lights[0].position: a directional light" in err
    err = _refused(["-o", str(tmp_path / "x.png"), "--light", "0,0,0", "--directional"], capsys, tmp_path)
    assert "lights[0].position: a directional light" in err
    state = tmp_path / "s.json"
    state.write_text(json.dumps({"lights": [{"position": [0, 0, 0], "positional": False}]}))
    err = _refused(["-o", str(tmp_path / "x.png"), "--state", str(state)], capsys, tmp_path)
    assert f"{state}: lights[0].position: a directional light" in err


@pytest.mark.parametrize("surface, level", [("torus", "-1"), ("sphere-tetra", "12")])
def test_a_bad_level_names_level(tmp_path, capsys, surface, level):
    err = _refused(["--surface", surface, "--level", level, "-o", str(tmp_path / "x.png")], capsys, tmp_path)
    assert err.startswith(f"shading-lab: error: --level {level} for --surface {surface}: ")


@pytest.mark.parametrize("name", ["pictures", "pictures.png", "pictures.jpg", "pictures.bmp"])
def test_an_output_that_is_a_folder_gets_one_message_whatever_its_extension(tmp_path, capsys, name):
    folder = tmp_path / name
    folder.mkdir()
    err = _refused(["-o", str(folder), "--size", "16x12"], capsys, tmp_path)
    assert err == f"shading-lab: error: {folder}: is a folder, not a file name\n"
