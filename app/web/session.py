"""One browser tab's lab: a trame server around one ShadingState, one mesh and one ShadingScene.

Owned here: the page (`build_page`: the remote 3-D view, the lighting panel made from the
option declarations, the lights, the HW#21 report, the files) and the glue between the page's
state keys and the ShadingState.  The scene is the render layer's `ShadingScene` in an
offscreen window (EGL), and trame-vtk's remote view sends its frames to the browser: the
project's own light loop draws every pixel.  The view's mouse and the level of detail (a
stand-in while a drag lasts, the exact still frame after) are `detail.ViewDetail`'s; a click
shows the readout and the picked point's arrows (the render layer's `Overlay`, as the window);
frames go out once encoded (`delivery.FrameDelivery`).  `Session.start` serves it (a blocking
call); `process.py` runs one in a session process of `shading-lab web` (launcher.py).
"""
from __future__ import annotations

import asyncio
from typing import Any

from trame.app import get_server
from trame.ui.vuetify3 import SinglePageWithDrawerLayout
from trame.widgets import client, html
from trame.widgets import vtk as vtk_widgets
from trame.widgets import vuetify3 as v3
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkRenderingCore import vtkRenderWindowInteractor

from meshio_course.convert import load_any
from meshio_course.mesh import CourseMesh
from meshio_course.report import report_lines
from meshio_course.resources import TEAPOT

from ..core.light import Light
from ..core.options import MAX_LIGHTS, STATE_OPTIONS
from ..core.state import ShadingState, ShadingStateError
from ..render.headless import HeadlessView
from ..render.lod import FrameBudget
from ..render.overlays import Overlay
from ..render.scene_pick import ScenePicker
from . import files
from .delivery import FrameDelivery
from .detail import ViewDetail
from .panel import (
    LOG_NOTCHES,
    Control,
    controls,
    from_page,
    light_controls,
    log_position,
    log_value,
    to_page,
)
from .readout import HINT, readout_lines

__all__ = ["Session"]

VIEW_SIZE = (800, 600)
SETTLE = 0.2            # seconds the view's box keeps its size before the remote view mounts
# A slider stands at its value at once, as Vuetify moves it while it is pressed (and as the
# window's do): its 0.3 s glide would repaint the page for every frame of it, in software where
# the browser has no GPU, on the cores that draw the picture.
STILL_SLIDERS = ".v-slider-thumb, .v-slider-track__fill, .v-slider-track__background { transition: none; }"


