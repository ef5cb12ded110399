"""Level of detail: a stand-in for a mesh that this machine cannot draw at an interactive rate.

Owned here: `FrameBudget`, which learns from the frames the window draws how long a frame
of n triangles takes on the running machine and so how large a stand-in may be; the
simplification itself (`cluster`: vertex clustering on a uniform grid, NumPy only, so it
runs in a background thread while the GUI stays live); and `LodCache`, which computes each
stand-in once, off the caller's thread, and keeps it.  A mesh whose frames would miss
INTERACTIVE_FRAME is drawn by its stand-in while the user interacts; one whose still frames
would miss STILL_FRAME is drawn by its stand-in on screen always, its still frames coming
from a thread of their own (`still_renderer.py`).  Either way a still frame is the full mesh exactly.
`concurrent.futures` (and the `logging` it imports) loads when the first LodCache is made:
a headless render never makes one.
"""
from __future__ import annotations

import threading
from collections import deque
from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from meshio_course.mesh import CourseMesh, unit_rows

from ..core.geometry import shading_geometry
from ..core.state import ShadingState
from .threads import lower_this_thread

if TYPE_CHECKING:
    from concurrent.futures import Future

__all__ = ["FrameBudget", "INTERACTIVE_FRAME", "STILL_FRAME", "cluster", "stand_in", "LodCache", "Stopped"]

INTERACTIVE_FRAME = 1.0 / 30.0   # seconds: what a frame may take while the user turns or drags,
                                 # and what a heavy mesh's stand-in may (it is drawn on every change)
STILL_FRAME = 0.1                # seconds the window may spend on one frame without a stand-in
MIN_STAND_IN = 2000              # triangles: the coarsest stand-in
FIT_TRIANGLES = 50_000           # frames of fewer triangles say too little about the rate


