"""The Shading Lab window (`shading-lab [FILE]`): the view, the docks, the menus, the status bar.

`MainWindow(path=None, state=None, settings=None)` shows `path` in a `SceneView`, with the
`LightingPanel` (tabbed with the Surface dock) and the `PointReadout` docked on the right:
the docks shrink (their forms scroll), hide (View menu, Ctrl+D for all) and leave the view
most of the window.  The window owns the one `ShadingState`; the panels edit it, the scene
follows it, and `StateHistory` makes every change undoable (Edit > Undo, Ctrl+Z; a slider
drag is one step).  Files: File > Open (Ctrl+O), Open Recent (last 10), Reload (F5),
Export Screenshot (Ctrl+Shift+S), Quit (Ctrl+Q), or drop a file on the window.  Small files
are read at once; a file above `loader.threshold_bytes` is read in a background thread behind
a progress dialog that can cancel; a mesh too large for this machine's frames also gets its
stand-in made there (`render.mesh_plan`, which decides), and is then drawn by it, its still
frames the full mesh.  A bad file shows its one-line error in a (non-blocking)
message box, kept in `last_message`, and the model on screen stays.  Geometry, last folder,
recent files, the state and the orbit camera's view persist through `AppSettings`.

`run(path, settings_path)` starts the Qt application with one window (what
`shading-lab FILE` does once a display is known to work).
"""
from __future__ import annotations

import gc
import os
import sys
import time

from PySide6 import QtCore, QtGui, QtWidgets

from ..core.state import FIELDS, ShadingState
from ..render.lod import FrameBudget, Stopped
from ..render.mesh_plan import MeshPlan, plan_mesh
from .help import AboutDialog, DocsWindow, ShortcutsDialog
from .history import StateHistory
from .loading import LoadError, MeshLoader, read_mesh
from .panels.detail import SurfacePanel
from .panels.export import ExportDialog
from .panels.lighting import LightingPanel
from .panels.readout import PointReadout
from .panels.view import QuadView, SceneView
from .panels.widgets import file_dialog
from .settings import AppSettings
from .signals import signals_blocked
from .status import StatusBar
from .still_frames import StillFrames

__all__ = ["MainWindow", "start", "run", "OPEN_FILTERS", "DOCK_SHARE"]

MESH_PATTERNS = "*.obj *.txt *.mesh *.course *.ply *.stl *.vtp *.vtk"
OPEN_FILTERS = (f"All supported meshes ({MESH_PATTERNS});;Course meshes (*.obj *.txt *.mesh *.course);;"
                "Wavefront OBJ (*.obj);;PLY (*.ply);;STL (*.stl);;VTK PolyData (*.vtp);;Legacy VTK (*.vtk);;"
                "All files (*)")
DOCK_SHARE = 0.36         # the docks' column takes at most this share of the window at first


