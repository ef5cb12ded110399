"""`shading-lab`'s entry point (`shading_lab.cli.main`): it loads the one command it runs, with the
cycle collector off and then frozen, and ends with that command's exit code."""
from __future__ import annotations

import os
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

import meshio_course
from meshio_course.resources import TEAPOT
from shading_lab.cli import main as entry
from shading_lab.core.state import ShadingState
from shading_lab.render.headless import render_image

ENV = dict(os.environ, VTK_DEFAULT_OPENGL_WINDOW="vtkEGLRenderWindow")


def _python(code: str, *args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", code, *args], env=ENV, capture_output=True, text=True,
                          timeout=120)


def _printed(code: str, *args: str) -> list[str]:
    """What `code` prints, split into words, in a Python process of its own that must succeed."""
    r = _python(code, *args)
    assert r.returncode == 0, r.stderr[-2000:]
    return r.stdout.split()


def test_the_render_command_loads_none_of_the_window(tmp_path):
    out = tmp_path / "q.png"
    code = ("import sys\n"
            "from shading_lab.cli.main import main\n"
            f"assert main(['render', {str(TEAPOT)!r}, '-o', {str(out)!r}, '--size', '64x48']) == 0\n"
            "print(' '.join(sorted(sys.modules)))\n")
    loaded = set(_printed(code))
    assert "shading_lab.cli.render" in loaded and "shading_lab.render.scene" in loaded
    unwanted = {m for m in loaded if m.split(".")[0] in ("PySide6", "pyvista", "pyvistaqt")
                or m.startswith(("shading_lab.qt", "shading_lab.cli.window", "shading_lab.cli.paraview"))}
    assert unwanted == set()
    # the same picture as this process draws, to the last bit
    here = render_image(meshio_course.read(TEAPOT), ShadingState(), (64, 48))
    assert np.array_equal(np.asarray(Image.open(out)), here)


def test_console_loads_the_command_with_the_collector_off_then_freezes_what_it_loaded():
    code = ("import gc, sys\n"
            "import shading_lab.cli.main as entry, shading_lab.cli.render as render\n"
            "seen = []\n"
            "command = entry._command\n"
            "def spy(argv):\n"
            "    seen.append(gc.isenabled())\n"
            "    return command(argv)\n"
            "entry._command = spy\n"
            "def work(args):\n"
            "    print(seen, gc.isenabled(), gc.get_freeze_count() > 0, args)\n"
            "    return 3\n"
            "render.main = work\n"
            "sys.argv = ['shading-lab', 'render', 'x.obj']\n"
            "sys.exit(entry.console())\n")
    r = _python(code)
    assert r.returncode == 3, r.stderr[-2000:]
    assert r.stdout.strip() == "[False] True True ['x.obj']"


@pytest.mark.parametrize("argv, prog", [(["render", "--help"], "shading-lab render"),
                                        (["paraview", "--help"], "shading-lab paraview"),
                                        (["--version"], "shading-lab")])
def test_the_first_argument_picks_the_command(argv, prog, capsys):
    try:
        code = entry.main(argv)
    except SystemExit as e:       # argparse's own --version and --help
        code = e.code
    assert code == 0
    assert capsys.readouterr().out.startswith((f"{prog} ", f"usage: {prog} "))
