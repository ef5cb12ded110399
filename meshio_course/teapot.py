"""The course teapot: tessellate Newell's Bezier patches into `resources/teapot.obj`.

    python -m meshio_course.teapot resources/newell_teapot.txt resources/teapot.obj [--steps 4]

Each patch is sampled at u, v in {0, 1/steps, ..., 1}, points emitted patch by patch
with u varying fastest; a point that an earlier patch (or row) already emitted keeps
its index.  Coordinates are mapped into the course's frame (y up), triangles are wound
so their normals point out of the teapot (dS/dv x dS/du), and vertex normals use angle
weights, as the course's own file was made.
"""
from __future__ import annotations

import argparse
import sys

import numpy as np

from .bezier import TEAPOT_PATCHES, evaluate, read_patches
from .mesh import CourseMesh, weld

__all__ = ["COURSE_SCALE", "COURSE_OFFSET", "to_course_frame", "tessellate_teapot", "main"]

COURSE_SCALE = 28.42557
COURSE_OFFSET = np.array([0.83082, -39.87568, -1.10804])
# (x, y, z) -> (x, z, -y): z-up patch space to the course's y-up frame
COURSE_ROTATION = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])


def to_course_frame(p: np.ndarray) -> np.ndarray:
    """Map patch-space points (z up) into the course teapot's coordinates."""
    return COURSE_SCALE * (np.asarray(p) @ COURSE_ROTATION.T) + COURSE_OFFSET


def tessellate_teapot(steps: int = 4, path=TEAPOT_PATCHES, weld_tol: float = 1e-9):
    """Return (points, faces, exact) for the welded tessellation in course coordinates.

    `exact` holds dS/dv x dS/du at each emitted sample (course frame, not normalised;
    zero at the collapsed rows), for checks against mesh normals.
    """
    if steps < 1:
        raise ValueError(f"steps must be >= 1, got {steps}")
    control, patches = read_patches(path)
    t = np.linspace(0.0, 1.0, steps + 1)
    vv, uu = np.meshgrid(t, t, indexing="ij")           # u varies fastest
    uc = (t[:-1] + t[1:]) / 2
    vc, ucg = np.meshgrid(uc, uc, indexing="ij")
    samples, exact, centre_normals = [], [], []
    for patch in patches:
        s, su, sv = evaluate(control[patch], uu.ravel(), vv.ravel())
        samples.append(s)
        exact.append(np.cross(sv, su))
        _, su_c, sv_c = evaluate(control[patch], ucg.ravel(), vc.ravel())
        centre_normals.append(np.cross(sv_c, su_c))
    samples = np.concatenate(samples)
    exact = np.concatenate(exact)
    # equal points (to weld_tol of the model size) share the first-emitted index
    first, ids = weld(samples, weld_tol)
    pts = samples[first]
    per_patch = (steps + 1) ** 2
    faces = []
    for k in range(len(patches)):
        grid = ids[k * per_patch:(k + 1) * per_patch].reshape(steps + 1, steps + 1)  # [v, u]
        a, b = grid[:-1, :-1], grid[:-1, 1:]             # (v, u), (v, u+1)
        c, d = grid[1:, 1:], grid[1:, :-1]               # (v+1, u+1), (v+1, u)
        # the two triangles of each cell side by side, cells in emission order
        tri = np.stack([np.stack([c, d, a], -1), np.stack([a, b, c], -1)], 2).reshape(-1, 3)
        # wind outward: compare with dS/dv x dS/du at the cell centres
        e = np.cross(pts[tri[:, 1]] - pts[tri[:, 0]], pts[tri[:, 2]] - pts[tri[:, 0]])
        cell_e = e[0::2] + e[1::2]
        if np.sum(np.einsum("ij,ij->i", cell_e, centre_normals[k])) < 0:
            tri = tri[:, ::-1]
        faces.append(tri)
    ex = exact[first] @ COURSE_ROTATION.T
    return to_course_frame(pts), np.concatenate(faces), ex


def build_teapot(steps: int = 4, path=TEAPOT_PATCHES) -> CourseMesh:
    """The course teapot as a CourseMesh with angle-weighted vertex normals."""
    from .normals import vertex_normals
    points, faces, _ = tessellate_teapot(steps, path)
    normals = vertex_normals(points, faces, "angle")
    # components that are zero by symmetry come out as rounding noise (1e-16): write 0
    normals[np.abs(normals) < 1e-12] = 0.0
    return CourseMesh(points, faces, normals)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m meshio_course.teapot", description=__doc__.split("\n")[0])
    ap.add_argument("patches", nargs="?", default=str(TEAPOT_PATCHES))
    ap.add_argument("output")
    ap.add_argument("--steps", type=int, default=4, help="samples per patch side minus one (default 4)")
    args = ap.parse_args(argv)
    from .format import write
    mesh = build_teapot(args.steps, args.patches)
    write(args.output, mesh)
    print(f"{args.output}: {mesh.n_points} points, {mesh.n_faces} faces")
    return 0


if __name__ == "__main__":
    sys.exit(main())
