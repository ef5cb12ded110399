"""Markers at the view's edge for the lights the view does not show: `LightMarkers`, `edge_marker`.

A light's glyph sits at q (a directional light's arrow at 1.8 q/|q|), in scene coordinates; the
lecture's q = (2, 2, 4) lies outside the course camera's view and behind the orbit camera's
default eye.  For each light whose glyph is outside the view (or behind the eye), a triangle at
the view's edge points toward it, coloured as its glyph (Ld, grey when off), labelled "light i"
(`label`; drawn from `font_file` when one is given: VTK's own fonts have no Hangul; `draws` says
whether VTK's FreeType draws a text from a file).  The markers are
placed again before every frame (the renderer's StartEvent), from the active camera, so they
follow an orbit, a resize and a change of the lights.  No Qt here.
"""
from __future__ import annotations

import functools
import weakref
from collections.abc import Sequence

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import VTK_FONT_FILE, vtkCommand, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkImageData, vtkPolyData
from vtkmodules.vtkRenderingCore import vtkActor2D, vtkPolyDataMapper2D, vtkRenderer, vtkTextActor, vtkTextProperty
from vtkmodules.vtkRenderingFreeType import vtkFreeTypeTools

from ..core.light import Light

__all__ = ["LightMarkers", "edge_marker", "glyph_point", "draws", "MARGIN_PX", "OFF_COLOR", "FONT_SIZE"]

MARGIN_PX = 14.0                 # the marker's tip this far inside the view's edge
SIZE_PX = 13.0                   # the triangle's length along its direction
OFF_COLOR = (0.45, 0.45, 0.45)
FONT_SIZE = 12                   # the label's, in points


@functools.lru_cache(maxsize=64)
def draws(font_file: str, text: str) -> bool:
    """Whether VTK's FreeType draws every letter of `text` (spaces aside) from `font_file` at the
    label's size: a file may hold a script's glyphs and still give none here (NanumGothic.ttf's
    regular face comes out empty at 12 points, its bold face does not)."""
    prop = vtkTextProperty()
    prop.SetFontSize(FONT_SIZE)
    prop.SetFontFamily(VTK_FONT_FILE)
    prop.SetFontFile(font_file)
    for letter in set(text) - {" "}:
        image = vtkImageData()
        if not vtkFreeTypeTools.GetInstance().RenderString(prop, letter, 72, image):
            return False
        pixels = image.GetPointData().GetScalars()
        if pixels is None or not vtk_to_numpy(pixels).any():
            return False
    return True


def glyph_point(light: Light) -> np.ndarray:
    """Where the light's glyph is drawn (scene coordinates): q, or 1.8 q/|q| for a directional light."""
    q = np.asarray(light.position, dtype=float)
    if light.positional:
        return q
    n = float(np.linalg.norm(q))
    return 1.8 * q / n if n > 0 else np.array([0.0, 0.0, 1.8])


def edge_marker(clip: np.ndarray, width: int, height: int,
                margin: float = MARGIN_PX) -> tuple[np.ndarray, np.ndarray] | None:
    """(tip, unit direction) in pixels of the marker for a point at clip coordinates `clip`
    (x, y, z, w) in a view of `width` x `height` pixels; None when the point is in the view.

    In front of the eye (w > 0) the point is on screen at the centre + (x/w, y/w) half sizes; behind
    it, (x, y) still say on which side of the view axis it lies.  The tip is where the ray from the
    view's centre toward the point meets the view's rectangle, `margin` pixels inside."""
    x, y, z, w = (float(v) for v in clip)
    if w > 0 and abs(x) <= w and abs(y) <= w and abs(z) <= w:
        return None
    d = np.array([x * width / 2.0, y * height / 2.0])
    length = float(np.hypot(*d))
    if length < 1e-12:
        return None                     # straight ahead or behind, clipped by depth: no side to point to
    u = d / length
    half = np.array([width / 2.0 - margin, height / 2.0 - margin])
    with np.errstate(divide="ignore"):
        t = float(np.min(np.where(np.abs(u) > 1e-12, half / np.abs(u), np.inf)))
    return np.array([width / 2.0, height / 2.0]) + t * u, u


def _triangle(tip: np.ndarray, u: np.ndarray) -> np.ndarray:
    perp = np.array([-u[1], u[0]])
    base = tip - SIZE_PX * u
    return np.array([tip, base + 0.55 * SIZE_PX * perp, base - 0.55 * SIZE_PX * perp])


