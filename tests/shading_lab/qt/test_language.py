"""The window in English and Korean (language.py): no English left on a Korean window, the switch
in View > Language (live, remembered), the system locale, and a font with Hangul."""
from __future__ import annotations

import os
import re
import subprocess
import sys

import pytest
from PySide6 import QtCore, QtGui, QtWidgets

from shading_lab.qt import language

# Latin words a Korean window keeps: the course's letters and names (ka, kd, ks, La, Ld, Ls,
# shininess, att, spot, max and theta as the formulas write them), people's names the lecture
# uses, units, file formats, the program's and its parts' names, key names, and "English", the
# language menu's entry that names English in its own language
ALLOWED = {
    "ka", "kd", "ks", "Ka", "Kd", "Ks", "La", "Ld", "Ls", "shininess", "att", "spot", "max", "theta",
    "Phong", "Blinn", "Gouraud", "Bezier", "Newell", "Max",
    "RGB", "HW", "ms", "LOD", "JSON", "PNG", "JPEG", "TIFF", "PLY", "STL", "OBJ", "VTK", "VTP", "PolyData",
    "Wavefront", "Shading", "Lab", "Python", "Qt", "PySide6", "OpenGL", "MIT", "ParaView", "Jupyter",
    "Ctrl", "Shift", "Alt", "Del", "Esc", "English",
}
_TAGS = re.compile(r"<[^>]+>|&#\d+;")
_NOT_WORDS = re.compile(r"shading-lab [^()]*|\d+x\d+|#[0-9a-fA-F]{6}\b|\S*[/\\]\S*|[\w-]+\.\w+|\*\.\w+|\bF\d+\b")


def latin_words(text: str) -> list[str]:
    """The Latin words of `text` that are not allowed on a Korean window (single letters are the
    course's vectors and axes: p, n, l, v, r, h, q, c, s, x, y, z)."""
    words = re.findall(r"[A-Za-z][A-Za-z0-9]*", _NOT_WORDS.sub(" ", _TAGS.sub(" ", text)))
    return [w for w in words if len(w) > 1 and w not in ALLOWED]


def untranslated(texts: list[tuple[str, str]]) -> list[str]:
    return [f"{where}: {text!r} ({', '.join(latin_words(text))})" for where, text in texts if latin_words(text)]


def test_the_checker_finds_english():
    assert latin_words("조명 (Phong), ka 0.1, teapot.obj, /tmp/x y, #aabbcc, F5, Ctrl+Z") == []
    assert latin_words("재질 colour") == ["colour"]
    assert latin_words("<b>Lighting</b>") == ["Lighting"]


@pytest.fixture
def english():
    yield
    language.set_language("en")


def make_window(qtbot, path, tmp_path, code: str | None):
    from shading_lab.qt.settings import AppSettings
    from shading_lab.qt.window import MainWindow
    settings = AppSettings(tmp_path / "window.ini")
    if code is not None:
        settings.set_language(code)
    w = MainWindow(path, settings=settings, restore_state=False)
    w.resize(1000, 640)
    qtbot.addWidget(w)
    w.show()
    qtbot.waitExposed(w)
    return w


def steady_texts(win) -> list[tuple[str, str]]:
    """The window's texts less the last frame's time, which changes with every frame."""
    return [(w, t) for w, t in language.visible_texts(win) if not re.fullmatch(r"\d+ ms( LOD)?", t)]


def status(win) -> str:
    return win.statusBar().currentMessage()


