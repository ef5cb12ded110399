"""The mesh container (`CourseMesh`), its bounding box, the HW#21 fit matrix, and welding.

`CourseMesh` holds `points` (n, 3) float64, `normals` (n, 3) float64 and `faces`
(m, 3) int64, 0-based.  Its arrays are read-only: change geometry by assigning
a new `points` array, which marks the normals stale so that they are recomputed
(with `weighting`) the next time they are read.  Normals are therefore never
returned stale after the points change.
"""
from __future__ import annotations

import os
from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike

from .normals import vertex_normals

__all__ = ["CourseMesh", "bounding_box", "fit_matrix", "weld", "settle_given", "DEFAULT_MARGIN",
           "UNIT_TOLERANCE", "normal_lengths", "unit_rows", "repeated_faces", "given_faults",
           "normalise_given", "given_warnings"]

DEFAULT_MARGIN = 0.05
# normals whose length differs from 1 by more than this are normalised (the course format
# carries about 6 significant digits, so smaller deviations are rounding, not data)
UNIT_TOLERANCE = 1e-5


def _frozen(a: ArrayLike, dtype: type, name: str, cols: int = 3) -> np.ndarray:
    arr: np.ndarray = np.ascontiguousarray(a, dtype=dtype)
    if arr.ndim != 2 or arr.shape[1] != cols:
        raise ValueError(f"{name} must have shape (k, {cols}), got {arr.shape}")
    arr = arr.view()
    arr.flags.writeable = False
    return arr


class CourseMesh:
    """A triangle mesh with per-vertex normals, as the course format stores it.

    Attributes besides the arrays: `index_base` (0 or 1, what the file used),
    `normals_given` (the file had a normal section), `warnings` (what the reader
    noticed), `path` (the file it came from, or None) and `weighting` (how
    normals are recomputed when missing or stale).
    """

    def __init__(self, points: ArrayLike, faces: ArrayLike, normals: ArrayLike | None = None, *,
                 index_base: int = 0, normals_given: bool | None = None,
                 warnings: Sequence[str] | None = None, path: str | os.PathLike | None = None,
                 weighting: str = "angle"):
        self._points = _frozen(points, np.float64, "points")
        self._faces = _frozen(faces, np.int64, "faces")
        self._box: tuple[np.ndarray, np.ndarray] | None = None
        n, f = self._points.shape[0], self._faces
        if f.size and (f.min() < 0 or f.max() >= n):
            k = int(np.argmax(((f < 0) | (f >= n)).any(axis=1)))
            raise ValueError(f"face {k}: vertex index out of range: found {f[k].tolist()}, "
                             f"expected 0..{n - 1}" if n else f"face {k}: the mesh has no vertices")
        self.weighting = weighting
        self.index_base = index_base
        self.path = path
        self.warnings = list(warnings or [])
        if normals is None:
            self._normals = None
            self.normals_given = False if normals_given is None else normals_given
        else:
            n = _frozen(normals, np.float64, "normals")
            if n.shape != self._points.shape:
                raise ValueError(f"normals shape {n.shape} != points shape {self._points.shape}")
            self._normals = n
            self.normals_given = True if normals_given is None else normals_given

    # -- arrays ---------------------------------------------------------------
    @property
    def points(self) -> np.ndarray:
        return self._points

    @points.setter
    def points(self, value: ArrayLike) -> None:
        points = _frozen(value, np.float64, "points")
        if points.shape != self._points.shape:
            raise ValueError(f"new points shape {points.shape} != {self._points.shape}")
        self._points = points
        self._normals = None  # stale: recomputed on next read
        self._box = None

    @property
    def faces(self) -> np.ndarray:
        return self._faces

    @property
    def normals(self) -> np.ndarray:
        if self._normals is None:
            self._normals = _frozen(vertex_normals(self._points, self._faces, self.weighting),
                                    np.float64, "normals")
        return self._normals

    @normals.setter
    def normals(self, value: ArrayLike) -> None:
        normals = _frozen(value, np.float64, "normals")
        if normals.shape != self._points.shape:
            raise ValueError(f"normals shape {normals.shape} != points shape {self._points.shape}")
        self._normals = normals

    def bounding_box(self) -> tuple[np.ndarray, np.ndarray]:
        """(center, lengths) of the points' box (`bounding_box`), computed once: the points
        are read-only, and a large mesh's box is a pass over all of them."""
        box = self._box
        if box is None:
            box = self._box = bounding_box(self._points)
        return box

    @property
    def n_points(self) -> int:
        return int(self._points.shape[0])

    @property
    def n_faces(self) -> int:
        return int(self._faces.shape[0])

    def copy(self) -> "CourseMesh":
        return CourseMesh(self._points.copy(), self._faces.copy(),
                          None if self._normals is None else self._normals.copy(),
                          index_base=self.index_base, normals_given=self.normals_given,
                          warnings=self.warnings, path=self.path, weighting=self.weighting)

    def __repr__(self) -> str:
        src = f" from {self.path}" if self.path else ""
        return f"<CourseMesh {self.n_points} points, {self.n_faces} faces{src}>"


