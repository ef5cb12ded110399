"""What a command prints, the same way in every command: `-q`/`-v`, `--json`, progress, timings.

A command adds the options and makes one `Output` from what was parsed:

    add_output_options(parser)                     # -q/--quiet, -v/--verbose, --json
    ...
    out = Output.from_args(args, prog="course-mesh")
    with out.step("read"), out.progress("reading " + path) as tick:
        mesh = load_any(path, progress=tick)       # tick(done, total), or None: no bar
    out.result(f"{path}: {mesh.n_points} points")  # the text result, on stdout
    out.warn("faces wound against normals")        # stderr, one line, `PROG: warning: ...`
    out.detail("format: ply")                      # stderr, with -v only
    out.json("info", {"file": path, ...})          # the --json document, on stdout

The meaning, the same in every command (docs/command_line.md):
* stdout carries the result: the text a command prints, or with `--json` one JSON document
  (and then nothing else on stdout);
* `-q` prints no result text, no warning, no progress: only errors, on stderr; the exit status
  says the outcome (a `--json` document is still printed: it was asked for);
* `-v` adds details on stderr: what was recognised, each step and its time;
* progress bars (tqdm) appear on stderr only when stderr is a terminal, not with `-q`, and only
  for work that lasts longer than `PROGRESS_DELAY_S`.

Every `--json` document is one object with `"command"` (e.g. `"course-mesh info"`) and
`"schema_version"` first, then the command's own fields (documented per command), and
`"timings_s"` (each step's wall time) where the command timed steps.  Numbers that are not
finite are written as null: the document is always strict JSON.
"""
from __future__ import annotations

import argparse
import contextlib
import json
import math
import sys
import time
from collections.abc import Callable, Iterator, Mapping
from typing import Any, TextIO

__all__ = ["Output", "add_output_options", "json_safe", "SCHEMA_VERSION", "PROGRESS_DELAY_S"]

SCHEMA_VERSION = 1
PROGRESS_DELAY_S = 0.5          # a bar appears only once the work has lasted this long

Tick = Callable[[int, int], None]


def add_output_options(parser: argparse.ArgumentParser, json_help: str | None = None) -> None:
    """Add `-q/--quiet` and `-v/--verbose` (exclusive) and, when `json_help` is given, `--json`."""
    group = parser.add_mutually_exclusive_group()
    group.add_argument("-q", "--quiet", dest="verbosity", action="store_const", const=-1, default=0,
                       help="print only errors; the exit status says the outcome")
    group.add_argument("-v", "--verbose", dest="verbosity", action="store_const", const=1,
                       help="also print each step and its time on stderr")
    if json_help is not None:
        parser.add_argument("--json", action="store_true", help=json_help)


def json_safe(value: Any) -> Any:
    """`value` with NumPy scalars and arrays as Python numbers and lists, tuples as lists, and
    numbers that are not finite as None."""
    if isinstance(value, Mapping):
        return {str(k): json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_safe(v) for v in value]
    if hasattr(value, "tolist") and callable(value.tolist):      # a NumPy array or scalar
        return json_safe(value.tolist())
    if isinstance(value, bool) or value is None or isinstance(value, (int, str)):
        return value
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    return str(value)


class Output:
    """Where a command's lines go, by the meaning of `-q` and `-v` (see the module's docstring)."""

    def __init__(self, prog: str, verbosity: int = 0, *, json_mode: bool = False,
                 stdout: TextIO | None = None, stderr: TextIO | None = None) -> None:
        self.prog = prog
        self.verbosity = verbosity
        self.json_mode = json_mode
        self._stdout = stdout
        self._stderr = stderr
        self.timings: dict[str, float] = {}

    @classmethod
    def from_args(cls, args: argparse.Namespace, prog: str, **kwargs: Any) -> Output:
        """An Output for parsed options that `add_output_options` added."""
        return cls(prog, getattr(args, "verbosity", 0), json_mode=bool(getattr(args, "json", False)), **kwargs)

    @property
    def stdout(self) -> TextIO:
        return self._stdout if self._stdout is not None else sys.stdout

    @property
    def stderr(self) -> TextIO:
        return self._stderr if self._stderr is not None else sys.stderr

    @property
    def quiet(self) -> bool:
        return self.verbosity < 0

    @property
    def verbose(self) -> bool:
        return self.verbosity > 0

    def result(self, line: str = "") -> None:
        """A line of the text result (stdout); not with -q, nor with --json."""
        if not self.quiet and not self.json_mode:
            print(line, file=self.stdout)

    def warn(self, message: str) -> None:
        """`PROG: warning: message` on stderr; not with -q."""
        if not self.quiet:
            print(f"{self.prog}: warning: {message}", file=self.stderr)

    def detail(self, message: str) -> None:
        """`PROG: message` on stderr, with -v only."""
        if self.verbose:
            print(f"{self.prog}: {message}", file=self.stderr)

    def json(self, command: str, fields: Mapping[str, Any]) -> None:
        """The command's one JSON document on stdout: command, schema_version, `fields`, and
        the timed steps."""
        doc: dict[str, Any] = {"command": f"{self.prog} {command}".strip(), "schema_version": SCHEMA_VERSION}
        doc.update(fields)
        if self.timings and "timings_s" not in doc:
            doc["timings_s"] = {k: round(v, 6) for k, v in self.timings.items()}
        print(json.dumps(json_safe(doc), indent=2, allow_nan=False), file=self.stdout)

    @contextlib.contextmanager
    def step(self, name: str) -> Iterator[None]:
        """Time a step: kept in `timings` (the JSON document's timings_s), told with -v."""
        t0 = time.perf_counter()
        yield
        self.timings[name] = self.timings.get(name, 0.0) + time.perf_counter() - t0
        self.detail(f"{name}: {self.timings[name]:.3f} s")

    @property
    def shows_progress(self) -> bool:
        """Progress bars: when stderr is a terminal and not -q."""
        if self.quiet:
            return False
        try:
            return self.stderr.isatty()
        except (AttributeError, ValueError):
            return False

    @contextlib.contextmanager
    def progress(self, description: str, unit: str = "B") -> Iterator[Tick | None]:
        """A tick(done, total) callback that draws a bar on stderr, or None where no bar is shown
        (a reader given None skips its progress calls).  unit "B" shows bytes (kB, MB)."""
        if not self.shows_progress:
            yield None
            return
        from tqdm import tqdm  # only for a terminal: not loaded by a script or a pipe
        bar = tqdm(desc=description, unit=unit, unit_scale=unit == "B", file=self.stderr, leave=False,
                   delay=PROGRESS_DELAY_S, dynamic_ncols=True)

        def tick(done: int, total: int) -> None:
            if bar.total != total:
                bar.total = total
                bar.refresh()
            bar.update(done - bar.n)

        try:
            yield tick
        finally:
            bar.close()
