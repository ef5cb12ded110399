"""What the course reader's tests share: `tokenizer`, which runs a test through both engines."""
from __future__ import annotations

import pytest


@pytest.fixture(params=["numpy", "compiled"])
def tokenizer(request, monkeypatch):
    """The test runs through both engines: the NumPy one (small files, and Python without numba;
    forced here for every size) and the compiled one (large files; forced here by a negative size
    threshold). A test module takes it for all its tests with `pytestmark`."""
    from meshio_course.course import stream
    monkeypatch.setattr(stream, "SMALL_FILE", -1 if request.param == "compiled" else 1 << 62)
    return request.param
