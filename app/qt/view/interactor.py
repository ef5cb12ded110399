"""The QtInteractor every 3-D view draws in: `make_interactor`, and the leak register.

Every QtInteractor made here is registered in `LIVE_INTERACTORS` (a weak set) so that the
test suite can fail a test that leaks one (`live_interactors`).
"""
from __future__ import annotations

import weakref

import pyvista
from PySide6 import QtWidgets
from pyvistaqt import QtInteractor

__all__ = ["LIVE_INTERACTORS", "live_interactors", "make_interactor"]

LIVE_INTERACTORS: weakref.WeakSet = weakref.WeakSet()


def live_interactors() -> list:
    """The QtInteractors made here that have not been closed."""
    return [p for p in list(LIVE_INTERACTORS) if not getattr(p, "_closed", True)]


def make_interactor(parent: QtWidgets.QWidget) -> QtInteractor:
    """A QtInteractor in `parent`, without multisampling, registered in LIVE_INTERACTORS."""
    pyvista.global_theme.multi_samples = 0  # multisampling costs several times over on software OpenGL
    plotter = QtInteractor(parent, off_screen=False, auto_update=False, multi_samples=0)
    window = plotter.render_window
    assert window is not None              # made by the constructor (not off screen)
    window.SetMultiSamples(0)
    plotter.setAcceptDrops(False)  # drops go to the window, which opens files its own way
    LIVE_INTERACTORS.add(plotter)
    return plotter
