"""The Lights box inside the Lighting dock: add, remove and select up to 8 lights, and edit the one
selected (on/off, q, positional or directional, La, Ld, Ls, attenuation, spotlight).

Like the rest of the dock it edits the one ShadingState (`state.set_light`, `state.update`)
and follows it through its own subscription, without echoing back.
"""
from __future__ import annotations

from PySide6 import QtCore, QtWidgets

from ...core.light import Light
from ...core.state import MAX_LIGHTS, ShadingState, ShadingStateError
from ..widgets import ColorButton, Combo, spin

__all__ = ["LightsBox", "light_label"]

_TIPS = {
    "la": "La: the light's ambient colour (0-10 per channel); the ambient term adds Ka La over the lights that are on",
    "ld": "Ld: the light's diffuse colour (0-10 per channel)",
    "ls": "Ls: the light's specular colour (0-10 per channel)",
    "position": "q in scene units: the fitted model spans [-1, 1]; a directional light shines from q toward the origin",
    "attenuation": "att = 1 / (a + b d + c d^2), d the distance to q in scene units; a > 0, b, c >= 0",
    "spot_direction": "the cone's axis s, any length",
    "spot_cutoff": "the cone's half-angle theta, 0-90 degrees: outside the cone a point gets only the ambient term",
    "spot_exponent": "the falloff inside the cone: spot = max(-l.s, 0)^e",
}


def light_label(index: int, light: Light) -> str:
    kind = "spot" if light.spot else "positional" if light.positional else "directional"
    return f"light {index}: {kind}" + ("" if light.on else " (off)")


def _row(widgets) -> QtWidgets.QWidget:
    w = QtWidgets.QWidget()
    lay = QtWidgets.QHBoxLayout(w)
    lay.setContentsMargins(0, 0, 0, 0)
    for x in widgets:
        lay.addWidget(x)
    return w


