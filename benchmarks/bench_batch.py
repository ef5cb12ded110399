"""Batch pictures: one `shading-lab render` of 20 meshes against a loop of f3d's Python binding (one
process per picture) and against one PyVista script that renders them all.

The 20 meshes are varied: the bundled teapot and 19 of the built-in exact surfaces at levels from
a few hundred to about 130,000 triangles, each written once, before timing, as a Wavefront OBJ
with its normals, which every contender reads.  Each contender writes one 800x600 PNG per mesh;
the figure of merit is pictures per second over the whole run (start-up included).  Runs go in
rounds, one run of each contender per round, the order turning from round to round; a ratio is
the median over the rounds of ours over the other's pictures per second in the same round.
Targets: at least 3x the f3d loop, at least 1.0x the PyVista script.  A contender that is not
installed is skipped with a line saying so.

    python -m benchmarks.bench_batch [--rounds 3] [--size 800x600]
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
from meshio_course.convert import save_any
from meshio_course.resources import TEAPOT

# (surface, level) of the 19 meshes besides the teapot
SURFACES = [("teapot", 8), ("teapot", 16), ("teapot", 32), ("sphere-uv", 32), ("sphere-uv", 64),
            ("sphere-uv", 128), ("torus-uv", 24), ("torus-uv", 64), ("torus-uv", 128), ("ellipsoid-uv", 48),
            ("ellipsoid-uv", 96), ("sphere", 24), ("sphere", 64), ("torus", 32), ("torus", 48), ("torus", 96),
            ("ellipsoid", 32), ("sphere-tetra", 5), ("sphere-tetra", 7)]

F3D_SCRIPT = """
import sys
import f3d
eng = f3d.Engine.create(True)
eng.window.size = ({w}, {h})
eng.scene.add(sys.argv[1])
eng.window.render_to_image().save(sys.argv[2])
"""

PYVISTA_SCRIPT = """
import sys
from pathlib import Path
import pyvista as pv
out = Path(sys.argv[1])
for name in sys.argv[2:]:
    mesh = pv.read(name)
    pl = pv.Plotter(off_screen=True, window_size=({w}, {h}))
    pl.add_mesh(mesh, color=(0.85, 0.55, 0.25), smooth_shading=True, specular=0.5, specular_power=32)
    pl.screenshot(str(out / (Path(name).stem + ".png")))
    pl.close()
"""


def meshes(folder: Path) -> tuple[list[Path], list[int]]:
    """The 20 meshes as Wavefront OBJ files in `folder`, and their triangle counts."""
    from shading_lab.render.tessellation import mesher
    made = [(TEAPOT.stem, meshio_course.read(TEAPOT))]
    made += [(f"{name}-{level}", mesher(name)(level)) for name, level in SURFACES]
    paths = []
    for i, (stem, mesh) in enumerate(made):
        path = folder / f"m{i + 1:02d}-{stem}.obj"
        save_any(path, mesh, "obj")
        paths.append(path)
    return paths, [len(m.faces) for _, m in made]


def _run(cmds: list[list[str]], env: dict[str, str]) -> float:
    t = time.perf_counter()
    for cmd in cmds:
        r = subprocess.run(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if r.returncode != 0:
            raise RuntimeError(f"{' '.join(cmd[:4])} ... failed ({r.returncode}): "
                               f"{r.stderr.strip().splitlines()[-1:]}")
    return time.perf_counter() - t


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--size", default="800x600")
    args = ap.parse_args(argv)
    w, h = (int(v) for v in args.size.lower().split("x"))
    env = dict(os.environ)
    env.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
    with tempfile.TemporaryDirectory(prefix="bench-batch-") as tmp:
        tmp = Path(tmp)
        files, triangles = meshes(tmp)
        outs = {name: tmp / name for name in ("ours", "f3d", "pyvista")}
        for folder in outs.values():
            folder.mkdir()
        (tmp / "f3d_shot.py").write_text(F3D_SCRIPT.format(w=w, h=h))
        (tmp / "pyvista_all.py").write_text(PYVISTA_SCRIPT.format(w=w, h=h))
        contenders = {
            "shading-lab render (one process)": [[sys.executable, "-m", "shading_lab", "render", *map(str, files),
                                                  "-o", str(outs["ours"] / "{stem}.png"), "--size", f"{w}x{h}"]],
            "f3d (Python), one process each": [[sys.executable, str(tmp / "f3d_shot.py"), str(p),
                                                str(outs["f3d"] / (p.stem + ".png"))] for p in files],
            "PyVista script (one process)": [[sys.executable, str(tmp / "pyvista_all.py"), str(outs["pyvista"]),
                                              *map(str, files)]],
        }
        available = {}
        for name, cmds in contenders.items():
            try:
                _run(cmds[:1], env)             # warm the file cache and any on-disk caches
                available[name] = cmds
            except (RuntimeError, OSError) as e:
                print(f"skipping {name}: {e}")
        rates: dict[str, list[float]] = {name: [] for name in available}
        names = list(available)
        for i in range(args.rounds):
            for name in names[i % len(names):] + names[:i % len(names)]:
                rates[name].append(len(files) / _run(available[name], env))
    print(f"{len(files)} meshes ({min(triangles)} to {max(triangles)} triangles, {sum(triangles)} in all) "
          f"at {w}x{h}, {args.rounds} rounds, pictures per second over the whole run (median; min-max):")
    for name, r in rates.items():
        print(f"  {name:34s} {statistics.median(r):6.2f}   ({min(r):.2f}-{max(r):.2f})")
    ours = rates.get("shading-lab render (one process)")
    for other, target in (("f3d (Python), one process each", 3.0), ("PyVista script (one process)", 1.0)):
        theirs = rates.get(other)
        if ours and theirs:
            ratio = statistics.median(a / b for a, b in zip(ours, theirs))
            print(f"ratio shading-lab / {other} = {ratio:.2f}x  "
                  f"(target >= {target:g}x: {'met' if ratio >= target else 'NOT met'})")
        else:
            print(f"ratio to {other}: not available (not installed or failed)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
