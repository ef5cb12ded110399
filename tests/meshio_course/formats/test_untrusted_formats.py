"""Untrusted files of the other formats (PLY, STL, legacy VTK, VTP, Wavefront OBJ): the inputs that
crashed VTK's readers or were read as half a mesh are refused on one line, and what the readers
accept agrees with VTK's own readers on every variant VTK writes.

The refusals run `course-mesh info` in a child process, so a crash fails the test instead of
ending the suite.
"""
from __future__ import annotations

import struct
import subprocess
import sys

import numpy as np
import pytest

import meshio_course as mc
from tests.fuzz.cases import vtk_variants

TRI = (b"element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
       b"element face 1\nproperty list uchar int vertex_indices\nend_header\n")
ASCII_PLY = b"ply\nformat ascii 1.0\n" + TRI + b"0 0 0\n1 0 0\n0 1 0\n"
BINARY_PLY = b"ply\nformat binary_little_endian 1.0\n" + TRI + struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)
LEGACY = b"# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\n"
VTP = (b'<?xml version="1.0"?>\n<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian">\n'
       b'<PolyData><Piece NumberOfPoints="3" NumberOfPolys="1">\n<Points><DataArray type="Float32" '
       b'NumberOfComponents="3" format="ascii">%s</DataArray></Points>\n<Polys><DataArray type="Int32" '
       b'Name="connectivity" format="ascii">%s</DataArray>\n<DataArray type="Int32" Name="offsets" '
       b'format="ascii">%s</DataArray></Polys>\n</Piece></PolyData></VTKFile>\n')
STL = (b"solid x\nfacet normal 0 0 1\nouter loop\nvertex %s 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
       b"endloop\nendfacet\nendsolid x\n")

