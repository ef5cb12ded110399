"""Vertex-normal speed: Shading Lab against libigl, trimesh, Open3D and pymeshlab, on meshes of
several shapes and sizes, in every face order and vertex order.

Meshes: Newell's teapot (`--cells` cells per patch side), the teapot subdivided (midpoints, so
its faces come in the subdivision's order), a wavy grid and a torus.  Face orders: the file's,
by rows, by columns, by tiles of 16 x 16 cells, along a Hilbert curve, shuffled; vertex
orders: the file's, sorted by coordinate, a random permutation (faces keep their corners, only
their indices are remapped).  For each cell (mesh, face order, vertex order) and weighting,
the project's default path and every installed peer routine for that weighting are timed one
at a time, interleaved (one run of each in turn, so the machine's slow spells fall on all
alike), median of `--repeat` runs after a warm-up each, more for a small mesh: at least
`MIN_TIMED` triangles a contender a cell, since a run of a millisecond is at the mercy of one
interruption (the number of runs comes from the mesh's size, never from a clock).  Printed: Mtri/s, the ratio of the
fastest peer's time to the project's (>= 1: the project is at least as fast), the path the
project took (threads; renumbered, scattered (two passes) or neither: `_path.path_for`, which
decides by the data alone; asked again before every timed run, and checked to be the same),
and whether the normals are the same bits in every order once the permutations are undone.
Also measures, in fresh interpreters, the first call (import + cached kernels) and a first
call with an empty numba cache (the one-off compile).

    python -m benchmarks.bench_normals [--cells 80] [--repeat 3] [--quick] [--faces shuffled]
        [--weightings constant,area] [--md PATH]
"""
from __future__ import annotations

import argparse
import contextlib
import functools
import io
import os
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable

import numpy as np

from benchmarks import study_normals as study
from meshio_course import bezier
from meshio_course import normals as N
from meshio_course.normals import _path
from meshio_course.surfaces import BezierSurface

PEERS = ("libigl", "trimesh", "Open3D", "pymeshlab")
FACE_ORDERS = ("file", "rows", "columns", "tiles", "hilbert", "shuffled")
VERTEX_ORDERS = ("file", "sorted", "random")
TILE = 16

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

Mesh = tuple[np.ndarray, np.ndarray, np.ndarray]   # points, faces, cell (patch, row, column) per face


def first_call(cache_dir: str | None = None) -> float:
    env = dict(os.environ)
    if cache_dir:
        env["NUMBA_CACHE_DIR"] = cache_dir
    out = subprocess.run([sys.executable, "-c", FIRST_CALL], env=env, capture_output=True, text=True,
                         check=True)
    return float(out.stdout.strip().splitlines()[-1])


# --------------------------------------------------------------------------- meshes
def teapot(cells: int) -> Mesh:
    """The teapot at `cells` x `cells` cells per patch, without the faces that collapse to a
    line; faces patch by patch, rows of cells, two triangles a cell."""
    t = BezierSurface()
    p, f, _, _ = bezier.tessellate(t.control, t.patches, cells)
    cell = np.arange(f.shape[0]) // 2
    key = np.stack([cell // (cells * cells), (cell % (cells * cells)) // cells, cell % cells], 1)
    ok = (f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 0] != f[:, 2])
    return p, f[ok], key[ok]


def subdivided(mesh: Mesh, levels: int) -> Mesh:
    """Every triangle split into four at its edge midpoints, `levels` times; a face's four
    children follow each other, and each takes its parent's cell in a grid twice as fine."""
    p, f, key = mesh
    for _ in range(levels):
        e = np.sort(np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]]), axis=1)
        uniq, inv = np.unique(e, axis=0, return_inverse=True)
        inv = inv.ravel()
        m = f.shape[0]
        a, b, c = (inv[k * m:(k + 1) * m] + p.shape[0] for k in range(3))
        p = np.concatenate([p, (p[uniq[:, 0]] + p[uniq[:, 1]]) / 2])
        f = np.stack([np.stack([f[:, 0], a, c], 1), np.stack([f[:, 1], b, a], 1),
                      np.stack([f[:, 2], c, b], 1), np.stack([a, b, c], 1)], 1).reshape(-1, 3)
        key = np.repeat(key * [1, 2, 2], 4, axis=0) + np.tile([[0, 0, 0], [0, 0, 1], [0, 1, 0], [0, 1, 1]], (m, 1))
    return p, f, key


