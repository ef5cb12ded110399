"""The Shading Lab window (`shading-lab [FILE]`): the view, the docks, the menus, the status bar.

`MainWindow(path=None, state=None, settings=None)` shows `path` in a `SceneView`, with the
`LightingPanel` (tabbed with the Surface dock) and the `PointReadout` docked on the right:
the docks shrink (their forms scroll), hide (View menu, Ctrl+D for all) and leave the view
most of the window.  The window owns the one `ShadingState`; the panels edit it, the scene
follows it, and `StateHistory` makes every change undoable (Edit > Undo, Ctrl+Z; a slider
drag is one step).  Files: File > Open (Ctrl+O), Open Recent (last 10), Reload (F5),
Export Screenshot (Ctrl+Shift+S), Quit (Ctrl+Q), or drop a file on the window: the files part
is `window_files.WindowFiles`, the window's base; the menus are `menus.py`.  A bad file shows
in a (non-blocking) message box, kept in `last_message`, that it could not be opened and why,
in the window's language, with the reader's one line as the detail; the model on screen stays.  Geometry, last folder,
recent files, the state and the orbit camera's view persist through `AppSettings`.  View >
Language switches between English and Korean live (`language.py`; remembered).

`run(path, settings_path)` starts the Qt application with one window (what
`shading-lab FILE` does once a display is known to work).
"""
from __future__ import annotations

import gc
import os
import sys
from typing import cast

from PySide6 import QtCore, QtGui, QtWidgets

from ..core.options import STATE_OPTIONS
from ..core.state import ShadingState
from ..render.lod import FrameBudget
from .help import AboutDialog, DocsWindow, ShortcutsDialog
from .history import StateHistory
from .language import (
    current_language,
    from_templates,
    initial_language,
    mark,
    retranslate,
    set_language,
    tr,
    use_hangul_font,
)
from .loading import MeshLoader
from .menus import EditKeys, build_menus
from .panels.lighting_dock import LightingPanel
from .panels.readout import PointReadout
from .panels.surface_dock import SurfacePanel
from .settings import NOTICES, AppSettings
from .signals import signals_blocked
from .status import StatusBar
from .still_frames import StillFrames
from .view import QuadView, SceneView
from .window_files import WindowFiles

__all__ = ["MainWindow", "start", "run", "DOCK_SHARE"]

DOCK_SHARE = 0.38         # the docks' column takes at most this share of the window at first
LIGHTING_SHARE = 0.64     # of the column's height, the Lighting dock's at first (the readout scrolls)
_C = "MainWindow"
# what the error heat map says of the surface it compares with (render.overlays, meshio_course.surfaces)
_SURFACES = (mark("surfaces", "sphere"), mark("surfaces", "Bezier teapot"),
             mark("surfaces", "no analytic surface is known for this mesh"))


