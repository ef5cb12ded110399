"""pvbatch under mpiexec: LOADER OUT.npz FILE...: read each FILE with the course reader plugin,
one piece per rank, and save each rank's piece (points, normals, faces, global ids) under keys
"<file>_<rank>_<name>", each rank's bytes read during the read (/proc/self/io's rchar) under
"<file>_<rank>_rchar", and the number of ranks under "ranks"."""
import runpy
import sys

import numpy as np

runpy.run_path(sys.argv[1])
from paraview import servermanager, simple  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402

# run on every rank by a Programmable Filter: this rank's bytes read so far
PROBE = """
from vtkmodules.vtkCommonCore import vtkDoubleArray
io = dict(l.split(':', 1) for l in open('/proc/self/io'))
a = vtkDoubleArray(); a.SetName('rchar'); a.InsertNextValue(float(io['rchar']))
self.GetOutput().GetFieldData().AddArray(a)
"""
ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()


def rchar(source=None):
    p = simple.ProgrammableFilter(Input=source) if source is not None else simple.ProgrammableSource()
    p.OutputDataSetType = "vtkTable"
    p.Script = PROBE
    p.UpdatePipeline()
    got = [servermanager.Fetch(p, r).GetFieldData().GetArray("rchar").GetValue(0) for r in range(ranks)]
    simple.Delete(p)
    return np.array(got)


out = {"ranks": np.array(ranks)}
for i, path in enumerate(sys.argv[3:]):
    before = rchar()
    reader = simple.CourseMeshReader(FileName=path)
    reader.UpdatePipeline()
    used = rchar(reader) - before
    for rank in range(ranks):
        pd = servermanager.Fetch(reader, rank)          # that rank's piece alone
        key = f"{i}_{rank}"
        out[f"{key}_rchar"] = np.array(used[rank])
        out[f"{key}_points"] = vtk_to_numpy(pd.GetPoints().GetData())
        out[f"{key}_normals"] = vtk_to_numpy(pd.GetPointData().GetNormals())
        out[f"{key}_faces"] = vtk_to_numpy(pd.GetPolys().GetConnectivityArray()).reshape(-1, 3)
        out[f"{key}_point_ids"] = vtk_to_numpy(pd.GetPointData().GetGlobalIds())
        out[f"{key}_cell_ids"] = vtk_to_numpy(pd.GetCellData().GetGlobalIds())
    simple.Delete(reader)
np.savez(sys.argv[2], **out)
