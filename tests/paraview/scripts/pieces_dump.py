"""pvbatch under mpiexec: LOADER OUT.npz FILE: read FILE with the course reader plugin, one piece
per rank, and save each rank's piece (points, normals, faces, global ids) under keys
"<rank>_<name>", with the number of ranks under "ranks"."""
import runpy
import sys

import numpy as np

runpy.run_path(sys.argv[1])
from paraview import servermanager, simple  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402

ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
reader = simple.CourseMeshReader(FileName=sys.argv[3])
reader.UpdatePipeline()
out = {"ranks": np.array(ranks)}
for rank in range(ranks):
    pd = servermanager.Fetch(reader, rank)          # that rank's piece alone
    out[f"{rank}_points"] = vtk_to_numpy(pd.GetPoints().GetData())
    out[f"{rank}_normals"] = vtk_to_numpy(pd.GetPointData().GetNormals())
    out[f"{rank}_faces"] = vtk_to_numpy(pd.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    out[f"{rank}_point_ids"] = vtk_to_numpy(pd.GetPointData().GetGlobalIds())
    out[f"{rank}_cell_ids"] = vtk_to_numpy(pd.GetCellData().GetGlobalIds())
np.savez(sys.argv[2], **out)
