"""Overlay actors drawn over the shaded surface: the lecture's vectors at a picked point,
vertex-normal glyphs, the bounding box, the normal-error heat map and a glyph for each light
(with a marker at the view's edge for a light outside the view: `light_markers`).

The overlay owns its own actors in the view's renderer and never touches the
scene's surface actor.  Everything is drawn in scene (world) coordinates, the
frame the light lives in: model points go through the scene's model matrix,
normals through its inverse transpose (`core.geometry`).  Overlay actors are
unlit so their colours read the same whatever the lighting.  No Qt here.
"""
from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonCore import vtkLookupTable
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersSources import vtkArrowSource, vtkSphereSource
from vtkmodules.vtkRenderingAnnotation import vtkScalarBarActor
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkRenderer

from meshio_course.surfaces import known_normals

from ..core.geometry import normals_to_world, points_to_world
from ..core.light import Light
from ._vtk import polydata, vtk_matrix
from .light_markers import OFF_COLOR, LightMarkers, glyph_point

__all__ = ["Overlay", "VECTOR_COLORS", "ERROR_RANGE_DEG"]

ERROR_RANGE_DEG = 10.0      # the heat map's red end: errors at or above this many degrees

# the lecture's four vectors: l toward the light, v toward the viewer, n the normal, r the reflector
VECTOR_COLORS = {"l": (1.0, 0.85, 0.1), "v": (0.2, 0.9, 1.0), "n": (0.3, 1.0, 0.3), "r": (1.0, 0.3, 0.9),
                 "h": (1.0, 0.55, 0.2)}


def _lines_polydata(a: np.ndarray, b: np.ndarray) -> vtkPolyData:
    """Line segments from the rows of `a` to those of `b`."""
    k = a.shape[0]
    pts = np.empty((2 * k, 3))
    pts[0::2], pts[1::2] = a, b
    return polydata(pts, np.arange(2 * k, dtype=np.int64).reshape(k, 2), "lines")


def _actor(source_or_data, color, line_width: float | None = None) -> vtkActor:
    mapper = vtkPolyDataMapper()
    if isinstance(source_or_data, vtkPolyData):
        mapper.SetInputData(source_or_data)
    else:
        mapper.SetInputConnection(source_or_data.GetOutputPort())
    actor = vtkActor()
    actor.SetMapper(mapper)
    prop = actor.GetProperty()
    prop.SetColor(*color)
    prop.LightingOff()
    if line_width:
        prop.SetLineWidth(line_width)
    actor.PickableOff()
    return actor


