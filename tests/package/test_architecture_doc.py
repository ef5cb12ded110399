"""docs/architecture.md names the file of every module, and every file it names exists.

A row of its tables names a module by its path from the top of the tree (`app/core/state.py`),
or by its name relative to the folder of the path before it in the same row
(`meshio_course/formats/ply.py`, `stl.py`; `meshio_course/paraview/algorithm.py`,
`plugin/CourseFormat.py`), or after the folder itself (`meshio_course/cli/` (`main.py`, ...)).
"""
from __future__ import annotations

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
DOC = ROOT / "docs" / "architecture.md"
PATH = re.compile(r"((?:app|meshio_course|tests|benchmarks|tools)/[\w/]*?)(\w+\.py)?")
BARE = re.compile(r"[\w/]+\.py")


def named_files(text: str) -> set[str]:
    """The files `text` names, as paths from the top of the tree."""
    out = set()
    for line in text.splitlines():
        folder = None
        for m in re.finditer(r"`([^`]+)`", line):
            token = m.group(1)
            full = PATH.fullmatch(token)
            if full:
                folder = full.group(1) if full.group(1).endswith("/") else full.group(1) + "/"
                if full.group(2):
                    out.add(full.group(1) + full.group(2))
            elif BARE.fullmatch(token) and folder:
                out.add(folder + token)
    return out


def _modules() -> set[str]:
    return {str(p.relative_to(ROOT)) for folder in ("app", "meshio_course") for p in (ROOT / folder).rglob("*.py")
            if p.name not in ("__init__.py", "__main__.py") and "__pycache__" not in p.parts}


def test_the_reader_of_the_doc_resolves_bare_names_by_their_row():
    text = "| a | `meshio_course/formats/ply.py`, `stl.py` |\n| b | `app/qt/` (`x.py`) |\n| c | `y.py` |\n"
    assert named_files(text) == {"meshio_course/formats/ply.py", "meshio_course/formats/stl.py", "app/qt/x.py"}


def test_every_module_is_named_in_the_architecture_doc():
    missing = sorted(_modules() - named_files(DOC.read_text(encoding="utf-8")))
    assert not missing, f"docs/architecture.md does not name: {missing}"


def test_every_file_the_doc_names_exists():
    gone = sorted(p for p in named_files(DOC.read_text(encoding="utf-8")) if not (ROOT / p).exists())
    assert not gone, f"docs/architecture.md names files that do not exist: {gone}"


def test_every_file_the_other_pages_name_exists():
    """The user pages and the README name files by their path from the top of the tree; each one
    must exist (a moved module leaves no stale path behind)."""
    pages = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
    gone = sorted({f"{page.name}: {p}" for page in pages
                   for p in named_files(page.read_text(encoding="utf-8")) if not (ROOT / p).exists()})
    assert not gone, f"pages name files that do not exist: {gone}"
