"""The window's languages (English, the source, and Korean), the font with Hangul, and switching live.

`tr(context, text, **args)` is every visible string of the window: Qt's translation of `text` in
`context` (`QCoreApplication.translate`, read from `i18n/shading_lab_ko.qm`), then
`str.format(**args)`.  It also remembers what it returned, so that `retranslate(root)` can put
every text on screen (titles, labels, buttons, menus, combo items, list and table items,
tooltips, spin-box affixes) into the language now installed, without each widget keeping its
own retranslation code: the window calls it from `changeEvent(LanguageChange)`.  An object with
a `retranslate()` method (the status bar, with its message elided to fit) is asked to redo its own.
`mark(context, text)` marks a text that `tr` gets later from a variable; `from_templates` puts a
message made elsewhere (a reader's note) into the language through its template.  The texts, and
how the `.ts` and `.qm` are kept in step, are in docs/window.md ("English and Korean").

`set_language(code)` installs the translators (ours and Qt's own `qtbase_ko.qm`, for the
standard buttons and dialogs); `initial_language(saved)` is the saved choice, else the system's
(`QLocale.system().uiLanguages()`: LANGUAGE, LC_ALL, LC_MESSAGES, LANG).  `use_hangul_font(app)` adds a family
with Hangul (`QFontDatabase`: the Korean writing system) after the application font's own, so
that Latin text keeps its font and Korean file names get glyphs instead of empty boxes;
`hangul_font_files()` are the files of such fonts (fontconfig's), for the text VTK draws itself.
"""
from __future__ import annotations

import functools
import os
import re
import shutil
import subprocess
import threading
from pathlib import Path
from typing import Any, Callable

from PySide6 import QtCore, QtGui, QtWidgets

__all__ = ["LANGUAGES", "FOLDER", "tr", "mark", "composed", "again", "from_templates", "option_tip",
           "option_label", "set_language", "current_language", "initial_language", "system_language",
           "hangul_family", "hangul_font_files", "use_hangul_font", "retranslate", "visible_texts"]

LANGUAGES = {"en": "English", "ko": "한국어"}     # each named in its own language (View > Language)
FOLDER = Path(__file__).resolve().parent / "i18n"
# families known to draw Hangul well on screen, tried first; any other Korean family does too
HANGUL_FAMILIES = ("NanumGothic", "Noto Sans CJK KR", "Noto Sans KR", "Malgun Gothic", "Apple SD Gothic Neo",
                   "UnDotum", "Baekmuk Gulim")
_SHOWN_LIMIT = 4000                  # how many returned texts `retranslate` can trace back

# a text returned -> {context: how to make it again}: one text may come from several contexts
# ("광원" is both the Lights box and the readout's light), and each makes its own English again
_shown: dict[str, dict[str, Callable[[], str]]] = {}
_lock = threading.Lock()
_translators: list[QtCore.QTranslator] = []
_language = "en"


def tr(context: str, text: str, /, **args: Any) -> str:
    """`text` in the installed language (`context`: the class or module that shows it), with
    `{name}` fields filled from `args`."""
    out = QtCore.QCoreApplication.translate(context, text)
    if args:
        out = out.format(**args)
    # made again with its arguments made again too (an argument may be a `tr` text itself)
    return _remember(out, context, lambda: tr(context, text, **{k: again(v) if isinstance(v, str) else v
                                                                 for k, v in args.items()}))


def _remember(out: str, context: str, make: Callable[[], str]) -> str:
    with _lock:                      # the loader's thread makes its progress labels too
        if out not in _shown:
            if len(_shown) >= _SHOWN_LIMIT:
                del _shown[next(iter(_shown))]
            _shown[out] = {}
        _shown[out].setdefault(context, make)
    return out


def composed(make: Callable[[], str]) -> str:
    """`make()`, a text made of several `tr` texts, remembered so that `retranslate` can make it again.
    `make` must read only values fixed when it was made (another window may show the same text)."""
    return _remember(make(), "", lambda: composed(make))


def mark(context: str, text: str) -> str:
    """`text` as it is: marks a text that `tr(context, ...)` is given later from a variable, for
    tools/translations.py to find."""
    return text


# two labels of Qt's own file dialog that its Korean translation (qtbase_ko.qm) lacks: ours has them
_QT_GAPS = (mark("QFileDialog", "&Look in:"), mark("QFileDialog", "Files of &type:"))


def from_templates(context: str, templates: tuple[str, ...], text: str) -> str:
    """`text`, a message made elsewhere (a reader's note, the detail's reason) from one of
    `templates` (`{name}` fields), in the installed language; else `text` as it is."""
    for template in templates:
        pattern = re.sub(r"\\\{(\w+)\\\}", r"(?P<\1>.+?)", re.escape(template))
        m = re.fullmatch(pattern, text)
        if m is not None:
            return tr(context, template, **m.groupdict())
    return text


