"""ParaView benchmark: the course reader plugin against ParaView's own readers, on 1 and 2 ranks.

Generates, in a temporary folder, Newell's teapot at 396x396 samples per patch (10.0M
triangles; `--steps` to change) as a course file, a binary PLY and a VTP (VTK's XML, binary),
then reads each with pvbatch, serially and under `mpiexec -n 2`, a fresh run each time:
the course file with the plugin (its compiled tokenizer where Debian's python3-numba is
installed, else NumPy's; on 2 ranks, a piece per rank), the others with ParaView's
vtkPLYReader and XML reader.  For each run: the wall time of UpdatePipeline (on every rank at
once; best of `--repeat`), and per rank, read by the rank itself from its own /proc/self
files, the resident high-water mark (VmHWM) and its rise above the rank's resident set
before the read, the bytes it read meanwhile (/proc/self/io's rchar: every read call, page
cache or not, the probe's own few included), with the points and faces the rank holds.
Prints the table and the ratios plugin / ParaView's reader (time, peak, bytes per rank), the
plugin's 2 ranks against its 1 rank, and how loaded the machine was (load average and the
spread of the repeats).  Needs pvbatch, mpiexec and a display (a private Xvfb is started
when none is set).

`--python-path DIR` puts DIR on ParaView's PYTHONPATH (Debian's python3-numba unpacked there,
say, to measure the plugin with the compiled tokenizer without installing numba system-wide).
`--profile` runs the plugin with MESHIO_COURSE_PROFILE=1 and prints, for its best run on each
number of ranks, the table of its phases per rank (wall and CPU seconds, VmHWM at the phase's
end: `meshio_course/course/phases.py`); CPU seconds say more than wall seconds on a machine
shared with other work.

    python -m benchmarks.bench_paraview [--steps 396] [--repeat 2] [--json out.json] [--python-path DIR] [--profile]
"""
from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import meshio_course as mc
from meshio_course.convert import save_any
from meshio_course.course.phases import ENV
from meshio_course.paraview import LOADER
from meshio_course.teapot import build_teapot
from tools.xvfb import ensure_display

RUN = r'''
import json, runpy, sys, time
kind, path, loader = sys.argv[1], sys.argv[2], sys.argv[3]
from paraview import servermanager, simple
PROBE = """
import numpy as np
from vtkmodules.vtkCommonCore import vtkDoubleArray
status = dict(l.split(':', 1) for l in open('/proc/self/status') if ':' in l)
io = dict(l.split(':', 1) for l in open('/proc/self/io'))
kb = lambda k: float(status[k].split()[0])
inp = self.GetInput()
for name, value in (('rss', kb('VmRSS')), ('hwm', kb('VmHWM')), ('rchar', float(io['rchar'])),
                    ('points', inp.GetNumberOfPoints() if inp is not None else 0),
                    ('cells', inp.GetNumberOfCells() if inp is not None else 0)):
    a = vtkDoubleArray(); a.SetName(name); a.InsertNextValue(value)
    self.GetOutput().GetFieldData().AddArray(a)
"""
ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
def probe(source=None):
    p = simple.ProgrammableFilter(Input=source) if source is not None else simple.ProgrammableSource()
    p.OutputDataSetType = "vtkTable"
    p.Script = PROBE
    p.UpdatePipeline()
    out = []
    for r in range(ranks):
        fd = servermanager.Fetch(p, r).GetFieldData()
        out.append({fd.GetArray(i).GetName(): fd.GetArray(i).GetValue(0) for i in range(fd.GetNumberOfArrays())})
    return out
if kind == "course":
    runpy.run_path(loader)
before = probe()
t0 = time.perf_counter()
reader = simple.CourseMeshReader(FileName=path) if kind == "course" else simple.OpenDataFile(path)
reader.UpdatePipeline()
seconds = time.perf_counter() - t0
after = probe(reader)
print("RESULT " + json.dumps({"seconds": seconds, "ranks": ranks, "reader": reader.GetXMLName(),
      "per_rank": [{"before_kb": b["rss"], "hwm_kb": a["hwm"], "points": a["points"], "cells": a["cells"],
                    "read_bytes": a["rchar"] - b["rchar"]}
                   for b, a in zip(before, after)]}))
'''


