"""The normals accuracy study and its charts: `python -m benchmarks.study_normals [--quick] [--no-peers]`.

Owns the test meshes with exact normals (`study_meshes`), the peer libraries'
vertex normals (`peer_methods`: libigl, VTK, trimesh, Open3D, pymeshlab, each
skipped with a notice when absent), `angular_error`, and `run_study`, which
writes docs/normals_speed_accuracy.png, docs/normals_convergence.png and
docs/normals_speed_accuracy.md (written to a temporary file, then renamed).
The peers are imported where they are measured: each is optional.
"""
from __future__ import annotations

import argparse
import math
import os
import platform
import sys
import time
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import matplotlib
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.lines import Line2D
from matplotlib.ticker import LogLocator, NullFormatter
from numpy.typing import ArrayLike

from meshio_course import normals as N
from meshio_course import surfaces as S
from meshio_course.files import atomic_path

matplotlib.use("Agg")     # charts to files, whatever display there is

__all__ = ["StudyMesh", "study_meshes", "angular_error", "peer_methods", "run_study", "FAMILIES"]


@dataclass
class StudyMesh:
    family: str
    resolution: str
    points: np.ndarray
    faces: np.ndarray
    exact: np.ndarray          # exact unit normals at the points

    @property
    def n_faces(self) -> int:
        return int(self.faces.shape[0])

    @property
    def edge_length(self) -> float:
        p, f = self.points, self.faces
        e = np.concatenate([p[f[:, 1]] - p[f[:, 0]], p[f[:, 2]] - p[f[:, 1]], p[f[:, 0]] - p[f[:, 2]]])
        return float(np.mean(np.linalg.norm(e, axis=1)))


def angular_error(n: ArrayLike, exact: ArrayLike) -> np.ndarray:
    """Angle in degrees between rows (atan2 form: accurate for tiny angles)."""
    n = np.asarray(n, np.float64)
    exact = np.asarray(exact, np.float64)
    c = np.linalg.norm(np.cross(n, exact), axis=1)
    d = np.einsum("ij,ij->i", n, exact)
    return np.degrees(np.arctan2(c, d))


# --------------------------------------------------------------------------- meshes
_SPHERE = None


def _sphere_implicit():
    global _SPHERE
    if _SPHERE is None:
        _SPHERE = S.builtin("sphere")
    return _SPHERE


def _uv_sphere(n_lat, n_lon, dtype=np.float64):
    surf = S.builtin("sphere-uv")
    p, f, uv = surf.tessellate(n_lat, n_lon)
    if dtype != np.float64:
        p = p.astype(dtype)
        return p, f, _sphere_implicit().normal(p.astype(np.float64))
    return p, f, surf.exact_normals(uv)


def _jitter_sphere(sub, rng):
    p, f = S.icosphere(sub)
    edge = 1.1 / 2 ** sub
    p = p + rng.uniform(-0.3, 0.3, p.shape) * edge
    p /= np.linalg.norm(p, axis=1, keepdims=True)
    return p, f, p.copy()


def _torus(nu, nv):
    surf = S.builtin("torus-uv")
    p, f, uv = surf.tessellate(nu, nv)
    return p, f, surf.exact_normals(uv)


def _sliver_torus(nu, nv, rng):
    """Torus on a jittered (u, v) grid whose minor-angle columns come in pairs
    1e-6 apart: every other column of triangles has aspect ratio ~1e6.  Each point
    is jittered (up to 0.2 cells); a sliver pair shares its jitter, so the slivers'
    planes stay tangent (their short edge is along dS/dv)."""
    surf = S.builtin("torus-uv")
    du, dv = 2 * math.pi / nu, 2 * math.pi / nv
    U, V = np.meshgrid(np.arange(nu) * du, np.arange(nv) * dv, indexing="ij")
    ju = rng.uniform(-0.2, 0.2, U.shape) * du
    jv = rng.uniform(-0.2, 0.2, V.shape) * dv
    ju[:, 1::2] = ju[:, 0::2][:, : ju[:, 1::2].shape[1]]
    jv[:, 1::2] = jv[:, 0::2][:, : jv[:, 1::2].shape[1]]
    V = V.copy()
    V[:, 1::2] = V[:, 0::2][:, : V[:, 1::2].shape[1]] + 1e-6 * dv
    U = U + ju
    V = V + jv
    P = surf.evaluate(U, V)[0].reshape(-1, 3)
    idx = np.arange(nu * nv).reshape(nu, nv)
    a = idx
    b = np.roll(idx, -1, 0)
    c = np.roll(b, -1, 1)
    d = np.roll(idx, -1, 1)
    f = np.concatenate([np.stack([a, b, c], -1).reshape(-1, 3), np.stack([a, c, d], -1).reshape(-1, 3)])
    return P, f, surf.normal(U.ravel(), V.ravel())


