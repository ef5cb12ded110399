"""Other-format reading: the project's NumPy readers against the path they replaced and the one rejected.

Saves Newell's teapot at 160x160 cells per patch (819,841 points, 1,638,400 triangles,
`build_teapot(160)`) with `save_any` as binary PLY and as ASCII PLY (VTK's writer, float32
normals), then reads each, in paired fresh processes, `--repeat` times interleaved, three ways:

* `formats`: `meshio_course.load_any`, the project's checked NumPy reader;
* `vtk`: the path before it, VTK's vtkPLYReader behind the pre-check that refused truncated
  files (`_check_ply`, as it was) and `from_polydata`, in the reading process;
* `child`: VTK's reader in a child process whose crash would become an error (the alternative
  rejected): spawn, import VTK, read, hand the arrays back through a file in /dev/shm.

Each process reports the read alone (after its imports and a warm-up read of a small file) and
its peak memory above the interpreter's after imports; a fresh process also pays its imports
(VTK's readers, or numba and the cached tokenizer for ASCII, loaded by the warm-up here),
reported apart.  Prints medians and the ratios
of `vtk` and `child` to `formats` (above 1: the project is faster).

    python -m benchmarks.bench_formats [--steps 160] [--repeat 5]
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

import numpy as np

from meshio_course.convert import save_any, to_polydata
from meshio_course.teapot import build_teapot

PROBE = r"""
import json, os, sys, time
which, path, warm = sys.argv[1], sys.argv[2], sys.argv[3]
def hwm_kb():   # this process's resident high-water mark
    for line in open("/proc/self/status"):
        if line.startswith("VmHWM:"):
            return int(line.split()[1])
t0 = time.perf_counter()
if which == "formats":
    import meshio_course as mc
    import meshio_course.course.stream as fmt
    small, fmt.SMALL_FILE = fmt.SMALL_FILE, -1      # warm up through the compiled tokenizer too
    mc.load_any(warm)
    fmt.SMALL_FILE = small
    read = mc.load_any
elif which == "vtk":
    from benchmarks.bench_formats import vtk_path as read
else:
    from benchmarks.bench_formats import child_path as read
read(warm)
imports = time.perf_counter() - t0
base = hwm_kb()
t0 = time.perf_counter()
mesh = read(path)
seconds = time.perf_counter() - t0
print(json.dumps({"seconds": seconds, "imports": imports, "peak_mb": (hwm_kb() - base) / 1024,
                  "n_faces": int(mesh.n_faces)}))