# (what the issue reported, the file, a fragment of the one error line)
REFUSED = {
    "PLY face index 100000 (SIGSEGV)": (ASCII_PLY + b"3 0 1 100000\n", "vertex index 100000 out of range"),
    "binary PLY list count 255 (SIGSEGV)": (BINARY_PLY + struct.pack("<B3i", 255, 0, 1, 2), "truncated PLY"),
    "binary PLY index 2**31 - 1 (SIGSEGV)": (BINARY_PLY + struct.pack("<B3i", 3, 0, 1, 2**31 - 1),
                                            "out of range"),
    "binary PLY index -2**31 (SIGSEGV)": (BINARY_PLY + struct.pack("<B3i", 3, 0, 1, -2**31), "out of range"),
    "PLY element vertex -4 (SIGABRT)": (ASCII_PLY.replace(b"vertex 3", b"vertex -4") + b"3 0 1 2\n",
                                        "non-negative integer count"),
    "legacy VTK POLYGONS 1 4 then 255 0 1 2 (SIGSEGV)": (
        LEGACY + b"POINTS 3 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n255 0 1 2\n", "announces 255 points"),
    "VTP connectivity 0 1 2 1000000000 (SIGSEGV)": (VTP % (b"0 0 0 1 0 0 0 1 0", b"0 1 2 1000000000", b"4"),
                                                    "vertex index 1000000000 out of range"),
    "VTP nested 200,000 deep (SIGSEGV)": (b'<?xml version="1.0"?>\n<VTKFile type="PolyData">' + b"<a>" * 200_000
                                          + b"</a>" * 200_000 + b"</VTKFile>\n", "nested deeper than"),
    "OBJ f 1/1 2/1 3/1 without vt lines (SIGSEGV)": (b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1 2/1 3/1\n",
                                                     "texture coordinate index 1 out of range"),
    "PLY element vertex 2 with three vertex lines": (ASCII_PLY.replace(b"vertex 3", b"vertex 2") + b"3 0 1 1\n",
                                                     "extra data after the last element"),
    "PLY ASCII list count 255": (ASCII_PLY + b"255 0 1 2\n", "truncated PLY"),
    "PLY element face -1": (ASCII_PLY.replace(b"face 1", b"face -1") + b"3 0 1 2\n", "non-negative integer"),
    "binary PLY list count 0": (BINARY_PLY + struct.pack("<B", 0), "0 corner(s): expected at least 3"),
    "legacy VTK POINTS 300 float with ten numbers": (LEGACY + b"POINTS 300 float\n0 0 0 1 0 0 0 1 0 5\n",
                                                     "POINTS"),
    "OBJ NaN coordinate": (b"v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "NaN coordinate"),
    "PLY NaN coordinate": (ASCII_PLY.replace(b"0 0 0\n1 0 0", b"nan 0 0\n1 0 0") + b"3 0 1 2\n", "NaN coordinate"),
    "STL NaN coordinate": (STL % b"nan", "NaN or infinite coordinate"),
    "legacy VTK NaN coordinate": (LEGACY + b"POINTS 3 float\nnan 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 2\n",
                                  "NaN coordinate"),
    "VTP NaN coordinate": (VTP % (b"nan 0 0 1 0 0 0 1 0", b"0 1 2", b"3"), "NaN coordinate"),
    "OBJ f 1.5 2 3": (b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1.5 2 3\n", "integer indices, found '1.5'"),
    "legacy VTK with a \\xff byte for a keyword": (
        LEGACY + b"POINTS 3 float\n0 0 0 1 0 0 0 1 0\n\xffOLYGONS 1 4\n3 0 1 2\n", "unknown section"),
}


def run_info(path):
    return subprocess.run([sys.executable, "-m", "meshio_course", "info", str(path)], capture_output=True,
                          text=True, timeout=120)


@pytest.mark.parametrize("label", list(REFUSED))
def test_a_reported_file_is_refused_on_one_line(tmp_path, label):
    content, fragment = REFUSED[label]
    path = tmp_path / "untrusted.dat"        # recognised by content, whatever the extension
    path.write_bytes(content)
    r = run_info(path)
    assert r.returncode == 2, (label, r.returncode, r.stdout, r.stderr[-300:])
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"course-mesh: error: {path}"), r.stderr
    assert fragment in lines[0], lines[0]
    assert r.stdout == ""


def test_an_obj_with_more_normals_than_points_reads_without_a_word(tmp_path):
    path = tmp_path / "more_vn.obj"
    path.write_bytes(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvn 0 0 1\nvn 0 0 1\nvn 1 0 0\nf 1//1 2//2 3//3\n")
    r = run_info(path)
    assert r.returncode == 0 and r.stderr == "", r.stderr
    assert r.stdout.splitlines()[0] == "Center: (0.5, 0.5, 0)"
    np.testing.assert_array_equal(mc.load_any(path).normals, np.tile([0.0, 0.0, 1.0], (3, 1)))


_MUTATE = r"""
import sys, numpy as np
from meshio_course import load_any, MeshFileError
data = open(sys.argv[1], "rb").read()
rng = np.random.default_rng(0)
counts = {"read": 0, "clean": 0}
for k in range(int(sys.argv[3])):
    b = bytearray(data)
    for _ in range(int(rng.integers(1, 4))):
        b[int(rng.integers(0, len(b)))] = int(rng.integers(0, 256))
    open(sys.argv[2], "wb").write(bytes(b))
    try:
        load_any(sys.argv[2]); counts["read"] += 1
    except MeshFileError:
        counts["clean"] += 1
print(counts["read"], counts["clean"])
"""


def test_byte_mutated_binary_plys_are_read_or_refused_never_crash(tmp_path):
    """The issue's byte-mutated binary PLYs crashed VTK's reader: 300 of them, in one child."""
    import pyvista as pv
    seed = tmp_path / "sphere.ply"
    pv.Sphere(theta_resolution=8, phi_resolution=6).save(seed)
    r = subprocess.run([sys.executable, "-c", _MUTATE, str(seed), str(tmp_path / "m.ply"), "300"],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, (r.returncode, r.stderr[-500:])
    reads, clean = map(int, r.stdout.split())
    assert reads + clean == 300 and clean > 0


# -- what the readers accept agrees with VTK's readers -----------------------------------------
def test_every_variant_vtk_writes_reads_as_vtk_reads_it(tmp_path):
    import pyvista as pv
    for label, path in vtk_variants(tmp_path):
        if label.endswith(".stl"):          # VTK's reader merges STL corners its own way: below
            continue
        ours = mc.load_any(path)
        theirs = pv.read(path).triangulate()
        # binary data is the same bits; text is read to float64, where VTK keeps float32
        text = label.endswith(".obj") or "False" in label
        np.testing.assert_allclose(ours.points, np.asarray(theirs.points, np.float64),
                                   rtol=1e-7 if text else 0, atol=1e-12 if text else 0, err_msg=label)
        if label.startswith("quads"):        # each quad is two triangles; VTK picks the other diagonal
            quad = lambda f: [sorted(set(r.tolist())) for r in f.reshape(-1, 6)]  # noqa: E731
            assert quad(ours.faces) == quad(theirs.regular_faces), label
        else:
            np.testing.assert_array_equal(ours.faces, theirs.regular_faces, err_msg=label)
        if theirs.point_data.active_normals is not None:
            assert ours.normals_given, label
            np.testing.assert_allclose(ours.normals, theirs.point_data.active_normals, atol=1e-6, err_msg=label)


def test_stl_binary_and_ascii_weld_equal_corners_and_keep_every_triangle(tmp_path):
    import pyvista as pv
    sphere = pv.Sphere(theta_resolution=9, phi_resolution=7)
    for binary in (True, False):
        path = tmp_path / f"s-{binary}.stl"
        sphere.save(path, binary=binary)
        ours = mc.load_any(path)
        theirs = pv.read(path)
        assert ours.n_points == sphere.n_points and ours.n_faces == sphere.n_cells
        np.testing.assert_array_equal(ours.points[ours.faces], np.asarray(theirs.points)[theirs.regular_faces])


def test_obj_texture_coordinates_negative_indices_quads_and_split_normals(tmp_path):
    path = tmp_path / "hand.obj"
    path.write_bytes(b"# a hand-written file\no thing\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                     b"vt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\nvn 0 0 -1\ng part\nusemtl m\n"
                     b"f 1/1/1 2/2/1 3/3/1\nf -3/-2/2 -1/-1/2 -2/-3/2\nf 2 4 3 \\\n 1\nl 1 2\n")
    mesh = mc.load_any(path)
    # the quad (continued over two lines) is two triangles; its corners name no normal, so the
    # normals are computed; -3/-2/2 counts back from the line: points 1, 3, 2 (0-based)
    np.testing.assert_array_equal(mesh.faces, [[0, 1, 2], [1, 3, 2], [1, 3, 2], [1, 2, 0]])
    assert not mesh.normals_given and "some corners name no normal" in mesh.warnings[0]
    both = tmp_path / "split.obj"
    both.write_bytes(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0 1\nvn 0 0 -1\n"
                     b"f 1//1 2//1 3//1\nf 2//2 4//2 3//2\n")
    split = mc.load_any(both)
    # points 2 and 3 carry two normals: each is split in two, the new ones after the rest
    assert split.n_points == 6 and split.normals_given
    np.testing.assert_array_equal(split.points[split.faces], np.array([[[0, 0, 0], [1, 0, 0], [0, 1, 0]],
                                                                       [[1, 0, 0], [1, 1, 0], [0, 1, 0]]], float))
    np.testing.assert_array_equal(split.normals[split.faces[1]], np.tile([0.0, 0.0, -1.0], (3, 1)))


def test_the_course_format_reads_no_vtk_and_other_formats_no_vtk_either(tmp_path, teapot_path):
    teapot = mc.read(teapot_path)
    mc.save_any(tmp_path / "t.ply", teapot)
    code = ("import sys, meshio_course as mc; mc.load_any(sys.argv[1]); "
            "print([k for k in sys.modules if k.split('.')[0] in ('vtk', 'vtkmodules', 'pyvista')])")
    r = subprocess.run([sys.executable, "-c", code, str(tmp_path / "t.ply")], capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 0 and r.stdout.strip() == "[]", r.stderr
