"""Headless pictures (`shading_lab.render.headless`): `render_image`, and the offscreen window (EGL,
which needs no display, unless the environment names another class)."""
from __future__ import annotations

import numpy as np
import pytest

from shading_lab.core.state import ShadingState
from shading_lab.render import headless
from tests.helpers import in_own_process, uv_sphere


@pytest.mark.parametrize("named, factory_used", [(None, False), ("vtkEGLRenderWindow", False),
                                                  ("vtkOSOpenGLRenderWindow", True)])
def test_the_offscreen_window_is_egl_unless_the_environment_names_another(monkeypatch, named, factory_used):
    made = []
    monkeypatch.setattr(headless, "vtkRenderWindow", lambda: made.append(named) or "from the factory")
    monkeypatch.delenv("DISPLAY", raising=False)    # not inside a Qt program on a display (the X window)
    if named is None:
        monkeypatch.delenv("VTK_DEFAULT_OPENGL_WINDOW", raising=False)
    else:
        monkeypatch.setenv("VTK_DEFAULT_OPENGL_WINDOW", named)
    window = headless._offscreen_window()
    assert bool(made) == factory_used
    assert factory_used or window.GetClassName() == "vtkEGLRenderWindow"


def test_render_image_shapes_and_transparency():
    s = uv_sphere(12, 6)
    a = headless.render_image(s, ShadingState(), (64, 48))
    assert a.shape == (48, 64, 3) and a.dtype == np.uint8
    b = headless.render_image(s, ShadingState(), (32, 24), scale=2, transparent=True)
    assert b.shape == (48, 64, 4)
    assert b[0, 0, 3] == 0 and b[24, 32, 3] == 255          # background clear, sphere opaque
    assert np.abs(b[..., :3].astype(int) - a.astype(int))[b[..., 3] == 255].max() <= 1



def test_an_egl_view_draws_the_same_after_render_image_once_a_qt_window_has_closed(qapp):
    """A Qt window closed earlier in the process (as the window's tests leave it: closed, not
    deleted) must not make `render_image` draw through an X window: one finalized in a thread
    leaves that thread's EGL views drawing their background only (a web session's view, say).
    In a process of its own: after the Qt tests' views, any EGL window finalized does that."""
    if not in_own_process(__file__, "test_an_egl_view_draws_the_same_after_render_image_once_a_qt_window_has_closed"):
        return
    from PySide6.QtWidgets import QWidget
    window = QWidget()
    window.show()
    qapp.processEvents()
    window.close()
    qapp.processEvents()
    mesh, state = uv_sphere(24, 12), ShadingState()
    view = headless.HeadlessView(state, (96, 72), egl=True)
    try:
        view.scene.set_mesh(mesh)
        before = view.grab()
        picture = headless.render_image(mesh, state, (96, 72))
        after = view.grab()
    finally:
        view.close()
    assert np.abs(picture.astype(int) - before).max() <= 1
    assert np.array_equal(before, after)