class MainWindow(WindowFiles):
    """Shading Lab's main window; see the module docstring."""

    # made by menus.build_menus
    act_open: QtGui.QAction
    act_reload: QtGui.QAction
    act_export: QtGui.QAction
    act_open_state: QtGui.QAction
    act_save_state: QtGui.QAction
    act_quit: QtGui.QAction
    act_undo: QtGui.QAction
    act_redo: QtGui.QAction
    act_defaults: QtGui.QAction
    act_quad: QtGui.QAction
    act_reset: QtGui.QAction
    act_home: QtGui.QAction
    act_docks: QtGui.QAction
    act_docs: QtGui.QAction
    act_shortcuts: QtGui.QAction
    language_actions: dict[str, QtGui.QAction]      # View > Language, by language code
    edit_keys: EditKeys

    def __init__(self, path: str | os.PathLike | None = None, state: ShadingState | None = None,
                 settings: AppSettings | None = None, restore_state: bool = True):
        super().__init__()
        self.language_actions = {}
        self.settings = settings if settings is not None else AppSettings()
        set_language(initial_language(self.settings.language()))
        use_hangul_font(cast(QtWidgets.QApplication, QtWidgets.QApplication.instance()))
        self.setWindowTitle(tr(_C, "Shading Lab"))
        self.setAcceptDrops(True)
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
        self.readout.set_light_count(len(self.state.lights))
        self.panel.reset_camera_requested.connect(self.reset_camera)
        self.panel.quad_view_toggled.connect(self.set_quad_view)
        self.panel.overlays_changed.connect(self._overlays)
        self.panel.message.connect(lambda t: self.statusBar().showMessage(t, 6000))
        self.panel.state_file.connect(self._state_file)
        self.panel.error.connect(self.show_error)
        self.panel.interacting.connect(self._interacting)
        self.surface.message.connect(lambda t: self.statusBar().showMessage(t, 10000))
        self.surface.error.connect(self.show_error)

        # -- loading ---------------------------------------------------------------------------
        self.loader = MeshLoader(self, prepare=self._prepare)
        self.loader.loaded.connect(self._loaded)
        self.loader.failed.connect(lambda error, p: self.show_file_error(error))
        self.loader.cancelled.connect(
            lambda p: self.statusBar().showMessage(tr(_C, "loading {path} cancelled", path=p), 5000))
        self.view.plotter.frameSwapped.connect(self._first_frame)

        self.setStatusBar(StatusBar(self))
        build_menus(self)
        self._check_language()
        self._unsubscribe = self.state.subscribe(self._state_changed)
        self._update_status()

        geometry = self.settings.geometry()
        if geometry is None or not self.restoreGeometry(geometry):
            if geometry is not None:
                self.settings.notices.append(
                    tr(_C, "settings: the saved window geometry is invalid; using the default"))
            self.resize(1200, 760)
        eye = self.settings.orbit_eye()
        if eye is not None:
            self.view.set_orbit_eye(eye)
        for n in self.settings.notices:
            self.notice(from_templates("AppSettings", NOTICES, n))
        if path is not None:
            self.open_path(path)

    def _first_frame(self) -> None:
        """The first frame is on screen: the reader's tokenizer is loaded in the background now."""
        self.view.plotter.frameSwapped.disconnect(self._first_frame)
        self.loader.warm_up()

    def showEvent(self, ev: QtGui.QShowEvent) -> None:  # noqa: N802
        """At the first show: the docks' column as wide as its forms want, up to DOCK_SHARE of the
        window, so the view gets most of it at every size (again once the first layout has
        run: Qt may lay the docks out anew after the first show)."""
        super().showEvent(ev)
        if not self._docks_fitted:
            self._docks_fitted = True
            self._fit_docks()
            QtCore.QTimer.singleShot(0, self._fit_docks)

    def _fit_docks(self, limit: int | None = None) -> None:
        form = cast(QtWidgets.QScrollArea, self.panel.widget()).widget()
        assert form is not None
        want = form.sizeHint().width() + 30
        width = min(want, int(DOCK_SHARE * self.width())) if limit is None else limit
        self.resizeDocks([self.panel], [width], QtCore.Qt.Orientation.Horizontal)
        if limit is None:       # the Lighting dock the larger share of the column: its top in sight
            h = self.panel.height() + self.readout.height()
            self.resizeDocks([self.panel, self.readout], [int(LIGHTING_SHARE * h), h - int(LIGHTING_SHARE * h)],
                             QtCore.Qt.Orientation.Vertical)

    def resizeEvent(self, ev: QtGui.QResizeEvent) -> None:  # noqa: N802
        """A narrower window narrows the docks' column too, to DOCK_SHARE of it at most (Qt
        alone would take it all from the view)."""
        super().resizeEvent(ev)
        limit = int(DOCK_SHARE * self.width())
        if self._docks_fitted and ev.size().width() < ev.oldSize().width() and self.panel.width() > limit:
            self._fit_docks(limit)

    def _status(self) -> StatusBar:
        return cast(StatusBar, self.statusBar())

    def _update_status(self) -> None:
        self._status().show_mesh(self.view.mesh)
        self._status().show_normals(self.state.normals_source)

    def _frame(self, ms: float) -> None:
        self._status().show_frame(ms, self.view.stand_in_shown)

    # -- view ---------------------------------------------------------------------------------------------
    def _state_file(self, path: str) -> None:
        """The state was loaded from or saved to `path`: the title names it, unmodified."""
        self.state_path = path
        self.update_title()
        self.setWindowModified(False)

    def _state_changed(self, changed: set[str]) -> None:
        if self.state_path is not None:
            self.setWindowModified(True)           # "[*]" in the title: the state is not the file's now
        if "normals_source" in changed:
            self._update_status()
        if "lights" in changed:
            self.readout.set_light_count(len(self.state.lights))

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
            self.statusBar().showMessage(tr(_C, "no surface under the pointer"), 3000)

    def _overlays(self, flags: dict) -> None:
        self.view.set_overlays(flags)
        if self.quad is not None:
            self.quad.set_overlays(flags)
        stats = self.view.overlay.error_stats
        if flags.get("error") and stats:
            if stats.get("surface") is None:
                self.notice(tr(_C, "normal error: {why}", why=tr("surfaces", stats["why"])))
            else:
                self.statusBar().showMessage(
                    tr(_C, "normal error against the exact {surface}: max {max:.2f} deg, mean {mean:.2f} deg",
                       surface=tr("surfaces", stats["surface"]), max=stats["max_deg"], mean=stats["mean_deg"]),
                    10000)

    def reset_camera(self) -> None:
        """Orbit: back to the fitted view.  Course: the viewer c back at the lecture's."""
        if self.state.camera == "course":
            self.state.camera_position = STATE_OPTIONS["camera_position"].default
        self.view.reset_camera()
        if self.quad is not None:
            self.quad.reset_camera()

    def fit_view(self) -> None:
        """The orbit camera where the model fits the view (the course camera has nothing to fit)."""
        if self.state.camera != "orbit":
            self.statusBar().showMessage(tr(_C, "the course camera is fixed: switch to orbit to move the view"), 4000)
            return
        self.view.home()
        if self.quad is not None:
            self.quad.set_orbit_eye(self.view.orbit_eye)

    def reset_to_defaults(self) -> None:
        """Every shading setting back to the lecture's (undoable)."""
        self.state.reset()
        self.statusBar().showMessage(tr(_C, "every shading setting is the lecture's again (Ctrl+Z undoes)"), 5000)

    def toggle_docks(self) -> None:
        """Hide every dock, or show again the ones that were shown."""
        shown = [d for d in self.docks if d.isVisible()]
        if shown:
            self._hidden_docks = shown
            for d in shown:
                d.hide()
            self.act_docks.setText(tr("menus", "Show the docks"))
        else:
            for d in self._hidden_docks or self.docks:
                d.show()
            self.act_docks.setText(tr("menus", "Hide all docks"))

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

    # -- language ----------------------------------------------------------------------------------------
    def set_language(self, code: str) -> None:
        """View > Language: the window in `code` from now on (and at the next start)."""
        if set_language(code):
            self.settings.set_language(code)
        self._check_language()

    def _check_language(self) -> None:
        for code, a in self.language_actions.items():
            with signals_blocked(a):
                a.setChecked(code == current_language())

    def changeEvent(self, ev: QtCore.QEvent) -> None:  # noqa: N802
        """A translator came or went: every text on the window in the language installed now."""
        if ev.type() == QtCore.QEvent.Type.LanguageChange:
            retranslate(self)
            self._check_language()
        super().changeEvent(ev)

    # -- closing ------------------------------------------------------------------------------------------
    def save_settings(self) -> None:
        self.settings.set_geometry(self.saveGeometry())
        self.settings.set_state(self.state)
        self.settings.set_orbit_eye(None if self.view.at_home else self.view.orbit_eye)
        self.settings.sync()

    def closeEvent(self, ev: QtGui.QCloseEvent) -> None:  # noqa: N802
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
def start(path: str, settings: AppSettings | None = None,
          restore_state: bool = True) -> tuple[QtWidgets.QApplication, MainWindow]:
    """The Qt application and its window on `path`, shown: (app, window).

    Start-up (the imports, the window) makes hundreds of thousands of objects that live as
    long as the program, and almost no garbage: `shading-lab` turns the cycle collector off
    before it imports the window, and once the window is shown they are frozen
    (`gc.freeze`), so that no later collection walks them all again.  Such a full collection
    holds the interpreter for longer than a frame, and one came in the middle of a load,
    stalling the event loop."""
    app = cast(QtWidgets.QApplication, QtWidgets.QApplication.instance() or QtWidgets.QApplication([sys.argv[0]]))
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
    left is the interpreter's own teardown of the VTK, Qt and NumPy objects, which saves
    nothing, so the process ends at once instead (`os._exit`, after the output is flushed;
    what it saves: benchmarks/results/startup.md)."""
    app, _win = start(path, AppSettings(settings_path) if settings_path else None)
    code = int(app.exec())
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)
