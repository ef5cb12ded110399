"""Which path a mesh's vertex normals take, decided by the data alone: how many threads (from the
number of faces and the CPUs the process may use), and from the measured locality of the faces
(`locality`) whether the vertices are renumbered first or the sums taken in two passes.  The
same input takes the same path on every call (`path_for`); nothing here reads a clock.

The normals are the same bits on every path (each vertex sums its faces in face order whatever
the threads and the numbering), so the path changes the speed only.  The rule: docs/normals.md,
"Which path a mesh takes"; the measurements behind it: benchmarks/results/normals_path.md.
"""
from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np

from ..jit import njit

__all__ = ["Path", "Locality", "path_for", "locality", "PARALLEL_MIN_FACES", "RENUMBER_MIN_FACES",
           "PARALLEL_MIN_CPUS", "THREADS", "FORCE_THREADS", "FORCE_RENUMBER"]

# Meshes with fewer faces run the serial kernel (a thread launch costs more than it saves
# there); set to a huge number to force serial everywhere.
PARALLEL_MIN_FACES = 200_000
# Fewer CPUs run the serial kernel at any size: with two, the threads' extra reading (each block
# of vertices passes over every face) leaves little to gain, and the other CPU is often busy.
PARALLEL_MIN_CPUS = 3
# Below this the points and the sums fit in cache and the numbering does not matter; set to a
# huge number to never renumber.
RENUMBER_MIN_FACES = 65536
THREADS = max(1, min(8, len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity")
                     else (os.cpu_count() or 1)))

FORCE_THREADS: int | None = None      # an int overrides the threads (tests, benchmarks)
FORCE_RENUMBER: bool | None = None    # a bool overrides the renumbering (tests, benchmarks)

_WINDOWS, _WINDOW = 16, 512           # the sample `locality` measures
_RUN = 4                              # vertices per run: log2 of 16 consecutive numbers


@dataclass(frozen=True)
class Locality:
    """What `locality` measured over its windows of consecutive faces, summed: faces, the faces
    that share a vertex with an earlier face of their window (`linked`), distinct vertices
    touched, and the runs of 16 consecutive vertex numbers they fall in."""
    faces: int
    linked: int
    touched: int
    runs: int

    @property
    def coherent(self) -> bool:
        """Consecutive faces are neighbours on the surface (rows, columns, tiles, a Hilbert
        curve, strips: each face meets one just before it), so a numbering in the order the
        faces first use the vertices makes them local.  Shuffled faces meet almost none."""
        return 4 * self.linked >= 3 * self.faces

    @property
    def scattered(self) -> bool:
        """The vertices a window touches lie far apart in memory (more than one run of 16 numbers
        for every two vertices), where a mesh in a good numbering packs them into a few runs."""
        return 2 * self.runs > self.touched


@dataclass(frozen=True)
class Path:
    """The path of one call: threads, whether the vertices are renumbered first, and whether
    the faces' terms are computed in one pass and added at the corners in another
    (`scattered`: faces in no useful order, `_scatter.py`)."""
    threads: int
    renumbered: bool
    scattered: bool = False


def locality(faces: np.ndarray, n: int) -> Locality:
    """`Locality` of `faces` (m, 3) int64 over `n` vertices, measured on 16 windows of 512
    consecutive faces spread evenly over the mesh (the whole mesh when it is smaller)."""
    m = faces.shape[0]
    size = min(_WINDOW, m)
    if size == 0 or n < 1:
        return Locality(0, 0, 0, 0)
    linked, touched, runs = _windows(faces, n, size)
    return Locality(_WINDOWS * size, int(linked), int(touched), int(runs))


@njit(cache=True, nogil=True)
def _windows(faces, n, size):
    """(linked faces, touched vertices, runs) summed over `_WINDOWS` windows of `size`
    consecutive faces, the first at the start, the last at the end, the others evenly between;
    vertices and runs are told apart by marks, window by window (indices out of range are
    passed over: the kernels report them).  Compiled whole: NumPy's calls to place the windows
    cost more than the windows."""
    seen = np.zeros(n, np.uint8)
    seen_run = np.zeros((n >> _RUN) + 1, np.uint8)
    linked = 0
    touched = 0
    runs = 0
    last = faces.shape[0] - size
    for q in range(_WINDOWS):
        mark = q % 255 + 1
        start = (q * last) // (_WINDOWS - 1)
        for f in range(start, start + size):
            link = False
            for k in range(3):
                v = faces[f, k]
                if not 0 <= v < n:
                    continue
                if seen[v] == mark:
                    link = True
                    continue
                seen[v] = mark
                touched += 1
                if seen_run[v >> _RUN] != mark:
                    seen_run[v >> _RUN] = mark
                    runs += 1
            # a corner repeated within the face is no link to an earlier face
            if link and not (faces[f, 0] == faces[f, 1] or faces[f, 1] == faces[f, 2]
                             or faces[f, 0] == faces[f, 2]):
                linked += 1
    return linked, touched, runs


def path_for(faces: np.ndarray, n: int) -> Path:
    """The path `vertex_normals` takes for `faces` (m, 3) int64 over `n` vertices: `THREADS`
    threads from `PARALLEL_MIN_FACES` faces on where `PARALLEL_MIN_CPUS` CPUs or more are there
    (on the scattered path, at any size and number of CPUs), else one; from `RENUMBER_MIN_FACES`
    faces on, where the vertices a window of faces touches are scattered (`Locality`),
    renumbered when the faces are coherent, else scattered (no numbering makes incoherent faces
    local; two short loops wait less on their loads)."""
    m = faces.shape[0]
    threads = THREADS if m >= PARALLEL_MIN_FACES and THREADS >= PARALLEL_MIN_CPUS else 1
    if FORCE_THREADS:
        threads = int(FORCE_THREADS)
    if FORCE_RENUMBER is not None:
        return Path(threads, bool(FORCE_RENUMBER))
    if m < RENUMBER_MIN_FACES or n < 2:
        return Path(threads, False)
    loc = locality(faces, n)
    if not loc.scattered:
        return Path(threads, False)
    if loc.coherent:
        return Path(threads, True)
    # the scattered path's threads split the faces and read no more than one thread does: they
    # need no third CPU, and pay from RENUMBER_MIN_FACES on
    return Path(threads if FORCE_THREADS else THREADS, False, True)
