"""Big files: time to first frame and peak memory on large course files, against the peers.

Whole processes, interleaved (ours, PyVista, f3d, ours, ...), each reading its file and
writing an 800x600 PNG offscreen without multisampling: `shading-lab render` on the course
file; PyVista reading the same mesh as a binary PLY through VTK (`pyvista.read`, the
plotter's multisampling off) and f3d's Python binding on the same PLY.  Peak memory is each
process's own (`benchmarks.peak`: spawned from a small launcher, since a child's ru_maxrss
starts from the peak of the process that spawns it, and this one builds the meshes; checked
first on `python -c pass`), against the course file's size (target at most 3x); time to
first frame against the fastest peer (target at most 1.0x).  Both rules are checked on
several sizes of the teapot (10M and 2.5M triangles by default).  Then one process of ours
again on the largest, stage by stage (`benchmarks.render_stages`): where the time and the
memory go.

    python -m benchmarks.bench_bigfile [--file PATH | --steps 396 200] [--runs 3] [--size 800x600]
"""
from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

import meshio_course as mc
from benchmarks import peak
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


OURS = "shading-lab render (course file)"


def _contenders(tmp: Path, course: Path, ply: Path, w: int, h: int) -> dict[str, list[str]]:
    return {
        OURS: [sys.executable, "-m", "shading_lab", "render", str(course), "-o", str(tmp / "ours.png"),
               "--size", f"{w}x{h}"],
        "PyVista (binary PLY)": [sys.executable, str(tmp / "pyvista_shot.py"), str(ply), str(tmp / "pv.png")],
        "f3d (binary PLY)": [sys.executable, str(tmp / "f3d_shot.py"), str(ply), str(tmp / "f3d.png")],
    }


def _one_file(tmp: Path, course: Path, mesh: mc.CourseMesh, runs: int, w: int, h: int,
              env: dict[str, str]) -> None:
    """Time and peak memory of each contender on `course` (and the same mesh as PLY), printed."""
    ply = tmp / "teapot.ply"
    save_any(ply, mesh)
    n_faces = mesh.n_faces
    del mesh
    got: dict[str, list[tuple[float, float]]] = {name: [] for name in _contenders(tmp, course, ply, w, h)}
    for _ in range(runs):
        for name, cmd in _contenders(tmp, course, ply, w, h).items():
            try:
                got[name].append(peak.run(cmd, env))
            except RuntimeError as e:
                print(f"{name}: {e}")
    file_mb = course.stat().st_size / 2 ** 20
    print(f"{n_faces:,} triangles: course file {file_mb:.0f} MB, binary PLY {ply.stat().st_size / 2 ** 20:.0f} MB; "
          f"{w}x{h}, {runs} interleaved runs, whole processes, median:")
    med = {}
    for name, results in got.items():
        if not results:
            continue
        secs, peaks = [g[0] for g in results], [g[1] for g in results]
        med[name] = statistics.median(secs)
        print(f"  {name:34s} {med[name]:6.2f} s (min {min(secs):.2f}, max {max(secs):.2f})   "
              f"peak {max(peaks):6.0f} MB = {max(peaks) / file_mb:.2f}x the course file")
    ours = med.get(OURS)
    peers = {k: v for k, v in med.items() if k != OURS}
    if ours and peers:
        best = min(peers, key=peers.__getitem__)
        ratio = ours / peers[best]
        rounds = [a[0] / b[0] for a, b in zip(got[OURS], got[best])]
        paired = statistics.median(rounds)
        verdict = "met" if paired <= 1.0 else "NOT met"
        print(f"ratio to the fastest peer ({best}), median over the rounds: {paired:.2f} "
              f"({min(rounds):.2f}-{max(rounds):.2f}; target <= 1.0: {verdict}); ratio of the medians {ratio:.2f}")
    if ours:
        ratio = max(g[1] for g in got[OURS]) / file_mb
        print(f"our peak over the course file: {ratio:.2f}x  (target <= 3: {'met' if ratio <= 3 else 'NOT met'})")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--file", help="a course file (default: the teapot at each of --steps, made once)")
    ap.add_argument("--steps", type=int, nargs="+", default=[396, 200],
                    help="teapot samples per patch side (396: 10M triangles, 200: 2.5M)")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--size", default="800x600")
    args = ap.parse_args(argv)
    compile_project()
    print(peak.HOW.format(small=peak.self_check()))
    w, h = (int(v) for v in args.size.lower().split("x"))
    env = dict(os.environ)
    env.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
    largest = None
    with tempfile.TemporaryDirectory(prefix="bench-big-") as folder:
        tmp = Path(folder)
        (tmp / "pyvista_shot.py").write_text(PYVISTA_SCRIPT.format(w=w, h=h))
        (tmp / "f3d_shot.py").write_text(F3D_SCRIPT.format(w=w, h=h))
        if args.file:
            course = Path(args.file)
            _one_file(tmp, course, mc.read(course), args.runs, w, h, env)
            largest = course
        else:
            for steps in sorted(args.steps, reverse=True):
                course = tmp / f"teapot{steps}.obj"
                mesh = build_teapot(steps)
                mc.write(course, mesh)
                _one_file(tmp, course, mesh, args.runs, w, h, env)
                del mesh
                largest = largest or course
        subprocess.run([sys.executable, "-m", "benchmarks.render_stages", str(largest),
                        "--size", f"{w}x{h}"], env=env, check=True)
    return 0

if __name__ == "__main__":
    sys.exit(main())
