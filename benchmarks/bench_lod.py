"""Detail benchmark: interaction frame rate with the level-of-detail stand-in, the still
frame against the full-mesh render, the adaptive tessellation levels, and a 10M-triangle file.

    python -m benchmarks.bench_lod [--steps 160] [--large-steps 396] [--skip-large]

Prints: frames per second of the full 1.6M-triangle teapot and of its stand-in while the orbit
camera turns at 800x600 (target >= 30 fps), the largest pixel difference between the still frame
after interacting and a fresh full-mesh render (target 0), the chosen tessellation levels with
their errors on three views, and for a 10M-triangle course file: read time, time to first frame,
peak resident memory against the file size, and how fast a cancel takes effect.
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

import meshio_course as mc
from benchmarks.charts_render import frame_times
from meshio_course.mesh import CourseMesh
from meshio_course.normals import vertex_normals
from meshio_course.teapot import build_teapot, tessellate_teapot
from shading_lab.core.state import ShadingState
from shading_lab.render.headless import HeadlessView, render_image
from shading_lab.render.lod import FrameBudget
from shading_lab.render.tessellation import choose_level

LARGE_SCRIPT = r"""
import json, os, sys, time
def hwm():
    for line in open("/proc/self/status"):
        if line.startswith("VmHWM:"):
            return int(line.split()[1]) * 1024
import meshio_course as mc
from shading_lab.render.headless import HeadlessView
from shading_lab.core.state import ShadingState
mc.read(sys.argv[2])                                # warm: imports and compiled kernels
with HeadlessView(ShadingState(), (64, 48)) as v:
    v.scene.set_mesh(mc.read(sys.argv[2])); v.grab()
base = hwm()
calls = []
t0 = time.perf_counter()
mesh = mc.read(sys.argv[1], progress=lambda d, t: calls.append(d))
t_read = time.perf_counter() - t0
after_read = hwm()
with HeadlessView(ShadingState(), (800, 600)) as view:
    view.scene.set_mesh(mesh)
    img = view.grab()
t_frame = time.perf_counter() - t0
print(json.dumps({"read_s": t_read, "first_frame_s": t_frame, "base": base, "after_read": after_read,
                  "peak": hwm(), "progress_calls": len(calls), "faces": mesh.n_faces,
                  "covered": float((img.sum(2) > img[0, 0].sum()).mean())}))
"""


def interaction(steps: int, log=print):
    """The orbit camera turning on the full mesh, then on the stand-in a FrameBudget sizes from
    these frames as the window's does (three rounds: measure, let the budget follow, swap)."""
    points, faces, _ = tessellate_teapot(steps)
    mesh = CourseMesh(points, faces, vertex_normals(points, faces, "angle"))
    state = ShadingState(camera="orbit")
    size = (800, 600)
    budget = FrameBudget()
    with HeadlessView(state, size) as view:
        scene = view.scene
        scene.lod_budget = budget
        scene.set_mesh(mesh)
        full = frame_times(view)
        for _ in range(3):     # what the window records: the triangles drawn, culling's time aside
            budget.record(scene.triangles_drawn, full - scene.cull_seconds, size[0] * size[1])
        scene.set_interacting(True)
        t = time.perf_counter()
        sizes = []
        for _ in range(3):
            scene.refresh_lod()
            scene.wait_for_lod(timeout=300)
            scene.refresh_lod()
            moving = frame_times(view)
            sizes.append(scene.triangles_shown)
            for _ in range(3):
                budget.record(scene.triangles_drawn, moving - scene.cull_seconds, size[0] * size[1])
        t_lod = time.perf_counter() - t
        scene.set_interacting(False)
        eye = scene.eye()
        still = view.grab()
    reference = render_image(mesh, state, size, orbit_eye=eye)
    diff = int(np.abs(still.astype(int) - reference.astype(int)).max())
    log(f"teapot {mesh.n_faces} triangles at 800x600 (orbit camera turning 2 degrees a frame):")
    log(f"  full mesh        {full * 1e3:7.1f} ms/frame  {1 / full:6.1f} fps")
    log(f"  stand-in {sizes[-1]:>7} {moving * 1e3:7.1f} ms/frame  {1 / moving:6.1f} fps  "
        f"(target >= 30 fps: {'met' if 1 / moving >= 30 else 'NOT met'}); sizes the budget chose "
        f"round by round: {', '.join(f'{s:,}' for s in sizes)} ({t_lod:.2f} s in all)")
    log(f"  still frame after interacting vs fresh full render: max difference {diff}/255 "
        f"(target 0: {'met' if diff == 0 else 'NOT met'})")
    return {"full_fps": 1 / full, "lod_fps": 1 / moving, "lod_faces": sizes[-1], "still_diff": diff}


def levels(log=print):
    views = {"course": ShadingState(),
             "orbit (2, 3, 4)": ShadingState(camera="orbit", camera_position=(2.0, 3.0, 4.0)),
             "course, light from the left": ShadingState(light_position=(-4.0, 1.0, 2.0), shininess=100.0)}
    log("adaptive tessellation at 400x300 (interior mean <= 1/255, max <= 8/255):")
    for name in ("teapot", "sphere-uv"):
        for label, state in views.items():
            c = choose_level(name, state, (400, 300))
            row = c.rows[-1]
            log(f"  {name:<10} {label:<28} level {c.level:>3} ({row['faces']:>6} triangles): "
                f"mean {row['mean'] * 255:.2f}/255, max {row['max'] * 255:.1f}/255")


def large(steps: int, log=print):
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "teapot_10M.course")
        warm = os.path.join(tmp, "warm.course")
        t = time.perf_counter()
        mc.write(path, build_teapot(steps))
        mc.write(warm, build_teapot(8))
        size = os.path.getsize(path)
        log(f"large file: teapot {steps}x{steps} per patch, {size / 1e6:.0f} MB "
            f"(written in {time.perf_counter() - t:.0f} s)")
        r = subprocess.run([sys.executable, "-c", LARGE_SCRIPT, path, warm], capture_output=True,
                           text=True, check=True)
        d = json.loads(r.stdout.strip().splitlines()[-1])
        log(f"  {d['faces']} triangles: read {d['read_s']:.2f} s ({d['progress_calls']} progress "
            f"reports), first frame at 800x600 after {d['first_frame_s']:.2f} s")
        log(f"  peak memory above the warmed-up interpreter: after reading "
            f"{(d['after_read'] - d['base']) / 1e6:.0f} MB ({(d['after_read'] - d['base']) / size:.2f}x "
            f"the file), with the scene drawn {(d['peak'] - d['base']) / 1e6:.0f} MB "
            f"({(d['peak'] - d['base']) / size:.2f}x the file)")
        # cancel: the progress callback says stop after a tenth of the file
        t = time.perf_counter()
        try:
            mc.read(path, progress=lambda done, total: done < total / 10)
        except mc.ReadCancelled:
            log(f"  cancel at 10% takes effect after {time.perf_counter() - t:.2f} s")
        return d, size


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--steps", type=int, default=160, help="teapot cells per patch side (160: 1.6M)")
    ap.add_argument("--large-steps", type=int, default=396, help="396: 10M triangles")
    ap.add_argument("--skip-large", action="store_true")
    args = ap.parse_args(argv)
    interaction(args.steps)
    levels()
    if not args.skip_large:
        large(args.large_steps)
    return 0


if __name__ == "__main__":
    sys.exit(main())