def _ellipsoid(n):
    surf = S.builtin("ellipsoid")
    p, f = surf.tessellate(n)
    return p, f, surf.normal(p)


def _teapot(k):
    p, f, n = S.builtin("teapot").tessellate(k, course=True)
    return p, f, n


FAMILIES = ("uv sphere", "uv sphere (float32)", "icosphere", "jittered sphere",
            "ellipsoid 1:2:3", "torus", "sliver torus", "teapot")


def study_meshes(quick: bool = False, families: Iterable[str] | None = None) -> Iterator[StudyMesh]:
    """Yield StudyMesh for every family (or those named) at 5 resolutions (2 small ones when quick)."""
    rng = np.random.default_rng(2024)
    plan: dict[str, list[Any]] = {
        "uv sphere": [(25, 50), (50, 100), (100, 200), (200, 400), (300, 600)],
        "uv sphere (float32)": [(25, 50), (50, 100), (100, 200), (200, 400), (300, 600)],
        "icosphere": [3, 4, 5, 6, 7],
        "jittered sphere": [3, 4, 5, 6, 7],
        "ellipsoid 1:2:3": [24, 40, 72, 128, 200],
        "torus": [(24, 12), (48, 24), (96, 48), (192, 96), (384, 192)],
        "sliver torus": [(24, 12), (48, 24), (96, 48), (192, 96), (384, 192)],
        "teapot": [4, 8, 16, 32, 64],
    }
    for fam in FAMILIES:
        if families is not None and fam not in families:
            continue
        for res in (plan[fam][:2] if quick else plan[fam]):
            if fam == "uv sphere":
                p, f, e = _uv_sphere(*res)
            elif fam == "uv sphere (float32)":
                p, f, e = _uv_sphere(res[0], res[1], dtype=np.float32)
            elif fam == "icosphere":
                p, f = S.icosphere(res)
                e = p.copy()
            elif fam == "jittered sphere":
                p, f, e = _jitter_sphere(res, rng)
            elif fam == "ellipsoid 1:2:3":
                p, f, e = _ellipsoid(res)
            elif fam == "torus":
                p, f, e = _torus(*res)
            elif fam == "sliver torus":
                p, f, e = _sliver_torus(res[0], res[1], rng)
            else:
                p, f, e = _teapot(res)
            label = "x".join(map(str, res)) if isinstance(res, tuple) else str(res)
            yield StudyMesh(fam, label, p, f, e)


# --------------------------------------------------------------------------- peers
@dataclass
class Method:
    name: str          # e.g. "libigl angle"
    library: str       # "project", "libigl", ...
    weighting: str
    prepare: Callable[..., Any]    # (points, faces) -> state
    run: Callable[..., Any]        # state -> (n, 3) normals


def _project_methods():
    out = []
    for w in N.WEIGHTINGS:
        out.append(Method(f"project {w}", "project", w, lambda p, f: (p, f),
                          lambda st, w=w: N.vertex_normals(st[0], st[1], w)))
    return out


