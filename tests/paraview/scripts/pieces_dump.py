"""pvbatch under mpiexec: LOADER OUT.npz FILE...: read each FILE with the course reader plugin,
one piece per rank, and save each rank's piece (points, normals, faces, global ids) under keys
"<file>_<rank>_<name>", each rank's bytes read during the read (/proc/self/io's rchar) under
"<file>_<rank>_rchar", how many chunks each engine scanned on that rank during the read under
"<file>_<rank>_scans" (NumPy's, the compiled one's), whether numba is importable in ParaView's
Python under "numba", and the number of ranks under "ranks".  On 1 rank also the NumPy normals
of the whole mesh, "<file>_0_numpy_normals" (what the shared read's computed normals equal)."""
import runpy
import sys

import numpy as np

runpy.run_path(sys.argv[1])
from paraview import servermanager, simple  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402

# run on every rank by a Programmable Filter: this rank's bytes read so far and its engines'
# scans since the last probe (each engine's scan wrapped once, in this rank's process; the
# compiled engine loaded first, so that the bytes counted are the file's)
PROBE = """
import importlib.util
from vtkmodules.vtkCommonCore import vtkDoubleArray
from meshio_course.course import numpy_engine
engines = [numpy_engine]
numba = importlib.util.find_spec('numba') is not None
if numba:
    from meshio_course.course import compiled
    engines.append(compiled)
counts = []
for mod in engines:
    if not hasattr(mod, 'scans_seen'):
        mod.scans_seen = [0]
        def counted(*args, inner=mod.scan, seen=mod.scans_seen):
            seen[0] += 1
            return inner(*args)
        mod.scan = counted
    counts.append(mod.scans_seen[0])
counts += [0] * (2 - len(counts))
if numba:
    from meshio_course.course.reader import warm_up
    warm_up()          # numba's own files (its cached machine code) read now, not during the read
for mod in engines:
    mod.scans_seen[0] = 0
io = dict(l.split(':', 1) for l in open('/proc/self/io'))
for name, value in (('rchar', float(io['rchar'])), ('numpy_scans', counts[0]), ('compiled_scans', counts[1]),
                    ('numba', float(numba))):
    a = vtkDoubleArray(); a.SetName(name); a.InsertNextValue(value)
    self.GetOutput().GetFieldData().AddArray(a)
"""
ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()


def probe(source=None):
    p = simple.ProgrammableFilter(Input=source) if source is not None else simple.ProgrammableSource()
    p.OutputDataSetType = "vtkTable"
    p.Script = PROBE
    p.UpdatePipeline()
    got = []
    for r in range(ranks):
        fd = servermanager.Fetch(p, r).GetFieldData()
        got.append({fd.GetArray(i).GetName(): fd.GetArray(i).GetValue(0) for i in range(fd.GetNumberOfArrays())})
    simple.Delete(p)
    return got


out = {"ranks": np.array(ranks)}
for i, path in enumerate(sys.argv[3:]):
    before = probe()
    reader = simple.CourseMeshReader(FileName=path)
    reader.UpdatePipeline()
    after = probe(reader)
    out["numba"] = np.array(bool(after[0]["numba"]))
    for rank in range(ranks):
        pd = servermanager.Fetch(reader, rank)          # that rank's piece alone
        key = f"{i}_{rank}"
        out[f"{key}_rchar"] = np.array(after[rank]["rchar"] - before[rank]["rchar"])
        out[f"{key}_scans"] = np.array([after[rank]["numpy_scans"], after[rank]["compiled_scans"]])
        out[f"{key}_points"] = vtk_to_numpy(pd.GetPoints().GetData())
        out[f"{key}_normals"] = vtk_to_numpy(pd.GetPointData().GetNormals())
        out[f"{key}_faces"] = vtk_to_numpy(pd.GetPolys().GetConnectivityArray()).reshape(-1, 3)
        out[f"{key}_point_ids"] = vtk_to_numpy(pd.GetPointData().GetGlobalIds())
        out[f"{key}_cell_ids"] = vtk_to_numpy(pd.GetCellData().GetGlobalIds())
        if ranks == 1:
            from meshio_course.normals import _numpy as numpy_normals
            out[f"{key}_numpy_normals"] = numpy_normals.vertex_normals(out[f"{key}_points"], out[f"{key}_faces"])
    simple.Delete(reader)
np.savez(sys.argv[2], **out)