def option_label(name: str, label: str) -> str:
    """A declared option's label (core/options.py) in the installed language; the course's
    terms (ka, kd, ks, ...) are their own labels, and stay as they are in every language."""
    return tr("options", label or name)


def option_tip(option: Any) -> str:
    """A declared option's tooltip in the installed language, its accepted range filled in."""
    template = option.tooltip or f"{option.label or option.name}: {option.help}"
    if option.kind == "choice":
        accepted = tr("options", "one of {choices}", choices=", ".join(map(str, option.choices)))
    elif option.lo is None or option.hi is None:
        accepted = ""
    else:
        lo, hi = option.bounds
        accepted = f"{lo:g}-{hi:g}" if lo >= 0 else tr("options", "{lo} to {hi}", lo=f"{lo:g}", hi=f"{hi:g}")
        if option.kind == "color":
            accepted = tr("options", "{range} per channel", range=accepted)
        elif option.kind in ("vector", "attenuation", "direction"):
            accepted = tr("options", "{range} per component", range=accepted)
        # the rules of core/validation.py (ATTENUATION_RULE, DIRECTION_RULE), as texts to translate
        if option.kind == "attenuation":
            accepted = tr("options", "{range}; a > 0, c >= 0, and b >= 0 or b^2 < 4 a c", range=accepted)
        elif option.kind == "direction":
            accepted = tr("options", "{range}, not all zero", range=accepted)
        if option.unit:
            accepted += " " + tr("options", option.unit)
    return _remember(tr("options", template).replace("{range}", accepted), "options", lambda: option_tip(option))


# -- which language --------------------------------------------------------------------------------------
def system_language() -> str:
    """The first of the system's interface languages (LANGUAGE, LC_ALL, LC_MESSAGES, LANG) that is
    one of LANGUAGES, else English."""
    for name in QtCore.QLocale.system().uiLanguages():
        code = name.replace("_", "-").split("-")[0].lower()
        if code in LANGUAGES:
            return code
    return "en"


def initial_language(saved: str | None) -> str:
    """The language the window starts in: the one chosen last (View > Language), else the system's."""
    return saved if saved in LANGUAGES else system_language()


def current_language() -> str:
    return _language


def _qt_translations() -> str:
    return QtCore.QLibraryInfo.path(QtCore.QLibraryInfo.LibraryPath.TranslationsPath)


def set_language(code: str) -> bool:
    """Install the translators of `code` (English: none) in the application; False when `code`
    is not one of LANGUAGES or its translation file cannot be loaded (English then)."""
    global _language
    app = QtCore.QCoreApplication.instance()
    if app is None or code not in LANGUAGES:
        return False
    if code == _language and (_translators or code == "en"):
        return True
    for t in _translators:
        app.removeTranslator(t)
    _translators.clear()
    _language = "en"
    if code == "en":
        return True
    ours = QtCore.QTranslator(app)
    if not ours.load(str(FOLDER / f"shading_lab_{code}.qm")):
        return False
    qt = QtCore.QTranslator(app)
    found = [ours] + ([qt] if qt.load(f"qtbase_{code}", _qt_translations()) else [])
    _language = code
    for t in found:
        app.installTranslator(t)
        _translators.append(t)
    return True


# -- the font ---------------------------------------------------------------------------------------
def hangul_family() -> str | None:
    """A font family with the Korean writing system, or None where no such font is installed."""
    families = QtGui.QFontDatabase.families(QtGui.QFontDatabase.WritingSystem.Korean)
    for name in HANGUL_FAMILIES:
        if name in families:
            return name
    return families[0] if families else None


@functools.lru_cache(maxsize=1)
def hangul_font_files() -> tuple[str, ...]:
    """The files of the fonts with Hangul that fontconfig lists, the regular face of the family
    `hangul_family` picks first: for text that VTK draws with FreeType from a file."""
    fc_list, fc_match = shutil.which("fc-list"), shutil.which("fc-match")
    if fc_list is None or fc_match is None:
        return ()
    try:
        listed = subprocess.run([fc_list, "-f", "%{file}\n", ":lang=ko"], capture_output=True, text=True,
                                timeout=10).stdout.split("\n")
        family = hangul_family() or ""
        best = subprocess.run([fc_match, "-f", "%{file}", f"{family}:lang=ko:style=Regular"], capture_output=True,
                              text=True, timeout=10).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return ()
    korean = sorted(f for f in set(listed) if f and os.path.isfile(f))
    return tuple(sorted(korean, key=lambda f: f != best))


