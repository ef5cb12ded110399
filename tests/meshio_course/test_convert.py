"""VTK/meshio bridges, content sniffing, the convert round-trips and the `course-mesh` CLI."""
from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

import meshio_course as mc
from meshio_course import convert
from meshio_course.cli.main import main as cli_main


@pytest.fixture(scope="module")
def teapot(teapot_path):
    return mc.read(teapot_path)


def run_cli(*args):
    return subprocess.run([sys.executable, "-m", "meshio_course", *map(str, args)],
                          capture_output=True, text=True, timeout=120)


@pytest.mark.slow
def test_polydata_has_the_mesh_normals_active(teapot):
    poly = convert.to_polydata(teapot)
    vtk_normals = poly.GetPointData().GetNormals()
    assert vtk_normals is not None and vtk_normals.GetNumberOfTuples() == teapot.n_points
    from vtk.util.numpy_support import vtk_to_numpy
    np.testing.assert_array_equal(vtk_to_numpy(vtk_normals), teapot.normals)
    np.testing.assert_array_equal(poly.regular_faces, teapot.faces)
    back = convert.from_polydata(poly)
    np.testing.assert_array_equal(back.points, teapot.points)
    np.testing.assert_array_equal(back.faces, teapot.faces)
    np.testing.assert_allclose(back.normals, teapot.normals, atol=1e-12)


@pytest.mark.slow
def test_polydata_from_a_path_is_the_polydata_of_its_mesh(tmp_path):
    from meshio_course.resources import TEAPOT
    mesh = convert.load_any(TEAPOT)
    for path in (TEAPOT, str(TEAPOT)):
        poly = convert.to_polydata(path)
        np.testing.assert_array_equal(poly.points, mesh.points)
        np.testing.assert_array_equal(poly.regular_faces, mesh.faces)
        np.testing.assert_array_equal(poly.point_data["Normals"], mesh.normals)
    bad = tmp_path / "bad.obj"
    bad.write_text("3 1\n0 0 0\n")
    with pytest.raises(convert.MeshFileError, match="bad.obj"):
        convert.to_polydata(bad)


def test_from_polydata_repairs_given_normals_as_every_reader_does():
    """One broken normal is recomputed alone, a huge one is normalised without overflow, and the
    rest are kept as given (mesh.settle_given, the rule of the readers)."""
    import pyvista as pv
    plane = pv.Plane(i_resolution=2, j_resolution=2).triangulate()
    given = np.tile([0.0, 0.6, 0.8], (plane.n_points, 1))          # unit, but not the plane's own
    given[0] = np.nan
    given[1] = [0.0, 1e300, 1e300]
    plane.point_data["Normals"] = given
    plane.point_data.active_normals_name = "Normals"
    m = convert.from_polydata(plane)
    np.testing.assert_allclose(m.normals[2:], given[2:], atol=1e-15)
    np.testing.assert_allclose(m.normals[1], [0.0, 2 ** -0.5, 2 ** -0.5], atol=1e-15)
    np.testing.assert_allclose(np.abs(m.normals[0]), [0.0, 0.0, 1.0], atol=1e-12)   # the plane's own
    assert any("recomputed" in w for w in m.warnings)


def test_from_polydata_triangulates_quads():
    import pyvista as pv
    plane = pv.Plane(i_resolution=3, j_resolution=2)
    m = convert.from_polydata(plane)
    assert m.n_faces == 12 and m.n_points == plane.n_points


