"""The commands' help: `shading-lab --help` shows the subcommands in its usage, `render --help` shows
the choices of every option that has them (from the declarations in core/options.py), no help names
a path of the repository, and `--help-topic` prints a page installed with the program."""
from __future__ import annotations

import re

import pytest

from shading_lab.cli import main as entry
from shading_lab.cli import render as render_command
from shading_lab.cli import window
from shading_lab.core.options import LIGHT_OPTIONS, STATE_OPTIONS
from shading_lab.docs import FOLDER
from shading_lab.render.tessellation import LADDERS


def _help(argv, capsys) -> str:
    try:
        code = entry.main(argv)
    except SystemExit as e:
        code = e.code
    out = capsys.readouterr().out
    assert code == 0
    return out


def test_the_usage_of_shading_lab_shows_each_subcommand(capsys):
    out = _help(["--help"], capsys)
    usage = out.split("\n\n")[0]
    assert set(window.SUBCOMMANDS) == set(entry.COMMANDS)
    for name in entry.COMMANDS:
        assert re.search(rf"^\s+shading-lab {name} ", usage, re.M), usage


def test_render_help_shows_every_declared_choice(capsys):
    out = " ".join(_help(["render", "--help"], capsys).split())
    declared = {**STATE_OPTIONS, **{n: LIGHT_OPTIONS[f] for n, f in (("light_positional", "positional"),)}}
    with_choices = {n: o for n, o in declared.items() if o.kind in ("choice", "flag")}
    assert {"interpolation", "normals_source", "terms", "camera", "specular"} <= set(with_choices)
    for name, o in with_choices.items():
        words = ["true", "false"] if o.kind == "flag" else [str(c) for c in o.choices]
        flag = "--" + name.replace("_", "-")
        assert f"[{flag} {{{','.join(words)}}}]" in out, name
    assert "[--surface {" + ",".join(sorted(LADDERS)) + "}]" in out


@pytest.mark.parametrize("argv", [["--help"], ["render", "--help"], ["paraview", "--help"]])
def test_no_help_names_a_path_of_the_repository(argv, capsys):
    out = _help(argv, capsys)
    assert not re.search(r"\b(docs|app|core|render|tests)/|\.md\b|\.py\b", out), out


@pytest.mark.parametrize("argv", [["render", "--help-topic", "lod"], ["--help-topic", "lod"]])
def test_help_topic_prints_the_installed_page(argv, capsys):
    assert _help(argv, capsys) == (FOLDER / "lod.md").read_text(encoding="utf-8")


def test_the_level_help_points_to_the_topic(capsys):
    assert "--help-topic lod" in " ".join(_help(["render", "--help"], capsys).split())


def test_an_unknown_topic_is_a_one_line_error(capsys):
    assert render_command.main(["--help-topic", "nothing"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--help-topic" in err and "lod" in err
