"""The fuzz supervisor: `python -m tests.fuzz` (`make fuzz`).

Every case is read by `tests/fuzz/worker.py` in a child process (one per core, reused from
case to case); a child that dies (a signal, any exit) counts the case as a crash and one that
does not answer within `--timeout` seconds as a hang; either is restarted.  Prints the counts
of reads, clean errors, other exceptions, crashes and hangs, per kind (course format, other
formats), keeps every failing case under `--keep`, and exits 1 when any of the last three is
not zero.  Runs are reproducible: case k of a seed is always the same bytes.

    python -m tests.fuzz [--course 100000] [--other 10000] [--seed 11] [--workers N]
"""
from __future__ import annotations

import argparse
import os
import select
import subprocess
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

import numpy as np

from .cases import course_case, other_case, other_seeds

ROOT = Path(__file__).resolve().parents[2]
WEIGHTINGS = ("constant", "area", "angle", "max")
KINDS = ("read", "clean", "other", "crash", "hang")


class Worker:
    """One child process running the target, fed one path at a time."""

    def __init__(self, folder: str, number: int, command: list[str]):
        self.path = os.path.join(folder, f"case-{number}")
        self.command = command
        self.case = None
        self.started = 0.0
        self.spawn()

    def spawn(self):
        self.proc = subprocess.Popen(self.command, cwd=ROOT, stdin=subprocess.PIPE,
                                     stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, bufsize=0)
        line = self._line(600)
        if line != "ready":
            raise RuntimeError(f"the fuzz worker did not start: {line!r}")

    def _line(self, timeout: float) -> str | None:
        ready, _, _ = select.select([self.proc.stdout], [], [], timeout)
        if not ready:
            return None
        out = bytearray()
        while not out.endswith(b"\n"):
            chunk = self.proc.stdout.read(1)
            if not chunk:
                return ""
            out += chunk
        return out.decode().rstrip("\n")

    def give(self, case, data: bytes):
        with open(self.path, "wb") as f:
            f.write(data)
        self.case, self.started = case, time.monotonic()
        try:
            self.proc.stdin.write(f"{self.path}\t{case[2]}\n".encode())
        except BrokenPipeError:
            pass                       # it died already: collect() counts the crash

    def restart(self):
        self.proc.kill()
        self.proc.wait()
        self.spawn()


def plan(args):
    """The run's cases: the other formats spread evenly among the course ones."""
    rng = np.random.default_rng(args.seed)
    seeds = other_seeds() if args.other else []
    total = args.course + args.other
    others = set(np.linspace(0, total - 1, args.other).astype(int).tolist()) if args.other else set()
    for k in range(total):
        case_rng = np.random.default_rng([args.seed, k])
        kind = "other" if k in others else "course"
        data = other_case(case_rng, seeds) if kind == "other" else course_case(case_rng)
        yield (kind, k, WEIGHTINGS[int(rng.integers(0, 4))]), data


def run(args, command=None, cases=None, log=print) -> dict[str, Counter]:
    """Run the soak (the cases of `plan(args)`, or `cases`: ((kind, index, weighting), bytes)
    pairs, through `command`, the worker); returns {case kind: Counter of outcomes}."""
    command = command or [sys.executable, "-m", "tests.fuzz.worker"]
    keep = Path(args.keep)
    counts = {"course": Counter(), "other": Counter()}
    shm = "/dev/shm" if os.path.isdir("/dev/shm") else None
    with tempfile.TemporaryDirectory(dir=shm) as folder:
        workers = [Worker(folder, i, command) for i in range(args.workers)]
        cases = iter(plan(args) if cases is None else cases)
        busy: list[Worker] = []
        idle = list(workers)
        exhausted = False
        t0 = time.monotonic()
        while True:
            while idle and not exhausted:
                nxt = next(cases, None)
                if nxt is None:
                    exhausted = True
                    break
                w = idle.pop()
                w.give(*nxt)
                busy.append(w)
            if not busy:
                break
            ready, _, _ = select.select([w.proc.stdout for w in busy], [], [], 0.05)
            now = time.monotonic()
            for w in list(busy):
                outcome = None
                if w.proc.stdout in ready:
                    line = w._line(0)
                    if line:
                        outcome = line
                    elif line == "":
                        code = w.proc.wait()
                        outcome = f"crash exit {code}"
                elif now - w.started > args.timeout:
                    outcome = f"hang over {args.timeout:g} s"
                if outcome is None:
                    continue
                kind, k, _ = w.case
                head = outcome.split()[0]
                counts[kind][head] += 1
                if head not in ("read", "clean"):
                    keep.mkdir(parents=True, exist_ok=True)
                    saved = keep / f"{kind}-{k}.bin"
                    with open(w.path, "rb") as src, open(saved, "wb") as dst:
                        dst.write(src.read())
                    log(f"case {k} ({kind}, {w.case[2]}): {outcome} -> {saved}")
                if head in ("crash", "hang"):
                    w.restart()
                busy.remove(w)
                idle.append(w)
            done = sum(sum(c.values()) for c in counts.values())
            if done and done % 20000 == 0 and not busy:
                log(f"  {done} cases, {time.monotonic() - t0:.0f} s")
        for w in workers:
            w.proc.stdin.close()
            w.proc.wait(timeout=30)
        log(f"{sum(sum(c.values()) for c in counts.values())} cases in {time.monotonic() - t0:.0f} s "
            f"with {args.workers} workers")
    return counts


def report(counts, log=print) -> bool:
    """Print the counts; True when nothing but reads and clean errors happened."""
    ok = True
    for kind, c in counts.items():
        log(f"{kind:>6}: " + ", ".join(f"{c[k]} {name}" for k, name in
                                       zip(KINDS, ("reads", "clean errors", "other exceptions",
                                                   "crashes", "hangs"))))
        ok = ok and not (c["other"] or c["crash"] or c["hang"])
    return ok


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m tests.fuzz", description=__doc__.splitlines()[0])
    ap.add_argument("--course", type=int, default=100_000, help="course-format cases (default 100000)")
    ap.add_argument("--other", type=int, default=10_000, help="other-format cases (default 10000)")
    ap.add_argument("--seed", type=int, default=11)
    ap.add_argument("--workers", type=int, default=max(1, os.cpu_count() or 1))
    ap.add_argument("--timeout", type=float, default=20.0, help="seconds before a case is a hang")
    ap.add_argument("--keep", default="build/fuzz", help="folder for the failing cases")
    args = ap.parse_args(argv)
    return 0 if report(run(args)) else 1
