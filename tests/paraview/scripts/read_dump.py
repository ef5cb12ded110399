"""pvpython: LOADER OUT.npz FILE...: read each FILE with the course reader plugin and save what it
gives (points, normals, faces, global ids) under keys "<i>_<name>", plus where this process
found NumPy and the project's modules and whether numba is importable there; before each file
a line "=== <i>" on stderr, so that the messages of each read can be told apart."""
import importlib.util
import json
import runpy
import sys

import numpy as np

runpy.run_path(sys.argv[1])
from paraview import servermanager, simple  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402

out = {}
for i, path in enumerate(sys.argv[3:]):
    sys.stderr.write(f"=== {i}\n")
    sys.stderr.flush()
    reader = simple.CourseMeshReader(FileName=path)
    reader.UpdatePipeline()
    pd = servermanager.Fetch(reader)
    out[f"{i}_n"] = np.array([pd.GetNumberOfPoints(), pd.GetNumberOfCells()])
    if pd.GetNumberOfPoints():
        out[f"{i}_points"] = vtk_to_numpy(pd.GetPoints().GetData())
        out[f"{i}_normals"] = vtk_to_numpy(pd.GetPointData().GetNormals())
        out[f"{i}_faces"] = vtk_to_numpy(pd.GetPolys().GetConnectivityArray()).reshape(-1, 3)
        out[f"{i}_point_ids"] = vtk_to_numpy(pd.GetPointData().GetGlobalIds())
        out[f"{i}_cell_ids"] = vtk_to_numpy(pd.GetCellData().GetGlobalIds())
    simple.Delete(reader)
sys.stderr.write("=== end\n")
chosen = {p: simple.OpenDataFile(p).GetXMLName() for p in sys.argv[3:4]}
modules = {name: getattr(m, "__file__", None) for name, m in sys.modules.items()}
numba = importlib.util.find_spec("numba") is not None
out["env"] = np.array(json.dumps({"numpy": np.__file__, "modules": modules, "chosen": chosen, "numba": numba}))
np.savez(sys.argv[2], **out)
