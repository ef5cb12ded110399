"""shading_lab.core.validation: each check's accepted and refused values, at its bounds, with one-line
messages naming the field; the attenuation check against the polynomial's least value over
d >= 0, worked out here."""
from __future__ import annotations

import itertools
import math

import pytest

from shading_lab.core.validation import ShadingStateError, attenuation, choice, direction, flag, number, vector


def _refused(check, name, value):
    with pytest.raises(ShadingStateError) as e:
        check(name, value)
    message = str(e.value)
    assert message.startswith((f"{name}: ", f"{name}[")) and "\n" not in message
    return message


def test_number_takes_the_closed_range_as_floats():
    check = number(0.0, 1.0)
    assert check("ka", 0) == 0.0 and isinstance(check("ka", 1), float) and check("ka", 0.25) == 0.25
    for bad in (-1e-12, 1.0 + 1e-12, math.nan, math.inf, True, "0.5", None):
        assert "expected a number in [0, 1]" in _refused(check, "ka", bad)
    assert "too large to hold" in _refused(number(0, 1e308), "shininess", 10 ** 400)
    assert "expected a number" in _refused(number(0, math.inf), "x", math.inf)        # finite, whatever the range


def test_vector_takes_three_numbers_or_their_text_and_names_the_bad_one():
    check = vector(-10.0, 10.0)
    assert check("c", [1, 2, 3]) == (1.0, 2.0, 3.0) and check("c", "1, -2.5,3") == (1.0, -2.5, 3.0)
    assert "expected three numbers, got 2" in _refused(check, "c", (1, 2))
    assert "expected three numbers, got 4" in _refused(check, "c", (1, 2, 3, 4))
    assert "three numbers x,y,z" in _refused(check, "c", "1,x,3")
    assert "expected three numbers" in _refused(check, "c", 5)
    assert _refused(check, "c", (0, 11, 0)).startswith("c[1]: ")
    assert vector(0, 1, optional=True)("kd_color", None) is None
    assert "expected three numbers" in _refused(vector(0, 1), "kd_color", None)


def test_choice_and_flag():
    check = choice(("flat", "gouraud", "phong"))
    assert check("interpolation", "flat") == "flat"
    assert "expected one of flat, gouraud, phong, got 'Phong'" in _refused(check, "interpolation", "Phong")
    assert flag("on", False) is False and flag("on", True) is True
    for bad in (0, 1, "true", None):
        assert "expected true or false" in _refused(flag, "on", bad)


def _least(a, b, c):
    """min of a + b d + c d^2 over d >= 0 (-inf when it falls without end)."""
    if c > 0:
        d = max(0.0, -b / (2 * c))
        return a + b * d + c * d * d
    return a if c == 0 and b >= 0 else -math.inf


def test_attenuation_is_accepted_exactly_when_it_stays_above_zero_for_every_distance():
    check = attenuation(-10.0, 10.0)
    values = (-1.0, 0.0, 0.25, 0.5, 1.0, 2.0)
    for a, b, c in itertools.product(values, (-2.0, -1.0, -0.5, 0.0, 0.5), values):
        stays_positive = _least(a, b, c) > 0
        if stays_positive:
            assert check("lights[0].attenuation", (a, b, c)) == (a, b, c)
        else:
            assert "must stay above 0" in _refused(check, "lights[0].attenuation", (a, b, c)), (a, b, c)


def test_direction_refuses_only_the_zero_vector():
    check = direction(-1.0, 1.0)
    assert check("spot_direction", (0, 0, 1e-300)) == (0.0, 0.0, 1e-300)
    assert check("spot_direction", (1, -1, 0)) == (1.0, -1.0, 0.0) and check("spot_direction", (0, -1, 0))
    assert "not all zero" in _refused(check, "spot_direction", (0, 0, 0))
    assert _refused(check, "spot_direction", (0, 2, 0)).startswith("spot_direction[1]: ")
