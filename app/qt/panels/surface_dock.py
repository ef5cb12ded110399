"""The Surface dock: show an exact surface (teapot patches, parametric, implicit) at a chosen detail.

`SurfacePanel(window)` offers the built-ins of `render.tessellation.LADDERS` and a Detail
control: "automatic" (default) or a fixed level of that surface's ladder.

* A fixed level shows `mesher(name)(level)` at once.
* Automatic runs `render.tessellation.choose_level(name, state, viewport size)` on the GUI
  thread (it renders offscreen, and VTK must not render from a worker thread while
  the GUI renders) behind a window-modal QProgressDialog fed by choose_level's
  `progress` callback, which also pumps the event loop; Cancel raises inside the
  callback, the exception is caught here and the model on screen stays.
* The chosen level and why (`DetailChoice.reason`) go to the panel's label and,
  through `message`, to the status bar.  "Re-choose" runs the choice again at the
  current state and window size; nothing re-chooses on a state change by itself.

Show / Re-choose put a surface on screen; once one is on screen, changing the
surface or the detail applies at once.  The panel never touches VTK: it calls the
window's view (`window.view.set_mesh`, and the 2x2 view's `set_mesh` when open)
and reports through signals: `shown(mesh)`, `message(str)`, `error(str)`.
"""
from __future__ import annotations

import time
from typing import Any

from PySide6 import QtCore, QtWidgets

from ...render.tessellation import LADDERS, DetailChoice, choose_level, fixed_levels, mesher
from ..signals import signals_blocked
from ..widgets import Combo

__all__ = ["SurfacePanel", "SURFACE_LABELS", "AUTOMATIC"]

AUTOMATIC = "automatic"

SURFACE_LABELS = {
    "teapot": "teapot (Bezier)",
    "sphere-uv": "sphere (u, v)",
    "torus-uv": "torus (u, v)",
    "ellipsoid-uv": "ellipsoid (u, v)",
    "sphere": "sphere (implicit)",
    "torus": "torus (implicit)",
    "ellipsoid": "ellipsoid (implicit)",
    "sphere-tetra": "sphere (subdivided tetrahedron)",
}


def level_label(name: str, level: int) -> str:
    """What a level means for surface `name` (the ladders' units)."""
    if name == "teapot":
        return f"level {level} ({level} x {level} cells per patch)"
    if name.endswith("-uv"):
        return f"level {level} ({level} x {2 * level} samples in u, v)"
    if name == "sphere-tetra":
        return f"level {level} ({4 * 4 ** level} triangles)"
    return f"level {level} ({level} grid samples per axis)"


class _Cancelled(Exception):
    """Raised from choose_level's progress callback when the user presses Cancel."""


