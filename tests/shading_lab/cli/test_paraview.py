"""`shading-lab paraview` without ParaView: the command line it prints, and its one-line errors
before anything is started (the runs themselves are in tests/paraview)."""
from __future__ import annotations

import shlex

import pytest

from meshio_course.resources import TEAPOT
from shading_lab.cli.main import main
from shading_lab.core.state import ShadingState
from shading_lab.paraview import SCRIPT


def test_print_gives_the_pvbatch_command_line(tmp_path, capsys):
    state = tmp_path / "s.json"
    ShadingState(ka=0.2).save(state)
    assert main(["paraview", "-o", str(tmp_path / "o.png"), "--state", str(state), "-n", "4",
                 "--size", "320x200", "--print"]) == 0
    cmd = shlex.split(capsys.readouterr().out)
    assert cmd == ["mpiexec", "-n", "4", "pvbatch", str(SCRIPT), str(TEAPOT), "-o", str(tmp_path / "o.png"),
                   "--size", "320x200", "--state", str(state)]
    assert main(["paraview", "mesh.obj", "-o", "o.png", "--print", "--pvbatch", "/opt/pv/bin/pvbatch"]) == 0
    cmd = shlex.split(capsys.readouterr().out)
    assert cmd[:2] == ["/opt/pv/bin/pvbatch", str(SCRIPT)] and cmd[2].endswith("/mesh.obj")


@pytest.mark.parametrize("args, message", [
    (["-o", "o.jpg"], "o.jpg: expected a .png picture"),
    (["-o", "o.png", "--size", "3x"], "--size: expected WIDTHxHEIGHT"),
    (["-o", "o.png", "-n", "0"], "--ranks: expected a positive number"),
    (["-o", "o.png", "--state", "/no/such/state.json"], "cannot read"),
    (["-o", "o.png", "--pvbatch", "/no/such/pvbatch"], "/no/such/pvbatch not found"),
])
def test_bad_input_is_one_line_before_anything_runs(capsys, args, message):
    assert main(["paraview", *args]) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1 and err.startswith("shading-lab: error:")