def peer_methods(notice: Callable[[str], object] = print) -> list[Method]:
    """Every installed peer's vertex-normal routines, by weighting; absent ones noticed."""
    out = []
    try:
        import igl
        kinds = {"constant": igl.PER_VERTEX_NORMALS_WEIGHTING_TYPE_UNIFORM,
                 "area": igl.PER_VERTEX_NORMALS_WEIGHTING_TYPE_AREA,
                 "angle": igl.PER_VERTEX_NORMALS_WEIGHTING_TYPE_ANGLE}
        for w, k in kinds.items():
            out.append(Method(f"libigl {w}", "libigl", w,
                              lambda p, f: (np.ascontiguousarray(p, np.float64),
                                            np.ascontiguousarray(f, np.int64)),
                              lambda st, k=k: igl.per_vertex_normals(st[0], st[1], k)))
    except Exception as exc:  # ImportError or a broken binary
        notice(f"skipped libigl: {type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else ''}")
    try:
        import vtk  # noqa: F401
        from vtk.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray, vtk_to_numpy

        def to_pd(p, f):
            pd = vtk.vtkPolyData()
            pts = vtk.vtkPoints()
            pts.SetData(numpy_to_vtk(np.ascontiguousarray(p, np.float64), deep=True))
            pd.SetPoints(pts)
            cells = vtk.vtkCellArray()
            off = numpy_to_vtkIdTypeArray(np.arange(0, 3 * f.shape[0] + 1, 3, dtype=np.int64), deep=True)
            con = numpy_to_vtkIdTypeArray(np.ascontiguousarray(f.ravel(), np.int64), deep=True)
            cells.SetData(off, con)
            pd.SetPolys(cells)
            return pd

        def pdn(pd):
            flt = vtk.vtkPolyDataNormals()
            flt.SetInputData(pd)
            flt.SplittingOff()
            flt.ConsistencyOff()
            flt.AutoOrientNormalsOff()
            flt.ComputePointNormalsOn()
            flt.ComputeCellNormalsOff()
            flt.Update()
            return vtk_to_numpy(flt.GetOutput().GetPointData().GetNormals()).astype(np.float64)

        def tmpn(pd):
            flt = vtk.vtkTriangleMeshPointNormals()
            flt.SetInputData(pd)
            flt.Update()
            return vtk_to_numpy(flt.GetOutput().GetPointData().GetNormals()).astype(np.float64)
        out.append(Method("vtkPolyDataNormals constant", "vtkPolyDataNormals", "constant", to_pd, pdn))
        out.append(Method("vtkTriangleMeshPointNormals area", "vtkTriangleMeshPointNormals", "area",
                          to_pd, tmpn))
    except Exception as exc:
        notice(f"skipped VTK: {type(exc).__name__}: {exc}")
    try:
        import trimesh

        def tm_prep(p, f):
            return trimesh.Trimesh(vertices=p, faces=f, process=False, validate=False)

        def tm_run(m):
            m._cache.clear()
            return np.asarray(m.vertex_normals, np.float64)
        out.append(Method("trimesh angle", "trimesh", "angle", tm_prep, tm_run))
    except Exception as exc:
        notice(f"skipped trimesh: {type(exc).__name__}: {exc}")
    try:
        import open3d as o3d

        def o3_prep(p, f):
            return o3d.geometry.TriangleMesh(o3d.utility.Vector3dVector(np.asarray(p, np.float64)),
                                             o3d.utility.Vector3iVector(np.asarray(f, np.int32)))

        def o3_run(m):
            # Open3D reuses triangle normals from an earlier call: drop them so that
            # every run computes everything (area-weighted, like its first call)
            m.triangle_normals = o3d.utility.Vector3dVector()
            m.compute_vertex_normals(normalized=True)
            return np.asarray(m.vertex_normals)
        out.append(Method("Open3D area", "Open3D", "area", o3_prep, o3_run))
    except Exception as exc:
        notice(f"skipped Open3D: {type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else ''}")
    try:
        import pymeshlab
        modes = {"constant": "Simple Average", "area": "By Area", "angle": "By Angle",
                 "max": "As defined by N. Max"}

        def ml_prep(p, f):
            ms = pymeshlab.MeshSet()
            ms.add_mesh(pymeshlab.Mesh(vertex_matrix=np.asarray(p, np.float64),
                                       face_matrix=np.asarray(f, np.int32)))
            return ms
        for w, mode in modes.items():
            out.append(Method(f"pymeshlab {w}", "pymeshlab", w, ml_prep,
                              lambda ms, mode=mode: (ms.compute_normal_per_vertex(weightmode=mode),
                                                     ms.current_mesh().vertex_normal_matrix())[1]))
    except Exception as exc:
        notice(f"skipped pymeshlab: {type(exc).__name__}: {exc}")
    return out


def time_method(method: Method, state: object, repeat: int = 3) -> tuple[float, np.ndarray]:
    """(median seconds, last result) of `repeat` runs after one warm-up run."""
    res = method.run(state)
    ts = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        res = method.run(state)
        ts.append(time.perf_counter() - t0)
    return float(np.median(ts)), res


