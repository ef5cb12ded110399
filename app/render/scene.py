"""The VTK scene: one ShadingState drives a vtkProperty, a scene vtkLight and the camera.

Owned here: `ShadingScene` (the surface actors, the light and the camera of one
vtkRenderer, kept in step with the state).  It builds on the core (the formula, the
cameras, what is shaded, VTK's lighting numbers) and never on the oracle it is tested
against.  No Qt here.

How the formula reaches VTK's shader (the vtkProperty and vtkLight numbers are
`core.vtk_lighting.vtk_values`, which ParaView's representations share):

* shininess: vtkProperty clamps SpecularPower to 128, so a fragment-shader
  replacement sets VTK's `specularPower` from a custom uniform (any value).
  VTK evaluates max(1e-5, r.v)^s, so for 0 < s < 1 it leaves a floor (1e-5)^s.
* The light is a scene light (a lone headlight would take VTK's n.z shortcut),
  positional with cone angle 180 (not a spot) and no attenuation, or directional
  from q toward the origin.
* v: VTK takes v = normalize(-vertexVC), the viewer at the view-coordinate origin.
  In `course` the view matrix is therefore translate(-c) and the explicit
  projection `core.camera.course_projection(c)`: their product is the depth flip
  (see `core.camera`), while v = (c - p)/|c - p| as the lecture says.
* Normals: the point normals handed to VTK are pre-scaled so that the normal
  matrix (the inverse transpose of the model-view matrix) maps them to unit
  vectors: Phong then interpolates unit world normals and renormalises per
  fragment.  `flat` uses cell normals (each face's geometric normal).
* `gouraud`: VTK's OpenGL2 mapper lights per fragment whatever the property says,
  so true Gouraud is computed here: the formula (`core.phong`) at each vertex, colours
  clamped to [0, 1], drawn unlit by a second actor whose colours the GPU
  interpolates (8 bits per vertex colour).  The camera moving (orbit) recomputes them.
* terms: isolating a term sets the other strengths to 0 (both paths).
"""
from __future__ import annotations

import numpy as np

import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL backend)
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkRenderingCore import vtkActor, vtkLight, vtkPolyDataMapper, vtkRenderer

from ..core.camera import ORBIT_VIEW_ANGLE, course_projection, model_matrix_for, orbit_clipping, orbit_up
from ..core.geometry import normal_matrix, normals_to_world, points_to_world, shading_geometry
from ..core.phong import shade
from ..core.state import ShadingState
from ..core.vtk_lighting import vtk_values
from ._vtk import vtk_cells, vtk_matrix, vtk_points
from .lod import LodCache, lod_target

__all__ = ["ShadingScene"]

_SHININESS_UNIFORM = "shadingLabShininess"
_LIGHT_FIELDS = {"la", "ld", "ls", "light_position", "light_positional"}
_MATERIAL_FIELDS = {"ka", "kd", "ks", "shininess", "color", "ka_color", "kd_color",
                    "ks_color", "terms"} | _LIGHT_FIELDS
_GEOMETRY_FIELDS = {"normals_source", "crease_angle"}


def _face_normals(points, faces) -> np.ndarray:
    """Each face's unit geometric normal (right-hand rule); +z for a face of zero area."""
    fn = np.cross(points[faces[:, 1]] - points[faces[:, 0]], points[faces[:, 2]] - points[faces[:, 0]])
    n = np.linalg.norm(fn, axis=1, keepdims=True)
    return np.divide(fn, n, out=np.tile([0.0, 0.0, 1.0], (len(fn), 1)), where=n > 0)


