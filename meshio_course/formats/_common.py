"""What the other formats' readers share: `fail` (the one-line error of the format's class, at a
line and column when the file is text), `polygons` and `strips` (cells to triangles, every corner count and index
checked first) and `finish` (the `CourseMesh`: finite points, repeated-index faces counted,
given normals made unit).
"""
from __future__ import annotations

from collections.abc import Callable, Iterable

import numpy as np

from ..course.tokens import line_col
from ..errors import MeshFileError
from ..mesh import CourseMesh, settle_given

__all__ = ["fail", "polygons", "strips", "finish"]

# where record k is, for a message: (line, column or None) in a text file, or words
Where = Callable[[int], tuple[int, int | None] | str] | None


def fail(error: type[MeshFileError], path: str, message: str, data: bytes | None = None,
         offset: int | None = None, kind: str = "invalid") -> MeshFileError:
    """The `error` (the format's class) for `message`, of `kind` (errors.KINDS); with `data` and
    `offset`, at that byte's line and column."""
    if data is None or offset is None:
        return error(path, None, None, message, kind)
    line, col = line_col(data, offset)
    return error(path, line, col, message, kind)


def _refuse(error: type[MeshFileError], path: str, what: str, k: int, message: str, where, kind: str):
    """`what k: message` at record k's place: `where(k)` gives (line, column) in a text file
    (column None when unknown) or words for the message, such as ' (byte 205)'."""
    spot = None if where is None else where(k)
    if isinstance(spot, tuple):
        return error(path, spot[0], spot[1], f"{what} {k}: {message}", kind)
    return fail(error, path, f"{what} {k}{spot or ''}: {message}", kind=kind)


def _checked(error, path, conn, offsets, n, name, noun, where):
    """(conn, counts) after refusing a cell of fewer than three corners or an index outside 0..n-1."""
    conn = np.asarray(conn)
    offsets = np.asarray(offsets, dtype=np.int64)
    counts = np.diff(offsets)
    short = np.flatnonzero(counts < 3)
    if short.size:
        k = int(short[0])
        raise _refuse(error, path, name, k, f"{int(counts[k])} {noun}(s): expected at least 3", where,
                      "corners")
    if conn.size:
        bad = (conn < 0) | (conn >= n)
        if bad.any():
            at = int(np.argmax(bad))
            k = int(np.searchsorted(offsets, at, side="right")) - 1
            expect = f"expected 0..{n - 1}" if n else "the file has no vertices"
            raise _refuse(error, path, name, k, f"vertex index {int(conn[at])} out of range: {expect}", where,
                          "index")
    return conn.astype(np.int64, copy=False), counts


def polygons(error: type[MeshFileError], path: str, conn: np.ndarray, offsets: np.ndarray, n: int,
             name: str, where: Where = None) -> np.ndarray:
    """Triangles (m, 3) int64 from polygons: polygon k is conn[offsets[k]:offsets[k+1]], fanned
    from its first corner.  Refuses a polygon of fewer than three corners and an index outside
    0..n-1, naming the polygon (`name` and its number) at its place (see `_refuse`)."""
    conn, counts = _checked(error, path, conn, offsets, n, name, "corner", where)
    if counts.size and (counts == 3).all():
        return conn.reshape(-1, 3)
    tris = counts - 2
    first = np.repeat(np.asarray(offsets[:-1], np.int64), tris)
    j = np.arange(int(tris.sum())) - np.repeat(np.cumsum(tris) - tris, tris) + 1
    return np.stack([conn[first], conn[first + j], conn[first + j + 1]], axis=1)


def strips(error: type[MeshFileError], path: str, conn: np.ndarray, offsets: np.ndarray, n: int,
           name: str, where: Where = None) -> np.ndarray:
    """Triangles (m, 3) int64 from triangle strips, as VTK decomposes them (every other one
    turned, so all keep the strip's orientation); checked as `polygons` checks."""
    conn, counts = _checked(error, path, conn, offsets, n, name, "point", where)
    tris = counts - 2
    first = np.repeat(np.asarray(offsets[:-1], np.int64), tris)
    i = np.arange(int(tris.sum())) - np.repeat(np.cumsum(tris) - tris, tris)
    a, b, c = conn[first + i], conn[first + i + 1], conn[first + i + 2]
    odd = i % 2 == 1
    return np.stack([np.where(odd, b, a), np.where(odd, a, b), c], axis=1)


def finish(error: type[MeshFileError], path: str, points: np.ndarray, faces: np.ndarray,
           normals: np.ndarray | None = None, warnings: Iterable[str] = (), where: Where = None) -> CourseMesh:
    """The CourseMesh of checked arrays: refuses a NaN or infinite coordinate (naming the vertex
    at its place, see `_refuse`), counts faces that repeat an index, makes given normals unit."""
    points = np.ascontiguousarray(points, dtype=np.float64).reshape(-1, 3)
    faces = np.ascontiguousarray(faces, dtype=np.int64).reshape(-1, 3)
    bad = ~np.isfinite(points)
    if bad.any():
        k = int(np.argmax(bad.any(axis=1)))
        kind = "NaN" if np.isnan(points[k]).any() else "infinite"
        raise _refuse(error, path, "vertex", k, f"{kind} coordinate: expected a finite number", where,
                      "finite")
    given = None if normals is None else np.asarray(normals, dtype=np.float64).reshape(-1, 3)
    normals, said = settle_given(points, faces, given)
    return CourseMesh(points, faces, normals, normals_given=normals is not None,
                      warnings=[*warnings, *said], path=path, weighting="angle")
