"""The output kit: what -q and -v let through, the JSON envelope, progress only on a terminal."""
from __future__ import annotations

import argparse
import io
import json

import numpy as np
import pytest

from meshio_course.cli import output
from meshio_course.cli.output import Output, add_output_options, json_safe


class Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def _out(verbosity=0, json_mode=False, stderr=None):
    return Output("prog", verbosity, json_mode=json_mode, stdout=io.StringIO(), stderr=stderr or io.StringIO())


@pytest.mark.parametrize("verbosity, stdout, stderr", [
    (-1, "", ""),
    (0, "result\n", "prog: warning: careful\n"),
    (1, "result\n", "prog: warning: careful\nprog: detail\n"),
])
def test_quiet_and_verbose_mean_the_same_everywhere(verbosity, stdout, stderr):
    o = _out(verbosity)
    o.result("result")
    o.warn("careful")
    o.detail("detail")
    assert o.stdout.getvalue() == stdout and o.stderr.getvalue() == stderr


def test_the_options_parse_to_one_verbosity_and_exclude_each_other():
    p = argparse.ArgumentParser()
    add_output_options(p, json_help="json")
    assert p.parse_args(["-q"]).verbosity == -1
    assert p.parse_args(["--verbose"]).verbosity == 1
    assert p.parse_args([]).verbosity == 0 and p.parse_args(["--json"]).json
    with pytest.raises(SystemExit):
        p.parse_args(["-q", "-v"])


def test_json_is_one_strict_document_with_the_envelope_and_timings():
    o = _out(-1, json_mode=True)
    o.result("not with --json")
    with o.step("read"):
        pass
    o.json("info", {"a": np.float64(np.nan), "b": np.arange(3), "c": (1.5, np.inf)})
    doc = json.loads(o.stdout.getvalue())
    assert list(doc) == ["command", "schema_version", "a", "b", "c", "timings_s"]
    assert doc["command"] == "prog info" and doc["schema_version"] == output.SCHEMA_VERSION
    assert doc["a"] is None and doc["b"] == [0, 1, 2] and doc["c"] == [1.5, None]
    assert set(doc["timings_s"]) == {"read"}


def test_json_safe_keeps_plain_values():
    assert json_safe({"x": True, "y": None, "z": "s", 1: [np.int64(2)]}) == {"x": True, "y": None, "z": "s",
                                                                            "1": [2]}


def test_no_progress_bar_unless_stderr_is_a_terminal_and_not_quiet():
    for o in (_out(0), _out(-1, stderr=Terminal())):
        with o.progress("reading") as tick:
            assert tick is None


def test_a_progress_bar_on_a_terminal_once_the_work_lasts(monkeypatch):
    monkeypatch.setattr(output, "PROGRESS_DELAY_S", 0)
    term = Terminal()
    o = _out(0, stderr=term)
    with o.progress("reading big.course") as tick:
        assert tick is not None
        for done in range(0, 1_000_001, 250_000):
            tick(done, 1_000_000)
    text = term.getvalue()
    assert "reading big.course" in text and "0%|" in text and "/1.00M" in text
