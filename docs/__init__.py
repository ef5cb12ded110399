"""The documentation pages, installed as the package `shading_lab.docs` so that the window's
Help > Documentation shows them wherever the program runs (`PAGES`, `FOLDER`)."""
from __future__ import annotations

from importlib.resources import files
from pathlib import Path

__all__ = ["FOLDER", "PAGES"]

FOLDER = Path(str(files(__name__)))
# file -> title, in reading order
PAGES = {"window.md": "The window", "format.md": "The course format", "normals.md": "Vertex normals",
         "shading.md": "Shading and the cameras", "lighting.md": "Lighting", "lod.md": "Level of detail",
         "paraview.md": "ParaView", "web.md": "The web page and Jupyter", "command_line.md": "The command line",
         "benchmarks.md": "Benchmarks",
         "architecture.md": "Architecture"}
