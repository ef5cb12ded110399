"""Course files for the readers' tests: good ones that reach each warning, and a bad corpus with
one file for each error the reader names (the cases of test_format.py, as files on disk), for
the piece reader and the ParaView plugin to be held to `meshio_course.read`."""
from __future__ import annotations

from pathlib import Path

import numpy as np

TETRA_POINTS = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)
TETRA_FACES = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])


def tetra_text(base=0, normals=True, sep="\n"):
    """A tetrahedron in the course format: `base`-based indices, with or without normals."""
    rows = ["4 4"] + [" ".join(f"{x:g}" for x in p) for p in TETRA_POINTS]
    if normals:
        n = TETRA_POINTS - 0.25
        n /= np.linalg.norm(n, axis=1)[:, None]
        rows += [" ".join(f"{x:.9g}" for x in r) for r in n]
    rows += [" ".join(str(i + base) for i in f) for f in TETRA_FACES]
    return sep.join(rows) + "\n"


def _broken_normals():
    rows = tetra_text(normals=False).split("\n")
    return "\n".join(rows[:5] + ["0 0 -5", "0 0 0", "nan 0 1", "1e999 1 1"] + rows[5:])


GOOD = {
    "tetra": tetra_text(),
    "one_based": tetra_text(base=1),
    "no_normals": tetra_text(normals=False),
    "broken_normals": _broken_normals(),
    "unclear_base": "4 1\n" + "0 0 0\n1 0 0\n0 1 0\n0 0 1\n" + "1 2 3\n",
    "repeated_index": "3 2\n0 0 0\n1 0 0\n0 1 0\n0 1 2\n0 0 1\n",
    "comments_crlf_bom": "\ufeff# a course file\r\n// the lecture's comment style\r\n"
                         + tetra_text().replace("\n", "\r\n").replace("4 4", "4 4   // n m", 1),
}

BAD = {
    "empty": "",
    "blank": "   \n\n",
    "negative_header": "-1 2\n0 0 0\n",
    "fraction_header": "2.5 1\n0 0 0\n",
    "word_in_header": "3 x\n0 0 0\n",
    "too_few": tetra_text(normals=False).rsplit("\n", 2)[0] + "\n",
    "extra": tetra_text() + "7 8\n",
    "ambiguous_count": "\n".join(tetra_text().split("\n")[:8] + tetra_text().split("\n")[9:]),
    "word": tetra_text().replace("0 1 0\n", "0 abc 0\n", 1),
    "nan_coordinate": tetra_text().replace("1 0 0\n", "1 nan 0\n", 1),
    "infinite_coordinate": tetra_text().replace("1 0 0\n", "1 1e400 0\n", 1),
    "fraction_index": tetra_text().replace("0 1 3\n", "0 1.5 3\n", 1),
    "float_index": tetra_text().replace("0 1 3\n", "0 1.0 3\n", 1),
    "index_out_of_range": tetra_text().replace("1 2 3\n", "1 2 9\n"),
    "wavefront": "# Blender\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n",
    "binary": bytes(range(256)) * 8,
    "png": b"\x89PNG\r\n\x1a\n" + bytes(100),
    "nul_after_header": b"4 4\n\x00\x01\x02garbage",
}


def write_all(folder: Path, files: dict) -> dict[str, Path]:
    """Write `files` (name -> text or bytes) as NAME.obj under `folder`; returns name -> path."""
    folder.mkdir(parents=True, exist_ok=True)
    out = {}
    for name, content in files.items():
        path = folder / f"{name}.obj"
        path.write_bytes(content.encode() if isinstance(content, str) else content)
        out[name] = path
    return out