class Session:
    """A trame server showing `mesh` under `state` (a new server of its own each time)."""

    def __init__(self, mesh: CourseMesh | None = None, state: ShadingState | None = None,
                 name: str | None = None, client_type: str = "vue3", budget: FrameBudget | None = None) -> None:
        self.server = get_server(name, client_type=client_type)
        self.state = state if state is not None else ShadingState()
        self.mesh = mesh if mesh is not None else load_any(TEAPOT)
        self.mesh_name = "teapot.obj" if mesh is None else "mesh"
        self.view = HeadlessView(self.state, VIEW_SIZE, egl=True)
        self.scene = self.view.scene
        self.window = self.view.window
        self.interactor = vtkRenderWindowInteractor()
        self.interactor.SetRenderWindow(self.window)
        self.interactor.EnableRenderOff()
        self.scene.renderer.AddObserver(vtkCommand.StartEvent, self._follow_size, 10.0)
        self._remote: Any = None
        self._settle: asyncio.TimerHandle | None = None       # the remote view's mounting, once its box has settled
        self.delivery = FrameDelivery(self.server, self.window)
        self.detail = ViewDetail(self.scene, self.window, self.interactor, self.push, budget)
        self.picker = ScenePicker()          # keeps the shaded geometry between clicks
        self.detail.after_sent = self.delivery.after_sent
        self.detail.set_mesh(self.mesh)
        self.overlay = Overlay(self.scene.renderer)      # the picked point's arrows
        self._echo = False          # True while the page is being set from the state
        self._written: dict[str, Any] = {}      # each control's key: what the state last showed there
        self.max_upload = files.MAX_UPLOAD      # bytes of one uploaded mesh
        self._bind()
        self.ui = self.build_page()
        self.state.subscribe(self._state_changed)
        self._show_state()

    # -- the state and the page --------------------------------------------------
    @property
    def page(self) -> Any:
        """The trame state of the page (its keys: the controls, error, report, readout, ...)."""
        return self.server.state

    def _follow_size(self, *_: object) -> None:
        """The scene's size is the page's, also while a stand-in's frame is drawn smaller."""
        w, h = self.window.GetSize()
        if w > 0 and h > 0:
            self.view.size = (w, h)
        pw, ph = self.delivery.page_size() or (w, h)
        if (pw, ph) != self.scene.viewport_size and pw > 0 and ph > 0:
            self.scene.set_viewport_size(pw, ph)

    def _state_changed(self, changed: set[str]) -> None:
        if self.overlay.probe is not None:        # the arrows and the readout belong to the old state
            self.overlay.show_vectors(None)
            self.page.readout = HINT
        self._show_state()                      # the new frame first (a heavy mesh's stand-in), then
        self.detail.after_sent(self.detail.ask_still)       # its still frame, once that frame has gone

    def _show_state(self, force: bool = False) -> None:
        """Every control shown as the state says (without echoing back into the state): the
        keys whose value the state changed since they were last shown, or all with `force`.
        A key the state did not change keeps what the page sent, so that of several keys that
        came in one update, each still reaches its change callback."""
        self._echo = True
        if force:
            self._written.clear()
        try:
            with self.page:
                for c in controls():
                    self._show(c, getattr(self.state, c.option.name))
                self._show_light()
                self.page.n_lights = len(self.state.lights)
        finally:
            self._echo = False
        self.push()

    def _show(self, c: Control, value: Any) -> None:
        self._put(c.key, to_page(c.option, value))
        if c.widget == "log":
            self._put(c.key + "_notch", log_position(c.option, value))

    def _put(self, key: str, value: Any) -> None:
        if key not in self._written or self._written[key] != value:
            self.page[key] = value
            self._written[key] = value

    def _show_light(self) -> None:
        lights = self.state.lights
        index = min(int(self.page.light_index or 0), len(lights) - 1)
        self.page.light_index = index
        self.page.light_items = [{"title": f"light {i}", "value": i} for i in range(len(lights))]
        for c in light_controls():
            self._show(c, getattr(lights[index], c.option.name))

    def _bind(self) -> None:
        p = self.page
        p.error = ""
        p.readout = HINT
        p.report = "\n".join(report_lines(self.mesh))
        p.light_index = 0
        p.picture_width, p.picture_height = 800, 600
        for c in controls():
            self._bind_one(c, lambda name, value: self.state.update(**{name: value}))
        for c in light_controls():
            self._bind_one(c, lambda name, value: self.state.set_light(int(self.page.light_index), **{name: value}))
        p.change("light_index")(self._light_picked)
        p.change("view_box")(self._box_sized)

    def _light_picked(self, **_: Any) -> None:
        if self._echo:
            return
        self._show_state()
        if self.overlay.probe is not None:        # the arrows show the light picked in the panel
            self._show_vectors(self.overlay.probe)
            self.push()

    def _bind_one(self, c: Control, apply) -> None:
        def changed(**_: Any) -> None:
            if self._echo:
                return
            self._set(c, apply, from_page(c.option, self.page[c.key]))

        def notch_changed(**_: Any) -> None:
            notch = self.page[c.key + "_notch"]
            if self._echo or notch == log_position(c.option, getattr(self.state, c.option.name)):
                return      # the slider already stands for the value (an exact one from the field)
            self._set(c, apply, log_value(c.option, self.page[c.key + "_notch"]))
        self.page.change(c.key)(changed)
        if c.widget == "log":
            self.page.change(c.key + "_notch")(notch_changed)

    def _set(self, c: Control, apply, value: Any) -> None:
        try:
            apply(c.option.name, value)
            self.page.error = ""
        except ShadingStateError as e:
            self.page.error = str(e)
            if c.widget != "text":      # a text being typed stays; any other control goes back
                self._show_state(force=True)

    def push(self) -> None:
        """Send a new frame of the scene to the browser."""
        if self._remote is not None:
            stand_in = (self.scene.lod_shown or self.detail.heavy) and not self.scene.still_shown
            self.delivery.detail(stand_in)      # a passing frame: smaller and coarser
            self._remote.update()
            self.delivery.pushed()          # sent once encoded, not half a second later

    def _box_sized(self, view_box: Any = None, **_: Any) -> None:
        """The page's box for the 3-D view has a size (the page's size observer says): mount
        the remote view once the box has kept it SETTLE seconds.  A remote view waits, as it
        mounts, for a frame of exactly its size then; had its box changed size since (the
        drawer and the toolbar taking their places), it would wait for ever."""
        if not view_box or self.page.view_ready:
            return
        if self._settle is not None:
            self._settle.cancel()           # it changed again: its layout is still being made
        self._settle = asyncio.get_event_loop().call_later(SETTLE, self._show_view)

    def _show_view(self) -> None:
        self._settle = None
        with self.page:
            self.page.view_ready = True
        self.detail.ask_still()       # a heavy mesh's first still frame, now that the loop runs

    def drag_start(self) -> None:
        """A slider's drag begins: a large mesh is drawn by its stand-in until it ends."""
        self.detail.set_interacting(True)

    def drag_end(self) -> None:
        self.detail.set_interacting(False)

    # -- actions ---------------------------------------------------------------
    def on_click(self, event: Any = None) -> None:
        """A click on the view: the readout of the pixel clicked (the event's position counts
        rows from the bottom, in the view's pixels)."""
        if not isinstance(event, dict) or "position" not in event or self.detail.dragged:
            return              # the view sends a click at the end of a drag too: no pick then
        w, h = self.scene.viewport_size
        size = event.get("size") or [w, h]
        x = float(event["position"]["x"]) * w / max(float(size[0]), 1.0)
        y_up = float(event["position"]["y"]) * h / max(float(size[1]), 1.0)
        # a heavy mesh is picked on the full mesh (its own fit), never on its stand-in
        full = self.detail.full_mesh if self.detail.heavy else None
        probe = self.picker.pick(self.scene, int(x), int(h - 1 - y_up), full)
        self.page.readout = "\n".join(readout_lines(probe, self.state))
        self._show_vectors(probe)
        self.push()

    def _show_vectors(self, probe: dict | None) -> None:
        """The arrows l, v, n, r (or h) at the picked point, of the light picked in the panel."""
        self.overlay.show_vectors(probe, light=int(self.page.light_index or 0),
                                  halfway=self.state.specular == "blinn")

    def add_light(self) -> None:
        if len(self.state.lights) < MAX_LIGHTS:
            self.state.update(lights=(*self.state.lights, Light()))
            self.page.light_index = len(self.state.lights) - 1
            self._show_state()

    def remove_light(self) -> None:
        lights = list(self.state.lights)
        if len(lights) > 1:
            del lights[int(self.page.light_index)]
            self.page.light_index = max(0, int(self.page.light_index) - 1)
            self.state.update(lights=lights)

    def reset(self) -> None:
        self.state.reset()

    def set_mesh(self, mesh: CourseMesh, name: str) -> None:
        """Show `mesh` (kept only if the scene can draw it: else the previous model stays)."""
        self.detail.set_mesh(mesh)
        self.overlay.show_vectors(None)
        self.page.readout = HINT
        self.mesh, self.mesh_name = mesh, name
        self.page.report = "\n".join(report_lines(mesh))
        self.page.mesh_name = name
        self.push()

    def _mesh_uploaded(self, mesh_upload: Any = None, **_: Any) -> None:
        if mesh_upload:
            self.upload_mesh(mesh_upload)

    def _state_uploaded(self, state_upload: Any = None, **_: Any) -> None:
        if state_upload:
            self.upload_state(state_upload)

    def upload_mesh(self, upload: Any) -> None:
        name, content = files.upload_parts(upload)
        try:
            self.set_mesh(files.read_upload(name, content, self.max_upload), files.safe_name(name))
            self.page.error = ""
        except (files.UploadError, ValueError) as e:
            self.page.error = " ".join(str(e).split())
        self.page.mesh_upload = None

    def upload_state(self, upload: Any) -> None:
        name, content = files.upload_parts(upload)
        try:
            new = files.state_from_upload(name, content)
            self.state.update(**{k: getattr(new, k) for k in STATE_OPTIONS})
            self.page.error = ""
        except files.UploadError as e:
            self.page.error = str(e)
        self.page.state_upload = None

    def picture(self) -> str:
        """The URL of the PNG at the chosen size (a wslink attachment)."""
        try:
            png = files.picture_png(self.mesh, self.state, int(self.page.picture_width),
                                    int(self.page.picture_height))
        except (files.UploadError, ValueError) as e:
            self.page.error = str(e)
            png = b""
        return self.server.protocol.addAttachment(png)

    def state_file(self) -> str:
        return self.server.protocol.addAttachment(files.state_json(self.state).encode())

    # -- the page ----------------------------------------------------------------
    def build_page(self) -> Any:
        server, ctrl = self.server, self.server.controller
        server.trigger("picture")(self.picture)
        server.trigger("state_file")(self.state_file)
        server.state.change("mesh_upload")(self._mesh_uploaded)
        server.state.change("state_upload")(self._state_uploaded)
        server.state.mesh_name = self.mesh_name
        with SinglePageWithDrawerLayout(server) as layout:
            layout.title.set_text("Shading Lab")
            client.Style(STILL_SLIDERS)
            layout.footer.hide()
            with layout.toolbar:
                v3.VSpacer()
                html.Span("{{ mesh_name }}", classes="mx-2")
                v3.VBtn("Reset", click=self.reset, id="reset")
            with layout.drawer as drawer:
                drawer.width = 360
                with v3.VContainer(classes="pa-2"):
                    v3.VAlert(v_show="error", text=("error",), type="error", density="compact", id="error")
                    for c in controls():
                        _control(c, self.drag_start, self.drag_end)
                    html.Div("Lights", classes="text-subtitle-1 mt-2")
                    with v3.VRow(dense=True):
                        v3.VSelect(v_model=("light_index", 0), items=("light_items", []), density="compact",
                                   hide_details=True, id="light_index")
                        v3.VBtn("+", click=self.add_light, id="add_light", disabled=("n_lights >= 8",))
                        v3.VBtn("-", click=self.remove_light, id="remove_light", disabled=("n_lights <= 1",))
                    for c in light_controls():
                        _control(c, self.drag_start, self.drag_end)
                    html.Div("Files", classes="text-subtitle-1 mt-2")
                    v3.VFileInput(v_model=("mesh_upload", None), label="open a mesh", density="compact",
                                  id="mesh_upload", hide_details=True)
                    v3.VFileInput(v_model=("state_upload", None), label="load a state (JSON)", density="compact",
                                  id="state_upload", accept=".json", hide_details=True)
                    with v3.VRow(dense=True):
                        v3.VTextField(v_model_number=("picture_width", 800), label="width", type="number",
                                      density="compact", hide_details=True, id="picture_width")
                        v3.VTextField(v_model_number=("picture_height", 600), label="height", type="number",
                                      density="compact", hide_details=True, id="picture_height")
                    v3.VBtn("Download PNG", id="download_png",
                            click="utils.download('shading-lab.png', trigger('picture'), 'image/png')")
                    v3.VBtn("Download state", id="download_state",
                            click="utils.download('state.json', trigger('state_file'), 'application/json')")
                    html.Div("Picked point", classes="text-subtitle-1 mt-2")
                    html.Pre("{{ readout }}", id="readout", style="font-size: 11px; white-space: pre-wrap")
                    html.Div("HW#21 report", classes="text-subtitle-1 mt-2")
                    html.Pre("{{ report }}", id="report", style="font-size: 11px; white-space: pre-wrap")
            with layout.content:
                with v3.VContainer(fluid=True, classes="pa-0 fill-height"), client.SizeObserver("view_box"):
                    self._remote = vtk_widgets.VtkRemoteView(self.window, ref="view", interactive_ratio=1,
                                                             v_if=("view_ready", False),
                                                             enable_picking=True, picking_modes=("modes", ["click"]),
                                                             click=(self.on_click, "[$event]"),
                                                             still_quality=100, interactive_quality=80)
                    ctrl.view_update = self._remote.update
        return layout

    def start(self, host: str = "127.0.0.1", port: int = 0, idle: int = 0, **kwargs: Any) -> Any:
        """Serve the page (blocking unless kwargs say otherwise); `idle` seconds without a
        client stop it (0: never)."""
        return self.server.start(host=host, port=port, open_browser=False, show_connection_info=False,
                                 timeout=idle, **kwargs)

    def close(self) -> None:
        self.detail.close()
        self.overlay.clear()
        self.view.close()