"""

_PLY_SIZES = {"char": 1, "int8": 1, "uchar": 1, "uint8": 1, "short": 2, "int16": 2, "ushort": 2,
              "uint16": 2, "int": 4, "int32": 4, "uint": 4, "uint32": 4, "float": 4, "float32": 4,
              "double": 8, "float64": 8}


def _check_ply(path: str) -> None:
    """The pre-check the VTK path ran before vtkPLYReader (meshio_course 0.2.0, unchanged)."""
    with open(path, "rb") as f:
        data = f.read(1 << 16)
        end = data.find(b"end_header")
        body_start = data.index(b"\n", end) + 1
        header = data[:end].decode("ascii", "replace").split("\n")
        f.seek(0, os.SEEK_END)
        size = f.tell()
    fmt, elements = "ascii", []
    for line in header:
        w = line.split()
        if not w:
            continue
        if w[0] == "format" and len(w) > 1:
            fmt = w[1]
        elif w[0] == "element" and len(w) == 3:
            elements.append([w[1], int(w[2]) if w[2].isdigit() else 0, 0])
        elif w[0] == "property" and elements:
            e = elements[-1]
            if len(w) >= 5 and w[1] == "list":
                least = 3 if e[0] == "face" else 0
                e[2] += _PLY_SIZES.get(w[2], 1) + least * _PLY_SIZES.get(w[3], 1)
            elif len(w) >= 3:
                e[2] += _PLY_SIZES.get(w[1], 1)
    if fmt.startswith("binary"):
        if size - body_start < sum(n * b for _, n, b in elements):
            raise ValueError("truncated PLY")
    else:
        with open(path, "rb") as f:
            f.seek(body_start)
            lines = sum(1 for line in f if line.strip())
        if lines < sum(n for _, n, _ in elements):
            raise ValueError("truncated PLY")


def vtk_path(path: str):
    """The VTK path: the pre-check, vtkPLYReader, `from_polydata`, in this process."""
    from vtkmodules.vtkIOPLY import vtkPLYReader

    from meshio_course.convert import from_polydata
    _check_ply(path)
    reader = vtkPLYReader()
    reader.SetFileName(path)
    reader.Update()
    return from_polydata(reader.GetOutput(), path)


CHILD = r"""
import sys, numpy as np
from benchmarks.bench_formats import vtk_path
mesh = vtk_path(sys.argv[1])
np.save(sys.argv[2] + "p.npy", mesh.points)
np.save(sys.argv[2] + "f.npy", mesh.faces)
np.save(sys.argv[2] + "n.npy", mesh.normals)
"""


def child_path(path: str):
    """VTK's reader in a child process: its death would be an error, not this process's."""
    from meshio_course.mesh import CourseMesh
    with tempfile.TemporaryDirectory(dir="/dev/shm" if os.path.isdir("/dev/shm") else None) as tmp:
        stem = os.path.join(tmp, "m")
        r = subprocess.run([sys.executable, "-c", CHILD, path, stem], capture_output=True)
        if r.returncode:
            raise ValueError(f"{path}: the reader died ({r.returncode})")
        return CourseMesh(np.load(stem + "p.npy"), np.load(stem + "f.npy"), np.load(stem + "n.npy"))


def probe(which: str, path: str, warm: str) -> dict:
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    r = subprocess.run([sys.executable, "-c", PROBE, which, path, warm], capture_output=True, text=True,
                       cwd=root, timeout=900)
    if r.returncode:
        raise RuntimeError(f"{which} on {path}: {r.stderr[-400:]}")
    return json.loads(r.stdout)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=160, help="cells per patch side (default 160)")
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args(argv)
    mesh = build_teapot(args.steps)
    with tempfile.TemporaryDirectory() as tmp:
        files = {"binary PLY": os.path.join(tmp, "teapot.ply"), "ASCII PLY": os.path.join(tmp, "ascii.ply")}
        save_any(files["binary PLY"], mesh)
        poly = to_polydata(mesh)
        poly.point_data["Normals"] = np.asarray(mesh.normals, np.float32)
        poly.save(files["ASCII PLY"], binary=False, recompute_normals=False)
        small = build_teapot(4)
        warm = {"binary PLY": os.path.join(tmp, "warm.ply"), "ASCII PLY": os.path.join(tmp, "warm_a.ply")}
        save_any(warm["binary PLY"], small)
        to_polydata(small).save(warm["ASCII PLY"], binary=False)
        print(f"teapot at {args.steps}x{args.steps}: {mesh.n_points:,} points, {mesh.n_faces:,} triangles; "
              + ", ".join(f"{k} {os.path.getsize(p) / 1e6:.1f} MB" for k, p in files.items()))
        for label, path in files.items():
            runs = {w: [] for w in ("formats", "vtk", "child")}
            for _ in range(args.repeat):                     # interleaved: the noise hits all alike
                for which in runs:
                    runs[which].append(probe(which, path, warm[label]))
            med = {w: statistics.median(r["seconds"] for r in rs) for w, rs in runs.items()}
            print(f"\n{label}, median of {args.repeat} (read only; imports of a fresh process apart):")
            for which, rs in runs.items():
                peak = statistics.median(r['peak_mb'] for r in rs)
                print(f"  {which:8s} {med[which]:6.2f} s (range {min(r['seconds'] for r in rs):.2f}-"
                      f"{max(r['seconds'] for r in rs):.2f}), peak {peak:5.0f} MB"
                      f" above imports, imports {statistics.median(r['imports'] for r in rs):.2f} s")
            print(f"  ratio vtk / formats {med['vtk'] / med['formats']:.2f}x, "
                  f"child / formats {med['child'] / med['formats']:.2f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
