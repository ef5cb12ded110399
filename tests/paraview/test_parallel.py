"""The plugin under MPI: `mpiexec -n 2 pvbatch` reads a large teapot in pieces, one per rank,
whose union is the mesh (every face exactly once: the counts and a checksum of the sorted
triangles; each rank holds only the points its faces use, with `read`'s coordinates and
normals), and the picture composited from the ranks equals the serial one.

Threshold for the pictures: at most 0.1% of the pixels differ, none by more than 2/255 (sort-
last compositing picks, per pixel, the nearest fragment of any rank: where two ranks'
triangles meet at a shared edge the rasteriser's tie may fall to either; measured: 2 pixels
of 120000 differ by 1/255).
"""
from __future__ import annotations

import hashlib

import numpy as np
import pytest
from PIL import Image

import meshio_course as mc
from meshio_course.teapot import build_teapot
from shading_lab.paraview import SCRIPT
from tests.helpers import save_failure

from .conftest import SCRIPTS

RANKS = 2


@pytest.fixture(scope="module")
def big(tmp_path_factory):
    path = tmp_path_factory.mktemp("big") / "teapot.obj"
    mc.write(path, build_teapot(64))          # 262k faces, 12 MB: streamed, in pieces
    return path


def _checksum(triangles) -> str:
    rows = np.sort(np.asarray(triangles, dtype=np.int64), axis=1)
    rows = rows[np.lexsort(rows.T[::-1])]
    return hashlib.sha256(rows.tobytes()).hexdigest()


def test_two_ranks_read_pieces_whose_union_is_the_mesh(paraview, tmp_path, big):
    out = tmp_path / "pieces.npz"
    r = paraview.run("pvbatch", SCRIPTS / "pieces_dump.py", paraview.loader, out, big, ranks=RANKS)
    assert r.returncode == 0, r.stderr[-3000:]
    data = np.load(out)
    assert int(data["ranks"]) == RANKS
    mesh = mc.read(big)
    triangles, cells = [], []
    for rank in range(RANKS):
        ids, faces = data[f"{rank}_point_ids"], data[f"{rank}_faces"]
        assert 0 < faces.shape[0] < mesh.n_faces and ids.shape[0] < mesh.n_points
        assert np.array_equal(np.unique(faces), np.arange(ids.shape[0]))    # only points it uses
        np.testing.assert_array_equal(data[f"{rank}_points"], mesh.points[ids])
        np.testing.assert_array_equal(data[f"{rank}_normals"], mesh.normals[ids])
        triangles.append(ids[faces])
        cells.append(data[f"{rank}_cell_ids"])
    triangles = np.concatenate(triangles)
    assert triangles.shape[0] == mesh.n_faces
    assert _checksum(triangles) == _checksum(mesh.faces)
    np.testing.assert_array_equal(np.sort(np.concatenate(cells)), np.arange(mesh.n_faces))
    np.testing.assert_array_equal(triangles[np.argsort(np.concatenate(cells))], mesh.faces)


def test_the_composited_picture_equals_the_serial_one(paraview, tmp_path, big):
    pictures = []
    for ranks in (1, RANKS):
        out = tmp_path / f"ranks{ranks}.png"
        r = paraview.run("pvbatch", SCRIPT, big, "-o", out, "--size", "400x300", ranks=ranks)
        assert r.returncode == 0, r.stderr[-3000:]
        pictures.append(np.asarray(Image.open(out).convert("RGB")).astype(int))
    serial, parallel = pictures
    d = np.abs(serial - parallel).max(axis=2)
    if not (np.count_nonzero(d) <= 0.001 * d.size and d.max() <= 2):
        folder = save_failure("paraview_parallel", parallel.astype(np.uint8), serial.astype(np.uint8))
        raise AssertionError(f"{np.count_nonzero(d)} pixels differ, by up to {d.max()}/255; images in {folder}")
    assert (serial != serial[0, 0]).any(axis=2).mean() > 0.2          # the teapot is in the picture
