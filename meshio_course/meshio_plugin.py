"""The course format as a meshio plugin: `import meshio_course.meshio_plugin` registers it.

    import meshio, meshio_course.meshio_plugin
    mesh = meshio.read("teapot.course", file_format="course")
    meshio.write("out.course", mesh, file_format="course")
    meshio.write("out.course", mixed, file_format="course", triangulate=True)   # quads fanned

The course format stores triangles only: a mesh with other cells is refused with one line
counting them, unless `triangulate=True` fans its quads and polygons into triangles (cells
that are not faces, such as lines or tetrahedra, are refused either way).  No cell is ever
dropped silently.  Needs the `meshio` extra (`pip install 'shading-lab[meshio]'`).
"""
from __future__ import annotations

import os

import meshio
import numpy as np

from .course import read, write
from .mesh import CourseMesh

__all__ = ["read_meshio", "write_meshio"]

# meshio's cell types of flat faces, which `triangulate=True` fans into triangles
_POLYGONS = ("quad", "polygon")


def read_meshio(filename: str | os.PathLike[str]) -> meshio.Mesh:
    """A course file as a meshio.Mesh: one triangle block, the normals as point data "Normals"."""
    mesh = read(filename)
    return meshio.Mesh(np.asarray(mesh.points), [("triangle", np.asarray(mesh.faces))],
                       point_data={"Normals": np.asarray(mesh.normals)})


def _fan(cells: np.ndarray) -> np.ndarray:
    """Each row (a convex polygon's corners in order) as triangles (0, i, i + 1)."""
    k = cells.shape[1]
    return np.concatenate([cells[:, [0, i, i + 1]] for i in range(1, k - 1)])


def _faces(mesh: meshio.Mesh, triangulate: bool) -> np.ndarray:
    """The mesh's triangles, in cell order; ValueError (one line) for cells that would be lost."""
    other: dict[str, int] = {}
    for block in mesh.cells:
        if block.type != "triangle" and not (triangulate and block.type in _POLYGONS):
            other[block.type] = other.get(block.type, 0) + len(block.data)
    if other:
        total = sum(len(block.data) for block in mesh.cells)
        what = ", ".join(f"{n} {kind}" for kind, n in other.items())
        hint = ("; the course format stores triangles only: pass triangulate=True to fan quads and polygons"
                if not triangulate and set(other) <= set(_POLYGONS) else
                "; the course format stores triangles only, and these are not faces")
        raise ValueError(f"{sum(other.values())} of {total} cells are not triangles ({what}){hint}")
    blocks = [np.asarray(b.data) if b.type == "triangle" else _fan(np.asarray(b.data)) for b in mesh.cells]
    if not blocks:
        raise ValueError("the course format stores triangles only; this mesh has none")
    return np.concatenate(blocks)


def write_meshio(filename: str | os.PathLike[str], mesh: meshio.Mesh, triangulate: bool = False) -> None:
    """Write a meshio.Mesh as a course file (atomically): its triangles, and with
    `triangulate=True` its quads and polygons fanned; given point normals are kept."""
    faces = _faces(mesh, triangulate)
    normals = None
    for key in ("Normals", "normals", "obj:vn"):
        if key in mesh.point_data and np.shape(mesh.point_data[key]) == np.shape(mesh.points):
            normals = mesh.point_data[key]
            break
    write(filename, CourseMesh(mesh.points[:, :3], faces, normals))


meshio.register_format("course", [".course"], read_meshio, {"course": write_meshio})
