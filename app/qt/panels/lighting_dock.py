"""The Lighting dock: its widgets edit the one ShadingState, two-way.

A user's edit calls `state.update(...)`; the scene, subscribed to the state,
re-renders.  Any change of the state (a preset, a loaded JSON file, another
widget) moves the widgets here through the panel's own subscription, without
echoing back.  The panel never touches VTK.  Things that are not part of the
state (reset the camera, the 2x2 view, overlays) go out as signals for the window.  Each
control's range, step, label and tooltip come from the option's declaration (`core/options.py`).

Layout: the most used controls (ka, kd, ks, shininess, the specular model, interpolation, the
camera, the selected light's q) stay in sight at the top; the rest is in sections that fold
(`widgets.Section`: the lights, colours, surface, presets, overlays), folded at first.  The form
fits the dock's column from 1024x640 up (no horizontal scrolling, no scroll bar over a control);
in a narrower dock its fields go under their labels before it scrolls sideways.
"""
from __future__ import annotations

import os
from typing import Callable, cast

from PySide6 import QtCore, QtGui, QtWidgets

from ...core.options import STATE_OPTIONS
from ...core.state import PRESETS, ShadingState, ShadingStateError
from ..file_dialog import file_dialog
from ..language import option_label, option_tip, tr
from ..signals import signals_blocked
from ..widgets import ColorButton, Combo, Section, SliderSpin, combo_for, set_combo, slider_for, spin_for
from .lights_box import LightsBox

__all__ = ["LightingPanel", "SLIDERS", "COMBOS", "COLORS"]

SLIDERS = ("ka", "kd", "ks", "shininess")        # the state's fields each control edits
COMBOS = ("specular", "interpolation", "normals_source", "representation", "terms", "camera")
COLORS = ("color", "background")
_C = "LightingPanel"


def _text_width(combo: QtWidgets.QComboBox) -> int:
    """How wide `combo` must be to show its longest item whole."""
    opt = QtWidgets.QStyleOptionComboBox()
    combo.initStyleOption(opt)
    edit = combo.style().subControlRect(QtWidgets.QStyle.ComplexControl.CC_ComboBox, opt,
                                        QtWidgets.QStyle.SubControl.SC_ComboBoxEditField, combo)
    longest = max((combo.fontMetrics().horizontalAdvance(combo.itemText(i)) for i in range(combo.count())), default=0)
    return longest + combo.width() - edit.width() + 2


class _Row(QtWidgets.QWidget):
    """A field and a button beside it where the field's whole text fits so, else the button under it
    (a narrow dock: the camera choice keeps its text, and nothing is cut)."""

    def __init__(self, field: QtWidgets.QWidget, button: QtWidgets.QWidget) -> None:
        super().__init__()
        self.field, self.button = field, button
        self.box = QtWidgets.QBoxLayout(QtWidgets.QBoxLayout.Direction.LeftToRight, self)
        self.box.setContentsMargins(0, 0, 0, 0)
        self.box.addWidget(field, 1)
        self.box.addWidget(button, 0, QtCore.Qt.AlignmentFlag.AlignRight)

    def minimumSizeHint(self) -> QtCore.QSize:  # noqa: N802
        side = super().minimumSizeHint()
        return QtCore.QSize(max(self.field.minimumSizeHint().width(), self.button.minimumSizeHint().width()),
                            side.height())

    def resizeEvent(self, ev: QtGui.QResizeEvent) -> None:  # noqa: N802
        super().resizeEvent(ev)
        beside = self.field.minimumWidth() + self.box.spacing() + self.button.sizeHint().width()
        direction = QtWidgets.QBoxLayout.Direction
        want = direction.LeftToRight if beside <= ev.size().width() else direction.TopToBottom
        if self.box.direction() != want:
            self.box.setDirection(want)


