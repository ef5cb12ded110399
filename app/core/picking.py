"""Picking: what the picture shows at one pixel, and why (the lecture's vectors and terms there).

`pick(points, faces, normals, state, size, x, y)` casts the ray through the centre of pixel
(x, y) (column from the left, row from the top) of a picture of `size` (w, h) against the
shaded surface (its points, faces and unit normals as `geometry.shading_geometry` gives
them: the mesh on screen, never a stand-in), through the camera of the state (`camera.py`),
and evaluates the one formula (`phong.shade`) at the nearest hit.  It is the window's
readout; the test suite's oracle, which rasterises independently, checks it.

The hit is the nearest triangle whose closed interior the ray crosses between the near and
far planes; its barycentrics are exact in model space (which is what perspective-correct
interpolation on the screen gives).  `phong`: n = normalize(sum b_i n_i); `flat`: the face's
geometric normal; both flipped on a back-facing triangle (two-sided lighting, as VTK does).
`gouraud`: the colour and terms interpolated from the vertices' (each clamped as the GPU
clamps its colours), the vectors at the point itself.
"""
from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from meshio_course.mesh import unit_rows
from meshio_course.normals import face_normals

from .camera import DEPTH_FLIP, model_matrix_for, orbit_clipping, orbit_projection, orbit_view
from .geometry import normals_to_world, points_to_world
from .phong import shade
from .state import ShadingState

__all__ = ["pick", "clip_matrix"]

CHUNK = 1 << 20           # candidate faces tested at once (bounds the memory a pick takes)
_EDGE = 1e-9              # barycentric slack: a ray through an edge hits (edges inclusive)


def clip_matrix(state: ShadingState, size: tuple[int, int], model_matrix: ArrayLike,
                eye: ArrayLike) -> np.ndarray:
    """The 4x4 matrix taking model points to clip coordinates in the state's camera."""
    w, h = size
    if state.camera == "course":
        view_projection = DEPTH_FLIP
    else:
        near, far = orbit_clipping(eye)
        view_projection = orbit_projection(w / h, near, far) @ orbit_view(eye)
    return view_projection @ np.asarray(model_matrix, dtype=np.float64)


def _ray(C: np.ndarray, size, x: int, y: int) -> tuple[np.ndarray, np.ndarray]:
    """(origin, direction) in model space of pixel (x, y)'s centre, from the near plane
    (origin) to the far plane (origin + direction)."""
    w, h = size
    ndc_x, ndc_y = 2.0 * (x + 0.5) / w - 1.0, 1.0 - 2.0 * (y + 0.5) / h
    inv = np.linalg.inv(C)
    near = inv @ np.array([ndc_x, ndc_y, -1.0, 1.0])
    far = inv @ np.array([ndc_x, ndc_y, 1.0, 1.0])
    near, far = near[:3] / near[3], far[:3] / far[3]
    return near, far - near


def _straddling(points: np.ndarray, faces: np.ndarray, origin: np.ndarray, direction: np.ndarray) -> np.ndarray:
    """Indices of the faces whose projection along the ray contains the ray's line (with a
    little slack): the only ones it can cross.  Two coordinates per point and a min/max per
    face's three corners, far cheaper than the exact test on every face of a large mesh."""
    d = direction / np.linalg.norm(direction)
    helper = np.eye(3)[int(np.argmin(np.abs(d)))]
    u = np.cross(d, helper)
    u /= np.linalg.norm(u)
    w = np.cross(d, u)
    rel = points - origin
    slack = 1e-9 * (float(np.abs(rel).max()) + 1.0)
    away = np.zeros(len(faces), dtype=bool)       # all three corners on one side of the line
    f0, f1, f2 = faces[:, 0], faces[:, 1], faces[:, 2]
    for axis in (u, w):
        c = rel @ axis
        for side in (c > slack, c < -slack):
            away |= side[f0] & side[f1] & side[f2]
    return np.flatnonzero(~away)


def _nearest_hit(points, faces, origin, direction):
    """(face, t, (b0, b1, b2)) of the nearest triangle the segment crosses (t in [0, 1]),
    or None (Moeller-Trumbore on the faces that straddle the ray, CHUNK at a time)."""
    candidates = _straddling(points, faces, origin, direction)
    best = None
    for start in range(0, len(candidates), CHUNK):
        ids = candidates[start:start + CHUNK]
        f = faces[ids]
        v0 = points[f[:, 0]]
        e1 = points[f[:, 1]] - v0
        e2 = points[f[:, 2]] - v0
        pvec = np.cross(direction, e2)
        det = np.einsum("ij,ij->i", e1, pvec)
        ok = np.abs(det) > 1e-300
        inv = np.divide(1.0, det, out=np.zeros_like(det), where=ok)
        tvec = origin - v0
        u = np.einsum("ij,ij->i", tvec, pvec) * inv
        qvec = np.cross(tvec, e1)
        v = (qvec @ direction) * inv
        t = np.einsum("ij,ij->i", e2, qvec) * inv
        hit = ok & (u >= -_EDGE) & (v >= -_EDGE) & (u + v <= 1.0 + _EDGE) & (t >= 0.0) & (t <= 1.0)
        idx = np.flatnonzero(hit)
        if idx.size == 0:
            continue
        k = idx[np.argmin(t[idx])]
        if best is None or t[k] < best[1]:
            best = (int(ids[k]), float(t[k]), np.array([1.0 - u[k] - v[k], u[k], v[k]]))
    return best


