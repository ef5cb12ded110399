"""What a command does before it works: `shading-lab` loads the one command it runs, finds VTK's
modules from one listing of their folder, and loads the command with the cycle collector off and
then frozen; the headless window is made without VTK's test context; the format library loads
its names on first use."""
from __future__ import annotations

import ast
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

import meshio_course
from meshio_course import format as course_format
from meshio_course.resources import TEAPOT
from shading_lab.cli import main as entry
from shading_lab.core.state import ShadingState
from shading_lab.render import headless, vtk_loading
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


@pytest.mark.parametrize("named, factory_used", [(None, False), ("vtkEGLRenderWindow", False),
                                                  ("vtkOSOpenGLRenderWindow", True)])
def test_the_offscreen_window_is_egl_made_directly_unless_the_environment_names_another(
        monkeypatch, named, factory_used):
    made = []
    monkeypatch.setattr(headless, "vtkRenderWindow", lambda: made.append(named) or "from the factory")
    monkeypatch.delenv("DISPLAY", raising=False)    # not inside a Qt program on a display (the X window)
    if named is None:
        monkeypatch.delenv("VTK_DEFAULT_OPENGL_WINDOW", raising=False)
    else:
        monkeypatch.setenv("VTK_DEFAULT_OPENGL_WINDOW", named)
    window = headless._offscreen_window()
    assert bool(made) == factory_used
    assert factory_used or window.GetClassName() == "vtkEGLRenderWindow"


def test_vtks_modules_are_found_from_one_listing_with_vtks_own_answers():
    import vtkmodules
    search = vtkmodules.find_lib_path
    assert search.__module__ == "vtkmodules"                  # VTK's own, in this process
    folder = vtkmodules.__path__
    names = sorted({f.split(".")[0] for f in os.listdir(folder[0]) if f.startswith("vtk") and f.endswith(".so")})
    assert len(names) > 50 and "vtkRenderingCore" in names
    assert [vtk_loading._extension(folder, n) for n in names] == [search(folder, n) for n in names]
    assert vtk_loading._extension(folder, "vtkNoSuchModule") is None is search(folder, "vtkNoSuchModule")
    assert vtk_loading._extension([str(Path(folder[0]) / "no such folder")], "vtkCommonCore") is None
    # in a process of its own: VTK's overrides still load with the module they belong to
    code = ("import sys\n"
            "from shading_lab.render import vtk_loading\n"
            "vtk_loading.index_modules()\n"
            "import vtkmodules.vtkCommonDataModel\n"
            "print(vtkmodules.find_lib_path.__module__, 'vtkmodules.util.data_model' in sys.modules)\n")
    assert _printed(code) == ["shading_lab.render.vtk_loading", "True"]


def test_the_format_library_loads_its_names_on_first_use():
    code = ("import sys, meshio_course\n"
            "before = 'numpy' in sys.modules\n"
            f"mesh = meshio_course.read({str(TEAPOT)!r})\n"
            "print(before, 'numpy' in sys.modules, mesh.n_faces, meshio_course.__version__)\n")
    assert _printed(code) == ["False", "True", str(course_format.read(TEAPOT).n_faces), meshio_course.__version__]
    assert meshio_course.read is course_format.read
    assert set(meshio_course.__all__) <= set(dir(meshio_course))
    with pytest.raises(AttributeError, match="no attribute 'reed'"):
        _ = meshio_course.reed
    # the names type checkers see are the names loaded, from the same modules
    tree = ast.parse(Path(meshio_course.__file__).read_text(encoding="utf-8"))
    typed = {a.name: node.module for node in ast.walk(tree) if isinstance(node, ast.ImportFrom) and node.level
             for a in node.names}
    assert typed == meshio_course._HOMES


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
            "    import vtkmodules\n"
            "    print(seen, gc.isenabled(), gc.get_freeze_count() > 0, args, vtkmodules.find_lib_path.__module__)\n"
            "    return 3\n"
            "render.main = work\n"
            "sys.argv = ['shading-lab', 'render', 'x.obj']\n"
            "entry.console()\n")
    r = _python(code)
    assert r.returncode == 3, r.stderr[-2000:]
    assert r.stdout.strip() == "[False] True True ['x.obj'] shading_lab.render.vtk_loading"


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
