"""`shading-lab render`'s shading options come from the declarations (core/options.py): each one is
there, its help names the declared meaning, range and default, and an out-of-range value exits 2
with the state's one-line message before anything is read or drawn."""
from __future__ import annotations

import pytest

from shading_lab.cli import render as render_command
from shading_lab.core.options import LIGHT_OPTIONS, STATE_OPTIONS

ACTIONS = {a.dest: a for a in render_command.build_parser()._actions}


def test_every_declared_option_is_an_option_with_the_declared_help():
    options = render_command.shading_options()
    assert set(options) == {n for n, o in STATE_OPTIONS.items() if o.kind != "lights"} | \
        {"la", "ld", "ls", "light_positional"}
    for name, (o, text) in options.items():
        action = ACTIONS["f_" + name]
        assert "--" + name.replace("_", "-") in action.option_strings
        assert action.help == text.replace("%", "%%")
        assert o.help in text and o.range_text() in text
    assert options["light_positional"][0] is LIGHT_OPTIONS["positional"]
    assert "(default 0.1)" in options["ka"][1] and "0-1" in options["ka"][1]


@pytest.mark.parametrize("o", [o for o in STATE_OPTIONS.values() if o.kind == "number"], ids=lambda o: o.name)
def test_an_option_outside_its_declared_range_exits_2_with_the_states_message(o, tmp_path, capsys):
    out = tmp_path / "x.png"
    rc = render_command.main(["-o", str(out), "--" + o.name.replace("_", "-"), f"{o.hi + 1:g}"])
    err = capsys.readouterr().err
    assert rc == 2 and not out.exists()
    assert err == f"shading-lab: error: {o.name}: expected a number in [{o.lo:g}, {o.hi:g}], got {o.hi + 1!r}\n"


def test_a_light_spec_outside_its_declared_range_exits_2(tmp_path, capsys):
    cutoff = LIGHT_OPTIONS["spot_cutoff"]
    rc = render_command.main(["-o", str(tmp_path / "x.png"), "--light", f"1,2,3:spot=0,0,-1:cutoff={cutoff.hi + 5:g}"])
    assert rc == 2
    assert f"lights[0].spot_cutoff: expected a number in [{cutoff.lo:g}, {cutoff.hi:g}]" in capsys.readouterr().err
