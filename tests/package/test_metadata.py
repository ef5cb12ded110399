"""The package's metadata: classifiers that say what is tested, and a description that reads the
same where it is shown outside the repository (no link or picture into the source tree)."""
from __future__ import annotations

import re
import sys
from pathlib import Path

import pytest

tomllib = pytest.importorskip("tomllib")
ROOT = Path(__file__).resolve().parents[2]
PROJECT = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))["project"]


def test_the_classifiers_name_the_python_the_suite_runs_on_and_the_typing():
    classifiers = PROJECT["classifiers"]
    assert f"Programming Language :: Python :: {sys.version_info.major}.{sys.version_info.minor}" in classifiers
    for wanted in ("Typing :: Typed", "Operating System :: POSIX :: Linux"):
        assert wanted in classifiers
    assert any(c.startswith("Development Status :: ") for c in classifiers)
    assert (ROOT / "meshio_course" / "py.typed").exists() and (ROOT / "app" / "py.typed").exists()


def test_the_long_description_has_no_link_or_picture_into_the_source_tree():
    readme = PROJECT["readme"]
    text = (ROOT / readme["file"]).read_text(encoding="utf-8")
    assert readme["content-type"] == "text/markdown"
    targets = re.findall(r"\]\(([^)\s]+)\)", text) + re.findall(r"<img[^>]+src=\"([^\"]+)\"", text)
    relative = [t for t in targets if not re.match(r"[a-z]+://", t)]
    assert relative == [], relative
