"""Large meshes in the window: the event loop during a 10M-triangle load, cancel at each stage,
slider-to-frame and turning through the stand-in the frame budget sized on this machine.

    python -m benchmarks.bench_heavy [--file PATH] [--steps 396] [--medium-steps 160] [--moves 40]

Load: one window on the bundled teapot under Xvfb opens the large course file (written once
from the teapot's patches, or `--file`) through File > Open's path: a timer ticking every 10 ms
on the GUI thread records the longest gap between ticks from the open to the full mesh's still
frame on screen (target < 100 ms), with the first move of the progress bar, the stand-in on
screen and the still frame.  Cancel: the same load cancelled while reading and while making the
stand-in; the time from the click to the previous model back, and that it is the previous one.
Slider: for the 1.6M and the 10M-triangle teapot, in each interpolation, ks-slider moves
(pressed, moved, valueChanged -> state -> scene -> frame swapped), the p95 of the
slider-to-frame time (target < 100 ms) with the stand-in's size, then the time from the
release to the full-quality frame.  Turning: the orbit camera turned 2 degrees a frame while
dragging; the stand-in's size after the budget has followed the frames, and fps (target 30).
Figures are printed, never asserted.
"""
from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

from PySide6 import QtCore, QtWidgets

import meshio_course as mc
from benchmarks.bytecode import compile_project
from meshio_course.resources import TEAPOT
from meshio_course.teapot import build_teapot
from shading_lab.qt.settings import AppSettings
from shading_lab.qt.window import start
from tools.snapshot import wait_first_frame
from tools.xvfb import ensure_display

TICK_MS = 10


def _p95(v):
    v = sorted(v)
    return v[int(0.95 * (len(v) - 1))]


class Gaps:
    """The longest wait between ticks of a 10 ms timer on the GUI thread."""

    def __init__(self):
        self.timer = QtCore.QTimer()
        self.timer.setInterval(TICK_MS)
        self.timer.timeout.connect(self._tick)
        self.last = None
        self.worst = 0.0
        self.where = ""
        self.label = ""

    def _tick(self):
        now = time.perf_counter()
        if self.last is not None and now - self.last > self.worst:
            self.worst, self.where = now - self.last, self.label
        self.last = now

    def start(self):
        self.last, self.worst = None, 0.0
        self.timer.start()

    def stop(self):
        self.timer.stop()


def _spin_until(app, done, timeout):
    end = time.perf_counter() + timeout
    while not done() and time.perf_counter() < end:
        app.processEvents(QtCore.QEventLoop.ProcessEventsFlag.AllEvents, 5)
        time.sleep(0.001)
    return done()


def load(app, win, path: str, log=print) -> None:
    gaps = Gaps()
    marks: dict = {}
    t0 = time.perf_counter()
    win.loader.threshold_bytes = 1
    previous = win.view.mesh

    def progressed(*_):
        if "progress" not in marks and win.loader.dialog is not None and win.loader.dialog.value() > 0:
            marks["progress"] = time.perf_counter() - t0
    win.view.still_shown.connect(lambda: marks.setdefault("still", time.perf_counter() - t0))
    win.loader.loaded.connect(lambda *a: marks.setdefault("stand-in", time.perf_counter() - t0))
    timer = QtCore.QTimer()
    timer.timeout.connect(progressed)
    timer.start(5)
    gaps.start()
    gaps.label = "reading"
    win.open_path(path)
    _spin_until(app, lambda: "stand-in" in marks, 600)
    gaps.label = "stand-in on screen, the still frame being drawn"
    heavy = win.view.heavy
    if heavy:
        _spin_until(app, lambda: "still" in marks, 900)
    gaps.stop()
    timer.stop()
    mesh = win.view.mesh
    log(f"load of {os.path.basename(path)} ({os.path.getsize(path) / 1e6:.0f} MB, {mesh.n_faces:,} triangles) "
        f"in the window, a 10 ms timer on the GUI thread:")
    log(f"  longest event-loop stall {1000 * gaps.worst:.0f} ms, while {gaps.where} "
        f"(target < 100 ms: {'met' if gaps.worst < 0.1 else 'NOT met'})")
    log(f"  progress bar first moved after {marks.get('progress', float('nan')):.2f} s; model on screen "
        f"after {marks.get('stand-in', float('nan')):.2f} s"
        + (f" (stand-in of {win.view.stand_in_mesh.n_faces:,} triangles); full still frame after "
           f"{marks.get('still', float('nan')):.2f} s" if heavy else " (drawn whole)"))
    assert mesh is not previous