def test_no_visible_text_is_left_in_english_on_the_korean_window(qtbot, teapot_path, tmp_path, english):
    win = make_window(qtbot, teapot_path, tmp_path, "ko")
    assert language.current_language() == "ko"
    seen: list[tuple[str, str]] = [("status", status(win))]
    try:
        # the menus, docks, labels, combos, lists and tooltips, as they start
        seen += language.visible_texts(win)
        # status messages the window and its docks give
        for act in (win.reset_to_defaults, win.fit_view, lambda: win._picked(None), win.toggle_docks,
                    win.toggle_docks, lambda: win.panel.apply_preset("metal"),
                    lambda: win.panel.overlay_boxes["error"].setChecked(True),
                    lambda: win.panel.save_state_file(str(tmp_path / "state.json")),
                    lambda: win.panel.load_state_file(str(tmp_path / "state.json")),
                    lambda: win.state.update(shininess=0.0), lambda: win.panel.sliders["ks"].spin.validate("7", 1),
                    lambda: win.panel.crease.fixup("500"), lambda: win.panel.sliders["kd"].spin.fixup("1..2"),
                    lambda: win.panel.sliders["kd"].spin.validate("1..2", 1)):
            act()
            seen.append(("status", status(win)))
        # the lights box: its list, and its refusal
        while win.panel.lights.add_light():
            pass
        seen += language.visible_texts(win.panel.lights)
        seen.append(("error", win.last_message.text()))
        win.last_message.close()
        # a file that cannot be opened: the lead line, and where and what, in Korean; the reader's
        # own line (what course-mesh prints) is the detail, behind the box's Show Details button
        bad = tmp_path / "bad.obj"
        bad.write_text("3 1\n0 0 0\n1 0 0\n0 1 zero\n0 1 2\n")
        assert not win.open_path(bad)
        box = win.last_message
        assert box.text() == "파일을 열 수 없습니다: bad.obj"
        assert box.informativeText() == "4행 5열: 여기에 숫자가 있어야 합니다."
        assert box.detailedText() == f"{bad}:4:5: coordinate z of vertex 2: expected a number, found 'zero'"
        seen += [("error", box.text()), ("error", box.informativeText()), ("status", status(win))]
        seen += language.visible_texts(box)
        box.close()
        # the exact surfaces (a fixed level) and the picked point's readout
        win.surface.detail.setCurrentIndex(1)
        assert win.surface.apply()
        seen += [("surface", win.surface.info.text()), ("status", status(win)), ("title", win.windowTitle())]
        seen += language.visible_texts(win.surface)
        assert win.view.pick(win.view.width() / 2, win.view.height() / 2) is not None
        seen += language.visible_texts(win.readout)
        # the dialogs: About (less its renderer string, which is the driver's), keys, pages, export, files
        about = win.show_about()
        renderer = language.tr("help", "unknown") if "OpenGL:" not in about.text() else \
            about.text().split("OpenGL:", 1)[1].strip()
        seen += [(w, t.replace(renderer, "")) for w, t in language.visible_texts(about)]
        about.close()
        for dialog in (win.show_shortcuts(), win.show_docs(), win.export_dialog_open(), win.open_dialog(),
                       win.panel.load_state_dialog()):
            seen += language.visible_texts(dialog)
            dialog.close()
    finally:
        win.close()
    assert len(seen) > 300, len(seen)
    # the status bar's label shows the message elided (cut mid-word) to fit: its whole text is checked
    missed = untranslated([(w, t) for w, t in seen if w != "QLabel status_message"])
    assert not missed, "English left on the Korean window:\n" + "\n".join(dict.fromkeys(missed))


def test_the_english_window_is_caught_by_the_same_check(qtbot, teapot_path, tmp_path, english):
    win = make_window(qtbot, teapot_path, tmp_path, "en")
    try:
        missed = untranslated(language.visible_texts(win))
    finally:
        win.close()
    assert len(missed) > 100, missed


def test_view_language_switches_live_and_is_remembered(qtbot, teapot_path, tmp_path, english):
    win = make_window(qtbot, teapot_path, tmp_path, "en")
    try:
        win.fit_view()               # a status message, in English
        before = steady_texts(win)
        message = status(win)
        assert win.language_actions["en"].isChecked()
        win.language_actions["ko"].trigger()
        qtbot.wait(10)
        assert language.current_language() == "ko" and win.language_actions["ko"].isChecked()
        assert win.panel.windowTitle() == "조명" and win.menuBar().actions()[0].text() == "파일(&F)"
        assert status(win) == "강의 카메라는 고정되어 있습니다. 시점을 움직이려면 궤도 카메라로 바꾸세요"
        assert win.statusBar().normals.text() == "법선: 파일"
        # VTK draws the light markers' label: from a font file with Hangul, else as q0 in every language
        markers = win.view.overlay.markers
        files = language.hangul_font_files()
        assert (markers.label, markers.font_file in files) == (("광원 {index}", True) if files else ("q{index}", False))
        if files:
            from shading_lab.render.light_markers import draws
            assert draws(markers.font_file, "광원 0")
        if os.environ.get("CI"):
            assert files, "no font file with Hangul: make sysdeps installs fonts-nanum"
        missed = untranslated(language.visible_texts(win))
        assert not missed, "\n".join(missed)
        assert win.settings.language() == "ko"
        win.language_actions["en"].trigger()
        qtbot.wait(10)
        assert steady_texts(win) == before
        assert (markers.label, markers.font_file) == ("light {index}", None)
        assert status(win) == message
    finally:
        win.close()
    # the next start is in the language chosen last
    again = make_window(qtbot, teapot_path, tmp_path, None)
    try:
        assert language.current_language() == "en"
        again.language_actions["ko"].trigger()
    finally:
        again.close()
    third = make_window(qtbot, teapot_path, tmp_path, None)
    try:
        assert language.current_language() == "ko" and third.panel.windowTitle() == "조명"
    finally:
        third.close()


