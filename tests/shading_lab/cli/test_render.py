"""`shading-lab render`: each picture format, its one-line errors and exit codes, options that give
the picture render_image gives, and a headless path that imports no Qt."""
from __future__ import annotations

import os
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

from shading_lab.cli import render as render_command
from shading_lab.core.state import ShadingState
from shading_lab.render import headless as render
from tests.helpers import TEAPOT

SMALL = ["--size", "64x48"]


def _run(argv, capsys):
    rc = render_command.main(argv)
    err = capsys.readouterr().err
    return rc, err


@pytest.mark.parametrize("ext,fmt", [(".png", "PNG"), (".jpg", "JPEG"), (".tiff", "TIFF")])
def test_command_writes_each_format(tmp_path, capsys, ext, fmt):
    out = tmp_path / ("shot" + ext)
    rc, err = _run([str(TEAPOT), "-o", str(out), *SMALL, "--ka", "0.2", "--interp", "gouraud",
                    "--light", "1,2,3", "--camera", "course"], capsys)
    assert rc == 0 and err == ""
    with Image.open(out) as im:
        assert im.format == fmt and im.size == (64, 48)
    assert [p.name for p in tmp_path.iterdir()] == [out.name]          # no temporary left


def test_command_png_matches_render_image(tmp_path, capsys):
    import meshio_course
    out = tmp_path / "a.png"
    state = tmp_path / "s.json"
    ShadingState(kd=0.4, color=(0.2, 0.6, 0.9)).save(state)
    rc, _ = _run([str(TEAPOT), "-o", str(out), *SMALL, "--state", str(state), "--shininess", "64"], capsys)
    assert rc == 0
    expect = render.render_image(meshio_course.read(TEAPOT),
                                 ShadingState(kd=0.4, color=(0.2, 0.6, 0.9), shininess=64.0), (64, 48))
    assert (np.asarray(Image.open(out)) == expect).all()


@pytest.mark.parametrize("args,needle", [
    (["-o", "{tmp}/x.bmp"], "unknown image type"),
    (["-o", "{tmp}/nofolder/x.png"], "cannot write"),
    (["-o", "{tmp}/x.png", "--ka", "2"], "ka"),
    (["-o", "{tmp}/x.png", "--ka", "lots"], "ka: expected a number"),
    (["-o", "{tmp}/x.png", "--interp", "smooth"], "interpolation"),
    (["-o", "{tmp}/x.png", "--size", "big"], "--size"),
    (["-o", "{tmp}/x.jpg", "--transparent"], "transparency"),
    (["-o", "{tmp}/x.png", "--state", "{tmp}/missing.json"], "missing.json"),
    (["-o", "{tmp}/x.png", "--bogus"], "unrecognized"),
])
def test_command_errors_are_one_line_and_exit_2(tmp_path, capsys, args, needle):
    argv = [str(TEAPOT)] + [a.format(tmp=tmp_path) for a in args]
    rc, err = _run(argv, capsys)
    assert rc == 2
    assert err.startswith("shading-lab: error: ") and err.count("\n") == 1 and needle in err
    assert not any(p.suffix in (".png", ".jpg", ".bmp") for p in tmp_path.rglob("*"))


def test_command_bad_mesh_file(tmp_path, capsys):
    bad = tmp_path / "bad.obj"
    bad.write_text("3 1\n0 0 0\n1 0 0\n0 1 zero\n0 1 2\n")
    rc, err = _run([str(bad), "-o", str(tmp_path / "x.png")], capsys)
    assert rc == 2 and err.startswith("shading-lab: error: ") and err.count("\n") == 1
    assert "bad.obj" in err
    rc, err = _run([str(tmp_path / "none.obj"), "-o", str(tmp_path / "x.png")], capsys)
    assert rc == 2 and "none.obj" in err and err.count("\n") == 1


def test_headless_path_imports_no_qt_and_no_pyvista(tmp_path):
    code = ("import sys, shading_lab.cli.render, shading_lab.render.scene, shading_lab.core.picking\n"
            "import shading_lab.cli.render as r\n"
            f"assert r.main([{str(TEAPOT)!r}, '-o', {str(tmp_path / 'q.png')!r}, '--size', '32x24']) == 0\n"
            "gui = ('PySide6', 'PyQt5', 'PyQt6', 'pyvistaqt', 'pyvista')\n"
            "bad = [m for m in sys.modules if m.split('.')[0] in gui]\n"
            "assert not bad, bad\n")
    env = dict(os.environ)
    r = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr[-2000:]


@pytest.mark.slow
def test_shading_lab_render_process_exit_codes(tmp_path):
    exe = [sys.executable, "-m", "shading_lab", "render"]
    r = subprocess.run(exe + [str(TEAPOT), "-o", str(tmp_path / "t.png"), "--size", "40x30"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and (tmp_path / "t.png").stat().st_size > 100
    r = subprocess.run(exe + [str(TEAPOT), "-o", str(tmp_path / "t.gif")], capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 2 and r.stderr.startswith("shading-lab: error:") and "Traceback" not in r.stderr


def test_command_options_scale_transparent_and_negative_light(tmp_path, capsys):
    """--kd, --ks, --light with a negative component, --interp, --scale and --transparent from the
    command line give the picture render_image gives for the same state."""
    import meshio_course
    out = tmp_path / "b.png"
    rc, _ = _run([str(TEAPOT), "-o", str(out), "--size", "64x48", "--scale", "1.5", "--transparent",
                  "--kd", "0.3", "--ks", "0.9", "--light", "-2,1,3", "--interp", "gouraud"], capsys)
    assert rc == 0
    got = np.asarray(Image.open(out))
    assert got.shape == (72, 96, 4)
    assert got[0, 0, 3] == 0 and got[36, 48, 3] == 255          # background clear, teapot opaque
    state = ShadingState(kd=0.3, ks=0.9, light_position=(-2.0, 1.0, 3.0), interpolation="gouraud")
    expect = render.render_image(meshio_course.read(TEAPOT), state, (64, 48), 1.5, transparent=True)
    assert (got == expect).all()
