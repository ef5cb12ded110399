"""The course teapot: Newell's patches in the course's frame, written as `resources/teapot.obj`.

    python -m meshio_course.teapot [PATCHES] OUTPUT [--steps 4]

The patches are tessellated by `bezier.tessellate` (u fastest, welded, wound outward);
coordinates are mapped into the course's frame (y up) and vertex normals use angle
weights, as the course's own file was made.
"""
from __future__ import annotations

import argparse
import os
import sys

import numpy as np

from . import bezier
from .course import write
from .mesh import CourseMesh
from .normals import vertex_normals
from .resources import TEAPOT_PATCHES

__all__ = ["COURSE_SCALE", "COURSE_OFFSET", "COURSE_ROTATION", "to_course_frame",
           "tessellate_teapot", "build_teapot", "main"]

COURSE_SCALE = 28.42557
COURSE_OFFSET = np.array([0.83082, -39.87568, -1.10804])
# (x, y, z) -> (x, z, -y): z-up patch space to the course's y-up frame
COURSE_ROTATION = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]])


def to_course_frame(p: np.ndarray) -> np.ndarray:
    """Map patch-space points (z up) into the course teapot's coordinates."""
    return COURSE_SCALE * (np.asarray(p) @ COURSE_ROTATION.T) + COURSE_OFFSET


def tessellate_teapot(steps: int = 4, path: str | os.PathLike[str] = TEAPOT_PATCHES,
                      ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(points, faces, exact) of the welded tessellation in course coordinates.

    `exact` holds dS/dv x dS/du at each point (course frame, not normalised; zero at
    the collapsed rows), for checks against mesh normals.
    """
    control, patches = bezier.read_patches(path)
    points, faces, exact, _ = bezier.tessellate(control, patches, steps)
    return to_course_frame(points), faces, exact @ COURSE_ROTATION.T


def build_teapot(steps: int = 4, path: str | os.PathLike[str] = TEAPOT_PATCHES) -> CourseMesh:
    """The course teapot as a CourseMesh with angle-weighted vertex normals."""
    points, faces, _ = tessellate_teapot(steps, path)
    normals = vertex_normals(points, faces, "angle")
    # components that are zero by symmetry come out as rounding noise (1e-16): write 0
    normals[np.abs(normals) < 1e-12] = 0.0
    return CourseMesh(points, faces, normals)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m meshio_course.teapot", description=__doc__.split("\n")[0])
    ap.add_argument("patches", nargs="?", default=str(TEAPOT_PATCHES))
    ap.add_argument("output")
    ap.add_argument("--steps", type=int, default=4, help="samples per patch side minus one (default 4)")
    args = ap.parse_args(argv)
    mesh = build_teapot(args.steps, args.patches)
    write(args.output, mesh)
    print(f"{args.output}: {mesh.n_points} points, {mesh.n_faces} faces")
    return 0


if __name__ == "__main__":
    sys.exit(main())