@pytest.mark.slow
@pytest.mark.parametrize("fmt", ["ply", "stl", "vtp", "vtk", "obj"])
def test_convert_round_trip_through_each_format(tmp_path, teapot_path, teapot, fmt):
    # the extension lies on purpose: formats are recognised by content
    out = tmp_path / f"teapot_{fmt}.dat"
    r = run_cli("convert", teapot_path, out, "--to", fmt)
    assert r.returncode == 0, r.stderr
    assert convert.sniff(out) == fmt
    back_path = tmp_path / "back.obj"
    r = run_cli("convert", out, back_path, "--to", "course")
    assert r.returncode == 0, r.stderr
    back = mc.read(back_path)
    # every face comes back, the 32 at the collapsed rows too (they repeat an index, as in the file)
    assert back.n_faces == teapot.n_faces
    # same geometry: every original point is present (STL may reorder), same box
    c0, l0 = mc.bounding_box(teapot.points)
    c1, l1 = mc.bounding_box(back.points)
    np.testing.assert_allclose(c1, c0, atol=1e-3)
    np.testing.assert_allclose(l1, l0, rtol=1e-5)
    if fmt in ("ply", "vtp", "vtk", "obj"):        # these keep point order and normals
        np.testing.assert_allclose(back.points, teapot.points, rtol=1e-5, atol=1e-4)
        np.testing.assert_array_equal(back.faces, teapot.faces)
        np.testing.assert_allclose(back.normals, teapot.normals, atol=1e-5)


def test_meshio_plugin_reads_and_writes_course(tmp_path, teapot_path, teapot):
    import meshio

    import meshio_course.meshio_plugin  # noqa: F401  (registers the format)
    m = meshio.read(teapot_path, file_format="course")
    np.testing.assert_array_equal(m.cells_dict["triangle"], teapot.faces)
    np.testing.assert_allclose(m.point_data["Normals"], teapot.normals)
    meshio.write(tmp_path / "x.course", m, file_format="course")
    assert mc.read(tmp_path / "x.course").n_faces == teapot.n_faces


def test_info_prints_exactly_the_four_report_lines(teapot_path, teapot):
    r = run_cli("info", teapot_path)
    assert r.returncode == 0 and r.stderr == ""
    lo, hi = teapot.points.min(axis=0), teapot.points.max(axis=0)
    c, ln = (lo + hi) / 2, hi - lo
    expect = [f"Center: ({c[0]:.6g}, {c[1]:.6g}, {c[2]:.6g})",
              f"Box length in x-direction: {ln[0]:.6g}",
              f"Box length in y-direction: {ln[1]:.6g}",
              f"Box length in z-direction: {ln[2]:.6g}"]
    assert r.stdout.splitlines() == expect


def test_info_json_and_check(teapot_path):
    r = run_cli("info", teapot_path, "--json", "--check")
    data = json.loads(r.stdout)
    assert data["n_points"] == 529 and data["n_faces"] == 1024 and len(data["center"]) == 3
    check = data["check"]
    assert check["faces_repeating_an_index"] == 32           # the collapsed lid and bottom rows
    assert check["non_manifold_edges"] == 0 and check["unused_vertices"] == 0
    assert check["faces_wound_against_normals"] == 0.0


def test_check_detects_flipped_faces_and_unused_vertices(tmp_path, teapot):
    faces = np.asarray(teapot.faces).copy()
    faces[:256] = faces[:256, ::-1]
    pts = np.vstack([teapot.points, [[0, 0, 0]]])
    nrm = np.vstack([teapot.normals, [[0, 0, 1]]])
    mc.write(tmp_path / "bad.obj", mc.CourseMesh(pts, faces, nrm))
    r = run_cli("info", tmp_path / "bad.obj", "--check")
    assert "unused vertices: 1" in r.stdout
    valid = 1024 - 32                     # the collapsed rows' faces have no winding
    assert f"faces wound against normals: {100 * 256 / valid:.1f}%" in r.stdout


@pytest.mark.parametrize("content, fragment", [
    ("", "empty file"), ("3 x\n", "expected a number"), ("\x00\x01binary\xff", "binary"),
    ("1 0\n1 2\n", "not enough numbers"),
])
def test_bad_input_exits_2_with_one_line(tmp_path, content, fragment):
    path = tmp_path / "bad.obj"
    path.write_text(content)
    r = run_cli("info", path)
    assert r.returncode == 2 and r.stdout == ""
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"course-mesh: error: {path}")
    assert fragment in lines[0] and "Traceback" not in r.stderr


