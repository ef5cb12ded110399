"""What Help > Documentation shows (`shading_lab.docs`, `shading_lab.qt.help`): every user page under
docs/, each link and picture of them inside docs/, and no measurement log."""
from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

from shading_lab.docs import FOLDER, PAGES

LINK = re.compile(r"\]\(([^)\s]+)\)")


def local_targets(page: Path) -> list[str]:
    """The files a Markdown page links to or shows by a relative path (anchors dropped)."""
    return [t.split("#")[0] for t in LINK.findall(page.read_text(encoding="utf-8"))
            if not re.match(r"[a-z]+:", t) and not t.startswith("#")]


def test_help_shows_every_page_under_docs():
    assert set(PAGES) == {p.name for p in FOLDER.glob("*.md")}


def test_every_link_and_picture_of_a_page_is_shipped_with_it():
    missing = [(name, t) for name in PAGES for t in local_targets(FOLDER / name)
               if not (FOLDER / t).is_file() or (FOLDER / t).resolve().parent != FOLDER.resolve()]
    assert missing == []


def test_the_measurement_logs_are_not_among_the_pages():
    results = Path(__file__).resolve().parents[3] / "benchmarks" / "results"
    logs = {p.name for p in results.iterdir()}
    assert {"runs.md", "startup.md", "normals_speed_accuracy.md"} <= logs
    assert not logs & {p.name for p in FOLDER.iterdir()}


def test_the_docs_window_shows_every_page():
    code = ("from PySide6 import QtWidgets\n"
            "app = QtWidgets.QApplication([])\n"
            "from shading_lab.qt.help import DocsWindow\n"
            "w = DocsWindow()\n"
            "for i in range(w.pages.count()):\n"
            "    w.pages.setCurrentRow(i)\n"
            "    print(w.browser.source().fileName(), len(w.browser.toPlainText()))\n")
    r = subprocess.run([sys.executable, "-c", code], env=dict(os.environ, QT_QPA_PLATFORM="offscreen"),
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr[-2000:]
    shown = dict(line.split() for line in r.stdout.splitlines())
    assert list(shown) == list(PAGES) and all(int(n) > 1000 for n in shown.values()), shown
