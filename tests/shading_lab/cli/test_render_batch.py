"""`shading-lab render` with several inputs and sweeps: every picture is, to the last bit, what
`render_image` draws for that mesh and state alone; names come from the `-o` pattern; every check
is made before the first picture; the contact sheet holds each picture with its caption; `--json`
says what was read and written."""
from __future__ import annotations

import json

import numpy as np
import pytest
from PIL import Image

import meshio_course
from meshio_course.convert import load_any, save_any
from shading_lab.cli import render as render_command
from shading_lab.core.state import ShadingState
from shading_lab.render.contact_sheet import contact_sheet, thumbnail
from shading_lab.render.headless import render_image
from tests.helpers import TEAPOT, uv_sphere

SIZE = (64, 48)
SMALL = ["--size", f"{SIZE[0]}x{SIZE[1]}"]


def _run(argv, capsys):
    rc = render_command.main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return rc, out, err


def _pixels(path) -> np.ndarray:
    with Image.open(path) as im:
        return np.asarray(im)


@pytest.fixture
def three(tmp_path):
    """a.obj (the course teapot), b.ply (a sphere), c.obj (the teapot, turned and scaled)."""
    teapot = meshio_course.read(TEAPOT)
    a, b, c = tmp_path / "a.obj", tmp_path / "b.ply", tmp_path / "c.obj"
    a.write_bytes(TEAPOT.read_bytes())
    save_any(b, uv_sphere(16, 8))
    save_any(c, meshio_course.CourseMesh(teapot.points[:, [2, 0, 1]] * 3.0, teapot.faces,
                                         teapot.normals[:, [2, 0, 1]]), "course")
    return [a, b, c]


def test_several_inputs_are_each_their_single_render(tmp_path, capsys, three):
    (tmp_path / "out").mkdir()
    rc, out, err = _run([*three, "-o", tmp_path / "out" / "{stem}.png", *SMALL, "--ks", "0.9"], capsys)
    assert rc == 0 and err == "" and out == ""
    for path in three:
        expect = render_image(load_any(str(path)), ShadingState(ks=0.9), SIZE)
        assert np.array_equal(_pixels(tmp_path / "out" / f"{path.stem}.png"), expect), path.name


def test_a_product_of_sweeps_is_each_its_single_render(tmp_path, capsys):
    pattern = tmp_path / "{index}-{shininess}-{interpolation}-{camera}.png"
    rc, _, err = _run(["-o", pattern, *SMALL, "--sweep", "shininess=1,128", "--sweep", "interp=gouraud,flat,phong",
                       "--sweep", "camera=orbit,course"], capsys)
    assert rc == 0, err
    mesh = meshio_course.read(TEAPOT)
    index = 0
    for shininess in ("1", "128"):
        for interp in ("gouraud", "flat", "phong"):
            for camera in ("orbit", "course"):
                index += 1
                got = _pixels(tmp_path / f"{index}-{shininess}-{interp}-{camera}.png")
                state = ShadingState(shininess=float(shininess), interpolation=interp, camera=camera)
                assert np.array_equal(got, render_image(mesh, state, SIZE)), (shininess, interp, camera)
    assert len(list(tmp_path.iterdir())) == 12


def test_sweeps_of_lists_normals_and_lights(tmp_path, capsys, three):
    rc, _, err = _run([three[0], three[1], "-o", tmp_path / "{stem}-{index}.png", *SMALL,
                       "--sweep", "color=1,0,0;0.2,0.4,0.9", "--sweep", "normals=file,max",
                       "--sweep", "light=1,2,3;-2,1,3:directional:ld=0.5,0.5,1"], capsys)
    assert rc == 0, err
    index = 0
    for path in three[:2]:
        mesh = load_any(str(path))
        for color in ((1, 0, 0), (0.2, 0.4, 0.9)):
            for normals in ("file", "max"):
                for light in ({"position": (1, 2, 3)},
                              {"position": (-2, 1, 3), "positional": False, "ld": (0.5, 0.5, 1)}):
                    index += 1
                    state = ShadingState(color=color, normals_source=normals, lights=[light])
                    got = _pixels(tmp_path / f"{path.stem}-{index}.png")
                    assert np.array_equal(got, render_image(mesh, state, SIZE)), (path.name, index)


@pytest.mark.parametrize("args, needle", [
    (["-o", "{tmp}/same.png", "--sweep", "ks=0.1,0.9"], "2 pictures, but several would be written to"),
    (["-o", "{tmp}/{stem}-{colour}.png", "--sweep", "ks=0.1,0.9"], "unknown field {colour}; known: {stem}"),
    (["-o", "{tmp}/{ks.png", "--sweep", "ks=0.1,0.9"], "-o "),
    (["-o", "{tmp}/{ks}.png", "--sweep", "glow=1,2"], "--sweep 'glow=1,2': expected NAME=V1,V2"),
    (["-o", "{tmp}/{ks}.png", "--sweep", "ks=0.1,2"], "--sweep ks=2: ks: expected a number in [0, 1]"),
    (["-o", "{tmp}/{ks}.png", "--sweep", "ks=0.1,,0.3"], "got an empty one"),
    (["-o", "{tmp}/{ks}.png", "--sweep", "ks=0.1,0.9", "--ks", "0.5"], "also given on its own"),
    (["-o", "{tmp}/{ks}.png", "--sweep", "ks=0.1", "--sweep", "ks=0.9"], "swept twice"),
    (["-o", "{tmp}/{ks}.jpg", "--sweep", "ks=0.1,0.9", "--transparent"], "transparency"),
    (["-o", "{tmp}/no/{ks}.png", "--sweep", "ks=0.1,0.9"], "cannot write: the folder"),
    (["-o", "{tmp}/{ks}.png", "--sweep", "ks=0.1,0.9", "--contact-sheet", "{tmp}/0.1.png"], "also a picture"),
    (["-o", "{tmp}/{ks}.png", "--sweep", "ks=0.1,0.9", "--contact-sheet", "{tmp}/s.gif"], "unknown image type"),
])
def test_bad_batches_fail_before_any_picture(tmp_path, capsys, args, needle):
    rc, _, err = _run([a.replace("{tmp}", str(tmp_path)) for a in args] + SMALL, capsys)
    assert rc == 2 and err.startswith("shading-lab: error: ") and err.count("\n") == 1, err
    assert needle in err, err
    assert list(tmp_path.rglob("*.*")) == []


