"""The window's start and end: launch to the teapot's first frame against a minimal pyvistaqt
window showing the same mesh, and the time to quit.

    python -m benchmarks.bench_window [--runs 7]

Launch: fresh processes, interleaved (shading-lab, minimal, shading-lab, ...), from the spawn
to the first frame swapped on screen (QOpenGLWidget.frameSwapped) under Xvfb; the shading-lab
child does what `shading-lab` does (imports its entry point, builds the window through
`shading_lab.qt.window`), the minimal one is a QMainWindow holding one pyvistaqt
QtInteractor with the same mesh (written once as VTP, read with PyVista, smooth shading, no
multisampling).  Ratio of the medians (target <= 1.2).  Quit: `shading-lab` itself, closed by
a timer, from the close to the process's end (`os._exit` after the window closes).
Figures are printed, never asserted.
"""
from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import meshio_course
from benchmarks.bytecode import compile_project
from meshio_course.resources import TEAPOT
from tools.xvfb import ensure_display

OURS = r"""
import gc, sys, time
t_spawn = float(sys.argv[1])
gc.disable()                                    # as `shading-lab` starts (cli.main.console)
import shading_lab.cli.window                   # what `shading-lab` imports for the window
from shading_lab.qt.settings import AppSettings
from shading_lab.qt.window import start
from tools.snapshot import wait_first_frame
app, win = start(sys.argv[2], AppSettings(sys.argv[3]), restore_state=False)   # 1200x760, as below
t = wait_first_frame(app, win.view)
print("FIRST", time.time() - t_spawn - (time.perf_counter() - t), flush=True)
"""

MINIMAL = r"""
import sys, time
t_spawn = float(sys.argv[1])
import pyvista as pv
from PySide6 import QtWidgets
from pyvistaqt import QtInteractor
app = QtWidgets.QApplication([sys.argv[0]])
win = QtWidgets.QMainWindow()
plotter = QtInteractor(win, multi_samples=0)
win.setCentralWidget(plotter)
plotter.add_mesh(pv.read(sys.argv[2]), smooth_shading=True)
win.resize(1200, 760)
seen = []
plotter.frameSwapped.connect(lambda: seen.append(time.perf_counter()))
win.show()
while not seen:
    app.processEvents()
    time.sleep(0.001)
print("FIRST", time.time() - t_spawn - (time.perf_counter() - seen[0]), flush=True)
"""


ROOT = Path(__file__).resolve().parents[1]


def _first_frame(script: Path, *args) -> float:
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    t = time.time()
    out = subprocess.run([sys.executable, str(script), repr(t), *map(str, args)], capture_output=True,
                         text=True, timeout=300, cwd=ROOT, env=env)
    line = [ln for ln in out.stdout.splitlines() if ln.startswith("FIRST ")]
    if not line:
        raise RuntimeError(out.stderr[-2000:])
    return float(line[0].split()[1])


def quit_time(tmp: Path) -> float:
    """`shading-lab` on the teapot, closed by a timer 3 s in: from the close to the exit."""
    code = ("import sys, time\n"
            "from PySide6 import QtCore, QtWidgets\n"
            "import shading_lab.qt.window as w\n"
            "orig = w.MainWindow.show\n"
            "def show(self):\n"
            "    orig(self)\n"
            "    QtCore.QTimer.singleShot(3000, lambda: (print('CLOSE', time.time(), flush=True), self.close()))\n"
            "w.MainWindow.show = show\n"
            f"w.run({str(TEAPOT)!r}, {str(tmp / 'q.ini')!r})\n")
    p = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True)
    line = p.stdout.readline()
    p.wait(timeout=120)
    return time.time() - float(line.split()[1])


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m benchmarks.bench_window", description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=7)
    args = ap.parse_args(argv)
    compile_project()
    ensure_display()
    os.environ.pop("VTK_DEFAULT_OPENGL_WINDOW", None)
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        vtp = tmp / "teapot.vtp"
        meshio_course.save_any(vtp, meshio_course.read(TEAPOT))
        (tmp / "ours.py").write_text(OURS)
        (tmp / "minimal.py").write_text(MINIMAL)
        ours, minimal = [], []
        for run in range(args.runs + 1):           # run 0 warms the disk and numba's caches
            a = _first_frame(tmp / "ours.py", TEAPOT, tmp / f"s{run}.ini")
            b = _first_frame(tmp / "minimal.py", vtp)
            if run:
                ours.append(a)
                minimal.append(b)
        quits = [quit_time(tmp) for _ in range(3)]
    mo, mm = statistics.median(ours), statistics.median(minimal)
    print(f"launch to the teapot's first frame, {args.runs} interleaved runs, median (min-max):")
    print(f"  shading-lab            {mo:.2f} s ({min(ours):.2f}-{max(ours):.2f})")
    print(f"  minimal pyvistaqt      {mm:.2f} s ({min(minimal):.2f}-{max(minimal):.2f})")
    print(f"  ratio {mo / mm:.2f} (target <= 1.2: {'met' if mo / mm <= 1.2 else 'NOT met'})")
    print(f"quit, from the close to the process's end: {', '.join(f'{q:.2f}' for q in quits)} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