def grid(nu: int, nv: int, torus: bool = False) -> Mesh:
    """A wavy height field of nu x nv cells, or a torus (closed in both directions)."""
    if torus:
        u, v = np.meshgrid(np.linspace(0, 2 * np.pi, nu, endpoint=False),
                           np.linspace(0, 2 * np.pi, nv, endpoint=False))
        ring = 1.0 + 0.4 * np.cos(v)
        p = np.stack([ring * np.cos(u), ring * np.sin(u), 0.4 * np.sin(v)], -1).reshape(-1, 3)
        ids = np.arange(nu * nv).reshape(nv, nu)
        ids = np.concatenate([ids, ids[:, :1]], 1)
        ids = np.concatenate([ids, ids[:1]], 0)
    else:
        u, v = np.meshgrid(np.linspace(0, 1, nu + 1), np.linspace(0, nv / nu, nv + 1))
        p = np.stack([u, v, 0.05 * np.sin(7 * u) * np.cos(5 * v)], -1).reshape(-1, 3)
        ids = np.arange((nu + 1) * (nv + 1)).reshape(nv + 1, nu + 1)
    a, b, c, d = ids[:-1, :-1], ids[:-1, 1:], ids[1:, 1:], ids[1:, :-1]
    f = np.stack([np.stack([c, d, a], -1), np.stack([a, b, c], -1)], 2).reshape(-1, 3)
    cell = np.arange(f.shape[0]) // 2
    return p, f, np.stack([np.zeros_like(cell), cell // nu, cell % nu], 1)


def meshes(cells: int, quick: bool) -> dict[str, Mesh]:
    """The teapot at `cells`, the teapot at a quarter of it subdivided twice (as many faces), a
    grid and a torus of two shapes and sizes; all a quarter the size with `quick`."""
    c = cells // 2 if quick else cells
    g = 8 * c
    return {f"teapot {c}": teapot(c),
            f"teapot {c // 4}, subdivided twice": subdivided(teapot(c // 4), 2),
            f"grid {g}x{g // 2}": grid(g, g // 2),
            f"torus {g // 2}x{g // 4}": grid(g // 2, g // 4, torus=True)}


# --------------------------------------------------------------------------- orders
def hilbert(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The distance along a Hilbert curve of cells (a, b), vectorised."""
    order = max(1, int(np.ceil(np.log2(max(int(a.max()), int(b.max())) + 1))))
    x, y = a.astype(np.int64), b.astype(np.int64)
    d = np.zeros_like(x)
    s = 1 << (order - 1)
    while s > 0:
        rx = (x & s) > 0
        ry = (y & s) > 0
        d += s * s * ((3 * rx.astype(np.int64)) ^ ry.astype(np.int64))
        swap = ~ry & rx
        x = np.where(swap, s - 1 - x, x)
        y = np.where(swap, s - 1 - y, y)
        x, y = np.where(~ry, y, x), np.where(~ry, x, y)
        s >>= 1
    return d


def face_order(name: str, key: np.ndarray, seed: int = 2) -> np.ndarray:
    """The faces' permutation for order `name` (FACE_ORDERS), from each face's cell."""
    patch, a, b = key[:, 0], key[:, 1], key[:, 2]
    if name == "file":
        return np.arange(key.shape[0])
    if name == "rows":
        return np.lexsort((b, a, patch))
    if name == "columns":
        return np.lexsort((a, b, patch))
    if name == "tiles":
        return np.lexsort((b, a, b // TILE, a // TILE, patch))
    if name == "hilbert":
        return np.lexsort((hilbert(a, b), patch))
    return np.random.default_rng(seed).permutation(key.shape[0])


def vertex_order(name: str, p: np.ndarray, seed: int = 1) -> np.ndarray:
    """perm with vertex perm[i] numbered i: the file's, sorted (x, then y, then z), random."""
    if name == "file":
        return np.arange(p.shape[0])
    if name == "sorted":
        return np.lexsort((p[:, 2], p[:, 1], p[:, 0]))
    return np.random.default_rng(seed).permutation(p.shape[0])


def renumbered(p: np.ndarray, f: np.ndarray, perm: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    inv = np.empty_like(perm)
    inv[perm] = np.arange(perm.size)
    return np.ascontiguousarray(p[perm]), np.ascontiguousarray(inv[f])


# --------------------------------------------------------------------------- timing
MIN_TIMED = 2_000_000       # triangles timed, at least, of each contender in each cell
MAX_RUNS = 50


def runs_for(m: int, repeat: int) -> int:
    """Timed runs of each contender on a mesh of `m` faces: `repeat`, or enough to time
    MIN_TIMED triangles (at most MAX_RUNS)."""
    return max(repeat, min(MAX_RUNS, -(-MIN_TIMED // max(m, 1))))


def interleaved(fns: list[Callable[[], object]], repeat: int,
                before: Callable[[int], None] | None = None) -> list[float]:
    """Median seconds of each of `fns`, each run by itself, in turn, `repeat` times after one
    warm-up each; `before(i)` runs (untimed) before every run of fns[i]."""
    for i, fn in enumerate(fns):
        if before:
            before(i)
        fn()
    ts: list[list[float]] = [[] for _ in fns]
    for _ in range(repeat):
        for i, (fn, t) in enumerate(zip(fns, ts)):
            if before:
                before(i)
            t0 = time.perf_counter()
            fn()
            t.append(time.perf_counter() - t0)
    return [float(np.median(t)) for t in ts]


def path_text(path: _path.Path) -> str:
    return f"{path.threads}t" + (" renumbered" if path.renumbered else "") + (" scattered" if path.scattered else "")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    ap.add_argument("--cells", type=int, default=80, help="teapot cells per patch side (default 80)")
    ap.add_argument("--repeat", type=int, default=3,
                    help=f"timed runs a contender a cell, at least (more below {MIN_TIMED:,} triangles: "
                         "enough to time that many)")
    ap.add_argument("--quick", action="store_true", help="meshes a quarter the size")
    ap.add_argument("--faces", default=",".join(FACE_ORDERS), metavar="ORDERS",
                    help=f"face orders to time, comma-separated (default all: {','.join(FACE_ORDERS)})")
    ap.add_argument("--weightings", default=",".join(N.WEIGHTINGS), metavar="NAMES",
                    help="weightings to time, comma-separated (default all)")
    ap.add_argument("--md", metavar="PATH", help="also write the printed report to PATH as Markdown")
    args = ap.parse_args(argv)
    for opt, allowed in (("faces", FACE_ORDERS), ("weightings", N.WEIGHTINGS)):
        chosen = getattr(args, opt).split(",")
        if not chosen or set(chosen) - set(allowed):
            ap.error(f"--{opt}: expected some of {','.join(allowed)}")
        setattr(args, opt, [x for x in allowed if x in chosen])
    if not args.md:
        return _run(args)
    buf = io.StringIO()
    real = sys.stdout

    class Tee(io.TextIOBase):
        def write(self, s: str) -> int:
            real.write(s)
            buf.write(s)
            return len(s)
    with contextlib.redirect_stdout(Tee()):
        rc = _run(args)
    text = ("# Vertex-normal speed (`benchmarks/bench_normals.py`)\n\n"
            "Each contender timed by itself, interleaved, median after a warm-up; Mtri/s = million "
            "triangles per second; ratios are the fastest peer's time over the project's.\n\n```\n"
            + buf.getvalue() + "```\n")
    tmp = args.md + ".tmp"
    with open(tmp, "w", encoding="utf-8") as fh:
        fh.write(text)
    os.replace(tmp, args.md)
    return rc


def _run(args: argparse.Namespace) -> int:
    parallel = _path.THREADS >= _path.PARALLEL_MIN_CPUS
    print(f"CPUs: {os.cpu_count()}; threads: "
          + (f"{_path.THREADS} from {_path.PARALLEL_MIN_FACES} faces" if parallel else
             f"one (the parallel path needs {_path.PARALLEL_MIN_CPUS} CPUs)")
          + f"; renumbering considered from {_path.RENUMBER_MIN_FACES} faces")
    warm = first_call()
    with tempfile.TemporaryDirectory() as d:
        cold = first_call(d)
    print(f"first call in a fresh process (import + 4 weightings): {warm:.2f} s with the on-disk "
          f"cache, {cold:.2f} s with an empty cache (one-off compile)")
    N.warm_up()
    peers = [m for m in study.peer_methods(notice=lambda s: print("notice:", s)) if m.library in PEERS]
    rows, paths_seen, identity, below = [], {}, [], []
    for mname, (p0, f0, key) in meshes(args.cells, args.quick).items():
        m = f0.shape[0]
        print(f"\nmesh: {mname}: {p0.shape[0]} points, {m} triangles; "
              f"median of {runs_for(m, args.repeat)} runs a contender")
        print(f"{'faces':8s} {'vertices':8s} {'weighting':9s} {'path':14s} {'project':>8s} "
              f"{'fastest peer':24s} {'Mtri/s':>7s} {'ratio':>6s}")
        for fo in args.faces:
            fperm = face_order(fo, key)
            if fo == "rows" and np.array_equal(fperm, np.arange(m)):
                continue                       # the file's order already
            ff = f0[fperm]
            back: dict[str, dict[str, np.ndarray]] = {w: {} for w in args.weightings}
            for vo in VERTEX_ORDERS:
                vperm = vertex_order(vo, p0)
                p, f = renumbered(p0, ff, vperm)
                seen: set[_path.Path] = set()

                def ask(i: int, p: np.ndarray = p, f: np.ndarray = f, seen: set = seen) -> None:
                    if i == 0:
                        seen.add(_path.path_for(f, p.shape[0]))
                for w in args.weightings:
                    names = ["project"]
                    fns: list[Callable[[], object]] = [functools.partial(N.vertex_normals, p, f, w)]
                    for meth in (mt for mt in peers if mt.weighting == w):
                        try:
                            st = meth.prepare(p, f)
                        except Exception as exc:
                            print(f"notice: {meth.name} failed: {exc}")
                            continue
                        names.append(meth.name)
                        fns.append(functools.partial(meth.run, st))
                    times = interleaved(fns, runs_for(m, args.repeat), before=ask)
                    out = N.vertex_normals(p, f, w)
                    back[w][vo] = np.empty_like(out)
                    back[w][vo][vperm] = out
                    ours = times[0]
                    if len(times) > 1:
                        best_t, best = min(zip(times[1:], names[1:]))
                        ratio = best_t / ours
                        peer_text = f"{best:24s} {m / best_t / 1e6:7.1f} {ratio:6.2f}"
                        rows.append(ratio)
                        if ratio < 1:
                            below.append(f"{mname} / {fo} faces / {vo} vertices / {w}: {ratio:.2f}x "
                                         f"({best})")
                    else:
                        peer_text = f"{'(no peer)':24s}"
                    shown = ", ".join(sorted(path_text(s) for s in seen))
                    print(f"{fo:8s} {vo:8s} {w:9s} {shown:14s} {m / ours / 1e6:8.1f} {peer_text}",
                          flush=True)
                paths_seen[(mname, fo, vo)] = seen
            for w in args.weightings:
                same = all(np.array_equal(back[w][vo], back[w]["file"]) for vo in VERTEX_ORDERS)
                if not same:
                    identity.append(f"{mname} / {fo} faces / {w}: normals differ between vertex orders")
    print("\nMtri/s: million triangles per second, the project's default path; ratio: the fastest "
          "peer's time over the project's (>= 1: the project is at least as fast)")
    if not rows:
        print("no peer was measured: nothing to compare with (pip install 'shading-lab[bench]')")
        return 1
    print(f"ratios: {len(rows)} cells, min {min(rows):.2f}, median {float(np.median(rows)):.2f}, "
          f"max {max(rows):.2f}; {sum(r >= 1 for r in rows)} of {len(rows)} at or above the "
          f"fastest peer")
    print("cells below the fastest peer:" if below else "no cell below the fastest peer")
    print("\n".join(below))
    one = all(len(s) == 1 for s in paths_seen.values())
    print("path: " + ("one path per input on every call (asked before each of the project's runs)"
                      if one else "MORE THAN ONE PATH for some input"))
    print("normals: " + ("the same bits in every vertex order, once the permutation is undone"
                         if not identity else "\n".join(identity)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