def recent_label(index: int, path: str) -> str:
    """`&1 teapot.obj  (/home/me/meshes)`: the name, then the folder, so two files of one name differ."""
    return f"&{(index + 1) % 10} {os.path.basename(path)}  ({os.path.dirname(path)})"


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
        self._hidden_docks: list = []        # the docks Ctrl+D hid, shown again by the next
        self._docks_fitted = False

        # -- central view -----------------------------------------------------------------
        self.central = QtWidgets.QWidget()
        self.stack = QtWidgets.QStackedLayout(self.central)
        self.budget = FrameBudget()            # frame times on this machine, shared by every view
        self.stills = StillFrames(self)
        self.view = SceneView(self.state, self.central, budget=self.budget, stills=self.stills)
        self.stack.addWidget(self.view)
        self.setCentralWidget(self.central)
        self.view.picked.connect(self._picked)
        self.view.frame_rendered.connect(self._frame)

        self.view.hint.connect(lambda t: self.statusBar().showMessage(t, 4000))
        self.history = StateHistory(self.state, self)

        # -- docks: one column on the right, the lighting and surface docks tabbed ---------------
        right = QtCore.Qt.DockWidgetArea.RightDockWidgetArea
        self.panel = LightingPanel(self.state, self)
        self.surface = SurfacePanel(self)
        self.readout = PointReadout(self)
        self.addDockWidget(right, self.panel)
        self.tabifyDockWidget(self.panel, self.surface)
        self.panel.raise_()
        self.addDockWidget(right, self.readout)
        self.docks = (self.panel, self.surface, self.readout)
        for dock in self.docks:
            dock.setFeatures(dock.features() | QtWidgets.QDockWidget.DockWidgetFeature.DockWidgetClosable)
        self.readout.light_chosen.connect(self.view.show_light_vectors)
        self.panel.reset_camera_requested.connect(self.reset_camera)
        self.panel.quad_view_toggled.connect(self.set_quad_view)
        self.panel.overlays_changed.connect(self._overlays)
        self.panel.message.connect(lambda t: self.statusBar().showMessage(t, 6000))
        self.panel.error.connect(self.show_error)
        self.panel.interacting.connect(self._interacting)
        self.surface.message.connect(lambda t: self.statusBar().showMessage(t, 10000))
        self.surface.error.connect(self.show_error)

        # -- loading ---------------------------------------------------------------------------
        self.loader = MeshLoader(self, prepare=self._prepare)
        self.loader.loaded.connect(self._loaded)
        self.loader.failed.connect(lambda msg, p: self.show_error(msg))
        self.loader.cancelled.connect(lambda p: self.statusBar().showMessage(f"loading {p} cancelled", 5000))
        self.view.plotter.frameSwapped.connect(self._first_frame)

        self.setStatusBar(StatusBar(self))
        self._build_menus()
        self._unsubscribe = self.state.subscribe(self._state_changed)
        self._update_status()

        geometry = self.settings.geometry()
        if geometry is None or not self.restoreGeometry(geometry):
            if geometry is not None:
                self.settings.notices.append("settings: the saved window geometry is invalid; using the default")
            self.resize(1200, 760)
        eye = self.settings.orbit_eye()
        if eye is not None:
            self.view.set_orbit_eye(eye)
        for n in self.settings.notices:
            self.notice(n)
        if path is not None:
            self.open_path(path)

    # -- menus -------------------------------------------------------------------------------------
    def _build_menus(self) -> None:
        K = QtGui.QKeySequence
        m = self.menuBar().addMenu("&File")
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
        e = self.menuBar().addMenu("&Edit")
        self.act_undo = e.addAction("&Undo", self.history.undo)
        self.act_undo.setShortcuts([K(K.StandardKey.Undo)])
        self.act_redo = e.addAction("&Redo", self.history.redo)
        self.act_redo.setShortcuts([K("Ctrl+Shift+Z"), K("Ctrl+Y")])
        e.addSeparator()
        self.act_defaults = e.addAction("Reset to the &lecture's defaults", self.reset_to_defaults)
        self.history.changed.connect(self._history_changed)
        self._history_changed()
        v = self.menuBar().addMenu("&View")
        self.act_quad = v.addAction("2x2 terms view")
        self.act_quad.setCheckable(True)
        self.act_quad.toggled.connect(self.panel.quad.setChecked)
        self.act_reset = v.addAction("Reset camera", self.reset_camera)
        self.act_reset.setShortcut(K("R"))
        self.act_home = v.addAction("Fit the view (orbit)", self.fit_view)
        self.act_home.setShortcut(K("F"))
        v.addSeparator()
        for dock in self.docks:
            v.addAction(dock.toggleViewAction())
        self.act_docks = v.addAction("Hide all docks", self.toggle_docks)
        self.act_docks.setShortcut(K("Ctrl+D"))
        h = self.menuBar().addMenu("&Help")
        self.act_docs = h.addAction("&Documentation", self.show_docs)
        self.act_docs.setShortcut(K(K.StandardKey.HelpContents))
        self.act_shortcuts = h.addAction("&Keyboard and mouse", self.show_shortcuts)
        h.addAction("&About Shading Lab", self.show_about)
        for a in self.findChildren(QtGui.QAction):
            a.setShortcutContext(QtCore.Qt.ShortcutContext.WindowShortcut)

    def _first_frame(self) -> None:
        """The first frame is on screen: the reader's tokenizer is loaded in the background now."""
        self.view.plotter.frameSwapped.disconnect(self._first_frame)
        self.loader.warm_up()

    def showEvent(self, ev):  # noqa: N802
        """At the first show: the docks' column as wide as its forms want, up to DOCK_SHARE of the
        window, so the view gets most of it at every size (again once the first layout has
        run: Qt may lay the docks out anew after the first show)."""
        super().showEvent(ev)
        if not self._docks_fitted:
            self._docks_fitted = True
            self._fit_docks()
            QtCore.QTimer.singleShot(0, self._fit_docks)

    def _fit_docks(self, limit: int | None = None) -> None:
        want = self.panel.widget().widget().sizeHint().width() + 30
        width = min(want, int(DOCK_SHARE * self.width())) if limit is None else limit
        self.resizeDocks([self.panel], [width], QtCore.Qt.Orientation.Horizontal)

    def resizeEvent(self, ev):  # noqa: N802
        """A narrower window narrows the docks' column too, to DOCK_SHARE of it at most (Qt
        alone would take it all from the view)."""
        super().resizeEvent(ev)
        limit = int(DOCK_SHARE * self.width())
        if self._docks_fitted and ev.size().width() < ev.oldSize().width() and self.panel.width() > limit:
            self._fit_docks(limit)

    def _history_changed(self) -> None:
        self.act_undo.setEnabled(self.history.can_undo())
        self.act_redo.setEnabled(self.history.can_redo())

    def _rebuild_recent(self) -> None:
        self.recent_menu.clear()
        files = self.settings.recent_files()
        for i, p in enumerate(files):
            a = self.recent_menu.addAction(recent_label(i, p))
            a.setToolTip(p)
            a.setData(p)
            a.triggered.connect(lambda _=False, p=p: self.open_path(p))
        self.recent_menu.setEnabled(bool(files))

    def _update_status(self) -> None:
        self.statusBar().show_mesh(self.view.mesh)
        self.statusBar().show_normals(self.state.normals_source)

    def _frame(self, ms: float) -> None:
        self.statusBar().show_frame(ms, self.view.stand_in_shown)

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
        return self._loaded(mesh, None, path)

    def _prepare(self, mesh, stop) -> MeshPlan | None:
        """In the loader's thread: how `mesh` goes on screen (`render.mesh_plan`: checked, and a
        heavy mesh's stand-in made there, so that the GUI thread only swaps it in); None when
        `stop()` says the load was cancelled."""
        try:
            return plan_mesh(mesh, self.state, self.budget, stop)
        except Stopped:
            return None

    def show_mesh(self, mesh, title: str, plan: MeshPlan | None = None) -> None:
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
        self.setWindowTitle(f"Shading Lab - {title}")
        self.readout.show_probe(None)
        self._update_status()
        self.mesh_changed.emit(mesh)

    def _loaded(self, mesh, plan: MeshPlan | None, path: str) -> bool:
        t0 = time.perf_counter()
        try:
            self.show_mesh(mesh, os.path.basename(path), plan)
        except Exception as e:  # noqa: BLE001 -- the mesh was refused: keep the previous model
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
        eye = self.view.orbit_eye if self.state.camera == "orbit" else None
        dlg = ExportDialog(self.view.mesh, self.state, self.view.viewport_size(), self.settings.last_folder(), self,
                           orbit_eye=eye)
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

    def _interacting(self, flag: bool) -> None:
        """A slider is held (or let go): the stand-in draws a large mesh, and the drag is one
        undo step."""
        (self.history.begin_gesture if flag else self.history.end_gesture)()
        views = [self.view] + (list(self.quad.views) if self.quad is not None else [])
        for v in views:
            v.set_interacting(flag)

    def _picked(self, probe) -> None:
        self.readout.show_probe(probe)
        if probe is None:
            self.statusBar().showMessage("no surface under the pointer", 3000)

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
        """Orbit: back to the fitted view.  Course: the viewer c back at the lecture's."""
        if self.state.camera == "course":
            self.state.camera_position = FIELDS["camera_position"][0]
        self.view.reset_camera()
        if self.quad is not None:
            self.quad.reset_camera()

    def fit_view(self) -> None:
        """The orbit camera where the model fits the view (the course camera has nothing to fit)."""
        if self.state.camera != "orbit":
            self.statusBar().showMessage("the course camera is fixed: switch to orbit to move the view", 4000)
            return
        self.view.home()
        if self.quad is not None:
            self.quad.set_orbit_eye(self.view.orbit_eye)

    def reset_to_defaults(self) -> None:
        """Every shading setting back to the lecture's (undoable)."""
        self.state.reset()
        self.statusBar().showMessage("every shading setting is the lecture's again (Ctrl+Z undoes)", 5000)

    def toggle_docks(self) -> None:
        """Hide every dock, or show again the ones that were shown."""
        shown = [d for d in self.docks if d.isVisible()]
        if shown:
            self._hidden_docks = shown
            for d in shown:
                d.hide()
            self.act_docks.setText("Show the docks")
        else:
            for d in self._hidden_docks or self.docks:
                d.show()
            self.act_docks.setText("Hide all docks")

    def show_about(self) -> QtWidgets.QMessageBox:
        box = AboutDialog(self.view.plotter.render_window, self)
        box.open()
        self.about_box = box
        return box

    def show_shortcuts(self) -> QtWidgets.QDialog:
        dlg = ShortcutsDialog(self.findChildren(QtGui.QAction), self)
        dlg.open()
        self.shortcuts_dialog = dlg
        return dlg

    def show_docs(self) -> QtWidgets.QDialog:
        dlg = DocsWindow(self)
        dlg.show()
        self.docs_window = dlg
        return dlg

    def set_quad_view(self, on: bool) -> None:
        """Show the 2x2 view of ambient, diffuse, specular and sum (or the single view)."""
        with signals_blocked(self.act_quad):
            self.act_quad.setChecked(on)
        if on and self.quad is None:
            self.quad = QuadView(self.state, self.central, budget=self.budget, stills=self.stills)
            self.quad.hint.connect(lambda t: self.statusBar().showMessage(t, 4000))
            self.stack.addWidget(self.quad)
            self.stack.setCurrentWidget(self.quad)
            QtWidgets.QApplication.processEvents()
            if self.view.plan is not None:
                self.quad.set_mesh(self.view.plan)
            self.quad.set_overlays(self.panel.overlays())
            self.quad.set_orbit_eye(self.view.orbit_eye)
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
        self.settings.set_orbit_eye(None if self.view.at_home else self.view.orbit_eye)
        self.settings.sync()

    def closeEvent(self, ev):  # noqa: N802
        if not self._closing:
            self._closing = True
            self.loader.cancel()
            self.loader.wait(10000)
            self.save_settings()
            self._unsubscribe()
            self.history.detach()
            self.panel.detach()
            if self.quad is not None:
                self.set_quad_view(False)
            self.view.close_view()
            self.stills.close()
        super().closeEvent(ev)


