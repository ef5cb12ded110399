"""The compiled side of `meshio_course.normals`: what the package's public functions call in
(face and vertex normals, their reports, orientation, crease splitting, warm-up).

The package loads this module on the first call (numba is slow to load).  The work is done in
modules of their own, all numba-compiled once and cached on disk (`cache=True`): the input and
the frame (`_frame`), one face's shape (`_geometry`), the weightings (`_weights`), the sums
(`_accumulate`), the renumbering for locality (`_renumber`), the two-pass sums of faces in no
useful order (`_scatter`), the choice of path (`_path`) and
the topology (`_topology`).
"""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ._accumulate import _fix_cancelled, _vertex_normals_par, _vertex_normals_serial
from ._frame import (
    VERT_CANCELLED,
    VERT_ISOLATED,
    _exponent,
    _fix_isolated,
    _frame,
    _prepare,
    _raise_range,
    _scale,
)
from ._geometry import _face_status, face_normals
from ._numpy import FACE_DEGENERATE, FACE_OK, FACE_REPEATED
from ._path import path_for
from ._renumber import _vertex_normals_renumbered
from ._scatter import _vertex_normals_scattered
from ._topology import orient, split_creases
from ._weights import _MODE
from .reports import WEIGHTINGS, EdgeReport, NormalsReport, edge_census


def _compute(points, faces, weighting, want_status=False):
    if weighting not in _MODE:
        raise ValueError(f"unknown weighting {weighting!r}: expected one of {', '.join(WEIGHTINGS)}")
    p, f = _prepare(points, faces, check_faces=False)    # the kernels check the indices
    s = _scale(p)
    es = _exponent(s)
    mode = _MODE[weighting]
    path = path_for(f, p.shape[0])
    if path.renumbered:
        out, vstatus, bad, flagged = _vertex_normals_renumbered(p, f, s, es, mode, path.threads)
    elif path.scattered:
        out, vstatus, bad, flagged = _vertex_normals_scattered(p, f, s, es, mode, path.threads)
    elif path.threads > 1:
        out, vstatus, bad, flagged = _vertex_normals_par(p, f, s, es, mode, path.threads)
    else:
        out, vstatus, bad, flagged = _vertex_normals_serial(p, f, s, es, mode)
    if bad < 0:
        _raise_range(f, p.shape[0], -1 - bad)
    if bad or flagged:
        _frame(p)                # a non-finite point leaves a face out or a vertex alone: raises
    if flagged:
        _fix_isolated(p, out, vstatus)
    if flagged and (vstatus == VERT_CANCELLED).any():
        _fix_cancelled(p, f, s, es, mode, vstatus, out)
    status = _face_status(p, f, s, es) if want_status else None
    return p, f, out, status, vstatus


def vertex_normals(points: ArrayLike, faces: ArrayLike, weighting: str) -> np.ndarray:
    return _compute(points, faces, weighting)[2]


def edge_report(points: ArrayLike, faces: ArrayLike) -> EdgeReport:
    p, f = _prepare(points, faces)
    return edge_census(f, p.shape[0])


def vertex_normals_report(points: ArrayLike, faces: ArrayLike,
                          weighting: str) -> tuple[np.ndarray, NormalsReport]:
    p, f, out, status, vstatus = _compute(points, faces, weighting, want_status=True)
    e = edge_census(f, p.shape[0])
    rep = NormalsReport(weighting=weighting, n_points=p.shape[0], n_faces=f.shape[0],
                        degenerate_faces=int((status == FACE_DEGENERATE).sum()),
                        repeated_index_faces=int((status == FACE_REPEATED).sum()),
                        skipped=np.flatnonzero(status != FACE_OK),
                        isolated=np.flatnonzero(vstatus == VERT_ISOLATED),
                        cancelled=np.flatnonzero(vstatus == VERT_CANCELLED),
                        boundary_edges=e.boundary_edges, nonmanifold_edges=e.nonmanifold_edges,
                        inconsistent_edges=e.inconsistent_edges)
    return out, rep


def warm_up() -> None:
    p = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]])
    t = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    s = _scale(p)
    for w in WEIGHTINGS:
        vertex_normals(p, t, w)
        _vertex_normals_renumbered(p, t, s, _exponent(s), _MODE[w], 1)
        _vertex_normals_renumbered(p, t, s, _exponent(s), _MODE[w], 2)
        _vertex_normals_scattered(p, t, s, _exponent(s), _MODE[w], 1)
        _vertex_normals_scattered(p, t, s, _exponent(s), _MODE[w], 2)
    face_normals(p, t)
    orient(p, t)
    split_creases(p, t, 30.0)
