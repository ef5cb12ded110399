"""pvpython as a client: PORT PVRENDER ARGS...: connect to the pvserver on the loopback address at
PORT, then run the pvbatch script PVRENDER with ARGS (it loads the plugin through the loader,
on the server too, reads the file there, applies the state and saves the picture here)."""
import runpy
import sys

from paraview import simple

simple.Connect("127.0.0.1", int(sys.argv[1]))
script = sys.argv[2]
sys.argv = [script] + sys.argv[3:]
runpy.run_path(script, run_name="__main__")
