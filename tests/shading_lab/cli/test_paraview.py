"""`shading-lab paraview` without ParaView: the command line it prints, and its one-line errors
before anything is started (the runs themselves are in tests/paraview)."""
from __future__ import annotations

import os
import shlex
import subprocess
import sys
import time

import pytest

from meshio_course.resources import TEAPOT
from shading_lab.cli.main import main
from shading_lab.core.state import ShadingState
from shading_lab.paraview import SCRIPT
from tests.helpers import interrupted_run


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


def _fake_pvbatch(tmp_path):
    """A pvbatch that records its process id, then waits a minute (what a long render looks like)."""
    fake = tmp_path / "pvbatch"
    fake.write_text(f"#!{sys.executable}\nimport os, sys, time\n"
                    f"open({str(tmp_path / 'pid')!r}, 'w').write(str(os.getpid()))\n"
                    "print('pvbatch started', file=sys.stderr, flush=True)\ntime.sleep(60)\n")
    fake.chmod(0o755)
    return fake


@pytest.mark.slow
def test_ctrl_c_stops_pvbatch_and_ends_with_one_line(tmp_path):
    fake = _fake_pvbatch(tmp_path)
    rc, err, took = interrupted_run(["-m", "shading_lab", "paraview", "-o", str(tmp_path / "o.png"),
                                     "--pvbatch", str(fake), "-v"], when_stderr_has="pvbatch started")
    assert took is not None and rc == 130
    assert err.splitlines() == [f"shading-lab: running: {fake} {SCRIPT} {TEAPOT} -o {tmp_path / 'o.png'} "
                                "--size 800x600", "pvbatch started", "interrupted"]
    pid = int((tmp_path / "pid").read_text())
    deadline = time.monotonic() + 5
    while time.monotonic() < deadline and _alive(pid):
        time.sleep(0.05)
    assert not _alive(pid), "pvbatch outlived the command"


def _alive(pid: int) -> bool:
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().split(") ")[1][0] != "Z"
    except FileNotFoundError:
        return False


def test_quiet_and_verbose_are_accepted(tmp_path, capsys):
    assert main(["paraview", "-o", "o.png", "--print", "-q"]) == 0
    assert main(["paraview", "-o", "o.png", "--print", "-v"]) == 0
    assert main(["paraview", "-o", "o.png", "-q", "-v"]) == 2


@pytest.mark.slow
def test_a_pvbatch_that_dies_for_want_of_a_display_ends_with_one_line(tmp_path):
    # Debian's pvbatch without DISPLAY aborts with a 40-line stack from Loguru before ours
    fake = tmp_path / "pvbatch"
    fake.write_text(f"#!{sys.executable}\nimport os, sys\n"
                    "sys.stderr.write('Loguru caught a signal: SIGABRT\\n' + 'stack line\\n' * 40)\nos._exit(134)\n")
    fake.chmod(0o755)
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    done = subprocess.run([sys.executable, "-m", "shading_lab", "paraview", "-o", str(tmp_path / "o.png"),
                           "--pvbatch", str(fake)], env=env, capture_output=True, text=True, timeout=120)
    assert done.returncode == 2 and done.stderr.count("\n") == 1, done.stderr
    assert "no DISPLAY is set" in done.stderr and not (tmp_path / "o.png").exists()