class SurfacePanel(QtWidgets.QDockWidget):
    """Dock: exact surface, detail (automatic or a fixed level), Show, Re-choose."""

    shown = QtCore.Signal(object)       # the CourseMesh now on screen
    message = QtCore.Signal(str)        # one line for the status bar
    error = QtCore.Signal(str)          # one line for a message box

    def __init__(self, window: Any, parent: QtWidgets.QWidget | None = None):
        super().__init__("Surface", parent if parent is not None else window)
        self.setObjectName("SurfacePanel")
        self.main: Any = window             # the MainWindow (QWidget.window() keeps its meaning)
        self.busy = False
        self.progress_dialog: QtWidgets.QProgressDialog | None = None
        self.choice: DetailChoice | None = None     # the last automatic choice
        self.shown_mesh = None              # the mesh this panel put on screen
        self.shown_what: tuple[str, int | str] | None = None   # (name, level or AUTOMATIC)
        self.shown_level: int | None = None
        self._makers: dict = {}

        body = QtWidgets.QWidget()
        form = QtWidgets.QFormLayout(body)
        self.surface = Combo()
        self.surface.setObjectName("surface_name")
        for name in LADDERS:
            self.surface.addItem(SURFACE_LABELS.get(name, name), name)
        self.detail = Combo()
        self.detail.setObjectName("surface_detail")
        for combo in (self.surface, self.detail):   # long item texts must not widen the dock
            combo.setSizeAdjustPolicy(QtWidgets.QComboBox.SizeAdjustPolicy.AdjustToMinimumContentsLengthWithIcon)
            combo.setMinimumContentsLength(12)
        self.surface.setToolTip("an exact surface: Newell's Bezier teapot, or a parametric (u, v) or "
                                "implicit sphere, torus or ellipsoid 1:2:3")
        self.detail.setToolTip("automatic: the coarsest level whose picture at this window size and view "
                               "differs from a much finer one by at most 1/255 mean and 8/255 max")
        buttons = QtWidgets.QWidget()
        hb = QtWidgets.QHBoxLayout(buttons)
        hb.setContentsMargins(0, 0, 0, 0)
        self.show_button = QtWidgets.QPushButton("Show")
        self.show_button.setToolTip("show the surface at the chosen detail instead of the mesh file")
        self.rechoose_button = QtWidgets.QPushButton("Re-choose")
        self.rechoose_button.setToolTip("choose the level again for the current view and window size")
        hb.addWidget(self.show_button)
        hb.addWidget(self.rechoose_button)
        self.info = QtWidgets.QLabel("showing the mesh file; press Show for an exact surface")
        self.info.setObjectName("surface_info")
        self.info.setWordWrap(True)
        self.info.setSizePolicy(QtWidgets.QSizePolicy.Policy.Ignored, QtWidgets.QSizePolicy.Policy.Preferred)
        self.info.setTextInteractionFlags(QtCore.Qt.TextInteractionFlag.TextSelectableByMouse)
        form.addRow("surface", self.surface)
        form.addRow("detail", self.detail)
        form.addRow("", buttons)
        form.addRow(self.info)
        scroll = QtWidgets.QScrollArea()        # the dock may shrink: its form scrolls
        scroll.setWidgetResizable(True)
        scroll.setWidget(body)
        self.setWidget(scroll)

        self._fill_levels(self.surface.currentData(), AUTOMATIC)
        self.surface.currentIndexChanged.connect(self._surface_changed)
        self.detail.currentIndexChanged.connect(self._detail_changed)
        self.show_button.clicked.connect(self.apply)
        self.rechoose_button.clicked.connect(self.rechoose)
        self._update_buttons()

    # -- controls --------------------------------------------------------------------------
    @property
    def name(self) -> str:
        return self.surface.currentData()

    @property
    def level(self) -> int | str:
        """The Detail control: AUTOMATIC or a fixed level."""
        return self.detail.currentData()

    def _fill_levels(self, name: str, keep) -> None:
        ladder = fixed_levels(name)
        if keep != AUTOMATIC and keep not in ladder:
            keep = min(ladder, key=lambda lv: abs(lv - int(keep)))
        with signals_blocked(self.detail):
            self.detail.clear()
            self.detail.addItem("automatic", AUTOMATIC)
            for lv in ladder:
                self.detail.addItem(level_label(name, lv), lv)
            self.detail.setCurrentIndex(max(self.detail.findData(keep), 0))

    def _set_controls(self, name: str, level) -> None:
        with signals_blocked(self.surface):
            self.surface.setCurrentIndex(self.surface.findData(name))
        self._fill_levels(name, level)
        self._update_buttons()

    def _surface_changed(self, _index: int) -> None:
        self._fill_levels(self.name, self.level if self.level is not None else AUTOMATIC)
        self._update_buttons()
        if self.on_screen():
            self.apply()

    def _detail_changed(self, _index: int) -> None:
        self._update_buttons()
        if self.on_screen():
            self.apply()

    def _update_buttons(self) -> None:
        self.show_button.setEnabled(not self.busy)
        self.rechoose_button.setEnabled(not self.busy and self.level == AUTOMATIC)

    def on_screen(self) -> bool:
        """True while the mesh in the main view is the one this panel put there."""
        return self.shown_mesh is not None and self.main.view.mesh is self.shown_mesh

    # -- actions ------------------------------------------------------------------------------
    def apply(self) -> bool:
        """Show the selected surface at the selected detail. False if cancelled or refused."""
        if self.busy:
            return False
        if self.level == AUTOMATIC:
            return self.rechoose()
        name, level = self.name, int(self.level)
        try:
            mesh = self._maker(name)(level)
        except Exception as e:  # noqa: BLE001 -- a one-line error, the model on screen stays
            return self._failed(name, e)
        if not self._show(mesh, name, level):
            return False
        self.choice = None
        text = f"{name}: fixed {level_label(name, level)}, {mesh.n_faces} triangles"
        self.info.setText(text)
        self.message.emit(text)
        return True

    def rechoose(self) -> bool:
        """Choose the level automatically for the current view and size, then show it."""
        if self.busy:
            return False
        name = self.name
        ladder = LADDERS[name][0]
        size = self.main.view.viewport_size()
        state = self.main.state.copy()    # the choice sees one state, whatever happens meanwhile
        dlg = QtWidgets.QProgressDialog(f"Choosing the detail of {name} at {size[0]}x{size[1]}: "
                                        f"rendering the reference (level {LADDERS[name][1]})...",
                                        "Cancel", 0, len(ladder), self.main)
        dlg.setWindowTitle("Shading Lab: detail")
        dlg.setWindowModality(QtCore.Qt.WindowModality.WindowModal)
        dlg.setMinimumDuration(0)
        dlg.setAutoClose(False)
        dlg.setAutoReset(False)
        self.progress_dialog = dlg
        self.busy = True
        self._update_buttons()

        def progress(done: int, total: int) -> None:
            dlg.setMaximum(total)
            dlg.setValue(done)
            dlg.setLabelText(f"Choosing the detail of {name}: tried {done} of {total} levels...")
            QtWidgets.QApplication.processEvents()
            if dlg.wasCanceled():
                raise _Cancelled

        t0 = time.perf_counter()
        try:
            dlg.show()
            dlg.setValue(0)
            QtWidgets.QApplication.processEvents()
            choice = choose_level(name, state, size, progress=progress)
            mesh = self._maker(name)(choice.level)
        except _Cancelled:
            self._cancelled(name)
            return False
        except Exception as e:  # noqa: BLE001 -- a one-line error, the model on screen stays
            return self._failed(name, e)
        finally:
            self.busy = False
            dlg.reset()
            dlg.close()
            dlg.deleteLater()
            self.progress_dialog = None
            self._update_buttons()
        seconds = time.perf_counter() - t0
        if not self._show(mesh, name, AUTOMATIC, choice.level):
            return False
        self.choice = choice
        tried = ", ".join(str(r["level"]) for r in choice.rows)
        self.info.setText(f"{name}: automatic chose level {choice.level} ({mesh.n_faces} triangles) "
                          f"in {seconds:.1f} s (tried {tried}): {choice.reason}")
        self.message.emit(f"{name}: automatic detail: {choice.reason}")
        return True

    # -- helpers ---------------------------------------------------------------------------------
    def _maker(self, name: str):
        if name not in self._makers:
            self._makers[name] = mesher(name)
        return self._makers[name]

    def _show(self, mesh, name: str, what, level: int | None = None) -> bool:
        """Put `mesh` in the main view (and the 2x2 view); on refusal keep the previous model."""
        shown_level = int(level if level is not None else what)
        try:
            self.main.show_mesh(mesh, f"{name} (level {shown_level})")
        except Exception as e:  # noqa: BLE001 -- the scene refused it
            return self._failed(name, e)
        self.shown_mesh = mesh
        self.shown_what = (name, what)
        self.shown_level = shown_level
        self.shown.emit(mesh)
        return True

    def _restore_controls(self) -> None:
        """After a cancel or a failure: the controls say what is on screen again."""
        if self.on_screen() and self.shown_what is not None:
            self._set_controls(*self.shown_what)

    def _cancelled(self, name: str) -> None:
        self._restore_controls()
        text = f"{name}: choosing the detail was cancelled; the model on screen stays"
        self.info.setText(text)
        self.message.emit(text)

    def _failed(self, name: str, e: Exception) -> bool:
        self._restore_controls()
        first = str(e).strip().splitlines()[0] if str(e).strip() else type(e).__name__
        text = f"{name}: cannot show the surface: {first}"
        self.info.setText(text)
        self.error.emit(text)
        return False
