"""The window's 3-D view: `SceneView`, one pyvistaqt QtInteractor hosting a ShadingScene.

It gives its interactor's renderer to `render.scene.ShadingScene` and sets the scene's
`render_callback` to its own `render`, so every state change ends in one new frame; it
times each frame (`last_frame_ms`).  It never edits the scene's actors.  A click on the
surface asks `core.picking.pick` for p, n, l, v, r and the three terms there (on the mesh on
screen: a heavy mesh's full mesh), shows the arrows through its `Overlay`, and emits
`picked(probe)`.  Its mouse and keys are `view_input.ViewInput`'s.

How a mesh is drawn is `render.mesh_plan`'s decision: a heavy mesh's stand-in is drawn
whenever the picture changes, and the full mesh's still frame comes from `StillFrames` (a
thread of its own) and is shown pixel for pixel as soon as it is ready; the window never
waits for a full frame.  Lighter meshes are drawn whole, with a stand-in only while the
user interacts.

The orbit camera: `home()` puts the eye where the model fits the view (`core.camera.fitted_eye`,
along the state's camera_position), `turn` and `zoom` move it (`core.camera.orbit_turn`,
`zoom_in_view`).  The eye lives in the view (`orbit_eye`, emitted by `orbit_moved`), never in
the state: the course camera's picture depends only on the file and the state.
"""
from __future__ import annotations

import time

import numpy as np
from numpy.typing import ArrayLike
from PySide6 import QtCore, QtGui, QtWidgets
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkInteractionStyle import vtkInteractorStyleUser
from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter

from meshio_course.mesh import CourseMesh

from ...core.camera import fitted_eye, orbit_turn, zoom_in_view
from ...core.geometry import shading_geometry
from ...core.state import ShadingState
from ...render.light_markers import draws
from ...render.lod import FrameBudget
from ...render.mesh_plan import MeshPlan, plan_mesh
from ...render.overlays import Overlay
from ...render.scene import ShadingScene
from ...render.scene_pick import ScenePicker
from ..language import current_language, hangul_font_files, tr
from ..still_frames import StillFrames
from .interactor import LIVE_INTERACTORS, make_interactor
from .view_input import ViewInput

__all__ = ["SceneView"]


