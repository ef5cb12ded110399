"""The Help menu's windows: About (the versions and the OpenGL renderer), the keyboard and mouse
shortcuts, and the documentation pages (docs/*.md, installed with the program: English only,
which the window in another language says above them; docs/window.md says why)."""
from __future__ import annotations

import platform
import re
from collections.abc import Iterable

import vtkmodules
from PySide6 import QtCore, QtGui, QtWidgets
from vtkmodules.vtkRenderingCore import vtkRenderWindow

from .. import __version__
from ..docs import FOLDER, PAGES
from .language import current_language, mark, tr

__all__ = ["about_text", "AboutDialog", "ShortcutsDialog", "DocsWindow", "GESTURES"]

_C = "help"
# what the 3-D view does with the mouse (its keys are the menus' shortcuts): (what, gesture)
GESTURES = ((mark(_C, "probe the point: p, n, l, v, r and the terms in the readout"), mark(_C, "left click")),
            (mark(_C, "turn the model (orbit camera)"), mark(_C, "left drag")),
            (mark(_C, "nearer or farther (orbit camera)"), mark(_C, "wheel")),
            (mark(_C, "open a mesh file"), mark(_C, "drop it on the window")))


def gl_renderer(render_window: vtkRenderWindow | None) -> str:
    """The OpenGL renderer string VTK's window reports (what draws the pictures)."""
    report = render_window.ReportCapabilities() if render_window is not None else ""
    for line in (report or "").splitlines():
        if line.lower().startswith("opengl renderer string"):
            return line.split(":", 1)[1].strip()
    return tr(_C, "unknown")


def about_text(render_window: vtkRenderWindow | None) -> str:
    """The About box's text: the versions of the program, Python, VTK and Qt, and the OpenGL renderer."""
    return (f"Shading Lab {__version__}\n"
            f"Python {platform.python_version()}, VTK {vtkmodules.__version__}, "
            f"Qt {QtCore.qVersion()} (PySide6)\n"
            f"OpenGL: {gl_renderer(render_window)}")


class AboutDialog(QtWidgets.QMessageBox):
    def __init__(self, render_window: vtkRenderWindow | None, parent: QtWidgets.QWidget | None = None) -> None:
        super().__init__(QtWidgets.QMessageBox.Icon.Information, tr(_C, "About Shading Lab"),
                         about_text(render_window),
                         QtWidgets.QMessageBox.StandardButton.Ok, parent)
        self.setInformativeText(tr(_C, "The lecture's Phong shading of a triangle mesh, live and offscreen. "
                                       "MIT licence."))
        self.setTextInteractionFlags(QtCore.Qt.TextInteractionFlag.TextSelectableByMouse)


class ShortcutsDialog(QtWidgets.QDialog):
    """Every menu action with a shortcut, and the view's mouse gestures."""

    def __init__(self, actions: Iterable[QtGui.QAction], parent: QtWidgets.QWidget | None = None) -> None:
        super().__init__(parent)
        self.setWindowTitle(tr(_C, "Keyboard and mouse"))
        native = QtGui.QKeySequence.SequenceFormat.NativeText
        rows = [(re.sub(r"\(&\w\)|&", "", a.text()), tr(_C, " or ").join(k.toString(native) for k in a.shortcuts()))
                for a in actions if a.shortcuts()] + [(tr(_C, w), tr(_C, g)) for w, g in GESTURES]
        self.table = QtWidgets.QTableWidget(len(rows), 2)
        self.table.setHorizontalHeaderLabels([tr(_C, "what"), tr(_C, "key or gesture")])
        for i, (what, key) in enumerate(rows):
            self.table.setItem(i, 0, QtWidgets.QTableWidgetItem(what))
            self.table.setItem(i, 1, QtWidgets.QTableWidgetItem(key))
        self.table.resizeColumnsToContents()
        self.table.horizontalHeader().setStretchLastSection(True)
        self.table.setHorizontalScrollBarPolicy(QtCore.Qt.ScrollBarPolicy.ScrollBarAlwaysOff)
        self.table.setEditTriggers(QtWidgets.QAbstractItemView.EditTrigger.NoEditTriggers)
        lay = QtWidgets.QVBoxLayout(self)
        lay.addWidget(self.table)
        buttons = QtWidgets.QDialogButtonBox(QtWidgets.QDialogButtonBox.StandardButton.Close)
        buttons.rejected.connect(self.reject)
        lay.addWidget(buttons)
        # as wide as both columns: nothing of a key or a gesture is cut
        frame = 2 * self.table.frameWidth() + self.table.verticalHeader().width() + 24
        columns = self.table.columnWidth(0) + self.table.columnWidth(1)
        self.resize(max(520, columns + frame + lay.contentsMargins().left() + lay.contentsMargins().right()),
                    420)


class DocsWindow(QtWidgets.QDialog):
    """The documentation pages, rendered from their Markdown (pictures included)."""

    def __init__(self, parent: QtWidgets.QWidget | None = None) -> None:
        super().__init__(parent)
        self.setWindowTitle(tr(_C, "Shading Lab documentation"))
        self.pages = QtWidgets.QListWidget()
        self.pages.addItems([tr(_C, title) for title in PAGES.values()])
        self.pages.setMaximumWidth(200)
        self.browser = QtWidgets.QTextBrowser()
        self.browser.setSearchPaths([str(FOLDER)])
        self.browser.setOpenExternalLinks(True)
        self.note = QtWidgets.QLabel(tr(_C, "These pages are in English only; the menus, the docks and the "
                                            "Keyboard and mouse page are in the window's language."))
        self.note.setWordWrap(True)
        self.note.setVisible(current_language() != "en")
        right = QtWidgets.QVBoxLayout()
        right.addWidget(self.note)
        right.addWidget(self.browser, 1)
        lay = QtWidgets.QHBoxLayout(self)
        lay.addWidget(self.pages)
        lay.addLayout(right, 1)
        self.pages.currentRowChanged.connect(self.show_page)
        self.pages.setCurrentRow(0)
        self.resize(980, 700)

    def show_page(self, row: int) -> None:
        name = list(PAGES)[max(row, 0)]
        self.browser.setSource(QtCore.QUrl.fromLocalFile(str(FOLDER / name)),
                               QtGui.QTextDocument.ResourceType.MarkdownResource)
