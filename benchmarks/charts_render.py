"""What detail costs, as charts and tables: `python -m benchmarks.charts_render [--out DIR]`.

Writes `benchmarks/results/render_cost.png` + `.md` (frame time against triangle count for the full
mesh and its level-of-detail stand-in, 800x600, the orbit camera turning 2 degrees a
frame) and `benchmarks/results/tessellation_error.png` + `.md` (image error and frame time against the
tessellation level for the teapot and the sphere, with the automatically chosen level
marked).  Every frame goes through the offscreen scene that `shading-lab render` uses.
"""
from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from collections.abc import Callable

import matplotlib
import matplotlib.pyplot as plt

from meshio_course.files import atomic_path
from meshio_course.mesh import CourseMesh
from meshio_course.normals import vertex_normals
from meshio_course.teapot import tessellate_teapot
from shading_lab.core.state import ShadingState
from shading_lab.render.headless import HeadlessView
from shading_lab.render.lod import FrameBudget, cluster
from shading_lab.render.tessellation import choose_level

matplotlib.use("Agg")     # charts to files, whatever display there is

RESULTS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "results")

__all__ = ["frame_times", "render_cost", "tessellation_error", "run"]

TEAPOT_STEPS = (8, 16, 32, 64, 96, 128, 160)        # 8k .. 1.6M triangles


def frame_times(view, frames: int = 12) -> float:
    """Median seconds per frame while the orbit camera turns (2 degrees a frame)."""
    cam = view.scene.renderer.GetActiveCamera()
    view.window.Render()                         # upload once
    times = []
    for _ in range(frames):
        cam.Azimuth(2.0)
        t = time.perf_counter()
        view.window.Render()
        view.window.WaitForCompletion()
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def render_cost(size=(800, 600), steps=TEAPOT_STEPS, log=print):
    """Rows: triangles, full-mesh frame seconds, stand-in triangles and frame seconds; the
    stand-in's size chosen by a FrameBudget that learns from the full meshes' frames, as the
    window's does."""
    rows = []
    state = ShadingState(camera="orbit")
    budget = FrameBudget()
    with HeadlessView(state, size) as view:
        for k in steps:
            points, faces, _ = tessellate_teapot(k)
            normals = vertex_normals(points, faces, "angle")
            view.scene.set_mesh(CourseMesh(points, faces, normals))
            full = frame_times(view)
            budget.record(len(faces), full)
            target = budget.stand_in_size(len(faces))
            lod_faces, lod_t = len(faces), full
            if target is not None:
                p, f, n = cluster(points, faces, normals, target)
                view.scene.set_mesh(CourseMesh(p, f, n))
                lod_faces, lod_t = len(f), frame_times(view)
            rows.append({"triangles": len(faces), "full_s": full, "lod_triangles": lod_faces,
                         "lod_s": lod_t})
            log(f"  {len(faces):>9} triangles: full {full * 1e3:7.1f} ms ({1 / full:5.1f} fps), "
                f"LOD {lod_faces:>7} triangles {lod_t * 1e3:6.1f} ms ({1 / lod_t:5.1f} fps)")
    return rows


def tessellation_error(size=(400, 300), names=("teapot", "sphere-uv"), log=print):
    """name -> DetailChoice with every level rendered (for the chart)."""
    out = {}
    for name in names:
        choice = choose_level(name, ShadingState(), size, all_levels=True)
        out[name] = choice
        log(f"  {name}: {choice.reason}")
    return out


def _atomic_text(path, text):
    with atomic_path(path, ".md") as tmp:
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(text)


def _atomic_figure(fig, path):
    with atomic_path(path, ".png") as tmp:
        fig.savefig(tmp, dpi=110, format="png")