class LightMarkers:
    """The edge markers of one renderer (see the module docstring)."""

    def __init__(self, renderer: vtkRenderer):
        self.renderer = renderer
        self.on = True
        self.lights: tuple[Light, ...] = ()
        self.actors: list[vtkActor2D] = []
        self.shapes: list[vtkPolyData] = []       # each actor's triangle
        self.labels: list[vtkTextActor] = []      # and its "light i"
        self.label = "light {index}"              # what a marker says (the window gives its language's)
        self.font_file: str | None = None         # a font file to draw it with (None: VTK's own Arial)
        self.placed: list[tuple[int, np.ndarray, np.ndarray]] = []     # (light index, tip, direction)
        me = weakref.ref(self)          # the renderer's observer must not keep the markers alive

        def before_frame(*_) -> None:
            markers = me()
            if markers is not None:
                markers.place()
        self._tag = renderer.AddObserver(vtkCommand.StartEvent, before_frame)

    def show(self, on: bool, lights: Sequence[Light] = ()) -> None:
        """Markers for `lights` (none when `on` is False), placed at the next frame."""
        self.on = on
        self.lights = tuple(lights)
        self.place()

    def _actor(self, k: int) -> vtkActor2D:
        while len(self.actors) <= k:
            data = vtkPolyData()
            pts = vtkPoints()
            pts.SetNumberOfPoints(3)
            data.SetPoints(pts)
            cells = vtkCellArray()
            cells.InsertNextCell(3, [0, 1, 2])
            data.SetPolys(cells)
            mapper = vtkPolyDataMapper2D()
            mapper.SetInputData(data)
            actor = vtkActor2D()
            actor.SetMapper(mapper)
            actor.PickableOff()
            self.renderer.AddActor(actor)
            self.actors.append(actor)
            self.shapes.append(data)
            label = vtkTextActor()
            label.PickableOff()
            self.renderer.AddActor(label)
            self.labels.append(label)
        return self.actors[k]

    def _text_property(self, label: vtkTextActor) -> vtkTextProperty:
        """The label's text property, in the font wanted now (`font_file`, else VTK's Arial)."""
        text = label.GetTextProperty()
        text.SetFontSize(FONT_SIZE)
        if self.font_file:
            text.SetFontFamily(VTK_FONT_FILE)
            text.SetFontFile(self.font_file)
        else:
            text.SetFontFamilyToArial()
        return text

    def place(self) -> None:
        """Put a marker at the edge for each light outside the view, from the camera as it is now."""
        self.placed = []
        width, height = self.renderer.GetSize()
        if self.on and width > 0 and height > 0:
            cam = self.renderer.GetActiveCamera()
            m = cam.GetCompositeProjectionTransformMatrix(width / height, -1.0, 1.0)
            mat = np.array([[m.GetElement(i, j) for j in range(4)] for i in range(4)])
            for index, light in enumerate(self.lights):
                marker = edge_marker(mat @ np.append(glyph_point(light), 1.0), width, height)
                if marker is not None:
                    self.placed.append((index, *marker))
        for k, (index, tip, u) in enumerate(self.placed):
            actor = self._actor(k)
            data = self.shapes[k]
            for i, p in enumerate(_triangle(tip, u)):
                data.GetPoints().SetPoint(i, float(p[0]), float(p[1]), 0.0)
            data.GetPoints().Modified()
            data.Modified()
            light = self.lights[index]
            color = tuple(min(max(c, 0.0), 1.0) for c in light.ld) if light.on else OFF_COLOR
            actor.GetProperty().SetColor(*color)
            actor.VisibilityOn()
            label = self.labels[k]
            label.SetInput(self.label.format(index=index))
            text = self._text_property(label)
            text.SetColor(*color)
            # beside the triangle's base, on the view's side of it
            at = tip - (SIZE_PX + 3.0) * u
            text.SetJustification(2 if u[0] > 0.3 else 0 if u[0] < -0.3 else 1)      # right, left, centred
            text.SetVerticalJustification(2 if u[1] > 0.3 else 0 if u[1] < -0.3 else 1)
            label.SetPosition(float(at[0]), float(at[1]))
            label.VisibilityOn()
        for actor in self.actors[len(self.placed):] + self.labels[len(self.placed):]:
            actor.VisibilityOff()

    def close(self) -> None:
        self.renderer.RemoveObserver(self._tag)
        for actor in self.actors + self.labels:
            self.renderer.RemoveActor(actor)
        self.actors = []
        self.labels = []
        self.shapes = []
