"""The VTK scene: one ShadingState drives a vtkProperty, the scene's lights and the camera.

Owned here: `ShadingScene` (the surface actors, the lights and the camera of one
vtkRenderer, kept in step with the state).  It builds on the core (the formula, the
cameras, what is shaded) and on its render neighbours: the material's VTK numbers
(`vtk_lighting`), the camera placement (`vtk_camera`), the light loop (`light_loop`), the
drawable meshes (`drawable.DrawableMesh`: the full mesh and its interaction stand-in,
`stand_ins`) and culling (`cull`); never on the oracle it is tested against.  No Qt here.

How the formula (`core.phong`) reaches the screen:

* flat and phong: VTK rasterises and interpolates, the fragment shader's light loop is the
  scene's own (`light_loop`), fed with the property numbers of `vtk_lighting`; shininess
  goes through a custom uniform (vtkProperty clamps SpecularPower to 128).
* v: VTK takes v = normalize(-vertexVC), the viewer at the view origin; `vtk_camera` makes
  the course camera's view x projection the depth flip, so v = (c - p)/|c - p| as the
  lecture says.
* Normals are pre-scaled so that VTK's normal matrix maps them to unit world normals
  (`DrawableMesh.place`); `flat` uses each face's geometric normal as cell data.
* `gouraud`: VTK's OpenGL2 mapper lights per fragment whatever the property says, so the
  formula is evaluated at each vertex (`DrawableMesh.paint_gouraud`) and drawn unlit by a
  second actor whose 8-bit colours the GPU interpolates; the orbit camera moving repaints.
* terms: isolating a term sets the other strengths to 0 (both paths).
"""
from __future__ import annotations

import time
from collections.abc import Callable

import numpy as np
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL backend)
from numpy.typing import ArrayLike
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer, vtkTexture

from meshio_course.mesh import CourseMesh

from ..core.camera import model_matrix_for, orbit_clipping
from ..core.geometry import points_to_world, shading_geometry
from ..core.state import ShadingState
from ._vtk import still_texture, vtk_matrix
from .cull import CULL_FACES, VisibleCells
from .drawable import DrawableMesh
from .light_loop import SceneLights
from .lod import FrameBudget
from .mesh_plan import MeshPlan, plan_mesh
from .stand_ins import InteractionStandIns
from .vtk_camera import camera_pose, place_camera
from .vtk_lighting import MAX_SPECULAR_POWER, vtk_values

__all__ = ["ShadingScene"]

_MATERIAL_FIELDS = {"ka", "kd", "ks", "shininess", "specular", "color", "ka_color", "kd_color",
                    "ks_color", "terms", "lights"}
_GEOMETRY_FIELDS = {"normals_source", "crease_angle"}


