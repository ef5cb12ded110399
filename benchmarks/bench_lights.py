"""Several lights against one: slider to new frame in the window, and the headless render.

    python -m benchmarks.bench_lights [--moves 60] [--runs 7]

Slider latency: one window on the bundled teapot under Xvfb; blocks of ks-slider moves
(valueChanged -> state -> scene -> frame swapped) with 1 light and with 8 lights,
interleaved, per interpolation; the p95 of each and their ratio (target: 8 lights within
2x of one, and within the window's frame budget).  Headless: whole `shading-lab render`
processes of the teapot at 800x600 with 1 and with 8 lights, interleaved, median wall
time and ratio (target <= 1.2).  Figures are printed, never asserted.
"""
from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from PySide6 import QtWidgets

from meshio_course.resources import TEAPOT
from shading_lab.qt.settings import AppSettings
from shading_lab.qt.window import MainWindow
from tools.snapshot import wait_first_frame
from tools.xvfb import ensure_display

EIGHT = [{"position": (2.0, 2.0, 4.0)}] + [
    {"position": (3 * (k % 3 - 1), 2 * (k % 2) - 0.5, 2.5 + 0.2 * k), "ld": (0.3, 0.3, 0.3), "ls": (0.3, 0.3, 0.3),
     "la": (0.0, 0.0, 0.0), "attenuation": (1.0, 0.05, 0.01), "spot": k % 3 == 0,
     "spot_direction": (-(k % 3 - 1), -1.0, -2.0), "spot_cutoff": 35.0, "spot_exponent": 2.0}
    for k in range(7)]
SPECS_EIGHT = ["2,2,4"] + [f"{3 * (k % 3 - 1)},{2 * (k % 2) - 0.5},{2.5 + 0.2 * k}:ld=0.3,0.3,0.3:ls=0.3,0.3,0.3"
                           ":la=0,0,0:att=1,0.05,0.01" for k in range(7)]


def _p95(v):
    v = sorted(v)
    return v[int(0.95 * (len(v) - 1))]


def slider_latency(moves: int, blocks: int = 4) -> dict:
    app = QtWidgets.QApplication.instance() or QtWidgets.QApplication([sys.argv[0]])
    with tempfile.TemporaryDirectory() as tmp:
        win = MainWindow(TEAPOT, settings=AppSettings(str(Path(tmp) / "s.ini")), restore_state=False)
        win.resize(1200, 760)
        win.show()
        wait_first_frame(app, win.view)
        swaps: list[float] = []
        win.view.plotter.frameSwapped.connect(lambda: swaps.append(time.perf_counter()))
        slider = win.panel.sliders["ks"].slider
        out: dict = {}
        for interp in ("phong", "gouraud", "flat"):
            win.state.interpolation = interp
            for block in range(2 * blocks):
                n = 1 if block % 2 == 0 else 8
                win.state.update(lights=EIGHT[:n])
                for _ in range(5):
                    app.processEvents()
                for i in range(moves // blocks):
                    n0 = len(swaps)
                    t0 = time.perf_counter()
                    slider.setValue((i * 37 + 100) % 1000)
                    while len(swaps) == n0 and time.perf_counter() - t0 < 2:
                        app.processEvents()
                    out.setdefault((interp, n), []).append(1000 * (swaps[-1] - t0))
        win.close()
    app.shutdown()          # before the private X server stops at exit
    return out


def headless(runs: int) -> dict:
    times: dict = {1: [], 8: []}
    with tempfile.TemporaryDirectory() as tmp:
        for r in range(runs + 1):                      # run 0 warms the caches
            for n in (1, 8):
                lights = [a for s in SPECS_EIGHT[:n] for a in ("--light", s)]
                cmd = [sys.executable, "-m", "shading_lab", "render", "-o", str(Path(tmp) / f"t{n}.png"), *lights]
                t = time.perf_counter()
                subprocess.run(cmd, check=True, capture_output=True)
                if r:
                    times[n].append(time.perf_counter() - t)
    return times


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m benchmarks.bench_lights", description=__doc__.splitlines()[0])
    ap.add_argument("--moves", type=int, default=60, help="slider moves per interpolation and light count")
    ap.add_argument("--runs", type=int, default=7, help="headless renders per light count")
    args = ap.parse_args(argv)
    ensure_display()
    lat = slider_latency(args.moves)
    print("slider event to new frame, the teapot at 1200x760 (ms):")
    for interp in ("phong", "gouraud", "flat"):
        one, eight = lat[interp, 1], lat[interp, 8]
        ratio = _p95(eight) / _p95(one)
        print(f"  {interp:8s} 1 light: median {statistics.median(one):5.1f}, p95 {_p95(one):5.1f}   "
              f"8 lights: median {statistics.median(eight):5.1f}, p95 {_p95(eight):5.1f}   "
              f"p95 ratio {ratio:.2f} (target <= 2: {'met' if ratio <= 2 else 'NOT met'})")
    times = headless(args.runs)
    m1, m8 = statistics.median(times[1]), statistics.median(times[8])
    print(f"shading-lab render of the teapot at 800x600, {args.runs} interleaved runs: 1 light {m1:.3f} s, "
          f"8 lights {m8:.3f} s, ratio {m8 / m1:.3f} (target <= 1.2: {'met' if m8 / m1 <= 1.2 else 'NOT met'})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