PYTHON_PATH: list[str] = []
PROFILE: list[bool] = [False]


def _env():
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV",
                                                             "VTK_DEFAULT_OPENGL_WINDOW")}
    if PYTHON_PATH:
        env["PYTHONPATH"] = os.pathsep.join(PYTHON_PATH)
    env["OMPI_ALLOW_RUN_AS_ROOT"] = env["OMPI_ALLOW_RUN_AS_ROOT_CONFIRM"] = "1"
    env["OMPI_MCA_rmaps_base_oversubscribe"] = "1"
    return env


def run(script, kind, path, ranks):
    cmd = ["pvbatch", str(script), kind, str(path), str(LOADER)]
    if ranks > 1:
        cmd = ["mpiexec", "-n", str(ranks)] + cmd
    env = _env()
    if PROFILE[0] and kind == "course":
        env[ENV] = "1"
    r = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=3600)
    line = next((ln for ln in r.stdout.splitlines() if ln.startswith("RESULT ")), None)
    if r.returncode != 0 or line is None:
        raise RuntimeError(f"{' '.join(cmd)} failed ({r.returncode}): {r.stderr[-2000:]}")
    result = json.loads(line[len("RESULT "):])
    result["phases"] = _phases(r.stderr + r.stdout)
    return result


def _phases(text):
    """{process label: [(phase, wall s, cpu s, hwm MB)]} from the profile lines of a run."""
    out: dict[str, list] = {}
    for ln in text.splitlines():
        w = ln.split()
        if len(w) >= 11 and w[0] == "profile" and w[-1] == "MB":
            label, name = " ".join(w[1:3]), " ".join(w[3:-8])
            out.setdefault(label, []).append((name, float(w[-8]), float(w[-5]), float(w[-2])))
    return out


def _phase_table(result):
    """The phases of a run's shared read (or serial read), ranks as columns."""
    labels = sorted(k for k in result["phases"] if k.startswith("rank")) or sorted(result["phases"])
    if not labels:
        return ""
    names = [name for name, *_ in result["phases"][labels[0]]]
    rows = [f"    {'phase':18s}" + "".join(f"{lab:>26s}" for lab in labels)]
    for k, name in enumerate(names):
        cells = []
        for lab in labels:
            ph = result["phases"][lab]
            cells.append(f"{ph[k][1]:7.2f} s ({ph[k][2]:5.2f} cpu) {ph[k][3]:5.0f} MB" if k < len(ph) else "")
        rows.append(f"    {name:18s}" + "".join(f"{c:>26s}" for c in cells))
    return "\n".join(rows)


