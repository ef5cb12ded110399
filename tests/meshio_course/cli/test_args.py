"""meshio_course.cli.args: `parse_numbers` against values worked by hand (multiples of pi included),
its refusals, `glue_negative_values`, and the one-line usage error of `OneLineParser`.

Three tests reproduce defects these tests found, since fixed: "pi/0" escaped as
ZeroDivisionError (`course-mesh normal --at pi/0,0,1` printed a traceback), "1pi2", "pipi" and
"2*pi*pi" read as 12 pi, pi and 2 pi, and `--at -pi/2,0.5` was refused."""
from __future__ import annotations

import math

import pytest

from meshio_course.cli.args import OneLineParser, glue_negative_values, parse_numbers

PI = math.pi


@pytest.mark.parametrize("text, n, values", [
    ("1,2,3", 3, (1.0, 2.0, 3.0)),
    (" 1e-3 , -2.5 ", 2, (1e-3, -2.5)),
    ("pi/2,-pi/2,2*pi", 3, (PI / 2, -PI / 2, 2 * PI)),
    ("PI,3pi/4,-pi", 3, (PI, 3 * PI / 4, -PI)),
    ("0.5*pi,pi/-4", 2, (PI / 2, -PI / 4)),
])
def test_numbers_and_multiples_of_pi_by_hand(text, n, values):
    assert parse_numbers(text, n, "--at") == pytest.approx(values, abs=1e-15)


@pytest.mark.parametrize("text, n, message", [
    ("1,2", 3, "--at expects 3 comma-separated numbers, got '1,2'"),
    ("1,,2", 3, "--at expects 3 comma-separated numbers, got '1,,2'"),
    ("1,2,x", 3, "--at expects 3 comma-separated numbers, got '1,2,x'"),
    ("pi/2/3", 1, "--at expects 1 comma-separated numbers, got 'pi/2/3'"),
    ("1,nan", 2, "--at expects finite numbers, got '1,nan'"),
    ("inf", 1, "--at expects finite numbers, got 'inf'"),
])
def test_what_is_not_n_finite_numbers_is_refused_in_one_line(text, n, message):
    with pytest.raises(ValueError) as e:
        parse_numbers(text, n, "--at")
    assert str(e.value) == message


def test_a_multiple_of_pi_over_zero_is_refused_in_one_line():
    with pytest.raises(ValueError, match="expects 1 comma-separated numbers"):
        parse_numbers("pi/0", 1, "--at")


@pytest.mark.parametrize("text", ["1pi2", "pipi", "2*pi*pi"])
def test_text_that_is_no_multiple_of_pi_is_refused(text):
    with pytest.raises(ValueError):
        parse_numbers(text, 1, "--at")


@pytest.mark.parametrize("argv, glued", [
    (["--at", "-1,0,0"], ["--at=-1,0,0"]),
    (["--at", "-.5,1"], ["--at=-.5,1"]),
    (["--at=1,2,3", "-4"], ["--at=1,2,3", "-4"]),            # the option has its value already
    (["-q", "-1"], ["-q", "-1"]),                            # a short option is left alone
    (["--implicit", "-x**2", "--at", "-1,2,3"], ["--implicit", "-x**2", "--at=-1,2,3"]),   # not a number
])
def test_a_negative_number_after_a_long_option_is_glued_to_it(argv, glued):
    assert glue_negative_values(argv) == glued


def test_a_negative_multiple_of_pi_is_glued_too():
    assert glue_negative_values(["--u-range", "-pi/2,pi/2"]) == ["--u-range=-pi/2,pi/2"]


def test_a_usage_error_is_one_line_with_exit_status_2(capsys):
    parser = OneLineParser(prog="course-mesh normal", error_name="course-mesh")
    parser.add_argument("--at", required=True)
    with pytest.raises(SystemExit) as e:
        parser.parse_args([])
    assert e.value.code == 2
    assert capsys.readouterr().err == "course-mesh: error: the following arguments are required: --at (see --help)\n"
    assert OneLineParser(prog="shading-lab").error_name == "shading-lab"