class SceneView(QtWidgets.QWidget):
    """A QtInteractor showing one ShadingScene of `state`."""

    picked = QtCore.Signal(object)          # core.picking's dict, or None for a miss
    frame_rendered = QtCore.Signal(float)   # milliseconds the frame took
    orbit_moved = QtCore.Signal(object)     # the orbit eye (3,) after a turn, a zoom or home()
    hint = QtCore.Signal(str)               # one line for the status bar (a gesture that does nothing)
    still_shown = QtCore.Signal()           # the full mesh's still frame of a heavy mesh is on screen

    def __init__(self, state: ShadingState, parent: QtWidgets.QWidget | None = None, title: str | None = None,
                 budget: FrameBudget | None = None, stills: StillFrames | None = None):
        super().__init__(parent)
        self.state = state
        self.budget = budget if budget is not None else FrameBudget()
        self._own_stills = stills is None
        self.stills = stills if stills is not None else StillFrames(self)
        self.stills.ready.connect(self._still_ready)
        self.stills.failed.connect(self._still_failed)
        self.plan: MeshPlan | None = None     # the mesh on screen and how it is drawn
        self._still_token = 0
        self._key = object()          # this view's requests to the still frames
        lay = QtWidgets.QVBoxLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        lay.setSpacing(0)
        self.title = None
        if title:
            self.title = QtWidgets.QLabel(title)
            self.title.setAlignment(QtCore.Qt.AlignmentFlag.AlignCenter)
            self.title.setSizePolicy(QtWidgets.QSizePolicy.Policy.Ignored, QtWidgets.QSizePolicy.Policy.Fixed)
            lay.addWidget(self.title)
        self.plotter = make_interactor(self)
        self.plotter.setMinimumSize(64, 64)
        self.plotter.setSizePolicy(QtWidgets.QSizePolicy.Policy.Ignored, QtWidgets.QSizePolicy.Policy.Ignored)
        lay.addWidget(self.plotter, 1)
        self.scene = ShadingScene(state, renderer=self.plotter.renderer)
        self.scene.lod_budget = self.budget
        self.plotter.renderer.camera_set = True      # PyVista must not reset the scene's camera
        self.overlay = Overlay(self.plotter.renderer)
        self._marker_label()
        self.overlay_flags = {"normals": False, "box": False, "error": False, "lights": True}
        self.vector_light: int | None = None      # whose l, r, h the picked point's arrows show
        self.picker = ScenePicker()   # keeps the shaded geometry of the mesh on screen
        self.last_frame_ms = float("nan")
        self._closed = False
        self._at_home = True          # the orbit eye is the fitted one (refitted on resize)
        self._size = (0, 0)
        self.input = ViewInput(self)
        self.plotter.installEventFilter(self.input)
        if self.plotter.iren is not None:
            self.plotter.iren.interactor.SetInteractorStyle(vtkInteractorStyleUser())
        self._unsubscribe = state.subscribe(self._state_changed)
        self.scene.render_callback = self.render

    # -- rendering ---------------------------------------------------------------------
    def render(self) -> None:  # type: ignore[override]  # the view's frame, not QWidget.render
        if self._closed:
            return
        t0 = time.perf_counter()
        self.plotter.render()
        seconds = time.perf_counter() - t0
        w, h = self.viewport_size()
        # what the rasterizer drew and what that took: culling is not a cost of the triangles
        self.budget.record(self.scene.triangles_drawn, seconds - self.scene.cull_seconds, w * h)
        self.scene.refresh_lod()          # while interacting: the stand-in follows the budget
        self.last_frame_ms = 1000.0 * seconds
        self.frame_rendered.emit(self.last_frame_ms)

    def image(self) -> np.ndarray:
        """The current frame as an (h, w, 3) uint8 array, top row first (renders first)."""
        self.plotter._check_has_ren_win()  # realise the GL context if needed (pyvistaqt's own hook)
        self.sync_size()                  # a resize whose event is still queued
        self.render()
        f = vtkWindowToImageFilter()
        f.SetInput(self.plotter.render_window)
        f.SetInputBufferTypeToRGB()
        f.ReadFrontBufferOff()
        f.Update()
        img = f.GetOutput()
        w, h, _ = img.GetDimensions()
        a = vtk_to_numpy(img.GetPointData().GetScalars()).reshape(h, w, -1)
        return np.ascontiguousarray(a[::-1, :, :3])

    def viewport_size(self) -> tuple[int, int]:
        rw = self.plotter.render_window
        w, h = rw.GetSize() if rw is not None else (0, 0)
        if w <= 0 or h <= 0:
            dpr = self.plotter.devicePixelRatioF()
            w, h = round(self.plotter.width() * dpr), round(self.plotter.height() * dpr)
        return int(w), int(h)

    @property
    def closed(self) -> bool:
        return self._closed

    def sync_size(self) -> None:
        """Follow the plotter's size: the scene, a fitted eye, the overlays, a still frame."""
        if self._closed:
            return
        size = self.viewport_size()
        if size != self._size and size[0] > 0 and size[1] > 0:
            self._size = size
            self.scene.set_viewport_size(*size)
            if self._at_home:
                self.home()
            self._refresh_overlays()
            self._ask_still()

    # -- mesh ----------------------------------------------------------------------------
    @property
    def mesh(self) -> CourseMesh | None:
        """The mesh on screen (the full one, also while its stand-in is drawn)."""
        return self.plan.mesh if self.plan is not None else None

    @property
    def full_mesh(self) -> CourseMesh | None:
        """A heavy mesh (the scene holds its stand-in), else None."""
        return self.plan.mesh if self.plan is not None and self.plan.heavy else None

    @property
    def heavy(self) -> bool:
        return self.plan is not None and self.plan.heavy

    @property
    def stand_in_shown(self) -> bool:
        """True while a stand-in is on screen instead of the full mesh (the interaction
        stand-in, or a heavy mesh's before its still frame arrives)."""
        return self.scene.lod_shown or (self.heavy and not self.scene.still_shown)

    @property
    def stand_in_mesh(self) -> CourseMesh | None:
        """The stand-in the scene draws for a heavy mesh (None for a mesh drawn whole)."""
        return self.plan.stand_in if self.plan is not None else None

    def set_mesh(self, mesh: CourseMesh | MeshPlan) -> None:
        """Show `mesh` (a CourseMesh, planned here by `render.mesh_plan.plan_mesh`, or a
        `MeshPlan`); raises (keeping the previous one) if the scene refuses it.  A heavy mesh
        is drawn by its stand-in until its still frame is ready."""
        self.sync_size()
        plan = mesh if isinstance(mesh, MeshPlan) else plan_mesh(mesh, self.state, self.budget)
        self.scene.render_callback = None          # one frame at the end, not one per step
        try:
            self.scene.show_still(None)
            self.scene.set_mesh(plan)
            self.plan = plan
        finally:
            self.scene.render_callback = self.render
        if self._at_home:
            self.home()
        self.overlay.show_vectors(None)
        self._refresh_overlays()
        self.render()
        if plan.heavy:
            # once the stand-in's frame is on screen (from a timer, after the repaint the event
            # loop has queued): the still-frame thread's work on the full mesh would otherwise
            # share the cores with it
            QtCore.QTimer.singleShot(1, self, lambda: self._start_stills(plan))

    def _start_stills(self, plan: MeshPlan) -> None:
        if self.plan is plan and not self._closed:
            self._still_token += 1
            self.stills.set_mesh(plan, self._still_token)
            self._ask_still()

    # -- still frames of a heavy mesh --------------------------------------------------
    def _ask_still(self) -> None:
        """The picture changed (the scene dropped the still frame that showed it): ask for the
        full mesh's new one, unless the user is still interacting."""
        if self.full_mesh is None or self._closed:
            return
        self._still_token += 1
        if self.scene.interacting or not self.isVisible():     # showEvent asks again
            self.stills.cancel(self._key)
            return
        eye = self.scene.eye() if self.state.camera == "orbit" else None
        self.stills.request(self._key, self._still_token, self.state, self.viewport_size(), eye)

    def _still_ready(self, key, token: int, image) -> None:
        if key is not self._key or token != self._still_token or self._closed or self.full_mesh is None:
            return                    # another view's, or stale: a later change asked again
        if image.shape[:2] != self.viewport_size()[::-1]:
            return
        self.scene.show_still(image)
        self.render()
        self.still_shown.emit()

    def _still_failed(self, key, token, message: str) -> None:
        if (key is None or key is self._key) and not self._closed:
            self.hint.emit(tr("SceneView", "the full frame could not be drawn: {why}", why=message))

    def reset_camera(self) -> None:
        """The orbit camera back home; the course camera as the state says."""
        self.home()
        self.scene.reset_camera()
        self.render()

    # -- the orbit camera --------------------------------------------------------------
    @property
    def at_home(self) -> bool:
        """The orbit eye is the fitted one (it follows the window's size)."""
        return self._at_home

    @property
    def orbit_eye(self) -> np.ndarray:
        eye = self.scene.orbit_eye
        return np.array(self.state.camera_position if eye is None else eye, dtype=np.float64)

    def home(self) -> None:
        """The orbit eye along the state's camera_position, where the model fits the view."""
        w, h = self.viewport_size()
        direction = np.asarray(self.state.camera_position, dtype=np.float64)
        self.scene.set_orbit_eye(fitted_eye(direction if np.any(direction) else (0.0, 0.0, 1.0),
                                            w / max(h, 1), self.scene.model_corners()))
        self._at_home = True
        self.orbit_moved.emit(self.orbit_eye)
        if self.state.camera == "orbit":
            self._ask_still()

    def set_orbit_eye(self, eye: ArrayLike) -> None:
        """Put the orbit eye at `eye` (a restored or shared view), no longer at home."""
        self.scene.set_orbit_eye(eye)
        self._at_home = False
        self.orbit_moved.emit(self.orbit_eye)
        if self.state.camera == "orbit":
            self._ask_still()

    def turn(self, d_azimuth: float, d_elevation: float) -> None:
        self.set_orbit_eye(orbit_turn(self.orbit_eye, d_azimuth, d_elevation))

    def zoom(self, factor: float) -> None:
        """Nearer (factor < 1) or farther, between just outside the model and ten fitted distances."""
        w, h = self.viewport_size()
        self.set_orbit_eye(zoom_in_view(self.orbit_eye, factor, self.scene.model_corners(), w / max(h, 1)))

    # -- state ----------------------------------------------------------------------------
    def _state_changed(self, changed: set[str]) -> None:
        if self._at_home and changed & {"camera", "camera_position"}:
            self.home()
        if self.overlay.probe is not None:
            self.overlay.show_vectors(None)   # the vectors belong to the old state
            self.picked.emit(None)
        if changed & {"normals_source", "crease_angle", "camera"}:
            self._refresh_overlays()
        elif "lights" in changed:
            self.overlay.show_lights(self.overlay_flags["lights"], self.state.lights)
        self._ask_still()

    def set_interacting(self, flag: bool) -> None:
        """While the user drags (camera or slider), a large mesh is drawn by its stand-in;
        letting go draws the full mesh again (a heavy one's still frame is asked for)."""
        if not self._closed:
            self.scene.set_interacting(flag)       # re-renders through render_callback on a swap
            if self.full_mesh is not None:
                self._ask_still()

    # -- overlays ----------------------------------------------------------------------------
    def shading_geometry(self) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
        """(points, faces, unit normals) the scene shades (normals source and creases applied)."""
        if self.scene.mesh is None:
            return None
        return shading_geometry(self.scene.mesh, self.state)

    def set_overlays(self, flags: dict) -> None:
        self.overlay_flags.update(flags)
        self._refresh_overlays()
        self.render()

    def _refresh_overlays(self) -> None:
        flags = self.overlay_flags
        self.overlay.show_lights(flags["lights"], self.state.lights)
        geo = self.shading_geometry() if flags["normals"] or flags["box"] or flags["error"] else None
        if geo is None:
            self.overlay.show_normals(False)
            self.overlay.show_box(False)
            self.overlay.show_error(False)
            return
        points, faces, normals = geo
        m = np.asarray(self.scene.model_matrix, dtype=float)
        self.overlay.show_normals(flags["normals"], points, normals, m,
                                  length=float(np.clip(4.0 / np.sqrt(max(len(points), 1)), 0.02, 0.15)))
        self.overlay.show_box(flags["box"], points, m)
        self.overlay.show_error(flags["error"], points, normals, m, faces)

    # -- picking --------------------------------------------------------------------------------
    def pick(self, x: float, y: float) -> dict | None:
        """Explain the surface at widget pixel (x, y) (top-left origin): the mesh on screen
        (a heavy mesh's full mesh, never its stand-in) as it is shaded; show and emit it."""
        if self.mesh is None:
            return None
        dpr = self.plotter.devicePixelRatioF()
        px, py = int(x * dpr), int(y * dpr)
        result = self.picker.pick(self.scene, px, py, self.full_mesh, size=self.viewport_size())
        if result is not None:
            result["pixel"] = (px, py)
        self.overlay.show_vectors(result, light=self.vector_light, halfway=self.state.specular == "blinn")
        self.render()
        self.picked.emit(result)
        return result

    def show_light_vectors(self, index: int | None) -> None:
        """Draw the picked point's l, r (or h) of light `index` (None: the first that is on)."""
        self.vector_light = index
        if self.overlay.probe is not None:
            self.overlay.show_vectors(self.overlay.probe, light=index, halfway=self.state.specular == "blinn")
            self.render()

    def showEvent(self, ev: QtGui.QShowEvent) -> None:  # noqa: N802
        """Shown again (the 2x2 view closed): a heavy mesh's still frame, if it is missing."""
        super().showEvent(ev)
        if self.full_mesh is not None and not self.scene.still_shown:
            self._ask_still()

    # -- life ------------------------------------------------------------------------------------
    def _marker_label(self) -> None:
        """The light markers' label in the language installed now.  VTK's own fonts have no Hangul:
        in Korean it is drawn from the first font file with Hangul that VTK draws it from; where
        there is none, it says q0 (the light's position and number), the same in every language."""
        label = tr("SceneView", "light {index}")
        font = None
        if current_language() != "en":
            font = next((f for f in hangul_font_files() if draws(f, label.format(index=0))), None)
        self.overlay.markers.font_file = font
        self.overlay.markers.label = label if current_language() == "en" or font is not None else "q{index}"

    def retranslate(self) -> None:
        """The light markers' label in the language installed now (`language.retranslate` calls this)."""
        self._marker_label()
        if self.mesh is not None:
            self.render()

    def close_view(self) -> None:
        """Release the scene, the overlay and the interactor (idempotent)."""
        if self._closed:
            return
        self._closed = True
        self._unsubscribe()
        self.scene.render_callback = None
        self.stills.cancel(self._key)
        if self._own_stills:
            self.stills.close()
        self.overlay.clear()
        self.plotter.removeEventFilter(self.input)
        self.scene.close()
        self.plotter.close()
        LIVE_INTERACTORS.discard(self.plotter)

    def closeEvent(self, ev: QtGui.QCloseEvent) -> None:  # noqa: N802
        self.close_view()
        super().closeEvent(ev)