class ShadingScene:
    """The surface of one mesh in `renderer`, shaded as `state` says, kept in step with it.

    Attributes: `renderer`, `state`, `mesh`, `lights` (the SceneLights: the vtkLights and
    the shader's light loop), `actor` (flat and phong; its `property` carries the mapping),
    `gouraud_actor` (unlit, per-vertex colours), `model_matrix` (4x4 numpy),
    `orbit_eye` (where the orbit camera stands; None: at the state's camera_position),
    `render_callback` (called after each change; None by default).
    The scene removes the renderer's other lights and turns automatic light
    creation off: the host must not add lights of its own.
    """

    def __init__(self, state: ShadingState, renderer: vtkRenderer | None = None):
        self.state = state
        self.renderer = renderer if renderer is not None else vtkRenderer()
        self.render_callback: Callable[[], None] | None = None
        self.mesh: CourseMesh | None = None
        self.model_override: np.ndarray | None = None
        self._size = (800, 600)
        self._model = np.eye(4)
        self._full: DrawableMesh | None = None      # the mesh as it is shaded
        self._shown: DrawableMesh | None = None     # on screen: the full mesh or its stand-in
        self.interacting = False
        self._stand_ins = InteractionStandIns()     # the stand-in while interacting (`current`)
        self._still: vtkTexture | None = None         # a still frame shown instead of the surface (see show_still)
        self.orbit_eye: np.ndarray | None = None      # the orbit eye when not at the camera_position
        self._visible = VisibleCells()   # the full surface cut to the faces this view can see
        self.triangles_drawn = 0         # what the last frame rasterized (after culling)
        self.cull_seconds = 0.0          # what culling took in the last frame

        r = self.renderer
        r.RemoveAllLights()
        r.AutomaticLightCreationOff()
        self._mapper = vtkPolyDataMapper()
        self._mapper.SetInputData(vtkPolyData())
        self._mapper.ScalarVisibilityOff()
        self.actor = vtkActor()
        self.actor.SetMapper(self._mapper)
        self.property = self.actor.GetProperty()
        self.lights = SceneLights(r, self.actor)

        self._gmapper = vtkPolyDataMapper()
        self._gmapper.SetInputData(vtkPolyData())
        self._gmapper.ScalarVisibilityOn()
        self._gmapper.SetColorModeToDirectScalars()
        self._gmapper.SetScalarModeToUsePointData()
        self.gouraud_actor = vtkActor()
        self.gouraud_actor.SetMapper(self._gmapper)
        gp = self.gouraud_actor.GetProperty()
        gp.LightingOff()
        gp.SetAmbient(1.0)
        gp.SetDiffuse(0.0)
        gp.SetSpecular(0.0)
        for a in (self.actor, self.gouraud_actor):
            a.VisibilityOff()
            r.AddActor(a)

        self._observers = [(r, r.AddObserver(vtkCommand.StartEvent, self._before_render))]
        self._unsubscribe: Callable[[], None] | None = state.subscribe(self._on_state)
        self._apply_material()
        self._apply_camera()
        self._apply_view()

    # -- public API -------------------------------------------------------------
    @property
    def lod_budget(self) -> FrameBudget | None:
        """The FrameBudget that sizes the stand-ins while interacting (None: never any)."""
        return self._stand_ins.budget

    @lod_budget.setter
    def lod_budget(self, budget: FrameBudget | None) -> None:
        self._stand_ins.budget = budget

    @property
    def _camera(self):
        return self.renderer.GetActiveCamera()   # looked up each time: a host may replace it

    @property
    def model_matrix(self) -> np.ndarray:
        return self._model.copy()

    @property
    def viewport_size(self) -> tuple[int, int]:
        return self._size

    def set_mesh(self, mesh: CourseMesh | MeshPlan) -> None:
        """Show `mesh`, or what a `MeshPlan` draws (checked already: a heavy mesh's stand-in);
        if a mesh cannot be drawn, raise and keep the previous one."""
        plan = mesh if isinstance(mesh, MeshPlan) else plan_mesh(mesh, self.state)
        mesh = plan.drawn
        points, faces, normals = shading_geometry(mesh, self.state)
        self.mesh = mesh
        self._set_geometry(points, faces, normals)
        self._apply_view()
        self._changed()

    def set_viewport_size(self, width: int, height: int) -> None:
        width, height = int(width), int(height)
        if width < 1 or height < 1:
            return
        if (width, height) != self._size:
            self.show_still(None)
            self._size = (width, height)
            self._update_model()
            self._request_lod()        # the budget follows the window's pixel count
            self._changed()

    def set_model_override(self, matrix: ArrayLike | None) -> None:
        """Use `matrix` (4x4) as the model matrix instead of the camera mode's fit (None: off)."""
        self.model_override = None if matrix is None else np.array(matrix, dtype=np.float64)
        self._update_model()
        self._changed()

    def reset_camera(self) -> None:
        self._apply_camera(force=True)
        self._changed()

    def set_orbit_eye(self, eye: ArrayLike | None) -> None:
        """Put the orbit camera's eye at `eye` (None: at the state's `camera_position`); the
        state is not changed, so the course camera's picture never depends on orbiting."""
        self.orbit_eye = None if eye is None else np.array(eye, dtype=np.float64).reshape(3)
        if self.state.camera == "orbit":
            self.show_still(None)
            self._apply_camera(force=True)
            self._changed()

    def model_corners(self) -> np.ndarray:
        """The 8 corners of the model's bounding box in the orbit camera's world (the model
        matrix with aspect 1); the unit cube's before a mesh is shown."""
        if self._full is None:
            lo, hi, M = -np.ones(3), np.ones(3), np.eye(4)
        else:
            lo, hi = self._full.points.min(axis=0), self._full.points.max(axis=0)
            M = model_matrix_for(self._full.points, "orbit", 1.0)
        corners = np.array([[(lo, hi)[(k >> i) & 1][i] for i in range(3)] for k in range(8)])
        return points_to_world(M, corners)

    def eye(self) -> np.ndarray:
        """The viewer c the formula uses: the camera's position in orbit, the state's in course."""
        if self.state.camera == "orbit":
            return np.array(self._camera.GetPosition())
        return np.asarray(self.state.camera_position, dtype=np.float64)

    def close(self) -> None:
        if self._unsubscribe is not None:
            self._unsubscribe()
            self._unsubscribe = None
        for obj, tag in self._observers:
            obj.RemoveObserver(tag)
        self._observers = []
        for a in (self.actor, self.gouraud_actor):
            self.renderer.RemoveActor(a)
        self.lights.close()
        self.render_callback = None
        self._stand_ins.close()

    # -- state -> VTK -----------------------------------------------------------
    def _on_state(self, changed: set[str]) -> None:
        self.show_still(None)          # a still frame shows one state: any change drops it
        if changed & _GEOMETRY_FIELDS and self.mesh is not None:
            points, faces, normals = shading_geometry(self.mesh, self.state)
            self._set_geometry(points, faces, normals)
        if "camera" in changed:
            self._update_model()
            self._apply_camera(force=True)
        elif "camera_position" in changed:
            self._apply_camera(force=True)
        if changed & _MATERIAL_FIELDS:
            self._apply_material()
        self._apply_view()
        self._changed()

    def _changed(self) -> None:
        if self.state.interpolation == "gouraud":
            self._update_gouraud()
        cb = self.render_callback
        if cb is not None:
            cb()

    def _apply_material(self) -> None:
        v = vtk_values(self.state)
        p = self.property
        p.SetAmbient(v["ambient"])
        p.SetDiffuse(v["diffuse"])
        p.SetSpecular(v["specular"])
        p.SetAmbientColor(*v["ambient_color"])
        p.SetDiffuseColor(*v["diffuse_color"])
        p.SetSpecularColor(*v["specular_color"])
        p.SetSpecularPower(min(v["specular_power"], MAX_SPECULAR_POWER))
        self.lights.apply(self.state)

    def _apply_view(self) -> None:
        st = self.state
        has_mesh = self.mesh is not None and self._still is None
        g = st.interpolation == "gouraud"
        self.actor.SetVisibility(has_mesh and not g)
        self.gouraud_actor.SetVisibility(has_mesh and g)
        if st.interpolation == "flat":
            self.property.SetInterpolationToFlat()
            if self._shown is not None:
                self._shown.ensure_cell_normals()
        else:
            self.property.SetInterpolationToPhong()
        for a in (self.actor, self.gouraud_actor):
            pr = a.GetProperty()
            if st.representation == "wireframe":
                pr.SetRepresentationToWireframe()
            else:
                pr.SetRepresentationToSurface()
        self.renderer.SetBackground(*st.background)

    def _apply_camera(self, force: bool = False) -> None:
        place_camera(self._camera, self.state, self.orbit_eye)
        self._course_pose = camera_pose(self._camera)

    def _before_render(self, obj=None, event=None) -> None:
        """Keep the course camera fixed; follow the orbit camera (clipping, Gouraud colours);
        give the light loop the lights in this frame's view coordinates."""
        if self.state.camera == "course":
            cam = self._camera
            if camera_pose(cam) != self._course_pose or not cam.GetUseExplicitProjectionTransformMatrix():
                self._apply_camera()
        else:
            self._camera.SetClippingRange(*orbit_clipping(self._camera.GetPosition()))
            if self.state.interpolation == "gouraud":
                eye = self.eye()
                used = self._shown.eye_used if self._shown is not None else None
                if used is None or not np.array_equal(eye, used):
                    self._update_gouraud()
        self.lights.before_render(self._camera)
        self._cull()

    def _cull(self) -> None:
        """Hand the mappers only the faces that can cover a pixel centre (`cull.py`) when the
        full surface of a large mesh is drawn filled without multisampling; else all of it."""
        s = self._shown
        self.cull_seconds = 0.0
        self.triangles_drawn = 0 if s is None or self._still is not None else len(s.faces)
        if s is None:
            return
        win = self.renderer.GetRenderWindow()
        w, h = self.renderer.GetSize()
        if not (s is self._full and len(s.faces) >= CULL_FACES and self._still is None and w > 0 and h > 0
                and self.state.representation == "surface" and win is not None and win.GetMultiSamples() == 0):
            s.ensure_cells()
            self._inputs(s.poly, s.gpoly)
            return
        t0 = time.perf_counter()
        mvp = self.clip_matrix(w, h)
        self._visible.update((s, mvp.tobytes(), w, h), s.points, s.faces, mvp, (w, h), s.poly, s.gpoly,
                             s.cell_normals)
        self._inputs(self._visible.poly, self._visible.gpoly)
        self.cull_seconds = time.perf_counter() - t0
        self.triangles_drawn = len(self._visible.keep)

    def clip_matrix(self, width: int, height: int) -> np.ndarray:
        """The 4x4 matrix VTK takes model points to clip coordinates with, in a view of
        `width` x `height` (projection x view x model)."""
        P = self._camera.GetCompositeProjectionTransformMatrix(width / height, -1.0, 1.0)
        return np.array([[P.GetElement(i, j) for j in range(4)] for i in range(4)]) @ self._model

    def _inputs(self, poly, gpoly) -> None:
        if self._mapper.GetInput() is not poly:
            self._mapper.SetInputData(poly)
        if self._gmapper.GetInput() is not gpoly:
            self._gmapper.SetInputData(gpoly)

    # -- geometry ---------------------------------------------------------------
    def _set_geometry(self, points, faces, normals) -> None:
        self._full = DrawableMesh(points, faces, normals)
        self._stand_ins.forget()
        self._show(self._full)
        self._update_model()
        self._request_lod()

    def _show(self, surface) -> None:
        self._shown = surface
        if len(surface.faces) < CULL_FACES:      # never culled: its cells now
            surface.ensure_cells()
        if self.state.interpolation == "flat":
            surface.ensure_cell_normals()
        self._mapper.SetInputData(surface.poly)
        self._gmapper.SetInputData(surface.gpoly)

    @property
    def _poly(self):
        return self._shown.poly if self._shown is not None else None

    @property
    def lod_shown(self) -> bool:
        """True while the level-of-detail stand-in is on screen."""
        return self._shown is not None and self._shown is self._stand_ins.current

    def set_interacting(self, flag: bool) -> None:
        """Draw the stand-in while the user turns the camera or drags a slider (when the mesh
        is large for the viewport and the stand-in is ready), the full mesh when still."""
        self.interacting = bool(flag)
        if self.interacting:
            self.show_still(None)
        if self._full is None:
            return
        lod = self._stand_ins.for_interaction(self._full, self._model) if self.interacting else None
        target = lod if lod is not None else self._full
        if target is not self._shown:
            self._show(target)
            self._changed()

    def refresh_lod(self) -> None:
        """After a frame while interacting: follow the budget, which keeps learning from these
        frames.  A stand-in of the size it now asks for is computed in the background and
        swapped in at a later frame (refined when frames came out cheaper, coarsened when
        dearer)."""
        if not self.interacting or self._full is None or self._still is not None:
            return
        lod = self._stand_ins.newer(self._full, self._model)
        if lod is not None:          # interacting: the new stand-in goes on screen at once
            self._show(lod)

    def _request_lod(self) -> None:
        """Start computing the stand-in in the background when the mesh is large enough."""
        if self._full is not None:
            self._stand_ins.request(self._full)

    @property
    def still_shown(self) -> bool:
        """True while a still frame (show_still) is the picture."""
        return self._still is not None

    @property
    def triangles_shown(self) -> int:
        """Triangles of the surface on screen, the full mesh or its stand-in (0 while a still
        frame stands in); `triangles_drawn` is what the last frame rasterized after culling."""
        if self._still is not None or self._shown is None:
            return 0
        return int(len(self._shown.faces))

    def show_still(self, image: np.ndarray | None) -> None:
        """Show `image` ((h, w, 3) uint8 at the viewport's size, row 0 on top) as the picture,
        pixel for pixel, instead of drawing the surface; None draws the surface again.  The
        overlays are drawn on top of it.  Any change of the state, the size, the orbit eye or
        an interaction drops it (it showed one of them)."""
        r = self.renderer
        if image is None:
            if self._still is not None:
                self._still = None
                r.TexturedBackgroundOff()
                r.SetBackgroundTexture(None)  # type: ignore[arg-type]
                self._apply_view()
            return
        texture = still_texture(image)
        self._still = texture
        r.SetBackgroundTexture(texture)
        r.TexturedBackgroundOn()
        self.actor.VisibilityOff()
        self.gouraud_actor.VisibilityOff()

    def wait_for_lod(self, timeout: float | None = None) -> bool:
        """Block until the stand-in is computed (tests, benchmarks); True when there is one."""
        return self._full is not None and self._stand_ins.wait(self._full, timeout)

    def _update_model(self) -> None:
        if self._full is None:
            return
        if self.model_override is not None:
            M = self.model_override
        else:
            w, h = self._size
            M = model_matrix_for(self._full.points, self.state.camera, w / h)
        self._model = M
        vm = vtk_matrix(M)
        for a in (self.actor, self.gouraud_actor):
            a.SetUserMatrix(vm)
        for s in (self._full, self._stand_ins.current):
            if s is not None:
                s.place(M)

    def _update_gouraud(self) -> None:
        s = self._shown
        if s is not None and s.model is not None:
            s.paint_gouraud(self.state, self.eye())