def cancel(app, win, path: str, log=print) -> None:
    log("cancel of the same load (the previous model stays):")
    for stage, when in (("while reading", "read"), ("while making the stand-in", "prepare")):
        before = win.view.mesh
        state = {}
        prepare = win.loader.prepare
        if when == "prepare":
            def slow_prepare(mesh, stop, prepare=prepare, state=state):
                state["clicked"] = time.perf_counter()
                win.loader.cancel()                      # the click lands as the stand-in starts
                return prepare(mesh, stop)
            win.loader.prepare = slow_prepare
        win.loader.cancelled.connect(lambda p, state=state: state.setdefault("back", time.perf_counter()))
        win.open_path(path)
        if when == "read":
            _spin_until(app, lambda: win.loader.dialog is not None and win.loader.dialog.value() >= 300, 300)
            state["clicked"] = time.perf_counter()
            win.loader.dialog.findChild(QtWidgets.QPushButton).click()      # the dialog's Cancel
        _spin_until(app, lambda state=state: "back" in state, 300)
        win.loader.prepare = prepare
        win.loader.cancelled.disconnect()
        same = win.view.mesh is before
        if "back" not in state:
            log(f"  {stage:<26} NOT cancelled: the load went on")
            continue
        log(f"  {stage:<26} back after {state['back'] - state['clicked']:.2f} s, previous model kept: {same}")


def slider(app, win, mesh, label: str, moves: int, log=print) -> None:
    swaps: list[float] = []
    win.view.plotter.frameSwapped.connect(lambda: swaps.append(time.perf_counter()))
    win.show_mesh(mesh, label)
    view = win.view
    if view.heavy:
        _spin_until(app, lambda: view.scene.still_shown, 900)
    s = win.panel.sliders["ks"].slider
    log(f"slider ks on the {label} ({mesh.n_faces:,} triangles), "
        + ("heavy: the stand-in always, still frames from their thread" if view.heavy else
           "drawn whole when still, the stand-in while dragging") + ":")
    for interp in ("phong", "gouraud", "flat"):
        win.state.interpolation = interp
        if view.heavy:
            _spin_until(app, lambda: view.scene.still_shown, 900)
        else:
            view.scene.wait_for_lod(timeout=600)
        s.sliderPressed.emit()
        times = []
        for i in range(moves):
            n0 = len(swaps)
            t0 = time.perf_counter()
            s.setValue((i * 37 + 100) % 1000)
            _spin_until(app, lambda n0=n0: len(swaps) > n0, 5)
            times.append(1000 * (swaps[-1] - t0))
        size = view.scene.triangles_shown
        t0 = time.perf_counter()
        s.sliderReleased.emit()
        if view.heavy:
            _spin_until(app, lambda: view.scene.still_shown, 900)
        else:
            _spin_until(app, lambda: True, 0)
        back = time.perf_counter() - t0
        p = _p95(times)
        log(f"  {interp:8s} p95 {p:6.1f} ms, median {statistics.median(times):6.1f} ms through "
            f"{size:,} triangles (target < 100 ms: {'met' if p < 100 else 'NOT met'}); "
            f"full quality {back:.2f} s after the release")
    win.view.plotter.frameSwapped.disconnect()


def turning(app, win, frames: int, log=print) -> None:
    view = win.view
    win.state.interpolation = "phong"
    win.state.camera = "orbit"
    if view.heavy:
        _spin_until(app, lambda: view.scene.still_shown, 900)
    view.set_interacting(True)
    sizes, times = [], []
    for _ in range(frames):
        view.turn(2.0, 0.0)
        sizes.append(view.scene.triangles_shown)
        times.append(view.last_frame_ms)
        app.processEvents()
    view.set_interacting(False)
    tail = times[frames // 2:]
    fps = 1000.0 / statistics.median(tail)
    log(f"  orbit turning at {view.viewport_size()[0]}x{view.viewport_size()[1]}: stand-in of {sizes[0]:,} "
        f"triangles at first, {sizes[-1]:,} after {frames} frames; {fps:.1f} fps over the last half "
        f"(target >= 30: {'met' if fps >= 30 else 'NOT met'})")
    win.state.camera = "course"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m benchmarks.bench_heavy", description=__doc__.splitlines()[0])
    ap.add_argument("--file", help="a large course file to load (else one is written from the teapot)")
    ap.add_argument("--steps", type=int, default=396, help="teapot cells per patch side (396: 10M triangles)")
    ap.add_argument("--medium-steps", type=int, default=160, help="160: 1.6M triangles")
    ap.add_argument("--moves", type=int, default=40)
    args = ap.parse_args(argv)
    compile_project()
    ensure_display()
    with tempfile.TemporaryDirectory() as tmp:
        path = args.file
        if path is None:
            path = os.path.join(tmp, "teapot_10M.course")
            t = time.perf_counter()
            mc.write(path, build_teapot(args.steps))
            print(f"wrote {path} ({os.path.getsize(path) / 1e6:.0f} MB) in {time.perf_counter() - t:.0f} s")
        app, win = start(TEAPOT, AppSettings(str(Path(tmp) / "s.ini")), restore_state=False)  # 1200x760
        wait_first_frame(app, win.view)
        cancel(app, win, path)
        load(app, win, path)
        big = win.view.mesh
        turning(app, win, 60)
        slider(app, win, build_teapot(args.medium_steps), "1.6M teapot", args.moves)
        turning(app, win, 60)
        slider(app, win, big, "10M teapot", args.moves)
        win.close()
    app.shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(main())
