"""meshio_course.formats.obj: the faces' indices, as OBJ counts them (from 1, or back from -1)."""
from __future__ import annotations

import pytest

from meshio_course.convert import load_any
from meshio_course.formats.obj import ObjError

VERTICES = "v 0 0 0\nv 1 0 0\nv 0 1 0\n"


@pytest.mark.parametrize("face, shown", [
    ("f 0 1 2", "vertex index 0 out of range: expected 1..3"),           # OBJ has no vertex 0
    ("f 1 2 4", "vertex index 4 out of range: expected 1..3"),
    ("f 1 2 99999999999999999999999999", r"vertex index 2\^53 or more in size out of range"),
])
def test_a_bad_vertex_index_is_named_as_the_file_has_it(tmp_path, face, shown):
    # index 0 was reported as "-1 out of range: expected 0..2", a huge one as 9007199254740992
    path = tmp_path / "m.obj"
    path.write_text(VERTICES + face + "\n")
    with pytest.raises(ObjError, match=shown) as e:
        load_any(path)
    assert e.value.line == 4 and str(e.value).count("OBJ: face 0:") == 1


@pytest.mark.parametrize("face", ["f 1 2 3", "f -3 -2 -1", "f 1//1 2//1 3//1"])
def test_indices_from_one_or_back_from_minus_one_read_the_same_face(tmp_path, face):
    path = tmp_path / "m.obj"
    path.write_text(VERTICES + "vn 0 0 1\n" + face + "\n")
    assert load_any(path).faces.tolist() == [[0, 1, 2]]
