"""The widget kit the docks and dialogs are made of: combo boxes, spin boxes and sliders that leave
the wheel to the dock unless they have focus, spin boxes that say when they refuse a value, a
slider with a spin box, a colour button, and `slider_for` / `spin_for` / `combo_for`, which make
the control of a declared option (`core/options.py`: range, step, decimals, scale, tooltip), and
`Section`, a part of a dock that folds.

Two rules.  Two-way binding: `setValue`/`setColor` move the widget WITHOUT emitting (the state
is the source of that value already); only a user's edit emits `valueChanged`/`colorChanged`.
The wheel: a control scrolls its value only once it was clicked, and while it stays where it was
clicked with the focus; over any other control the wheel scrolls the dock, as in every Qt program
that holds forms in a scroll area.
"""
from __future__ import annotations

from typing import Any, cast

from PySide6 import QtCore, QtGui, QtWidgets

from ..core.options import LOG_NOTCHES, Option, log_notch, log_value
from .language import composed, option_label, option_tip, tr
from .signals import signals_blocked

__all__ = ["SliderSpin", "ColorButton", "Combo", "DoubleSpin", "Slider", "Section", "spin",
           "slider_for", "spin_for", "combo_for", "set_combo"]

_STEPS = LOG_NOTCHES     # a slider's notches (the logarithmic ones' after the first)
_REFUSED_STYLE = "border: 2px solid #d33;"
REFUSED_MS = 4000          # how long a refused field stays red
_C = "widgets"


class _WheelNeedsFocus:
    """Mixin for a control under the docks' scroll area: it takes focus on click or Tab only, and
    the wheel changes it only when it was clicked and has not moved since (the focus kept, the
    pointer over it, no scrolling of the dock since); otherwise the wheel scrolls the dock.  A
    control the dock scrolled under the pointer is not armed, so a turn of the wheel that began
    scrolling the dock goes on scrolling it."""

    _armed_at: QtCore.QPoint | None = None

    def _take_focus_on_click(self) -> None:
        w = cast(QtWidgets.QWidget, self)
        w.setFocusPolicy(QtCore.Qt.FocusPolicy.StrongFocus)
        if isinstance(w, QtWidgets.QAbstractSpinBox):       # a click in its text goes to its line edit
            w.lineEdit().installEventFilter(_ArmOnPress(w))

    def _where(self) -> QtCore.QPoint:
        return cast(QtWidgets.QWidget, self).mapToGlobal(QtCore.QPoint(0, 0))

    def arm(self) -> None:
        self._armed_at = self._where()

    def mousePressEvent(self, ev):  # noqa: N802
        self.arm()
        super().mousePressEvent(ev)

    def wheel_armed(self) -> bool:
        """Whether the wheel changes this control now (see the class docstring)."""
        w = cast(QtWidgets.QWidget, self)
        return w.hasFocus() and self._armed_at is not None and self._armed_at == self._where()

    def wheelEvent(self, ev):  # noqa: N802
        if self.wheel_armed():
            super().wheelEvent(ev)
        else:
            ev.ignore()


class _ArmOnPress(QtCore.QObject):
    """Arms its parent control (`_WheelNeedsFocus.arm`) when a child of it is pressed."""

    def eventFilter(self, obj: QtCore.QObject, ev: QtCore.QEvent) -> bool:  # noqa: N802
        if ev.type() == QtCore.QEvent.Type.MouseButtonPress:
            cast(_WheelNeedsFocus, self.parent()).arm()
        return False


class Combo(_WheelNeedsFocus, QtWidgets.QComboBox):
    """A combo box that changes with the wheel only when it has focus."""

    def __init__(self, parent: QtWidgets.QWidget | None = None):
        super().__init__(parent)
        self._take_focus_on_click()


class Slider(_WheelNeedsFocus, QtWidgets.QSlider):
    """A horizontal slider that moves with the wheel only when it has focus."""

    def __init__(self, parent: QtWidgets.QWidget | None = None):
        super().__init__(QtCore.Qt.Orientation.Horizontal, parent)
        self._take_focus_on_click()


