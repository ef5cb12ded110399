"""Face and vertex normals, crease splitting and orientation.

Vertex normal of v: n(v) = sum_T a_T n(T) / |sum_T a_T n(T)| over the faces T
around v, with a_T = 1 (constant), area(T) (area), the corner angle (angle) or
sin(angle)/(|e1||e2|) (max, Max 1999; exact for points on a sphere).

Numerics (one rule each; nothing returned is ever NaN or Inf):
* Frame: coordinates are converted to float64 (float32 input too) and every
  triangle is computed from its edge vectors p1-p0, p2-p0, i.e. in a frame local
  to that triangle, then scaled by one exact power of two chosen from the bounding
  box of a sample of the points (taken in halves, so no box overflows).  A face
  whose scaled edges would under- or overflow on the way (one 1e-60 of the mesh's
  size, edges between coordinates near +-1.7e308, or a face the sample misjudged)
  is computed in a power-of-two frame of its own, in a second pass, and its
  weights corrected by the exact factor (area weights go as edge^2, max weights
  as edge^-2; clamped so no sum overflows).  Results therefore do not depend on an
  offset (1e6, 1e8) nor on the absolute size of the mesh, anywhere between the
  smallest subnormal and the largest finite double, beyond the input's own
  rounding; a NaN or infinite point is a ValueError.
* Reproducible: on several threads (`_path.path_for`), each block of vertices
  is owned by one thread, which adds, over all faces in face order, only to its
  own; one thread adds every face, in the same order, to all three corners.
  Every vertex sums the same terms in the same order, so the normals are the
  same bits for any number of threads and on every run.
* Vertex order: the normals do not depend on how the vertices are numbered (the
  same bits once the permutation is undone), since each vertex sums its faces in
  face order whatever its number.  A large mesh whose consecutive faces are
  neighbours but use vertices far apart in memory (points sorted by a coordinate,
  shuffled) is renumbered internally in the order the faces first use them, which
  keeps the sums in cache, and the results are written back to the caller's rows;
  faces are never reordered.  Which path a call takes is decided by the data
  alone (`_path.py`), the same on every call.
* Degenerate face (zero area, including a zero-length edge; the test is relative:
  |e1 x e2| <= 1e-13 (|e1|^2 + |e2|^2), e1, e2 the edges from the first corner)
  and repeated index (i == j etc.): the face is skipped for every weighting and
  counted (`degenerate_faces`, `repeated_index_faces`).  Angles come from
  atan2(|e1 x e2|, e1.e2), never acos, so slivers (aspect ratio 1e6) and short
  edges give finite weights.
* Isolated vertex (touched by no valid face): normal = unit vector from the
  bounding-box centre to the vertex, +z when it sits on the centre; flagged in
  `NormalsReport.isolated`.
* Cancelled normal (|sum a_T n(T)| <= 1e-6 * sum |a_T n(T)|, e.g. neighbouring
  faces wound oppositely): normal = unit normal of the incident face with the
  largest weight; flagged in `NormalsReport.cancelled`.  The report also counts
  `inconsistent_edges` (manifold edges whose two faces disagree); `orient()` is
  the remedy.
* Non-manifold edge (shared by more than two faces): normals still use every
  incident face (the formula is per vertex); counted in `nonmanifold_edges`.
* Stale normals: these functions are pure; `CourseMesh` drops its normals
  whenever `points` is assigned, so they are recomputed on the next read.

The compiled side is entered through `_kernels.py` (the weightings are in `_weights.py`; the
other modules are listed in docs/normals.md), compiled with numba.  numba is slow to load
(a large share of a start-up), so the kernels are imported on the first call: reading a
file that has good normals and shading it never loads numba.  Where numba cannot be
imported, or is older than 0.58 (Debian 12's, in ParaView's Python), `vertex_normals` runs
`_numpy.py` (the other functions need numba).
"""
from __future__ import annotations

import functools
import importlib.metadata
import importlib.util

import numpy as np
from numpy.typing import ArrayLike

from . import _numpy
from ._numpy import FACE_DEGENERATE, FACE_OK, FACE_REPEATED
from .reports import WEIGHTINGS, EdgeReport, NormalsReport, OrientReport, edge_census

__all__ = ["WEIGHTINGS", "face_normals", "vertex_normals", "vertex_normals_report",
           "NormalsReport", "split_creases", "orient", "OrientReport", "edge_report",
           "EdgeReport", "edge_census", "face_status", "FACE_OK", "FACE_DEGENERATE",
           "FACE_REPEATED", "warm_up"]


