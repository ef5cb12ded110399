"""`shading-lab render` and Ctrl-C, progress, -q and -v: Ctrl-C at 0.3, 1.0 and 3.5 s (loading,
reading, drawing) ends with one line `interrupted`, exit 130, and no partial picture; a batch
interrupted keeps the pictures it finished, whole; a bar shows on a terminal's stderr only.

The moments are counted from the start of the process, but never fall before the interpreter has
started the command's own code (its Ctrl-C watchdog thread is running): on a loaded machine the
interpreter's own start-up (`site`) can last past 0.3 s, and no program can take Ctrl-C over there."""
from __future__ import annotations

import fcntl
import os
import pty
import re
import select
import struct
import subprocess
import sys
import termios

import pytest
from PIL import Image

from shading_lab.cli import render as render_command
from tests.helpers import TEAPOT, interrupted_run

ENV = dict(os.environ, VTK_DEFAULT_OPENGL_WINDOW="vtkEGLRenderWindow")


def _leftovers(folder) -> list[str]:
    return sorted(p.name for p in folder.iterdir())


@pytest.mark.slow
@pytest.mark.parametrize("after", [0.3, 1.0, 3.5])
def test_ctrl_c_during_a_render_prints_one_line_and_leaves_no_picture(tmp_path, after):
    out = tmp_path / "big.png"
    rc, err, took = interrupted_run(["-m", "shading_lab", "render", "-o", str(out), "--size", "14000x10500"],
                                    after="started", not_before=after, env=ENV, cwd=tmp_path)
    assert took is not None, "the render ended before Ctrl-C: make it larger"
    assert (rc, err) == (130, "interrupted\n")
    assert _leftovers(tmp_path) == []


@pytest.mark.slow
def test_ctrl_c_during_a_batch_keeps_the_finished_pictures_whole(tmp_path):
    values = ",".join(str(v) for v in range(1, 200))
    rc, err, took = interrupted_run(["-m", "shading_lab", "render", "-o", str(tmp_path / "{shininess}.png"),
                                     "--size", "160x120", "--sweep", f"shininess={values}", "-v"],
                                    when_stderr_has="wrote", env=ENV, cwd=tmp_path)
    assert took is not None
    assert rc == 130 and err.splitlines()[-1] == "interrupted" and err.count("interrupted") == 1
    assert "Traceback" not in err
    names = _leftovers(tmp_path)
    assert names and all(n.endswith(".png") and not n.startswith(".") for n in names)
    for n in names:
        with Image.open(tmp_path / n) as im:
            im.load()                                    # a truncated file fails here
            assert im.size == (160, 120)


def test_quiet_and_verbose(tmp_path, capsys):
    argv = [str(TEAPOT), "-o", str(tmp_path / "{ks}.png"), "--size", "32x24", "--sweep", "ks=0.1,0.9"]
    assert render_command.main(argv + ["-v"]) == 0
    err = capsys.readouterr().err.splitlines()
    assert err[0].startswith(f"shading-lab: read {TEAPOT}: 529 points, 1024 faces")
    assert [line.split(" (")[0] for line in err[1:3]] == [f"shading-lab: wrote {tmp_path / n}"
                                                          for n in ("0.1.png", "0.9.png")]
    assert "32x24" in err[1]
    assert render_command.main(argv + ["-q"]) == 0
    assert capsys.readouterr() == ("", "")
    assert render_command.main(argv + ["-q", "-v"]) == 2             # one or the other
    assert "not allowed with" in capsys.readouterr().err


def _on_a_terminal(argv, cwd) -> tuple[int, str]:
    """Run `python -m shading_lab render ...` with stderr on a pseudo-terminal; (exit code, what
    it showed there)."""
    master, slave = pty.openpty()
    fcntl.ioctl(slave, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 100, 0, 0))     # 100 columns
    p = subprocess.Popen([sys.executable, "-m", "shading_lab", "render", *argv], stdin=subprocess.DEVNULL,
                         stdout=subprocess.DEVNULL, stderr=slave, env=ENV, cwd=cwd)
    os.close(slave)
    shown = b""
    while True:
        ready, _, _ = select.select([master], [], [], 1.0)
        if ready:
            try:
                chunk = os.read(master, 4096)
            except OSError:            # the child closed its end
                break
            if not chunk:
                break
            shown += chunk
        elif p.poll() is not None:
            break
    os.close(master)
    return p.wait(timeout=120), shown.decode(errors="replace")


@pytest.mark.slow
def test_a_bar_shows_on_a_terminal_and_not_with_quiet(tmp_path):
    values = ",".join(str(v) for v in range(1, 61))
    argv = ["-o", "{shininess}.png", "--size", "640x480", "--sweep", f"shininess={values}"]
    rc, shown = _on_a_terminal(argv, tmp_path)
    assert rc == 0 and "rendering 60 pictures" in shown and "/60" in shown, shown
    rc, shown = _on_a_terminal(argv + ["-q"], tmp_path)
    assert rc == 0 and shown == ""


@pytest.mark.slow
def test_one_large_picture_shows_its_bar_redrawn_while_it_is_drawn(tmp_path):
    # a picture that takes more than the bar's half-second beat on a fast machine: 8 lights
    lights = [a for i in range(8) for a in ("--light", f"1,{i},5")]
    rc, shown = _on_a_terminal(["-o", "big.png", "--size", "8000x6000", *lights], tmp_path)
    assert rc == 0 and "rendering a 8000x6000 picture" in shown, shown
    assert len(re.findall(r"0/1 \[", shown)) >= 2, shown     # drawn at the start, then redrawn
