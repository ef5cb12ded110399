"""Adaptive tessellation: the coarsest level of an exact surface that the picture cannot tell apart.

Owned here: the detail ladders of the exact surfaces (`LADDERS`: Newell's Bezier teapot,
the parametric and the implicit surfaces of `meshio_course.surfaces`), `mesher(name)`
(level -> CourseMesh with the surface's exact normals), and `choose_level`: render a
much finer reference at the current window size and view, then each level from the
coarsest up, and pick the first whose interior pixels differ from the reference by at
most `MEAN_TOL` on average and `MAX_TOL` at worst (the silhouette, where a coarse polygon
necessarily differs, is masked by `EDGE_PX` pixels).  Every image is made by the same
offscreen scene the window and `shading-lab render` use.
"""
from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkFloatArray

from meshio_course import surfaces
from meshio_course.mesh import CourseMesh

from ..core.camera import model_matrix_for
from ..core.state import ShadingState
from .headless import HeadlessView

__all__ = ["MEAN_TOL", "MAX_TOL", "EDGE_PX", "LADDERS", "fixed_levels", "max_level", "mesher", "interior_error",
           "DetailChoice", "choose_level"]

MEAN_TOL = 1.0 / 255.0
MAX_TOL = 8.0 / 255.0
EDGE_PX = 2
# a depth step between neighbouring pixels larger than this share of the depth range, and
# JUMP_RATIO times its neighbours, is an occlusion contour rather than surface
DEPTH_JUMP = 0.03
JUMP_RATIO = 3.0

# name -> (candidate levels, coarse to fine; reference level)
LADDERS = {
    "teapot": ([2, 3, 4, 6, 8, 12, 16, 24, 32], 64),          # cells per patch side
    "sphere-uv": ([8, 12, 16, 24, 32, 48, 64, 96, 128], 384),  # samples around u (v gets twice)
    "torus-uv": ([8, 12, 16, 24, 32, 48, 64, 96, 128], 384),
    "ellipsoid-uv": ([8, 12, 16, 24, 32, 48, 64, 96, 128], 384),
    "sphere": ([6, 8, 12, 16, 24, 32, 48, 64, 96], 192),      # implicit: grid samples per axis
    "torus": ([12, 16, 24, 32, 48, 64, 96, 128], 224),
    "ellipsoid": ([6, 8, 12, 16, 24, 32, 48, 64, 96], 192),
    "sphere-tetra": ([0, 1, 2, 3, 4, 5, 6, 7], 8),            # subdivisions of a tetrahedron
}


def fixed_levels(name: str) -> list[int]:
    """The levels a user may fix for surface `name`: the candidates and the reference."""
    candidates, reference = LADDERS[name]
    return list(candidates) + [reference]


def max_level(name: str) -> int:
    """The finest level `mesher(name)` makes: four times the reference of a surface sampled on a
    (u, v) grid (its triangles grow with the square: a few million at most), the reference of an
    implicit one (its grid grows with the cube) and of the subdivided sphere."""
    return _max_level(surfaces.builtin(name), LADDERS[name][1])


def _max_level(surf: Any, reference: int) -> int:
    gridded = isinstance(surf, (surfaces.BezierSurface, surfaces.ParametricSurface))
    return 4 * reference if gridded else reference


def mesher(name: str) -> Callable[[int], CourseMesh]:
    """level -> CourseMesh of the built-in surface `name`, with its exact unit normals;
    ValueError for a level above `max_level(name)` (before any memory is taken; the subdivided
    sphere says so in its own words)."""
    surf = surfaces.builtin(name)
    made = _mesher(surf)
    if isinstance(surf, surfaces.SubdividedSphere):
        return made
    top = _max_level(surf, LADDERS[name][1])

    def make(level: int) -> CourseMesh:
        if int(level) > top:
            raise ValueError(f"levels go up to {top}, got {int(level)}")
        return made(level)
    return make


def _mesher(surf: Any) -> Callable[[int], CourseMesh]:
    if isinstance(surf, surfaces.BezierSurface):
        def make(level: int) -> CourseMesh:
            points, faces, normals = surf.tessellate(int(level))
            return CourseMesh(points, faces, normals)
    elif isinstance(surf, surfaces.SubdividedSphere):
        def make(level: int) -> CourseMesh:
            points, faces = surf.tessellate(int(level))
            return CourseMesh(points, faces, surf.normal(points))
    elif isinstance(surf, surfaces.ParametricSurface):
        def make(level: int) -> CourseMesh:
            points, faces, uv = surf.tessellate(int(level), 2 * int(level))
            return CourseMesh(points, faces, surf.exact_normals(uv))
    else:
        def make(level: int) -> CourseMesh:
            points, faces = surf.tessellate(int(level))
            return CourseMesh(points, faces, surf.normal(points))
    return make


def _erode(mask: np.ndarray, px: int) -> np.ndarray:
    out = mask.copy()
    for _ in range(px):
        inner = out.copy()
        inner[1:, :] &= out[:-1, :]
        inner[:-1, :] &= out[1:, :]
        inner[:, 1:] &= out[:, :-1]
        inner[:, :-1] &= out[:, 1:]
        out = inner
    return out


