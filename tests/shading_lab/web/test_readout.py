"""The page's picked-point readout (`web.readout`): the window's pick at a pixel of the scene's
viewport, and its lines: p, n, v, each light's l and r (or h), factors and terms, the sums, I."""
from __future__ import annotations

import numpy as np

from meshio_course import read
from meshio_course.resources import TEAPOT
from shading_lab.core.state import ShadingState
from shading_lab.render.headless import HeadlessView, render_image
from shading_lab.render.scene_pick import ScenePicker
from shading_lab.web.readout import HINT, readout_lines


def test_a_click_on_the_teapot_reads_out_what_the_picture_shows_there():
    state = ShadingState(lights=[{"position": (2, 2, 4)}, {"position": (-3, 1, 2), "on": False}])
    with HeadlessView(state, (160, 120)) as view:
        view.scene.set_mesh(read(TEAPOT))
        picker = ScenePicker()
        probe = picker.pick(view.scene, 80, 60)
        assert probe is not None and picker.pick(view.scene, 0, 0) is None
    image = render_image(read(TEAPOT), state, (160, 120))
    assert np.abs(probe["color"] * 255 - image[60, 80]).max() <= 3          # the pixel's colour
    lines = readout_lines(probe, state)
    assert lines[0].startswith("p = (") and lines[1].startswith("n = (") and lines[2].startswith("v = (")
    assert [line for line in lines if line.startswith("light ")] == [lines[3]] and lines[3].startswith("light 0: l")
    assert lines[4].startswith("  r = ") and lines[-1].startswith("I = (")
    assert readout_lines(probe, ShadingState(specular="blinn"))[4].startswith("  h = ")
    assert readout_lines(None, state) == [HINT]
