"""shading_lab.cli.args: `parse_size` reads WIDTHxHEIGHT, each from 1 to MAX_SIZE pixels, and says
what was wrong in one UsageError line otherwise."""
from __future__ import annotations

import pytest

from shading_lab.cli.args import UsageError, parse_size
from shading_lab.render.headless import MAX_SIZE


@pytest.mark.parametrize("text, size", [("800x600", (800, 600)), ("64X48", (64, 48)), ("1x1", (1, 1)),
                                        (f"{MAX_SIZE}x{MAX_SIZE}", (MAX_SIZE, MAX_SIZE))])
def test_sizes_in_range_are_read(text, size):
    assert parse_size(text) == size


@pytest.mark.parametrize("text", ["800", "800x", "x600", "800x600x3", "8.5x6", "wide x tall", ""])
def test_what_is_not_widthxheight_is_named(text):
    with pytest.raises(UsageError) as e:
        parse_size(text)
    assert str(e.value) == f"--size: expected WIDTHxHEIGHT such as 800x600, got {text!r}"


@pytest.mark.parametrize("text", ["0x600", "800x0", f"{MAX_SIZE + 1}x10", f"10x{MAX_SIZE + 1}", "-5x10"])
def test_sizes_out_of_range_say_the_range(text):
    with pytest.raises(UsageError) as e:
        parse_size(text)
    assert str(e.value) == f"--size: width and height must be between 1 and {MAX_SIZE}, got {text!r}"