def _jumps(step: np.ndarray, limit: float, axis: int) -> np.ndarray:
    """Steps that are occlusion contours: larger than `limit` and more than JUMP_RATIO times the
    smaller of the steps on either side (a surface turning away from the viewer steepens
    gradually; a part in front of another jumps at once)."""
    valid = np.isfinite(step)             # steps onto uncovered pixels are no evidence either way
    a = np.where(valid, np.abs(step), np.inf)
    pad = [(0, 0), (0, 0)]
    pad[axis] = (1, 1)
    b = np.pad(a, pad, mode="constant", constant_values=np.inf)
    n = a.shape[axis]
    before = np.take(b, np.arange(0, n), axis=axis)
    after = np.take(b, np.arange(2, n + 2), axis=axis)
    return valid & (a > limit) & (a > JUMP_RATIO * np.minimum(before, after))


def _smooth_depth(depth: np.ndarray, covered: np.ndarray) -> np.ndarray:
    """Covered pixels not on an occlusion contour (a depth jump to a neighbour)."""
    ok = covered.copy()
    if not covered.any():
        return ok
    limit = DEPTH_JUMP * max(float(np.ptp(depth[covered])), 1e-12)
    d = np.where(covered, depth, np.nan)
    with np.errstate(invalid="ignore"):
        jy = _jumps(np.diff(d, axis=0), limit, 0)
        jx = _jumps(np.diff(d, axis=1), limit, 1)
    ok[1:, :] &= ~jy
    ok[:-1, :] &= ~jy
    ok[:, 1:] &= ~jx
    ok[:, :-1] &= ~jx
    return ok


def interior_error(a: np.ndarray, b: np.ndarray, edge_px: int = EDGE_PX, depth_a: np.ndarray | None = None,
                   depth_b: np.ndarray | None = None) -> tuple[float, float, int]:
    """(mean, max, pixels) of |a - b| / 255 over interior pixels of two RGBA images.

    Interior: covered in both and `edge_px` away from the silhouette and, when depth
    images are given, from occlusion contours (a part in front of another: spout, handle).
    """
    covered = (a[..., 3] > 0) & (b[..., 3] > 0)
    if depth_a is not None and depth_b is not None:
        covered = _smooth_depth(depth_a, covered) & _smooth_depth(depth_b, covered)
    covered = _erode(covered, edge_px)
    if not covered.any():
        return 0.0, 0.0, 0
    d = np.abs(a[..., :3].astype(np.int16) - b[..., :3].astype(np.int16))[covered] / 255.0
    return float(d.mean()), float(d.max()), int(covered.sum())


def _depth(view) -> np.ndarray:
    """The depth buffer of the view's last frame, row 0 on top."""
    w, h = view.size
    arr = vtkFloatArray()
    view.window.GetZbufferData(0, 0, w - 1, h - 1, arr)
    return vtk_to_numpy(arr).reshape(h, w)[::-1].astype(np.float64)


@dataclass
class DetailChoice:
    """The chosen level and the evidence: one row per level tried."""
    name: str
    level: int
    reference: int
    rows: list = field(default_factory=list)   # dicts: level, faces, mean, max, seconds, ok
    reason: str = ""


def choose_level(name: str, state: ShadingState, size: tuple[int, int] = (400, 300), *,
                 levels: Sequence[int] | None = None, reference: int | None = None,
                 mean_tol: float = MEAN_TOL, max_tol: float = MAX_TOL, all_levels: bool = False,
                 progress: Callable[..., object] | None = None) -> DetailChoice:
    """Pick the coarsest level of surface `name` whose picture matches a finer reference.

    `state` fixes the view (camera mode, light, material); all levels share the
    reference's model matrix, so only the tessellation changes between pictures.
    `all_levels=True` renders every level (for charts) instead of stopping at the first.
    """
    ladder, ref_level = LADDERS[name]
    levels = list(levels or ladder)
    reference = int(reference or ref_level)
    make = mesher(name)
    ref_mesh = make(reference)
    w, h = int(size[0]), int(size[1])
    model = model_matrix_for(np.asarray(ref_mesh.points), state.camera, w / h)
    choice = DetailChoice(name, levels[-1], reference)
    view = HeadlessView(state, (w, h), transparent=True)
    try:
        view.scene.set_model_override(model)
        view.scene.set_mesh(ref_mesh)
        ref_img = view.grab()
        ref_depth = _depth(view)
        for i, level in enumerate(levels):
            mesh = make(level)
            t = time.perf_counter()
            view.scene.set_mesh(mesh)
            img = view.grab()
            seconds = time.perf_counter() - t
            mean, worst, px = interior_error(img, ref_img, depth_a=_depth(view), depth_b=ref_depth)
            ok = mean <= mean_tol and worst <= max_tol
            choice.rows.append({"level": int(level), "faces": mesh.n_faces, "mean": mean,
                                "max": worst, "pixels": px, "seconds": seconds, "ok": ok})
            if progress is not None:
                progress(i + 1, len(levels))
            if ok and choice.reason == "":
                choice.level = int(level)
                choice.reason = (f"level {level} ({mesh.n_faces} triangles) is the coarsest whose "
                                 f"interior pixels differ from level {reference} by mean "
                                 f"{mean * 255:.2f}/255 <= {mean_tol * 255:.0f}/255 and max "
                                 f"{worst * 255:.1f}/255 <= {max_tol * 255:.0f}/255 at {w}x{h}")
                if not all_levels:
                    break
        if choice.reason == "":
            last = choice.rows[-1]
            choice.reason = (f"no level up to {levels[-1]} meets the bound (finest: mean "
                             f"{last['mean'] * 255:.2f}/255, max {last['max'] * 255:.1f}/255): "
                             f"using level {levels[-1]}")
    finally:
        view.close()
    return choice
