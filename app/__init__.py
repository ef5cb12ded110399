"""Shading Lab: the lecture's Phong shading of a triangle mesh, live in a Qt window and offscreen.

Installed as `shading_lab` (from the `app/` folder).  Layers, each importing only those
before it: `meshio_course` (format, mesh, normals, surfaces) <- `core` (state, cameras,
what is shaded, the Phong formula; NumPy only) <- `render` (the VTK scene, headless
pictures, level of detail, tessellation, overlays, images) <- `qt` (the window and its
panels) and `web` (the lab in a browser), beside each other <- `cli` (the `shading-lab`
commands).  `paraview` (the shading state in ParaView) builds on the core and VTK's
lighting numbers (`render.vtk_lighting`).  docs/architecture.md maps the files.
`show()` is the lab in a Jupyter cell (`web.jupyter`, loaded on first use with trame).
"""
from typing import Any

from meshio_course import __version__

__all__ = ["__version__", "show"]


def show(mesh: Any = None, state: Any = None, **options: Any) -> Any:
    """The lab in a Jupyter cell: a new, independent `web.jupyter.LabView` (docs/web.md)."""
    from .web.jupyter import show as show_lab  # trame: only when a notebook asks for it
    return show_lab(mesh, state, **options)
