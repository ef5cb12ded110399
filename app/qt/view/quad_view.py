"""The 2x2 term view: `QuadView`, four SceneViews of ambient, diffuse, specular and their sum.

Each view has its own copy of the state that follows the main one but pins `terms` to
ambient, diffuse, specular and all: the lecture's pictures of the Phong sum.  The four share
one frame budget, one still-frame renderer and one orbit eye (a turn in one turns all), and
a mesh is planned once for the four (one stand-in serves them).
"""
from __future__ import annotations

from numpy.typing import ArrayLike
from PySide6 import QtCore, QtGui, QtWidgets

from meshio_course.mesh import CourseMesh

from ...core.state import ShadingState
from ...render.lod import FrameBudget
from ...render.mesh_plan import MeshPlan
from ..signals import signals_blocked
from ..still_frames import StillFrames
from .scene_view import SceneView

__all__ = ["QuadView", "QUAD_TERMS"]


QUAD_TERMS = (("ambient", "ambient: ka La"), ("diffuse", "diffuse: kd Ld max(l.n, 0)"),
              ("specular", "specular: ks Ls max(r.v, 0)^shininess"), ("all", "sum"))


class QuadView(QtWidgets.QWidget):
    """Four SceneViews: ambient, diffuse, specular, and their sum, turned together."""

    hint = QtCore.Signal(str)

    def __init__(self, state: ShadingState, parent: QtWidgets.QWidget | None = None,
                 budget: FrameBudget | None = None, stills: StillFrames | None = None):
        super().__init__(parent)
        self.state = state
        self.states: list[ShadingState] = []
        self.views: list[SceneView] = []
        budget = budget if budget is not None else FrameBudget()
        self._own_stills = stills is None          # the four views share one still renderer
        self.stills = stills if stills is not None else StillFrames(self)
        for term, title in QUAD_TERMS:
            s = state.copy()
            s.terms = term
            v = SceneView(s, self, title=title, budget=budget, stills=self.stills)
            v.orbit_moved.connect(lambda eye, v=v: self._share_eye(v, eye))
            v.hint.connect(self.hint)
            self.states.append(s)
            self.views.append(v)
        self._unsubscribe = state.subscribe(self._follow)
        self._closed = False

    def _share_eye(self, source: SceneView | None, eye) -> None:
        """One view turned or zoomed: the other three follow (their own echo blocked)."""
        for v in self.views:
            if v is not source:
                with signals_blocked(v):
                    v.set_orbit_eye(eye)

    def set_orbit_eye(self, eye: ArrayLike) -> None:
        self._share_eye(None, eye)

    def resizeEvent(self, ev: QtGui.QResizeEvent) -> None:  # noqa: N802
        """Four cells of exactly equal size, so the four pictures match pixel for pixel."""
        super().resizeEvent(ev)
        gap = 2
        w, h = (self.width() - gap) // 2, (self.height() - gap) // 2
        for i, v in enumerate(self.views):
            v.setGeometry((i % 2) * (w + gap), (i // 2) * (h + gap), w, h)

    def _follow(self, changed: set[str]) -> None:
        values = {k: getattr(self.state, k) for k in changed if k != "terms"}
        if values:
            for s in self.states:
                s.update(**values)

    def set_mesh(self, mesh: CourseMesh | MeshPlan) -> None:
        """Show `mesh` (or a `MeshPlan`) in the four views: planned once, so one stand-in
        serves the four (the same geometry)."""
        plan = mesh
        for v in self.views:
            v.set_mesh(plan)
            plan = v.plan or plan

    def reset_camera(self) -> None:
        for v in self.views:
            v.reset_camera()

    def set_overlays(self, flags: dict) -> None:
        for v in self.views:
            v.set_overlays(flags)

    def close_view(self) -> None:
        if self._closed:
            return
        self._closed = True
        self._unsubscribe()
        for v in self.views:
            v.close_view()
        if self._own_stills:
            self.stills.close()

    def closeEvent(self, ev: QtGui.QCloseEvent) -> None:  # noqa: N802
        self.close_view()
        super().closeEvent(ev)