class DoubleSpin(_WheelNeedsFocus, QtWidgets.QDoubleSpinBox):
    """A spin box that changes with the wheel only when it has focus, and says so when it refuses
    what was typed: the field turns red for a while, its tooltip and `refused(text)` tell why."""

    refused = QtCore.Signal(str)

    def __init__(self, parent: QtWidgets.QWidget | None = None, what: str = "value"):
        super().__init__(parent)
        self._take_focus_on_click()
        self.what = what
        self._tip = ""
        self._revert_pending = False
        self._timer = QtCore.QTimer(self)
        self._timer.setSingleShot(True)
        self._timer.timeout.connect(self._clear_refusal)

    def setToolTip(self, text: str) -> None:  # noqa: N802
        self._tip = text
        super().setToolTip(text)

    def _range_text(self) -> str:
        return tr(_C, "{lo} to {hi}", lo=f"{self.minimum():g}", hi=f"{self.maximum():g}")

    def _refuse(self, why: str) -> None:
        super().setToolTip(why if not self._tip else f"{why}\n{self._tip}")
        self.setStyleSheet(_REFUSED_STYLE)
        self._timer.start(REFUSED_MS)
        self.refused.emit(why)

    def _clear_refusal(self) -> None:
        self.setStyleSheet("")
        super().setToolTip(self._tip)

    def _number(self, text: str):
        t = text.strip()
        for affix in (self.prefix().strip(), self.suffix().strip()):
            if affix:
                t = t.replace(affix, "").strip()
        try:
            return float(t.replace(self.locale().groupSeparator(), ""))
        except ValueError:
            return None

    def validate(self, text: str, pos: int) -> Any:  # noqa: D401
        result = super().validate(text, pos)
        state = result[0] if isinstance(result, tuple) else result
        if state == QtGui.QValidator.State.Invalid and text.strip():
            value = self._number(text)
            kept = f"{self.value():g}"
            if value is None:
                self._refuse(tr(_C, "{what}: {text} is not a number; kept {kept}", what=self.what,
                                text=repr(text.strip()), kept=kept))
            elif self.minimum() <= value <= self.maximum():
                self._refuse(tr(_C, "{what}: {text} cannot be typed here (digits, at most {decimals} decimals); "
                                "kept {kept}", what=self.what, text=repr(text.strip()), decimals=self.decimals(),
                                kept=kept))
            else:
                self._refuse(tr(_C, "{what}: {value} is outside {range}; kept {kept}", what=self.what,
                                value=f"{value:g}", range=self._range_text(), kept=kept))
            self._revert_pending = True
            QtCore.QTimer.singleShot(0, self, self._revert)
        return result

    def _revert(self) -> None:
        """A refused keystroke puts the kept value back in the field (selected, to type over), so
        that Enter applies what the status bar says was kept, not what was left of the typing."""
        if self._revert_pending:
            self._revert_pending = False
            self.lineEdit().setText(self.prefix() + self.textFromValue(self.value()) + self.suffix())
            self.lineEdit().selectAll()

    def keyPressEvent(self, ev: QtGui.QKeyEvent) -> None:  # noqa: N802
        self._revert()                  # before the next key: a refused keystroke is undone first
        super().keyPressEvent(ev)

    def focusOutEvent(self, ev: QtGui.QFocusEvent) -> None:  # noqa: N802
        self._revert()
        super().focusOutEvent(ev)

    def fixup(self, text: str) -> Any:  # noqa: D401
        """What was typed cannot stand (out of range, or half a number) when editing ends."""
        value = self._number(text)
        if value is None:
            self._refuse(tr(_C, "{what}: {text} is not a number; kept {kept}", what=self.what,
                            text=repr(text.strip()), kept=f"{self.value():g}"))
        elif value < self.minimum() or value > self.maximum():
            kept = min(max(value, self.minimum()), self.maximum())
            self._refuse(tr(_C, "{what}: {value} is outside {range}; set to {kept}", what=self.what,
                            value=f"{value:g}", range=self._range_text(), kept=f"{kept:g}"))
            return self.textFromValue(kept)
        return super().fixup(text)