class ShadingScene:
    """The surface of one mesh in `renderer`, shaded as `state` says, kept in step with it.

    Attributes: `renderer`, `state`, `mesh`, `light` (the scene vtkLight),
    `actor` (lit by VTK: flat and phong; its `property` carries the mapping),
    `gouraud_actor` (unlit, per-vertex colours), `model_matrix` (4x4 numpy),
    `render_callback` (called after each change; None by default).
    The scene removes the renderer's other lights and turns automatic light
    creation off: the host must not add lights of its own.
    """

    def __init__(self, state: ShadingState, renderer=None):
        self.state = state
        self.renderer = renderer if renderer is not None else vtkRenderer()
        self.render_callback = None
        self.mesh = None
        self.model_override = None
        self._size = (800, 600)
        self._model = np.eye(4)
        self._full = None          # _Surface: the mesh as it is shaded
        self._lod = None           # _Surface: its stand-in while interacting (large meshes)
        self._shown = None         # which of the two is on screen
        self.interacting = False
        self.lod_enabled = True
        self._lod_cache = None

        r = self.renderer
        r.RemoveAllLights()
        r.AutomaticLightCreationOff()
        self.light = vtkLight()
        self.light.SetLightTypeToSceneLight()
        self.light.SetConeAngle(180.0)
        self.light.SetAttenuationValues(1.0, 0.0, 0.0)
        self.light.SetFocalPoint(0.0, 0.0, 0.0)
        r.AddLight(self.light)

        self._mapper = vtkPolyDataMapper()
        self._mapper.SetInputData(vtkPolyData())
        self._mapper.ScalarVisibilityOff()
        self.actor = vtkActor()
        self.actor.SetMapper(self._mapper)
        self.property = self.actor.GetProperty()
        sp = self.actor.GetShaderProperty()
        sp.AddFragmentShaderReplacement(
            "//VTK::Normal::Impl", True,
            "//VTK::Normal::Impl\n  specularPower = " + _SHININESS_UNIFORM + ";\n", False)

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
        self._unsubscribe = state.subscribe(self._on_state)
        self._apply_material()
        self._apply_camera()
        self._apply_view()

    # -- public API -------------------------------------------------------------
    @property
    def _camera(self):
        return self.renderer.GetActiveCamera()   # looked up each time: a host may replace it

    @property
    def model_matrix(self) -> np.ndarray:
        return self._model.copy()

    @property
    def viewport_size(self) -> tuple[int, int]:
        return self._size

    def set_mesh(self, mesh) -> None:
        """Show `mesh`; if it cannot be built, raise and keep the previous one."""
        p0, f0 = np.asarray(mesh.points), np.asarray(mesh.faces)
        if p0.ndim != 2 or p0.shape[1] != 3 or f0.ndim != 2 or f0.shape[1] != 3:
            raise ValueError("the mesh needs (n, 3) points and (m, 3) faces")
        if p0.shape[0] == 0 or f0.shape[0] == 0:
            raise ValueError("the mesh has no faces to draw")
        if f0.min() < 0 or f0.max() >= p0.shape[0]:
            raise ValueError("a face refers to a vertex that does not exist")
        if not np.all(np.isfinite(p0)):
            raise ValueError("the mesh has coordinates that are not finite numbers")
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
            self._size = (width, height)
            self._update_model()
            self._request_lod()        # the budget follows the window's pixel count
            self._changed()

    def set_model_override(self, matrix) -> None:
        """Use `matrix` (4x4) as the model matrix instead of the camera mode's fit (None: off)."""
        self.model_override = None if matrix is None else np.array(matrix, dtype=np.float64)
        self._update_model()
        self._changed()

    def reset_camera(self) -> None:
        self._apply_camera(force=True)
        self._changed()

    def sync_camera_to_state(self) -> None:
        """Write the orbit camera's current position back into state.camera_position."""
        if self.state.camera == "orbit":
            self.state.camera_position = tuple(self._camera.GetPosition())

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
        self.renderer.RemoveLight(self.light)
        self.render_callback = None
        if self._lod_cache is not None:
            self._lod_cache.close()
            self._lod_cache = None

    # -- state -> VTK -----------------------------------------------------------
    def _on_state(self, changed: set[str]) -> None:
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
        p.SetSpecularPower(min(v["specular_power"], 128.0))
        self.actor.GetShaderProperty().GetFragmentCustomUniforms().SetUniformf(
            _SHININESS_UNIFORM, v["specular_power"])
        L = self.light
        L.SetColor(*v["light_color"])
        L.SetIntensity(v["light_intensity"])
        L.SetPosition(*v["light_position"])
        L.SetFocalPoint(0.0, 0.0, 0.0)
        L.SetPositional(v["light_positional"])
        if not v["light_positional"] and not any(v["light_position"]):
            L.SetPosition(0.0, 0.0, 1.0)  # a directional light needs a direction: +z

    def _apply_view(self) -> None:
        st = self.state
        has_mesh = self.mesh is not None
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
        cam = self._camera
        c = np.asarray(self.state.camera_position, dtype=np.float64)
        if self.state.camera == "course":
            cam.SetParallelProjection(False)
            cam.SetPosition(*c)
            cam.SetFocalPoint(c[0], c[1], c[2] - 1.0)
            cam.SetViewUp(0.0, 1.0, 0.0)
            cam.SetExplicitProjectionTransformMatrix(vtk_matrix(course_projection(c)))
            cam.UseExplicitProjectionTransformMatrixOn()
        else:
            cam.UseExplicitProjectionTransformMatrixOff()
            cam.SetParallelProjection(False)
            if not np.any(c):
                c = np.array([0.0, 0.0, 5.0])
            cam.SetPosition(*c)
            cam.SetFocalPoint(0.0, 0.0, 0.0)
            cam.SetViewUp(*orbit_up(c))
            cam.SetViewAngle(ORBIT_VIEW_ANGLE)
            cam.SetClippingRange(*orbit_clipping(c))
        self._course_pose = self._pose()

    def _pose(self):
        cam = self._camera
        return (cam.GetPosition(), cam.GetFocalPoint(), cam.GetViewUp())

    def _before_render(self, obj=None, event=None) -> None:
        """Keep the course camera fixed; follow the orbit camera (clipping, Gouraud colours)."""
        if self.state.camera == "course":
            if self._pose() != self._course_pose or not self._camera.GetUseExplicitProjectionTransformMatrix():
                self._apply_camera()
        else:
            self._camera.SetClippingRange(*orbit_clipping(self._camera.GetPosition()))
            if self.state.interpolation == "gouraud":
                eye = self.eye()
                used = self._shown.eye_used if self._shown is not None else None
                if used is None or not np.array_equal(eye, used):
                    self._update_gouraud()

    # -- geometry ---------------------------------------------------------------
    def _set_geometry(self, points, faces, normals) -> None:
        self._full = _Surface(points, faces, normals)
        self._lod = None
        self._show(self._full)
        self._update_model()
        self._request_lod()

    def _show(self, surface) -> None:
        self._shown = surface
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
        return self._shown is not None and self._shown is self._lod

    def set_interacting(self, flag: bool) -> None:
        """Draw the stand-in while the user turns the camera or drags a slider (when the mesh
        is large for the viewport and the stand-in is ready), the full mesh when still."""
        self.interacting = bool(flag)
        if self._full is None:
            return
        if self.interacting and (self._lod is None or self._lod.key != self._lod_key()):
            self._lod = self._ready_lod()
        target = self._lod if (self.interacting and self._lod is not None) else self._full
        if target is not self._shown:
            self._show(target)
            self._changed()

    def _lod_key(self):
        target = lod_target(len(self._full.faces), self._size) if self.lod_enabled else None
        return None if target is None else (id(self._full), target)

    def _request_lod(self) -> None:
        """Start computing the stand-in in the background when the mesh is large enough."""
        key = self._full is not None and self._lod_key()
        if not key:
            return
        if self._lod_cache is None:
            self._lod_cache = LodCache()
        s = self._full
        self._lod_cache.request(key, s.points, s.faces, s.normals, key[1])

    def _ready_lod(self):
        key = self._lod_key()
        if not key or self._lod_cache is None:
            return None
        got = self._lod_cache.get(key)
        if got is None:
            return None
        lod = _Surface(*got)
        lod.key = key
        lod.place(self._model)
        return lod

    def wait_for_lod(self, timeout=None) -> bool:
        """Block until the stand-in is computed (tests, benchmarks); True when there is one."""
        key = self._lod_key()
        if not key or self._lod_cache is None:
            return False
        return self._lod_cache.wait(key, timeout) is not None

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
        for s in (self._full, self._lod):
            if s is not None:
                s.place(M)

    def _update_gouraud(self) -> None:
        s = self._shown
        if s is None or s.model is None:
            return
        eye = self.eye()
        col = np.clip(shade(*s.world(), self.state, eye), 0.0, 1.0)
        rgb = np.rint(col * 255.0).astype(np.uint8)
        arr = numpy_to_vtk(rgb, deep=True)
        arr.SetName("GouraudColors")
        s.gpoly.GetPointData().SetScalars(arr)
        s.gpoly.Modified()
        s.eye_used = eye