class FrameBudget:
    """Frame time against triangle count, learnt on the running machine: t = a + b n.

    `record(triangles, seconds, pixels)` after every frame; the fit uses the last `window`
    frames at about this many pixels (a resize by more than a quarter starts the samples
    afresh, the line fitted so far their prior), a robust line through the lower quartile of
    each size's frames: a frame slowed by the rest of the machine says little about the
    renderer, and the luckiest one promises what a drag will not see.
    Until frames of two clearly different sizes were seen, one of them FIT_TRIANGLES or more
    (smaller frames are mostly overhead, their differences noise), `default_rate` (seconds
    per triangle) stands in for b and a is fitted to the largest frames measured, from the
    first frame on: the window may have drawn only one before a large file is opened.
    """

    def __init__(self, default_overhead: float = 0.004, default_rate: float = 4e-7, window: int = 64):
        self._samples: deque = deque(maxlen=window)
        self._a, self._b = default_overhead, default_rate
        self._pixels: int | None = None
        self.learning = True

    def assume(self, overhead: float, rate: float) -> None:
        """Take t = overhead + rate n as given and stop learning (tests, benchmarks that
        must decide the same way on any machine)."""
        self._a, self._b = float(overhead), float(rate)
        self.learning = False

    def record(self, triangles: int, seconds: float, pixels: int | None = None) -> None:
        if not self.learning or triangles <= 0 or not seconds > 0:
            return
        if pixels:
            if self._pixels is not None and not 0.75 <= pixels / self._pixels <= 1.25:
                self._samples.clear()
            self._pixels = pixels
        self._samples.append((int(triangles), float(seconds)))
        pools: dict[int, list] = {}         # sizes within 20% of each other pool
        counts: dict[int, list] = {}
        for n, s in self._samples:
            key = int(np.log2(n) * 4)
            pools.setdefault(key, []).append(s)
            counts.setdefault(key, []).append(n)
        # each size's lower quartile (its cheapest of up to three frames): a frame slowed by the
        # rest of the machine says little, but the very cheapest is luck the drag will not see
        best = {key: sorted(v)[len(v) // 4] for key, v in pools.items()}
        sizes = sorted(best)
        small, large = sizes[0], sizes[-1]
        n_small, n_large = min(counts[small]), max(counts[large])
        if len(best) >= 2 and n_large > 4 * n_small and n_large >= FIT_TRIANGLES:
            b = (best[large] - best[small]) / (n_large - n_small)
            if b > 0:
                self._b = b
                self._a = max(best[small] - b * n_small, 0.0)
                return
        # no line to fit yet: keep the rate, fit the overhead to the largest frames measured
        self._a = max(best[large] - self._b * n_large, 0.0)

    @property
    def rate(self) -> float:
        """Seconds per triangle."""
        return self._b

    def seconds_for(self, triangles: int) -> float:
        return self._a + self._b * triangles

    def triangles_for(self, seconds: float) -> int:
        """The most triangles a frame of `seconds` may hold (at least MIN_STAND_IN)."""
        return max(MIN_STAND_IN, int((0.8 * seconds - self._a) / self._b))

    def stand_in_size(self, n_faces: int) -> int | None:
        """Triangles for the interaction stand-in of a mesh of `n_faces`, or None when the
        mesh itself keeps INTERACTIVE_FRAME (with the margin of `triangles_for`; a stand-in of
        more than four fifths of the mesh is not worth making)."""
        target = self.triangles_for(INTERACTIVE_FRAME)
        return target if n_faces > 1.25 * target else None

    def heavy(self, n_faces: int) -> bool:
        """True when even still frames of `n_faces` triangles would miss STILL_FRAME."""
        return self.seconds_for(n_faces) > STILL_FRAME


class Stopped(Exception):
    """`cluster` was asked to stop (its `stop()` returned True)."""


def _check(stop) -> None:
    if stop is not None and stop():
        raise Stopped


def _cell_keys(points, lo, cell):
    """Each point's grid cell as one int64 (cells counted along x, y, z from `lo`)."""
    grid = np.floor((points - lo) * (1.0 / cell)).astype(np.int64)
    dims = grid.max(axis=0) + 1
    return (grid[:, 0] * dims[1] + grid[:, 1]) * dims[2] + grid[:, 2], int(np.prod(dims))


def _compact(key, n_cells):
    """(inverse, k): each key's rank among the distinct keys, and how many there are.  A dense
    table when the grid is small enough (linear time), else a sort."""
    if n_cells <= max(4 * len(key), 1 << 20):
        used = np.zeros(n_cells, dtype=bool)
        used[key] = True
        rank = np.cumsum(used, dtype=np.int64) - 1
        return rank[key], int(rank[-1]) + 1
    _, inverse = np.unique(key, return_inverse=True)
    inverse = inverse.ravel()
    return inverse, int(inverse.max()) + 1


def _cluster_once(points, faces, normals, lo, cell, stop=None):
    key, n_cells = _cell_keys(points, lo, cell)
    _check(stop)
    inverse, k = _compact(key, n_cells)
    _check(stop)
    count = np.bincount(inverse, minlength=k).astype(np.float64)
    new_points = np.stack([np.bincount(inverse, points[:, a], k) for a in range(3)], axis=1)
    new_points /= count[:, None]
    _check(stop)
    new_normals = np.stack([np.bincount(inverse, normals[:, a], k) for a in range(3)], axis=1)
    _check(stop)
    # clusters whose normals cancel (thin walls folded into one cell) keep a member's normal
    weak = np.linalg.norm(new_normals, axis=1) < 1e-6
    if weak.any():
        first = np.full(k, -1, dtype=np.int64)
        first[inverse[::-1]] = np.arange(len(inverse))[::-1]
        new_normals[weak] = normals[first[weak]]
    new_normals = unit_rows(new_normals, fallback=(0.0, 0.0, 1.0))
    _check(stop)
    f = inverse[faces]
    keep = (f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 0] != f[:, 2])
    f = f[keep]
    # the same triangle made by several original faces: keep it once
    _, first_rows = np.unique(np.sort(f, axis=1), axis=0, return_index=True)
    return new_points, f[np.sort(first_rows)], new_normals


SAMPLE = 200_000    # faces and points that size the grid (the sums use every one)


def cluster(points: ArrayLike, faces: ArrayLike, normals: ArrayLike, target_faces: int,
            stop: Callable[[], bool] | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Simplify by vertex clustering to about `target_faces` triangles.

    `stop` (a callable, optional) is asked between the steps; when it returns True the work
    ends with `Stopped` (a cancelled load leaves at once).
    Returns (points, faces, normals); normals are the normalised sums of the members'
    normals, so the stand-in shades like the surface it replaces.  The grid's cell is sized
    on samples (the surface area from SAMPLE faces; the occupied cells, about half the
    result's triangles, from SAMPLE points) and the mesh is clustered once.
    """
    points = np.asarray(points, dtype=np.float64)
    faces = np.asarray(faces, dtype=np.int64)
    normals = np.asarray(normals, dtype=np.float64)
    if len(faces) <= target_faces:
        return points, faces, normals
    lo, hi = points.min(axis=0), points.max(axis=0)
    step = max(1, len(faces) // SAMPLE)
    some = faces[::step]
    e = np.cross(points[some[:, 1]] - points[some[:, 0]], points[some[:, 2]] - points[some[:, 0]])
    area = 0.5 * np.linalg.norm(e, axis=1).sum() * (len(faces) / len(some))
    # a cell of side h holds about h^2 of surface, i.e. about 2 triangles of the result
    cell = max(np.sqrt(2.0 * area / target_faces), 1e-12 * float((hi - lo).max()))
    pstep = max(1, len(points) // SAMPLE)
    sample = points[::pstep]
    if len(sample) >= 8 * target_faces:     # enough points per cell for the sample to see them all
        for _ in range(6):
            cells = _compact(*_cell_keys(sample, lo, cell))[1]
            ratio = 2.0 * cells / target_faces
            if 0.8 <= ratio <= 1.25:
                break
            cell *= np.sqrt(ratio)
    result = _cluster_once(points, faces, normals, lo, cell, stop)
    for _ in range(3):
        ratio = len(result[1]) / target_faces
        if 0.7 <= ratio <= 1.3:
            break
        cell *= np.sqrt(ratio)
        result = _cluster_once(points, faces, normals, lo, cell, stop)
    return result


def stand_in(mesh: CourseMesh, state: ShadingState, target_faces: int,
             stop: Callable[[], bool] | None = None) -> CourseMesh:
    """The stand-in of `mesh` as the state shades it (normals source, creases): about
    `target_faces` triangles, its normals the clustered shading normals.  `stop`: as for
    `cluster`."""
    points, faces, normals = shading_geometry(mesh, state)
    _check(stop)
    p, f, n = cluster(points, faces, normals, target_faces, stop)
    return CourseMesh(p, f, n)


class LodCache:
    """Stand-ins computed once per (geometry, budget) in a background thread and kept.

    `request(key, points, faces, normals, target, done)` returns the cached stand-in at
    once, or None after starting its computation; `done(key)` is called from the worker
    thread when it is ready (a GUI marshals that to its own thread).
    """

    def __init__(self, max_entries: int = 4):
        from concurrent.futures import ThreadPoolExecutor  # on first use: see the docstring
        self._pool = ThreadPoolExecutor(max_workers=1, thread_name_prefix="lod",
                                        initializer=lower_this_thread)
        self._lock = threading.Lock()
        self._ready: dict = {}
        self._pending: dict[object, Future] = {}
        self._max = max_entries

    def get(self, key: object) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
        with self._lock:
            return self._ready.get(key)

    def request(self, key: object, points: np.ndarray, faces: np.ndarray, normals: np.ndarray, target: int,
                done: Callable[[object], None] | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
        with self._lock:
            if key in self._ready:
                return self._ready[key]
            if key in self._pending:
                return None
            fut = self._pool.submit(cluster, points, faces, normals, target)
            self._pending[key] = fut

        def finish(f: Future) -> None:
            with self._lock:
                self._pending.pop(key, None)
                if f.cancelled() or f.exception() is not None:
                    return
                self._ready[key] = f.result()
                while len(self._ready) > self._max:
                    self._ready.pop(next(iter(self._ready)))
            if done is not None:
                done(key)
        fut.add_done_callback(finish)
        return None

    def wait(self, key: object, timeout: float | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
        """Block until the stand-in for `key` is ready (tests, benchmarks); returns it."""
        with self._lock:
            fut = self._pending.get(key)
        if fut is not None:
            return fut.result(timeout)     # the done-callback may not have stored it yet
        return self.get(key)

    def close(self) -> None:
        self._pool.shutdown(wait=False, cancel_futures=True)