class Overlay:
    """The overlay actors of one view's renderer."""

    def __init__(self, renderer: vtkRenderer):
        self.renderer = renderer
        self.actors: dict[str, list] = {"vectors": [], "normals": [], "box": [], "error": [], "lights": []}
        self.probe: dict | None = None
        self.error_stats: dict | None = None
        self.markers = LightMarkers(renderer)

    def _clear(self, kind: str) -> None:
        for a in self.actors[kind]:
            self.renderer.RemoveActor(a)
        self.actors[kind] = []

    def _add(self, kind: str, actor) -> None:
        self.renderer.AddActor(actor)
        self.actors[kind].append(actor)

    def clear(self) -> None:
        for kind in self.actors:
            self._clear(kind)
        self.markers.show(False)
        self.probe = None

    # -- the lecture's vectors -----------------------------------------------------
    def show_vectors(self, probe: dict | None, length: float = 0.35, light: int | None = None,
                     halfway: bool = False) -> None:
        """Arrows l, v, n and r (h instead with `halfway`, for Blinn-Phong) at p, in scene
        coordinates, from a pick of `core.picking.pick`: the vectors of light number `light`
        (default: the first light that is on)."""
        self._clear("vectors")
        self.probe = probe
        if probe is None:
            return
        vectors = {k: probe.get(k) for k in ("v", "n")}
        chosen = [x for x in probe.get("lights", []) if x["index"] == light] or probe.get("lights", [])[:1]
        for k in ("l", "h" if halfway else "r"):
            vectors[k] = chosen[0][k] if chosen else probe.get(k)
        p = np.asarray(probe["p"], dtype=float)
        ball = vtkSphereSource()
        ball.SetCenter(*p)
        ball.SetRadius(0.02)
        ball.SetThetaResolution(12)
        ball.SetPhiResolution(12)
        self._add("vectors", _actor(ball, (1.0, 1.0, 1.0)))
        for name, color in VECTOR_COLORS.items():
            d = np.asarray(vectors.get(name) if vectors.get(name) is not None else (0, 0, 0), dtype=float)
            norm = float(np.linalg.norm(d))
            if not np.isfinite(norm) or norm == 0:
                continue
            self._add("vectors", self._arrow(p, d / norm, length, color))

    @staticmethod
    def _arrow(start, direction, length, color) -> vtkActor:
        src = vtkArrowSource()
        src.SetTipResolution(16)
        src.SetShaftResolution(12)
        src.SetShaftRadius(0.02)
        src.SetTipRadius(0.06)
        src.SetTipLength(0.25)
        actor = _actor(src, color)
        # the arrow source points along +x from 0 to 1: rotate +x onto direction, scale, move
        x = np.asarray(direction, dtype=float)
        helper = np.array([0.0, 0.0, 1.0]) if abs(x[2]) < 0.9 else np.array([0.0, 1.0, 0.0])
        y = np.cross(helper, x)
        y /= np.linalg.norm(y)
        z = np.cross(x, y)
        m = np.eye(4)
        m[:3, 0], m[:3, 1], m[:3, 2] = x * length, y * length, z * length
        m[:3, 3] = start
        actor.SetUserMatrix(vtk_matrix(m))
        return actor

    # -- lights --------------------------------------------------------------------
    def show_lights(self, on: bool, lights: Sequence[Light] = (), scale: float = 1.0) -> None:
        """A ball at q for each positional light (with an arrow along the axis for a spot), an
        arrow toward the origin for a directional one; coloured Ld, grey when off; and a marker at
        the view's edge toward each one outside the view."""
        self._clear("lights")
        self.markers.show(on, lights)
        if not on:
            return
        for light in lights:
            color = tuple(min(max(c, 0.0), 1.0) for c in light.ld) if light.on else OFF_COLOR
            q = np.asarray(light.position, dtype=float)
            if light.positional:
                ball = vtkSphereSource()
                ball.SetCenter(*q)
                ball.SetRadius(0.06 * scale)
                ball.SetThetaResolution(16)
                ball.SetPhiResolution(16)
                self._add("lights", _actor(ball, color))
                if light.spot:
                    s = np.asarray(light.spot_direction, dtype=float)
                    self._add("lights", self._arrow(q, s / np.linalg.norm(s), 0.4 * scale, color))
            else:
                p = glyph_point(light)
                self._add("lights", self._arrow(p, -p / np.linalg.norm(p), 0.5 * scale, color))

    # -- vertex normals, box, error --------------------------------------------------
    def show_normals(self, on: bool, points: np.ndarray | None = None, normals: np.ndarray | None = None,
                     model_matrix: np.ndarray | None = None, length: float = 0.06) -> None:
        self._clear("normals")
        if not on or points is None or normals is None or model_matrix is None:
            return
        a = points_to_world(model_matrix, points)
        n = normals_to_world(model_matrix, normals)
        self._add("normals", _actor(_lines_polydata(a, a + length * n), (0.3, 1.0, 0.3), 1.5))

    def show_box(self, on: bool, points: np.ndarray | None = None, model_matrix: np.ndarray | None = None) -> None:
        self._clear("box")
        if not on or points is None or model_matrix is None:
            return
        p = np.asarray(points, dtype=float)
        lo, hi = p.min(axis=0), p.max(axis=0)
        corners = np.array([[(lo, hi)[(k >> i) & 1][i] for i in range(3)] for k in range(8)])
        edges = [(a, b) for a in range(8) for b in range(a + 1, 8) if bin(a ^ b).count("1") == 1]
        c = points_to_world(model_matrix, corners)
        a = np.array([c[i] for i, _ in edges])
        b = np.array([c[j] for _, j in edges])
        self._add("box", _actor(_lines_polydata(a, b), (0.9, 0.9, 0.9), 1.0))

    def show_error(self, on: bool, points: np.ndarray | None = None, normals: np.ndarray | None = None,
                   model_matrix: np.ndarray | None = None, faces: np.ndarray | None = None) -> dict | None:
        """The surface coloured by the angle between the shaded normal and the exact one
        (blue 0 deg .. red >= ERROR_RANGE_DEG, with a colour bar), where the surface is
        analytic (see `meshio_course.surfaces.known_normals`); drawn just in front of the
        shaded surface.

        Returns {"surface", "max_deg", "mean_deg"} or {"surface": None, "why": ...}.
        """
        self._clear("error")
        self.error_stats = None
        if not on or points is None or normals is None or model_matrix is None or faces is None:
            return None
        exact, why = known_normals(points)
        if exact is None:
            self.error_stats = {"surface": None, "why": why}
            return self.error_stats
        n = np.asarray(normals, dtype=float)
        ok = np.all(np.isfinite(exact), axis=1)
        cos = np.clip(np.einsum("ij,ij->i", n, np.nan_to_num(exact)), -1, 1)
        deg = np.degrees(np.arccos(cos))
        deg[~ok] = 0.0
        pd = polydata(points_to_world(model_matrix, points), faces)
        arr = numpy_to_vtk(np.ascontiguousarray(deg), deep=True)
        arr.SetName("normal error (deg)")
        pd.GetPointData().SetScalars(arr)
        lut = vtkLookupTable()
        lut.SetRange(0.0, ERROR_RANGE_DEG)
        lut.SetHueRange(0.667, 0.0)            # blue .. red
        lut.SetAboveRangeColor(1.0, 0.0, 0.0, 1.0)
        lut.UseAboveRangeColorOn()
        lut.Build()
        actor = _actor(pd, (1, 1, 1))
        mapper = actor.GetMapper()
        mapper.SetLookupTable(lut)
        mapper.SetScalarRange(0.0, ERROR_RANGE_DEG)
        mapper.SetScalarModeToUsePointData()
        mapper.ScalarVisibilityOn()
        mapper.SetResolveCoincidentTopologyToPolygonOffset()
        mapper.SetRelativeCoincidentTopologyPolygonOffsetParameters(-2.0, -2.0)   # win over the surface
        self._add("error", actor)
        bar = vtkScalarBarActor()
        bar.SetLookupTable(lut)
        bar.SetTitle("deg")
        bar.SetNumberOfLabels(3)
        bar.SetMaximumWidthInPixels(70)
        bar.SetPosition(0.87, 0.1)
        bar.SetWidth(0.08)
        bar.SetHeight(0.45)
        bar.UnconstrainedFontSizeOn()
        bar.GetTitleTextProperty().SetFontSize(12)
        bar.GetLabelTextProperty().SetFontSize(11)
        self.renderer.AddActor(bar)
        self.actors["error"].append(bar)
        self.error_stats = {"surface": why, "max_deg": float(deg[ok].max()) if ok.any() else 0.0,
                            "mean_deg": float(deg[ok].mean()) if ok.any() else 0.0}
        return self.error_stats
