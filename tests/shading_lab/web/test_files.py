"""The page's files as bytes (`web.files`): an uploaded mesh read by the project's readers with a
size limit and one-line errors naming the file, never a path from the page; the PNG of
`shading-lab render`; the state JSON round trip and its one-line errors."""
from __future__ import annotations

import glob
import os
import tempfile

import numpy as np
import pytest

from meshio_course import read
from meshio_course.resources import TEAPOT
from shading_lab.core.state import ShadingState
from shading_lab.render.headless import render_image
from shading_lab.render.images import encode_png
from shading_lab.web import files

TRIANGLE = b"3 1\n0 0 0\n1 0 0\n0 1 0\n0 1 2\n"


def _leftovers() -> list[str]:
    return glob.glob(os.path.join(tempfile.gettempdir(), "shading-lab-upload-*"))


def test_a_good_upload_is_read_by_content_and_leaves_nothing_behind():
    before = _leftovers()
    mesh = files.read_upload("tri.txt", TRIANGLE)
    assert len(mesh.faces) == 1 and len(mesh.points) == 3
    teapot = files.read_upload("teapot.obj", TEAPOT.read_bytes())
    assert len(teapot.faces) == len(read(TEAPOT).faces)
    assert _leftovers() == before


@pytest.mark.parametrize("name, content", [
    ("bad.obj", b"v 0 0 0\nf 1 2 9\n"), ("empty.ply", b""), ("noise.bin", bytes(range(256)) * 4),
])
def test_a_bad_upload_is_one_line_naming_the_file(name, content):
    with pytest.raises(files.UploadError) as e:
        files.read_upload(name, content)
    text = str(e.value)
    assert "\n" not in text and text.startswith(name) and tempfile.gettempdir() not in text


def test_an_upload_over_the_limit_is_refused_before_it_is_read():
    with pytest.raises(files.UploadError, match=r"big\.obj: 1,001 bytes is over the limit of 1,000 bytes"):
        files.read_upload("big.obj", b"x" * 1001, limit=1000)


@pytest.mark.parametrize("name, safe", [
    ("../../etc/passwd", "passwd"), ("C:\\Users\\me\\teapot.obj", "teapot.obj"), ("", "upload"),
    ("..", "upload"), ("a$b;c.ply", "a_b_c.ply"),
])
def test_no_path_from_the_page_reaches_the_file_system(name, safe):
    assert files.safe_name(name) == safe


def test_the_picture_is_shading_lab_renders_png():
    state = ShadingState(ks=0.2, specular="blinn")
    mesh = read(TEAPOT)
    assert files.picture_png(mesh, state, 64, 48) == encode_png(render_image(mesh, state, (64, 48)))
    with pytest.raises(files.UploadError, match="picture size"):
        files.picture_png(mesh, state, 0, 48)


def test_the_state_round_trips_and_a_bad_state_file_is_one_line():
    state = ShadingState(kd=0.3, lights=[{"position": (1, 2, 3)}, {"on": False}])
    assert files.state_from_upload("s.json", files.state_json(state).encode()) == state
    for content, says in ((b"{", "s.json:1:2: not valid JSON"), (b"[1]", "s.json: expected a JSON object"),
                          (b'{"ka": 7}', "s.json: ka"), (b"\xff\xfe", "s.json: not a JSON text file")):
        with pytest.raises(files.UploadError) as e:
            files.state_from_upload("s.json", content)
        assert str(e.value).startswith(says) and "\n" not in str(e.value)
    assert np.isfinite(ShadingState.from_dict(state.to_dict()).ka)
