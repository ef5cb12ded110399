"""Headless screenshot speed: `shading-lab render` against f3d's Python binding, whole processes.

Each contender is a fresh Python process that reads the teapot, renders it
offscreen at 800x600 and writes a PNG.  Runs go in rounds, one run of each contender
per round, the order turning from round to round, so that the machine's drift (its speed
here wanders by a third from one second to the next) hits all alike.  The figure of merit
is the median over the rounds of shading-lab's time over f3d's in the same round (target
<= 1.0); the ratio of the two medians is printed beside it.  f3d cannot read the course
format, so it gets the same mesh (points, normals, faces) as a Wavefront OBJ written once
before timing.  A bare VTK script (PNG writer, no project code) is timed too, for
orientation.  Last, the start-up budget of one render of ours (imports, context creation,
read, render, encode: `benchmarks.render_stages`).

    python -m benchmarks.bench_screenshot [--runs 21] [--size 800x600]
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

F3D_SCRIPT = """
import sys
import f3d
eng = f3d.Engine.create(True)
eng.window.size = ({w}, {h})
eng.scene.add(sys.argv[1])
eng.window.render_to_image().save(sys.argv[2])
"""

VTK_SCRIPT = """
import sys
import numpy as np
from vtkmodules.vtkRenderingOpenGL2 import vtkEGLRenderWindow
from vtkmodules.vtkRenderingCore import vtkRenderer, vtkActor, vtkPolyDataMapper, vtkWindowToImageFilter
from vtkmodules.vtkIOGeometry import vtkOBJReader
from vtkmodules.vtkIOImage import vtkPNGWriter
r = vtkOBJReader(); r.SetFileName(sys.argv[1])
m = vtkPolyDataMapper(); m.SetInputConnection(r.GetOutputPort())
a = vtkActor(); a.SetMapper(m)
ren = vtkRenderer(); ren.AddActor(a)
win = vtkEGLRenderWindow(); win.SetOffScreenRendering(1); win.SetMultiSamples(0)
win.SetSize({w}, {h}); win.AddRenderer(ren); ren.ResetCamera(); win.Render()
g = vtkWindowToImageFilter(); g.SetInput(win); g.Update()
wr = vtkPNGWriter(); wr.SetFileName(sys.argv[2]); wr.SetInputConnection(g.GetOutputPort()); wr.Write()
"""


def _write_wavefront(src: Path, dst: Path) -> None:
    mesh = meshio_course.read(src)
    with open(dst, "w") as f:
        for p in mesh.points:
            f.write(f"v {p[0]:.6g} {p[1]:.6g} {p[2]:.6g}\n")
        for n in mesh.normals:
            f.write(f"vn {n[0]:.6g} {n[1]:.6g} {n[2]:.6g}\n")
        for t in mesh.faces + 1:
            f.write(f"f {t[0]}//{t[0]} {t[1]}//{t[1]} {t[2]}//{t[2]}\n")


def _time(cmd, env) -> float:
    t = time.perf_counter()
    r = subprocess.run(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    dt = time.perf_counter() - t
    if r.returncode != 0:
        raise RuntimeError(f"{cmd[0]} ... failed ({r.returncode}): {r.stderr.strip().splitlines()[-1:]}")
    return dt


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=21)
    ap.add_argument("--size", default="800x600")
    args = ap.parse_args(argv)
    compile_project()
    w, h = (int(v) for v in args.size.lower().split("x"))
    env = dict(os.environ)
    env.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
    with tempfile.TemporaryDirectory(prefix="bench-shot-") as tmp:
        tmp = Path(tmp)
        wavefront = tmp / "teapot_wavefront.obj"
        _write_wavefront(TEAPOT, wavefront)
        (tmp / "f3d_shot.py").write_text(F3D_SCRIPT.format(w=w, h=h))
        (tmp / "vtk_shot.py").write_text(VTK_SCRIPT.format(w=w, h=h))
        contenders = {
            "shading-lab render": [sys.executable, "-m", "shading_lab", "render", str(TEAPOT), "-o",
                                   str(tmp / "ours.png"), "--camera", "course", "--size", f"{w}x{h}"],
            "f3d (Python)": [sys.executable, str(tmp / "f3d_shot.py"), str(wavefront), str(tmp / "f3d.png")],
            "bare VTK script": [sys.executable, str(tmp / "vtk_shot.py"), str(wavefront), str(tmp / "vtk.png")],
        }
        available = {}
        for name, cmd in contenders.items():
            try:
                _time(cmd, env)              # warm the file cache and any on-disk caches
                available[name] = cmd
            except RuntimeError as e:
                print(f"skipping {name}: {e}")
        times = {name: [] for name in available}
        names = list(available)
        for i in range(args.runs):
            for name in names[i % len(names):] + names[:i % len(names)]:
                times[name].append(_time(available[name], env))
    print(f"teapot ({TEAPOT.name}) at {w}x{h}, {args.runs} rounds, whole processes, median wall time:")
    med = {name: statistics.median(t) for name, t in times.items()}
    for name, t in med.items():
        print(f"  {name:20s} {t:6.3f} s   (min {min(times[name]):.3f}, max {max(times[name]):.3f})")
    ours, f3d = times.get("shading-lab render"), times.get("f3d (Python)")
    if ours and f3d:
        paired = statistics.median(a / b for a, b in zip(ours, f3d))
        print(f"ratio shading-lab / f3d, median over the rounds = {paired:.2f}  "
              f"(target <= 1.0: {'met' if paired <= 1.0 else 'NOT met'}); "
              f"ratio of the medians {statistics.median(ours) / statistics.median(f3d):.2f}")
    else:
        print("ratio to f3d not available (f3d not installed or failed)")
    subprocess.run([sys.executable, "-m", "benchmarks.render_stages", str(TEAPOT), "--size", f"{w}x{h}"],
                   env=env, check=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