def _front(C: np.ndarray, corners: np.ndarray) -> bool:
    """True when the triangle (3, 3 model points) winds counter-clockwise on the screen."""
    clip = np.c_[corners, np.ones(3)] @ C.T
    x, y = clip[:, 0] / clip[:, 3], clip[:, 1] / clip[:, 3]
    return bool((x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]) > 0)


def _interpolate(bary: np.ndarray, at_vertices) -> np.ndarray:
    return (bary @ np.broadcast_to(at_vertices, (3, 3)))[None]


def _terms(p, tri_world, tri_normals, fn, bary, front: bool, state: ShadingState, eye) -> dict:
    """The formula's split result at the hit point p (1, 3), as `phong.shade` gives it."""
    sign = 1.0 if front else -1.0
    if state.interpolation == "gouraud":
        vert = shade(tri_world, tri_normals, state, eye, split=True)
        blend = bary @ tri_normals
        n = unit_rows(blend[None]) if np.any(blend) else tri_normals[:1]
        out = shade(p, n, state, eye, split=True)
        out["color"] = _interpolate(bary, np.clip(vert["color"], 0.0, 1.0))
        for k in ("ambient", "diffuse", "specular"):
            out[k] = _interpolate(bary, vert[k])
        for at_point, at_vertices in zip(out["lights"], vert["lights"]):
            for k in ("ambient", "diffuse", "specular"):
                at_point[k] = _interpolate(bary, at_vertices[k])
        out["n"] = n
        return out
    if state.interpolation == "flat":
        n = fn[None] * sign
    else:
        blend = bary @ tri_normals
        n = (unit_rows(blend[None]) if np.any(blend) else fn[None]) * sign
    out = shade(p, n, state, eye, split=True)
    out["n"] = n
    return out


def _first(d: dict) -> dict:
    """Row 0 of every array of `d` (the one point picked); scalars as floats, the index an int."""
    return {k: (int(v) if k == "index" else np.asarray(v)[0].copy() if np.ndim(v) else float(v))
            for k, v in d.items() if k != "lights"}


def pick(points: ArrayLike, faces: ArrayLike, normals: ArrayLike, state: ShadingState, size: tuple[int, int],
         x: int, y: int, model_matrix: ArrayLike | None = None, *, eye: ArrayLike | None = None) -> dict | None:
    """What pixel (x, y) shows of the surface (`points`, `faces`, unit `normals`, model space).

    `model_matrix`: the picture's (default: the camera mode's fit of `points` to `size`);
    `eye`: the viewer c (default: the state's camera_position).  Returns None off the picture
    or on the background, else a dict: p, n, v (world frame; n after any back-face flip),
    ambient, diffuse, specular (RGB sums over the lights, each term multiplied by its light
    colour), color (RGB, clamped: the sum of the terms `state.terms` selects), face (the
    triangle), front, `lights` (for each light that is on: index, l, r, h, ndotl, att, spot,
    S and its ambient, diffuse and specular terms), and l, r, h, ndotl, rdotv of the first
    light that is on.
    """
    w, h = int(size[0]), int(size[1])
    x, y = int(x), int(y)
    if w < 1 or h < 1 or not (0 <= x < w and 0 <= y < h):
        return None
    points = np.asarray(points, dtype=np.float64)
    faces = np.asarray(faces, dtype=np.int64)
    if faces.size == 0:
        return None
    M = model_matrix_for(points, state.camera, w / h) if model_matrix is None \
        else np.asarray(model_matrix, dtype=np.float64)
    eye = np.asarray(state.camera_position if eye is None else eye, dtype=np.float64)
    C = clip_matrix(state, (w, h), M, eye)
    origin, direction = _ray(C, (w, h), x, y)
    hit = _nearest_hit(points, faces, origin, direction)
    if hit is None:
        return None
    face, _, bary = hit
    tri = faces[face]
    tri_world = points_to_world(M, points[tri])
    tri_normals = normals_to_world(M, np.asarray(normals, dtype=np.float64)[tri])
    fn = face_normals(tri_world, np.array([[0, 1, 2]]))[0]
    front = _front(C, points[tri])
    p = (bary @ tri_world)[None]
    vals = _terms(p, tri_world, tri_normals, fn, bary, front, state, eye)
    out = _first(vals)
    out["p"] = p[0].copy()
    out["lights"] = [_first(light) for light in vals["lights"]]
    for d in [out, *out["lights"]]:
        for k in ("ndotl", "rdotv", "ndoth", "att", "spot", "S"):
            if k in d:
                d[k] = float(d[k])
    out["color"] = np.clip(out["color"], 0.0, 1.0)
    out["face"] = face
    out["front"] = front
    return out
