"""The window end to end, with real X input: a display of its own (Xvfb), a window manager
(openbox) and xdotool drive tests/shading_lab/qt/e2e/driver.py, which opens a file through the File menu and
its dialog, drags the ks slider, orbits and comes back to the same course picture, exports a
screenshot through the menu, opens a bad file and quits with Ctrl+Q."""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

import meshio_course
from tests.helpers import uv_sphere

ROOT = Path(__file__).resolve().parents[4]
NEEDED = ("Xvfb", "openbox", "xdotool")


@pytest.fixture
def desktop(tmp_path):
    """A display of its own with a window manager on it: its name."""
    missing = [t for t in NEEDED if shutil.which(t) is None]
    if missing:
        if os.environ.get("CI"):
            raise RuntimeError(f"the end-to-end test needs {', '.join(missing)} (make sysdeps installs them)")
        pytest.skip(f"needs {', '.join(missing)}: make sysdeps installs them")
    r, w = os.pipe()
    xvfb = subprocess.Popen(["Xvfb", "-displayfd", str(w), "-screen", "0", "1600x1000x24", "-nolisten", "tcp"],
                            pass_fds=(w,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(w)
    with os.fdopen(r) as f:
        display = ":" + f.readline().strip()
    env = dict(os.environ, DISPLAY=display)
    wm = subprocess.Popen(["openbox"], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    time.sleep(1.0)
    yield display
    for p in (wm, xvfb):
        p.terminate()
        try:
            p.wait(5)
        except subprocess.TimeoutExpired:
            p.kill()


def test_the_window_with_real_mouse_and_keyboard(desktop, tmp_path):
    sphere = tmp_path / "sphere.txt"
    meshio_course.write(sphere, uv_sphere(32, 16))
    bad = tmp_path / "bad.obj"
    bad.write_text("3 1\n0 0 0\n1 0 0\n0 1 zero\n0 1 2\n")
    env = dict(os.environ, DISPLAY=desktop, QT_QPA_PLATFORM="xcb", PYTHONPATH=str(ROOT),
               SHADING_LAB_SETTINGS=str(tmp_path / "settings.ini"))
    env.pop("VTK_DEFAULT_OPENGL_WINDOW", None)
    r = subprocess.run([sys.executable, "-m", "tests.shading_lab.qt.e2e.driver", sphere, bad, tmp_path / "shot.png",
                        tmp_path / "settings.ini"], env=env, cwd=ROOT, capture_output=True, text=True, timeout=600)
    line = [ln for ln in r.stdout.splitlines() if ln.startswith("RESULT ")]
    assert line, r.stdout[-2000:] + r.stderr[-3000:]
    results = json.loads(line[0][7:])
    assert results and all(v == "ok" for v in results.values()), json.dumps(results, indent=1)
    assert len(results) == 6
