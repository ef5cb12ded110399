"""Big files: time to first frame and peak memory on a 10M-triangle course file, against the peers.

Whole processes, interleaved (ours, PyVista, f3d, ours, ...), each reading its file and
writing an 800x600 PNG offscreen without multisampling: `shading-lab render` on the course
file; PyVista reading the same mesh as a binary PLY through VTK (`pyvista.read`, the
plotter's multisampling off) and f3d's Python binding on the same PLY.  Peak memory is each
process's own high-water mark (`os.wait4`'s ru_maxrss), against the course file's size
(target at most 3x); time to first frame against the fastest peer (target at most 1.0x).
Then one process of ours again, stage by stage (`benchmarks.render_stages`): where the time
and the memory go.

    python -m benchmarks.bench_bigfile [--file PATH | --steps 396] [--runs 3] [--size 800x600]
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

import meshio_course as mc
from benchmarks.bench_screenshot import F3D_SCRIPT
from benchmarks.bytecode import compile_project
from meshio_course.convert import save_any
from meshio_course.teapot import build_teapot

PYVISTA_SCRIPT = """
import sys
import pyvista as pv
pv.global_theme.multi_samples = 1
mesh = pv.read(sys.argv[1])
pl = pv.Plotter(off_screen=True, window_size=({w}, {h}))
pl.render_window.SetMultiSamples(0)
pl.add_mesh(mesh, smooth_shading=True)
pl.screenshot(sys.argv[2])
"""


def _run(cmd, env) -> tuple[float, float]:
    """(wall seconds, peak resident MB) of one whole process."""
    t = time.perf_counter()
    p = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    err = p.stderr.read().decode(errors="replace")
    _, status, usage = os.wait4(p.pid, 0)
    dt = time.perf_counter() - t
    p.returncode = code = os.waitstatus_to_exitcode(status)
    if code != 0:
        raise RuntimeError(f"{cmd[1]} ... failed ({code}): {err.strip().splitlines()[-1:]}")
    return dt, usage.ru_maxrss / 1024


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--file", help="a course file (default: the teapot at --steps, made once)")
    ap.add_argument("--steps", type=int, default=396, help="teapot samples per patch side (396: 10M triangles)")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--size", default="800x600")
    args = ap.parse_args(argv)
    compile_project()
    w, h = (int(v) for v in args.size.lower().split("x"))
    env = dict(os.environ)
    env.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
    with tempfile.TemporaryDirectory(prefix="bench-big-") as tmp:
        tmp = Path(tmp)
        course = Path(args.file) if args.file else tmp / "teapot.obj"
        mesh = mc.read(course) if args.file else build_teapot(args.steps)
        if not args.file:
            mc.write(course, mesh)
        ply = tmp / "teapot.ply"
        save_any(ply, mesh)
        n_faces = mesh.n_faces
        del mesh
        (tmp / "pyvista_shot.py").write_text(PYVISTA_SCRIPT.format(w=w, h=h))
        (tmp / "f3d_shot.py").write_text(F3D_SCRIPT.format(w=w, h=h))
        contenders = {
            "shading-lab render (course file)": [sys.executable, "-m", "shading_lab", "render", str(course),
                                                 "-o", str(tmp / "ours.png"), "--size", f"{w}x{h}"],
            "PyVista (binary PLY)": [sys.executable, str(tmp / "pyvista_shot.py"), str(ply), str(tmp / "pv.png")],
            "f3d (binary PLY)": [sys.executable, str(tmp / "f3d_shot.py"), str(ply), str(tmp / "f3d.png")],
        }
        runs = {name: [] for name in contenders}
        for _ in range(args.runs):
            for name, cmd in contenders.items():
                try:
                    runs[name].append(_run(cmd, env))
                except RuntimeError as e:
                    print(f"{name}: {e}")
        file_mb = course.stat().st_size / 2 ** 20
        print(f"{n_faces:,} triangles: course file {file_mb:.0f} MB, binary PLY {ply.stat().st_size / 2 ** 20:.0f} MB; "
              f"{w}x{h}, {args.runs} interleaved runs, whole processes, median:")
        med = {}
        for name, got in runs.items():
            if not got:
                continue
            secs, peaks = [g[0] for g in got], [g[1] for g in got]
            med[name] = statistics.median(secs)
            print(f"  {name:34s} {med[name]:6.2f} s (min {min(secs):.2f}, max {max(secs):.2f})   "
                  f"peak {max(peaks):6.0f} MB = {max(peaks) / file_mb:.2f}x the course file")
        ours = med.get("shading-lab render (course file)")
        peers = {k: v for k, v in med.items() if not k.startswith("shading-lab")}
        if ours and peers:
            best = min(peers, key=peers.get)
            ratio = ours / peers[best]
            verdict = "met" if ratio <= 1.0 else "NOT met"
            print(f"ratio to the fastest peer ({best}): {ratio:.2f}  (target <= 1.0: {verdict})")
        subprocess.run([sys.executable, "-m", "benchmarks.render_stages", str(course),
                        "--size", f"{w}x{h}"], env=env, check=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