class LightingPanel(QtWidgets.QDockWidget):
    """Dock with the Phong coefficients, light, interpolation, normals, camera, presets, overlays."""

    reset_camera_requested = QtCore.Signal()
    quad_view_toggled = QtCore.Signal(bool)
    overlays_changed = QtCore.Signal(dict)
    message = QtCore.Signal(str)          # one-line notices for the status bar / a message box
    state_file = QtCore.Signal(str)       # the state was loaded from, or saved to, this JSON file
    error = QtCore.Signal(str)
    interacting = QtCore.Signal(bool)     # a slider is being dragged (level of detail may stand in)

    def __init__(self, state: ShadingState, parent: QtWidgets.QWidget | None = None):
        super().__init__(tr(_C, "Lighting"), parent)
        self.setObjectName("LightingPanel")
        self.state = state
        self.file_dialog: QtWidgets.QFileDialog | None = None
        body = QtWidgets.QWidget()
        outer = QtWidgets.QVBoxLayout(body)
        outer.setSpacing(4)

        # -- the most used, always in sight: ka, kd, ks, shininess, the models, camera, q ------
        top = QtWidgets.QWidget()
        f = QtWidgets.QFormLayout(top)
        f.setContentsMargins(0, 0, 0, 4)
        f.setVerticalSpacing(4)
        f.setRowWrapPolicy(QtWidgets.QFormLayout.RowWrapPolicy.WrapLongRows)   # a narrower dock: fields under labels
        self.sliders: dict[str, SliderSpin] = {name: slider_for(STATE_OPTIONS[name]) for name in SLIDERS}
        for name, w in self.sliders.items():
            w.setObjectName(f"slider_{name}")
            w.valueChanged.connect(lambda v, n=name: self._edit(**{n: v}))
            w.dragging.connect(self.interacting.emit)
            w.refused.connect(self.message)
            f.addRow(option_label(name, STATE_OPTIONS[name].label), w)
        self.combos: dict[str, Combo] = {name: combo_for(STATE_OPTIONS[name]) for name in COMBOS}
        self.specular = self.combos["specular"]
        self.interpolation = self.combos["interpolation"]
        f.addRow(tr(_C, "specular"), self.specular)
        f.addRow(option_label("interpolation", STATE_OPTIONS["interpolation"].label), self.interpolation)
        self.camera = self.combos["camera"]
        self.reset_button = QtWidgets.QToolButton()
        self.reset_button.setText(tr(_C, "Reset"))
        eye = ", ".join(f"{x:g}" for x in STATE_OPTIONS["camera_position"].default)
        self.reset_button.setToolTip(tr(_C, "orbit: back to the view where the model fits; course: the viewer c "
                                        "back at the lecture's ({c})", c=eye))
        self.reset_button.clicked.connect(self.reset_camera_requested)
        f.addRow(option_label("camera", STATE_OPTIONS["camera"].label), _Row(self.camera, self.reset_button))
        self.lights = LightsBox(state, q_elsewhere=True)
        self.lights.error.connect(self.error)
        self.lights.message.connect(self.message)
        f.addRow(self.lights.position_label, self.lights.position_row)
        outer.addWidget(top)

        # -- the rest, in sections that fold ---------------------------------------------------------
        colours = QtWidgets.QWidget()
        fc = QtWidgets.QFormLayout(colours)
        fc.setContentsMargins(8, 0, 0, 0)
        fc.setRowWrapPolicy(QtWidgets.QFormLayout.RowWrapPolicy.WrapLongRows)
        self.colors: dict[str, ColorButton] = {}
        for name in COLORS:
            label = option_label(name, STATE_OPTIONS[name].label)
            b = ColorButton(tr(_C, "Choose {what}", what=label))
            b.setToolTip(option_tip(STATE_OPTIONS[name]))
            b.setObjectName(f"color_{name}")
            b.colorChanged.connect(lambda rgb, n=name: self._edit(**{n: rgb}))
            self.colors[name] = b
            fc.addRow(label, b)

        surface = QtWidgets.QWidget()
        fs = QtWidgets.QFormLayout(surface)
        fs.setContentsMargins(8, 0, 0, 0)
        fs.setRowWrapPolicy(QtWidgets.QFormLayout.RowWrapPolicy.WrapLongRows)
        self.normals_source = self.combos["normals_source"]
        self.representation = self.combos["representation"]
        self.terms = self.combos["terms"]
        self.crease = spin_for(STATE_OPTIONS["crease_angle"])
        self.crease.setSpecialValueText(tr(_C, "off"))
        self.crease.refused.connect(self.message)
        self.crease.valueChanged.connect(lambda v: self._edit(crease_angle=float(v)))
        self.quad = QtWidgets.QCheckBox(tr(_C, "2x2: ambient, diffuse, specular, sum"))
        self.quad.setToolTip(tr(_C, "four views side by side: each term of the formula alone, and their sum"))
        self.quad.toggled.connect(self.quad_view_toggled)
        for name in ("normals_source", "crease_angle", "representation", "terms"):
            o = STATE_OPTIONS[name]
            fs.addRow(option_label(name, o.label), self.crease if name == "crease_angle" else self.combos[name])
        fs.addRow(self.quad)
        for name, c in self.combos.items():
            # as narrow as the column: a label too long for it is cut with "...", never the combo
            c.setSizeAdjustPolicy(QtWidgets.QComboBox.SizeAdjustPolicy.AdjustToMinimumContentsLengthWithIcon)
            c.setMinimumContentsLength(12)
            c.setObjectName(f"combo_{name}")
            c.currentIndexChanged.connect(lambda _, n=name, c=c: self._edit(**{n: c.currentData()}))

        presets = QtWidgets.QWidget()
        vp = QtWidgets.QGridLayout(presets)
        vp.setContentsMargins(8, 0, 0, 0)
        self.preset = Combo()
        for preset in PRESETS:                  # the presets' names: tools/translations.py reads them
            self.preset.addItem(tr("presets", preset), preset)
        self.apply_preset_button = QtWidgets.QPushButton(tr(_C, "Apply"))
        self.apply_preset_button.clicked.connect(lambda: self.apply_preset(self.preset.currentData()))
        self.save_button = QtWidgets.QPushButton(tr(_C, "Save..."))
        self.save_button.clicked.connect(self.save_state_dialog)
        self.load_button = QtWidgets.QPushButton(tr(_C, "Load..."))
        self.load_button.clicked.connect(self.load_state_dialog)
        self.preset.setToolTip(tr(_C, "a built-in material and light"))
        self.apply_preset_button.setToolTip(tr(_C, "replace the material and the lights with the preset's "
                                               "(the camera and the surface settings stay)"))
        self.save_button.setToolTip(tr(_C, "save every shading setting as a JSON file"))
        self.load_button.setToolTip(tr(_C, "load the shading settings from a JSON file"))
        vp.addWidget(self.preset, 0, 0, 1, 2)
        vp.addWidget(self.apply_preset_button, 0, 2)
        vp.addWidget(self.save_button, 1, 1)
        vp.addWidget(self.load_button, 1, 2)

        overlays = QtWidgets.QWidget()
        vo = QtWidgets.QVBoxLayout(overlays)
        vo.setContentsMargins(8, 0, 0, 0)
        self.overlay_boxes = {
            "normals": QtWidgets.QCheckBox(tr(_C, "vertex normals")),
            "box": QtWidgets.QCheckBox(tr(_C, "bounding box")),
            "error": QtWidgets.QCheckBox(tr(_C, "normal error heat map")),
            "lights": QtWidgets.QCheckBox(tr(_C, "light glyphs (q, a direction, a cone)")),
        }
        self.overlay_boxes["lights"].setChecked(True)
        overlay_tips = {"normals": tr(_C, "a short line along each vertex normal"),
                        "box": tr(_C, "the model's bounding box (the HW#21 report's box)"),
                        "error": tr(_C, "the surface coloured by the angle between its normals and the exact "
                                        "ones, 0-10 degrees, where the surface is known (analytic surfaces)"),
                        "lights": tr(_C, "where the lights are: a ball at q (coloured Ld, grey when off), an "
                                         "arrow along a spot's axis or toward the origin for a directional "
                                         "light, and a marker at the view's edge toward a light outside it")}
        for k, box in self.overlay_boxes.items():
            box.setToolTip(overlay_tips[k])
            box.setObjectName(f"overlay_{k}")
            box.toggled.connect(lambda _=None: self.overlays_changed.emit(self.overlays()))
            vo.addWidget(box)

        self.sections: dict[str, Section] = {
            "lights": Section(tr(_C, "Lights"), self.lights, tr(_C, "add, remove and choose the lights; the "
                              "chosen one's kind, colours, attenuation and spotlight"), name="Lights"),
            "colours": Section(tr(_C, "Colours"), colours, tr(_C, "the material's colour and the background"),
                               name="Colours"),
            "surface": Section(tr(_C, "Surface"), surface, tr(_C, "normals, crease angle, representation, terms, "
                               "the 2x2 view"), name="Surface"),
            "presets": Section(tr(_C, "Presets"), presets, tr(_C, "built-in materials and lights; save or load "
                               "every shading setting as JSON"), name="Presets"),
            "overlays": Section(tr(_C, "Overlays"), overlays, tr(_C, "light glyphs, vertex normals, the box, the "
                                "error map"), name="Overlays"),
        }
        for section in self.sections.values():
            outer.addWidget(section)
        outer.addStretch(1)

        scroll = QtWidgets.QScrollArea()
        scroll.setWidgetResizable(True)
        scroll.setWidget(body)
        self.setWidget(scroll)           # the dock may shrink: its form scrolls, up and down only
        self.fit_width()

        self._unsubscribe: Callable[[], None] | None = state.subscribe(self._state_changed)
        self.sync_from_state()

    def fit_width(self) -> None:
        """The dock's least width: its form's with every section open, and the scroll bar beside it,
        so that no control is ever cut off or scrolled sideways, in the smallest window (800x600) too.

        Each combo is at least as wide as its longest item, and each form's labels are as wide as
        its widest: QFormLayout wraps a long row (its field under its label) by the row's own
        label's width, not by that of the labels' column, and would otherwise squeeze a field with
        a short label below its minimum."""
        scroll = cast(QtWidgets.QScrollArea, self.widget())
        body = cast(QtWidgets.QWidget, scroll.widget())
        for combo in self.findChildren(QtWidgets.QComboBox):
            combo.setMinimumWidth(0)
            combo.setMinimumWidth(_text_width(combo))
        label_role = QtWidgets.QFormLayout.ItemRole.LabelRole
        for form in self.findChildren(QtWidgets.QFormLayout):
            items = [form.itemAt(r, label_role) for r in range(form.rowCount())]
            labels = [w for item in items if item is not None and (w := item.widget()) is not None]
            for label in labels:
                label.setMinimumWidth(0)
            widest = max((label.sizeHint().width() for label in labels), default=0)
            for label in labels:
                label.setMinimumWidth(widest)
        hidden = [s.body for s in self.sections.values() if s.body.isHidden()]
        for b in hidden:
            b.setVisible(True)
        need = body.minimumSizeHint().width()
        for b in hidden:
            b.setVisible(False)
        scroll.setMinimumWidth(need + scroll.verticalScrollBar().sizeHint().width() + 2 * scroll.frameWidth())

    def retranslate(self) -> None:
        """Another language, other widths (`language.retranslate` calls this)."""
        self.fit_width()

    def showEvent(self, ev: QtGui.QShowEvent) -> None:  # noqa: N802
        """Shown: the widths now that the style has polished every control."""
        super().showEvent(ev)
        self.fit_width()

    # -- state -> widgets ---------------------------------------------------------------------------
    def _state_changed(self, changed: set[str]) -> None:
        self.sync_from_state(changed)
        if "shininess" in changed and self.state.shininess == 0:
            self.message.emit(tr(_C, "shininess 0: 0^0 = 1, so the specular term fills the whole lit side"))

    def sync_from_state(self, changed: set[str] | None = None) -> None:
        """Move every widget to the state's value (without emitting edits)."""
        s = self.state
        for name, w in self.sliders.items():
            if changed is None or name in changed:
                w.setValue(getattr(s, name))          # SliderSpin and ColorButton never echo a set value
        for name, b in self.colors.items():
            if changed is None or name in changed:
                b.setColor(getattr(s, name))
        for name, c in self.combos.items():
            if changed is None or name in changed:
                set_combo(c, getattr(s, name))
        if changed is None or "crease_angle" in changed:
            with signals_blocked(self.crease):
                self.crease.setValue(s.crease_angle)

    # -- widgets -> state ------------------------------------------------------------------------------
    def _edit(self, **fields: object) -> None:
        try:
            self.state.update(**fields)
        except ShadingStateError as e:
            self.error.emit(str(e))
            self.sync_from_state(set(fields))

    def overlays(self) -> dict[str, bool]:
        return {k: b.isChecked() for k, b in self.overlay_boxes.items()}

    # -- presets and files ---------------------------------------------------------------------------------
    def apply_preset(self, name: str) -> None:
        try:
            self.state.apply_preset(name)
        except ShadingStateError as e:
            self.error.emit(str(e))
            return
        self.message.emit(tr(_C, "preset '{name}' applied", name=tr("presets", name)))

    def load_state_file(self, path: str) -> bool:
        """Load a state JSON file into the one state (all fields); False and an error on failure."""
        try:
            loaded = ShadingState.load(path)
        except ShadingStateError as e:
            self.error.emit(str(e))
            return False
        self.state.update(**loaded.to_dict())
        self.message.emit(tr(_C, "state loaded from {path}", path=path))
        self.state_file.emit(path)
        return True

    def save_state_file(self, path: str) -> bool:
        try:
            self.state.save(path)
        except OSError as e:
            self.error.emit(tr(_C, "{path}: cannot write: {why}", path=path, why=e.strerror or e))
            return False
        self.message.emit(tr(_C, "state saved to {path} (shading-lab render MESH --state {name} -o PICTURE draws "
                             "the same)", path=path, name=os.path.basename(path)))
        self.state_file.emit(path)
        return True

    def _json_dialog(self, save: bool) -> QtWidgets.QFileDialog:
        return file_dialog(self, tr(_C, "Save shading state") if save else tr(_C, "Open shading state"),
                           os.getcwd(), tr(_C, "Shading state (*.json);;All files (*)"),
                           self.save_state_file if save else self.load_state_file,
                           save=save, suffix="json")

    def save_state_dialog(self) -> QtWidgets.QFileDialog:
        return self._json_dialog(True)

    def load_state_dialog(self) -> QtWidgets.QFileDialog:
        return self._json_dialog(False)

    def detach(self) -> None:
        """Stop listening to the state (the window calls this when closing)."""
        if self._unsubscribe is not None:
            self._unsubscribe()
            self._unsubscribe = None
        self.lights.detach()
