"""The README's picture of the window: `python -m app.snapshot docs/window.png` (`make screenshot`).

Opens the real window on the bundled teapot (default state, a private settings
file so the user's are untouched), clicks the middle of the surface so the
lecture's vectors and the readout show, grabs the whole window and writes it
atomically.  Starts its own Xvfb when no DISPLAY is set (`ensure_display`, also
used by benchmarks/bench_gui.py).
"""
from __future__ import annotations

import argparse
import atexit
import os
import shutil
import subprocess
import sys
import tempfile
import time

__all__ = ["ensure_display", "wait_first_frame", "main"]

_XVFB: subprocess.Popen | None = None


def ensure_display(size: str = "1600x1000x24") -> str:
    """Return $DISPLAY, starting a private Xvfb (stopped at exit) when none is set."""
    global _XVFB
    os.environ.setdefault("QT_QPA_PLATFORM", "xcb")
    if os.environ.get("DISPLAY"):
        return os.environ["DISPLAY"]
    exe = shutil.which("Xvfb")
    if exe is None:
        raise RuntimeError("no DISPLAY and no Xvfb to start one (install it: make sysdeps)")
    r, w = os.pipe()
    _XVFB = subprocess.Popen([exe, "-displayfd", str(w), "-screen", "0", size, "-nolisten", "tcp"],
                             pass_fds=(w,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(w)
    with os.fdopen(r) as f:
        number = f.readline().strip()
    if not number:
        _XVFB.kill()
        raise RuntimeError("Xvfb did not start")
    atexit.register(_stop_xvfb)
    os.environ["DISPLAY"] = f":{number}"
    return os.environ["DISPLAY"]


def _stop_xvfb() -> None:
    if _XVFB is not None and _XVFB.poll() is None:
        _XVFB.terminate()
        try:
            _XVFB.wait(5)
        except subprocess.TimeoutExpired:
            _XVFB.kill()


def wait_first_frame(app, view, timeout: float = 30.0) -> float:
    """Spin the event loop until `view`'s OpenGL widget has put a frame on screen; returns when."""
    seen: list[float] = []
    view.plotter.frameSwapped.connect(lambda: seen.append(time.perf_counter()))
    end = time.perf_counter() + timeout
    while not seen and time.perf_counter() < end:
        app.processEvents()
        time.sleep(0.001)
    if not seen:
        raise RuntimeError("the view showed no frame")
    return seen[0]


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m app.snapshot", description=__doc__.splitlines()[0])
    ap.add_argument("output", help="PNG to write")
    ap.add_argument("--size", default="1280x760", help="window size WxH (default 1280x760)")
    ap.add_argument("--file", default=None, help="mesh to show (default: the bundled teapot)")
    args = ap.parse_args(argv)
    w, h = (int(v) for v in args.size.lower().split("x"))
    try:
        ensure_display()
    except RuntimeError as e:
        print(f"snapshot: {e}", file=sys.stderr)
        return 2
    from PySide6 import QtWidgets
    from .settings import AppSettings
    from .window import DEFAULT_MESH, MainWindow
    app = QtWidgets.QApplication.instance() or QtWidgets.QApplication([sys.argv[0]])
    with tempfile.TemporaryDirectory() as tmp:
        win = MainWindow(args.file or DEFAULT_MESH, settings=AppSettings(os.path.join(tmp, "s.ini")),
                         restore_state=False)
        win.resize(w, h)
        win.show()
        wait_first_frame(app, win.view)
        for _ in range(20):
            app.processEvents()
            time.sleep(0.01)
        vw, vh = win.view.viewport_size()
        win.view.pick(vw * 0.45, vh * 0.52)     # the lecture's vectors on the body
        for _ in range(20):
            app.processEvents()
            time.sleep(0.01)
        pixmap = win.grab()
        out = os.path.abspath(args.output)
        os.makedirs(os.path.dirname(out), exist_ok=True)
        from meshio_course.files import atomic_path
        with atomic_path(out, ".png") as part:
            if not pixmap.save(part, "PNG"):
                raise OSError(f"{out}: cannot write the PNG")
        win.close()
        app.processEvents()
    print(f"wrote {out} ({pixmap.width()}x{pixmap.height()})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
