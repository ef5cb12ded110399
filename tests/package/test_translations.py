"""The Korean translation files (tools/translations.py): every text the window shows has a finished
translation, keeps its `{fields}` and the course's letters, and the shipped `.qm` is lrelease's
output of the `.ts`."""
from __future__ import annotations

import re

from tools import translations


def test_the_translation_files_are_in_step_with_the_window():
    assert translations.problems() == []


def test_the_texts_are_found_in_the_source_and_the_declarations():
    found = set(translations.messages())
    assert ("menus", "&File") in found and ("LightingPanel", "Colours") in found   # tr(...)
    assert ("PointReadout", "its ambient") in found                                         # mark(...)
    assert ("options", "crease angle") in found and ("options", "Gouraud (per vertex)") in found
    assert ("presets", "matte clay") in found


def test_each_translation_keeps_the_fields_and_the_course_terms():
    fields = re.compile(r"\{[^}]*\}")
    terms = re.compile(r"(?<![A-Za-z])(ka|kd|ks|La|Ld|Ls|Ka|Kd|Ks)(?![A-Za-z])")
    for (context, source), (text, finished) in translations.read_ts().items():
        assert finished, (context, source)
        assert sorted(fields.findall(text)) == sorted(fields.findall(source)), (context, source, text)
        assert sorted(terms.findall(text)) == sorted(terms.findall(source)), (context, source, text)
        assert re.search(r"[\uac00-\ud7a3]", text) or not re.search(r"[a-z]{4,}", fields.sub("", source)) \
            or source in ("Shading Lab", "ParaView", "att, spot") or (context, text) == ("SceneView", "q{index}") \
            or source.startswith(("Phong:", "Blinn-Phong:")), (context, source, text)


def test_a_missing_translation_is_reported(tmp_path, monkeypatch):
    ts = tmp_path / "x.ts"
    ts.write_text(translations.ts_text([("menus", "&File"), ("menus", "&Edit")],
                                       {("menus", "&File"): ("파일(&F)", True)}), encoding="utf-8")
    known = translations.read_ts(ts)
    assert known[("menus", "&File")] == ("파일(&F)", True) and known[("menus", "&Edit")] == ("", False)
    monkeypatch.setattr(translations, "TS", ts)
    monkeypatch.setattr(translations, "QM", tmp_path / "x.qm")
    found = translations.problems()
    assert any("[menus] '&Edit'" in p for p in found)
    assert any("is not what lrelease makes" in p for p in found)