def _load():
    with open("/proc/loadavg") as f:
        return f.read().split()[0]


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--steps", type=int, default=396, help="samples per patch side (396: 10.0M faces)")
    p.add_argument("--repeat", type=int, default=2, help="runs per configuration (best time kept)")
    p.add_argument("--json", help="also write the results as JSON here")
    p.add_argument("--python-path", action="append", default=[], help="a folder for ParaView's PYTHONPATH")
    p.add_argument("--profile", action="store_true", help="print the plugin's phases per rank")
    args = p.parse_args(argv)
    PYTHON_PATH[:] = args.python_path
    PROFILE[0] = args.profile
    missing = [t for t in ("pvbatch", "mpiexec") if shutil.which(t) is None]
    if missing:
        print(f"bench_paraview: not installed: {', '.join(missing)} (make test-paraview installs them)",
              file=sys.stderr)
        return 2
    ensure_display()
    loads = [_load()]
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        t0 = time.perf_counter()
        mesh = build_teapot(args.steps)
        files = {"course": tmp / "teapot.obj", "ply": tmp / "teapot.ply", "vtp": tmp / "teapot.vtp"}
        mc.write(files["course"], mesh)
        save_any(files["ply"], mesh)
        save_any(files["vtp"], mesh)
        n, m = mesh.n_points, mesh.n_faces
        sizes = {k: f.stat().st_size for k, f in files.items()}
        del mesh
        print(f"teapot {args.steps}: {n:,} points, {m:,} faces; generated in {time.perf_counter() - t0:.0f} s; "
              + ", ".join(f"{k} {f.stat().st_size / 1e6:.0f} MB" for k, f in files.items()))
        script = tmp / "run.py"
        script.write_text(RUN)
        results = {}
        for ranks in (1, 2):
            for kind in ("course", "ply", "vtp"):
                runs = [run(script, kind, files[kind], ranks) for _ in range(args.repeat)]
                loads.append(_load())
                best = min(runs, key=lambda r: r["seconds"])
                best["all_seconds"] = [r["seconds"] for r in runs]
                best["hwm_kb_max"] = max(max(pr["hwm_kb"] for pr in r["per_rank"]) for r in runs)
                results[f"{kind}-{ranks}"] = best
                print(_line(kind, ranks, best), flush=True)
                if PROFILE[0] and kind == "course":
                    print(_phase_table(best), flush=True)
    print()
    for ranks in (1, 2):
        c = results[f"course-{ranks}"]
        for peer in ("ply", "vtp"):
            o = results[f"{peer}-{ranks}"]
            print(f"{ranks} rank(s): plugin / {peer} reader: time {c['seconds'] / o['seconds']:.1f}x, "
                  f"peak per rank {_peak(c) / _peak(o):.2f}x, bytes read per rank {_bytes(c) / _bytes(o):.2f}x")
    c1, c2 = results["course-1"], results["course-2"]
    shares = ", ".join(f"{pr['read_bytes'] / sizes['course']:.2f}" for pr in c2["per_rank"])
    print(f"plugin, 2 ranks / 1 rank: time {c2['seconds'] / c1['seconds']:.2f}x, "
          f"peak per rank {_peak(c2) / _peak(c1):.2f}x, "
          f"rise per rank {_rise(c2) / _rise(c1):.2f}x, "
          f"bytes read per rank {_bytes(c2) / _bytes(c1):.2f}x ({shares} of the file)")
    spread = max(max(r["all_seconds"]) / min(r["all_seconds"]) for r in results.values())
    print(f"machine: {os.cpu_count()} cores; load average (1 min) {' -> '.join(loads)}; "
          f"slowest/fastest repeat up to {spread:.2f}x")
    if args.json:
        Path(args.json).write_text(json.dumps({"steps": args.steps, "points": n, "faces": m, "bytes": sizes,
                                               "loads": loads, "results": results}, indent=2))
    return 0


def _peak(r):
    return max(pr["hwm_kb"] for pr in r["per_rank"])


def _bytes(r):
    return max(pr["read_bytes"] for pr in r["per_rank"])


def _rise(r):
    return max(pr["hwm_kb"] - pr["before_kb"] for pr in r["per_rank"])


def _line(kind, ranks, r):
    ranks_text = "; ".join(f"rank {i}: {pr['cells']:,.0f} faces, {pr['points']:,.0f} points, "
                           f"VmHWM {pr['hwm_kb'] / 1024:.0f} MB (+{(pr['hwm_kb'] - pr['before_kb']) / 1024:.0f}), "
                           f"read {pr['read_bytes'] / 1e6:.0f} MB"
                           for i, pr in enumerate(r["per_rank"]))
    times = "/".join(f"{s:.1f}" for s in r["all_seconds"])
    return f"{kind:6s} {ranks} rank(s) [{r['reader']}]: {r['seconds']:.1f} s (runs {times} s); {ranks_text}"


if __name__ == "__main__":
    sys.exit(main())
