"""The set-up scripts behind `make`: a broken .venv is made again, a Python without ensurepip
and a user without root or sudo get told what to install (never a bare error 127)."""
from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
VENV_SH = ROOT / "tools" / "venv.sh"
SYSDEPS_SH = ROOT / "tools" / "sysdeps.sh"

def _base_python() -> str:
    """The interpreter the test environment was made from (a venv of a venv would do too)."""
    return shutil.which("python3") or sys.executable


def _run(args, **kw):
    return subprocess.run([str(a) for a in args], capture_output=True, text=True, timeout=300, cwd=ROOT, **kw)


def _as_nobody():
    """A command prefix that drops root (None when not root: the tests run as that user then)."""
    if os.geteuid() != 0:
        return []
    setpriv = shutil.which("setpriv")
    if setpriv is None:
        pytest.skip("no setpriv to drop root with")
    return [setpriv, "--reuid=65534", "--regid=65534", "--clear-groups"]


@pytest.mark.slow
@pytest.mark.parametrize("damage", ["dangling python", "no pip", "another python version"])
def test_a_broken_venv_is_made_again(tmp_path, damage):
    venv = tmp_path / ".venv"
    if damage == "dangling python":
        (venv / "bin").mkdir(parents=True)
        (venv / "bin" / "python").symlink_to(tmp_path / "gone" / "python3")
    elif damage == "no pip":
        assert _run([_base_python(), "-m", "venv", "--without-pip", venv]).returncode == 0
    else:
        (venv / "bin").mkdir(parents=True)
        fake = venv / "bin" / "python"
        fake.write_text("#!/bin/sh\necho 2.7\n")
        fake.chmod(0o755)
    r = _run(["sh", VENV_SH, venv, _base_python(), "--no-install"])
    assert r.returncode == 0, r.stdout + r.stderr
    assert "is broken" in r.stdout and "making it again" in r.stdout
    assert _run([venv / "bin" / "python", "-m", "pip", "--version"]).returncode == 0


def test_a_python_without_ensurepip_is_named(tmp_path):
    """A Python 3.99 whose `import ensurepip` fails, as Debian's python3 does without python3-venv."""
    fake = tmp_path / "python3"
    fake.write_text("#!/bin/sh\ncase \"$*\" in *version_info*) echo 3.99;; *) exit 1;; esac\n")
    fake.chmod(0o755)
    r = _run(["sh", VENV_SH, tmp_path / ".venv", fake, "--no-install"],
             env=dict(os.environ, SHADING_LAB_NO_APT="1"))
    assert r.returncode == 1
    assert "has no ensurepip, which python -m venv needs (Debian package python3.99-venv)" in r.stdout
    assert "sudo apt-get install python3.99-venv" in r.stderr


def test_sysdeps_without_root_lists_what_is_missing():
    # the script on stdin: a checkout in a private folder (mktemp -d) is unreadable to nobody
    r = _run([*_as_nobody(), "sh", "-s", "--", "coreutils", "shading-lab-no-such-package"],
             input=SYSDEPS_SH.read_text())
    assert r.returncode == 1
    assert "missing system packages: shading-lab-no-such-package" in r.stderr
    assert "sudo apt-get install shading-lab-no-such-package" in r.stderr and "coreutils" not in r.stderr


def test_sysdeps_with_everything_installed_does_nothing():
    r = _run(["sh", SYSDEPS_SH, "coreutils"])
    assert r.returncode == 0 and r.stdout == "" and r.stderr == ""
