"""Per-phase timings of a read, to stderr, only when asked (`MESHIO_COURSE_PROFILE=1` in the
environment): for each phase its wall time, this process's CPU time (which a machine shared
with other work stretches far less than the wall time) and its resident high-water mark (VmHWM
of /proc/self/status, where there is one), one line per phase at the end.

    profile rank 0/2 tokenize 3.412 s cpu 1.020 s hwm 612 MB

Off (the default) a `Phases` does nothing but keep the time of its last mark; nothing is
printed and nothing is read from /proc.
"""
from __future__ import annotations

import os
import sys
import time

__all__ = ["Phases", "ENV"]

ENV = "MESHIO_COURSE_PROFILE"


def _hwm_mb() -> float:
    try:
        with open("/proc/self/status") as f:
            for line in f:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) / 1024
    except OSError:
        pass
    return float("nan")


class Phases:
    """The phases of one process's read, `label` naming the process ("rank 0/2")."""

    def __init__(self, label: str):
        self.on = os.environ.get(ENV, "") not in ("", "0")
        self.label = label
        self.rows: list[tuple[str, float, float, float]] = []
        self.last = time.perf_counter()
        self.last_cpu = time.process_time()

    def mark(self, name: str) -> None:
        """The phase `name` ends now (it began at the last mark)."""
        if not self.on:
            return
        now, cpu = time.perf_counter(), time.process_time()
        self.rows.append((name, now - self.last, cpu - self.last_cpu, _hwm_mb()))
        self.last, self.last_cpu = now, cpu

    def report(self) -> None:
        """The phases so far, one line each, to stderr (when on)."""
        if not self.on:
            return
        rows = self.rows + [("total", sum(r[1] for r in self.rows), sum(r[2] for r in self.rows), _hwm_mb())]
        lines = [f"profile {self.label} {name} {s:.3f} s cpu {c:.3f} s hwm {h:.0f} MB" for name, s, c, h in rows]
        sys.stderr.write("\n".join(lines) + "\n")
        sys.stderr.flush()
        self.rows = []
