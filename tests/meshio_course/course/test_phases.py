"""meshio_course.course.phases: off unless MESHIO_COURSE_PROFILE asks (and then silent), on it keeps
each phase's wall and CPU time from the last mark and prints one line per phase and a total;
the clocks are replaced by fixed values, so nothing here is timed."""
from __future__ import annotations

import os
import re

import pytest

from meshio_course.course import phases
from meshio_course.course.phases import ENV, Phases


def _vm_hwm_kb():
    with open("/proc/self/status") as f:
        return next(int(line.split()[1]) for line in f if line.startswith("VmHWM:"))


class Clock:
    def __init__(self, *ticks):
        self.ticks = list(ticks)

    def __call__(self):
        return self.ticks.pop(0)


@pytest.mark.parametrize("value", [None, "", "0"])
def test_off_unless_asked_keeps_and_prints_nothing(monkeypatch, capsys, value):
    if value is None:
        monkeypatch.delenv(ENV, raising=False)
    else:
        monkeypatch.setenv(ENV, value)
    p = Phases("rank 0/1")
    p.mark("tokenize")
    p.report()
    assert not p.on and p.rows == [] and capsys.readouterr().err == ""


@pytest.mark.skipif(not os.path.exists("/proc/self/status"), reason="no /proc: no high-water mark")
def test_on_each_phase_runs_from_the_last_mark_and_the_total_adds_them(monkeypatch, capsys):
    monkeypatch.setenv(ENV, "1")
    monkeypatch.setattr(phases.time, "perf_counter", Clock(10.0, 12.5, 13.0))
    monkeypatch.setattr(phases.time, "process_time", Clock(1.0, 1.75, 2.0))
    before = _vm_hwm_kb()
    p = Phases("rank 1/2")
    p.mark("tokenize")
    p.mark("exchange")
    after = _vm_hwm_kb()
    assert [r[:3] for r in p.rows] == [("tokenize", 2.5, 0.75), ("exchange", 0.5, 0.25)]
    hwm = [r[3] for r in p.rows]
    assert all(before / 1024 <= h <= after / 1024 for h in hwm)         # VmHWM in MB (it only grows)
    p.report()
    lines = capsys.readouterr().err.splitlines()
    assert lines[:2] == [f"profile rank 1/2 tokenize 2.500 s cpu 0.750 s hwm {hwm[0]:.0f} MB",
                         f"profile rank 1/2 exchange 0.500 s cpu 0.250 s hwm {hwm[1]:.0f} MB"]
    assert re.fullmatch(r"profile rank 1/2 total 3\.000 s cpu 1\.000 s hwm \d+ MB", lines[2]) and len(lines) == 3
    assert p.rows == []                                   # reported once
