"""Whole-process peak memory that is the process's own: commands spawned from a small launcher.

On Linux a child's `ru_maxrss` (`os.wait4`, `getrusage(RUSAGE_CHILDREN)`) is at least the
high-water mark of the process that spawned it: the kernel carries the spawning process's
peak over fork and exec.  A benchmark that built a 10M-triangle mesh before it spawned its
contenders saw its own peak in every one of them (the same 1670 MB for three programs).
`run(cmd)` therefore spawns `cmd` from a fresh, small Python process (`LAUNCHER`, some 10 MB)
that waits for it and reports its wall time and `ru_maxrss`; `self_check()` measures
`python -c pass` the same way and fails unless it is small, so a figure that is not the
contender's own cannot go unnoticed.

    python -m benchmarks.peak          # the self-check, and what a direct wait4 would say here
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from collections.abc import Mapping, Sequence

__all__ = ["run", "self_check", "direct", "SMALL_MB", "HOW"]

SMALL_MB = 64.0      # `python -c pass` measured the same way must stay under this

HOW = ("peak memory: each contender's own ru_maxrss, spawned from a small launcher process "
       "(the spawning process's peak is carried into a child's); `python -c pass` spawned the same "
       "way: {small:.0f} MB")

LAUNCHER = r"""
import json, os, subprocess, sys, time
t = time.perf_counter()
p = subprocess.Popen(sys.argv[1:], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
err = p.stderr.read()
_, status, usage = os.wait4(p.pid, 0)
seconds = time.perf_counter() - t
sys.stderr.buffer.write(err)
print(json.dumps({"code": os.waitstatus_to_exitcode(status), "seconds": seconds,
                  "peak_mb": usage.ru_maxrss / 1024}))
"""


def run(cmd: Sequence[str], env: Mapping[str, str] | None = None) -> tuple[float, float]:
    """(wall seconds, peak resident MB) of the whole process `cmd`, its own figures (see above).

    Raises RuntimeError, with the last line of its stderr, if it exits with anything but 0."""
    out = subprocess.run([sys.executable, "-c", LAUNCHER, *cmd], env=None if env is None else dict(env),
                         capture_output=True, text=True)
    lines = out.stdout.strip().splitlines()
    if out.returncode != 0 or not lines:
        raise RuntimeError(f"the launcher failed ({out.returncode}): {out.stderr.strip().splitlines()[-1:]}")
    got = json.loads(lines[-1])
    if got["code"] != 0:
        raise RuntimeError(f"{cmd[1] if len(cmd) > 1 else cmd[0]} ... failed ({got['code']}): "
                           f"{out.stderr.strip().splitlines()[-1:]}")
    return got["seconds"], got["peak_mb"]


def direct(cmd: Sequence[str]) -> float:
    """The peak MB a direct `os.wait4` on `cmd` spawned from this process reports (for contrast)."""
    p = subprocess.Popen(list(cmd), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _, _, usage = os.wait4(p.pid, 0)
    return usage.ru_maxrss / 1024


def self_check() -> float:
    """The peak MB of `python -c pass` measured by `run`; RuntimeError unless under SMALL_MB."""
    _, small = run([sys.executable, "-c", "pass"])
    if small >= SMALL_MB:
        raise RuntimeError(f"`python -c pass` measured at {small:.0f} MB (>= {SMALL_MB:.0f}): "
                           "the peak memory figures would not be the contenders' own")
    return small


def _own_peak_mb() -> float:
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) / 1024
    return float("nan")


def main() -> int:
    """Print the self-check and, for contrast, a direct wait4 while this process holds 500 MB."""
    ballast = bytearray(500 * 2 ** 20)
    ballast[::4096] = b"x" * len(ballast[::4096])            # resident, not only reserved
    t = time.perf_counter()
    small = self_check()
    print(HOW.format(small=small) + f" ({time.perf_counter() - t:.2f} s)")
    print(f"with this process at {_own_peak_mb():.0f} MB, a direct os.wait4 on `python -c pass` "
          f"says {direct([sys.executable, '-c', 'pass']):.0f} MB")
    return 0


if __name__ == "__main__":
    sys.exit(main())
