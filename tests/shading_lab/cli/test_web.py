"""`shading-lab web`: without the web extra one line saying what to install (exit 2); a bad FILE
one line (exit 2); it prints the loopback address it serves and Ctrl-C stops it in one line."""
from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import urllib.request

import pytest

ENV = dict(os.environ, VTK_DEFAULT_OPENGL_WINDOW="vtkEGLRenderWindow")

# a Python in which trame cannot be imported, as where the extra is not installed
NO_TRAME = """
import importlib.abc, sys
class Hide(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path=None, target=None):
        if name.split('.')[0] in ('trame', 'trame_vtk', 'trame_vuetify'):
            raise ModuleNotFoundError(name)
        return None
sys.meta_path.insert(0, Hide())
from shading_lab.cli.main import main
sys.exit(main(['web', '--port', '0']))
"""


def _run(*args: str, code: str | None = None) -> subprocess.CompletedProcess:
    argv = [sys.executable, "-c", code] if code else [sys.executable, "-m", "shading_lab", "web", *args]
    return subprocess.run(argv, env=ENV, capture_output=True, text=True, timeout=120)


def test_without_the_extra_it_says_what_to_install_in_one_line():
    r = _run(code=NO_TRAME)
    assert r.returncode == 2
    assert r.stdout == "" and len(r.stderr.strip().splitlines()) == 1
    assert "pip install 'shading-lab[web]'" in r.stderr and "Traceback" not in r.stderr


def test_nothing_but_the_web_command_imports_trame():
    code = ("import sys\nfrom shading_lab.cli import main, render, window, web\n"
            "print(sorted(m for m in sys.modules if m.split('.')[0] in ('trame', 'trame_vtk', 'aiohttp')))")
    r = subprocess.run([sys.executable, "-c", code], env=ENV, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "[]"


@pytest.mark.parametrize("args, says", [
    (["/nonexistent/mesh.obj"], "/nonexistent/mesh.obj"),
    (["--port", "70000"], "--port"),
    (["--idle", "0"], "--idle"),
    (["--max-upload", "0"], "--max-upload"),
    (["--max-upload", "nan"], "--max-upload"),
])
def test_bad_input_is_one_line_and_exit_2(args, says):
    r = _run(*args)
    assert r.returncode == 2, r.stderr
    assert len(r.stderr.strip().splitlines()) == 1 and says in r.stderr and "Traceback" not in r.stderr


@pytest.mark.slow
def test_it_serves_on_the_loopback_address_and_ctrl_c_stops_it_in_one_line():
    p = subprocess.Popen([sys.executable, "-m", "shading_lab", "web", "--port", "0"], env=ENV, text=True,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True)
    try:
        line = p.stdout.readline()
        url = re.search(r"http://127\.0\.0\.1:\d+/", line)
        assert url, line
        with urllib.request.urlopen(url.group(0) + "status", timeout=30) as r:
            assert r.status == 200
    finally:
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=60)
    assert p.returncode == 130
    assert err.strip() == "interrupted" and out == ""
