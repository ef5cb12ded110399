"""Slider change to the new frame in the browser against the window, p95, on the 1.6M-triangle teapot.

    python -m benchmarks.bench_web_slider [--steps 160] [--moves 30]

The teapot of --steps cells per patch side (160: 1.6M triangles) is written once as a course file;
each contender opens it alone (the other not running) and makes the same ks changes, one at a
time, each once the picture of the previous one has settled (its full still frame shown):

* browser: `shading-lab web FILE` in headless Chromium (1280x900); a change sets the ks slider's
  key in the page (`trame.state.set`, what the slider does), and the time runs, in the page, from
  there to the remote view's next image loaded (server, frame, transfer and decoding included);
* window: `shading-lab`'s window on the same file under Xvfb (1200x760), the ks slider's
  setValue (valueChanged -> state -> scene -> frame) to the next frame swapped on screen.

Either way the first new frame of a heavy mesh is its stand-in's, and the time to the full
mesh's still frame is printed beside it.  Prints each side's p95 and median, and the ratio of the
p95s (target <= 1.5).  Figures are printed, never asserted.
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

import meshio_course as mc
from benchmarks.browser import Server, chromium, first_frame, image_loads
from benchmarks.bytecode import compile_project
from meshio_course.teapot import build_teapot

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

WINDOW = r"""
import json, sys, time
from PySide6 import QtCore
from shading_lab.qt.settings import AppSettings
from shading_lab.qt.window import start
from tools.snapshot import wait_first_frame
path, settings, moves, faces = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
app, win = start(sys.argv[1], AppSettings(settings), restore_state=False)       # 1200x760
def spin(done, timeout):
    end = time.perf_counter() + timeout
    while not done() and time.perf_counter() < end:
        app.processEvents(QtCore.QEventLoop.ProcessEventsFlag.AllEvents, 5)
        time.sleep(0.001)
    return done()
wait_first_frame(app, win.view, timeout=900)
view = win.view
spin(lambda: view.mesh is not None and view.mesh.n_faces == faces, 900)       # the file loaded
settled = lambda: view.scene.still_shown if view.heavy else True
spin(settled, 900)
swaps = []
view.plotter.frameSwapped.connect(lambda: swaps.append(time.perf_counter()))
slider = win.panel.sliders["ks"].slider
first, still = [], []
for i in range(moves):
    n0 = len(swaps)
    t0 = time.perf_counter()
    slider.setValue(300 + 400 * (i % 2) + i)
    spin(lambda: len(swaps) > n0, 30)
    first.append(1000 * (swaps[n0] - t0))
    spin(lambda: len(swaps) > n0 and settled(), 900)
    still.append(1000 * (time.perf_counter() - t0))
print("RESULT " + json.dumps({"first": first, "still": still, "heavy": view.heavy,
                              "faces": view.mesh.n_faces,
                              "stand_in": view.stand_in_mesh.n_faces if view.heavy else 0,
                              "size": view.viewport_size()}), flush=True)
win.close()
"""


def _p95(v: list[float]) -> float:
    v = sorted(v)
    return v[int(0.95 * (len(v) - 1))]


def browser_side(path: str, moves: int) -> dict:
    server = Server([sys.executable, "-m", "shading_lab", "web", path, "--port", "0"], cwd=ROOT)
    browser = chromium()
    try:
        browser.get(server.url)
        first_frame(browser, 900)
        time.sleep(2.0)
        image_loads(browser, "s_ka", 0.11)            # the picture settled: its still frame shown
        first, still = [], []
        for i in range(moves):
            value = round((300 + 400 * (i % 2) + i) / 1000, 3)
            t, loads = image_loads(browser, "s_ks", value)
            if t < 0:
                raise RuntimeError("no new frame in the page after 20 s")
            first.append(t)
            still.append(loads[-1] if loads else t)
        size = browser.execute_script("const i = document.querySelector('.v-main img'); "
                                      "return [i.naturalWidth, i.naturalHeight];")
        return {"first": first, "still": still, "size": size}
    finally:
        browser.quit()
        server.stop()


def window_side(path: str, faces: int, moves: int, tmp: str) -> dict:
    from tools.xvfb import ensure_display
    ensure_display()
    script = os.path.join(tmp, "window.py")
    with open(script, "w") as f:
        f.write(WINDOW)
    env = dict(os.environ, PYTHONPATH=ROOT)
    env.pop("VTK_DEFAULT_OPENGL_WINDOW", None)
    out = subprocess.run([sys.executable, script, path, os.path.join(tmp, "s.ini"), str(moves), str(faces)], env=env,
                         cwd=ROOT, capture_output=True, text=True, timeout=1800)
    line = [ln for ln in out.stdout.splitlines() if ln.startswith("RESULT ")]
    if not line:
        raise RuntimeError(out.stderr[-2000:])
    return json.loads(line[0][7:])


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m benchmarks.bench_web_slider", description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=160, help="teapot cells per patch side (160: 1.6M triangles)")
    ap.add_argument("--moves", type=int, default=30)
    args = ap.parse_args(argv)
    compile_project()
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, f"teapot_{args.steps}.course")
        t = time.perf_counter()
        mesh = build_teapot(args.steps)
        mc.write(path, mesh)
        print(f"teapot of {mesh.n_faces:,} triangles written ({os.path.getsize(path) / 1e6:.0f} MB, "
              f"{time.perf_counter() - t:.0f} s)")
        window = window_side(path, mesh.n_faces, args.moves, tmp)
        web = browser_side(path, args.moves)
    drawn = (f"heavy, its stand-in of {window['stand_in']:,} triangles on screen" if window["heavy"]
             else "drawn whole")
    print(f"ks slider change to the new frame, {args.moves} changes, each once the previous settled "
          f"(window: {drawn}):")
    for name, r in (("browser (shading-lab web)", web), ("window (shading-lab)", window)):
        print(f"  {name:26s} {r['size'][0]}x{r['size'][1]}: p95 {_p95(r['first']):7.1f} ms, "
              f"median {statistics.median(r['first']):7.1f} ms; "
              f"to the still frame: median {statistics.median(r['still']):7.1f} ms")
    ratio = _p95(web["first"]) / _p95(window["first"])
    print(f"  ratio of the p95s {ratio:.2f} (target <= 1.5: {'met' if ratio <= 1.5 else 'NOT met'})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
