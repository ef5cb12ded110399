"""The fuzz target, run in a child process: reads paths on stdin, one per line, and answers one
line per path on stdout: `read`, `clean` (a MeshFileError) or `other <Exception>: text`.

A read that succeeds is checked too: finite points, faces in range, normals of unit length (to
UNIT_TOLERANCE, as the readers keep given ones), and normals recomputed with one of the four
weightings (the line's second word) finite and of unit length to 1e-12.  A crash or a hang shows
as no answer: the supervisor counts it.
"""
from __future__ import annotations

import sys

import numpy as np

from meshio_course import MeshFileError, load_any
from meshio_course.mesh import UNIT_TOLERANCE
from meshio_course.normals import WEIGHTINGS, vertex_normals
from meshio_course.normals import warm_up as warm_normals


def check(mesh, weighting: str) -> None:
    """Raise AssertionError for a mesh no reader may return."""
    p, f, n = mesh.points, mesh.faces, mesh.normals
    assert np.isfinite(p).all(), "a non-finite point was accepted"
    assert f.size == 0 or (f.min() >= 0 and f.max() < len(p)), "a face index out of range"
    # given normals within UNIT_TOLERANCE of unit length are kept as the file has them
    for normals, tol in ((n, UNIT_TOLERANCE * (1 + 1e-9)), (vertex_normals(p, f, weighting), 1e-12)):
        assert np.isfinite(normals).all(), "non-finite normals"
        length = np.linalg.norm(normals, axis=1)
        assert length.size == 0 or np.abs(length - 1).max() <= tol, "normals not unit length"


def answer(path: str, weighting: str) -> str:
    try:
        mesh = load_any(path)
        check(mesh, weighting)
    except MeshFileError:
        return "clean"
    except Exception as e:  # noqa: BLE001 -- every other exception is what the soak counts
        text = " ".join(str(e).split())[:160]
        return f"other {type(e).__name__}: {text}"
    return "read"


def warm_up() -> None:
    """Load every compiled kernel before the first case (a first compile is no hang)."""
    import tempfile
    warm_normals()
    with tempfile.NamedTemporaryFile(suffix=".txt") as f:
        f.write(b"4 1\n" + b"0 0 0\n" * 4 + b"0 1 2\n" + b"# padding\n" * 120_000)
        f.flush()
        answer(f.name, "angle")


def main() -> int:
    warm_up()
    sys.stdout.write("ready\n")
    sys.stdout.flush()
    for line in sys.stdin:
        path, _, weighting = line.rstrip("\n").partition("\t")
        sys.stdout.write(answer(path, weighting if weighting in WEIGHTINGS else "angle") + "\n")
        sys.stdout.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main())
