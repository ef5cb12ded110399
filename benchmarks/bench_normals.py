"""Vertex-normal speed: Shading Lab against libigl, VTK, trimesh, Open3D and pymeshlab.

Builds Newell's teapot at 160 x 160 cells per patch (about 1.6M triangles) in three vertex
orders (the file's, sorted by coordinate, a random permutation; faces keep their order),
then times, in this one process, every weighting of `meshio_course.normals.vertex_normals`
(the default, which picks whichever of serial and parallel has measured faster in this
process, forced serial, forced parallel) and every installed peer routine for the same
weighting, interleaved (one run of each in turn), median of 5 after a warm-up; prints Mtri/s,
the ratio of the project's default path to the fastest peer per weighting and order, whether
the target (ratio >= 1) is met, and whether the normals are the same bits in every order
once the permutation is undone.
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


def interleaved(fns, repeat):
    """Median seconds of each of `fns`, run in turn `repeat` times after one warm-up each, so
    that the machine's slow spells fall on all of them alike."""
    for fn in fns:
        fn()
    ts = [[] for _ in fns]
    for _ in range(repeat):
        for fn, t in zip(fns, ts):
            t0 = time.perf_counter()
            fn()
            t.append(time.perf_counter() - t0)
    return [float(np.median(t)) for t in ts]


def orders(p, f, seed=1):
    """The mesh in three vertex orders, (name, points, faces, perm) with vertex perm[i] numbered
    i: the file's, sorted by coordinate (x, then y, then z) and a random permutation.  Faces
    keep their order and corners; only their indices are remapped."""
    out = []
    for name, perm in (("file", np.arange(p.shape[0])),
                       ("sorted", np.lexsort((p[:, 2], p[:, 1], p[:, 0]))),
                       ("random", np.random.default_rng(seed).permutation(p.shape[0]))):
        inv = np.empty_like(perm)
        inv[perm] = np.arange(perm.size)
        out.append((name, np.ascontiguousarray(p[perm]), np.ascontiguousarray(inv[f]), perm))
    return out


def forced(threads, w):
    def run(p, f):
        K.FORCE_THREADS = threads
        try:
            return N.vertex_normals(p, f, w)
        finally:
            K.FORCE_THREADS = None
    return run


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
                "Same process, three vertex orders, runs interleaved, median of 5 after a warm-up; "
                "Mtri/s = million triangles per "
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

    def rate(sec):
        return m / sec / 1e6
    peers = study.peer_methods(notice=lambda s: print("notice:", s))
    summary, identity = [], []
    print(f"\n{'order':7s} {'weighting':10s} {'method':36s} {'ms':>9s} {'Mtri/s':>8s}")
    meshes = orders(p, f)
    for w in N.WEIGHTINGS:
        back = {}
        for oname, po, fo, perm in meshes:
            names = ["project default (measured choice)", "project (serial)",
                     f"project ({K.THREADS} threads)"]
            fns = [lambda po=po, fo=fo, w=w: N.vertex_normals(po, fo, w),
                   lambda po=po, fo=fo, w=w: forced(1, w)(po, fo),
                   lambda po=po, fo=fo, w=w: forced(K.THREADS, w)(po, fo)]
            for meth in (mt for mt in peers if mt.weighting == w):
                try:
                    st = meth.prepare(po, fo)
                    meth.run(st)
                except Exception as exc:
                    print(f"notice: {meth.name} failed: {exc}")
                    continue
                names.append(meth.name)
                fns.append(lambda meth=meth, st=st: meth.run(st))
            times = interleaved(fns, args.repeat)
            for name, t in zip(names, times):
                print(f"{oname:7s} {w:10s} {name:36s} {1e3 * t:9.1f} {rate(t):8.1f}")
            out = N.vertex_normals(po, fo, w)
            back[oname] = np.empty_like(out)
            back[oname][perm] = out
            ours = times[0]
            if len(times) > 3:
                best_t, best = min(zip(times[3:], names[3:]))
                ratio = best_t / ours
                summary.append(f"{oname:7s} {w:10s} project {rate(ours):6.1f} Mtri/s vs fastest "
                               f"peer {best:30s} {rate(best_t):6.1f} Mtri/s: ratio {ratio:.2f}x "
                               f"({'target met' if ratio >= 1 else 'target NOT met'})")
            else:
                summary.append(f"{oname:7s} {w:10s} project {rate(ours):6.1f} Mtri/s (no peer)")
        for oname in ("sorted", "random"):
            diff = float(np.max(np.abs(back[oname] - back["file"])))
            same = np.array_equal(back[oname], back["file"])
            identity.append(f"{w:10s} {oname} vs file: "
                            + ("identical (every bit)" if same else f"differs, max {diff:.3g}"))
        print()
    print("ratios (fastest peer's time / the project's default path; >= 1: the project is at "
          "least as fast):")
    print("\n".join(summary))
    print("\nnormals after undoing the permutation:")
    print("\n".join(identity))
    return 0


if __name__ == "__main__":
    sys.exit(main())
