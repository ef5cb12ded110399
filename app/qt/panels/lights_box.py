"""The Lights box inside the Lighting dock: add, remove and select up to 8 lights, and edit the
one selected (on/off, q, positional or directional, La, Ld, Ls, attenuation, spotlight).

Like the rest of the dock it edits the one ShadingState (`state.set_light`, `state.update`)
and follows it through its own subscription, without echoing back.  Each control's range,
step and tooltip come from the light field's declaration (`core/options.LIGHT_OPTIONS`).
"""
from __future__ import annotations

from typing import Callable

from PySide6 import QtCore, QtWidgets

from ...core.light import Light
from ...core.options import LIGHT_OPTIONS
from ...core.state import MAX_LIGHTS, ShadingState, ShadingStateError
from ..language import option_label, option_tip, tr
from ..signals import signals_blocked
from ..widgets import ColorButton, combo_for, set_combo, spin_for

__all__ = ["LightsBox", "light_label"]

_O = LIGHT_OPTIONS
_C = "LightsBox"


def light_label(index: int, light: Light) -> str:
    kind = tr(_C, "spot") if light.spot else tr(_C, "positional") if light.positional else tr(_C, "directional")
    return tr(_C, "light {index}: {kind}", index=index, kind=kind) if light.on else \
        tr(_C, "light {index}: {kind} (off)", index=index, kind=kind)


def _row(widgets) -> QtWidgets.QWidget:
    w = QtWidgets.QWidget()
    lay = QtWidgets.QHBoxLayout(w)
    lay.setContentsMargins(0, 0, 0, 0)
    for x in widgets:
        lay.addWidget(x)
    return w