def bounding_box(points: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """Return (center, lengths) of the axis-aligned bounding box of `points`."""
    p = np.asarray(points, dtype=np.float64)
    if p.ndim != 2 or p.shape[1] != 3 or p.shape[0] == 0:
        raise ValueError("bounding_box needs a non-empty (n, 3) array of points")
    lo = p.min(axis=0)
    hi = p.max(axis=0)
    return (lo + hi) / 2.0, hi - lo


def fit_matrix(points: ArrayLike, aspect: float = 1.0, margin: float = DEFAULT_MARGIN) -> np.ndarray:
    """4x4 model matrix placing the box of `points` inside the [-1, 1] cube.

    The scale is uniform in model space (a sphere stays a sphere on screen) and
    then corrected for the window's aspect ratio (width / height): with identity
    view and projection the whole box lies inside the window, leaving `margin`
    (a fraction of the half-size) free on the tightest side.
    """
    if not aspect > 0 or not np.isfinite(aspect):
        raise ValueError(f"aspect must be a positive number, got {aspect!r}")
    if not 0 <= margin < 1:
        raise ValueError(f"margin must be in [0, 1), got {margin!r}")
    center, lengths = bounding_box(points)
    ax = 1.0 / aspect if aspect > 1 else 1.0      # shrink x in a wide window
    ay = aspect if aspect < 1 else 1.0            # shrink y in a tall window
    extent = max(lengths[0] * ax, lengths[1] * ay, lengths[2])
    s = 2.0 * (1.0 - margin) / extent if extent > 0 else 1.0
    m = np.diag([s * ax, s * ay, s, 1.0])
    m[:3, 3] = -m[:3, :3] @ center
    return m


def normal_lengths(normals: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """(lengths, broken) of rows of normals: broken ones are zero, NaN or infinite.  A row
    whose squared length would under- or overflow is measured after dividing it by its largest
    component, so 1e-161 and 1.8e308 get their true lengths."""
    normals = np.asarray(normals, dtype=np.float64)
    with np.errstate(invalid="ignore", over="ignore"):
        length = np.sqrt(np.einsum("ij,ij->i", normals, normals))
        odd = np.flatnonzero(~((length > 1e-150) & (length < 1e150)))      # NaN included
        big = np.max(np.abs(normals[odd]), axis=1)
        broken = np.zeros(len(normals), bool)
        broken[odd] = ~np.isfinite(normals[odd]).all(axis=1) | ~(big > 0)
        fine = ~broken[odd]
        odd, big = odd[fine], big[fine]
        length[odd] = np.sqrt(np.einsum("ij,ij->i", normals[odd] / big[:, None],
                                        normals[odd] / big[:, None])) * big
    return length, broken


def unit_rows(normals: ArrayLike, *, fallback: ArrayLike | None = None) -> np.ndarray:
    """Rows (the last axis: one vector, or an (n, 3) array) scaled to unit length, by their largest
    component first so that neither 1e-161 nor 1.8e308 under- or overflows on the way.

    Without `fallback` every row must be finite and non-zero; with it, a row that is zero or not
    finite becomes `fallback` (e.g. (0, 0, 1))."""
    normals = np.asarray(normals)
    if fallback is None:
        unit = normals / np.max(np.abs(normals), axis=-1, keepdims=True)
        return unit / np.sqrt(np.einsum("...i,...i->...", unit, unit))[..., None]
    normals = normals.astype(np.float64, copy=False)
    with np.errstate(invalid="ignore", over="ignore"):
        big = np.max(np.abs(normals), axis=-1, keepdims=True)
        ok = np.isfinite(big) & (big > 0)
        unit = normals / np.where(ok, big, 1.0)
        length = np.sqrt(np.einsum("...i,...i->...", unit, unit))[..., None]
        ok &= np.isfinite(length)
    return np.where(ok, unit / np.where(ok, length, 1.0), np.asarray(fallback, dtype=np.float64))


def repeated_faces(faces: ArrayLike) -> int:
    """How many faces (rows of an (m, 3) array) repeat a vertex index."""
    f = np.asarray(faces)
    return int(np.count_nonzero((f[:, 0] == f[:, 1]) | (f[:, 1] == f[:, 2]) | (f[:, 0] == f[:, 2])))


def given_faults(normals: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """(off, broken): the masks of given normals whose length is off 1 by more than
    UNIT_TOLERANCE (to be normalised) and of those that are zero, NaN or infinite (to be
    recomputed), lengths as `normal_lengths` takes them."""
    length, broken = normal_lengths(normals)
    return ~broken & (np.abs(length - 1.0) > UNIT_TOLERANCE), broken


def normalise_given(normals: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The first half of the repair of given normals, in place in `normals` (a writeable (k, 3)
    float64 array): those off unit length are made unit.  Returns `given_faults`' (off, broken)
    masks; the broken rows are left as they are, for the caller to recompute."""
    off, broken = given_faults(normals)
    if off.any():
        normals[off] = unit_rows(normals[off])
    return off, broken


def given_warnings(repeated: int, off: int, broken: int) -> list[str]:
    """The warnings of `settle_given`, in its words and order, from its three counts: faces that
    repeat an index, given normals normalised, given normals recomputed."""
    warnings = []
    if repeated:
        warnings.append(f"{repeated} face(s) repeat a vertex index (degenerate, kept)")
    if off:
        warnings.append(f"{off} normal(s) were not unit length (normalised)")
    if broken:
        warnings.append(f"{broken} normal(s) were zero, NaN or infinite (recomputed with angle weights)")
    return warnings


def settle_given(points: ArrayLike, faces: ArrayLike,
                 normals: ArrayLike | None = None) -> tuple[np.ndarray | None, list[str]]:
    """What every reader does last with checked arrays: (normals, warnings).

    Faces that repeat an index are counted (`repeated_faces`).  Given normals (`normals` not
    None) whose length is off 1 by more than UNIT_TOLERANCE are normalised (`normalise_given`);
    zero, NaN or infinite ones are recomputed with angle weights for those vertices.  Lengths
    are taken after dividing each normal by its largest component, so neither 1e-161 nor
    1.8e308 under- or overflows on the way.  A reader that sees the file in parts (the course
    format's piece and shared readers) calls these pieces itself and `given_warnings` with the
    whole file's counts.
    """
    faces = np.asarray(faces)
    repeated = repeated_faces(faces)
    if normals is None:
        return None, given_warnings(repeated, 0, 0)
    given = np.asarray(normals, dtype=np.float64)
    if not given.flags.writeable:
        given = given.copy()
    off, broken = normalise_given(given)
    if broken.any():
        given[broken] = vertex_normals(points, faces, "angle")[broken]
    return given, given_warnings(repeated, int(off.sum()), int(broken.sum()))


def weld(points: ArrayLike, rel_tol: float = 1e-9) -> tuple[np.ndarray, np.ndarray]:
    """Merge points that agree to `rel_tol` of the largest coordinate (rel_tol 0: equal points).

    Returns (first, ids): the welded points are points[first], in order of first
    appearance, and input point i becomes welded point ids[i].
    """
    p = np.asarray(points, dtype=np.float64)
    if p.shape[0] == 0:
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    if rel_tol == 0:
        first, inverse = _equal_rows(p + 0.0)          # -0.0 and 0.0 are the same point
    else:
        scale = float(np.abs(p).max()) or 1.0
        keys = np.round(p / (scale * rel_tol)).astype(np.int64)
        _, first, inverse = np.unique(keys, axis=0, return_index=True, return_inverse=True)
    order = np.argsort(first)
    rank = np.empty_like(order)
    rank[order] = np.arange(order.size)
    return first[order], rank[inverse.ravel()]


def _mix(x):
    """splitmix64's finaliser: every input bit reaches every output bit."""
    x = (x ^ (x >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
    x = (x ^ (x >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    return x ^ (x >> np.uint64(31))


def _equal_rows(p):
    """(first, inverse) of np.unique(p, axis=0), by a hash of each row's bits (one 1-D sort
    instead of a sort of rows), checked exactly; rows that collide fall back to the row sort."""
    bits = np.ascontiguousarray(p).view(np.uint64)
    with np.errstate(over="ignore"):
        h = _mix(_mix(_mix(bits[:, 0]) ^ bits[:, 1]) ^ bits[:, 2])
    _, first, inverse = np.unique(h, return_index=True, return_inverse=True)
    if not (p[first[inverse]] == p).all():
        _, first, inverse = np.unique(p, axis=0, return_index=True, return_inverse=True)
    return first, inverse
