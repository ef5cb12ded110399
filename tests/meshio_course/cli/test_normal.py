"""`course-mesh normal` (meshio_course.cli.normal): both lecture exercises' output, the limit at a
pole, one-line errors, and exit status 2 with one line on stderr."""
from __future__ import annotations

import argparse
import io
import subprocess

import pytest

from meshio_course import surfaces as S
from meshio_course.cli.normal import add_parser


def _run(argv):
    ap = argparse.ArgumentParser(prog="course-mesh")
    sub = ap.add_subparsers(dest="command", required=True)
    add_parser(sub)
    args = ap.parse_args(argv)
    out = io.StringIO()
    rc = args.func(args, out=out) if args.func.__name__ == "normal_command" else args.func(args)
    return rc, out.getvalue()


def test_cli_implicit_exercise_output():
    rc, out = _run(["normal", "--implicit", "x**3 - x*y**2 + 2*z**2 + 2*x*y - 4*y*z", "--at", "1,1,1"])
    assert rc == 0
    assert "residual f: 0\n" in out
    assert "gradient: (4, -4, 0)\n" in out
    assert "unit normal: (0.707107, -0.707107, 0)\n" in out


def test_cli_parametric_exercise_output():
    rc, out = _run(["normal", "--parametric", "u**2*v**2 + 3*u, v**3 + u*v + 2, u**2 + 3*v**2",
                    "--at", "1,1"])
    assert rc == 0
    for line in ("S: (4, 4, 4)", "dS/du: (5, 1, 2)", "dS/dv: (2, 4, 6)",
                 "dS/du x dS/dv: (-2, -26, 18)", "unit normal: (-0.0631194, -0.820553, 0.568075)"):
        assert line + "\n" in out


def test_cli_parametric_pole_prints_the_limit():
    rc, out = _run(["normal", "--parametric", "cos(u)*sin(v), cos(u)*cos(v), sin(u)",
                    "--at", "pi/2,0.5", "--u-range=-pi/2,pi/2"])
    assert rc == 0 and "unit normal: (0, 0, 1)  (limit" in out
    # without the domain, the parametrisation folds over the pole: no orientation
    with pytest.raises(S.NoNormalError, match="folds over"):
        _run(["normal", "--parametric", "cos(u)*sin(v), cos(u)*cos(v), sin(u)", "--at", "pi/2,0.5"])


@pytest.mark.parametrize("argv,match", [
    (["normal", "--implicit", "x**2 + y**2 - z**2", "--at", "0,0,0"], "no normal defined"),
    (["normal", "--implicit", "x**2 +", "--at", "0,0,0"], "bad implicit expression"),
    (["normal", "--implicit", "x", "--at", "1,2"], "expects 3 comma-separated numbers"),
    (["normal", "--implicit", "x", "--at", "a,b,c"], "expects 3 comma-separated numbers"),
    (["normal", "--parametric", "u, v", "--at", "0,0"], "expected 3 comma-separated components"),
    (["normal", "--parametric", "v*cos(u), v*sin(u), v", "--at", "0.5,0", "--v-range", "0,1"],
     "no normal defined"),
    (["normal", "--parametric", "u, v, u*v", "--at", "0,0", "--v-range", "1,0"], "low < high"),
    # an integer beyond any float was an OverflowError (a traceback); a tower of powers hung
    (["normal", "--implicit", "x + 10**400", "--at", "1,1,1"], "too large for a float"),
    (["normal", "--parametric", "u + 10**400, v, u", "--at", "1,1"], "too large for a float"),
    (["normal", "--implicit", "9**9**9**9", "--at", "1,1,1"], "a constant raised to a power above 1000"),
    (["normal", "--implicit", "x**(9**9**9) + y", "--at", "1,1,1"], "a constant raised to a power above 1000"),
])
def test_cli_errors_are_one_line_value_errors(argv, match):
    with pytest.raises(ValueError, match=match) as exc:
        _run(argv)
    assert "\n" not in str(exc.value)


@pytest.mark.slow
def test_course_mesh_exits_2_with_one_line(python_exe):
    r = subprocess.run([python_exe, "-c", "import sys; from meshio_course.cli.main import main; "
                        "sys.exit(main(sys.argv[1:]))", "normal", "--implicit", "x**2 + (y",
                        "--at", "0,0,0"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 2
    assert r.stderr.startswith("course-mesh: error: bad implicit expression")
    assert r.stderr.count("\n") == 1 and "Traceback" not in r.stderr
    r = subprocess.run([python_exe, "-c", "import sys; from meshio_course.cli.main import main; "
                        "sys.exit(main(sys.argv[1:]))", "normal", "--implicit",
                        "x**3 - x*y**2 + 2*z**2 + 2*x*y - 4*y*z", "--at", "1,1,1"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and "gradient: (4, -4, 0)" in r.stdout