class LightsBox(QtWidgets.QGroupBox):
    """Group box with the list of lights and the selected light's controls."""

    error = QtCore.Signal(str)
    message = QtCore.Signal(str)        # a refused value, for the status bar
    selected = QtCore.Signal(int)       # the light whose controls are shown

    def __init__(self, state: ShadingState, parent: QtWidgets.QWidget | None = None):
        super().__init__("Lights", parent)
        self.state = state
        self._syncing = False
        form = QtWidgets.QFormLayout(self)
        self.list = QtWidgets.QListWidget()
        self.list.setObjectName("lights_list")
        self.list.setMaximumHeight(80)
        self.list.setToolTip(f"up to {MAX_LIGHTS} lights; the controls below edit the one selected")
        self.add_button = QtWidgets.QPushButton("Add")
        self.add_button.setToolTip("add a light (a dimmer one, mirrored left of the selected light)")
        self.remove_button = QtWidgets.QPushButton("Remove")
        self.remove_button.setToolTip("remove the selected light (one light always stays)")
        form.addRow(self.list)
        form.addRow(_row([self.add_button, self.remove_button]))

        self.on = QtWidgets.QCheckBox("on")
        self.on.setObjectName("light_on")
        self.kind = Combo()
        self.kind.setObjectName("light_kind")
        self.kind.addItem("positional (point at q)", True)
        self.kind.addItem("directional (from q)", False)
        form.addRow(_row([self.on, self.kind]))
        self.position = [spin(-100, 100, prefix=f"{a} ", what=f"q {a}") for a in "xyz"]
        for a, s in zip("xyz", self.position):
            s.setObjectName(f"light_{a}")
            s.setToolTip(_TIPS["position"])
        form.addRow("q (model box units)", _row(self.position))
        self.colors: dict[str, ColorButton] = {}
        for name, label in (("la", "La (ambient)"), ("ld", "Ld (diffuse)"), ("ls", "Ls (specular)")):
            b = ColorButton(f"Choose {label}")
            b.setObjectName(f"color_{name}")
            b.setToolTip(_TIPS[name])
            b.colorChanged.connect(lambda rgb, n=name: self._edit_light(**{n: rgb}))
            self.colors[name] = b
            form.addRow(label, b)
        self.attenuation = [spin(-100, 100, 3, 0.05, f"{k} ", what=f"attenuation {k}") for k in "abc"]
        for k, s in zip("abc", self.attenuation):
            s.setObjectName(f"attenuation_{k}")
            s.setToolTip(_TIPS["attenuation"])
        form.addRow("attenuation", _row(self.attenuation))
        self.spot = QtWidgets.QCheckBox("spotlight")
        self.spot.setObjectName("light_spot")
        self.spot.setToolTip("a cone of light around the axis s (positional lights only)")
        self.spot_axis = [spin(-100, 100, prefix=f"{a} ", what=f"spot axis {a}") for a in "xyz"]
        for a, s in zip("xyz", self.spot_axis):
            s.setObjectName(f"spot_{a}")
            s.setToolTip(_TIPS["spot_direction"])
        self.cutoff = spin(0, 90, 1, 1.0, suffix=" deg", what="cutoff")
        self.cutoff.setObjectName("spot_cutoff")
        self.cutoff.setToolTip(_TIPS["spot_cutoff"])
        self.exponent = spin(0, 1000, 2, 1.0, what="spot exponent")
        self.exponent.setObjectName("spot_exponent")
        self.exponent.setToolTip(_TIPS["spot_exponent"])
        form.addRow(self.spot)
        form.addRow("axis s", _row(self.spot_axis))
        form.addRow("cutoff, exponent", _row([self.cutoff, self.exponent]))

        for s in self.position + self.attenuation + self.spot_axis + [self.cutoff, self.exponent]:
            s.refused.connect(self.message)
        self.on.setToolTip("whether this light shines (an off light adds nothing, not even La)")
        self.kind.setToolTip("positional: a point at q; directional: parallel light from q toward the origin")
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
        self._unsubscribe = state.subscribe(self._state_changed)
        self.sync_from_state()
        self.list.setCurrentRow(0)

    # -- which light ------------------------------------------------------------------
    @property
    def index(self) -> int:
        return max(self.list.currentRow(), 0)

    def _row_changed(self, row: int) -> None:
        if row >= 0 and not self._syncing:
            self._show_light()
            self.selected.emit(row)

    def add_light(self) -> bool:
        lights = self.state.lights
        if len(lights) >= MAX_LIGHTS:
            self.error.emit(f"at most {MAX_LIGHTS} lights")
            return False
        q = lights[self.index].position
        self._update(lights=lights + (Light(position=(-q[0], q[1], q[2]), la=(0.0, 0.0, 0.0),
                                            ld=(0.5, 0.5, 0.5), ls=(0.5, 0.5, 0.5)),))
        self.list.setCurrentRow(len(self.state.lights) - 1)
        return True

    def remove_light(self) -> bool:
        lights = list(self.state.lights)
        if len(lights) <= 1:
            self.error.emit("the last light cannot be removed (switch it off instead)")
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

    def _edit_light(self, **fields) -> None:
        if self._syncing:
            return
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
        self._syncing = True
        try:
            lights = self.state.lights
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
        finally:
            self._syncing = False

    def _show_light(self) -> None:
        light = self.state.lights[min(self.index, len(self.state.lights) - 1)]
        syncing, self._syncing = self._syncing, True
        try:
            for w, v in ((self.on, light.on), (self.spot, light.spot)):
                w.blockSignals(True)
                w.setChecked(v)
                w.blockSignals(False)
            self.kind.blockSignals(True)
            self.kind.setCurrentIndex(self.kind.findData(light.positional))
            self.kind.blockSignals(False)
            for spins, values in ((self.position, light.position), (self.attenuation, light.attenuation),
                                  (self.spot_axis, light.spot_direction),
                                  ([self.cutoff], [light.spot_cutoff]), ([self.exponent], [light.spot_exponent])):
                for s, v in zip(spins, values):
                    s.blockSignals(True)
                    s.setValue(v)
                    s.blockSignals(False)
            for name, b in self.colors.items():
                b.setColor(getattr(light, name))
            for w in (self.attenuation + self.spot_axis + [self.cutoff, self.exponent, self.spot]):
                w.setEnabled(light.positional)
            for w in self.spot_axis + [self.cutoff, self.exponent]:
                w.setEnabled(light.positional and light.spot)
        finally:
            self._syncing = syncing

    def detach(self) -> None:
        if self._unsubscribe is not None:
            self._unsubscribe()
            self._unsubscribe = None
