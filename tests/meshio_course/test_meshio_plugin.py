"""The meshio plugin: no cell is lost without a word (refused, or fanned on request), and the
README's section runs as written."""
from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

meshio = pytest.importorskip("meshio")
import meshio_course  # noqa: E402
import meshio_course.meshio_plugin  # noqa: E402,F401  (registers the format)

README = Path(__file__).resolve().parents[2] / "README.md"
POINTS = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [2, 0, 0]], float)


def _mixed():
    return meshio.Mesh(POINTS, [("quad", np.array([[0, 1, 2, 3]])), ("triangle", np.array([[1, 4, 2]]))])


def test_a_mixed_mesh_is_refused_with_the_count_of_cells_that_are_not_triangles(tmp_path):
    with pytest.raises(ValueError, match=r"^1 of 2 cells are not triangles \(1 quad\).*triangulate=True"):
        meshio.write(tmp_path / "m.course", _mixed(), file_format="course")
    assert list(tmp_path.iterdir()) == []


def test_triangulate_fans_the_quads_and_keeps_every_cell(tmp_path):
    meshio.write(tmp_path / "m.course", _mixed(), file_format="course", triangulate=True)
    back = meshio_course.read(tmp_path / "m.course")
    np.testing.assert_array_equal(back.faces, [[0, 1, 2], [0, 2, 3], [1, 4, 2]])


def test_cells_that_are_not_faces_are_refused_even_with_triangulate(tmp_path):
    mesh = meshio.Mesh(POINTS, [("line", np.array([[0, 1], [1, 2]])), ("triangle", np.array([[1, 4, 2]]))])
    with pytest.raises(ValueError, match=r"^2 of 3 cells are not triangles \(2 line\).*not faces"):
        meshio.write(tmp_path / "m.course", mesh, file_format="course", triangulate=True)


def test_the_readme_section_runs(tmp_path, monkeypatch):
    text = README.read_text(encoding="utf-8")
    section = text.split("## The meshio plugin", 1)[1].split("\n## ", 1)[0]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    monkeypatch.chdir(tmp_path)
    namespace: dict = {}
    exec(compile(code, "README.md", "exec"), namespace)
    assert meshio_course.read(tmp_path / "teapot_copy.course").n_faces == 1024
    assert meshio_course.read(tmp_path / "mixed.course").n_faces == 3
