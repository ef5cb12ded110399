"""Level of detail: a simplified stand-in for a mesh with more triangles than the window shows.

Owned here: the rule that decides when a mesh is large for the viewport (`lod_target`),
the simplification itself (`cluster`: vertex clustering on a uniform grid, NumPy only,
so it runs in a background thread while the GUI stays live) and `LodCache`, which computes
each stand-in once, off the caller's thread, and keeps it.  The scene draws the stand-in
only while the user interacts and the full mesh when still, so a still frame is the
full-mesh render itself.
"""
from __future__ import annotations

import threading
from concurrent.futures import Future, ThreadPoolExecutor

import numpy as np

__all__ = ["FACES_PER_PIXEL", "lod_target", "cluster", "LodCache"]

# Triangles worth drawing per window pixel while interacting.  At 800x600 this is
# 72k triangles at 800x600, well inside a 30 fps frame on software OpenGL.
FACES_PER_PIXEL = 0.15
# A mesh gets a stand-in only when it has this many times the target's triangles.
MIN_RATIO = 2.0


def lod_target(n_faces: int, viewport: tuple[int, int]) -> int | None:
    """Triangle budget for the stand-in, or None when the mesh is small enough to draw whole."""
    w, h = viewport
    target = max(2000, int(FACES_PER_PIXEL * max(w, 1) * max(h, 1)))
    return target if n_faces >= MIN_RATIO * target else None


def _cluster_once(points, faces, normals, cell):
    lo = points.min(axis=0)
    grid = np.floor((points - lo) / cell).astype(np.int64)
    dims = grid.max(axis=0) + 1
    key = (grid[:, 0] * dims[1] + grid[:, 1]) * dims[2] + grid[:, 2]
    _, inverse = np.unique(key, return_inverse=True)
    inverse = inverse.ravel()
    k = int(inverse.max()) + 1
    count = np.bincount(inverse, minlength=k).astype(np.float64)
    new_points = np.stack([np.bincount(inverse, points[:, a], k) for a in range(3)], axis=1)
    new_points /= count[:, None]
    new_normals = np.stack([np.bincount(inverse, normals[:, a], k) for a in range(3)], axis=1)
    length = np.linalg.norm(new_normals, axis=1)
    # clusters whose normals cancel (thin walls folded into one cell) keep a member's normal
    weak = length < 1e-6
    if weak.any():
        first = np.full(k, -1, dtype=np.int64)
        first[inverse[::-1]] = np.arange(len(inverse))[::-1]
        new_normals[weak] = normals[first[weak]]
        length[weak] = np.linalg.norm(new_normals[weak], axis=1)
    new_normals /= np.where(length > 0, length, 1.0)[:, None]
    f = inverse[faces]
    keep = (f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 0] != f[:, 2])
    f = f[keep]
    # the same triangle made by several original faces: keep it once
    _, first_rows = np.unique(np.sort(f, axis=1), axis=0, return_index=True)
    return new_points, f[np.sort(first_rows)], new_normals


def cluster(points, faces, normals, target_faces: int):
    """Simplify by vertex clustering to about `target_faces` triangles.

    Returns (points, faces, normals); normals are the normalised sums of the members'
    normals, so the stand-in shades like the surface it replaces.
    """
    points = np.asarray(points, dtype=np.float64)
    faces = np.asarray(faces, dtype=np.int64)
    normals = np.asarray(normals, dtype=np.float64)
    if len(faces) <= target_faces:
        return points, faces, normals
    e = np.cross(points[faces[:, 1]] - points[faces[:, 0]], points[faces[:, 2]] - points[faces[:, 0]])
    area = 0.5 * np.linalg.norm(e, axis=1).sum()
    # a cell of side h holds about h^2 of surface, i.e. about 2 triangles of the result
    cell = max(np.sqrt(2.0 * area / target_faces), 1e-12 * float(np.ptp(points, axis=0).max()))
    result = _cluster_once(points, faces, normals, cell)
    for _ in range(4):
        ratio = len(result[1]) / target_faces
        if 0.7 <= ratio <= 1.3:
            break
        cell *= np.sqrt(ratio)
        result = _cluster_once(points, faces, normals, cell)
    return result


class LodCache:
    """Stand-ins computed once per (geometry, budget) in a background thread and kept.

    `request(key, points, faces, normals, target, done)` returns the cached stand-in at
    once, or None after starting its computation; `done(key)` is called from the worker
    thread when it is ready (a GUI marshals that to its own thread).
    """

    def __init__(self, max_entries: int = 4):
        self._pool = ThreadPoolExecutor(max_workers=1, thread_name_prefix="lod")
        self._lock = threading.Lock()
        self._ready: dict = {}
        self._pending: dict[object, Future] = {}
        self._max = max_entries

    def get(self, key):
        with self._lock:
            return self._ready.get(key)

    def request(self, key, points, faces, normals, target, done=None):
        with self._lock:
            if key in self._ready:
                return self._ready[key]
            if key in self._pending:
                return None
            fut = self._pool.submit(cluster, points, faces, normals, target)
            self._pending[key] = fut

        def finish(f: Future):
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

    def wait(self, key, timeout=None):
        """Block until the stand-in for `key` is ready (tests, benchmarks); returns it."""
        with self._lock:
            fut = self._pending.get(key)
        if fut is not None:
            return fut.result(timeout)     # the done-callback may not have stored it yet
        return self.get(key)

    def close(self):
        self._pool.shutdown(wait=False, cancel_futures=True)
