"""What is shaded, and in which frame: the points, faces and unit normals of a mesh under a
shading state, and their transforms into the world (scene) frame.

Points go through the model matrix M, normals through its inverse transpose
(`normal_matrix`), so a non-uniform model scale still shades right.
"""
from __future__ import annotations

import numpy as np

from meshio_course.mesh import CourseMesh, settle_given, unit_rows
from meshio_course.normals import split_creases, vertex_normals

from .state import ShadingState

__all__ = ["normal_matrix", "points_to_world", "normals_to_world", "shading_geometry"]


def normal_matrix(M: np.ndarray) -> np.ndarray:
    """The 3x3 matrix that maps normals for the model matrix M: the inverse transpose of M's
    linear part."""
    return np.linalg.inv(np.asarray(M, dtype=np.float64)[:3, :3]).T


def points_to_world(M: np.ndarray, points: np.ndarray) -> np.ndarray:
    """World points of model-space `points` under the model matrix M."""
    M = np.asarray(M, dtype=np.float64)
    return (M[:3, :3] @ np.asarray(points, dtype=np.float64).T).T + M[:3, 3]   # (3, n): BLAS's quick shape


def normals_to_world(M: np.ndarray, normals: np.ndarray) -> np.ndarray:
    """Unit world normals of model-space unit `normals` under the model matrix M."""
    return unit_rows((normal_matrix(M) @ np.asarray(normals, dtype=np.float64).T).T)


def shading_geometry(mesh: CourseMesh, state: ShadingState) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(points, faces, unit normals) that are shaded for `mesh` under `state`.

    normals_source `file` takes `mesh.normals`; `constant`, `area`, `angle`, `max`
    compute them with `meshio_course.normals.vertex_normals`.  crease_angle > 0
    splits vertices along sharper edges (`split_creases`) and recomputes the
    normals with the chosen weighting (the mesh's own weighting for the file
    source).  Normals that are zero or not finite are repaired (`meshio_course.mesh.settle_given`),
    and every one scaled to unit length.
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
    settled, _ = settle_given(points, faces, normals)     # copies a mesh's (read-only) normals
    assert settled is not None
    return points, faces, unit_rows(settled)