def _control(c: Control, start: Any = None, end: Any = None) -> None:
    """The page's control for `c`; a slider's drag calls `start` and `end` (the level of detail)."""
    o = c.option
    tip = o.tip()
    if c.widget == "slider":
        lo, hi = o.widget_range
        v3.VSlider(v_model_number=(c.key, o.default), min=lo, max=hi, step=o.step or 0.01, label=c.label,
                   density="compact", hide_details=True, thumb_label=True, id=c.key, title=tip, start=start, end=end)
    elif c.widget == "log":
        with v3.VRow(dense=True, classes="align-center"):
            v3.VSlider(v_model_number=(c.key + "_notch", 0), min=0, max=LOG_NOTCHES, step=1, label=c.label,
                       density="compact", hide_details=True, id=c.key + "_notch", title=tip, start=start, end=end)
            v3.VTextField(v_model_number=(c.key, o.default), type="number", density="compact", hide_details=True,
                          style="max-width: 90px", id=c.key, title=tip)
    elif c.widget == "select":
        v3.VSelect(v_model=(c.key, o.default), items=(c.key + "_items", c.items()), label=c.label, density="compact",
                   hide_details=True, id=c.key, title=tip)
    elif c.widget == "switch":
        v3.VSwitch(v_model=(c.key, o.default), label=c.label, density="compact", hide_details=True, id=c.key,
                   title=tip, color="primary")
    else:
        v3.VTextField(v_model=(c.key, to_page(o, o.default)), label=c.label, density="compact", hide_details=True,
                      id=c.key, title=tip)
