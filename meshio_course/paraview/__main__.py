"""`python -m meshio_course.paraview [loader]`: the path of the ParaView plugin file (or of its
loader) on stdout, so that `$(python -m meshio_course.paraview)` is the path; how to use it
on stderr."""
import sys

from . import LOADER, PLUGIN

if sys.argv[1:] == ["loader"]:
    print(LOADER)
    print(f"ParaView GUI: paraview --script={LOADER}\n"
          f"pvpython, pvbatch: import runpy; runpy.run_path({str(LOADER)!r})", file=sys.stderr)
elif sys.argv[1:]:
    print("usage: python -m meshio_course.paraview [loader]", file=sys.stderr)
    sys.exit(2)
else:
    print(PLUGIN)
    print(f"ParaView GUI: Tools > Manage Plugins > Load New... > {PLUGIN}\n"
          f"pvpython, pvbatch: LoadPlugin({str(PLUGIN)!r}, ns=globals())\n"
          "ParaView 5.11.0 on Python 3.11 (Debian 12): use the loader instead "
          "(python -m meshio_course.paraview loader)", file=sys.stderr)
