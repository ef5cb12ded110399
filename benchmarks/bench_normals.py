"""Vertex-normal speed: Shading Lab against libigl, VTK, trimesh, Open3D and pymeshlab.

Builds Newell's teapot at 160 x 160 cells per patch (about 1.6M triangles), then times,
in this one process, median of 5 after a warm-up, every weighting of
`meshio_course.normals.vertex_normals` (forced serial, forced parallel, and the default,
which picks whichever has measured faster in this process) and every installed peer routine for the
same weighting; prints Mtri/s and the ratio of the project's default path to the fastest
peer per weighting, and whether the target (ratio >= 1) is met.
Also measures, in fresh interpreters, the first call (import + cached kernels) and a
first call with an empty numba cache (the one-off compile).

    python -m benchmarks.bench_normals [--cells 160] [--repeat 5]
"""
from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

from benchmarks import study_normals as study
from meshio_course import normals as N
from meshio_course.normals import _kernels as K
from meshio_course.surfaces import BezierSurface

FIRST_CALL = r"""
import time
t0 = time.perf_counter()
import numpy as np
from meshio_course.normals import vertex_normals
p = np.array([[0., 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
f = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
for w in ("constant", "area", "angle", "max"):
    vertex_normals(p, f, w)
print(time.perf_counter() - t0)
"""


def first_call(cache_dir=None) -> float:
    env = dict(os.environ)
    if cache_dir:
        env["NUMBA_CACHE_DIR"] = cache_dir
    out = subprocess.run([sys.executable, "-c", FIRST_CALL], env=env, capture_output=True, text=True,
                         check=True)
    return float(out.stdout.strip().splitlines()[-1])


def median_time(fn, repeat):
    fn()
    ts = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t0)
    return float(np.median(ts))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cells", type=int, default=160, help="cells per patch side (default 160)")
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--md", metavar="PATH", help="also write the printed report to PATH as Markdown")
    args = ap.parse_args(argv)
    if args.md:
        import contextlib
        import io
        buf = io.StringIO()

        class Tee(io.TextIOBase):
            def write(self, s):
                sys.__stdout__.write(s)
                buf.write(s)
                return len(s)
        with contextlib.redirect_stdout(Tee()):
            rc = _run(args)
        text = ("# Vertex-normal speed (`benchmarks/bench_normals.py`)\n\n"
                "Same process, median of 5 after a warm-up; Mtri/s = million triangles per "
                "second.  Ratios are peer time over the project's default path.\n\n```\n"
                + buf.getvalue() + "```\n")
        tmp = args.md + ".tmp"
        with open(tmp, "w", encoding="utf-8") as fh:
            fh.write(text)
        os.replace(tmp, args.md)
        return rc
    return _run(args)


def _run(args) -> int:

    p, f, _ = BezierSurface().tessellate(args.cells, course=True)
    m = f.shape[0]
    print(f"mesh: teapot {args.cells}x{args.cells} per patch: {p.shape[0]} points, {m} triangles")
    print(f"CPUs: {os.cpu_count()}, threads used by the parallel path: {K.THREADS}")

    warm = first_call()
    with tempfile.TemporaryDirectory() as d:
        cold = first_call(d)
    print(f"first call in a fresh process (import + 4 weightings): {warm:.2f} s with the on-disk "
          f"cache, {cold:.2f} s with an empty cache (one-off compile)")

    rate = lambda sec: m / sec / 1e6
    results = {w: [] for w in N.WEIGHTINGS}
    for w in N.WEIGHTINGS:
        try:
            K.FORCE_THREADS = 1
            ts = median_time(lambda: N.vertex_normals(p, f, w), args.repeat)
            results[w].append(("project (serial)", ts, None))
            K.FORCE_THREADS = K.THREADS
            tp = median_time(lambda: N.vertex_normals(p, f, w), args.repeat)
            results[w].append((f"project ({K.THREADS} threads)", tp, None))
        finally:
            K.FORCE_THREADS = None
        td = median_time(lambda: N.vertex_normals(p, f, w), args.repeat)
        results[w].append(("project default (measured choice)", td, True))
    for meth in study.peer_methods(notice=lambda s: print("notice:", s)):
        try:
            st = meth.prepare(p, f)
            t = median_time(lambda: meth.run(st), args.repeat)
        except Exception as exc:
            print(f"notice: {meth.name} failed: {exc}")
            continue
        results[meth.weighting].append((meth.name, t, False))

    print()
    print(f"{'weighting':10s} {'method':36s} {'ms':>9s} {'Mtri/s':>8s}")
    summary = []
    for w in N.WEIGHTINGS:
        for name, t, _ in results[w]:
            print(f"{w:10s} {name:36s} {1e3 * t:9.1f} {rate(t):8.1f}")
        ours = min(t for _, t, mine in results[w] if mine)          # the default path
        peers = [(t, name) for name, t, mine in results[w] if mine is False]
        if peers:
            best_t, best = min(peers)
            ratio = best_t / ours
            summary.append(f"{w:10s} project {rate(ours):6.1f} Mtri/s vs fastest peer {best} "
                           f"{rate(best_t):6.1f} Mtri/s: ratio {ratio:.2f}x "
                           f"({'target met' if ratio >= 1 else 'target NOT met'})")
            for t, name in sorted(peers):
                summary.append(f"{'':10s}   vs {name:34s} {t / ours:6.2f}x")
        else:
            summary.append(f"{w:10s} project {rate(ours):6.1f} Mtri/s (no peer installed)")
        print()
    print("ratios (peer time / time of the project's default path; >= 1 means the project is at "
          "least as fast):")
    print("\n".join(summary))
    return 0


if __name__ == "__main__":
    sys.exit(main())
