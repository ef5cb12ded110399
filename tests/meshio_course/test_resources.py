"""The bundled data: the teapot under its .course name and under the course's .obj name."""
from __future__ import annotations

import meshio_course
from meshio_course.resources import BUNDLED, TEAPOT, TEAPOT_OBJ, TEAPOT_PATCHES


def test_the_teapot_is_a_course_file_and_its_obj_name_the_same_bytes():
    assert TEAPOT.name == "teapot.course" and TEAPOT_OBJ.name == "teapot.obj"
    assert TEAPOT.read_bytes() == TEAPOT_OBJ.read_bytes()      # `make teapot` writes both
    mesh = meshio_course.read(TEAPOT)
    assert (mesh.n_points, mesh.n_faces) == (529, 1024)
    assert meshio_course.convert.sniff(TEAPOT_OBJ) == "course"


def test_every_bundled_file_is_listed_and_exists():
    assert [path for path, *_ in BUNDLED] == [TEAPOT, TEAPOT_OBJ, TEAPOT_PATCHES]
    assert all(path.is_file() for path, *_ in BUNDLED)
