"""The plugin under MPI: `mpiexec -n 2 pvbatch` reads a large teapot (with normals, without,
and spread over lines with comments, CR LF and 1-based indices) in pieces, one per rank, each
rank reading less than 0.6 of the file's bytes (/proc/self/io), whose union is the mesh (every
face exactly once: the counts and a checksum of the sorted triangles; each rank holds only
the points its faces use, with `read`'s coordinates and normals: given ones bit for bit,
computed ones as the NumPy normals of the whole mesh in ParaView's Python, bit for bit), each
rank tokenizes with the compiled engine where numba is importable in ParaView's Python (Debian's
python3-numba, which `make test-paraview` installs), and the picture composited from the ranks
equals the serial one.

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
from meshio_course.course.stream import SMALL_FILE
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


@pytest.fixture(scope="module")
def files(tmp_path_factory, big):
    """The teapot with normals, without, and spread: one token per line, comments between and
    glued to the tokens, CR LF line ends, 1-based indices, without normals."""
    folder = tmp_path_factory.mktemp("files")
    mesh = build_teapot(40)
    mc.write(folder / "no_normals.obj", mesh, normals=False)
    rows = [f"{mesh.n_points}\r\n# the header, spread\r\n{mesh.n_faces} // m\r\n"]
    rows += [f"{float(x)!r}\r\n" for x in mesh.points.reshape(-1)]
    rows += [f"{i + 1}#c\r\n" for i in mesh.faces.reshape(-1)]
    (folder / "spread.obj").write_text("".join(rows), newline="")
    return [big, folder / "no_normals.obj", folder / "spread.obj"]


def _checksum(triangles) -> str:
    rows = np.sort(np.asarray(triangles, dtype=np.int64), axis=1)
    rows = rows[np.lexsort(rows.T[::-1])]
    return hashlib.sha256(rows.tobytes()).hexdigest()


def _pieces(paraview, tmp_path, paths, ranks):
    out = tmp_path / f"pieces{ranks}.npz"
    r = paraview.run("pvbatch", SCRIPTS / "pieces_dump.py", paraview.loader, out, *paths, ranks=ranks)
    assert r.returncode == 0, r.stderr[-3000:]
    data = np.load(out)
    assert int(data["ranks"]) == ranks
    return data


@pytest.fixture(scope="module")
def read(paraview, tmp_path_factory, files):
    """The pieces of the files on 2 ranks, and the file without normals on 1 rank."""
    folder = tmp_path_factory.mktemp("pieces")
    return _pieces(paraview, folder, files, RANKS), _pieces(paraview, folder, files[1:2], 1)


def test_every_rank_tokenizes_with_the_compiled_engine_where_numba_is_there(read, files):
    data, serial = read
    if not bool(data["numba"]):
        pytest.skip("numba is not importable in ParaView's Python: install Debian's python3-numba "
                    "(make test-paraview does, as root)")
    for i, path in enumerate(files):
        if path.stat().st_size <= SMALL_FILE:
            continue
        for rank in range(RANKS):
            numpy_scans, compiled_scans = data[f"{i}_{rank}_scans"].tolist()
            assert numpy_scans == 0 and compiled_scans > 0, (path.name, rank, numpy_scans, compiled_scans)
    numpy_scans, compiled_scans = serial["0_0_scans"].tolist()           # 1 rank: `read`
    assert numpy_scans == 0 and compiled_scans > 0, (numpy_scans, compiled_scans)


def test_two_ranks_read_their_share_of_the_bytes_into_pieces_whose_union_is_the_mesh(read, files):
    data, serial = read
    for i, path in enumerate(files):
        mesh = mc.read(path)
        size = path.stat().st_size
        triangles, cells = [], []
        for rank in range(RANKS):
            key = f"{i}_{rank}"
            ids, faces = data[f"{key}_point_ids"], data[f"{key}_faces"]
            assert 0 < faces.shape[0] < mesh.n_faces and ids.shape[0] < mesh.n_points
            assert np.array_equal(np.unique(faces), np.arange(ids.shape[0]))    # only points it uses
            np.testing.assert_array_equal(data[f"{key}_points"], mesh.points[ids])
            if mesh.normals_given:
                np.testing.assert_array_equal(data[f"{key}_normals"], mesh.normals[ids])
            else:       # computed: the NumPy normals of the whole mesh in ParaView's Python, bit for bit
                np.testing.assert_allclose(data[f"{key}_normals"], mesh.normals[ids], rtol=0, atol=1e-12)
                if i == 1:
                    np.testing.assert_array_equal(data[f"{key}_normals"], serial["0_0_numpy_normals"][ids])
            assert data[f"{key}_rchar"] < 0.6 * size, (path.name, rank, int(data[f"{key}_rchar"]), size)
            triangles.append(ids[faces])
            cells.append(data[f"{key}_cell_ids"])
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