class SliderSpin(QtWidgets.QWidget):
    """A slider and a spin box showing one number over one range [lo, hi]; the slider's scale is
    linear, or logarithmic over [`log_from`, hi] with its first notch for lo (e.g. shininess 0)."""

    valueChanged = QtCore.Signal(float)
    dragging = QtCore.Signal(bool)        # the slider's handle is held (True) or let go (False)
    refused = QtCore.Signal(str)          # a typed value the spin box would not take, and why

    def __init__(self, lo: float, hi: float, *, log_from: float | None = None, decimals: int = 3,
                 step: float | None = None, what: str = "value", parent: QtWidgets.QWidget | None = None):
        super().__init__(parent)
        if log_from is not None and not lo < log_from < hi:
            raise ValueError("a logarithmic slider needs lo < log_from < hi")
        self.lo, self.hi, self.log_from = float(lo), float(hi), log_from
        self.slider = Slider()
        self.slider.setRange(0, _STEPS)
        self.slider.setPageStep(_STEPS // 20)
        self.spin = DoubleSpin(what=what)
        self.spin.setDecimals(decimals)
        self.spin.refused.connect(self.refused)
        self.spin.setRange(lo, hi)
        self.spin.setSingleStep(step if step is not None else (hi - lo) / 100 if log_from is None else 1.0)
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
        if self.log_from is None:
            return int(round((v - self.lo) / (self.hi - self.lo) * _STEPS))
        return log_notch(v, self.lo, self.hi, self.log_from, _STEPS)

    def from_slider(self, i: int) -> float:
        if self.log_from is None:
            return self.lo + i / _STEPS * (self.hi - self.lo)
        return log_value(i, self.lo, self.hi, self.log_from, _STEPS)

    # -- value ---------------------------------------------------------------------
    def value(self) -> float:
        return self._value

    def setValue(self, v: float) -> None:  # noqa: N802 (Qt naming)
        """Show `v` without emitting valueChanged."""
        self._value = float(v)
        with signals_blocked(self.slider, self.spin):
            self.slider.setValue(self.to_slider(v))
            self.spin.setValue(float(v))

    def _slider_moved(self, i: int) -> None:
        v = round(self.from_slider(i), self.spin.decimals())
        self._value = v
        with signals_blocked(self.spin):
            self.spin.setValue(v)
        self.valueChanged.emit(v)

    def _spin_changed(self, v: float) -> None:
        self._value = float(v)
        with signals_blocked(self.slider):
            self.slider.setValue(self.to_slider(v))
        self.valueChanged.emit(float(v))

    def setToolTip(self, text: str) -> None:  # noqa: N802
        """The same tooltip on the widget, its slider and its spin box."""
        super().setToolTip(text)
        self.slider.setToolTip(text)
        self.spin.setToolTip(text)


def spin(lo: float, hi: float, decimals: int = 2, step: float = 0.1, prefix: str = "", suffix: str = "",
         what: str = "value") -> DoubleSpin:
    """A DoubleSpin over [lo, hi] that emits only when editing ends (no keyboard tracking)."""
    s = DoubleSpin(what=what)
    s.setRange(lo, hi)
    s.setDecimals(decimals)
    s.setSingleStep(step)
    s.setKeyboardTracking(False)
    s.setPrefix(prefix)
    s.setSuffix(suffix)
    return s


def slider_for(option: Option) -> SliderSpin:
    """A SliderSpin for a declared number: its range, step, decimals, scale and tooltip."""
    lo, hi = option.widget_range
    w = SliderSpin(lo, hi, log_from=option.log_from if option.scale == "log" else None,
                   decimals=option.decimals, step=option.step, what=option_label(option.name, option.label))
    w.setToolTip(option_tip(option))
    return w


def spin_for(option: Option, prefix: str = "", what: str | None = None) -> DoubleSpin:
    """A spin box for a declared number (or one component of a declared vector: `prefix` "x ")."""
    lo, hi = option.widget_range
    s = spin(lo, hi, option.decimals, option.step if option.step is not None else 0.1, prefix=prefix,
             suffix=composed(lambda: " " + tr("options", option.unit)) if option.unit else "",
             what=what or option_label(option.name, option.label))
    s.setToolTip(option_tip(option))
    return s


def combo_for(option: Option) -> Combo:
    """A combo box offering a declared option's choices under their labels (data: the value)."""
    c = Combo()
    for value, label in option.labels().items():
        c.addItem(tr("options", label), value)
    c.setToolTip(option_tip(option))
    return c


def set_combo(c: QtWidgets.QComboBox, value: Any) -> None:
    """Select the item whose data is `value`, without emitting."""
    with signals_blocked(c):
        c.setCurrentIndex(c.findData(value))


class ColorButton(QtWidgets.QPushButton):
    """A swatch button; clicking opens a colour dialog (non-blocking), choosing emits colorChanged."""

    colorChanged = QtCore.Signal(tuple)

    def __init__(self, title: str = "", parent: QtWidgets.QWidget | None = None):
        super().__init__(parent)
        self.title = title or tr(_C, "Choose a colour")
        self._rgb: tuple[float, ...] = (1.0, 1.0, 1.0)
        self.dialog: QtWidgets.QColorDialog | None = None
        self.setMinimumWidth(70)
        self.clicked.connect(self.open_dialog)
        self._paint()

    def color(self) -> tuple[float, ...]:
        return self._rgb

    def setColor(self, rgb: Any) -> None:  # noqa: N802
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


class Section(QtWidgets.QWidget):
    """A titled part of a dock that folds: a header button with an arrow, and `body` under it."""

    def __init__(self, title: str, body: QtWidgets.QWidget, tip: str, opened: bool = False,
                 parent: QtWidgets.QWidget | None = None, name: str = ""):
        super().__init__(parent)
        self.body = body
        self.button = QtWidgets.QToolButton()
        # `name`: the English title, for the object name, when `title` is translated
        self.button.setObjectName("section_" + (name or title).lower().replace(" ", "_"))
        self.button.setText(title)
        self.button.setToolTip(tip)
        self.button.setCheckable(True)
        self.button.setAutoRaise(True)
        self.button.setToolButtonStyle(QtCore.Qt.ToolButtonStyle.ToolButtonTextBesideIcon)
        self.button.setSizePolicy(QtWidgets.QSizePolicy.Policy.Expanding, QtWidgets.QSizePolicy.Policy.Fixed)
        font = self.button.font()
        font.setBold(True)
        self.button.setFont(font)
        lay = QtWidgets.QVBoxLayout(self)
        lay.setContentsMargins(0, 0, 0, 0)
        lay.setSpacing(2)
        lay.addWidget(self.button)
        lay.addWidget(body)
        self.button.toggled.connect(self.set_open)
        self.set_open(opened)

    def is_open(self) -> bool:
        return self.button.isChecked()

    def set_open(self, on: bool) -> None:
        """Unfold (True) or fold the section."""
        with signals_blocked(self.button):
            self.button.setChecked(on)
        self.button.setArrowType(QtCore.Qt.ArrowType.DownArrow if on else QtCore.Qt.ArrowType.RightArrow)
        self.body.setVisible(on)
