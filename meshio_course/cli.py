"""`course-mesh`: the HW#21 report (`info`), validation (`info --check`) and `convert`.

Other subcommands (`normal`, `bench`) are registered by `meshio_course.cli_normals`;
`bench render` is the one command that reaches into `app` (imported only when it runs).
Bad input exits 2 with one line on stderr: `course-mesh: error: FILE:LINE:COL: message`.
"""
from __future__ import annotations

import argparse
import json
import re
import sys

import numpy as np

from .format import CourseFormatError, ReadCancelled
from .mesh import CourseMesh, bounding_box

__all__ = ["main", "report_lines", "report_dict", "check_mesh", "OneLineParser", "glue_negative_values"]


class OneLineParser(argparse.ArgumentParser):
    """argparse that reports a usage error in one line (`PROG: error: ...`), exit 2."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message} (see --help)\n")


_NEGATIVE = re.compile(r"^-\.?\d")


def glue_negative_values(argv):
    """`--at -1,0,0` -> `--at=-1,0,0`: argparse takes a value that starts with '-' for an option."""
    out = []
    for a in argv:
        if out and out[-1].startswith("--") and "=" not in out[-1] and _NEGATIVE.match(a):
            out[-1] = f"{out[-1]}={a}"
        else:
            out.append(a)
    return out


def report_lines(mesh: CourseMesh) -> list[str]:
    """The HW#21 report: the box centre and its three lengths, formatted with {:.6g}."""
    center, lengths = bounding_box(mesh.points)
    g = "{:.6g}".format
    return [f"Center: ({g(center[0])}, {g(center[1])}, {g(center[2])})",
            f"Box length in x-direction: {g(lengths[0])}",
            f"Box length in y-direction: {g(lengths[1])}",
            f"Box length in z-direction: {g(lengths[2])}"]


def report_dict(mesh: CourseMesh) -> dict:
    center, lengths = bounding_box(mesh.points)
    return {"center": [float(x) for x in center], "lengths": [float(x) for x in lengths],
            "n_points": mesh.n_points, "n_faces": mesh.n_faces}


def check_mesh(mesh: CourseMesh) -> dict:
    """Validation figures: counts, index base, degenerate faces, unused vertices,
    non-manifold edges and the share of faces wound against the given normals."""
    p, f = np.asarray(mesh.points), np.asarray(mesh.faces)
    repeated = (f[:, 0] == f[:, 1]) | (f[:, 1] == f[:, 2]) | (f[:, 0] == f[:, 2])
    cross = np.cross(p[f[:, 1]] - p[f[:, 0]], p[f[:, 2]] - p[f[:, 0]])
    area2 = np.linalg.norm(cross, axis=1)
    scale = max(float(np.ptp(p, axis=0).max()) if len(p) else 0.0, 1e-300)
    zero_area = ~repeated & (area2 <= 1e-14 * scale * scale)
    used = np.zeros(mesh.n_points, bool)
    used[f.ravel()] = True
    good = f[~repeated]
    edges = np.sort(np.concatenate([good[:, [0, 1]], good[:, [1, 2]], good[:, [2, 0]]]), axis=1)
    _, counts = np.unique(edges, axis=0, return_counts=True) if len(edges) else (None, np.zeros(0))
    report = {"n_points": mesh.n_points, "n_faces": mesh.n_faces, "index_base": mesh.index_base,
              "normals_given": mesh.normals_given,
              "faces_repeating_an_index": int(repeated.sum()), "zero_area_faces": int(zero_area.sum()),
              "unused_vertices": int((~used).sum()), "boundary_edges": int((counts == 1).sum()),
              "non_manifold_edges": int((counts > 2).sum())}
    if mesh.normals_given and len(f):
        n = np.asarray(mesh.normals)
        corner = n[f[:, 0]] + n[f[:, 1]] + n[f[:, 2]]
        valid = ~repeated & ~zero_area
        against = np.einsum("ij,ij->i", cross, corner) < 0
        report["faces_wound_against_normals"] = float(against[valid].mean()) if valid.any() else 0.0
    else:
        report["faces_wound_against_normals"] = None
    return report


