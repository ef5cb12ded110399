"""The main window's menu bar: `build_menus` (File, Edit, View, Help, their shortcuts) and the
Open Recent list (`rebuild_recent`, `recent_label`).

Every action's shortcut works anywhere in the window (WindowShortcut), and each action is
kept on the window as `act_...` (the tests and the Help's shortcut list read them).  Undo and
Redo win over a focused number box's own text undo (`EditKeys`) once what was typed there is
committed: Ctrl+Z right after Enter undoes the step, as it does from the menu.
"""
from __future__ import annotations

import os
from typing import TYPE_CHECKING, cast

from PySide6 import QtCore, QtGui, QtWidgets

from .language import LANGUAGES, tr

if TYPE_CHECKING:
    from .window import MainWindow
    from .window_files import WindowFiles

__all__ = ["build_menus", "rebuild_recent", "recent_label", "EditKeys"]


class EditKeys(QtCore.QObject):
    """An event filter on the window's number boxes (the fields that claim Ctrl+Z for their own
    text): a focused one keeps Undo and Redo for its text only while an edit is under way there;
    otherwise the window's Undo and Redo shortcuts take the keys."""

    def __init__(self, window: QtWidgets.QMainWindow, actions: list[QtGui.QAction]):
        super().__init__(window)
        self.keys = [k for a in actions for k in a.shortcuts()]

    def eventFilter(self, obj: QtCore.QObject, ev: QtCore.QEvent) -> bool:  # noqa: N802
        if ev.type() != QtCore.QEvent.Type.ShortcutOverride or not isinstance(obj, QtWidgets.QWidget):
            return False
        key = QtGui.QKeySequence(cast(QtGui.QKeyEvent, ev).keyCombination())
        if not any(key.matches(k) == QtGui.QKeySequence.SequenceMatch.ExactMatch for k in self.keys):
            return False
        return not _editing(obj)        # True: the field never sees it, and the shortcut fires


def _editing(w: QtWidgets.QWidget) -> bool:
    """Whether `w` holds typed text not committed yet (a spin box whose text is not its value's);
    another text field keeps its own Undo and Redo."""
    spin = w if isinstance(w, QtWidgets.QAbstractSpinBox) else w.parent()
    if isinstance(spin, QtWidgets.QDoubleSpinBox):
        return spin.cleanText() != spin.textFromValue(spin.value())
    if isinstance(spin, QtWidgets.QSpinBox):
        return spin.cleanText() != spin.textFromValue(spin.value())
    return isinstance(w, (QtWidgets.QLineEdit, QtWidgets.QTextEdit, QtWidgets.QPlainTextEdit))

_C = "menus"


def recent_label(index: int, path: str) -> str:
    """`&1 teapot.obj  (/home/me/meshes)`: the name, then the folder, so two files of one name differ."""
    return f"&{(index + 1) % 10} {os.path.basename(path)}  ({os.path.dirname(path)})"


def build_menus(win: MainWindow) -> None:
    """The window's menus, wired to its methods."""
    K = QtGui.QKeySequence
    m = win.menuBar().addMenu(tr(_C, "&File"))
    win.act_open = m.addAction(tr(_C, "&Open..."), win.open_dialog)
    win.act_open.setShortcut(K(K.StandardKey.Open))
    win.recent_menu = m.addMenu(tr(_C, "Open &Recent"))
    win.act_reload = m.addAction(tr(_C, "&Reload"), win.reload)
    win.act_reload.setShortcut(K("F5"))
    win.act_export = m.addAction(tr(_C, "&Export Screenshot..."), win.export_dialog_open)
    win.act_export.setShortcut(K("Ctrl+Shift+S"))
    m.addSeparator()
    # the JSON `shading-lab render --state` reads (core.state's reading and writing)
    win.act_open_state = m.addAction(tr(_C, "Open shading &state..."), win.panel.load_state_dialog)
    win.act_save_state = m.addAction(tr(_C, "Save shading st&ate..."), win.panel.save_state_dialog)
    m.addSeparator()
    win.act_quit = m.addAction(tr(_C, "&Quit"), win.close)
    win.act_quit.setShortcut(K("Ctrl+Q"))
    rebuild_recent(win)
    e = win.menuBar().addMenu(tr(_C, "&Edit"))
    win.act_undo = e.addAction(tr(_C, "&Undo"), win.history.undo)
    win.act_undo.setShortcuts([K(K.StandardKey.Undo)])
    win.act_redo = e.addAction(tr(_C, "&Redo"), win.history.redo)
    win.act_redo.setShortcuts([K("Ctrl+Shift+Z"), K("Ctrl+Y")])
    e.addSeparator()
    win.act_defaults = e.addAction(tr(_C, "Reset to the &lecture's defaults"), win.reset_to_defaults)

    def history_changed() -> None:
        win.act_undo.setEnabled(win.history.can_undo())
        win.act_redo.setEnabled(win.history.can_redo())
    win.history.changed.connect(history_changed)
    history_changed()
    v = win.menuBar().addMenu(tr(_C, "&View"))
    win.act_quad = v.addAction(tr(_C, "2x2 terms view"))
    win.act_quad.setCheckable(True)
    win.act_quad.toggled.connect(win.panel.quad.setChecked)
    win.act_reset = v.addAction(tr(_C, "Reset camera"), win.reset_camera)
    win.act_reset.setShortcut(K("R"))
    win.act_home = v.addAction(tr(_C, "Fit the view (orbit)"), win.fit_view)
    win.act_home.setShortcut(K("F"))
    v.addSeparator()
    for dock in win.docks:
        v.addAction(dock.toggleViewAction())
    win.act_docks = v.addAction(tr(_C, "Hide all docks"), win.toggle_docks)
    win.act_docks.setShortcut(K("Ctrl+D"))
    lm = v.addMenu(tr(_C, "&Language"))
    group = QtGui.QActionGroup(lm)
    win.language_actions = {}
    for code, name in LANGUAGES.items():
        a = lm.addAction(name)               # each language named in its own: never translated
        a.setCheckable(True)
        a.setData(code)
        group.addAction(a)
        a.triggered.connect(lambda _=False, code=code: win.set_language(code))
        win.language_actions[code] = a
    h = win.menuBar().addMenu(tr(_C, "&Help"))
    win.act_docs = h.addAction(tr(_C, "&Documentation"), win.show_docs)
    win.act_docs.setShortcut(K(K.StandardKey.HelpContents))
    win.act_shortcuts = h.addAction(tr(_C, "&Keyboard and mouse"), win.show_shortcuts)
    h.addAction(tr(_C, "&About Shading Lab"), win.show_about)
    for a in win.findChildren(QtGui.QAction):
        a.setShortcutContext(QtCore.Qt.ShortcutContext.WindowShortcut)
    win.edit_keys = EditKeys(win, [win.act_undo, win.act_redo])
    for box in win.findChildren(QtWidgets.QAbstractSpinBox):      # the fields that claim Ctrl+Z
        box.installEventFilter(win.edit_keys)
        box.lineEdit().installEventFilter(win.edit_keys)


def rebuild_recent(win: WindowFiles) -> None:
    """The Open Recent menu from the settings' recent files (disabled when there are none)."""
    win.recent_menu.clear()
    files = win.settings.recent_files()
    for i, p in enumerate(files):
        a = win.recent_menu.addAction(recent_label(i, p))
        a.setToolTip(p)
        a.setData(p)
        a.triggered.connect(lambda _=False, p=p: win.open_path(p))
    win.recent_menu.setEnabled(bool(files))