def _compiled():
    """The compiled kernels, imported on first use (numba is slow to load)."""
    from . import _kernels
    return _kernels


# the oldest numba the compiled normals are for (the project's own requirement): Debian 12's
# python3-numba 0.56, which ParaView's Python can have, takes minutes compiling them
_NORMALS_NUMBA = (0, 58)


def _numba_version() -> tuple[int, ...]:
    """numba's version from its metadata (without importing it: numba is slow to load)."""
    try:
        text = importlib.metadata.version("numba")
    except importlib.metadata.PackageNotFoundError:
        return _NORMALS_NUMBA
    return tuple(int(p) for p in text.split(".")[:2] if p.isdigit())


@functools.cache
def _vertex_kernels():
    """What computes vertex normals: the compiled kernels, or where numba cannot be imported
    or is older than the kernels are for (ParaView's own Python, with or without Debian's
    numba) their NumPy counterpart `_numpy`, under the same rules.  Decided once a process:
    looking numba up takes milliseconds, as long as the normals of a 100k-face mesh."""
    if importlib.util.find_spec("numba") is None or _numba_version() < _NORMALS_NUMBA:
        return _numpy
    return _compiled()


def face_normals(points: ArrayLike, faces: ArrayLike, *, fallback: ArrayLike | None = None) -> np.ndarray:
    """Unit face normals (m, 3) float64, right-hand rule on (i, j, k).

    A degenerate face (zero area or a repeated index) has no normal: its row is
    (0, 0, 0), the only non-unit rows this returns, or `fallback` (e.g. (0, 0, 1))
    where one is given.
    """
    out = _compiled().face_normals(points, faces)
    if fallback is not None:
        out[~np.any(out != 0, axis=1)] = np.asarray(fallback, dtype=np.float64)
    return out


def vertex_normals(points: ArrayLike, faces: ArrayLike, weighting: str = "angle") -> np.ndarray:
    """Unit vertex normals (n, 3) float64, always finite (see the module's rules).

    `weighting` is one of `constant`, `area`, `angle`, `max`.
    """
    return _vertex_kernels().vertex_normals(points, faces, weighting)


def vertex_normals_report(points: ArrayLike, faces: ArrayLike,
                          weighting: str = "angle") -> tuple[np.ndarray, NormalsReport]:
    """`(normals, NormalsReport)`: `vertex_normals` plus counts of every failure case."""
    return _compiled().vertex_normals_report(points, faces, weighting)


def face_status(points: ArrayLike, faces: ArrayLike) -> np.ndarray:
    """Per face (m,) uint8: FACE_REPEATED (a repeated index), FACE_DEGENERATE (zero area by the
    rule above) or FACE_OK: the faces `vertex_normals_report` counts as skipped.  NumPy alone
    (no compiled code is loaded), under the compiled kernels' rule."""
    return _numpy.face_status(points, faces)


def edge_report(points: ArrayLike, faces: ArrayLike) -> EdgeReport:
    """Count boundary, manifold, non-manifold and inconsistently wound edges.

    Faces with a repeated index are ignored.
    """
    return _compiled().edge_report(points, faces)


def orient(points: ArrayLike, faces: ArrayLike) -> tuple[np.ndarray, OrientReport]:
    """Make the winding consistent across manifold edges, outward on closed surfaces.

    Returns `(new_faces, OrientReport)`.  Per connected component (through
    manifold edges), faces are flipped to agree with the component's first face;
    a closed component (no boundary edges) with negative signed volume is then
    flipped as a whole.  Non-manifold edges do not connect faces; faces with a
    repeated index are left as they are.
    """
    return _compiled().orient(points, faces)


def split_creases(points: ArrayLike, faces: ArrayLike,
                  feature_angle: float = 30.0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Duplicate vertices along edges sharper than `feature_angle` (degrees).

    An edge is sharp when the angle between its two faces' normals exceeds
    `feature_angle`; boundary and non-manifold edges also separate.  Edges of a
    degenerate face count as smooth (it has no normal).  Returns
    `(new_points, new_faces, mapping)` where `mapping[i]` is the input vertex that
    new vertex i copies; vertices used by no face are kept once.
    """
    return _compiled().split_creases(points, faces, feature_angle)


def warm_up() -> None:
    """Compile (or load from the on-disk cache) every kernel on a tiny mesh."""
    _compiled().warm_up()