# -- entry point ------------------------------------------------------------------------------------------
def start(path: str, settings: AppSettings | None = None, restore_state: bool = True):
    """The Qt application and its window on `path`, shown: (app, window).

    Start-up (the imports, the window) makes hundreds of thousands of objects that live as
    long as the program, and almost no garbage: `shading-lab` turns the cycle collector off
    before it imports the window, and once the window is shown they are frozen
    (`gc.freeze`), so that no later collection walks them all again.  Such a full collection
    holds the interpreter for longer than a frame, and one came in the middle of a load,
    stalling the event loop."""
    app = QtWidgets.QApplication.instance() or QtWidgets.QApplication([sys.argv[0]])
    app.setApplicationName("Shading Lab")
    app.setOrganizationName("ShadingLab")
    win = MainWindow(path, settings=settings, restore_state=restore_state)
    win.show()
    gc.freeze()
    gc.enable()
    return app, win


def run(path: str, settings_path: str | None = None) -> int:
    """Start the Qt application with one window on `path` (`start`); when it closes, end the process.

    Everything the window keeps (settings, state, views) is written when it closes; what is
    left is the interpreter's own teardown of the VTK, Qt and NumPy objects, which takes
    about a second and saves nothing, so the process ends at once instead (`os._exit`, after
    the output is flushed)."""
    app, _win = start(path, AppSettings(settings_path) if settings_path else None)
    code = int(app.exec())
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)
