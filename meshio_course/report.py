"""The reports `course-mesh info` prints: the HW#21 box report and the `--check` validation.

`report_lines(mesh)`: four lines, `Center: (x, y, z)` and `Box length in x/y/z-direction: L`
({:.6g}); `report_dict(mesh)`: the same values and the counts; `check_mesh(mesh)`: counts,
index base, degenerate faces, unused vertices, boundary and non-manifold edges, and the
share of faces wound against the given normals (degenerate faces and edges as the normals
package counts them: `normals.face_status`, `normals.edge_census`); `problems(check)`: which of those figures
make `course-mesh info --check` fail (`PROBLEMS`); `winding_warning(check)`: the one line for
a winding that runs against the normals on most faces.

What counts as a problem is what changes the picture: faces wound against their given
normals (shaded inside out) and non-manifold edges (normals averaged across a fold).
Degenerate faces (a patch's pole), unused vertices and boundary edges (an open surface) are
reported but are no problem: the bundled teapot has degenerate faces and boundary edges.
"""
from __future__ import annotations

from collections.abc import Callable

import numpy as np

from .mesh import CourseMesh, bounding_box
from .normals import FACE_DEGENERATE, FACE_OK, FACE_REPEATED, edge_census, face_status

__all__ = ["report_lines", "report_dict", "check_mesh", "problems", "winding_warning", "PROBLEMS"]

# a check figure -> the words that name it as a problem, when it is above zero
PROBLEMS = {"faces_wound_against_normals": "faces wound against the given normals",
            "non_manifold_edges": "non-manifold edges"}
_STEPS = 4


def report_lines(mesh: CourseMesh) -> list[str]:
    """The HW#21 report: the box centre and its three lengths, formatted with {:.6g}."""
    center, lengths = bounding_box(mesh.points)
    g = "{:.6g}".format
    return [f"Center: ({g(center[0])}, {g(center[1])}, {g(center[2])})",
            f"Box length in x-direction: {g(lengths[0])}",
            f"Box length in y-direction: {g(lengths[1])}",
            f"Box length in z-direction: {g(lengths[2])}"]


def report_dict(mesh: CourseMesh) -> dict:
    center, lengths = bounding_box(mesh.points)
    return {"center": [float(x) for x in center], "lengths": [float(x) for x in lengths],
            "n_points": mesh.n_points, "n_faces": mesh.n_faces}


def check_mesh(mesh: CourseMesh, progress: Callable[[int, int], object] | None = None) -> dict:
    """Validation figures: counts, index base, degenerate faces, unused vertices,
    non-manifold edges and the share of faces wound against the given normals.
    progress: optional callable(steps_done, steps) after each of its steps."""
    def tick(done: int) -> None:
        if progress is not None:
            progress(done, _STEPS)

    p, f = np.asarray(mesh.points), np.asarray(mesh.faces)
    status = face_status(p, f)                # the normals' rule of a degenerate face, once
    repeated = status == FACE_REPEATED
    zero_area = status == FACE_DEGENERATE
    tick(1)
    used = np.zeros(mesh.n_points, bool)
    used[f.ravel()] = True
    tick(2)
    edges = edge_census(f, mesh.n_points)     # the normals' census (faces with a repeated index left out)
    tick(3)
    report: dict[str, int | float | bool | None] = {
              "n_points": mesh.n_points, "n_faces": mesh.n_faces, "index_base": mesh.index_base,
              "normals_given": mesh.normals_given,
              "faces_repeating_an_index": int(repeated.sum()), "zero_area_faces": int(zero_area.sum()),
              "unused_vertices": int((~used).sum()), "boundary_edges": edges.boundary_edges,
              "non_manifold_edges": edges.nonmanifold_edges}
    if mesh.normals_given and len(f):
        n = np.asarray(mesh.normals)
        cross = np.cross(p[f[:, 1]] - p[f[:, 0]], p[f[:, 2]] - p[f[:, 0]])
        corner = n[f[:, 0]] + n[f[:, 1]] + n[f[:, 2]]
        valid = status == FACE_OK
        against = np.einsum("ij,ij->i", cross, corner) < 0
        report["faces_wound_against_normals"] = float(against[valid].mean()) if valid.any() else 0.0
    else:
        report["faces_wound_against_normals"] = None
    tick(_STEPS)
    return report


def problems(check: dict) -> list[str]:
    """The problems that `check` (from `check_mesh`) shows, in words; empty when none."""
    return [words for key, words in PROBLEMS.items() if (check.get(key) or 0) > 0]


def winding_warning(check: dict) -> str | None:
    """A line for a winding that runs against the given normals on most faces, else None."""
    share = check.get("faces_wound_against_normals")
    if share is None or share <= 0.5:
        return None
    return (f"faces wound against normals: {100 * share:.1f}%: the winding (or the normals) "
            "looks flipped")
