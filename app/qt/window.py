"""The Shading Lab window (`shading-lab [FILE]`): the view, the lighting panel, File menu, status bar.

`MainWindow(path=None, state=None, settings=None)` shows `path` (default: the
bundled teapot) in a `SceneView`, with the `LightingPanel` and the
`PointReadout` docked on the right.  The window owns the one `ShadingState`;
the panels edit it and the scene follows it.  Files: File > Open (Ctrl+O),
Open Recent (last 10), Reload (F5), Export Screenshot (Ctrl+Shift+S), Quit
(Ctrl+Q), or drop a file on the window.  Small files are read at once; a file
above `loader.threshold_bytes` is read in a background thread behind a
progress dialog that can cancel.  A bad file shows its one-line error in a
(non-blocking) message box, kept in `last_message`, and the model on screen
stays.  Geometry, last folder, recent files and the state persist through
`AppSettings`.

`run(path, settings_path)` starts the Qt application with one window (what
`shading-lab FILE` does once a display is known to work).
"""
from __future__ import annotations

import os
import sys
import time

from PySide6 import QtCore, QtGui, QtWidgets

from meshio_course.mesh import bounding_box

from ..core.state import ShadingState
from .loading import LoadError, MeshLoader, read_mesh
from .panels.detail import SurfacePanel
from .panels.export import ExportDialog
from .panels.lighting import LightingPanel
from .panels.readout import PointReadout
from .panels.view import QuadView, SceneView
from .panels.widgets import file_dialog
from .settings import AppSettings

__all__ = ["MainWindow", "run", "OPEN_FILTERS"]

OPEN_FILTERS = ("Course meshes (*.obj *.txt *.mesh *.course);;Wavefront OBJ (*.obj);;PLY (*.ply);;"
                "STL (*.stl);;VTK PolyData (*.vtp);;All files (*)")