def test_a_missing_later_input_fails_before_any_picture(tmp_path, capsys, three):
    rc, _, err = _run([three[0], tmp_path / "gone.obj", "-o", tmp_path / "{stem}.png", *SMALL], capsys)
    assert rc == 2 and "gone.obj" in err and err.count("\n") == 1
    assert not list(tmp_path.glob("*.png"))


def test_the_pictures_never_write_over_an_input(tmp_path, capsys):
    picture = tmp_path / "p.png"
    picture.write_bytes(b"not a mesh")
    rc, _, err = _run([picture, "-o", picture, *SMALL], capsys)
    assert rc == 2 and "is one of the inputs" in err and picture.read_bytes() == b"not a mesh"


@pytest.mark.parametrize("where", ["-o", "--contact-sheet"])
def test_the_pictures_never_write_over_the_state_file(tmp_path, capsys, where):
    state = tmp_path / "st.png"                  # a state file under a picture's name
    state.write_text('{"ka": 0.2}')
    argv = ["-o", tmp_path / "p.png", where, state] if where == "--contact-sheet" else ["-o", state]
    rc, _, err = _run([*argv, "--state", state, *SMALL], capsys)
    assert rc == 2 and "is the --state file" in err and state.read_text() == '{"ka": 0.2}'


def test_the_contact_sheet_holds_each_picture_and_its_caption(tmp_path, capsys, three):
    sheet = tmp_path / "sheet.png"
    rc, _, err = _run([three[0], three[1], "-o", tmp_path / "{stem}-{ks}.png", *SMALL, "--sweep", "ks=0,0.9",
                       "--contact-sheet", sheet], capsys)
    assert rc == 0, err
    names = ["a-0", "a-0.9", "b-0", "b-0.9"]
    pictures = [_pixels(tmp_path / f"{n}.png") for n in names]
    labels = ["a ks=0", "a ks=0.9", "b ks=0", "b ks=0.9"]
    got = _pixels(sheet)
    assert np.array_equal(got, contact_sheet([thumbnail(p) for p in pictures], labels))
    # 2 x 2 tiles, each picture itself (small enough to be kept whole), its caption below in black
    h, w = SIZE[1], SIZE[0]
    assert np.array_equal(got[8:8 + h, 8:8 + w], pictures[0])
    assert np.array_equal(got[8:8 + h, 16 + w:16 + 2 * w], pictures[1])
    caption = got[8 + h:8 + h + 22, 8:8 + w]
    assert (caption.min(axis=2) < 100).sum() > 20 and (caption == 255).all(axis=2).sum() > caption.size // 6


def test_json_says_what_was_read_and_written(tmp_path, capsys, three):
    rc, out, err = _run([three[0], three[1], "-o", tmp_path / "{stem}-{ks}.png", *SMALL, "--sweep", "ks=0,0.9",
                         "--contact-sheet", tmp_path / "sheet.png", "--json"], capsys)
    assert rc == 0 and err == ""
    record = json.loads(out)
    assert list(record)[:2] == ["command", "schema_version"] and record["command"] == "shading-lab render"
    assert set(record) == {"command", "schema_version", "version", "inputs", "pictures", "contact_sheet",
                           "timings_s"}
    assert [i["file"] for i in record["inputs"]] == [str(three[0]), str(three[1])]
    assert [i["format"] for i in record["inputs"]] == ["course", "ply"]
    teapot = meshio_course.read(TEAPOT)
    first = record["inputs"][0]
    assert (first["n_points"], first["n_faces"], first["bytes"]) == (len(teapot.points), len(teapot.faces),
                                                                 three[0].stat().st_size)
    assert [p["input"] for p in record["pictures"]] == [0, 0, 1, 1]
    assert [p["swept"] for p in record["pictures"]] == [{"ks": "0"}, {"ks": "0.9"}] * 2
    for p in record["pictures"]:
        assert p["bytes"] == (tmp_path / p["file"]).stat().st_size and (p["width"], p["height"]) == SIZE
        assert p["render_s"] >= 0 and p["write_s"] >= 0
    assert record["contact_sheet"]["bytes"] == (tmp_path / "sheet.png").stat().st_size
    timings = record["timings_s"]
    assert set(timings) == {"read", "draw", "write", "contact_sheet", "total"}
    assert timings["total"] >= timings["read"] + timings["draw"] + timings["write"] + timings["contact_sheet"]
    assert timings["draw"] == pytest.approx(sum(p["render_s"] for p in record["pictures"]), abs=1e-5)
