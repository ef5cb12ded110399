"""The window's file dialogs: `file_dialog`, a non-blocking Qt dialog to open or save one file,
which the tests answer through the hook it leaves on its parent (`parent.file_dialog`)."""
from __future__ import annotations

from typing import Any, Callable

from PySide6 import QtWidgets

__all__ = ["file_dialog"]

def file_dialog(parent: QtWidgets.QWidget, title: str, folder: str, filters: str,
                on_selected: Callable[[str], Any], *, save: bool = False,
                suffix: str | None = None) -> QtWidgets.QFileDialog:
    """Open a non-blocking Qt file dialog (tests answer it through `parent.file_dialog`);
    `on_selected(path)` runs when the user picks a file."""
    dlg = QtWidgets.QFileDialog(parent, title, folder, filters)
    dlg.setOption(QtWidgets.QFileDialog.Option.DontUseNativeDialog, True)
    if save:
        dlg.setAcceptMode(QtWidgets.QFileDialog.AcceptMode.AcceptSave)
        if suffix:
            dlg.setDefaultSuffix(suffix)
    else:
        dlg.setFileMode(QtWidgets.QFileDialog.FileMode.ExistingFile)
    dlg.fileSelected.connect(on_selected)
    dlg.finished.connect(dlg.deleteLater)
    parent.file_dialog = dlg  # type: ignore[attr-defined]  # the hook tests answer the dialog through
    dlg.open()
    return dlg
