"""The headless view's window (`shading_lab.render.headless`): EGL, which needs no display, unless
the environment names another class."""
from __future__ import annotations

import pytest

from shading_lab.render import headless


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
