"""The course reader plugin in ParaView's own Python (Debian's python3 and NumPy, and Debian's
python3-numba where installed, which `make test-paraview` does):
pvpython reads the bundled teapot, the reader tests' good files and a streamed teapot as
`meshio_course.read` does (the same points, faces and normals, the same warnings), gives the
bad corpus `read`'s one-line errors and nothing else, pulls nothing of the test environment
into ParaView's process, and the GUI opens a course file with it."""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import meshio_course as mc
from meshio_course.resources import TEAPOT
from meshio_course.teapot import build_teapot
from tests import corpus

from .conftest import SCRIPTS

ROOT = Path(__file__).resolve().parents[2]
PADDING = "# a comment line that makes the file large enough to be streamed\n" * 17000   # > 1 MB


def _read_in_paraview(paraview, tmp_path, paths):
    out = tmp_path / "read.npz"
    r = paraview.run("pvpython", SCRIPTS / "read_dump.py", paraview.loader, out, *paths)
    assert r.returncode == 0, r.stderr[-3000:]
    data = np.load(out)
    segments = r.stderr.split("=== end\n")[0].split("=== ")[1:]
    messages = {int(s.split("\n", 1)[0]): [ln for ln in s.split("\n", 1)[1].splitlines() if ln.strip()]
                for s in segments}
    return data, messages, json.loads(str(data["env"]))


@pytest.fixture(scope="module")
def good(tmp_path_factory):
    folder = tmp_path_factory.mktemp("good")
    paths = [Path(TEAPOT)] + list(corpus.write_all(folder, corpus.GOOD).values())
    mc.write(folder / "streamed.obj", build_teapot(24))                  # 1.6 MB: streamed
    mc.write(folder / "streamed_no_normals.obj", build_teapot(24), normals=False)
    return paths + [folder / "streamed.obj", folder / "streamed_no_normals.obj"]


def test_pvpython_reads_what_read_reads(paraview, tmp_path, good):
    data, messages, env = _read_in_paraview(paraview, tmp_path, good)
    assert "meshio_course.course.numpy_engine" in env["modules"]
    # the streamed files are above SMALL_FILE: the compiled engine reads them where numba is there
    assert ("meshio_course.course.compiled" in env["modules"]) == env["numba"]
    for i, path in enumerate(good):
        mesh = mc.read(path)
        assert data[f"{i}_n"].tolist() == [mesh.n_points, mesh.n_faces], path
        np.testing.assert_array_equal(data[f"{i}_points"], mesh.points)
        np.testing.assert_array_equal(data[f"{i}_faces"], mesh.faces)
        if mesh.normals_given and "broken" not in path.name:
            np.testing.assert_array_equal(data[f"{i}_normals"], mesh.normals)
        else:               # computed: NumPy's normals here, the compiled kernels' in the test
            np.testing.assert_allclose(data[f"{i}_normals"], mesh.normals, rtol=0, atol=1e-12)
        np.testing.assert_array_equal(data[f"{i}_point_ids"], np.arange(mesh.n_points))
        np.testing.assert_array_equal(data[f"{i}_cell_ids"], np.arange(mesh.n_faces))
        assert messages[i] == [f"{path}: {w}" for w in mesh.warnings], path


def test_nothing_of_the_test_environment_enters_paraviews_process(paraview, tmp_path):
    _, _, env = _read_in_paraview(paraview, tmp_path, [TEAPOT])
    assert not env["numpy"].startswith(sys.prefix), env["numpy"]
    assert "PySide6" not in env["modules"]
    if "numba" in env["modules"]:                    # ParaView's own (Debian's), not the venv's
        assert not env["modules"]["numba"].startswith((sys.prefix, str(ROOT / ".venv"))), env["modules"]["numba"]
    files = [f for f in env["modules"].values() if f]
    assert not [f for f in files if f.startswith((sys.prefix, str(ROOT / ".venv")))]
    ours = [f for name, f in env["modules"].items() if name.split(".")[0] == "meshio_course"]
    assert ours and all(f.startswith(str(ROOT / "meshio_course")) for f in ours)
    assert env["chosen"] == {str(TEAPOT): "CourseMeshReader"}


def test_the_bad_corpus_gives_reads_one_line_errors(paraview, tmp_path):
    files = dict(corpus.BAD)
    for name in ("word", "nan_coordinate", "fraction_index", "index_out_of_range", "too_few", "extra"):
        files[f"streamed_{name}"] = PADDING + corpus.BAD[name]        # through the NumPy tokenizer
    paths = list(corpus.write_all(tmp_path / "bad", files).values())
    data, messages, _ = _read_in_paraview(paraview, tmp_path, paths)
    for i, path in enumerate(paths):
        with pytest.raises(mc.CourseFormatError) as expected:
            mc.read(path)
        assert messages[i] == [str(expected.value)], path
        assert data[f"{i}_n"].tolist() == [0, 0]


def test_paraviews_own_reader_keeps_wavefront_obj(paraview, tmp_path):
    path = corpus.write_all(tmp_path, {"wavefront": corpus.BAD["wavefront"]})["wavefront"]
    _, _, env = _read_in_paraview(paraview, tmp_path, [path])
    assert env["chosen"] == {str(path): "objreader"}


def test_the_gui_opens_a_course_file_with_the_plugin(paraview, tmp_path):
    out = tmp_path / "gui.json"
    env = paraview.env()
    env.update(SL_LOADER=str(paraview.loader), SL_FILE=str(TEAPOT), SL_OUT=str(out),
               QT_QPA_PLATFORM="xcb", HOME=str(tmp_path))
    r = subprocess.run([paraview.paths["paraview"], f"--script={SCRIPTS / 'gui_open.py'}", "--exit"],
                       capture_output=True, text=True, timeout=300, env=env, cwd=tmp_path)
    assert r.returncode == 0, r.stderr[-3000:]
    assert json.loads(out.read_text()) == {"reader": "CourseMeshReader", "points": 529, "cells": 1024}
