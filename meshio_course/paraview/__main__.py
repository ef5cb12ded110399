"""`python -m meshio_course.paraview`: the path of the ParaView plugin file on stdout (so that
`$(python -m meshio_course.paraview)` is the path), how to load it on stderr."""
import sys

from . import PLUGIN

print(PLUGIN)
print(f"ParaView: Tools > Manage Plugins > Load New... > {PLUGIN}\n"
      f"pvpython: LoadPlugin({str(PLUGIN)!r}, ns=globals())", file=sys.stderr)
