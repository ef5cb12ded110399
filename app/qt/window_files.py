"""The main window's files: `WindowFiles`, the part of `MainWindow` that opens meshes.

File > Open (a non-blocking dialog), Open Recent, Reload, a file dropped on the window, and
Export Screenshot.  Small files are read at once; a file above `loader.threshold_bytes` is
read in a background thread behind a progress dialog that can cancel (`loading.MeshLoader`),
which also plans it there (`render.mesh_plan.plan_mesh`: checked, and a heavy mesh's
stand-in made).  A bad file shows a message box in the window's language (`file_errors`: could
not open it, where and what), the reader's one line as its detail, and the model on screen stays.
"""
from __future__ import annotations

import os
import re
import sys
import time
from typing import cast

from PySide6 import QtCore, QtGui, QtWidgets

from meshio_course.mesh import CourseMesh
from meshio_course.resources import TEAPOT

from ..core.state import ShadingState
from ..render.lod import FrameBudget, Stopped
from ..render.mesh_plan import MeshPlan, plan_mesh
from .export_dialog import ExportDialog
from .file_dialog import file_dialog
from .file_errors import LoadError, lead, status_text, summary
from .language import again, composed, from_templates, mark, tr
from .loading import MeshLoader, read_mesh
from .menus import rebuild_recent
from .panels.readout import PointReadout
from .settings import AppSettings
from .status import StatusBar
from .view import QuadView, SceneView

__all__ = ["WindowFiles", "OPEN_FILTERS", "MESH_PATTERNS", "sort_warnings"]

MESH_PATTERNS = "*.obj *.txt *.mesh *.course *.ply *.stl *.vtp *.vtk"
OPEN_FILTERS = (f"All supported meshes ({MESH_PATTERNS});;Course meshes (*.obj *.txt *.mesh *.course);;"
                "Wavefront OBJ (*.obj);;PLY (*.ply);;STL (*.stl);;VTK PolyData (*.vtp);;Legacy VTK (*.vtk);;"
                "All files (*)")
_C = "WindowFiles"
# the mesh readers' notes on a file they read (meshio_course), as the status bar shows them
_WARNINGS = (mark(_C, "{n} face(s) repeat a vertex index (degenerate, kept)"),
             mark(_C, "{n} normal(s) were not unit length (normalised)"),
             mark(_C, "{n} point(s) were split where their faces give them different normals"),
             mark(_C, "some corners name no normal: normals computed with angle weights"))


def open_filters() -> str:
    """OPEN_FILTERS in the window's language (the patterns stay)."""
    return ";;".join(tr(_C, f.split(" (")[0]) + " (" + f.split(" (", 1)[1] for f in OPEN_FILTERS.split(";;"))


_FILTER_NAMES = (mark(_C, "All supported meshes"), mark(_C, "Course meshes"), mark(_C, "Legacy VTK"),
                 mark(_C, "All files"))


def warning_text(text: str) -> str:
    """A reader's note in the window's language, where it is one of _WARNINGS (else as it is)."""
    return from_templates(_C, _WARNINGS, text)


_REPEATED = re.compile(r"(\d+) face\(s\) repeat a vertex index \(degenerate, kept\)")


def _same_file(a: str | os.PathLike, b: str | os.PathLike) -> bool:
    try:
        return os.path.samefile(a, b)
    except OSError:
        return False


def sort_warnings(path: str, warnings: list[str]) -> tuple[list[str], list[str]]:
    """(notes, warnings) of what the reader said of `path`: of the bundled teapot, the faces at its
    poles that repeat a vertex are a fact of Newell's data, told as a note, not a fault."""
    notes: list[str] = []
    rest: list[str] = []
    teapot = _same_file(path, TEAPOT)
    for w in warnings:
        m = _REPEATED.fullmatch(w)
        if teapot and m:
            notes.append(tr(_C, "Newell's teapot has {n} faces at its poles that repeat a vertex; kept", n=m.group(1)))
        else:
            rest.append(w)
    return notes, rest


