"""`benchmarks.peak`: a spawned command's peak memory is its own, whatever the spawning process holds."""
from __future__ import annotations

import subprocess
import sys

import pytest

from benchmarks import peak

# a process of 400 MB that measures `python -c pass` both ways
HOLDER = r"""
import sys
from benchmarks import peak
ballast = bytearray(400 * 2 ** 20)
ballast[::4096] = b"x" * len(ballast[::4096])
small = [sys.executable, "-c", "pass"]
print(peak.run(small)[1], peak.direct(small))
"""


def test_a_small_command_spawned_by_a_large_process_reports_a_small_peak():
    r = subprocess.run([sys.executable, "-c", HOLDER], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr[-2000:]
    launched, direct = map(float, r.stdout.split())
    assert launched < peak.SMALL_MB
    assert direct > 400            # what the benchmarks read before: the spawning process's peak


def test_a_large_command_reports_its_own_peak():
    seconds, mb = peak.run([sys.executable, "-c", "b = bytearray(200 * 2 ** 20); b[::4096] = b'x' * len(b[::4096])"])
    assert 200 < mb < 200 + peak.SMALL_MB and seconds > 0
    assert peak.self_check() < peak.SMALL_MB


def test_a_failing_command_is_an_error():
    with pytest.raises(RuntimeError, match=r"failed \(3\)"):
        peak.run([sys.executable, "-c", "import sys; sys.exit(3)"])
