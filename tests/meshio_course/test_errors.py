"""The mesh-file errors: one base class, one class per format beneath it, messages as before."""
from __future__ import annotations

import pytest

import meshio_course as mc
from meshio_course.errors import MeshFileError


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
