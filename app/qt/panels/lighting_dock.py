"""The Lighting dock (the lighting panel): a dock whose widgets edit the one ShadingState, two-way.

A user's edit calls `state.update(...)`; the scene, subscribed to the state,
re-renders.  Any change of the state (a preset, a loaded JSON file, another
widget) moves the widgets here through the panel's own subscription, without
echoing back.  The panel never touches VTK.  Things that are not part of the
state (reset the camera, the 2x2 view, overlays) go out as signals for the window.
"""
from __future__ import annotations

import os

from PySide6 import QtCore, QtWidgets

from ...core.state import (
    CAMERAS,
    INTERPOLATIONS,
    NORMALS_SOURCES,
    PRESETS,
    REPRESENTATIONS,
    SPECULAR_MODELS,
    TERMS,
    ShadingState,
    ShadingStateError,
)
from ..widgets import ColorButton, Combo, SliderSpin, file_dialog, spin
from .lights_box import LightsBox

__all__ = ["LightingPanel"]

INTERP_LABELS = {"flat": "Flat", "gouraud": "Gouraud (per vertex)", "phong": "Phong (per pixel)"}
NORMALS_LABELS = {"file": "from file", "constant": "constant weights", "area": "area weights",
                  "angle": "angle weights", "max": "Max's weights"}
CAMERA_LABELS = {"course": "course (identity view, HW#21)", "orbit": "orbit (perspective)"}
REPR_LABELS = {"surface": "surface", "wireframe": "wireframe"}
SPECULAR_LABELS = {"phong": "Phong: (r.v)^shininess", "blinn": "Blinn-Phong: (n.h)^shininess"}
TERMS_LABELS = {"all": "all (ambient + diffuse + specular)", "ambient": "ambient only",
                "diffuse": "diffuse only", "specular": "specular only"}


def _combo(labels: dict[str, str], keys) -> QtWidgets.QComboBox:
    c = Combo()
    for k in keys:
        c.addItem(labels.get(k, k), k)
    return c


