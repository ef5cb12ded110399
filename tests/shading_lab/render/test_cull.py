"""Culling: a large surface is drawn through only the faces that can cover a pixel centre, and
the picture is the same, pixel for pixel, as drawing every face (threshold: 0/255)."""
from __future__ import annotations

import numpy as np
import pytest

import shading_lab.render.scene as scene_module
from meshio_course.teapot import build_teapot
from shading_lab.core.state import ShadingState
from shading_lab.render.cull import covering_faces
from shading_lab.render.headless import HeadlessView
from tests.helpers import save_failure

SIZE = (160, 120)
VIEWS = {"course": {}, "orbit": {"camera": "orbit", "camera_position": (2.0, 3.0, 4.0)},
         "orbit_close": {"camera": "orbit", "camera_position": (0.4, 0.3, 1.1)}}


@pytest.fixture(scope="module")
def mesh():
    return build_teapot(24)          # 36,864 triangles: most smaller than a pixel at 160x120


def _render(mesh, fields, cull_faces, monkeypatch):
    monkeypatch.setattr(scene_module, "CULL_FACES", cull_faces)
    view = HeadlessView(ShadingState(**fields), SIZE)
    view.scene.set_mesh(mesh)
    image = view.grab()
    drawn = view.scene._mapper.GetInput().GetNumberOfCells()
    if fields.get("interpolation") == "gouraud":
        drawn = view.scene._gmapper.GetInput().GetNumberOfCells()
    view.close()
    return image, drawn


@pytest.mark.slow
@pytest.mark.parametrize("interpolation", ["phong", "gouraud", "flat"])
@pytest.mark.parametrize("name", list(VIEWS))
def test_the_culled_picture_is_the_whole_picture(mesh, monkeypatch, name, interpolation):
    fields = {**VIEWS[name], "interpolation": interpolation}
    whole, drawn_all = _render(mesh, fields, 10 ** 12, monkeypatch)
    culled, drawn = _render(mesh, fields, 1000, monkeypatch)
    assert drawn_all == mesh.n_faces
    assert drawn < 0.8 * mesh.n_faces, f"culling kept {drawn} of {mesh.n_faces}"
    if not np.array_equal(whole, culled):
        folder = save_failure(f"cull_{name}_{interpolation}", culled, whole)
        d = np.abs(whole.astype(int) - culled.astype(int)).max(axis=2)
        raise AssertionError(f"{np.count_nonzero(d)} pixels differ (max {d.max()}/255); images in {folder}")


def test_a_state_change_after_culling_reaches_the_culled_faces(mesh, monkeypatch):
    for cull_faces in (10 ** 12, 1000):
        monkeypatch.setattr(scene_module, "CULL_FACES", cull_faces)
        view = HeadlessView(ShadingState(interpolation="gouraud"), SIZE)
        view.scene.set_mesh(mesh)
        view.grab()
        view.scene.state.update(kd=0.2, interpolation="flat")
        view.scene.state.update(interpolation="gouraud", ka=0.4)
        image = view.grab()
        view.close()
        if cull_faces > 10 ** 6:
            expected = image
    assert np.array_equal(image, expected)


@pytest.mark.slow
def test_a_face_that_covers_a_pixel_centre_is_kept_and_one_between_centres_is_not():
    points = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0],
                       [2.1, 2.1, 0.0], [2.4, 2.1, 0.0], [2.1, 2.4, 0.0],     # between centres
                       [3.3, 3.3, 0.0], [3.7, 3.3, 0.0], [3.3, 3.7, 0.0]])    # holds (3.5, 3.5)
    faces = np.array([[0, 1, 2], [3, 4, 5], [6, 7, 8]])
    # clip coordinates that put x, y straight onto pixels of a 10 x 10 view
    mvp = np.array([[0.2, 0, 0, -1], [0, 0.2, 0, -1], [0, 0, 1, 0], [0, 0, 0, 1]], float)
    assert covering_faces(points, faces, mvp, 10, 10).tolist() == [0, 2]
    behind = mvp.copy()
    behind[3] = [0, 0, 0, -1]                     # every corner behind the eye: the clipper decides
    assert covering_faces(points, faces, behind, 10, 10).tolist() == [0, 1, 2]