class LightsBox(QtWidgets.QGroupBox):
    """Group box with the list of lights and the selected light's controls; with `q_elsewhere`
    the row of the selected light's q (`position_label`, `position_row`) is left for the dock to
    place."""

    error = QtCore.Signal(str)
    message = QtCore.Signal(str)        # a refused value, for the status bar
    selected = QtCore.Signal(int)       # the light whose controls are shown

    def __init__(self, state: ShadingState, parent: QtWidgets.QWidget | None = None, q_elsewhere: bool = False):
        super().__init__("" if q_elsewhere else tr(_C, "Lights"), parent)
        self.state = state
        form = QtWidgets.QFormLayout(self)
        # a row too long for a narrow dock puts its field under its label
        form.setRowWrapPolicy(QtWidgets.QFormLayout.RowWrapPolicy.WrapLongRows)
        if q_elsewhere:                              # inside a dock's folding section: no frame of its own
            self.setFlat(True)
            form.setContentsMargins(8, 0, 0, 0)
        self.list = QtWidgets.QListWidget()
        self.list.setObjectName("lights_list")
        self.list.setMaximumHeight(80)
        self.list.setToolTip(tr(_C, "up to {n} lights; the controls below edit the one selected", n=MAX_LIGHTS))
        self.add_button = QtWidgets.QPushButton(tr(_C, "Add"))
        self.add_button.setToolTip(tr(_C, "add a light (a dimmer one, mirrored left of the selected light)"))
        self.remove_button = QtWidgets.QPushButton(tr(_C, "Remove"))
        self.remove_button.setToolTip(tr(_C, "remove the selected light (one light always stays)"))
        form.addRow(self.list)
        form.addRow(_row([self.add_button, self.remove_button]))

        self.on = QtWidgets.QCheckBox(option_label("on", _O["on"].label))
        self.on.setObjectName("light_on")
        self.on.setToolTip(option_tip(_O["on"]))
        self.kind = combo_for(_O["positional"])
        self.kind.setObjectName("light_kind")
        form.addRow(_row([self.on, self.kind]))
        self.position = [spin_for(_O["position"], f"{a} ", what=f"q {a}") for a in "xyz"]
        for a, s in zip("xyz", self.position):
            s.setObjectName(f"light_{a}")
        # q, the most used of a light's settings: the dock may show its row elsewhere
        self.position_label = QtWidgets.QLabel(tr(_C, "q, light {index}", index=0))
        self.position_label.setToolTip(option_tip(_O["position"]))
        self.position_row = _row(self.position)
        if not q_elsewhere:
            form.addRow(self.position_label, self.position_row)
        self.colors: dict[str, ColorButton] = {}
        for name in ("la", "ld", "ls"):
            label = option_label(name, _O[name].label)
            b = ColorButton(tr("LightingPanel", "Choose {what}", what=label))
            b.setObjectName(f"color_{name}")
            b.setToolTip(option_tip(_O[name]))
            b.colorChanged.connect(lambda rgb, n=name: self._edit_light(**{n: rgb}))
            self.colors[name] = b
            form.addRow(label, b)
        self.attenuation = [spin_for(_O["attenuation"], f"{k} ", what=tr(_C, "attenuation {k}", k=k)) for k in "abc"]
        for k, s in zip("abc", self.attenuation):
            s.setObjectName(f"attenuation_{k}")
        form.addRow(option_label("attenuation", _O["attenuation"].label), _row(self.attenuation))
        self.spot = QtWidgets.QCheckBox(option_label("spot", _O["spot"].label))
        self.spot.setObjectName("light_spot")
        self.spot.setToolTip(option_tip(_O["spot"]))
        self.spot_axis = [spin_for(_O["spot_direction"], f"{a} ", what=tr(_C, "spot axis {a}", a=a)) for a in "xyz"]
        for a, s in zip("xyz", self.spot_axis):
            s.setObjectName(f"spot_{a}")
        self.cutoff = spin_for(_O["spot_cutoff"])
        self.cutoff.setObjectName("spot_cutoff")
        self.exponent = spin_for(_O["spot_exponent"])
        self.exponent.setObjectName("spot_exponent")
        form.addRow(self.spot)
        form.addRow(option_label("spot_direction", _O["spot_direction"].label), _row(self.spot_axis))
        form.addRow(tr(_C, "cutoff, exponent"), _row([self.cutoff, self.exponent]))

        for s in self.position + self.attenuation + self.spot_axis + [self.cutoff, self.exponent]:
            s.refused.connect(self.message)
        self.list.currentRowChanged.connect(self._row_changed)
        self.add_button.clicked.connect(self.add_light)
        self.remove_button.clicked.connect(self.remove_light)
        self.on.toggled.connect(lambda v: self._edit_light(on=bool(v)))
        self.kind.currentIndexChanged.connect(self._kind_changed)
        for s in self.position:
            s.valueChanged.connect(lambda _=None: self._edit_light(position=tuple(x.value() for x in self.position)))
        for s in self.attenuation:
            s.valueChanged.connect(
                lambda _=None: self._edit_light(attenuation=tuple(x.value() for x in self.attenuation)))
        self.spot.toggled.connect(lambda v: self._edit_light(spot=bool(v)))
        for s in self.spot_axis:
            s.valueChanged.connect(
                lambda _=None: self._edit_light(spot_direction=tuple(x.value() for x in self.spot_axis)))
        self.cutoff.valueChanged.connect(lambda v: self._edit_light(spot_cutoff=float(v)))
        self.exponent.valueChanged.connect(lambda v: self._edit_light(spot_exponent=float(v)))
        self._unsubscribe: Callable[[], None] | None = state.subscribe(self._state_changed)
        self.sync_from_state()
        self.list.setCurrentRow(0)

    # -- which light ------------------------------------------------------------------
    @property
    def index(self) -> int:
        return max(self.list.currentRow(), 0)

    def _row_changed(self, row: int) -> None:
        if row >= 0:
            self._show_light()
            self.selected.emit(row)

    def add_light(self) -> bool:
        lights = self.state.lights
        if len(lights) >= MAX_LIGHTS:
            self.error.emit(tr(_C, "at most {n} lights", n=MAX_LIGHTS))
            return False
        q = lights[self.index].position
        self._update(lights=lights + (Light(position=(-q[0], q[1], q[2]), la=(0.0, 0.0, 0.0),
                                            ld=(0.5, 0.5, 0.5), ls=(0.5, 0.5, 0.5)),))
        self.list.setCurrentRow(len(self.state.lights) - 1)
        return True

    def remove_light(self) -> bool:
        lights = list(self.state.lights)
        if len(lights) <= 1:
            self.error.emit(tr(_C, "the last light cannot be removed (switch it off instead)"))
            return False
        i = self.index
        del lights[i]
        self._update(lights=lights)
        self.list.setCurrentRow(min(i, len(lights) - 1))
        return True

    # -- widgets -> state -------------------------------------------------------------------
    def _update(self, **fields) -> None:
        try:
            self.state.update(**fields)
        except ShadingStateError as e:
            self.error.emit(str(e))
            self.sync_from_state()

    def _edit_light(self, **fields: object) -> None:
        try:
            self.state.set_light(self.index, **fields)
        except ShadingStateError as e:
            self.error.emit(str(e))
            self.sync_from_state()

    def _kind_changed(self, _=None) -> None:
        positional = bool(self.kind.currentData())
        # a directional light cannot be a spot: switching kind turns the cone off with it
        self._edit_light(positional=positional, **({} if positional else {"spot": False}))

    # -- state -> widgets -------------------------------------------------------------------
    def _state_changed(self, changed: set[str]) -> None:
        if "lights" in changed:
            self.sync_from_state()

    def sync_from_state(self) -> None:
        """The list and the selected light's controls show the state (without emitting edits)."""
        lights = self.state.lights
        with signals_blocked(self.list):
            row = min(self.list.currentRow(), len(lights) - 1)
            if self.list.count() != len(lights):
                self.list.clear()
                self.list.addItems([light_label(i, x) for i, x in enumerate(lights)])
            else:
                for i, x in enumerate(lights):
                    self.list.item(i).setText(light_label(i, x))
            self.list.setCurrentRow(max(row, 0))
        self.add_button.setEnabled(len(lights) < MAX_LIGHTS)
        self.remove_button.setEnabled(len(lights) > 1)
        self._show_light()

    def _show_light(self) -> None:
        light = self.state.lights[min(self.index, len(self.state.lights) - 1)]
        spins = self.position + self.attenuation + self.spot_axis + [self.cutoff, self.exponent]
        values = [*light.position, *light.attenuation, *light.spot_direction, light.spot_cutoff,
                  light.spot_exponent]
        with signals_blocked(self.on, self.spot, *spins):
            self.on.setChecked(light.on)
            self.spot.setChecked(light.spot)
            for s, v in zip(spins, values):
                s.setValue(v)
        set_combo(self.kind, light.positional)
        self.position_label.setText(tr(_C, "q, light {index}", index=self.index))
        for name, b in self.colors.items():
            b.setColor(getattr(light, name))
        for w in (self.attenuation + self.spot_axis + [self.cutoff, self.exponent, self.spot]):
            w.setEnabled(light.positional)
        for w in self.spot_axis + [self.cutoff, self.exponent]:
            w.setEnabled(light.positional and light.spot)

    def detach(self) -> None:
        if self._unsubscribe is not None:
            self._unsubscribe()
            self._unsubscribe = None
