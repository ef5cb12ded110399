"""The mesh-file errors: one base class, one class per format beneath it, messages as before, and
the kind of each refusal (what sort of problem), which a front-end says in its own words."""
from __future__ import annotations

import pytest

import meshio_course as mc
from meshio_course.errors import KINDS, MeshFileError


def test_the_message_names_path_line_and_column():
    assert str(MeshFileError("a.ply", 3, 7, "bad")) == "a.ply:3:7: bad"
    assert str(MeshFileError("a.ply", 3, None, "bad")) == "a.ply:3: bad"
    assert str(MeshFileError(None, None, None, "bad")) == "<input>: bad"
    e = mc.CourseFormatError("m.obj", 2, 1, "what")
    assert isinstance(e, ValueError) and (e.path, e.line, e.col, e.message) == ("m.obj", 2, 1, "what")


@pytest.mark.parametrize("name, content, cls", [
    ("m.obj", b"3 1\n0 0 0\n", "CourseFormatError"),
    ("m.ply", b"ply\nformat ascii 1.0\nend_header\n", "PlyError"),
    ("m.stl", b"solid s\nfacet normal 0 0 1\n", "StlError"),
    ("m.vtk", b"# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\n", "VtkError"),
    ("m.vtp", b"<?xml version='1.0'?><VTKFile type='PolyData'><PolyData></PolyData></VTKFile>", "VtpError"),
    ("w.obj", b"v 0 0 0\nv 1 0 0\nf 1 2 9\n", "ObjError"),
])
def test_each_format_raises_its_own_class(tmp_path, name, content, cls):
    path = tmp_path / name
    path.write_bytes(content)
    with pytest.raises(MeshFileError) as err:
        mc.load_any(path)
    assert type(err.value) is getattr(mc, cls)
    assert str(err.value).startswith(str(path))


# (file name, content, kind): what sort of problem each refusal is, for a front-end's own words
REFUSALS = [
    ("empty.txt", b"", "empty"),
    ("binary.txt", bytes(range(256)) * 8, "binary"),
    ("letters.txt", b"three four\n1 2 3\n", "header"),
    ("word.txt", b"3 1\n0 0 0\n1 0 0\n0 1 zero\n0 1 2\n", "number"),
    ("short.txt", b"4 2\n0 0 0\n1 0 0\n0 1 0\n", "count"),
    ("extra.txt", b"1 0\n0 0 0\n5\n", "count"),
    ("badindex.txt", b"3 1\n0 0 0\n1 0 0\n0 1 0\n0 1 7\n", "index"),
    ("halfindex.txt", b"3 1\n0 0 0\n1 0 0\n0 1 0\n0 1 1.5\n", "index"),
    ("nan.txt", b"3 1\n0 0 0\n1 0 nan\n0 1 0\n0 1 2\n", "finite"),
    ("trunc.ply", b"ply\nformat ascii 1.0\nelement vertex 3\n", "header"),
    ("m.ply", b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
              b"end_header\n0 0 0\n1 0 x\n", "number"),
    ("m.vtk", b"# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0\n", "count"),
    ("w.obj", b"v 0 0 0\nv 1 0 0\nf 1 2 9\n", "index"),
    ("two.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n", "corners"),
    ("m.stl", b"solid s\nfacet normal 0 0 1\n", "invalid"),
]


@pytest.mark.parametrize("name, content, kind", REFUSALS)
def test_each_refusal_says_what_sort_of_problem_it_is(tmp_path, name, content, kind):
    path = tmp_path / name
    path.write_bytes(content)
    with pytest.raises(MeshFileError) as err:
        mc.load_any(path)
    assert err.value.kind == kind, str(err.value)
    ext = name.rsplit(".", 1)[1]
    assert err.value.kind in KINDS and err.value.format == {"txt": "course"}.get(ext, ext)


def test_what_cannot_be_opened_says_so(tmp_path):
    with pytest.raises(MeshFileError) as missing:
        mc.load_any(tmp_path / "nope.obj")
    with pytest.raises(MeshFileError) as folder:
        mc.load_any(tmp_path)
    assert (missing.value.kind, folder.value.kind) == ("missing", "folder")
    assert missing.value.format == "" and MeshFileError.format == ""      # no reader was asked yet
    with pytest.raises(ValueError, match="unknown kind"):
        MeshFileError("a.ply", 1, 1, "bad", "no-such-kind")
    # the kind adds nothing to the line that the command line prints
    assert str(MeshFileError("a.ply", 3, 7, "bad", "number")) == "a.ply:3:7: bad"
