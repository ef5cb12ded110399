"""GUI speed: launch to the teapot's first frame, and slider event to new frame.

    python -m benchmarks.bench_gui [--runs 5] [--moves 60]

Start-up: a fresh interpreter per run (as `shading-lab` starts), from the moment the
parent spawns it to the view's first frame on screen (QOpenGLWidget.frameSwapped),
under Xvfb (started here when DISPLAY is unset).  Targets: start-up
< 1.5 s.  Slider latency: in one window, a ka/ks/shininess slider moves (valueChanged
-> ShadingState -> scene -> render -> the frame swapped on screen), per interpolation
mode; target < 50 ms.  Figures are printed, not asserted (machines are noisy).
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

from PySide6 import QtWidgets

from meshio_course.resources import TEAPOT
from shading_lab.qt.settings import AppSettings
from shading_lab.qt.window import MainWindow
from tools.snapshot import wait_first_frame
from tools.xvfb import ensure_display

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def child(t_spawn: float, moves: int, settings: str) -> None:
    app = QtWidgets.QApplication([sys.argv[0]])
    win = MainWindow(TEAPOT, settings=AppSettings(settings), restore_state=False)
    win.resize(1200, 760)
    win.show()
    t_first = wait_first_frame(app, win.view)
    startup = time.time() - t_spawn - (time.perf_counter() - t_first)
    result = {"startup_s": startup}
    if moves:
        swaps: list[float] = []
        win.view.plotter.frameSwapped.connect(lambda: swaps.append(time.perf_counter()))
        lat: dict[str, list[float]] = {}
        for interp in ("phong", "gouraud", "flat"):
            win.state.interpolation = interp
            for _ in range(5):
                app.processEvents()
            for name in ("ka", "ks", "shininess"):
                slider = win.panel.sliders[name].slider
                for i in range(moves // 3):
                    n0 = len(swaps)
                    t0 = time.perf_counter()
                    slider.setValue((i * 37 + 100) % 1000)        # as a drag: valueChanged
                    while len(swaps) == n0 and time.perf_counter() - t0 < 2:
                        app.processEvents()
                    lat.setdefault(interp, []).append(1000 * (swaps[-1] - t0))
        result["latency_ms"] = lat
    win.close()
    print("RESULT " + json.dumps(result), flush=True)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--moves", type=int, default=60)
    ap.add_argument("--child", type=float, default=None, help=argparse.SUPPRESS)
    ap.add_argument("--child-moves", type=int, default=0, help=argparse.SUPPRESS)
    ap.add_argument("--settings", default=None, help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.child is not None:
        child(args.child, args.child_moves, args.settings)
        return 0
    ensure_display()
    env = dict(os.environ)
    env.pop("VTK_DEFAULT_OPENGL_WINDOW", None)
    starts, latency = [], {}
    with tempfile.TemporaryDirectory() as tmp:
        for run in range(args.runs + 1):                 # run 0 warms the disk cache and numba's cache
            moves = args.moves if run == args.runs else 0
            t = time.time()
            out = subprocess.run([sys.executable, "-m", "benchmarks.bench_gui", "--child", repr(t),
                                  "--child-moves", str(moves),
                                  "--settings", os.path.join(tmp, f"s{run}.ini")],
                                 capture_output=True, text=True, env=env, cwd=ROOT, timeout=300)
            line = [ln for ln in out.stdout.splitlines() if ln.startswith("RESULT ")]
            if not line:
                print(out.stdout, out.stderr, file=sys.stderr)
                return 1
            res = json.loads(line[0][7:])
            if run > 0:
                starts.append(res["startup_s"])
            latency = res.get("latency_ms", latency)
    print(f"start-up, launch to first teapot frame ({args.runs} runs): median {statistics.median(starts):.2f} s, "
          f"min {min(starts):.2f} s, max {max(starts):.2f} s   (target < 1.5 s)")
    for interp, v in latency.items():
        v = sorted(v)
        p95 = v[int(0.95 * (len(v) - 1))]
        print(f"slider event to new frame, {interp:8s} ({len(v)} moves): median {statistics.median(v):.1f} ms, "
              f"p95 {p95:.1f} ms, max {v[-1]:.1f} ms   (target < 50 ms)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
