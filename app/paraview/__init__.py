"""The shading state in ParaView: `state.apply_state` (ParaView's own representation, light and
camera properties) and the pvbatch script `pvrender.py` that renders a mesh under a state
JSON file, serially or under MPI (`shading-lab paraview` runs it).

Beside `render`, on the core alone; `state` and `pvrender` run in ParaView's Python and
import `paraview.simple`, this package itself imports nothing (the CLI takes `SCRIPT` from it).
"""
from __future__ import annotations

from pathlib import Path

__all__ = ["SCRIPT"]

SCRIPT = Path(__file__).resolve().parent / "pvrender.py"
