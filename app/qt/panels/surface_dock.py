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
window (`main.show_mesh`, which puts it in the view and in the 2x2 view when open)
and reports through signals: `shown(mesh)`, `message(str)`, `error(str)`.
"""
from __future__ import annotations

import time
from typing import Any

from PySide6 import QtCore, QtWidgets

from ...render.tessellation import LADDERS, DetailChoice, choose_level, fixed_levels, mesher
from ..language import from_templates, mark, tr
from ..signals import signals_blocked
from ..widgets import Combo

__all__ = ["SurfacePanel", "SURFACE_LABELS", "AUTOMATIC"]

AUTOMATIC = "automatic"
_C = "SurfacePanel"

SURFACE_LABELS = {
    "teapot": mark(_C, "teapot (Bezier)"),
    "sphere-uv": mark(_C, "sphere (u, v)"),
    "torus-uv": mark(_C, "torus (u, v)"),
    "ellipsoid-uv": mark(_C, "ellipsoid (u, v)"),
    "sphere": mark(_C, "sphere (implicit)"),
    "torus": mark(_C, "torus (implicit)"),
    "ellipsoid": mark(_C, "ellipsoid (implicit)"),
    "sphere-tetra": mark(_C, "sphere (subdivided tetrahedron)"),
}


def level_label(name: str, level: int) -> str:
    """What a level means for surface `name` (the ladders' units)."""
    if name == "teapot":
        return tr(_C, "level {level} ({level} x {level} cells per patch)", level=level)
    if name.endswith("-uv"):
        return tr(_C, "level {level} ({level} x {twice} samples in u, v)", level=level, twice=2 * level)
    if name == "sphere-tetra":
        return tr(_C, "level {level} ({n} triangles)", level=level, n=4 * 4 ** level)
    return tr(_C, "level {level} ({level} grid samples per axis)", level=level)


_SHORT = (mark(_C, "teapot"), mark(_C, "sphere-uv"), mark(_C, "torus-uv"), mark(_C, "ellipsoid-uv"),
          mark(_C, "sphere"), mark(_C, "torus"), mark(_C, "ellipsoid"), mark(_C, "sphere-tetra"))


# the reasons render.tessellation.choose_level gives for its choice
_REASONS = (mark(_C, "level {level} ({n} triangles) is the coarsest whose interior pixels differ from level "
                     "{reference} by mean {mean}/255 <= {mean_tol}/255 and max {worst}/255 <= {max_tol}/255 at {size}"),
            mark(_C, "no level up to {level} meets the bound (finest: mean {mean}/255, max {worst}/255): "
                     "using level {last}"))


def reason_text(reason: str) -> str:
    """The automatic detail's reason in the window's language."""
    return from_templates(_C, _REASONS, reason)


def short_name(name: str) -> str:
    """A built-in surface's key (teapot, sphere-uv, ...) as messages name it, in the window's language."""
    return tr(_C, name)


def surface_label(name: str) -> str:
    """A built-in surface's name on screen, in the window's language."""
    return tr(_C, SURFACE_LABELS[name]) if name in SURFACE_LABELS else name


class _Cancelled(Exception):
    """Raised from choose_level's progress callback when the user presses Cancel."""


class SurfacePanel(QtWidgets.QDockWidget):
    """Dock: exact surface, detail (automatic or a fixed level), Show, Re-choose."""

    shown = QtCore.Signal(object)       # the CourseMesh now on screen
    message = QtCore.Signal(str)        # one line for the status bar
    error = QtCore.Signal(str)          # one line for a message box

    def __init__(self, window: Any, parent: QtWidgets.QWidget | None = None):
        super().__init__(tr(_C, "Surface"), parent if parent is not None else window)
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
            self.surface.addItem(surface_label(name), name)
        self.detail = Combo()
        self.detail.setObjectName("surface_detail")
        for combo in (self.surface, self.detail):   # long item texts must not widen the dock
            combo.setSizeAdjustPolicy(QtWidgets.QComboBox.SizeAdjustPolicy.AdjustToMinimumContentsLengthWithIcon)
            combo.setMinimumContentsLength(12)
        self.surface.setToolTip(tr(_C, "an exact surface: Newell's Bezier teapot, or a parametric (u, v) or "
                                   "implicit sphere, torus or ellipsoid 1:2:3"))
        self.detail.setToolTip(tr(_C, "automatic: the coarsest level whose picture at this window size and view "
                                  "differs from a much finer one by at most 1/255 mean and 8/255 max"))
        buttons = QtWidgets.QWidget()
        hb = QtWidgets.QHBoxLayout(buttons)
        hb.setContentsMargins(0, 0, 0, 0)
        self.show_button = QtWidgets.QPushButton(tr(_C, "Show"))
        self.show_button.setToolTip(tr(_C, "show the surface at the chosen detail instead of the mesh file"))
        self.rechoose_button = QtWidgets.QPushButton(tr(_C, "Re-choose"))
        self.rechoose_button.setToolTip(tr(_C, "choose the level again for the current view and window size"))
        hb.addWidget(self.show_button)
        hb.addWidget(self.rechoose_button)
        self.info = QtWidgets.QLabel(tr(_C, "showing the mesh file; press Show for an exact surface"))
        self.info.setObjectName("surface_info")
        self.info.setWordWrap(True)
        self.info.setSizePolicy(QtWidgets.QSizePolicy.Policy.Ignored, QtWidgets.QSizePolicy.Policy.Preferred)
        self.info.setTextInteractionFlags(QtCore.Qt.TextInteractionFlag.TextSelectableByMouse)
        form.addRow(tr(_C, "surface"), self.surface)
        form.addRow(tr(_C, "detail"), self.detail)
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
            self.detail.addItem(tr(_C, "automatic"), AUTOMATIC)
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
        text = tr(_C, "{name}: fixed {level}, {n} triangles", name=short_name(name), level=level_label(name, level),
                  n=mesh.n_faces)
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
        dlg = QtWidgets.QProgressDialog(tr(_C, "Choosing the detail of {name} at {w}x{h}: rendering the reference "
                                           "(level {level})...", name=short_name(name), w=size[0], h=size[1],
                                           level=LADDERS[name][1]),
                                        tr(_C, "Cancel"), 0, len(ladder), self.main)
        dlg.setWindowTitle(tr(_C, "Shading Lab: detail"))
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
            dlg.setLabelText(tr(_C, "Choosing the detail of {name}: tried {done} of {total} levels...",
                                name=short_name(name), done=done, total=total))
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
        self.info.setText(tr(_C, "{name}: automatic chose level {level} ({n} triangles) in {seconds:.1f} s "
                             "(tried {tried}): {reason}", name=short_name(name), level=choice.level,
                             n=mesh.n_faces, seconds=seconds, tried=tried, reason=reason_text(choice.reason)))
        self.message.emit(tr(_C, "{name}: automatic detail: {reason}", name=short_name(name),
                             reason=reason_text(choice.reason)))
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
            self.main.show_mesh(mesh, tr(_C, "{name} (level {level})", name=short_name(name), level=shown_level))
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
        text = tr(_C, "{name}: choosing the detail was cancelled; the model on screen stays",
                  name=short_name(name))
        self.info.setText(text)
        self.message.emit(text)

    def _failed(self, name: str, e: Exception) -> bool:
        self._restore_controls()
        first = str(e).strip().splitlines()[0] if str(e).strip() else type(e).__name__
        text = tr(_C, "{name}: cannot show the surface: {why}", name=short_name(name), why=first)
        self.info.setText(text)
        self.error.emit(text)
        return False
