"""Small editing widgets the panels are made of: a labelled slider with a spin box, a colour button.

Both follow one rule for two-way binding: `setValue`/`setColor` move the widget
WITHOUT emitting (the state is the source of that value already); only a user's
edit emits `valueChanged`/`colorChanged`.
"""
from __future__ import annotations

import math

from PySide6 import QtCore, QtGui, QtWidgets

__all__ = ["SliderSpin", "ColorButton"]

_STEPS = 1000


class SliderSpin(QtWidgets.QWidget):
    """A slider and a spin box showing one number; linear or logarithmic slider scale."""

    valueChanged = QtCore.Signal(float)
    dragging = QtCore.Signal(bool)        # the slider's handle is held (True) or let go (False)

    def __init__(self, lo: float, hi: float, *, log: bool = False, decimals: int = 3,
                 spin_range: tuple[float, float] | None = None, step: float | None = None,
                 parent: QtWidgets.QWidget | None = None):
        super().__init__(parent)
        if log and lo <= 0:
            raise ValueError("a logarithmic slider needs lo > 0")
        self.lo, self.hi, self.log = float(lo), float(hi), log
        self.slider = QtWidgets.QSlider(QtCore.Qt.Orientation.Horizontal)
        self.slider.setRange(0, _STEPS)
        self.slider.setPageStep(_STEPS // 20)
        self.spin = QtWidgets.QDoubleSpinBox()
        self.spin.setDecimals(decimals)
        slo, shi = spin_range if spin_range else (lo, hi)
        self.spin.setRange(slo, shi)
        self.spin.setSingleStep(step if step is not None else (hi - lo) / 100 if not log else 1.0)
        self.spin.setKeyboardTracking(False)
        self.spin.setMinimumWidth(80)
        lay = QtWidgets.QHBoxLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        lay.addWidget(self.slider, 1)
        lay.addWidget(self.spin)
        self._value = self.lo
        self.slider.valueChanged.connect(self._slider_moved)
        self.slider.sliderPressed.connect(lambda: self.dragging.emit(True))
        self.slider.sliderReleased.connect(lambda: self.dragging.emit(False))
        self.spin.valueChanged.connect(self._spin_changed)

    # -- mapping -----------------------------------------------------------------
    def to_slider(self, v: float) -> int:
        v = min(max(v, self.lo), self.hi)
        if self.log:
            t = (math.log(v) - math.log(self.lo)) / (math.log(self.hi) - math.log(self.lo))
        else:
            t = (v - self.lo) / (self.hi - self.lo)
        return int(round(t * _STEPS))

    def from_slider(self, i: int) -> float:
        t = i / _STEPS
        if self.log:
            return math.exp(math.log(self.lo) + t * (math.log(self.hi) - math.log(self.lo)))
        return self.lo + t * (self.hi - self.lo)

    # -- value ---------------------------------------------------------------------
    def value(self) -> float:
        return self._value

    def setValue(self, v: float) -> None:  # noqa: N802 (Qt naming)
        """Show `v` without emitting valueChanged."""
        self._value = float(v)
        for w, val in ((self.slider, self.to_slider(v)), (self.spin, float(v))):
            w.blockSignals(True)
            w.setValue(val)
            w.blockSignals(False)

    def _slider_moved(self, i: int) -> None:
        v = round(self.from_slider(i), self.spin.decimals())
        self._value = v
        self.spin.blockSignals(True)
        self.spin.setValue(v)
        self.spin.blockSignals(False)
        self.valueChanged.emit(v)

    def _spin_changed(self, v: float) -> None:
        self._value = float(v)
        self.slider.blockSignals(True)
        self.slider.setValue(self.to_slider(v))
        self.slider.blockSignals(False)
        self.valueChanged.emit(float(v))


class ColorButton(QtWidgets.QPushButton):
    """A swatch button; clicking opens a colour dialog (non-blocking), choosing emits colorChanged."""

    colorChanged = QtCore.Signal(tuple)

    def __init__(self, title: str = "Choose a colour", parent: QtWidgets.QWidget | None = None):
        super().__init__(parent)
        self.title = title
        self._rgb = (1.0, 1.0, 1.0)
        self.dialog: QtWidgets.QColorDialog | None = None
        self.setMinimumWidth(70)
        self.clicked.connect(self.open_dialog)
        self._paint()

    def color(self) -> tuple[float, float, float]:
        return self._rgb

    def setColor(self, rgb) -> None:  # noqa: N802
        """Show `rgb` (0-1 floats; values above 1 are shown clamped) without emitting."""
        self._rgb = tuple(float(c) for c in rgb)
        self._paint()

    def _qcolor(self) -> QtGui.QColor:
        return QtGui.QColor.fromRgbF(*(min(max(c, 0.0), 1.0) for c in self._rgb))

    def _paint(self) -> None:
        c = self._qcolor()
        text = "#000000" if c.lightnessF() > 0.5 else "#ffffff"
        self.setStyleSheet(f"background-color: {c.name()}; color: {text};")
        self.setText(c.name())

    def open_dialog(self) -> QtWidgets.QColorDialog:
        dlg = QtWidgets.QColorDialog(self._qcolor(), self)
        dlg.setWindowTitle(self.title)
        dlg.setOption(QtWidgets.QColorDialog.ColorDialogOption.DontUseNativeDialog, True)
        dlg.colorSelected.connect(self._chosen)
        dlg.finished.connect(dlg.deleteLater)
        self.dialog = dlg
        dlg.open()
        return dlg

    def _chosen(self, c: QtGui.QColor) -> None:
        rgb = (round(c.redF(), 4), round(c.greenF(), 4), round(c.blueF(), 4))
        self.setColor(rgb)
        self.colorChanged.emit(rgb)


def file_dialog(parent, title: str, folder: str, filters: str, on_selected, *, save: bool = False,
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
    parent.file_dialog = dlg
    dlg.open()
    return dlg
