"""Headless rendering: `render_image`, `save_image`, `HeadlessView` and `shading-lab render`.

Owned here: offscreen pictures of a mesh under a ShadingState through the same
`ShadingScene` the window uses, and the `shading-lab render FILE -o out.png`
command.  No Qt is imported on this path (nor PyVista: it costs start-up time).
Offscreen VTK: every HeadlessView selects EGL (VTK_DEFAULT_OPENGL_WINDOW=vtkEGLRenderWindow)
unless the environment already names a window class; no multisampling, no FXAA
(exact pixels; software OpenGL pays ~5x for 4x multisampling).
"""
from __future__ import annotations

import argparse
import os
import sys

import numpy as np

from .imageio_atomic import ImageSaveError, save_image as _save_image
from .state import FIELDS, ShadingState, ShadingStateError

__all__ = ["render_image", "save_image", "HeadlessView", "main"]


def save_image(path, image) -> None:
    """Write `image` (h, w, 3|4 uint8) as PNG/JPEG/TIFF by extension, atomically.
    Raises ImageSaveError (an OSError) with a one-line message."""
    _save_image(path, image)


def _offscreen_window():
    """An offscreen render window that needs no display: EGL.  Inside a running Qt program
    (whose views draw through GLX on the same display) an offscreen X window instead, since
    Qt making its own GLX context current between two of our frames leaves an EGL context
    drawing garbage, while VTK's X window takes its context back before every frame."""
    qt = sys.modules.get("PySide6.QtWidgets")
    app = qt.QApplication.instance() if qt is not None else None
    if app is not None and os.environ.get("DISPLAY") and app.topLevelWidgets():
        from vtkmodules.vtkRenderingOpenGL2 import vtkXOpenGLRenderWindow
        return vtkXOpenGLRenderWindow()
    os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
    from vtkmodules.vtkRenderingCore import vtkRenderWindow
    return vtkRenderWindow()


class HeadlessView:
    """An offscreen render window holding one ShadingScene; reusable across pictures.

    `view.scene` is the ShadingScene (state subscriptions re-render nothing by
    themselves here); `view.grab()` renders and returns (h, w, 3|4) uint8, row 0 on top.
    """

    def __init__(self, state: ShadingState, size=(800, 600), *, transparent: bool = False,
                 fxaa: bool = False):
        from .scene import ShadingScene
        w, h = int(size[0]), int(size[1])
        if w < 1 or h < 1 or w > 16384 or h > 16384:
            raise ValueError(f"image size must be between 1x1 and 16384x16384, got {w}x{h}")
        self.size = (w, h)
        self.transparent = bool(transparent)
        win = _offscreen_window()
        win.SetOffScreenRendering(1)
        win.SetMultiSamples(0)
        if self.transparent:
            win.SetAlphaBitPlanes(1)
        win.SetSize(w, h)
        self.window = win
        self.scene = ShadingScene(state)
        ren = self.scene.renderer
        ren.SetUseFXAA(bool(fxaa))
        if self.transparent:
            ren.SetBackgroundAlpha(0.0)
        win.AddRenderer(ren)
        self.scene.set_viewport_size(w, h)

    def grab(self) -> np.ndarray:
        from vtkmodules.util.numpy_support import vtk_to_numpy
        from vtkmodules.vtkCommonCore import vtkUnsignedCharArray
        w, h = self.size
        self.window.Render()
        arr = vtkUnsignedCharArray()
        self.window.GetRGBACharPixelData(0, 0, w - 1, h - 1, 0, arr)
        img = vtk_to_numpy(arr).reshape(h, w, 4)[::-1]
        return np.ascontiguousarray(img if self.transparent else img[:, :, :3])

    def close(self) -> None:
        if self.scene is not None:
            self.scene.close()
            self.window.RemoveRenderer(self.scene.renderer)
            self.scene = None
        if self.window is not None:
            self.window.Finalize()
            self.window = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def render_image(mesh, state: ShadingState, size=(800, 600), scale=1, transparent: bool = False,
                 *, model_matrix=None, fxaa: bool = False) -> np.ndarray:
    """Render `mesh` under `state` offscreen; returns (h, w, 3) uint8, (h, w, 4) if transparent.

    The picture is size * scale pixels; `model_matrix` overrides the camera mode's fit.
    """
    if not (isinstance(scale, (int, float)) and scale > 0):
        raise ValueError(f"scale must be a positive number, got {scale!r}")
    w, h = int(round(size[0] * scale)), int(round(size[1] * scale))
    view = HeadlessView(state, (w, h), transparent=transparent, fxaa=fxaa)
    try:
        if model_matrix is not None:
            view.scene.set_model_override(model_matrix)
        view.scene.set_mesh(mesh)
        return view.grab()
    finally:
        view.close()


