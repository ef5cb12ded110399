"""A session's level of detail and its view's mouse: `ViewDetail`, the window's budget in the page.

As in the window (`qt/view/scene_view.py`, `qt/view/view_input.py`): a `render.lod.FrameBudget`
learns from every frame the session's render window draws how long a frame takes here;
`render.mesh_plan.plan_mesh` decides once per mesh how it is drawn.  A drag on the remote view
(the orbit camera turned by `core.camera.orbit_turn`, as the window's) or on a slider is an
interaction: the scene draws the mesh's stand-in (`ShadingScene.set_interacting`), and the
end of it draws the full mesh.  A heavy mesh (even a still frame would miss the budget) is
drawn by its stand-in always, and its full mesh's still frames come from
`render.still_renderer.StillRenderer` (a thread of its own), handed to the server's event loop
and shown pixel for pixel (`ShadingScene.show_still`).  No trame import here.
"""
from __future__ import annotations

import asyncio
import queue
import time
from collections.abc import Callable
from typing import Any

import numpy as np
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkInteractionStyle import vtkInteractorStyleUser
from vtkmodules.vtkRenderingCore import vtkRenderWindow, vtkRenderWindowInteractor

from meshio_course.mesh import CourseMesh

from ..core.camera import CLICK_SLOP, TURN_DEGREES_PER_PIXEL, ZOOM_PER_NOTCH, orbit_turn, zoom_in_view
from ..render.lod import FrameBudget
from ..render.mesh_plan import MeshPlan, plan_mesh
from ..render.scene import ShadingScene
from ..render.still_renderer import StillRenderer

__all__ = ["ViewDetail"]


