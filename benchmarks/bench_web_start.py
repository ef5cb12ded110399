"""Page ready: from the start of `shading-lab web` to the first frame in the browser, against
PyVista's trame server showing the same mesh.

    python -m benchmarks.bench_web_start [--runs 5]

Each run starts the server in a fresh process (the clock starts at the spawn), waits for the
address it prints, opens it in a headless Chromium started beforehand (1280x900), and stops the
clock when the page's remote view shows a picture (its image loaded and not one flat colour,
polled every 20 ms).  Ours: `shading-lab web` on the bundled teapot, so the front door, the tab's
session process and its first frame.  PyVista's: a trame server (trame-pyvista's `plotter_ui`
in server-rendering mode, a Vuetify 3 page) with the teapot (written once as VTP, read by
PyVista, smooth shading) in an offscreen Plotter.  Both render through EGL.  The two are
interleaved run by run, run 0 warming the disk and the compiled caches; the ratio of the medians
is printed (target <= 1.0).  Figures are printed, never asserted.
"""
from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import time

import meshio_course as mc
from benchmarks.browser import Server, chromium, first_frame
from benchmarks.bytecode import compile_project
from meshio_course.resources import TEAPOT

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

PYVISTA = r"""
import sys
import pyvista as pv
from trame.app import get_server
from trame.ui.vuetify3 import SinglePageLayout
from trame_pyvista.ui import plotter_ui
server = get_server(client_type="vue3")
plotter = pv.Plotter(off_screen=True, window_size=(800, 600))
plotter.add_mesh(pv.read(sys.argv[1]), smooth_shading=True)
with SinglePageLayout(server) as layout:
    layout.title.set_text("PyVista")
    with layout.content:
        plotter_ui(plotter, mode="server")
server.controller.on_server_ready.add(lambda **_: print(f"http://127.0.0.1:{server.port}/", flush=True))
server.start(host="127.0.0.1", port=0, open_browser=False, show_connection_info=False)
"""


def page_ready(browser, argv: list[str]) -> float:
    """Seconds from the spawn of `argv` to the first picture in its page."""
    server = Server(argv, cwd=ROOT)
    try:
        browser.get(server.url)
        return first_frame(browser, 300) - server.spawned
    finally:
        server.stop()
        browser.get("about:blank")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m benchmarks.bench_web_start", description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5)
    args = ap.parse_args(argv)
    compile_project()
    ours, theirs = [], []
    with tempfile.TemporaryDirectory() as tmp:
        vtp = os.path.join(tmp, "teapot.vtp")
        mc.save_any(vtp, mc.read(TEAPOT))
        script = os.path.join(tmp, "pyvista_server.py")
        with open(script, "w") as f:
            f.write(PYVISTA)
        browser = chromium()
        try:
            for run in range(args.runs + 1):            # run 0 warms the disk and the compiled caches
                a = page_ready(browser, [sys.executable, "-m", "shading_lab", "web", "--port", "0"])
                b = page_ready(browser, [sys.executable, script, vtp])
                if run:
                    ours.append(a)
                    theirs.append(b)
                time.sleep(0.5)
        finally:
            browser.quit()
    mo, mt = statistics.median(ours), statistics.median(theirs)
    print(f"page ready (first frame in the browser) after the server's start, {args.runs} interleaved runs, "
          f"median (min-max):")
    print(f"  shading-lab web             {mo:.2f} s ({min(ours):.2f}-{max(ours):.2f})")
    print(f"  PyVista's trame server      {mt:.2f} s ({min(theirs):.2f}-{max(theirs):.2f})")
    print(f"  ratio {mo / mt:.2f} (target <= 1.0: {'met' if mo / mt <= 1.0 else 'NOT met'})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
