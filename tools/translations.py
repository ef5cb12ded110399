"""The window's translation files: find every text it shows, keep the Korean `.ts` in step, build the `.qm`.

    python -m tools.translations          # update app/qt/i18n/shading_lab_ko.ts, then build the .qm
    python -m tools.translations --check  # exit 1 (and say what) when either is out of step

The texts are the string arguments of `tr(context, text)` and `mark(context, text)` in app/qt
(`language.py`), found in the source (`ast`), and the declared options' labels, tooltips,
choice labels and units (`core/options.py`, context "options"), the presets' names (context
"presets") and the documentation pages' titles (`docs.PAGES`, context "help"), which the window
translates from variables.  A text already in the `.ts` keeps its translation; a new one is added
unfinished; one the window no longer shows is dropped.
The `.qm` is what `pyside6-lrelease` (PySide6's own Qt tool) makes of the `.ts`; it is shipped
in the package, so that a build needs no Qt tool.
"""
from __future__ import annotations

import argparse
import ast
import os
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

from shading_lab.core.options import LIGHT_OPTIONS, STATE_OPTIONS
from shading_lab.core.state import PRESETS
from shading_lab.docs import PAGES
from shading_lab.qt.language import FOLDER

ROOT = Path(__file__).resolve().parent.parent
SOURCES = ROOT / "app" / "qt"
TS = FOLDER / "shading_lab_ko.ts"
QM = FOLDER / "shading_lab_ko.qm"

Message = tuple[str, str]          # (context, source text)


def _constant(node: ast.AST, names: dict[str, str]) -> str | None:
    if isinstance(node, ast.Constant) and isinstance(node.value, str):
        return node.value
    if isinstance(node, ast.Name):
        return names.get(node.id)
    return None


def source_messages(folder: Path = SOURCES) -> list[Message]:
    """(context, text) of every `tr` and `mark` call with literal arguments under `folder`."""
    out: list[Message] = []
    for path in sorted(folder.rglob("*.py")):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        names = {t.id: n.value.value for n in tree.body if isinstance(n, ast.Assign)
                 and isinstance(n.value, ast.Constant) and isinstance(n.value.value, str)
                 for t in n.targets if isinstance(t, ast.Name)}
        for node in ast.walk(tree):
            if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id in ("tr", "mark") \
                    and len(node.args) >= 2:
                context, text = _constant(node.args[0], names), _constant(node.args[1], names)
                if context is not None and text is not None and text:
                    out.append((context, text))
    return out


def option_messages() -> list[Message]:
    """The declared options' texts on screen (language.option_tip / option_label / combo_for), the
    presets' names and the documentation pages' titles: texts the window translates from variables."""
    out: list[Message] = []
    for option in [*STATE_OPTIONS.values(), *LIGHT_OPTIONS.values()]:
        if option.kind == "lights":
            continue
        label = option.label or option.name
        texts = [label, option.tooltip or f"{label}: {option.help}", option.unit]
        if option.kind == "choice" or option.choice_labels:
            texts += list(option.labels().values())
        out += [("options", t) for t in texts if t]
    return out + [("presets", name) for name in PRESETS] + [("help", title) for title in PAGES.values()]


def messages() -> list[Message]:
    """Every text the window can show, once each, in a stable order."""
    return sorted(dict.fromkeys(source_messages() + option_messages()))


def read_ts(path: Path | None = None) -> dict[Message, tuple[str, bool]]:
    """(context, source) -> (translation, finished) of a `.ts` file (default: TS; {} when there is none)."""
    path = path if path is not None else TS
    if not path.exists():
        return {}
    out = {}
    for ctx in ET.parse(path).getroot().iter("context"):
        name = ctx.findtext("name") or ""
        for m in ctx.iter("message"):
            t = m.find("translation")
            text = (t.text or "") if t is not None else ""
            finished = t is not None and t.get("type") not in ("unfinished", "obsolete", "vanished") and bool(text)
            out[(name, m.findtext("source") or "")] = (text, finished)
    return out


def ts_text(wanted: list[Message], known: dict[Message, tuple[str, bool]]) -> str:
    """The `.ts` file of `wanted`, each with its translation from `known` (else unfinished)."""
    root = ET.Element("TS", version="2.1", language="ko_KR", sourcelanguage="en")
    contexts: dict[str, ET.Element] = {}
    for context, source in wanted:
        if context not in contexts:
            contexts[context] = ET.SubElement(root, "context")
            ET.SubElement(contexts[context], "name").text = context
        m = ET.SubElement(contexts[context], "message")
        ET.SubElement(m, "source").text = source
        text, finished = known.get((context, source), ("", False))
        t = ET.SubElement(m, "translation")
        t.text = text
        if not finished:
            t.set("type", "unfinished")
    ET.indent(root)
    return '<?xml version="1.0" encoding="utf-8"?>\n<!DOCTYPE TS>\n' + ET.tostring(root, encoding="unicode") + "\n"


def lrelease() -> str:
    """PySide6's lrelease (installed with PySide6-Essentials)."""
    found = shutil.which("pyside6-lrelease", path=os.path.dirname(sys.executable) + os.pathsep
                         + os.environ.get("PATH", ""))
    if found is None:
        raise SystemExit("translations: pyside6-lrelease not found (it comes with PySide6: make venv)")
    return found


def build_qm(ts: Path, qm: Path) -> None:
    subprocess.run([lrelease(), "-silent", str(ts), "-qm", str(qm)], check=True)


def problems() -> list[str]:
    """What is out of step: texts missing from the `.ts` or unfinished, stale ones, a stale `.qm`."""
    known = read_ts()
    wanted = messages()
    out = [f"{TS.name}: no finished translation of [{c}] {s!r}" for c, s in wanted
           if not known.get((c, s), ("", False))[1]]
    # one translation of two texts in one context could not be told apart when the window is
    # switched back to English (language.retranslate)
    by_translation: dict[tuple[str, str], list[str]] = {}
    for (c, s), (text, _) in sorted(known.items()):
        by_translation.setdefault((c, text), []).append(s)
    out += [f"{TS.name}: [{c}] {sources!r} share the translation {text!r}" for (c, text), sources
            in by_translation.items() if len(sources) > 1 and text]
    stale = sorted(set(known) - set(wanted))
    out += [f"{TS.name}: [{c}] {s!r} is no longer shown (run python -m tools.translations)" for c, s in stale]
    if TS.exists():
        with tempfile.TemporaryDirectory() as tmp:
            fresh = Path(tmp) / QM.name
            build_qm(TS, fresh)
            if not QM.exists() or fresh.read_bytes() != QM.read_bytes():
                out.append(f"{QM.name} is not what lrelease makes of {TS.name} (run python -m tools.translations)")
    return out


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m tools.translations", description=__doc__.splitlines()[0])
    p.add_argument("--check", action="store_true", help="only say what is out of step (exit 1 if anything)")
    args = p.parse_args(argv)
    if args.check:
        found = problems()
        for line in found:
            print(line)
        return 1 if found else 0
    TS.parent.mkdir(parents=True, exist_ok=True)
    TS.write_text(ts_text(messages(), read_ts()), encoding="utf-8")
    build_qm(TS, QM)
    left = [line for line in problems() if "no finished translation" in line]
    print(f"wrote {TS.relative_to(ROOT)} and {QM.relative_to(ROOT)}; {len(left)} text(s) untranslated")
    return 0


if __name__ == "__main__":
    sys.exit(main())