def _load(path, index_base):
    from .convert import load_any, sniff
    if sniff(path) == "course":
        from .format import read
        return read(path, index_base=index_base)
    return load_any(path)


def _cmd_info(args) -> int:
    mesh = _load(args.file, args.index_base)
    if args.json:
        data = report_dict(mesh)
        if args.check:
            data["check"] = check_mesh(mesh)
            data["warnings"] = mesh.warnings
        print(json.dumps(data, indent=2))
        return 0
    for line in report_lines(mesh):
        print(line)
    if args.check:
        print()
        print("Check:")
        for key, value in check_mesh(mesh).items():
            if key == "faces_wound_against_normals" and value is not None:
                value = f"{100 * value:.1f}%"
            print(f"  {key.replace('_', ' ')}: {value}")
        for w in mesh.warnings:
            print(f"  warning: {w}")
    return 0


def _cmd_convert(args) -> int:
    from .convert import format_for_path, load_any, save_any
    fmt = format_for_path(args.output, args.to)     # fail before reading a big file
    mesh = load_any(args.input, index_base=args.index_base)
    save_any(args.output, mesh, fmt)
    print(f"{args.output}: {mesh.n_points} points, {mesh.n_faces} faces ({fmt})")
    return 0


def _cmd_bench_render(args) -> int:
    # rendering lives in app/; this command is its one door from course-mesh
    from app.bench_render import run
    run(getattr(args, "out", None) or "docs")
    return 0


def _base(text):
    if text not in ("0", "1"):
        raise argparse.ArgumentTypeError("expected 0 or 1")
    return int(text)


def build_parser() -> argparse.ArgumentParser:
    ap = OneLineParser(prog="course-mesh", description="Course mesh format tools.")
    sub = ap.add_subparsers(dest="command", required=True, metavar="COMMAND")
    p = sub.add_parser("info", help="the HW#21 report: bounding-box centre and lengths")
    p.add_argument("file")
    p.add_argument("--json", action="store_true", help="print the values and counts as JSON")
    p.add_argument("--check", action="store_true", help="add a validation report")
    p.add_argument("--index-base", type=_base, default=None, help="0 or 1 (default: detect)")
    p.set_defaults(func=_cmd_info)
    p = sub.add_parser("convert", help="convert between the course format and PLY/STL/VTP/VTK/OBJ")
    p.add_argument("input", help="any supported mesh file (recognised by content)")
    p.add_argument("output", help="output file; format from --to or the extension "
                                  "(.obj = Wavefront OBJ, .course/.txt = course format)")
    p.add_argument("--to", choices=sorted(["course", "obj", "ply", "stl", "vtp", "vtk"]))
    p.add_argument("--index-base", type=_base, default=None, help="course input: 0 or 1")
    p.set_defaults(func=_cmd_convert)
    try:
        from . import cli_normals
    except ImportError:
        cli_normals = None
    if cli_normals is not None:
        cli_normals.BENCHES.setdefault("render", _cmd_bench_render)
        cli_normals.register(sub)
    return ap


def main(argv=None) -> int:
    ap = build_parser()
    args = ap.parse_args(glue_negative_values(sys.argv[1:] if argv is None else list(argv)))
    try:
        return args.func(args)
    except (CourseFormatError, ValueError, OSError) as e:
        msg = str(e) if not isinstance(e, OSError) or not e.filename else f"{e.filename}: {e.strerror}"
        print(f"course-mesh: error: {msg}", file=sys.stderr)
        return 2
    except ReadCancelled:
        print("course-mesh: error: cancelled", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("course-mesh: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:       # `course-mesh info FILE | head -1`: the reader left
        import os
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0


if __name__ == "__main__":
    sys.exit(main())
