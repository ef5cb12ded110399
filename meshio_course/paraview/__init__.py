"""The course format in ParaView: a reader plugin for ParaView's GUI, pvpython, pvbatch and pvserver.

`PLUGIN` is the plugin file to load (Tools > Manage Plugins > Load New, or `LoadPlugin` in
pvpython); `python -m meshio_course.paraview` prints its path.  `algorithm.CourseReader` is
the VTK algorithm behind it (VTK's data model only, no rendering), usable in any VTK.
Nothing here imports VTK or ParaView: the package is only the path to its parts.
"""
from __future__ import annotations

from pathlib import Path

__all__ = ["PLUGIN"]

PLUGIN = Path(__file__).resolve().parent / "plugin" / "CourseFormat.py"
