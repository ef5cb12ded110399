"""The central 3-D view of the window: `SceneView` (scene_view.py; its mouse and keys in
view_input.py, its interactor in interactor.py) and the 2x2 term view `QuadView`
(quad_view.py)."""
from .interactor import LIVE_INTERACTORS, live_interactors, make_interactor
from .quad_view import QuadView
from .scene_view import SceneView

__all__ = ["SceneView", "QuadView", "LIVE_INTERACTORS", "live_interactors", "make_interactor"]
