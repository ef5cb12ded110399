"""`shading-lab` without a window (`shading_lab.cli.window`'s headless fallback) through the entry
point: its output whole, its exit code, and a reader that leaves early."""
from __future__ import annotations

import os
import subprocess
import sys

import meshio_course as mc
from meshio_course.report import report_lines
from meshio_course.resources import TEAPOT
from tests.helpers import reader_gone


def test_the_headless_fallback_into_a_closed_pipe_ends_quietly(tmp_path):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM")}
    rc, err = reader_gone(["-m", "shading_lab", str(TEAPOT), "-o", str(tmp_path / "t.png")], env=env)
    assert rc == 0 and "Traceback" not in err and "Broken pipe" not in err
    assert (tmp_path / "t.png").stat().st_size > 1000


def test_the_command_ends_with_its_output_whole_and_its_exit_code(tmp_path):
    # block-buffered stdout (no PYTHONUNBUFFERED) must arrive in full
    env = {k: v for k, v in os.environ.items()
           if k not in ("DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM", "PYTHONUNBUFFERED")}
    r = subprocess.run([sys.executable, "-m", "shading_lab", str(TEAPOT), "-o", str(tmp_path / "t.png")],
                       capture_output=True, text=True, env=env, timeout=120)
    assert r.returncode == 0 and r.stdout.splitlines() == report_lines(mc.read(TEAPOT))
    assert (tmp_path / "t.png").stat().st_size > 1000
    bad = tmp_path / "bad.obj"
    bad.write_text("2 1\n0 0 0\n")
    r = subprocess.run([sys.executable, "-m", "shading_lab", "render", str(bad), "-o", str(tmp_path / "b.png")],
                       capture_output=True, text=True, env=env, timeout=120)
    assert r.returncode == 2 and r.stderr.count("\n") == 1 and str(bad) in r.stderr
    assert not (tmp_path / "b.png").exists()


def test_quiet_and_verbose_in_the_headless_fallback(tmp_path, capsys):
    from meshio_course.cli.output import Output
    from shading_lab.cli import window
    assert window.build_parser().parse_args(["-q"]).verbosity == -1
    assert window.build_parser().parse_args(["-v"]).verbosity == 1
    assert window.headless(str(TEAPOT), str(tmp_path / "q.png"), "no display", Output("shading-lab", -1)) == 0
    assert capsys.readouterr() == ("", "") and (tmp_path / "q.png").stat().st_size > 1000
    assert window.headless(str(TEAPOT), str(tmp_path / "v.png"), "no display", Output("shading-lab", 1)) == 0
    out, err = capsys.readouterr()
    assert out.splitlines() == report_lines(mc.read(TEAPOT))
    steps = [line.split(":")[1].strip() for line in err.splitlines() if line.endswith(" s")]
    assert steps == ["read", "render", "write"], err
    # the notice comes once the file has been read, so that bad input gets its one line alone
    assert err.splitlines()[1] == "shading-lab: no display; writing the headless render instead of opening the window"


def test_bad_input_in_the_headless_fallback_is_one_line(tmp_path, capsys):
    from shading_lab.cli import window
    bad = tmp_path / "bad.course"
    bad.write_text("3 1\n0 0")
    for path, output in ((str(bad), None), (str(TEAPOT), str(tmp_path / "x.bmp")),
                         (str(TEAPOT), str(tmp_path / "no" / "x.png"))):
        assert window.headless(path, output, "no display") == 2
        out, err = capsys.readouterr()
        assert out == "" and err.count("\n") == 1 and err.startswith("shading-lab: error: "), err
