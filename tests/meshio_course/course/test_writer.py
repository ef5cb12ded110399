"""meshio_course.course.writer: the text `write` puts in a file, compared with the course format
written out by hand (header, points, normals, 0-based faces), at a chosen precision, without
normals, in blocks of rows; read back to the same mesh; and a failed write leaves no file."""
from __future__ import annotations

import io

import numpy as np
import pytest

import meshio_course
from meshio_course.course.writer import format_rows, write
from meshio_course.mesh import CourseMesh

POINTS = np.array([[0.0, 0.0, 0.0], [1.5, 0.0, 0.0], [0.0, 2.0, -0.125], [1.0 / 3.0, 1e-7, 12345678.0]])
NORMALS = np.array([[0.0, 0.0, 1.0], [0.0, 0.0, 1.0], [0.6, 0.0, 0.8], [0.0, -1.0, 0.0]])
FACES = np.array([[0, 1, 2], [1, 3, 2]])
MESH = CourseMesh(POINTS, FACES, NORMALS)

BY_HAND = """4 2
0 0 0
1.5 0 0
0 2 -0.125
0.333333 1e-07 1.23457e+07
0 0 1
0 0 1
0.6 0 0.8
0 -1 0
0 1 2
1 3 2
"""


def test_the_file_is_the_course_format_written_by_hand(tmp_path):
    path = tmp_path / "m.course"
    write(path, MESH)
    assert path.read_bytes() == BY_HAND.encode("ascii")


def test_precision_and_no_normals(tmp_path):
    path = tmp_path / "m.course"
    write(path, MESH, precision=3, normals=False)
    lines = path.read_text(encoding="ascii").splitlines()
    assert lines == ["4 2", "0 0 0", "1.5 0 0", "0 2 -0.125", "0.333 1e-07 1.23e+07", "0 1 2", "1 3 2"]


def test_rows_go_out_in_blocks_with_the_same_text():
    whole, blocks = io.StringIO(), io.StringIO()
    format_rows(FACES, "%d", whole)
    format_rows(np.vstack([FACES] * 3), "%d", blocks, rows=2, prefix="f ")
    assert whole.getvalue() == "0 1 2\n1 3 2\n"
    assert blocks.getvalue() == "f 0 1 2\nf 1 3 2\n" * 3


def test_a_written_mesh_reads_back_to_the_same_arrays(tmp_path):
    path = tmp_path / "m.course"
    write(path, MESH, precision=17)
    back = meshio_course.read(path)
    np.testing.assert_array_equal(back.points, POINTS)
    np.testing.assert_array_equal(back.normals, NORMALS)
    np.testing.assert_array_equal(back.faces, FACES)
    assert back.index_base == 0


def test_a_failed_write_leaves_no_file_and_the_old_one_as_it_was(tmp_path):
    path = tmp_path / "m.course"
    path.write_text("old", encoding="ascii")
    with pytest.raises(ValueError):
        write(path, MESH, precision=-1)          # "%.-1g": fails after the header is written
    assert path.read_text(encoding="ascii") == "old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.course"]
