"""`--help-topic NAME`: print one of the documentation pages installed with the program.

The pages are `shading_lab.docs` (the same ones the window's Help > Documentation shows), so
a help text can point to a topic that an installed user has, never to a path of the
repository.  A topic is a page's name without `.md` (`lod`, `lighting`, ...).
"""
from __future__ import annotations

import argparse
import sys
from typing import Any

from meshio_course.cli.args import quiet_broken_pipe

from ..docs import FOLDER, PAGES

__all__ = ["TOPICS", "topic_text", "add_help_topic"]

# topic -> its page's title, in reading order
TOPICS = {page.removesuffix(".md"): title for page, title in PAGES.items()}


def topic_text(name: str) -> str:
    """The text of the page of topic `name` (one of TOPICS)."""
    return (FOLDER / f"{name}.md").read_text(encoding="utf-8")


class _TopicAction(argparse.Action):
    """Print the topic and end, as --help does (before the required options are looked for)."""

    def __call__(self, parser: argparse.ArgumentParser, namespace: argparse.Namespace, values: Any,
                 option_string: str | None = None) -> None:
        text = topic_text(str(values))
        try:
            sys.stdout.write(text if text.endswith("\n") else text + "\n")
            sys.stdout.flush()
        except BrokenPipeError:       # `--help-topic lod | head`: the reader left
            quiet_broken_pipe()
        parser.exit(0)


def add_help_topic(parser: argparse.ArgumentParser) -> None:
    """Give `parser` the option `--help-topic NAME`."""
    parser.add_argument("--help-topic", metavar="TOPIC", choices=list(TOPICS), action=_TopicAction,
                        help="print a page of the documentation installed with the program and exit (the "
                             f"window's Help shows the same pages): one of {', '.join(TOPICS)}")
