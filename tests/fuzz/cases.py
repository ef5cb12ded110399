"""The fuzz cases: seed files and seeded mutations of them, case k of a run always the same bytes.

`course_case(rng)` makes a small course-format file (now and then one over 1 MB, for the
compiled reader) and mutates it; `other_seeds()` writes a small mesh in every variant of the
other formats the readers know (VTK's writers and hand-written text), and `other_case(rng,
seeds)` mutates one of them: bytes flipped, inserted, deleted, repeated or cut, tokens swapped
for numbers at the ends of what a reader must expect, and the counts in headers changed.
"""
from __future__ import annotations

import re
import tempfile
from pathlib import Path

import numpy as np

SPECIAL = [b"0", b"-1", b"1", b"2", b"3", b"255", b"256", b"65536", b"2147483647", b"2147483648",
           b"-2147483648", b"4294967296", b"9007199254740993", b"99999999999999999999",
           b"1e308", b"1.8e308", b"-1.7e308", b"5e-324", b"1e-161", b"nan", b"inf", b"-inf",
           b"1.5", b"0.5", b"1e5", b"1#2", b"0.5//x", b"+", b"-", b".", b"e", b"0x10", b"1_0",
           b"\x00", b"\xff", b"#", b"//", b"/", b"\\", b"\r", b"\n\n", b"1/1", b"1//1", b"1/2/3",
           b"-4", b"100000", b"1000000000", b"\xef\xbb\xbf"]
PALETTE = b"0123456789-+.eE# /\n\r\t\x00\xff<>=\"_v f"


def _text_mesh(rng) -> bytes:
    """A small course-format file: random counts, magnitudes, whitespace and comments."""
    n = int(rng.integers(0, 10))
    m = int(rng.integers(0, 10)) if n else 0
    scale = 10.0 ** float(rng.choice([0, 0, 0, -6, 6, -300, 300, -320]))
    pts = rng.standard_normal((n, 3)) * scale
    base = int(rng.integers(0, 2))
    rows = [f"{n} {m}"] + [" ".join(f"{x:.{int(rng.integers(1, 18))}g}" for x in p) for p in pts]
    if rng.random() < 0.7:
        nrm = rng.standard_normal((n, 3))
        rows += [" ".join(f"{x:.6g}" for x in r) for r in nrm]
    rows += [" ".join(str(int(i) + base) for i in rng.integers(0, max(n, 1), 3)) for _ in range(m)]
    sep = ["\n", "\r\n", " \n", "\n\t", "\n\n"][int(rng.integers(0, 5))]
    text = sep.join(rows) + "\n"
    if rng.random() < 0.3:
        text = "# a comment\n" + text.replace("\n", " // note\n", 1)
    if rng.random() < 0.05:
        text = "\ufeff" + text
    return text.encode("utf-8")


def _large_mesh(rng) -> bytes:
    """A course file just over 1 MB, so the compiled reader reads it."""
    n = 24000
    pts = rng.random((n, 3))
    faces = rng.integers(0, n, (n, 3))
    out = [f"{n} {n}\n".encode()]
    out.append("\n".join(" ".join(f"{x:.6f}" for x in p) for p in pts).encode())
    out.append(b"\n")
    out.append("\n".join(" ".join(str(i) for i in f) for f in faces).encode())
    return b"".join(out) + b"\n"


_LARGE = {}


def mutate(data: bytes, rng, rounds: int | None = None) -> bytes:
    """1 to 3 mutations of `data` (its bytes, its tokens, its numbers)."""
    b = bytearray(data)
    for _ in range(int(rng.integers(1, 4)) if rounds is None else rounds):
        kind = int(rng.integers(0, 9))
        k = int(rng.integers(0, len(b) + 1))
        if kind == 0 and b:                                          # one byte flipped
            b[min(k, len(b) - 1)] ^= 1 << int(rng.integers(0, 8))
        elif kind == 1 and b:                                        # one byte set
            b[min(k, len(b) - 1)] = int(rng.integers(0, 256))
        elif kind == 2:                                              # bytes inserted
            b[k:k] = bytes(PALETTE[int(i)] for i in rng.integers(0, len(PALETTE), int(rng.integers(1, 6))))
        elif kind == 3:                                              # a run deleted
            del b[k:k + int(rng.integers(1, 64))]
        elif kind == 4:                                              # a run repeated
            run = b[k:k + int(rng.integers(1, 200))]
            b[k:k] = run
        elif kind == 5 and len(b) > 1:                               # cut short
            del b[int(rng.integers(0, len(b))):]
        else:                                                        # a token swapped
            b = bytearray(_swap_token(bytes(b), rng))
    return bytes(b)


_TOKEN = re.compile(rb"[^\s<>=\"/]+")


def _swap_token(data: bytes, rng) -> bytes:
    spans = [m.span() for m in _TOKEN.finditer(data[:65536])]
    if not spans:
        return data
    a, z = spans[int(rng.integers(0, len(spans)))]
    return data[:a] + SPECIAL[int(rng.integers(0, len(SPECIAL)))] + data[z:]


def course_case(rng) -> bytes:
    if rng.random() < 1 / 400:
        if "large" not in _LARGE:
            _LARGE["large"] = _large_mesh(np.random.default_rng(1))
        data = _LARGE["large"]
        k = int(rng.integers(0, len(data)))
        return data[:k] + SPECIAL[int(rng.integers(0, len(SPECIAL)))] + data[k:]
    data = _text_mesh(rng)
    return data if rng.random() < 0.05 else mutate(data, rng)