class MainWindow(QtWidgets.QMainWindow):
    """Shading Lab's main window; see the module docstring."""

    mesh_changed = QtCore.Signal(object)

    def __init__(self, path: str | os.PathLike | None = None, state: ShadingState | None = None,
                 settings: AppSettings | None = None, restore_state: bool = True):
        super().__init__()
        self.setWindowTitle("Shading Lab")
        self.setAcceptDrops(True)
        self.settings = settings if settings is not None else AppSettings()
        if state is None:
            state = (self.settings.state() if restore_state else None) or ShadingState()
        self.state = state
        self.current_path: str | None = None
        self.last_message: QtWidgets.QMessageBox | None = None
        self.file_dialog: QtWidgets.QFileDialog | None = None
        self.export_dialog = None
        self.notices: list[str] = []
        self.quad = None
        self._closing = False

        # -- central view -----------------------------------------------------------------
        self.central = QtWidgets.QWidget()
        self.stack = QtWidgets.QStackedLayout(self.central)
        self.view = SceneView(self.state, self.central)
        self.stack.addWidget(self.view)
        self.setCentralWidget(self.central)
        self.view.picked.connect(self._picked)
        self.view.frame_rendered.connect(self._frame)

        # -- docks --------------------------------------------------------------------------
        self.panel = LightingPanel(self.state, self)
        self.addDockWidget(QtCore.Qt.DockWidgetArea.RightDockWidgetArea, self.panel)
        self.readout = PointReadout(self)
        self.addDockWidget(QtCore.Qt.DockWidgetArea.LeftDockWidgetArea, self.readout)
        self.readout.light_chosen.connect(self.view.show_light_vectors)
        self.panel.reset_camera_requested.connect(self.reset_camera)
        self.panel.quad_view_toggled.connect(self.set_quad_view)
        self.panel.overlays_changed.connect(self._overlays)
        self.panel.message.connect(lambda t: self.statusBar().showMessage(t, 5000))
        self.panel.error.connect(self.show_error)
        self.panel.interacting.connect(self._interacting)
        self.surface = SurfacePanel(self)
        self.addDockWidget(QtCore.Qt.DockWidgetArea.LeftDockWidgetArea, self.surface)
        self.surface.message.connect(lambda t: self.statusBar().showMessage(t, 10000))
        self.surface.error.connect(self.show_error)

        # -- loading ---------------------------------------------------------------------------
        self.loader = MeshLoader(self)
        self.loader.loaded.connect(self._loaded)
        self.loader.failed.connect(lambda msg, p: self.show_error(msg))
        self.loader.cancelled.connect(lambda p: self.statusBar().showMessage(f"loading {p} cancelled", 5000))

        self._build_menus()
        self._build_status_bar()
        self._unsubscribe = self.state.subscribe(self._state_changed)

        geometry = self.settings.geometry()
        if geometry is None or not self.restoreGeometry(geometry):
            if geometry is not None:
                self.settings.notices.append("settings: the saved window geometry is invalid; using the default")
            self.resize(1200, 760)
        for n in self.settings.notices:
            self.notice(n)
        if path is not None:
            self.open_path(path)

    # -- menus -------------------------------------------------------------------------------------
    def _build_menus(self) -> None:
        m = self.menuBar().addMenu("&File")
        K = QtGui.QKeySequence
        self.act_open = m.addAction("&Open...", self.open_dialog)
        self.act_open.setShortcut(K(K.StandardKey.Open))
        self.recent_menu = m.addMenu("Open &Recent")
        self.act_reload = m.addAction("&Reload", self.reload)
        self.act_reload.setShortcut(K("F5"))
        self.act_export = m.addAction("&Export Screenshot...", self.export_dialog_open)
        self.act_export.setShortcut(K("Ctrl+Shift+S"))
        m.addSeparator()
        self.act_quit = m.addAction("&Quit", self.close)
        self.act_quit.setShortcut(K("Ctrl+Q"))
        self._rebuild_recent()
        v = self.menuBar().addMenu("&View")
        self.act_quad = v.addAction("2x2 terms view")
        self.act_quad.setCheckable(True)
        self.act_quad.toggled.connect(self.panel.quad.setChecked)
        self.act_reset = v.addAction("Reset camera", self.reset_camera)
        self.act_reset.setShortcut(K("R"))
        v.addSeparator()
        v.addAction(self.panel.toggleViewAction())
        v.addAction(self.readout.toggleViewAction())
        v.addAction(self.surface.toggleViewAction())

    def _rebuild_recent(self) -> None:
        self.recent_menu.clear()
        files = self.settings.recent_files()
        for i, p in enumerate(files):
            a = self.recent_menu.addAction(f"&{(i + 1) % 10} {os.path.basename(p)}")
            a.setToolTip(p)
            a.setData(p)
            a.triggered.connect(lambda _=False, p=p: self.open_path(p))
        self.recent_menu.setEnabled(bool(files))

    def _build_status_bar(self) -> None:
        sb = self.statusBar()
        self.status_counts = QtWidgets.QLabel("")
        self.status_box = QtWidgets.QLabel("")
        self.status_normals = QtWidgets.QLabel("")
        self.status_frame = QtWidgets.QLabel("")
        for w in (self.status_counts, self.status_box, self.status_normals, self.status_frame):
            sb.addPermanentWidget(w)
        self._update_status()

    def _update_status(self) -> None:
        mesh = self.view.mesh
        if mesh is None:
            self.status_counts.setText("no model")
            self.status_box.setText("")
        else:
            c, lengths = bounding_box(mesh.points)
            self.status_counts.setText(f"{mesh.n_points} vertices, {mesh.n_faces} faces")
            self.status_box.setText("centre ({:.6g}, {:.6g}, {:.6g})  box {:.6g} x {:.6g} x {:.6g}".format(*c, *lengths))
        self.status_normals.setText(f"normals: {self.state.normals_source}")

    def _frame(self, ms: float) -> None:
        lod = " (level of detail)" if self.view.scene.lod_shown else ""
        self.status_frame.setText(f"frame {ms:.1f} ms{lod}")

    def notice(self, text: str) -> None:
        """A non-fatal one-line notice: status bar and stderr."""
        self.notices.append(text)
        self.statusBar().showMessage(text, 10000)
        print(f"shading-lab: {text}", file=sys.stderr)

    def show_error(self, text: str) -> QtWidgets.QMessageBox:
        """A one-line error in a window-modal, non-blocking message box (kept in `last_message`)."""
        box = QtWidgets.QMessageBox(QtWidgets.QMessageBox.Icon.Critical, "Shading Lab", text,
                                    QtWidgets.QMessageBox.StandardButton.Ok, self)
        box.setAttribute(QtCore.Qt.WidgetAttribute.WA_DeleteOnClose, False)
        box.open()
        if self.last_message is not None:
            self.last_message.close()
        self.last_message = box
        self.statusBar().showMessage(text, 10000)
        return box

    # -- files -----------------------------------------------------------------------------------------
    def open_dialog(self) -> QtWidgets.QFileDialog:
        return file_dialog(self, "Open mesh", self.settings.last_folder(), OPEN_FILTERS, self.open_path)

    def open_path(self, path) -> bool:
        """Open `path`: at once when small, else in the background. False if it failed at once."""
        path = os.path.abspath(os.fspath(path))
        if self.loader.busy:
            self.notice("a file is loading already; wait or cancel it first")
            return False
        try:
            big = os.path.getsize(path) > self.loader.threshold_bytes
        except OSError:
            big = False
        if big:
            self.statusBar().showMessage(f"loading {path}...")
            return self.loader.start(path)
        try:
            mesh = read_mesh(path)
        except LoadError as e:
            self.show_error(str(e))
            return False
        return self._loaded(mesh, path)

    def show_mesh(self, mesh, title: str) -> None:
        """Put `mesh` on screen (the view and the 2x2 view). If the scene refuses it, the
        previous model stays and the error propagates."""
        try:
            self.view.set_mesh(mesh)
            if self.quad is not None:
                self.quad.set_mesh(mesh)
        except Exception:
            if self.quad is not None and self.view.mesh is not None:
                self.quad.set_mesh(self.view.mesh)
            raise
        self.setWindowTitle(f"Shading Lab - {title}")
        self.readout.show_probe(None)
        self._update_status()
        self.mesh_changed.emit(mesh)

    def _loaded(self, mesh, path: str) -> bool:
        t0 = time.perf_counter()
        try:
            self.show_mesh(mesh, os.path.basename(path))
        except Exception as e:  # noqa: BLE001 -- the scene refused it: keep the previous model
            text = str(e).strip().splitlines()[0] if str(e).strip() else type(e).__name__
            self.show_error(text if path in text else f"{path}: {text}")
            return False
        self.current_path = path
        self.settings.set_last_folder(os.path.dirname(path))
        self.settings.add_recent_file(path)
        self._rebuild_recent()
        warnings = [f"{os.path.basename(path)}: {w}" for w in mesh.warnings]
        self.statusBar().showMessage("; ".join(warnings) if warnings else
                                     f"opened {path} ({1000 * (time.perf_counter() - t0):.0f} ms to show)", 8000)
        return True

    def reload(self) -> bool:
        if self.current_path is None:
            self.notice("nothing to reload")
            return False
        return self.open_path(self.current_path)

    def export_dialog_open(self):
        if self.view.mesh is None:
            self.show_error("no model is loaded: open one before exporting")
            return None
        dlg = ExportDialog(self.view.mesh, self.state, self.view.viewport_size(), self.settings.last_folder(), self)
        dlg.exported.connect(lambda p: self.statusBar().showMessage(f"wrote {p}", 5000))
        dlg.finished.connect(dlg.deleteLater)
        self.export_dialog = dlg
        dlg.open()
        return dlg

    # drag and drop ------------------------------------------------------------------------------------
    @staticmethod
    def _dropped_files(mime) -> list[str]:
        return [u.toLocalFile() for u in mime.urls() if u.isLocalFile() and os.path.isfile(u.toLocalFile())]

    def dragEnterEvent(self, ev):  # noqa: N802
        if self._dropped_files(ev.mimeData()):
            ev.acceptProposedAction()
        else:
            ev.ignore()

    def dragMoveEvent(self, ev):  # noqa: N802
        self.dragEnterEvent(ev)

    def dropEvent(self, ev):  # noqa: N802
        files = self._dropped_files(ev.mimeData())
        if not files:
            ev.ignore()
            return
        ev.acceptProposedAction()
        QtCore.QTimer.singleShot(0, lambda: self.open_path(files[0]))

    # -- view ---------------------------------------------------------------------------------------------
    def _state_changed(self, changed: set[str]) -> None:
        if "normals_source" in changed:
            self._update_status()

    def _picked(self, probe) -> None:
        self.readout.show_probe(probe)
        if probe is None:
            self.statusBar().showMessage("no surface under the pointer", 3000)

    def _interacting(self, flag: bool) -> None:
        views = [self.view] + (list(self.quad.views) if self.quad is not None else [])
        for v in views:
            v.set_interacting(flag)

    def _overlays(self, flags: dict) -> None:
        self.view.set_overlays(flags)
        if self.quad is not None:
            self.quad.set_overlays(flags)
        stats = self.view.overlay.error_stats
        if flags.get("error") and stats:
            if stats.get("surface") is None:
                self.notice(f"normal error: {stats['why']}")
            else:
                self.statusBar().showMessage(
                    f"normal error against the exact {stats['surface']}: max {stats['max_deg']:.2f} deg, "
                    f"mean {stats['mean_deg']:.2f} deg", 10000)

    def reset_camera(self) -> None:
        self.view.reset_camera()
        if self.quad is not None:
            self.quad.reset_camera()

    def set_quad_view(self, on: bool) -> None:
        """Show the 2x2 view of ambient, diffuse, specular and sum (or the single view)."""
        self.act_quad.blockSignals(True)
        self.act_quad.setChecked(on)
        self.act_quad.blockSignals(False)
        if on and self.quad is None:
            self.quad = QuadView(self.state, self.central)
            self.stack.addWidget(self.quad)
            self.stack.setCurrentWidget(self.quad)
            QtWidgets.QApplication.processEvents()
            if self.view.mesh is not None:
                self.quad.set_mesh(self.view.mesh)
            self.quad.set_overlays(self.panel.overlays())
        elif not on and self.quad is not None:
            quad, self.quad = self.quad, None
            self.stack.setCurrentWidget(self.view)
            self.stack.removeWidget(quad)
            quad.close_view()
            quad.setParent(None)
            quad.deleteLater()
            self.view.render()

    # -- closing ------------------------------------------------------------------------------------------
    def save_settings(self) -> None:
        self.settings.set_geometry(self.saveGeometry())
        self.settings.set_state(self.state)
        self.settings.sync()

    def closeEvent(self, ev):  # noqa: N802
        if not self._closing:
            self._closing = True
            self.loader.cancel()
            self.loader.wait(10000)
            self.save_settings()
            self._unsubscribe()
            self.panel.detach()
            if self.quad is not None:
                self.set_quad_view(False)
            self.view.close_view()
        super().closeEvent(ev)


# -- entry point ------------------------------------------------------------------------------------------
def run(path: str, settings_path: str | None = None) -> int:
    """Start the Qt application with one window on `path`; returns the exit code."""
    app = QtWidgets.QApplication.instance() or QtWidgets.QApplication([sys.argv[0]])
    app.setApplicationName("Shading Lab")
    app.setOrganizationName("ShadingLab")
    win = MainWindow(path, settings=AppSettings(settings_path) if settings_path else None)
    win.show()
    return int(app.exec())