# --------------------------------------------------------------------------- the command
class _Usage(Exception):
    pass


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, exit 2, no usage dump
        raise _Usage(message)


_ALIASES = {"light_position": ["--light"], "interpolation": ["--interp"],
            "normals_source": ["--normals"], "camera_position": ["--eye"]}


def _option_value(name, text):
    default = FIELDS[name][0]
    if isinstance(default, bool):
        t = text.strip().lower()
        if t in ("1", "true", "yes", "on"):
            return True
        if t in ("0", "false", "no", "off"):
            return False
        raise ShadingStateError(f"{name}: expected true or false, got {text!r}")
    if isinstance(default, (int, float)):
        try:
            return float(text)
        except ValueError:
            raise ShadingStateError(f"{name}: expected a number, got {text!r}") from None
    if name in ("ka_color", "kd_color", "ks_color") and text.strip().lower() in ("none", ""):
        return None
    if isinstance(default, str):
        return text
    return text  # a vector "x,y,z": the state validates it


def _parse_size(text):
    try:
        w, h = text.lower().split("x")
        w, h = int(w), int(h)
    except ValueError:
        raise _Usage(f"--size: expected WIDTHxHEIGHT such as 800x600, got {text!r}") from None
    if not (1 <= w <= 16384 and 1 <= h <= 16384):
        raise _Usage(f"--size: width and height must be between 1 and 16384, got {text!r}")
    return w, h


def build_parser() -> argparse.ArgumentParser:
    p = _Parser(prog="shading-lab render", add_help=True,
                description="Render a mesh offscreen with the Phong model and save PNG/JPEG/TIFF.")
    p.add_argument("file", metavar="FILE", help="mesh: course format, OBJ, PLY, STL, VTP, VTK")
    p.add_argument("-o", "--output", required=True, help="picture to write (.png, .jpg, .tif)")
    p.add_argument("--size", default="800x600", help="WIDTHxHEIGHT in pixels (default 800x600)")
    p.add_argument("--scale", type=float, default=1.0, help="multiply the size (default 1)")
    p.add_argument("--transparent", action="store_true", help="transparent background (PNG/TIFF)")
    p.add_argument("--fxaa", action="store_true", help="smooth edges with FXAA")
    p.add_argument("--state", help="a shading state JSON file (options below override it)")
    p.add_argument("--directional", action="store_true", help="the light is directional (from q)")
    for name, (default, _, doc) in FIELDS.items():
        flags = ["--" + name.replace("_", "-")] + _ALIASES.get(name, [])
        p.add_argument(*flags, dest="f_" + name, metavar="V", default=None,
                       help=f"{doc} (default {default!r})".replace("%", "%%"))
    return p


def main(argv=None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    try:
        from meshio_course.cli import glue_negative_values
        args = build_parser().parse_args(glue_negative_values(argv))
        size = _parse_size(args.size)
        if not (args.scale > 0 and args.scale * max(size) <= 16384):
            raise _Usage(f"--scale: expected a positive number keeping the picture under 16384 px, got {args.scale:g}")
        from .imageio_atomic import format_for
        keeps_alpha = format_for(args.output)[1]
        if args.transparent and not keeps_alpha:
            raise _Usage(f"{args.output}: JPEG cannot store transparency; use .png or .tiff")
        state = ShadingState.load(args.state) if args.state else ShadingState()
        updates = {}
        for name in FIELDS:
            text = getattr(args, "f_" + name)
            if text is not None:
                updates[name] = _option_value(name, text)
        if args.directional:
            updates["light_positional"] = False
        state.update(**updates)
        from meshio_course.convert import load_any
        mesh = load_any(args.file)
        image = render_image(mesh, state, size, args.scale, args.transparent, fxaa=args.fxaa)
        save_image(args.output, image)
    except _Usage as e:
        print(f"shading-lab: error: {e}", file=sys.stderr)
        return 2
    except ShadingStateError as e:
        print(f"shading-lab: error: {e}", file=sys.stderr)
        return 2
    except ImageSaveError as e:
        print(f"shading-lab: error: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        where = f"{e.filename}: " if getattr(e, "filename", None) else ""
        print(f"shading-lab: error: {where}{e.strerror or e}", file=sys.stderr)
        return 2
    except ValueError as e:  # CourseFormatError is a ValueError; so are empty meshes
        print(f"shading-lab: error: {_one_line(e)}", file=sys.stderr)
        return 2
    return 0


def _one_line(e) -> str:
    return " ".join(str(e).split("\n")[0].split()) or type(e).__name__


if __name__ == "__main__":
    sys.exit(main())