# --------------------------------------------------------------------------- the study
def run_study(out_dir: str = "docs", quick: bool = False, peers: bool = True,
              log: Callable[[str], object] = print, repeat: int = 3,
              families: Iterable[str] | None = None) -> list[dict]:
    """Measure every method on every mesh; write the charts and the table.  Returns the rows."""
    N.warm_up()
    methods = _project_methods() + (peer_methods(log) if peers else [])
    rows = []
    t_start = time.perf_counter()
    for mesh in study_meshes(quick, families):
        h = mesh.edge_length
        for m in methods:
            try:
                st = m.prepare(mesh.points, mesh.faces)
                sec, n = time_method(m, st, repeat=repeat)
            except Exception as exc:  # a peer failing on a mesh is reported, not fatal
                log(f"  {m.name} failed on {mesh.family} {mesh.resolution}: {exc}")
                continue
            n = np.asarray(n, np.float64)
            finite = np.all(np.isfinite(n), axis=1)
            err = angular_error(np.where(finite[:, None], n, 0.0), mesh.exact)
            err[~finite] = 180.0
            rows.append(dict(family=mesh.family, resolution=mesh.resolution, faces=mesh.n_faces,
                             edge=h, method=m.name, library=m.library, weighting=m.weighting,
                             mean=float(err.mean()), p95=float(np.percentile(err, 95)),
                             max=float(err.max()), nonfinite=int((~finite).sum()), seconds=sec,
                             s_per_mtri=sec / (mesh.n_faces / 1e6)))
        log(f"{mesh.family:20s} {mesh.resolution:>8s} {mesh.n_faces:8d} triangles  "
            f"({time.perf_counter() - t_start:.0f} s)")
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    _chart_speed(rows, out / "normals_speed_accuracy.png")
    _chart_convergence(rows, out / "normals_convergence.png")
    _write_atomic(out / "normals_speed_accuracy.md", _table(rows, quick))
    log(f"wrote {out / 'normals_speed_accuracy.png'}, {out / 'normals_convergence.png'}, "
        f"{out / 'normals_speed_accuracy.md'}")
    return rows


def _write_atomic(path: Path, text: str):
    with atomic_path(path, ".tmp") as tmp:
        with open(tmp, "w", encoding="utf-8") as fh:
            fh.write(text)


def _savefig_atomic(fig, path: Path):
    with atomic_path(path, ".png") as tmp:
        fig.savefig(tmp, dpi=110, format="png")


_COLORS = {"constant": "tab:blue", "area": "tab:orange", "angle": "tab:green", "max": "tab:red"}
_MARKERS = {"project": "o", "libigl": "s", "vtkPolyDataNormals": "^", "vtkTriangleMeshPointNormals": "v",
            "trimesh": "D", "Open3D": "P", "pymeshlab": "X"}


def _log_ticks(ax):
    for axis in (ax.xaxis, ax.yaxis):
        axis.set_major_locator(LogLocator(base=10, numticks=8))
        axis.set_minor_formatter(NullFormatter())


def _grid(n):
    cols = 4
    return (n + cols - 1) // cols, cols


def _panels(rows):
    """(pyplot, figure, axes, families): one panel per mesh family present in `rows`."""
    fams = [f for f in FAMILIES if any(r["family"] == f for r in rows)]
    nr, nc = _grid(len(fams))
    fig, axes = plt.subplots(nr, nc, figsize=(4.2 * nc, 3.6 * nr), squeeze=False)
    return plt, fig, axes, fams


def _chart_speed(rows, path):
    plt, fig, axes, fams = _panels(rows)
    for ax, fam in zip(axes.flat, fams):
        rs = [r for r in rows if r["family"] == fam]
        sizes = sorted({r["faces"] for r in rs})
        for r in rs:
            k = sizes.index(r["faces"])
            ax.scatter(r["s_per_mtri"], max(r["mean"], 1e-12), s=14 + 14 * k,
                       c=_COLORS[r["weighting"]], marker=_MARKERS.get(r["library"], "o"),
                       alpha=0.8, edgecolors="k" if r["library"] == "project" else "none",
                       linewidths=0.6)
        _style_panel(ax, fam, "time per million triangles (s)", "mean angular error (deg)")
    for ax in list(axes.flat)[len(fams):]:
        ax.axis("off")
    handles = [Line2D([], [], ls="", marker="o", color=c, label=w) for w, c in _COLORS.items()]
    libs = sorted({r["library"] for r in rows}, key=lambda s: list(_MARKERS).index(s) if s in _MARKERS else 99)
    handles += [Line2D([], [], ls="", marker=_MARKERS.get(l, "o"), color="gray", label=l) for l in libs]
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), fontsize=8, frameon=False)
    fig.suptitle("Vertex normals: mean angular error against time per million triangles "
                 "(marker size grows with resolution; lower left is better; errors below 1e-12 "
                 "drawn at 1e-12)", fontsize=10)
    fig.tight_layout(rect=(0, 0.05, 1, 0.96))
    _savefig_atomic(fig, path)
    plt.close(fig)


