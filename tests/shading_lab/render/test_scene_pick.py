"""`render.scene_pick.ScenePicker`: the pick of the window and the web page, its kept geometry."""
from __future__ import annotations

import numpy as np
import pytest

from meshio_course import read
from meshio_course.resources import TEAPOT
from shading_lab.core.state import ShadingState
from shading_lab.render.headless import HeadlessView, render_image
from shading_lab.render.scene_pick import ScenePicker

SIZE = (160, 120)


@pytest.fixture
def teapot_view():
    """A headless view of the bundled teapot, the default state: (view, its mesh)."""
    mesh = read(TEAPOT)
    with HeadlessView(ShadingState(), SIZE) as view:
        view.scene.set_mesh(mesh)
        yield view, mesh


def test_a_pick_reads_the_colour_the_picture_shows_there(teapot_view):
    view, mesh = teapot_view
    picker = ScenePicker()
    probe = picker.pick(view.scene, 80, 60)
    assert picker.pick(view.scene, 0, 0) is None                          # the background
    image = render_image(mesh, view.scene.state, SIZE)                    # an independent picture
    assert probe is not None and np.abs(probe["color"] * 255 - image[60, 80]).max() <= 3


def test_the_shaded_geometry_is_kept_until_the_mesh_or_its_normals_change(teapot_view):
    view, mesh = teapot_view
    picker = ScenePicker()
    first = picker.geometry(mesh, view.scene)
    assert picker.geometry(mesh, view.scene) is first                     # the same mesh: kept
    view.scene.state.normals_source = "area"
    area = picker.geometry(mesh, view.scene)
    assert area is not first and not np.array_equal(area[2], first[2])
    assert picker.geometry(read(TEAPOT), view.scene) is not area          # another mesh: made again
