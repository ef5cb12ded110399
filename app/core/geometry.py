"""What is shaded, and in which frame: the points, faces and unit normals of a mesh under a
shading state, and their transforms into the world (scene) frame.

Points go through the model matrix M, normals through its inverse transpose
(`normal_matrix`), so a non-uniform model scale still shades right.
"""
from __future__ import annotations

import numpy as np

from meshio_course.normals import split_creases, vertex_normals

__all__ = ["unit", "normal_matrix", "points_to_world", "normals_to_world", "shading_geometry"]

_TINY = 1e-12


def unit(a, fallback=(0.0, 0.0, 1.0)) -> np.ndarray:
    """Rows of `a` scaled to unit length; `fallback` where a row is zero or not finite."""
    a = np.asarray(a, dtype=np.float64)
    with np.errstate(over="ignore", invalid="ignore"):
        n = np.sqrt(np.einsum("...i,...i->...", a, a))[..., None]
    ok = np.isfinite(n) & (n > _TINY)
    if ok.all():
        return a / n
    return np.where(ok, a / np.where(ok, n, 1.0), np.asarray(fallback, dtype=np.float64))


def normal_matrix(M) -> np.ndarray:
    """The 3x3 matrix that maps normals for the model matrix M: the inverse transpose of M's
    linear part."""
    return np.linalg.inv(np.asarray(M, dtype=np.float64)[:3, :3]).T


def points_to_world(M, points) -> np.ndarray:
    M = np.asarray(M, dtype=np.float64)
    return (M[:3, :3] @ np.asarray(points, dtype=np.float64).T).T + M[:3, 3]   # (3, n): BLAS's quick shape


def normals_to_world(M, normals) -> np.ndarray:
    """Unit world normals of model-space `normals` under the model matrix M."""
    return unit((normal_matrix(M) @ np.asarray(normals, dtype=np.float64).T).T)


def _repair_normals(points, faces, normals) -> np.ndarray:
    """Unit normals; zero-length or non-finite ones are replaced by the area-weighted normal
    of their faces (the radial fallback where the vertex has no valid face)."""
    n = np.asarray(normals, dtype=np.float64)
    with np.errstate(over="ignore", invalid="ignore"):
        length = np.sqrt(np.einsum("ij,ij->i", n, n))
    bad = ~np.isfinite(length) | (length <= _TINY)
    if not bad.any():
        return n / length[:, None]          # what unit(n) gives, without measuring twice
    n = n.copy()
    n[bad] = vertex_normals(points, faces, "area")[bad]
    return unit(n)


def shading_geometry(mesh, state):
    """(points, faces, unit normals) that are shaded for `mesh` under `state`.

    normals_source `file` takes `mesh.normals`; `constant`, `area`, `angle`, `max`
    compute them with `meshio_course.normals.vertex_normals`.  crease_angle > 0
    splits vertices along sharper edges (`split_creases`) and recomputes the
    normals with the chosen weighting (the mesh's own weighting for the file
    source).  Normals that are zero or not finite are repaired.
    """
    points = np.asarray(mesh.points, dtype=np.float64)
    faces = np.asarray(mesh.faces, dtype=np.int64)
    source = state.normals_source
    weighting = mesh.weighting if source == "file" else source
    if state.crease_angle > 0:
        points, faces, _ = split_creases(points, faces, state.crease_angle)
        normals = vertex_normals(points, faces, weighting)
    elif source == "file":
        normals = mesh.normals
    else:
        normals = vertex_normals(points, faces, source)
    return points, faces, _repair_normals(points, faces, normals)