class ViewDetail:
    """The budget, the plan of the mesh on screen, the drags and the still frames of one scene.

    `push()` is called whenever the picture changed outside a render the view asked for (a
    turn, a still frame arriving); `budget` None learns one here.  `after_sent(fn)` calls `fn`
    once the frame pushed last has gone to the browser (default: at once): a heavy mesh's still
    frame is asked for only then, as the window draws the stand-in's frame before it asks for
    one, for the still frame's thread would slow that frame down.  The host calls `refresh()`
    after each change of the state.
    """

    def __init__(self, scene: ShadingScene, window: vtkRenderWindow, interactor: vtkRenderWindowInteractor,
                 push: Callable[[], None], budget: FrameBudget | None = None) -> None:
        self.scene, self.window, self.state = scene, window, scene.state
        self.push = push
        self.after_sent: Callable[[Callable[[], None]], None] = lambda fn: fn()
        self.budget = budget if budget is not None else FrameBudget()
        scene.lod_budget = self.budget
        self.plan: MeshPlan | None = None
        self._stills: StillRenderer | None = None
        self._results: queue.Queue = queue.Queue()      # (token, image or None, message) from the still thread
        self._token = 0
        self._loop: asyncio.AbstractEventLoop | None = None
        self._press: tuple[float, float] | None = None
        self._last = (0.0, 0.0)
        self.dragging = False
        self.dragged = False        # the last press and release was a drag, not a click
        self._t0 = 0.0
        self._tags: list[tuple[Any, int]] = [
            (window, window.AddObserver(vtkCommand.StartEvent, self._frame_start)),
            (window, window.AddObserver(vtkCommand.EndEvent, self._frame_end))]
        interactor.SetInteractorStyle(vtkInteractorStyleUser())     # the mouse is ours, as in the window
        self.interactor = interactor
        for event, handler in ((vtkCommand.LeftButtonPressEvent, self._down), (vtkCommand.MouseMoveEvent, self._move),
                               (vtkCommand.LeftButtonReleaseEvent, self._up),
                               (vtkCommand.MouseWheelForwardEvent, lambda *_: self.zoom(1 / ZOOM_PER_NOTCH)),
                               (vtkCommand.MouseWheelBackwardEvent, lambda *_: self.zoom(ZOOM_PER_NOTCH))):
            self._tags.append((interactor, interactor.AddObserver(event, handler)))

    # -- the mesh ------------------------------------------------------------------------
    def set_mesh(self, mesh: CourseMesh) -> MeshPlan:
        """Plan `mesh` under the budget and show it (ValueError, the previous mesh kept, if it
        cannot be drawn); a heavy one's still frames start here."""
        plan = plan_mesh(mesh, self.state, self.budget)
        self.scene.set_mesh(plan)
        self.plan = plan
        self._token += 1
        if plan.heavy:
            if self._stills is None:
                self._stills = StillRenderer(self._done, self._failed)
            self._stills.set_mesh(plan.full(), self._token)
        self.ask_still()
        return plan

    @property
    def heavy(self) -> bool:
        return self.plan is not None and self.plan.heavy

    @property
    def full_mesh(self) -> CourseMesh | None:
        """The mesh itself (never its stand-in)."""
        return self.plan.mesh if self.plan is not None else None

    # -- interaction ------------------------------------------------------------------------
    def set_interacting(self, flag: bool) -> None:
        """A drag starts (the stand-in) or ends (the full mesh; a heavy one's still frame)."""
        if bool(flag) == self.scene.interacting:
            return
        self.scene.set_interacting(flag)
        self.refresh()

    def _position(self) -> tuple[float, float]:
        """The event's position in the page's pixels (the scene's viewport), whatever the size
        the frame being shown was drawn at (a stand-in's frame is drawn smaller: `delivery.py`)."""
        x, y = self.interactor.GetEventPosition()
        (vw, vh), (ww, wh) = self.scene.viewport_size, self.window.GetSize()
        return x * vw / max(ww, 1), y * vh / max(wh, 1)

    def _down(self, *_: Any) -> None:
        self._press = self._last = self._position()
        self.dragged = False

    def _move(self, *_: Any) -> None:
        if self._press is None:
            return
        x, y = self._position()
        if not self.dragging and max(abs(x - self._press[0]), abs(y - self._press[1])) <= CLICK_SLOP:
            return
        if self.state.camera != "orbit":
            return           # the course camera is fixed, as in the window
        if not self.dragging:
            self.dragging = True
            self.set_interacting(True)
        dx, dy = x - self._last[0], y - self._last[1]       # rows count from the bottom here
        self._last = (x, y)
        self.turn(-TURN_DEGREES_PER_PIXEL * dx, -TURN_DEGREES_PER_PIXEL * dy)

    def _up(self, *_: Any) -> None:
        self._press = None
        if self.dragging:
            self.dragging = False
            self.dragged = True
            self.set_interacting(False)

    @property
    def orbit_eye(self) -> np.ndarray:
        eye = self.scene.orbit_eye
        return np.array(self.state.camera_position if eye is None else eye, dtype=np.float64)

    def turn(self, d_azimuth: float, d_elevation: float) -> None:
        self.scene.set_orbit_eye(orbit_turn(self.orbit_eye, d_azimuth, d_elevation))
        self.refresh()

    def zoom(self, factor: float) -> None:
        """Nearer (factor < 1) or farther, as the window's wheel (orbit camera only)."""
        if self.state.camera != "orbit":
            return
        w, h = self.scene.viewport_size
        self.scene.set_orbit_eye(zoom_in_view(self.orbit_eye, factor, self.scene.model_corners(), w / max(h, 1)))
        self.refresh()

    # -- the budget -----------------------------------------------------------------------------
    def _frame_start(self, *_: Any) -> None:
        self._t0 = time.perf_counter()

    def _frame_end(self, *_: Any) -> None:
        seconds = time.perf_counter() - self._t0
        w, h = self.window.GetSize()
        # what the rasterizer drew and what that took: culling is not a cost of the triangles
        self.budget.record(self.scene.triangles_drawn, seconds - self.scene.cull_seconds, w * h)
        self.scene.refresh_lod()            # while interacting: the stand-in follows the budget

    # -- still frames of a heavy mesh ---------------------------------------------------------
    def refresh(self) -> None:
        """The picture changed: push its frame, then ask for a heavy mesh's still frame."""
        self.push()
        self.after_sent(self.ask_still)

    def ask_still(self) -> None:
        """The picture changed: ask for the heavy mesh's still frame of it (none while dragging)."""
        if not self.heavy or self._stills is None:
            return
        try:
            self._loop = asyncio.get_running_loop()
        except RuntimeError:
            pass
        self._token += 1
        if self.scene.interacting:
            self._stills.cancel(self)
            return
        self._stills.request(self, self._token, self.state, self.scene.viewport_size, self.scene.orbit_eye)

    def _done(self, key: object, token: int, image: np.ndarray) -> None:      # in the still thread
        self._results.put((token, image, ""))
        self._wake()

    def _failed(self, key: object, token: object, message: str) -> None:      # in the still thread
        self._results.put((token, None, message))
        self._wake()

    def _wake(self) -> None:
        loop = self._loop
        if loop is not None and not loop.is_closed():
            loop.call_soon_threadsafe(self.deliver)

    def deliver(self) -> bool:
        """Show the still frames that arrived (the latest asked for only); True if one was shown."""
        shown = False
        while True:
            try:
                token, image, _message = self._results.get_nowait()
            except queue.Empty:
                break
            if image is not None and token == self._token and not self.scene.interacting:
                self.scene.show_still(image)
                shown = True
        if shown:
            self.push()
        return shown

    def wait_still(self, timeout: float = 60.0) -> bool:
        """Block until the still frame asked for last is shown (tests, benchmarks)."""
        end = time.monotonic() + timeout
        while not self.scene.still_shown and time.monotonic() < end:
            try:
                self._results.put(self._results.get(timeout=max(end - time.monotonic(), 0.01)))
            except queue.Empty:
                break
            self.deliver()
        return self.scene.still_shown

    def close(self) -> None:
        for obj, tag in self._tags:
            obj.RemoveObserver(tag)
        self._tags = []
        if self._stills is not None:
            self._stills.close()
            self._stills = None