def run(out_dir: str = RESULTS, log: Callable[[str], object] = print) -> list[str]:
    """Measure, then write both charts and their tables into `out_dir`; returns the paths."""
    os.makedirs(out_dir, exist_ok=True)
    log("render cost (800x600, orbit camera turning):")
    cost = render_cost(log=log)
    log("tessellation error (400x300, course camera):")
    tess = tessellation_error(log=log)

    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    tri = [r["triangles"] for r in cost]
    ax.loglog(tri, [r["full_s"] * 1e3 for r in cost], "o-", label="full mesh")
    ax.loglog(tri, [r["lod_s"] * 1e3 for r in cost], "s--", label="level of detail while interacting")
    ax.axhline(1000 / 30, color="grey", lw=0.8, ls=":")
    ax.text(tri[0], 1000 / 30 * 1.08, "30 fps", color="grey", fontsize=8)
    ax.set_xlabel("triangles in the mesh")
    ax.set_ylabel("frame time (ms)")
    ax.set_title("Teapot, 800x600, llvmpipe: frame time against triangle count")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    paths = [os.path.join(out_dir, "render_cost.png"), os.path.join(out_dir, "render_cost.md")]
    _atomic_figure(fig, paths[0])
    plt.close(fig)
    lines = ["# Render cost", "", "Teapot tessellations at 800x600 on this machine's llvmpipe, orbit camera "
             "turning 2 degrees a frame, median of 12 frames. The stand-in is used while interacting.", "",
             "| triangles | full frame (ms) | fps | stand-in triangles | stand-in frame (ms) | fps |",
             "| ---: | ---: | ---: | ---: | ---: | ---: |"]
    for r in cost:
        lines.append(f"| {r['triangles']} | {r['full_s'] * 1e3:.1f} | {1 / r['full_s']:.1f} | "
                     f"{r['lod_triangles']} | {r['lod_s'] * 1e3:.1f} | {1 / r['lod_s']:.1f} |")
    _atomic_text(paths[1], "\n".join(lines) + "\n")

    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2))
    md = ["# Tessellation error", "", "Interior pixels (silhouettes and occlusion contours masked by 2 px) "
          "against a much finer reference, 400x300, the lecture's default state. Bound: mean <= 1/255 "
          "and max <= 8/255.", ""]
    for name, choice in tess.items():
        lv = [r["level"] for r in choice.rows]
        axes[0].semilogy(lv, [max(r["mean"] * 255, 1e-3) for r in choice.rows], "o-", label=f"{name} mean")
        axes[0].semilogy(lv, [max(r["max"] * 255, 1e-3) for r in choice.rows], "s--", label=f"{name} max")
        axes[1].plot(lv, [r["seconds"] * 1e3 for r in choice.rows], "o-", label=name)
        chosen = next(r for r in choice.rows if r["level"] == choice.level)
        axes[0].plot([choice.level], [max(chosen["max"] * 255, 1e-3)], "k*", ms=14)
        axes[0].annotate(f"{name}: chosen {choice.level}", (choice.level, max(chosen["max"] * 255, 1e-3)),
                         textcoords="offset points", xytext=(6, 8), fontsize=8)
        md += [f"## {name} (reference level {choice.reference})", "", choice.reason + ".", "",
               "| level | triangles | mean error (/255) | max error (/255) | frame (ms) | meets bound |",
               "| ---: | ---: | ---: | ---: | ---: | :---: |"]
        for r in choice.rows:
            md.append(f"| {r['level']} | {r['faces']} | {r['mean'] * 255:.2f} | {r['max'] * 255:.1f} | "
                      f"{r['seconds'] * 1e3:.1f} | {'yes' if r['ok'] else 'no'} |")
        md.append("")
    axes[0].axhline(8, color="grey", lw=0.8, ls=":")
    axes[0].axhline(1, color="grey", lw=0.8, ls=":")
    axes[0].set_xscale("log")
    axes[0].set_xlabel("tessellation level (cells per patch side / samples around)")
    axes[0].set_ylabel("image error (/255)")
    axes[0].legend(fontsize=7)
    axes[0].grid(True, which="both", alpha=0.3)
    axes[1].set_xscale("log")
    axes[1].set_xlabel("tessellation level")
    axes[1].set_ylabel("first frame at that level (ms)")
    axes[1].legend(fontsize=8)
    axes[1].grid(True, which="both", alpha=0.3)
    fig.suptitle("Adaptive tessellation: error and cost against level (star: chosen)")
    fig.tight_layout()
    paths += [os.path.join(out_dir, "tessellation_error.png"), os.path.join(out_dir, "tessellation_error.md")]
    _atomic_figure(fig, paths[2])
    plt.close(fig)
    _atomic_text(paths[3], "\n".join(md))
    for p in paths:
        log(f"wrote {p}")
    return paths


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m benchmarks.charts_render", description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=RESULTS, help="folder for the charts and the tables (default %(default)s)")
    run(ap.parse_args(argv).out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
