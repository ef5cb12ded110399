"""Fixtures of the render layer's tests."""
from __future__ import annotations

import pytest

from meshio_course.teapot import tessellate_teapot


@pytest.fixture(scope="module")
def big_teapot():
    from meshio_course.normals import vertex_normals
    points, faces, _ = tessellate_teapot(48)          # 147k triangles
    return points, faces, vertex_normals(points, faces, "angle")

