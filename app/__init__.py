"""Shading Lab: the lecture's Phong shading of a triangle mesh, live in a Qt window and offscreen.

Installed as `shading_lab` (from the `app/` folder).  Layers, each importing only those
before it: `meshio_course` (format, mesh, normals, surfaces) <- `core` (state, cameras,
what is shaded, the Phong formula; NumPy only) <- `render` (the VTK scene, headless
pictures, level of detail, tessellation, overlays, images) <- `qt` (the window and its
panels) <- `cli` (the `shading-lab` command).  `oracle` is the NumPy reference renderer
beside `render`: it builds on the core alone.  docs/architecture.md maps the files.
"""
from meshio_course import __version__

__all__ = ["__version__"]
