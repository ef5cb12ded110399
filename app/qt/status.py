"""The window's status bar: messages that are never cut off, and short counters on the right.

A message wider than the room left of the counters is shown elided, whole in the tooltip;
the counters (vertices and faces, the normals source, the last frame) are short, with the
long form (the box centre and lengths) in their tooltips.
"""
from __future__ import annotations

from typing import TYPE_CHECKING, Callable

from PySide6 import QtCore, QtGui, QtWidgets

from .language import again, mark, tr

if TYPE_CHECKING:
    from meshio_course.mesh import CourseMesh

__all__ = ["StatusBar"]

_C = "StatusBar"
# the normals sources (core.options.NORMALS_SOURCES) as the counter names them
_SOURCES = {name: name for name in (mark(_C, "file"), mark(_C, "constant"), mark(_C, "area"), mark(_C, "angle"),
                                    mark(_C, "max"))}


class StatusBar(QtWidgets.QStatusBar):
    def __init__(self, parent: QtWidgets.QWidget | None = None):
        super().__init__(parent)
        self.message_label = QtWidgets.QLabel("")
        self.message_label.setObjectName("status_message")
        self.message_label.setSizePolicy(QtWidgets.QSizePolicy.Policy.Ignored,
                                         QtWidgets.QSizePolicy.Policy.Preferred)
        self.addWidget(self.message_label, 1)
        self.counts = QtWidgets.QLabel(tr(_C, "no model"))
        self.normals = QtWidgets.QLabel("")
        self.frame = QtWidgets.QLabel("")
        for w in (self.counts, self.normals, self.frame):
            self.addPermanentWidget(w)
        self.full_text = ""
        self._make: Callable[[], str] | None = None     # how the message is made again in another language
        self._timer = QtCore.QTimer(self)
        self._timer.setSingleShot(True)
        self._timer.timeout.connect(lambda: self.show_text(""))

    def show_text(self, text: str, ms: int = 0) -> None:
        """Show `text` (for `ms` milliseconds; 0: until the next one), elided to fit, whole in
        the tooltip."""
        self._make = None
        self._show(text, ms)

    def show_made(self, make: Callable[[], str], ms: int = 0) -> None:
        """Show `make()`, and `make()` again when the language changes: for a message whose words
        alone do not say how it was made (two files of one name and one error read the same)."""
        self._show(make(), ms)
        self._make = make

    def _show(self, text: str, ms: int) -> None:
        self.full_text = text
        self._fit()
        if ms:
            self._timer.start(ms)
        else:
            self._timer.stop()

    def showMessage(self, text: str, timeout: int | None = 0) -> None:  # noqa: N802 (Qt's name)
        self.show_text(text, timeout or 0)

    def currentMessage(self) -> str:  # noqa: N802
        return self.full_text

    def _fit(self) -> None:
        metrics = QtGui.QFontMetrics(self.message_label.font())
        width = max(self.message_label.width(), 40)
        self.message_label.setText(metrics.elidedText(self.full_text, QtCore.Qt.TextElideMode.ElideMiddle, width))
        self.message_label.setToolTip(self.full_text)

    def resizeEvent(self, ev: QtGui.QResizeEvent) -> None:  # noqa: N802
        super().resizeEvent(ev)
        self._fit()

    def show_mesh(self, mesh: CourseMesh | None) -> None:
        if mesh is None:
            self.counts.setText(tr(_C, "no model"))
            self.counts.setToolTip("")
            return
        c, lengths = mesh.bounding_box()
        self.counts.setText(tr(_C, "{points:,} vertices, {faces:,} faces", points=mesh.n_points, faces=mesh.n_faces))
        self.counts.setToolTip(tr(_C, "centre ({x:.6g}, {y:.6g}, {z:.6g}), box {lx:.6g} x {ly:.6g} x {lz:.6g}",
                                  x=c[0], y=c[1], z=c[2], lx=lengths[0], ly=lengths[1], lz=lengths[2]))

    def show_normals(self, source: str) -> None:
        self.normals.setText(tr(_C, "normals: {source}", source=tr(_C, _SOURCES.get(source, source))))
        self.normals.setToolTip(tr(_C, "where the shaded normals come from (Lighting > normals)"))

    def show_frame(self, ms: float, stand_in: bool) -> None:
        self.frame.setText(f"{ms:.0f} ms" + (" LOD" if stand_in else ""))
        self.frame.setToolTip(tr(_C, "the last frame's time, drawn with the level-of-detail stand-in") if stand_in
                              else tr(_C, "the last frame's time"))

    def retranslate(self) -> None:
        """The message shown, in the language installed now (language.retranslate calls this)."""
        ms = self._timer.remainingTime() if self._timer.isActive() else 0
        if self._make is not None:
            self._show(self._make(), ms)
        elif self.full_text:
            self.show_text(again(self.full_text), ms)
