"""The course format in ParaView: a reader plugin for ParaView's GUI, pvpython, pvbatch and pvserver.

`PLUGIN` is the plugin file (Tools > Manage Plugins > Load New, `LoadPlugin` in pvpython, or
its folder on PV_PLUGIN_PATH); `LOADER` is a script that loads it into ParaView 5.11.0 on
Python 3.11 too, whose own plugin loader is broken there (see `loader.py`), on the client
and every server process.  `python -m meshio_course.paraview [loader]` prints either path.
`algorithm.CourseReader` is the VTK algorithm behind the plugin (VTK's data model only,
no rendering), usable in any VTK.  This package itself imports neither VTK nor ParaView.
"""
from __future__ import annotations

from pathlib import Path

__all__ = ["PLUGIN", "LOADER"]

PLUGIN = Path(__file__).resolve().parent / "plugin" / "CourseFormat.py"
LOADER = Path(__file__).resolve().parent / "loader.py"
