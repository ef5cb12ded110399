"""What the command-line tests share: `big_course`, a course file big enough to take a while."""
from __future__ import annotations

import numpy as np
import pytest

import meshio_course
from meshio_course.mesh import CourseMesh


@pytest.fixture(scope="session")
def big_course(tmp_path_factory):
    """A 250,000-point grid surface in the course format (about 25 MB)."""
    n = 500
    u, v = np.meshgrid(np.linspace(0, 1, n), np.linspace(0, 1, n), indexing="ij")
    points = np.column_stack([u.ravel(), v.ravel(), (np.sin(7 * u) * np.cos(5 * v)).ravel()])
    i = (np.arange(n - 1)[:, None] * n + np.arange(n - 1)[None, :]).ravel()
    faces = np.concatenate([np.column_stack([i, i + n, i + 1]), np.column_stack([i + 1, i + n, i + n + 1])])
    path = tmp_path_factory.mktemp("big") / "grid.course"
    meshio_course.write(path, CourseMesh(points, faces))
    return path