class LightingPanel(QtWidgets.QDockWidget):
    """Dock with the Phong coefficients, light, interpolation, normals, camera, presets, overlays."""

    reset_camera_requested = QtCore.Signal()
    quad_view_toggled = QtCore.Signal(bool)
    overlays_changed = QtCore.Signal(dict)
    message = QtCore.Signal(str)          # one-line notices for the status bar / a message box
    error = QtCore.Signal(str)
    interacting = QtCore.Signal(bool)     # a slider is being dragged (level of detail may stand in)

    def __init__(self, state: ShadingState, parent: QtWidgets.QWidget | None = None):
        super().__init__("Lighting", parent)
        self.setObjectName("LightingPanel")
        self.state = state
        self.file_dialog: QtWidgets.QFileDialog | None = None
        self._syncing = False
        body = QtWidgets.QWidget()
        outer = QtWidgets.QVBoxLayout(body)

        # -- material ---------------------------------------------------------------
        g = QtWidgets.QGroupBox("Material (Phong)")
        f = QtWidgets.QFormLayout(g)
        self.sliders: dict[str, SliderSpin] = {
            "ka": SliderSpin(0, 1, step=0.01, what="ka"),
            "kd": SliderSpin(0, 1, step=0.01, what="kd"),
            "ks": SliderSpin(0, 1, step=0.01, what="ks"),
            "shininess": SliderSpin(0, 100000, log_from=1, decimals=1, what="shininess"),
        }
        tips = {"ka": "ka: ambient reflection coefficient, 0-1", "kd": "kd: diffuse reflection coefficient, 0-1",
                "ks": "ks: specular reflection coefficient, 0-1",
                "shininess": "the specular exponent, 0-100000 (logarithmic slider; its left end is 0, "
                             "where 0^0 = 1 makes the highlight fill the lit side)"}
        for name, w in self.sliders.items():
            w.setObjectName(f"slider_{name}")
            w.setToolTip(tips[name])
            w.slider.setToolTip(tips[name])
            w.spin.setToolTip(tips[name])
            w.valueChanged.connect(lambda v, n=name: self._edit(**{n: v}))
            w.dragging.connect(self.interacting.emit)
            w.refused.connect(self.message)
            f.addRow(name, w)
        self.specular = _combo(SPECULAR_LABELS, SPECULAR_MODELS)
        self.specular.setToolTip("the specular term: Phong's reflection vector r or Blinn's halfway vector h")
        f.addRow("specular", self.specular)
        self.colors: dict[str, ColorButton] = {}
        for name, label in (("color", "material colour"), ("background", "background")):
            b = ColorButton(f"Choose {label}")
            b.setToolTip({"color": "the material's colour: the tint of the ambient and diffuse terms",
                          "background": "the background colour behind the model"}[name])
            b.setObjectName(f"color_{name}")
            b.colorChanged.connect(lambda rgb, n=name: self._edit(**{n: rgb}))
            self.colors[name] = b
            f.addRow(label, b)
        outer.addWidget(g)

        # -- lights -------------------------------------------------------------------
        self.lights = LightsBox(state)
        self.lights.error.connect(self.error)
        self.lights.message.connect(self.message)
        outer.addWidget(self.lights)

        # -- surface -----------------------------------------------------------------------
        gs = QtWidgets.QGroupBox("Surface")
        fs = QtWidgets.QFormLayout(gs)
        self.interpolation = _combo(INTERP_LABELS, INTERPOLATIONS)
        self.normals_source = _combo(NORMALS_LABELS, NORMALS_SOURCES)
        self.representation = _combo(REPR_LABELS, REPRESENTATIONS)
        self.terms = _combo(TERMS_LABELS, TERMS)
        self.combos = {"interpolation": self.interpolation, "normals_source": self.normals_source,
                       "representation": self.representation, "terms": self.terms,
                       "specular": self.specular}
        self.crease = spin(0, 180, 1, 1.0, suffix=" deg", what="crease angle")
        self.crease.setSpecialValueText("off")
        self.crease.setToolTip("split vertices along edges sharper than this angle, 0-180 degrees (off: 0)")
        self.crease.refused.connect(self.message)
        self.crease.valueChanged.connect(lambda v: self._edit(crease_angle=float(v)))
        self.quad = QtWidgets.QCheckBox("2x2: ambient, diffuse, specular, sum")
        self.quad.setToolTip("four views side by side: each term of the formula alone, and their sum")
        self.quad.toggled.connect(self.quad_view_toggled)
        self.interpolation.setToolTip("flat: one normal per face; Gouraud: the formula at the vertices, colours "
                                      "interpolated; Phong: normals interpolated, the formula per pixel")
        self.normals_source.setToolTip("the vertex normals shaded: the file's, or computed with a weighting")
        self.representation.setToolTip("the surface, or its edges only")
        self.terms.setToolTip("show one term of the formula alone, or all three")
        fs.addRow("interpolation", self.interpolation)
        fs.addRow("normals", self.normals_source)
        fs.addRow("crease angle", self.crease)
        fs.addRow("representation", self.representation)
        fs.addRow("terms", self.terms)
        fs.addRow("", self.quad)
        outer.addWidget(gs)

        # -- camera --------------------------------------------------------------------------
        gc = QtWidgets.QGroupBox("Camera")
        hc = QtWidgets.QHBoxLayout(gc)
        self.camera = _combo(CAMERA_LABELS, CAMERAS)
        self.combos["camera"] = self.camera
        self.camera.setToolTip("course: identity view and projection, the lecture's picture (HW#21); "
                               "orbit: a perspective camera you turn with the mouse")
        self.reset_button = QtWidgets.QPushButton("Reset")
        self.reset_button.setToolTip("orbit: back to the view where the model fits; course: the viewer c back "
                                     "at the lecture's (0, 0, 5)")
        self.reset_button.clicked.connect(self.reset_camera_requested)
        hc.addWidget(self.camera, 1)
        hc.addWidget(self.reset_button)
        outer.addWidget(gc)
        for name, c in self.combos.items():
            c.setObjectName(f"combo_{name}")
            c.currentIndexChanged.connect(lambda _, n=name, c=c: self._edit(**{n: c.currentData()}))

        # -- presets ----------------------------------------------------------------------------
        gp = QtWidgets.QGroupBox("Presets")
        vp = QtWidgets.QGridLayout(gp)
        self.preset = Combo()
        self.preset.addItems(list(PRESETS))
        self.apply_preset_button = QtWidgets.QPushButton("Apply")
        self.apply_preset_button.clicked.connect(lambda: self.apply_preset(self.preset.currentText()))
        self.save_button = QtWidgets.QPushButton("Save...")
        self.save_button.clicked.connect(self.save_state_dialog)
        self.load_button = QtWidgets.QPushButton("Load...")
        self.load_button.clicked.connect(self.load_state_dialog)
        self.preset.setToolTip("a built-in material and light")
        self.apply_preset_button.setToolTip("replace the material and the lights with the preset's "
                                            "(the camera and the surface settings stay)")
        self.save_button.setToolTip("save every shading setting as a JSON file")
        self.load_button.setToolTip("load the shading settings from a JSON file")
        vp.addWidget(self.preset, 0, 0, 1, 2)
        vp.addWidget(self.apply_preset_button, 0, 2)
        vp.addWidget(self.save_button, 1, 1)
        vp.addWidget(self.load_button, 1, 2)
        outer.addWidget(gp)

        # -- overlays -----------------------------------------------------------------------------
        go = QtWidgets.QGroupBox("Overlays")
        vo = QtWidgets.QVBoxLayout(go)
        self.overlay_boxes = {
            "normals": QtWidgets.QCheckBox("vertex normals"),
            "box": QtWidgets.QCheckBox("bounding box"),
            "error": QtWidgets.QCheckBox("normal error heat map (analytic surfaces)"),
            "lights": QtWidgets.QCheckBox("light glyphs (a ball at q, an arrow for a direction or a cone)"),
        }
        self.overlay_boxes["lights"].setChecked(True)
        overlay_tips = {"normals": "a short line along each vertex normal",
                        "box": "the model's bounding box (the HW#21 report's box)",
                        "error": "the surface coloured by the angle between its normals and the exact ones, "
                                 "0-10 degrees, where the surface is known",
                        "lights": "where the lights are: a ball at q (coloured Ld, grey when off), an arrow "
                                  "along a spot's axis or toward the origin for a directional light"}
        for k, b in self.overlay_boxes.items():
            b.setToolTip(overlay_tips[k])
            b.setObjectName(f"overlay_{k}")
            b.toggled.connect(lambda _=None: self.overlays_changed.emit(self.overlays()))
            vo.addWidget(b)
        outer.addWidget(go)
        outer.addStretch(1)

        scroll = QtWidgets.QScrollArea()
        scroll.setWidgetResizable(True)
        scroll.setWidget(body)
        self.setWidget(scroll)           # the dock may shrink: its form scrolls

        self._unsubscribe = state.subscribe(self._state_changed)
        self.sync_from_state()

    # -- state -> widgets ---------------------------------------------------------------------------
    def _state_changed(self, changed: set[str]) -> None:
        self.sync_from_state(changed)
        if "shininess" in changed and self.state.shininess == 0:
            self.message.emit("shininess 0: 0^0 = 1, so the specular term fills the whole lit side")

    def sync_from_state(self, changed: set[str] | None = None) -> None:
        """Move every widget to the state's value (without emitting edits)."""
        s = self.state
        self._syncing = True
        try:
            for name, w in self.sliders.items():
                if changed is None or name in changed:
                    w.setValue(getattr(s, name))
            for name, b in self.colors.items():
                if changed is None or name in changed:
                    b.setColor(getattr(s, name))
            for name, c in self.combos.items():
                if changed is None or name in changed:
                    self._set_combo(c, getattr(s, name))
            if changed is None or "crease_angle" in changed:
                self.crease.blockSignals(True)
                self.crease.setValue(s.crease_angle)
                self.crease.blockSignals(False)
        finally:
            self._syncing = False

    @staticmethod
    def _set_combo(c: QtWidgets.QComboBox, value) -> None:
        i = c.findData(value)
        c.blockSignals(True)
        c.setCurrentIndex(i)
        c.blockSignals(False)

    # -- widgets -> state ------------------------------------------------------------------------------
    def _edit(self, **fields) -> None:
        if self._syncing:
            return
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
        self.message.emit(f"preset '{name}' applied")

    def load_state_file(self, path: str) -> bool:
        """Load a state JSON file into the one state (all fields); False and an error on failure."""
        try:
            loaded = ShadingState.load(path)
        except ShadingStateError as e:
            self.error.emit(str(e))
            return False
        self.state.update(**loaded.to_dict())
        self.message.emit(f"state loaded from {path}")
        return True

    def save_state_file(self, path: str) -> bool:
        try:
            self.state.save(path)
        except OSError as e:
            self.error.emit(f"{path}: cannot write: {e.strerror or e}")
            return False
        self.message.emit(f"state saved to {path}")
        return True

    def _json_dialog(self, save: bool) -> QtWidgets.QFileDialog:
        return file_dialog(self, "Save shading state" if save else "Load shading state", os.getcwd(),
                           "Shading state (*.json);;All files (*)",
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
