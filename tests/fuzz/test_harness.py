"""The fuzz soak's supervisor counts what it exists to count: a target that dies by a signal is a
crash, one that stops answering a hang, an exception other than the clean error is counted apart,
and the worker is restarted after each; the real worker answers clean errors and reads."""
from __future__ import annotations

import argparse
import sys

import pytest

from tests.fuzz import run as fuzz

FAKE = r"""
import os, sys, time
print("ready", flush=True)
for line in sys.stdin:
    data = open(line.split("\t")[0], "rb").read()
    if data == b"crash":
        os.abort()
    if data == b"exit":
        sys.exit(3)
    if data == b"hang":
        time.sleep(60)
    print({b"boom": "other ValueError: boom", b"bad": "clean"}.get(data, "read"), flush=True)
"""


def _args(tmp_path, **kw):
    return argparse.Namespace(workers=2, timeout=2.0, keep=str(tmp_path / "keep"), seed=1, course=0, other=0, **kw)


@pytest.mark.slow
def test_the_supervisor_counts_crashes_hangs_and_other_exceptions(tmp_path):
    data = [b"ok", b"crash", b"bad", b"hang", b"boom", b"ok", b"exit", b"ok", b"bad"]
    cases = [(("course" if k % 2 else "other", k, "angle"), d) for k, d in enumerate(data)]
    lines = []
    counts = fuzz.run(_args(tmp_path), command=[sys.executable, "-c", FAKE], cases=cases, log=lines.append)
    total = counts["course"] + counts["other"]
    assert total == {"read": 3, "clean": 2, "other": 1, "crash": 2, "hang": 1}
    assert not fuzz.report(counts, log=lines.append)
    kept = sorted(p.name for p in (tmp_path / "keep").iterdir())
    assert kept == ["course-1.bin", "course-3.bin", "other-4.bin", "other-6.bin"]
    assert (tmp_path / "keep" / "course-1.bin").read_bytes() == b"crash"


@pytest.mark.slow
def test_the_real_worker_reads_and_refuses_cleanly(tmp_path, teapot_path):
    cases = [(("course", 0, "max"), teapot_path.read_bytes()), (("course", 1, "area"), b"3 x\n"),
             (("other", 2, "angle"), b"ply\nformat ascii 1.0\nelement vertex -4\nend_header\n")]
    counts = fuzz.run(_args(tmp_path), cases=cases, log=lambda *a: None)
    assert counts["course"] == {"read": 1, "clean": 1} and counts["other"] == {"clean": 1}
    assert fuzz.report(counts, log=lambda *a: None)


def test_a_short_seeded_run_is_the_same_cases_every_time():
    a = [d for _, d in zip(range(60), fuzz.plan(argparse.Namespace(seed=4, course=50, other=10)))]
    b = [d for _, d in zip(range(60), fuzz.plan(argparse.Namespace(seed=4, course=50, other=10)))]
    assert a == b and len({x for _, x in a}) > 50
    assert sum(1 for (kind, _, _), _ in a if kind == "other") == 10