class _Surface:
    """One drawable version of the surface: its arrays, the lit and the Gouraud vtkPolyData
    (sharing points and cells, which VTK reads in place from the NumPy arrays), and what
    only some modes need, made on first use: face normals (flat) and world-space copies
    of points and normals (the per-vertex formula of gouraud).  A 10M-triangle mesh thus
    costs its arrays, the cell offsets and one array of pre-scaled normals."""

    def __init__(self, points, faces, normals):
        self.points = np.ascontiguousarray(points, dtype=np.float64)
        self.faces = np.ascontiguousarray(faces, dtype=np.int64)
        self.normals = normals
        pts = vtk_points(self.points)
        cells, offsets = vtk_cells(self.faces)
        self._keep = (offsets,)
        self.poly, self.gpoly = vtkPolyData(), vtkPolyData()
        for poly in (self.poly, self.gpoly):
            poly.SetPoints(pts)
            poly.SetPolys(cells)
        self.model = None
        self._world = None
        self.has_cell_normals = False
        self.eye_used = None
        self.key = None

    def ensure_cell_normals(self) -> None:
        """Each face's geometric normal as cell data (what `flat` shades with)."""
        if self.has_cell_normals:
            return
        cn = numpy_to_vtk(_face_normals(self.points, self.faces), deep=True)
        cn.SetName("Normals")
        self.poly.GetCellData().SetNormals(cn)
        self.poly.Modified()
        self.has_cell_normals = True

    def place(self, M: np.ndarray) -> None:
        """Follow the model matrix: normals pre-scaled so that VTK's normal matrix (the
        inverse transpose of M) maps them to unit vectors."""
        length = np.linalg.norm(self.normals @ normal_matrix(M).T, axis=1)
        length[length <= 1e-300] = 1.0
        scaled = numpy_to_vtk(self.normals / length[:, None], deep=True)
        scaled.SetName("Normals")
        self.poly.GetPointData().SetNormals(scaled)
        self.poly.Modified()
        self.model = M
        self._world = None
        self.eye_used = None

    def world(self):
        """(points, unit normals) in world space, for the per-vertex formula."""
        if self._world is None:
            self._world = (points_to_world(self.model, self.points),
                           normals_to_world(self.model, self.normals))
        return self._world