# --------------------------------------------------------------------------- other formats
_HEADER_NUMBER = re.compile(rb"(element \w+ |POINTS |POLYGONS |TRIANGLE_STRIPS |OFFSETS |POINT_DATA |"
                            rb"NumberOf\w+=\"|offset=\"|\bv |\bf )(\d+)")


def other_case(rng, seeds: list[tuple[str, bytes]]) -> bytes:
    name, data = seeds[int(rng.integers(0, len(seeds)))]
    if rng.random() < 0.25:                                  # a count in a header changed
        spans = [m.span(2) for m in _HEADER_NUMBER.finditer(data[:65536])]
        if spans:
            a, z = spans[int(rng.integers(0, len(spans)))]
            data = data[:a] + SPECIAL[int(rng.integers(0, 22))] + data[z:]
            return data if rng.random() < 0.5 else mutate(data, rng, 1)
    return mutate(data, rng)


def vtk_variants(folder) -> list[tuple[str, Path]]:
    """(label, path) of small meshes in every variant VTK writes, saved in `folder`: a sphere
    with normals and a quad plane as PLY (binary, ASCII, big-endian), STL, OBJ, legacy VTK and
    VTP; the sphere in triangle strips as legacy VTK 4.2 and 5.1 (binary, ASCII) and VTP; VTP in
    ascii, binary and appended (raw, base64) data, uncompressed, zlib (64-bit headers) or LZMA."""
    import pyvista as pv
    from vtkmodules.vtkFiltersCore import vtkStripper
    from vtkmodules.vtkIOLegacy import vtkPolyDataWriter
    from vtkmodules.vtkIOPLY import vtkPLYWriter
    from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

    folder = Path(folder)
    sphere = pv.Sphere(theta_resolution=9, phi_resolution=7).compute_normals()
    quads = pv.Plane(i_resolution=3, j_resolution=2)
    strip = vtkStripper()
    strip.SetInputData(sphere)
    strip.Update()
    strips = pv.wrap(strip.GetOutput())
    out = []
    for name, mesh in (("sphere", sphere), ("quads", quads)):
        for binary in (True, False):
            for ext in (".ply", ".vtk", ".vtp"):
                out.append(folder / f"{name}-{binary}{ext}")
                mesh.save(out[-1], binary=binary)
            out.append(folder / f"{name}-{binary}.stl")
            mesh.triangulate().save(out[-1], binary=binary)
        out.append(folder / f"{name}.obj")
        mesh.save(out[-1])
    w = vtkPLYWriter()
    w.SetInputData(sphere)
    w.SetFileTypeToBinary()
    w.SetDataByteOrderToBigEndian()
    out.append(folder / "sphere-big-endian.ply")
    w.SetFileName(str(out[-1]))
    w.Write()
    for version in (42, 51):
        for binary in (True, False):
            lw = vtkPolyDataWriter()
            lw.SetInputData(strips)
            lw.SetFileVersion(version)
            lw.SetFileTypeToBinary() if binary else lw.SetFileTypeToASCII()
            out.append(folder / f"strips-{version}-{binary}.vtk")
            lw.SetFileName(str(out[-1]))
            lw.Write()
    for mode in ("binary", "appended-raw", "appended-base64"):
        for compressor in ("none", "zlib", "lzma"):
            for name, mesh in (("sphere", sphere), ("strips", strips)):
                xw = vtkXMLPolyDataWriter()
                xw.SetInputData(mesh)
                xw.SetDataModeToBinary() if mode == "binary" else xw.SetDataModeToAppended()
                xw.SetEncodeAppendedData(mode == "appended-base64")
                {"none": xw.SetCompressorTypeToNone, "zlib": xw.SetCompressorTypeToZLib,
                 "lzma": xw.SetCompressorTypeToLZMA}[compressor]()
                if compressor == "zlib":
                    xw.SetHeaderTypeToUInt64()
                out.append(folder / f"{name}-{mode}-{compressor}.vtp")
                xw.SetFileName(str(out[-1]))
                xw.Write()
    return [(p.name, p) for p in out]


def other_seeds() -> list[tuple[str, bytes]]:
    """(name, bytes) of every `vtk_variants` file and of two hand-written ones (OBJ with texture
    coordinates, negative indices, a quad and a line; STL with two solids)."""
    with tempfile.TemporaryDirectory() as tmp:
        seeds = [(label, path.read_bytes()) for label, path in vtk_variants(tmp)]
    seeds.append(("obj hand", b"# hand-written\nmtllib x.mtl\no thing\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0 1\n"
                               b"vt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\ng g1\nusemtl m\ns off\n"
                               b"f 1/1/1 2/2/1 3/3/1\nf -3/-2/-1 -1/-1/-1 -2/-3/-1\nf 1 2 4 3\nl 1 2\n"))
    seeds.append(("stl two solids", b"solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                                    b"vertex 0 1 0\nendloop\nendfacet\nendsolid a\nsolid b\nfacet normal 0 0 1\n"
                                    b" outer loop\n  vertex 1 0 0\n  vertex 1 1 0\n  vertex 0 1 0\n endloop\n"
                                    b"endfacet\nendsolid b\n"))
    return seeds
