"""Headless rendering: `HeadlessView` and `render_image`, offscreen pictures of a mesh.

Owned here: offscreen pictures of a mesh under a ShadingState through the same
`ShadingScene` the window uses.  No Qt and no PyVista are imported on this path.
Offscreen VTK: every HeadlessView draws through EGL (`vtkEGLRenderWindow`) unless
VTK_DEFAULT_OPENGL_WINDOW names another window class; no multisampling and no FXAA unless
asked for (exact pixels; software OpenGL pays several times over for multisampling).
"""
from __future__ import annotations

import os
import sys

import numpy as np
from numpy.typing import ArrayLike
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkUnsignedCharArray
from vtkmodules.vtkRenderingCore import vtkRenderWindow
from vtkmodules.vtkRenderingOpenGL2 import vtkEGLRenderWindow, vtkXOpenGLRenderWindow

from meshio_course import CourseMesh

from ..core.picture_size import MAX_SIZE
from ..core.state import ShadingState
from .scene import ShadingScene

__all__ = ["render_image", "HeadlessView", "MAX_SIZE"]

EGL_WINDOW = "vtkEGLRenderWindow"


def _offscreen_window(egl: bool = False) -> vtkRenderWindow:
    """An offscreen render window that needs no display: EGL, unless the environment names
    another class in VTK_DEFAULT_OPENGL_WINDOW (VTK's factory, `vtkRenderWindow()`, then makes
    that one).  EGL is chosen, not left to the factory, because the factory tries an X window
    first: without a display it warns on stderr at every render, and with one it ties a headless
    picture to the display.  Inside a running Qt program (whose views draw through GLX on the
    same display) an offscreen X window instead, since Qt making its own GLX context current
    between two of our frames leaves an EGL context drawing garbage, while VTK's X window takes
    its context back before every frame; `egl` insists on EGL, for a thread of its own that no
    other context ever shares.  Only a Qt window on screen counts: an X window finalized in a
    thread leaves that thread's EGL windows drawing their background only (MakeCurrent does not
    bring them back), so a closed window (closed, not yet deleted, as after the window's
    tests) must not send the next picture through X."""
    if egl:
        return vtkEGLRenderWindow()
    qt = sys.modules.get("PySide6.QtWidgets")
    app = qt.QApplication.instance() if qt is not None else None
    if app is not None and os.environ.get("DISPLAY") and any(w.isVisible() for w in app.topLevelWidgets()):
        return vtkXOpenGLRenderWindow()
    if os.environ.get("VTK_DEFAULT_OPENGL_WINDOW", EGL_WINDOW) == EGL_WINDOW:
        return vtkEGLRenderWindow()
    return vtkRenderWindow()


class HeadlessView:
    """An offscreen render window holding one ShadingScene; reusable across pictures.

    `view.scene` is the ShadingScene (state subscriptions re-render nothing by
    themselves here); `view.grab()` renders and returns (h, w, 3|4) uint8, row 0 on top.
    """

    def __init__(self, state: ShadingState, size: tuple[int, int] = (800, 600), *,
                 transparent: bool = False, fxaa: bool = False, egl: bool = False) -> None:
        w, h = int(size[0]), int(size[1])
        if not (1 <= w <= MAX_SIZE and 1 <= h <= MAX_SIZE):
            raise ValueError(f"image size must be between 1x1 and {MAX_SIZE}x{MAX_SIZE}, got {w}x{h}")
        self.size = (w, h)
        self.transparent = bool(transparent)
        win = _offscreen_window(egl)
        win.SetOffScreenRendering(1)
        win.SetMultiSamples(0)
        if self.transparent:
            win.SetAlphaBitPlanes(1)
        win.SetSize(w, h)
        self.window = win
        self.scene = ShadingScene(state)
        self._open = True
        ren = self.scene.renderer
        ren.SetUseFXAA(bool(fxaa))
        if self.transparent:
            ren.SetBackgroundAlpha(0.0)
        win.AddRenderer(ren)
        self.scene.set_viewport_size(w, h)

    def resize(self, width: int, height: int) -> None:
        self.size = (int(width), int(height))
        self.window.SetSize(*self.size)
        self.scene.set_viewport_size(*self.size)

    def grab(self) -> np.ndarray:
        w, h = self.size
        self.window.Render()
        arr = vtkUnsignedCharArray()
        self.window.GetRGBACharPixelData(0, 0, w - 1, h - 1, 0, arr, 0)    # back buffer, left eye
        img = vtk_to_numpy(arr).reshape(h, w, 4)[::-1]
        return np.ascontiguousarray(img if self.transparent else img[:, :, :3])

    def close(self) -> None:
        """Let go of the scene and the window, and of their arrays (once; again: nothing)."""
        if self._open:
            self._open = False
            self.scene.close()
            self.window.RemoveRenderer(self.scene.renderer)
            self.window.Finalize()
            del self.scene, self.window

    def __enter__(self) -> HeadlessView:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def render_image(mesh: CourseMesh, state: ShadingState, size: tuple[int, int] = (800, 600),
                 scale: float = 1, transparent: bool = False, *, model_matrix: ArrayLike | None = None,
                 fxaa: bool = False, orbit_eye: ArrayLike | None = None) -> np.ndarray:
    """Render `mesh` under `state` offscreen; returns (h, w, 3) uint8, (h, w, 4) if transparent.

    The picture is size * scale pixels; `model_matrix` overrides the camera mode's fit;
    `orbit_eye` puts the orbit camera there instead of at the state's camera_position.
    """
    if not (isinstance(scale, (int, float)) and scale > 0):
        raise ValueError(f"scale must be a positive number, got {scale!r}")
    w, h = int(round(size[0] * scale)), int(round(size[1] * scale))
    view = HeadlessView(state, (w, h), transparent=transparent, fxaa=fxaa)
    try:
        if model_matrix is not None:
            view.scene.set_model_override(model_matrix)
        view.scene.set_orbit_eye(orbit_eye)
        view.scene.set_mesh(mesh)
        return view.grab()
    finally:
        view.close()
