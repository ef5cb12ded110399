"""`course-mesh` run in process: data safety, --check's exit status, -q, --json, the bundled data."""
from __future__ import annotations

import json
import os
import struct

import numpy as np
import pytest

import meshio_course
from meshio_course.cli.main import main
from meshio_course.mesh import CourseMesh
from meshio_course.resources import TEAPOT


def run(capsys, *args):
    code = main([str(a) for a in args])
    out, err = capsys.readouterr()
    return code, out, err


def _one_error_line(err: str, *fragments: str) -> None:
    lines = err.splitlines()
    assert len(lines) == 1 and lines[0].startswith("course-mesh: error: "), err
    for f in fragments:
        assert f in lines[0], (f, lines[0])


@pytest.fixture
def course_copy(tmp_path):
    path = tmp_path / "teapot.course"
    path.write_bytes(TEAPOT.read_bytes())
    return path


def test_convert_onto_its_own_input_is_refused_and_the_input_kept(capsys, tmp_path, course_copy):
    before = course_copy.read_bytes()
    link = tmp_path / "link.ply"
    link.symlink_to(course_copy)
    hard = tmp_path / "hard.ply"
    os.link(course_copy, hard)
    for target, extra in ((course_copy, []), (link, []), (hard, []), (course_copy, ["--to", "obj"])):
        code, out, err = run(capsys, "convert", course_copy, target, *extra)
        assert code == 2 and out == ""
        _one_error_line(err, str(target), "input", "refusing")
    assert course_copy.read_bytes() == before


def test_a_course_file_to_a_dot_obj_name_needs_to(capsys, tmp_path, course_copy):
    out_path = tmp_path / "out.obj"
    code, _, err = run(capsys, "convert", course_copy, out_path)
    assert code == 2 and not out_path.exists()
    _one_error_line(err, "--to course", "--to obj")
    for fmt, first in (("course", b"529 1024"), ("obj", b"#")):
        assert run(capsys, "convert", course_copy, out_path, "--to", fmt)[0] == 0
        assert out_path.read_bytes().startswith(first), fmt
        assert meshio_course.load_any(out_path).n_faces == 1024
    ply = tmp_path / "t.ply"                      # from another format .obj means Wavefront OBJ
    assert run(capsys, "convert", course_copy, ply)[0] == 0
    assert run(capsys, "convert", ply, tmp_path / "w.obj")[0] == 0
    assert meshio_course.convert.sniff(tmp_path / "w.obj") == "obj"


def _empty_stl(path):
    path.write_bytes(b"\0" * 80 + struct.pack("<I", 0))
    return path


def test_an_stl_with_no_triangle_is_named_on_info_and_convert(capsys, tmp_path):
    stl = _empty_stl(tmp_path / "empty.stl")
    code, _, err = run(capsys, "info", stl)
    assert code == 2
    _one_error_line(err, str(stl), "no triangle")
    code, _, err = run(capsys, "convert", stl, tmp_path / "out.ply")
    assert code == 2 and not (tmp_path / "out.ply").exists()
    _one_error_line(err, str(stl), "no triangle")


def _flipped(tmp_path):
    mesh = meshio_course.read(TEAPOT)
    path = tmp_path / "flipped.course"
    meshio_course.write(path, CourseMesh(mesh.points, mesh.faces[:, ::-1], mesh.normals))
    return path


def test_check_exits_1_and_warns_once_on_a_flipped_winding(capsys, tmp_path):
    code, out, err = run(capsys, "info", "--check", _flipped(tmp_path))
    assert code == 1
    assert "faces wound against normals: 100.0%" in out and "problems: faces wound against" in out
    warnings = [line for line in err.splitlines() if "warning" in line]
    assert len(warnings) == 1 and "flipped" in warnings[0]


def test_check_passes_on_the_bundled_teapot_and_quiet_prints_nothing(capsys):
    code, out, err = run(capsys, "info", "--check")
    assert code == 0 and "Check:" in out and "problems" not in out and "warning: course-mesh" not in err
    code, out, err = run(capsys, "info", "--check", "-q")
    assert (code, out, err) == (0, "", "")


def test_check_quiet_on_a_problem_says_it_by_the_exit_status_alone(capsys, tmp_path):
    assert run(capsys, "info", "--check", "-q", _flipped(tmp_path)) == (1, "", "")


