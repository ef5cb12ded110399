"""The course format as a meshio plugin: `import meshio_course.meshio_plugin` registers it.

    import meshio, meshio_course.meshio_plugin
    mesh = meshio.read("teapot.obj", file_format="course")
    meshio.write("out.course", mesh, file_format="course")

Needs the `meshio` extra (`pip install 'shading-lab[meshio]'`).
"""
from __future__ import annotations

import os

import meshio
import numpy as np

from .course import read, write
from .mesh import CourseMesh

__all__ = ["read_meshio", "write_meshio"]


def read_meshio(filename: str | os.PathLike[str]) -> meshio.Mesh:
    mesh = read(filename)
    return meshio.Mesh(np.asarray(mesh.points), [("triangle", np.asarray(mesh.faces))],
                       point_data={"Normals": np.asarray(mesh.normals)})


def write_meshio(filename: str | os.PathLike[str], mesh: meshio.Mesh) -> None:
    faces = [c.data for c in mesh.cells if c.type == "triangle"]
    if not faces:
        raise ValueError("the course format stores triangles only; this mesh has none")
    normals = None
    for key in ("Normals", "normals", "obj:vn"):
        if key in mesh.point_data and np.shape(mesh.point_data[key]) == np.shape(mesh.points):
            normals = mesh.point_data[key]
            break
    write(filename, CourseMesh(mesh.points[:, :3], np.concatenate(faces), normals))


meshio.register_format("course", [".course"], read_meshio, {"course": write_meshio})
