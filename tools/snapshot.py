"""The README's picture of the window: `python -m tools.snapshot docs/window.png` (`make screenshot`);
`--language ko` for the Korean window (docs/window_ko.png).

Opens the real window on the bundled teapot (default state, a private settings
file so the user's are untouched), clicks the middle of the surface so the
lecture's vectors and the readout show, grabs the whole window and writes it
atomically.  Starts its own Xvfb when no DISPLAY is set (`tools.xvfb`).
"""
from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time

from meshio_course.files import atomic_path
from meshio_course.resources import TEAPOT
from tools.xvfb import ensure_display

__all__ = ["wait_first_frame", "main"]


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
    ap = argparse.ArgumentParser(prog="python -m tools.snapshot", description=__doc__.splitlines()[0])
    ap.add_argument("output", help="PNG to write")
    ap.add_argument("--size", default="1280x760", help="window size WxH (default 1280x760)")
    ap.add_argument("--file", default=None, help="mesh to show (default: the bundled teapot)")
    ap.add_argument("--language", default="en", help="the window's language: en (default) or ko")
    args = ap.parse_args(argv)
    w, h = (int(v) for v in args.size.lower().split("x"))
    try:
        ensure_display()
    except RuntimeError as e:
        print(f"snapshot: {e}", file=sys.stderr)
        return 2
    from PySide6 import QtWidgets  # after the display exists: Qt reads $DISPLAY at start-up

    from shading_lab.qt.settings import AppSettings
    from shading_lab.qt.window import MainWindow
    app = QtWidgets.QApplication.instance() or QtWidgets.QApplication([sys.argv[0]])
    with tempfile.TemporaryDirectory() as tmp:
        settings = AppSettings(os.path.join(tmp, "s.ini"))
        settings.set_language(args.language)
        win = MainWindow(args.file or TEAPOT, settings=settings, restore_state=False)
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
        with atomic_path(out, ".png") as part:
            if not pixmap.save(part, "PNG"):
                raise OSError(f"{out}: cannot write the PNG")
        win.close()
        app.processEvents()
    print(f"wrote {out} ({pixmap.width()}x{pixmap.height()})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