def test_check_counts_non_manifold_edges_as_a_problem(capsys, tmp_path):
    points = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1.0]])
    faces = np.array([[0, 1, 2], [1, 0, 3], [0, 1, 4]])          # edge 0-1 in three faces
    path = tmp_path / "fin.course"
    meshio_course.write(path, CourseMesh(points, faces))
    code, out, _ = run(capsys, "info", "--check", path)
    assert code == 1 and "non manifold edges: 1" in out and "problems: non-manifold edges" in out


def test_info_json_follows_its_schema(capsys, tmp_path):
    code, out, _ = run(capsys, "info", "--json", "--check", _flipped(tmp_path))
    doc = json.loads(out)
    assert code == 1
    assert list(doc)[:3] == ["command", "schema_version", "file"] and doc["command"] == "course-mesh info"
    assert {"center", "lengths", "n_points", "n_faces", "check", "warnings", "problems", "timings_s"} <= set(doc)
    assert doc["check"]["faces_wound_against_normals"] == 1.0 and doc["problems"]
    assert set(doc["timings_s"]) == {"read", "check"}


def test_convert_json_says_what_was_read_and_written(capsys, tmp_path, course_copy):
    target = tmp_path / "t.ply"
    code, out, _ = run(capsys, "convert", course_copy, target, "--json")
    doc = json.loads(out)
    assert code == 0 and doc["command"] == "course-mesh convert"
    assert doc["input"]["format"] == "course" and doc["input"]["n_faces"] == 1024
    assert doc["output"] == {"file": str(target), "format": "ply", "bytes": target.stat().st_size}


def test_normal_json_and_quiet(capsys):
    code, out, _ = run(capsys, "normal", "--implicit", "x**2 + y**2 + z**2 - 1", "--at", "0,0,1", "--json")
    doc = json.loads(out)
    assert code == 0 and doc["command"] == "course-mesh normal" and doc["unit_normal"] == [0.0, 0.0, 1.0]
    assert run(capsys, "normal", "--parametric", "u, v, u*v", "--at", "0,0", "-q") == (0, "", "")
    code, out, _ = run(capsys, "normal", "--parametric", "u, v, u*v", "--at", "1,2", "--json")
    assert json.loads(out)["cross"] == [-2.0, -1.0, 1.0]


def test_quiet_and_verbose_together_are_a_usage_error(capsys):
    with pytest.raises(SystemExit) as e:
        main(["info", "-q", "-v"])
    assert e.value.code == 2 and "not allowed with" in capsys.readouterr().err


def test_the_bundled_data_is_findable(capsys, tmp_path, monkeypatch):
    code, out, _ = run(capsys, "info")
    assert code == 0 and out.startswith("Center: (6.91565, 4.8946, -1.10805)")
    code, out, _ = run(capsys, "data")
    assert code == 0 and str(TEAPOT) in out
    doc = json.loads(run(capsys, "data", "--json")[1])
    assert doc["files"][0]["path"] == str(TEAPOT) and doc["files"][0]["format"] == "course"
    monkeypatch.chdir(tmp_path)
    assert run(capsys, "convert", "teapot.ply")[0] == 0            # one file: the output
    assert meshio_course.load_any(tmp_path / "teapot.ply").n_faces == 1024


@pytest.mark.slow
def test_a_big_read_and_check_draw_a_bar_on_a_terminal_and_not_on_a_pipe(big_course):
    import fcntl
    import pty
    import subprocess
    import sys
    import termios
    import threading

    args = [sys.executable, "-m", "meshio_course", "info", "--check", str(big_course)]
    leader, follower = pty.openpty()
    fcntl.ioctl(follower, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 80, 0, 0))    # 80 columns
    drawn = bytearray()

    def pump():                         # the terminal's reader, while the command runs
        while True:
            try:
                chunk = os.read(leader, 65536)
            except OSError:
                return
            if not chunk:
                return
            drawn.extend(chunk)

    reader = threading.Thread(target=pump, daemon=True)
    reader.start()
    try:
        r = subprocess.run(args, stdout=subprocess.DEVNULL, stderr=follower, timeout=300)
    finally:
        os.close(follower)
        reader.join(timeout=10)
        os.close(leader)
    assert r.returncode == 0
    assert b"reading " in drawn and b"checking " in drawn and b"|" in drawn, drawn[-500:]
    piped = subprocess.run(args, capture_output=True, timeout=300)
    assert piped.returncode == 0 and piped.stderr == b""
