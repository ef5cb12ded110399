"""File > Export Screenshot...: size or scale, transparent background, PNG/JPEG/TIFF.

The picture comes from `render.headless.render_image` and is written by
`render.images.save_image` (temporary file, then rename): the very code of the
headless `shading-lab render`, so the two agree pixel for pixel.  An existing
file is never replaced unless "Replace an existing file" is ticked (the Browse
dialog asks as well).
"""
from __future__ import annotations

import os
from collections.abc import Sequence
from typing import TYPE_CHECKING

from PySide6 import QtCore, QtWidgets

from ..core.picture_size import MAX_SIZE
from ..render.headless import render_image
from ..render.images import FORMATS, dialog_filter, extension_for, save_image
from .file_dialog import file_dialog
from .language import tr
from .signals import signals_blocked

if TYPE_CHECKING:
    import numpy as np

    from meshio_course.mesh import CourseMesh

    from ..core.state import ShadingState

__all__ = ["ExportDialog", "export_screenshot", "ExportError"]

_C = "ExportDialog"
_NAMES = list(dict.fromkeys(name for name, _ in FORMATS.values()))     # PNG, JPEG, TIFF


def _format_of(path: str) -> str | None:
    entry = FORMATS.get(os.path.splitext(path)[1].lower())
    return entry[0] if entry else None


def _keeps_alpha(name: str) -> bool:
    return FORMATS[extension_for(name)][1]


class ExportError(Exception):
    """One-line reason an export did not happen."""


def export_screenshot(mesh: CourseMesh, state: ShadingState, path: str, size: tuple[int, int], scale: int = 1,
                      transparent: bool = False, overwrite: bool = False,
                      orbit_eye: Sequence[float] | np.ndarray | None = None) -> str:
    """Render `mesh` in `state` headlessly (the orbit camera at `orbit_eye`, as on screen) and
    write it to `path`; returns the path."""
    path = os.fspath(path)
    ext = os.path.splitext(path)[1].lower()
    if ext not in FORMATS:
        raise ExportError(tr(_C, "{path}: unknown image type '{ext}'; use {known}", path=path, ext=ext,
                             known=", ".join(FORMATS)))
    if os.path.exists(path) and not overwrite:
        raise ExportError(tr(_C, "{path} exists; tick 'Replace an existing file' to overwrite it", path=path))
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise ExportError(tr(_C, "{path}: folder {folder} does not exist", path=path, folder=folder))
    if transparent and not FORMATS[ext][1]:
        raise ExportError(tr(_C, "{path}: {format} has no transparency; choose PNG or TIFF", path=path,
                             format=FORMATS[ext][0]))
    if mesh is None:
        raise ExportError(tr(_C, "no model is loaded"))
    try:
        width, height = size
        image = render_image(mesh, state, (int(width), int(height)), scale=int(scale), transparent=transparent,
                             orbit_eye=orbit_eye)
        save_image(path, image)
    except (OSError, ValueError, RuntimeError) as e:
        text = str(e).strip().splitlines()[0] if str(e).strip() else type(e).__name__
        raise ExportError(text if path in text else f"{path}: {text}") from None
    return path


class ExportDialog(QtWidgets.QDialog):
    """Asks for the file, size, scale, background and format; `exported(path)` after writing."""

    exported = QtCore.Signal(str)

    def __init__(self, mesh: CourseMesh, state: ShadingState, size: tuple[int, int], folder: str,
                 parent: QtWidgets.QWidget | None = None, orbit_eye: Sequence[float] | np.ndarray | None = None):
        super().__init__(parent)
        self.setWindowTitle(tr(_C, "Export Screenshot"))
        self.mesh, self.state, self.orbit_eye = mesh, state, orbit_eye
        self.file_dialog: QtWidgets.QFileDialog | None = None
        form = QtWidgets.QFormLayout(self)
        self.path = QtWidgets.QLineEdit(os.path.join(folder, "shading-lab.png"))
        browse = QtWidgets.QPushButton(tr(_C, "Browse..."))
        browse.clicked.connect(self.browse)
        row = QtWidgets.QHBoxLayout()
        row.addWidget(self.path, 1)
        row.addWidget(browse)
        form.addRow(tr(_C, "file"), row)
        self.format = QtWidgets.QComboBox()
        self.format.addItems(_NAMES)
        self.format.currentTextChanged.connect(self._format_chosen)
        self.path.textChanged.connect(self._path_edited)
        form.addRow(tr(_C, "format"), self.format)
        self.width_spin, self.height_spin = QtWidgets.QSpinBox(), QtWidgets.QSpinBox()
        for s, v in ((self.width_spin, size[0]), (self.height_spin, size[1])):
            s.setRange(16, MAX_SIZE)
            s.setValue(max(16, int(v)))
        size_row = QtWidgets.QHBoxLayout()
        size_row.addWidget(self.width_spin)
        size_row.addWidget(QtWidgets.QLabel("x"))
        size_row.addWidget(self.height_spin)
        form.addRow(tr(_C, "size (pixels)"), size_row)
        self.scale = QtWidgets.QSpinBox()
        self.scale.setRange(1, 8)
        self.scale.setSuffix(" x")
        form.addRow(tr(_C, "scale"), self.scale)
        self.transparent = QtWidgets.QCheckBox(tr(_C, "transparent background"))
        form.addRow("", self.transparent)
        self.overwrite = QtWidgets.QCheckBox(tr(_C, "Replace an existing file"))
        form.addRow("", self.overwrite)
        self.error_label = QtWidgets.QLabel("")
        self.error_label.setStyleSheet("color: #d33;")
        self.error_label.setWordWrap(True)
        form.addRow(self.error_label)
        buttons = QtWidgets.QDialogButtonBox(QtWidgets.QDialogButtonBox.StandardButton.Save
                                             | QtWidgets.QDialogButtonBox.StandardButton.Cancel)
        buttons.accepted.connect(self.accept)
        buttons.rejected.connect(self.reject)
        self.buttons = buttons
        form.addRow(buttons)

    def _format_chosen(self, name: str) -> None:
        if _format_of(self.path.text()) != name:
            root = os.path.splitext(self.path.text())[0]
            with signals_blocked(self.path):
                self.path.setText(root + extension_for(name))
        self.transparent.setEnabled(_keeps_alpha(name))
        if not _keeps_alpha(name):
            self.transparent.setChecked(False)

    def _path_edited(self, text: str) -> None:
        name = _format_of(text)
        if name and name != self.format.currentText():
            with signals_blocked(self.format):
                self.format.setCurrentText(name)
            self.transparent.setEnabled(_keeps_alpha(name))

    def browse(self) -> QtWidgets.QFileDialog:
        return file_dialog(self, tr(_C, "Export Screenshot"), self.path.text(), dialog_filter(), self._browsed,
                           save=True)

    def _browsed(self, path: str) -> None:
        self.path.setText(path)
        if os.path.exists(path):  # the save dialog asked the user already
            self.overwrite.setChecked(True)

    def accept(self) -> None:
        try:
            path = export_screenshot(self.mesh, self.state, self.path.text(),
                                     (self.width_spin.value(), self.height_spin.value()),
                                     self.scale.value(), self.transparent.isChecked(), self.overwrite.isChecked(),
                                     self.orbit_eye)
        except ExportError as e:
            self.error_label.setText(str(e))
            return
        self.exported.emit(path)
        super().accept()
