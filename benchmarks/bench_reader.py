"""Reader benchmark: meshio_course.read against VTK's vtkOBJReader on the same geometry.

Generates, in a temporary folder, Newell's teapot at 160x160 and 60x60 samples per patch
(1.64M and 230k triangles; `--steps`) as a course file and as a Wavefront OBJ (v, vn, f), then times in
this one process, median of 5: `read`, `read` + `to_polydata`, and vtkOBJReader.
Peak memory is measured in a fresh process per reader (VmHWM above the
interpreter's baseline after imports and a warm-up read through the compiled tokenizer, whose
one-off load of numba is reported apart).  Targets: read >= 2.0x faster than
vtkOBJReader, read + to_polydata >= 1.5x, peak memory <= 2x the file size.

    python -m benchmarks.bench_reader [--steps 160 60] [--repeat 5]
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from typing import IO

import numpy as np

import meshio_course as mc
from meshio_course.teapot import build_teapot

PEAK_SCRIPT = r"""
import json, sys, os
which, path, warm = sys.argv[1], sys.argv[2], sys.argv[3]
def hwm_kb():   # this process's resident high-water mark (ru_maxrss would carry the parent's)
    for line in open("/proc/self/status"):
        if line.startswith("VmHWM:"):
            return int(line.split()[1])
if which == "vtk":
    import vtk
    def run():
        r = vtk.vtkOBJReader(); r.SetFileName(path); r.Update(); return r.GetOutput()
    r = vtk.vtkOBJReader(); r.SetFileName(warm); r.Update()
else:
    import meshio_course as mc
    import meshio_course.course.stream as fmt
    from meshio_course.convert import to_polydata
    before_kernels = hwm_kb()
    small, fmt.SMALL_FILE = fmt.SMALL_FILE, -1      # warm up through the compiled tokenizer
    mc.read(warm)
    fmt.SMALL_FILE = small
    kernels = hwm_kb() - before_kernels             # numba and the cached kernels, loaded once
    to_polydata(mc.read(warm))
    run = (lambda: mc.read(path)) if which == "read" else (lambda: to_polydata(mc.read(path)))
base = hwm_kb()
out = run()
peak = hwm_kb()
print(json.dumps({"base_kb": base, "peak_kb": peak,
                  "kernels_kb": kernels if which != "vtk" else 0}))
"""


def _write_rows(f: IO[str], line: str, rows: np.ndarray) -> None:
    """`line % row` for every row of `rows`, written in blocks."""
    for i in range(0, len(rows), 65536):
        block = rows[i:i + 65536]
        f.write((line * len(block)) % tuple(block.ravel().tolist()))


def write_wavefront(path: str | os.PathLike, mesh: mc.CourseMesh) -> None:
    """`mesh` as a Wavefront OBJ with v, vn and f a//a b//b c//c lines."""
    with open(path, "w") as f:
        f.write("# teapot, same geometry as the course file\n")
        _write_rows(f, "v %.6g %.6g %.6g\n", mesh.points)
        _write_rows(f, "vn %.6g %.6g %.6g\n", mesh.normals)
        _write_rows(f, "f %d//%d %d//%d %d//%d\n", np.repeat(np.asarray(mesh.faces) + 1, 2, axis=1))


def median_time(fn, repeat):
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def peak_memory(which, path, warm):
    r = subprocess.run([sys.executable, "-c", PEAK_SCRIPT, which, path, warm],
                       capture_output=True, text=True, check=True)
    d = json.loads(r.stdout.strip().splitlines()[-1])
    return (d["peak_kb"] - d["base_kb"]) * 1024, d["kernels_kb"] * 1024


def one_size(steps: int, repeat: int) -> bool:
    """Time and measure the readers on the teapot at `steps` samples per patch; True if the targets are met."""
    import vtk

    from meshio_course.convert import to_polydata

    with tempfile.TemporaryDirectory() as tmp:
        t = time.perf_counter()
        mesh = build_teapot(steps)
        course = os.path.join(tmp, "teapot.course")
        wave = os.path.join(tmp, "teapot_wavefront.obj")
        warm = os.path.join(tmp, "warm.course")
        mc.write(course, mesh)
        write_wavefront(wave, mesh)
        mc.write(warm, build_teapot(2))
        size = os.path.getsize(course)
        print(f"teapot {steps}x{steps} per patch: {mesh.n_points} points, "
              f"{mesh.n_faces} triangles; course file {size / 1e6:.1f} MB, Wavefront "
              f"{os.path.getsize(wave) / 1e6:.1f} MB (generated in {time.perf_counter() - t:.1f} s)")

        mc.read(warm)                     # compile / load the cached kernels first
        to_polydata(mc.read(warm))

        def vtk_read():
            r = vtk.vtkOBJReader()
            r.SetFileName(wave)
            r.Update()
            return r.GetOutput()

        check = mc.read(course)
        assert check.n_faces == mesh.n_faces
        t_read = median_time(lambda: mc.read(course), repeat)
        t_poly = median_time(lambda: to_polydata(mc.read(course)), repeat)
        t_vtk = median_time(vtk_read, repeat)
        out = vtk_read()
        assert out.GetNumberOfCells() == mesh.n_faces

        m_read, kernels = peak_memory("read", course, warm)
        m_poly, _ = peak_memory("poly", course, warm)
        m_vtk, _ = peak_memory("vtk", wave, warm)

    rows = [("meshio_course.read", t_read, m_read), ("read + to_polydata", t_poly, m_poly),
            ("vtkOBJReader", t_vtk, m_vtk)]
    print(f"\n{'reader':<22}{'median s':>10}{'Mtri/s':>9}{'peak MB':>10}{'x file':>8}")
    for name, t, mem in rows:
        print(f"{name:<22}{t:>10.3f}{mesh.n_faces / t / 1e6:>9.1f}{mem / 1e6:>10.1f}{mem / size:>8.2f}")
    r1, r2 = t_vtk / t_read, t_vtk / t_poly
    print(f"\nspeed-up vs vtkOBJReader: read {r1:.2f}x (target >= 2.0), "
          f"read + to_polydata {r2:.2f}x (target >= 1.5)")
    print(f"peak memory of read: {m_read / size:.2f}x the file size (target <= 2.0), above an "
          f"interpreter that has read once (loading numba and the compiled kernels, a one-off "
          f"{kernels / 1e6:.0f} MB; small files never load them)")
    met = r1 >= 2.0 and r2 >= 1.5 and m_read <= 2 * size
    print("targets met" if met else "targets NOT met")
    return met


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--steps", type=int, nargs="+", default=[160, 60],
                    help="teapot samples per patch side, one run for each (160: 1.64M triangles, 60: 230k)")
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args(argv)
    met = [one_size(steps, args.repeat) for steps in args.steps]
    print(f"\ntargets met on {sum(met)} of {len(met)} sizes")
    return 0


if __name__ == "__main__":
    sys.exit(main())