class WindowFiles(QtWidgets.QMainWindow):
    """Opening, reloading, dropping and exporting, and the messages they show: the base of
    `MainWindow`, which makes the attributes declared here."""

    mesh_changed = QtCore.Signal(object)

    state: ShadingState
    settings: AppSettings
    budget: FrameBudget
    loader: MeshLoader
    view: SceneView
    quad: QuadView | None
    readout: PointReadout
    recent_menu: QtWidgets.QMenu
    current_path: str | None
    state_path: str | None = None        # the shading state file last opened or saved
    mesh_title = ""
    export_dialog: ExportDialog | None
    last_message: QtWidgets.QMessageBox | None
    notices: list[str]

    def notice(self, text: str) -> None:
        """A non-fatal one-line notice: status bar and stderr."""
        self.notices.append(text)
        self.statusBar().showMessage(text, 10000)
        print(f"shading-lab: {text}", file=sys.stderr)

    def show_error(self, text: str) -> QtWidgets.QMessageBox:
        """A one-line error in a window-modal, non-blocking message box (kept in `last_message`)."""
        box = QtWidgets.QMessageBox(QtWidgets.QMessageBox.Icon.Critical, tr("MainWindow", "Shading Lab"), text,
                                    QtWidgets.QMessageBox.StandardButton.Ok, self)
        box.setAttribute(QtCore.Qt.WidgetAttribute.WA_DeleteOnClose, False)
        box.open()
        if self.last_message is not None:
            self.last_message.close()
        self.last_message = box
        self.statusBar().showMessage(text, 10000)
        return box

    def show_file_error(self, error: LoadError) -> QtWidgets.QMessageBox:
        """A file that could not be opened: "Could not open NAME", where and what in the window's
        language, and the reader's one line (file, line, column, what was expected) as the detail."""
        box = self.show_error(lead(error))
        said = summary(error)
        box.setInformativeText(said)
        if said != error.text:           # in English the summary is the reader's line already
            box.setDetailedText(error.text)
        cast(StatusBar, self.statusBar()).show_made(lambda: status_text(error), 10000)
        return box

    def update_title(self) -> None:
        """"Shading Lab - teapot.obj - lecture.json*": the model, and the state file when one was
        opened or saved (a star once the state has changed since)."""
        mesh = self.mesh_title
        state = os.path.basename(self.state_path) + "[*]" if self.state_path is not None else ""

        def title() -> str:             # of the values now (language.composed makes it again later)
            return " - ".join([tr("MainWindow", "Shading Lab")] + [again(t) for t in (mesh, state) if t])
        self.setWindowTitle(composed(title))

    def _update_status(self) -> None:
        """The status bar's mesh and normals fields (MainWindow's)."""

    def open_dialog(self) -> QtWidgets.QFileDialog:
        return file_dialog(self, tr(_C, "Open mesh"), self.settings.last_folder(), open_filters(), self.open_path)

    def open_path(self, path: str | os.PathLike) -> bool:
        """Open `path`: at once when small, else in the background. False if it failed at once."""
        path = os.path.abspath(os.fspath(path))
        if self.loader.busy:
            self.notice(tr(_C, "a file is loading already; wait or cancel it first"))
            return False
        try:
            big = os.path.getsize(path) > self.loader.threshold_bytes
        except OSError:
            big = False
        if big:
            self.statusBar().showMessage(tr(_C, "loading {path}...", path=path))
            return self.loader.start(path)
        try:
            mesh = read_mesh(path)
        except LoadError as e:
            self.show_file_error(e)
            return False
        return self._loaded(mesh, None, path)

    def _prepare(self, mesh, stop) -> MeshPlan | None:
        """In the loader's thread: how `mesh` goes on screen (`render.mesh_plan`: checked, and a
        heavy mesh's stand-in made there, so that the GUI thread only swaps it in); None when
        `stop()` says the load was cancelled."""
        try:
            return plan_mesh(mesh, self.state, self.budget, stop)
        except Stopped:
            return None

    def show_mesh(self, mesh: CourseMesh, title: str, plan: MeshPlan | None = None) -> None:
        """Put `mesh` on screen (the view and the 2x2 view), as `plan` says (planned here when
        not given). If it cannot be drawn, the previous model stays and the error propagates."""
        if plan is None or plan.mesh is not mesh:
            plan = plan_mesh(mesh, self.state, self.budget)
        previous = self.view.plan
        try:
            self.view.set_mesh(plan)
            if self.quad is not None:
                self.quad.set_mesh(plan)
        except Exception:
            if self.quad is not None and previous is not None:
                self.quad.set_mesh(previous)
            raise
        self.mesh_title = title
        self.update_title()
        self.readout.show_probe(None)
        self._update_status()
        self.mesh_changed.emit(mesh)

    def _loaded(self, mesh, plan: MeshPlan | None, path: str) -> bool:
        t0 = time.perf_counter()
        try:
            self.show_mesh(mesh, os.path.basename(path), plan)
        except Exception as e:  # noqa: BLE001 -- the mesh was refused: keep the previous model
            self.show_file_error(LoadError.of(path, e, "display"))
            return False
        self.current_path = path
        self.settings.set_last_folder(os.path.dirname(path))
        self.settings.add_recent_file(path)
        rebuild_recent(self)
        name, ms = os.path.basename(path), 1000 * (time.perf_counter() - t0)
        notes, warnings = sort_warnings(path, list(mesh.warnings))

        def message() -> str:
            if warnings:
                return "; ".join([f"{name}: {warning_text(w)}" for w in warnings]
                                 + [f"{name}: {again(n)}" for n in notes])
            return "; ".join([tr(_C, "opened {path} ({ms:.0f} ms to show)", path=path, ms=ms)]
                             + [tr(_C, "note: {note}", note=again(n)) for n in notes])
        self.statusBar().showMessage(composed(message), 8000)
        return True

    def reload(self) -> bool:
        if self.current_path is None:
            self.notice(tr(_C, "nothing to reload"))
            return False
        return self.open_path(self.current_path)

    def export_dialog_open(self) -> ExportDialog | None:
        if self.view.mesh is None:
            self.show_error(tr(_C, "no model is loaded: open one before exporting"))
            return None
        eye = self.view.orbit_eye if self.state.camera == "orbit" else None
        dlg = ExportDialog(self.view.mesh, self.state, self.view.viewport_size(), self.settings.last_folder(), self,
                           orbit_eye=eye)
        dlg.exported.connect(lambda p: self.statusBar().showMessage(tr(_C, "wrote {path}", path=p), 5000))
        dlg.finished.connect(dlg.deleteLater)
        self.export_dialog = dlg
        dlg.open()
        return dlg

    # drag and drop ------------------------------------------------------------------------------------
    @staticmethod
    def _dropped_files(mime) -> list[str]:
        return [u.toLocalFile() for u in mime.urls() if u.isLocalFile() and os.path.isfile(u.toLocalFile())]

    def dragEnterEvent(self, ev: QtGui.QDragMoveEvent) -> None:  # noqa: N802
        if self._dropped_files(ev.mimeData()):
            ev.acceptProposedAction()
        else:
            ev.ignore()

    def dragMoveEvent(self, ev: QtGui.QDragMoveEvent) -> None:  # noqa: N802
        self.dragEnterEvent(ev)

    def dropEvent(self, ev: QtGui.QDropEvent) -> None:  # noqa: N802
        files = self._dropped_files(ev.mimeData())
        if not files:
            ev.ignore()
            return
        ev.acceptProposedAction()
        QtCore.QTimer.singleShot(0, lambda: self.open_path(files[0]))

