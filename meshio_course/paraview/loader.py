"""Load the course reader plugin into ParaView: in this process and in every server process.

Run this file in ParaView's Python: `paraview --script=THIS` (the GUI), `runpy.run_path(THIS)`
in a pvpython or pvbatch script (serial, under MPI, or connected to a pvserver), then
`from paraview.simple import *` has CourseMeshReader; `python -m meshio_course.paraview
loader` prints THIS path.  Where ParaView's plugin loader works as released, Tools > Manage
Plugins or `LoadPlugin` on the plugin file does the same.

Why a loader: ParaView 5.11.0 loads Python plugins through `paraview.detail.pythonalgorithm`,
which imports `inspect.getargspec`, a name Python 3.11 removed (Debian 12 ships exactly that
pair), so every process that loads a Python plugin needs the name back first.  Here it is
`inspect.getfullargspec` (that module reads only its `args`), set in this process and,
through an unregistered Programmable Source (ParaView's way to run Python on its servers),
in each server process; where the name exists, nothing is changed.  Connected to a pvserver,
the plugin is loaded on the client too (ParaView loads a remote plugin on the server alone),
so that the client has its module (`sys.modules["CourseFormat"]`, its `expose`) as well.
"""
import inspect
from pathlib import Path

from paraview import servermanager, simple

SHIM = ("import inspect\n"
        "if not hasattr(inspect, 'getargspec'):\n"
        "    inspect.getargspec = inspect.getfullargspec\n")
PLUGIN = Path(__file__).resolve().parent / "plugin" / "CourseFormat.py"

if not hasattr(inspect, "getargspec"):
    inspect.getargspec = inspect.getfullargspec  # type: ignore[assignment]
_shim = servermanager.sources.ProgrammableSource()
_shim.Script = SHIM
_shim.UpdatePipeline()
del _shim
simple.LoadPlugin(str(PLUGIN), remote=True)
if servermanager.ActiveConnection is not None and servermanager.ActiveConnection.IsRemote():
    simple.LoadPlugin(str(PLUGIN), remote=False)     # the client's own copy: its module, `expose`
