"""Where the time and the memory of one `shading-lab render` go: its stages in a fresh process.

    python -m benchmarks.render_stages FILE [--size 800x600]

Imports, read, what is shaded (the normals), the offscreen window and its context, the
scene's VTK arrays, the first frame (for a large mesh: of which culling), the draw alone
(timed as a second frame of the same view), PNG encoding; each with the resident memory
after it, then the process's peak.  The benchmarks of the headless render and of big files
print it.
"""
from __future__ import annotations

import argparse
import gc
import os
import sys
import tempfile
import time

T0 = time.perf_counter()
gc.disable()          # as `shading-lab` loads a command (cli.main.console): frozen after the imports

from meshio_course.convert import load_any  # noqa: E402  (timed from the process's start)
from shading_lab.core.geometry import shading_geometry  # noqa: E402
from shading_lab.core.state import ShadingState  # noqa: E402
from shading_lab.render.cull import CULL_FACES, covering_faces  # noqa: E402
from shading_lab.render.headless import HeadlessView  # noqa: E402
from shading_lab.render.images import save_image  # noqa: E402


def rss(field: str = "VmRSS") -> float:
    """This process's VmRSS or VmHWM in MB."""
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith(field + ":"):
                return int(line.split()[1]) / 1024
    return float("nan")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("file")
    ap.add_argument("--size", default="800x600")
    args = ap.parse_args(argv)
    w, h = (int(v) for v in args.size.lower().split("x"))
    gc.freeze()
    gc.enable()
    rows = [("imports (from the process's start)", time.perf_counter() - T0, rss())]
    t = time.perf_counter()

    def mark(name):
        nonlocal t
        rows.append((name, time.perf_counter() - t, rss()))
        t = time.perf_counter()

    mesh = load_any(args.file)
    mark("read (points, normals, faces)")
    state = ShadingState()
    shading_geometry(mesh, state)
    mark("what is shaded: the file's normals, checked")
    view = HeadlessView(state, (w, h))
    view.window.Initialize()          # what the first frame would do first
    mark("context (EGL window)")
    view.scene.set_mesh(mesh)
    mark("VTK arrays (scene.set_mesh, the above included)")
    first = view.grab()
    mark("first frame: upload, draw, read back")
    scene = view.scene
    if mesh.n_faces >= CULL_FACES:
        mvp = scene.clip_matrix(w, h)
        t = time.perf_counter()
        kept = covering_faces(scene._full.points, scene._full.faces, mvp, w, h)
        mark(f"  of which culling (kept {len(kept) / mesh.n_faces:.0%} of the faces)")
    view.grab()
    mark("  of which draw and read back (a second frame)")
    with tempfile.TemporaryDirectory() as tmp:
        save_image(os.path.join(tmp, "first.png"), first)
    mark("encode PNG")
    view.close()
    file_mb = os.path.getsize(args.file) / 2 ** 20
    print(f"stages of one render of {os.path.basename(args.file)} ({mesh.n_faces:,} triangles, "
          f"{file_mb:.1f} MB) at {w}x{h}, in a fresh process:")
    print(f"  {'stage':50s} {'seconds':>8s} {'RSS after (MB)':>15s}")
    for name, dt, mb in rows:
        print(f"  {name:50s} {dt:8.3f} {mb:15.0f}")
    hwm = rss("VmHWM")
    print(f"  peak resident {hwm:.0f} MB = {hwm / file_mb:.2f}x the file")
    return 0


if __name__ == "__main__":
    sys.exit(main())