def test_error_line_has_file_line_col(tmp_path, capsys):
    path = tmp_path / "bad.obj"
    path.write_text("1 0\n0 zz 0\n")
    assert cli_main(["info", str(path)]) == 2
    assert capsys.readouterr().err.strip() == (
        f"course-mesh: error: {path}:2:3: coordinate y of vertex 0: expected a number, found 'zz'")


def test_convert_refuses_unknown_extension_before_reading(tmp_path, teapot_path):
    r = run_cli("convert", teapot_path, tmp_path / "x.unknown")
    assert r.returncode == 2 and "--to" in r.stderr
    assert not (tmp_path / "x.unknown").exists()


def test_meshio_course_imports_without_qt_or_vtk():
    code = ("import sys, meshio_course; m = meshio_course.read(sys.argv[1]); "
            "bad = [k for k in sys.modules if k.split('.')[0] in ('PySide6', 'vtk', 'vtkmodules', 'pyvista')]; "
            "print(bad)")
    from pathlib import Path
    teapot = Path(__file__).resolve().parents[2] / "resources" / "teapot.obj"
    r = subprocess.run([sys.executable, "-c", code, str(teapot)], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "[]"


def _bad_vtk_files(folder):
    import pyvista as pv
    sphere = folder / "sphere.ply"
    pv.Sphere().save(sphere)
    pv.Sphere().save(folder / "sphere.vtk")
    files = {"truncated binary PLY": (sphere.read_bytes()[:3000], "truncated PLY"),
             "truncated legacy VTK": ((folder / "sphere.vtk").read_bytes()[:9000], "legacy VTK: POINTS"),
             "PLY face past the vertices": (
                 b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                 b"property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                 b"0 0 0\n1 0 0\n0 1 0\n3 0 1 99\n", "out of range"),
             "ASCII PLY missing its lines": (
                 b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                 b"property float z\nend_header\n0 0 0\n", "truncated PLY"),
             "corrupt STL": (b"solid x\nfacet normal 0 0 1\n outer loop\n vertex 0 0 zz\n", "ASCII STL")}
    return files


@pytest.mark.slow
def test_broken_files_of_other_formats_get_one_line_and_no_vtk_log(tmp_path):
    for label, (content, fragment) in _bad_vtk_files(tmp_path).items():
        path = tmp_path / "broken.dat"          # the format is recognised by content
        path.write_bytes(content)
        for args in (("info", path, "--check"), ("convert", path, tmp_path / "out.course")):
            r = run_cli(*args)
            assert r.returncode == 2, (label, r.stdout, r.stderr)
            lines = r.stderr.strip().splitlines()
            assert len(lines) == 1 and lines[0].startswith(f"course-mesh: error: {path}"), (label, r.stderr)
            assert fragment in lines[0], (label, lines[0])
        assert not (tmp_path / "out.course").exists()


@pytest.mark.slow
def test_write_errors_name_the_users_path_not_a_temporary_file(tmp_path, teapot_path):
    target = tmp_path / "no such folder" / "out.ply"
    r = run_cli("convert", teapot_path, target)
    assert r.returncode == 2
    assert str(target) in r.stderr and ".shading-lab-" not in r.stderr
    r = run_cli("convert", teapot_path, tmp_path, "--to", "ply")      # a folder, not a file
    assert r.returncode == 2 and f"{tmp_path}: Is a directory" in r.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == []


@pytest.mark.slow
def test_negative_values_and_usage_errors_on_one_line():
    r = run_cli("normal", "--implicit", "x**2 + y**2 + z**2 - 1", "--at", "-1,0,0")
    assert r.returncode == 0 and "gradient: (-2, 0, 0)" in r.stdout
    r = run_cli("convert", "a.obj", "b.obj", "--to", "nosuch")
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1
    assert "invalid choice: 'nosuch'" in r.stderr


@pytest.mark.parametrize("keep", [90, 84 + 50 * 100 + 17])
def test_a_truncated_binary_stl_is_reported_as_an_stl(tmp_path, teapot, keep):
    whole = tmp_path / "whole.stl"
    mc.save_any(whole, teapot)
    cut = tmp_path / "cut.stl"
    cut.write_bytes(whole.read_bytes()[:keep])
    assert convert.sniff(cut) == "stl"
    with pytest.raises(mc.StlError, match=r"binary STL of the wrong size: its count announces \d+ bytes, "
                                          rf"the file has {keep}$"):
        mc.load_any(cut)


def test_random_binary_data_is_still_not_taken_for_an_stl(tmp_path):
    path = tmp_path / "noise.bin"
    path.write_bytes(bytes(range(256)) * 4)
    assert convert.sniff(path) == "course"


@pytest.mark.parametrize("kind", ["missing", "folder", "device"])
def test_a_path_that_is_no_mesh_file_is_a_format_neutral_error(tmp_path, kind):
    """load_any and sniff know no format before the file opens: the base class, format "",
    the one line unchanged; the course reader, asked for its format, keeps its own class."""
    path = {"missing": str(tmp_path / "nope.ply"), "folder": str(tmp_path), "device": "/dev/null"}[kind]
    line = {"missing": "no such file", "folder": "is a folder, not a mesh file",
            "device": "not a regular file (a device, pipe or socket): expected a mesh file"}[kind]
    for call in (mc.load_any, convert.sniff, mc.open_mesh):
        with pytest.raises(mc.MeshFileError) as err:
            call(path)
        assert type(err.value) is mc.MeshFileError and err.value.format == ""
        assert str(err.value) == f"{path}: {line}"
        assert err.value.kind == ("unreadable" if kind == "device" else kind)
    with pytest.raises(mc.CourseFormatError) as err:
        mc.read(path)
    assert err.value.format == "course" and str(err.value) == f"{path}: {line}"


@pytest.mark.parametrize("fmt", ["ply", "stl"])
def test_a_coordinate_beyond_float32_is_refused_by_a_float32_format(tmp_path, fmt):
    # it was cast to an infinity (with NumPy's RuntimeWarning on stderr, even with -q) that no
    # reader, this package's included, takes back
    mesh = mc.CourseMesh([[1.7e308, 0, 0], [0, 1, 0], [0, 0, 1]], [[0, 1, 2]])
    with pytest.raises(ValueError, match=f"beyond the 3.4e\\+38 that {fmt.upper()} stores"):
        convert.save_any(tmp_path / f"m.{fmt}", mesh)
    assert list(tmp_path.iterdir()) == []
    convert.save_any(tmp_path / "m.vtp", mesh)                    # float64 there: written
    assert convert.load_any(tmp_path / "m.vtp").points[0, 0] == 1.7e308


@pytest.mark.parametrize("ext", [".ply", ".stl", ".vtp", ".vtk"])
def test_an_empty_file_of_another_format_is_named_by_its_format(tmp_path, ext):
    # it got the course reader's words: "expected a header line 'n m'"
    empty = tmp_path / f"empty{ext}"
    empty.write_bytes(b"")
    with pytest.raises(mc.MeshFileError, match=f"empty file: expected a mesh in {ext[1:].upper()} format") as e:
        convert.load_any(empty)
    assert e.value.kind == "empty" and "'n m'" not in str(e.value)


def test_an_ascii_stl_of_no_facet_is_recognised_and_refused_as_holding_no_triangle(tmp_path, capsys):
    # "solid x / endsolid x" went to the course reader: "header: expected a number, found 'solid'"
    stl = tmp_path / "e.stl"
    stl.write_text("solid x\nendsolid x\n")
    assert convert.sniff(stl) == "stl" and convert.load_any(stl).n_faces == 0
    assert cli_main(["info", str(stl)]) == 2
    assert "the file holds no triangle" in capsys.readouterr().err