def _style_panel(ax, title, xlabel, ylabel):
    """One log-log panel of a chart grid, styled alike in both charts."""
    ax.set_xscale("log")
    ax.set_yscale("log")
    _log_ticks(ax)
    ax.set_title(title, fontsize=10)
    ax.set_xlabel(xlabel, fontsize=8)
    ax.set_ylabel(ylabel, fontsize=8)
    ax.tick_params(labelsize=7)
    ax.grid(True, which="both", alpha=0.2)


def _chart_convergence(rows, path):
    plt, fig, axes, fams = _panels(rows)
    for ax, fam in zip(axes.flat, fams):
        for w, c in _COLORS.items():
            rs = sorted([r for r in rows if r["family"] == fam and r["library"] == "project"
                         and r["weighting"] == w], key=lambda r: r["edge"])
            if not rs:
                continue
            h = [r["edge"] for r in rs]
            ax.plot(h, [max(r["mean"], 1e-12) for r in rs], "-o", color=c, ms=3, label=f"{w} mean")
            ax.plot(h, [max(r["max"], 1e-12) for r in rs], "--", color=c, lw=0.8, label=f"{w} max")
        _style_panel(ax, fam, "mean edge length", "angular error (deg)")
    for ax in list(axes.flat)[len(fams):]:
        ax.axis("off")
    h, l = axes.flat[0].get_legend_handles_labels()
    fig.legend(h, l, loc="lower center", ncol=8, fontsize=8, frameon=False)
    fig.suptitle("Convergence of the four weightings (Shading Lab): angular error against mean edge "
                 "length (solid: mean, dashed: max; below 1e-12 drawn at 1e-12)", fontsize=10)
    fig.tight_layout(rect=(0, 0.05, 1, 0.96))
    _savefig_atomic(fig, path)
    plt.close(fig)


def _table(rows, quick):
    lines = ["# Vertex normals: accuracy and speed", "",
             "Written by `python -m benchmarks.study_normals`" + (" --quick" if quick else "") +
             f" on {platform.machine()} with {os.cpu_count()} CPU(s).  Angular error in degrees "
             "against the exact normals (gradient or dS/du x dS/dv from sympy, limits at "
             "singular points); time is the median of 3 runs after a warm-up, in milliseconds "
             "and seconds per million triangles.  Charts: `normals_speed_accuracy.png`, "
             "`normals_convergence.png`.", ""]
    big = [r for r in rows if r["library"] == "project" and r["faces"] == 357_600
           and r["family"].startswith("uv sphere")]
    if big:
        lines += ["## Headline: the 357,600-triangle UV sphere (300 x 600), degrees", "",
                  "| points | weighting | mean | p95 | max |", "|---|---|---:|---:|---:|"]
        for r in big:
            pts = "float32" if "float32" in r["family"] else "float64"
            lines.append(f"| {pts} | {r['weighting']} | {r['mean']:.2g} | {r['p95']:.2g} | "
                         f"{r['max']:.2g} |")
        lines += ["", "Max's weights are exact on a sphere: with float64 points the error is "
                  "rounding only; with float32 points (as VTK and PyVista store them) it is the "
                  "points' own rounding.", ""]
    for fam in FAMILIES:
        rs = [r for r in rows if r["family"] == fam]
        if not rs:
            continue
        lines += [f"## {fam}", "",
                  "| resolution | triangles | mean edge | method | mean | p95 | max | ms | s/Mtri |",
                  "|---|---:|---:|---|---:|---:|---:|---:|---:|"]
        for r in rs:
            bad = f" ({r['nonfinite']} non-finite)" if r["nonfinite"] else ""
            lines.append(f"| {r['resolution']} | {r['faces']} | {r['edge']:.3g} | {r['method']}{bad} | "
                         f"{r['mean']:.2g} | {r['p95']:.2g} | {r['max']:.2g} | "
                         f"{1e3 * r['seconds']:.3g} | {r['s_per_mtri']:.3g} |")
        lines.append("")
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m benchmarks.study_normals", description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="docs", help="folder for the charts and the table (default docs)")
    ap.add_argument("--quick", action="store_true", help="small resolutions only (seconds)")
    ap.add_argument("--no-peers", action="store_true", help="skip the peer libraries")
    args = ap.parse_args(argv)
    run_study(out_dir=args.out, quick=args.quick, peers=not args.no_peers, log=lambda s: print(s, flush=True))
    return 0


if __name__ == "__main__":
    sys.exit(main())