@pytest.mark.parametrize(("env", "expected"), [
    ({"LC_ALL": "ko_KR.UTF-8"}, "ko"), ({"LANG": "ko_KR.UTF-8"}, "ko"),
    ({"LANG": "C", "LC_MESSAGES": "ko_KR.UTF-8"}, "ko"), ({"LANG": "en_GB.UTF-8"}, "en"),
    ({"LANG": "fr_FR.UTF-8"}, "en"), ({"LANG": "ko_KR.UTF-8", "LC_ALL": "C"}, "en")])
def test_the_language_follows_the_system_locale(env, expected):
    clean = {k: v for k, v in os.environ.items() if not k.startswith(("LC_", "LANG"))}
    code = ("from PySide6 import QtCore; app = QtCore.QCoreApplication([]); "
            "from shading_lab.qt.language import initial_language; print(initial_language(None))")
    r = subprocess.run([sys.executable, "-c", code], env={**clean, **env}, capture_output=True, text=True,
                       timeout=60)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == expected
    assert language.initial_language("en") == "en" and language.initial_language("xx") in language.LANGUAGES


KOREAN_NAME = "찻주전자_한글_파일.obj"


def test_a_font_with_hangul_draws_a_korean_file_name(qtbot, teapot_path, tmp_path, english):
    family = language.hangul_family()
    if family is None:
        if os.environ.get("CI"):
            pytest.fail("no font with Hangul: make sysdeps installs fonts-nanum")
        pytest.skip("no font with Hangul installed (make sysdeps installs fonts-nanum)")
    raw = QtGui.QRawFont.fromFont(QtGui.QFont(family))
    assert all(raw.supportsCharacter(ord(ch)) for ch in KOREAN_NAME), family
    # and a file of such a font, for the text VTK draws (the light markers' label)
    files = language.hangul_font_files()
    assert files and all(QtGui.QRawFont(f, 12).supportsCharacter(ord("광")) for f in files), files
    app = QtWidgets.QApplication.instance()
    latin = app.font().families()[0] if app.font().families() else app.font().family()
    path = tmp_path / KOREAN_NAME
    with open(teapot_path, "rb") as f:
        path.write_bytes(f.read())
    win = make_window(qtbot, path, tmp_path, "ko")
    try:
        assert KOREAN_NAME in win.windowTitle() and KOREAN_NAME in status(win)
        font = win.statusBar().message_label.font()
        assert family in font.families() and font.families()[0] == latin     # Latin text keeps its font
        metrics = QtGui.QFontMetrics(font)
        assert all(metrics.inFontUcs4(ord(ch)) for ch in KOREAN_NAME)
    finally:
        win.close()


def test_an_unknown_language_is_refused_and_english_needs_no_file(qtbot, english):
    assert not language.set_language("xx")
    assert language.set_language("en") and language.current_language() == "en"
    assert QtCore.QCoreApplication.translate("menus", "&File") == "&File"


def test_the_settings_notices_are_shown_in_korean(qtbot, teapot_path, tmp_path, english):
    from shading_lab.qt.settings import AppSettings
    from shading_lab.qt.window import MainWindow
    settings = AppSettings(tmp_path / "window.ini")
    settings.set_language("ko")
    settings._qs.setValue("view/orbit_eye", "not a vector")
    settings.sync()
    win = MainWindow(teapot_path, settings=AppSettings(tmp_path / "window.ini"), restore_state=False)
    qtbot.addWidget(win)
    try:
        assert "설정: view/orbit_eye가 잘못되어 궤도 카메라가 맞춘 시점에서 시작합니다" in win.notices
        assert not untranslated([("notice", n) for n in win.notices])
    finally:
        win.close()


