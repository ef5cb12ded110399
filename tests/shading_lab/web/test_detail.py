"""A session's level of detail (`web.detail`): a mesh over the budget is drawn by its stand-in
while a drag on the remote view or on a slider lasts, and by the full mesh after, the still frame
equal to `shading-lab render`'s picture; a heavy mesh is drawn by its stand-in and shown by its
full mesh's still frame.  The drags come in as the remote view sends them (vtkWebApplication's
interaction events); the budget is assumed, so that the decisions do not depend on the machine."""
from __future__ import annotations

import itertools
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image
from vtkmodules.vtkWebCore import vtkWebApplication, vtkWebInteractionEvent

import meshio_course as mc
from shading_lab.core.state import ShadingState
from shading_lab.render.headless import render_image
from shading_lab.render.lod import FrameBudget
from shading_lab.web.session import Session

from ...helpers import in_own_process, uv_sphere
from .conftest import ENV

pytestmark = pytest.mark.slow

_names = itertools.count()


@pytest.fixture(scope="module")
def sphere():
    mesh = uv_sphere(240, 120)           # 57,120 triangles
    assert 50_000 < mesh.n_faces < 60_000
    return mesh


def _session(mesh, state: ShadingState, rate: float) -> Session:
    budget = FrameBudget()
    # t = rate * n: at 1e-6 s a triangle the stand-in of ~27k triangles is needed to turn the
    # sphere at 30 frames a second, and a still frame takes 57 ms (drawn whole); at 4e-6, 230 ms (heavy)
    budget.assume(0.0, rate)
    return Session(mesh, state, name=f"detail_{next(_names)}", budget=budget)


class Mouse:
    """The remote view's mouse, as trame-vtk hands it to VTK (x, y as fractions of the view)."""

    def __init__(self, session: Session) -> None:
        self.session, self.app = session, vtkWebApplication()

    def event(self, x: float, y: float, down: bool) -> None:
        e = vtkWebInteractionEvent()
        e.SetButtons(vtkWebInteractionEvent.LEFT_BUTTON if down else 0)
        e.SetX(x)
        e.SetY(y)
        self.app.HandleInteractionEvent(self.session.window, e)


def test_a_drag_on_the_view_draws_the_stand_in_and_the_end_of_it_the_full_mesh(sphere):
    session = _session(sphere, ShadingState(camera="orbit", shininess=60.0), 1e-6)
    scene = session.scene
    try:
        assert not session.detail.heavy and scene.triangles_shown == sphere.n_faces
        assert scene.wait_for_lod(120)
        session.view.grab()                            # the page's first frame, before any drag
        mouse = Mouse(session)
        mouse.event(0.5, 0.5, True)
        assert not scene.interacting                   # a press alone is no drag (it may be a click)
        for i in range(1, 6):
            mouse.event(0.5 + 0.02 * i, 0.5 + 0.01 * i, True)
            assert scene.interacting and scene.lod_shown
            assert 0 < scene.triangles_shown < 0.6 * sphere.n_faces
        during = session.view.grab()
        eye = scene.eye()
        assert np.linalg.norm(eye - np.array(session.state.camera_position)) > 0.5     # the drag turned the eye
        mouse.event(0.6, 0.55, False)
        assert not scene.interacting and not scene.lod_shown and scene.triangles_shown == sphere.n_faces
        still = session.view.grab()
    finally:
        session.close()
    reference = render_image(sphere, session.state, still.shape[1::-1], orbit_eye=eye)
    assert np.abs(still.astype(int) - reference).max() <= 1            # the full mesh, exactly
    assert np.abs(during.astype(int) - reference).max() > 8            # the stand-in is not it


def test_a_drag_turns_by_the_page_s_pixels_whatever_size_its_frames_are_drawn_at(sphere):
    eyes = []
    for ratio in (1.0, 0.5):                # 0.5: a stand-in's frames, drawn at half the page's size
        session = _session(sphere, ShadingState(camera="orbit"), 1e-6)
        try:
            session.view.grab()                 # the page's first frame
            w, h = session.scene.viewport_size
            mouse = Mouse(session)
            mouse.event(0.5, 0.5, True)
            mouse.event(0.52, 0.5, True)    # past the click slop, drawn at the page's size
            session.window.SetSize(int(w * ratio), int(h * ratio))
            for i in range(2, 8):
                mouse.event(0.5 + 0.02 * i, 0.5 + 0.01 * i, True)
            mouse.event(0.64, 0.57, False)
            assert session.scene.viewport_size == (w, h)
            eyes.append(session.detail.orbit_eye)
        finally:
            session.close()
    start = np.array(ShadingState(camera="orbit").camera_position)
    assert np.linalg.norm(eyes[0] - start) > 0.5
    assert np.allclose(eyes[1], eyes[0], atol=1e-9)       # the same drag, the same turn


def test_a_slider_drag_draws_the_stand_in_and_the_still_frame_is_shading_lab_render(sphere, tmp_path):
    session = _session(sphere, ShadingState(shininess=60.0), 1e-6)
    scene = session.scene
    try:
        assert scene.wait_for_lod(120)
        session.drag_start()
        for ks in (0.6, 0.7, 0.8):
            session.state.ks = ks
            assert scene.lod_shown and session.state.ks == ks
            session.view.grab()
        session.drag_end()
        assert not scene.lod_shown and scene.triangles_shown == sphere.n_faces
        still = session.view.grab()
        session.state.save(tmp_path / "state.json")
    finally:
        session.close()
    mc.write(tmp_path / "sphere.txt", sphere)
    out = tmp_path / "cli.png"
    h, w = still.shape[:2]
    r = subprocess.run([sys.executable, "-m", "shading_lab", "render", str(tmp_path / "sphere.txt"), "--state",
                        str(tmp_path / "state.json"), "-o", str(out), "--size", f"{w}x{h}"],
                       env=ENV, capture_output=True, text=True, timeout=180)
    assert r.returncode == 0, r.stderr
    assert np.abs(still.astype(int) - np.asarray(Image.open(out).convert("RGB"))).max() <= 1


def test_a_heavy_mesh_shows_its_stand_in_then_the_full_mesh_s_still_frame(sphere):
    # in a process of its own, as every web session runs: after any Qt view in the same thread
    # its second still frame is not drawn (GLX then EGL in one thread: docs/shading.md)
    if not in_own_process(__file__, "test_a_heavy_mesh_shows_its_stand_in_then_the_full_mesh_s_still_frame"):
        return
    session = _session(sphere, ShadingState(ks=0.8), 4e-6)
    scene, detail = session.scene, session.detail
    try:
        assert detail.heavy and detail.full_mesh is sphere
        assert 0 < scene.triangles_shown < 0.3 * sphere.n_faces         # the stand-in is what the scene draws
        assert detail.wait_still(120) and scene.still_shown
        still = session.view.grab()
        reference = render_image(sphere, session.state, still.shape[1::-1])
        assert np.abs(still.astype(int) - reference).max() <= 1
        session.state.ks = 0.3                          # a change drops the still frame and asks for its own
        assert not scene.still_shown
        assert detail.wait_still(120)
        again = session.view.grab()
        # a click picks the full mesh (its own fit), not the stand-in
        session.on_click({"position": {"x": still.shape[1] // 2, "y": still.shape[0] // 2},
                          "size": [still.shape[1], still.shape[0]]})
        assert session.page.readout.startswith("p = (")
    finally:
        session.close()
    reference = render_image(sphere, ShadingState(ks=0.3), still.shape[1::-1])
    assert np.abs(again.astype(int) - reference).max() <= 1