def use_hangul_font(app: QtWidgets.QApplication) -> str | None:
    """Give the application font a Hangul family to fall back on (its own family still draws the
    Latin text); returns the family, None where there is none or the font has Hangul already."""
    font = app.font()
    korean = QtGui.QFontDatabase.families(QtGui.QFontDatabase.WritingSystem.Korean)
    family = hangul_family()
    if family is None or font.family() in korean or family in font.families():
        return None
    font.setFamilies([*font.families(), family] if font.families() else [font.family(), family])
    app.setFont(font)
    return family


# -- the texts on screen -------------------------------------------------------------------------------------
def again(text: str, where: tuple[str, ...] = ()) -> str:
    """`text` in the installed language, when `tr` returned it; else `text` as it is.  `where`: the
    class names around the text, nearest first: a text of several contexts is made again by the
    context of the nearest (else by the first that made it)."""
    makers = _shown.get(text) if text else None
    if not makers:
        return text
    make = next((makers[c] for c in where if c in makers), None) or next(iter(makers.values()))
    return make()


def _around(obj: QtCore.QObject) -> tuple[str, ...]:
    """The class names of `obj` and its parents (each with its bases), nearest first."""
    names: list[str] = []
    o: QtCore.QObject | None = obj
    while o is not None:
        names += [c.__name__ for c in type(o).__mro__]
        o = o.parent()
    return tuple(names)


def _texts(obj: QtCore.QObject) -> list[tuple[str, Any]]:
    """(text, setter) for each text that `obj` shows."""
    out: list[tuple[str, Any]] = []
    if isinstance(obj, QtWidgets.QWidget):
        out.append((obj.toolTip(), obj.setToolTip))
        if obj.isWindow() or isinstance(obj, QtWidgets.QDockWidget):
            out.append((obj.windowTitle(), obj.setWindowTitle))
    if isinstance(obj, QtGui.QAction):
        out += [(obj.text(), obj.setText), (obj.toolTip(), obj.setToolTip)]
    if isinstance(obj, (QtWidgets.QLabel, QtWidgets.QAbstractButton)):
        out.append((obj.text(), obj.setText))
    if isinstance(obj, QtWidgets.QGroupBox):
        out.append((obj.title(), obj.setTitle))
    if isinstance(obj, QtWidgets.QMenu):
        out.append((obj.title(), obj.setTitle))
    if isinstance(obj, QtWidgets.QLineEdit):
        out.append((obj.placeholderText(), obj.setPlaceholderText))
    if isinstance(obj, QtWidgets.QAbstractSpinBox):
        out.append((obj.specialValueText(), obj.setSpecialValueText))
    if isinstance(obj, (QtWidgets.QSpinBox, QtWidgets.QDoubleSpinBox)):
        out += [(obj.prefix(), obj.setPrefix), (obj.suffix(), obj.setSuffix)]
    if isinstance(obj, QtWidgets.QComboBox):
        for i in range(obj.count()):
            out.append((obj.itemText(i), lambda t, i=i, c=obj: c.setItemText(i, t)))
    if isinstance(obj, QtWidgets.QListWidget):
        for i in range(obj.count()):
            item = obj.item(i)
            out += [(item.text(), item.setText), (item.toolTip(), item.setToolTip)]
    if isinstance(obj, QtWidgets.QTableWidget):
        cells = [obj.item(r, c) for r in range(obj.rowCount()) for c in range(obj.columnCount())]
        cells += [obj.horizontalHeaderItem(c) for c in range(obj.columnCount())]
        out += [(x.text(), x.setText) for x in cells if x is not None]
    return out


def _objects(root: QtCore.QObject) -> list[QtCore.QObject]:
    return [root, *root.findChildren(QtCore.QObject)]


def retranslate(root: QtCore.QObject) -> None:
    """Every text `tr` put on `root` and its children, in the language installed now."""
    for obj in _objects(root):
        texts = _texts(obj)
        where = _around(obj) if texts else ()
        for text, setter in texts:
            new = again(text, where)
            if new != text:
                setter(new)
    for obj in _objects(root):
        redo = getattr(obj, "retranslate", None)
        if callable(redo) and obj is not root:
            redo()


def visible_texts(root: QtCore.QObject) -> list[tuple[str, str]]:
    """(where, text) of every text `root` and its children show (the untranslated-text test reads them)."""
    out = []
    for obj in _objects(root):
        where = f"{type(obj).__name__} {obj.objectName()}".strip()
        out += [(where, text) for text, _ in _texts(obj) if text]
    return out