@pytest.mark.parametrize("name", ["bad.obj", "nope.obj"])
def test_a_file_that_cannot_be_opened_is_said_in_english_and_again_after_a_switch(qtbot, teapot_path, tmp_path,
                                                                                 english, name):
    bad = tmp_path / name
    if name == "bad.obj":
        bad.write_text("3 1\n0 0 0\n1 0 0\n0 1 zero\n0 1 2\n")
    line = f"{bad}:4:5: coordinate z of vertex 2: expected a number, found 'zero'" if name == "bad.obj" \
        else f"{bad}: no such file"
    win = make_window(qtbot, teapot_path, tmp_path, "en")
    try:
        assert not win.open_path(bad)
        box = win.last_message
        # in English the reader's own line is what the box says under its lead: no detail to show
        assert (box.text(), box.informativeText(), box.detailedText()) == (f"Could not open {name}", line, "")
        assert status(win) == f"Could not open {name} - {line}"
        box.close()
        win.language_actions["ko"].trigger()
        qtbot.wait(10)
        said = "4행 5열: 여기에 숫자가 있어야 합니다." if name == "bad.obj" else "그런 파일이 없습니다."
        assert status(win) == f"파일을 열 수 없습니다: {name} - {said}"
        win.language_actions["en"].trigger()
        qtbot.wait(10)
        assert status(win) == f"Could not open {name} - {line}"
    finally:
        win.close()


def test_every_kind_of_bad_file_is_said_in_korean_from_the_reader_and_the_loader(qtbot, teapot_path, tmp_path,
                                                                               english):
    from meshio_course import errors
    from shading_lab.qt.file_errors import KIND_TEXTS
    from tests.meshio_course.test_errors import REFUSALS
    assert set(KIND_TEXTS) >= set(errors.KINDS)
    win = make_window(qtbot, teapot_path, tmp_path, "ko")
    said: dict[str, str] = {}
    try:
        for k, (name, content, kind) in enumerate(REFUSALS):
            path = tmp_path / f"{k}-{name}"
            path.write_bytes(content)
            if k % 2:                             # every other one through the background loader
                win.loader.threshold_bytes = 0
                with qtbot.waitSignal(win.loader.failed, timeout=60000):
                    win.open_path(path)
            else:
                win.loader.threshold_bytes = 1 << 30
                assert not win.open_path(path)
            box = win.last_message
            assert box.text() == f"파일을 열 수 없습니다: {path.name}"
            assert box.detailedText().startswith(str(path)) and "\n" not in box.detailedText()
            said[kind] = box.informativeText().split(": ", 1)[-1]
            missed = untranslated([("error", box.informativeText()), ("status", status(win))])
            assert not missed, missed
            box.close()
        assert not win.open_path(tmp_path)
        said["folder"] = win.last_message.informativeText()
        assert said["folder"] == "메시 파일이 아니라 폴더입니다."
        assert said["number"] == "여기에 숫자가 있어야 합니다." and said["invalid"] == "올바른 STL 파일이 아닙니다."
        assert len(set(said.values())) == len(said)        # each kind in words of its own
    finally:
        win.close()


def test_the_korean_help_says_its_pages_are_english_and_its_key_table_is_korean(qtbot, teapot_path, tmp_path,
                                                                               english):
    win = make_window(qtbot, teapot_path, tmp_path, "ko")
    try:
        docs = win.show_docs()
        assert docs.note.isVisibleTo(docs) and docs.note.text().startswith("이 설명서 페이지는 영어로만")
        docs.close()
        keys = win.show_shortcuts()
        cells = [keys.table.item(r, c).text() for r in range(keys.table.rowCount()) for c in range(2)]
        assert "실행 취소" in cells and "왼쪽 클릭" in cells, cells
        assert not untranslated([("keys", t) for t in cells])
        keys.close()
        win.language_actions["en"].trigger()
        qtbot.wait(10)
        docs = win.show_docs()
        assert not docs.note.isVisibleTo(docs)
        docs.close()
    finally:
        win.close()
