"""The picked-point readout: p, n, v, and for the chosen light l, r or h, its attenuation and spot
factors and its three terms; then the terms summed over the lights and the colour.

Shows what `core.picking.pick` returned for the clicked pixel (or a hint when the click missed
the surface).  It edits nothing; choosing a light emits `light_chosen(index)` so the view
draws that light's vectors.
"""
from __future__ import annotations

import numpy as np
from PySide6 import QtCore, QtGui, QtWidgets

from ...render.overlays import VECTOR_COLORS
from ..language import mark, tr
from ..signals import signals_blocked
from ..widgets import Combo

__all__ = ["PointReadout", "format_probe"]

_C = "PointReadout"
_HINT = mark(_C, "Click the surface to see p and the vectors l, v, n, r there.")

# (key, label, where: "point" for the probe, "light" for the chosen light's entry)
ROWS = (("p", "p", "point"), ("n", "n", "point"), ("v", "v", "point"),
        ("l", "l", "light"), ("r", "r", "light"), ("h", "h", "light"), ("factors", mark(_C, "att, spot"), "light"),
        ("light_ambient", mark(_C, "its ambient"), "light"), ("light_diffuse", mark(_C, "its diffuse"), "light"),
        ("light_specular", mark(_C, "its specular"), "light"),
        ("ambient", mark(_C, "ambient"), "point"), ("diffuse", mark(_C, "diffuse"), "point"),
        ("specular", mark(_C, "specular"), "point"),
        ("color", "I", "point"))
TIPS = {"p": mark(_C, "the surface point (scene coordinates)"), "n": mark(_C, "the unit normal at p"),
        "v": mark(_C, "unit vector from p toward the viewer c"),
        "l": mark(_C, "unit vector from p toward the chosen light (q - p normalised, or q for a directional light)"),
        "r": mark(_C, "the perfect reflector r = 2(l.n)n - l (the Phong specular term uses r.v)"),
        "h": mark(_C, "the halfway vector h = (l + v)/|l + v| (the Blinn-Phong specular term uses n.h)"),
        "factors": mark(_C, "the chosen light's distance attenuation 1/(a + b d + c d^2) and spotlight factor"),
        "light_ambient": mark(_C, "Ka La of the chosen light (RGB)"),
        "light_diffuse": mark(_C, "att spot Kd Ld max(l.n, 0) of the chosen light (RGB)"),
        "light_specular": mark(_C, "att spot Ks Ls S of the chosen light (RGB; 0 where l.n <= 0)"),
        "ambient": mark(_C, "Ka La summed over the lights that are on (RGB)"),
        "diffuse": mark(_C, "the diffuse terms summed over the lights (RGB)"),
        "specular": mark(_C, "the specular terms summed over the lights (RGB)"),
        "color": mark(_C, "I = ambient + diffuse + specular, clamped to [0, 1]")}


def _fmt(v) -> str:
    a = np.asarray(v, dtype=float).ravel()
    return "(" + ", ".join(f"{x:.3f}" for x in a) + ")"


def format_probe(probe: dict | None, light: int | None = None) -> dict[str, str]:
    """The text of each readout row for `probe`, with the entry of light number `light`
    (default: the first light that is on) in the light rows."""
    if probe is None:
        return {k: "" for k, _, _ in ROWS}
    entries = probe.get("lights", [])
    chosen = next((x for x in entries if x["index"] == light), entries[0] if entries else None)
    out = {}
    for key, _, where in ROWS:
        if where == "point":
            out[key] = _fmt(probe[key]) if probe.get(key) is not None else "-"
        elif chosen is None:
            out[key] = tr(_C, "- (no light is on)")
        elif key == "factors":
            out[key] = f"{chosen['att']:.3f}, {chosen['spot']:.3f}"
        else:
            out[key] = _fmt(chosen[key.removeprefix("light_")])
    return out


class PointReadout(QtWidgets.QDockWidget):
    light_chosen = QtCore.Signal(int)

    def __init__(self, parent: QtWidgets.QWidget | None = None):
        super().__init__(tr(_C, "Picked point"), parent)
        self.setObjectName("PointReadout")
        body = QtWidgets.QWidget()
        form = QtWidgets.QFormLayout(body)
        self.hint = QtWidgets.QLabel(tr(_C, _HINT))
        self.hint.setWordWrap(True)
        form.addRow(self.hint)
        self.light = Combo()
        self.light.setObjectName("readout_light")
        self.light.setToolTip(tr(_C, "the light whose vectors, factors and terms the rows below show"))
        self.light.currentIndexChanged.connect(self._light_changed)
        form.addRow(tr(_C, "light"), self.light)
        self.labels: dict[str, QtWidgets.QLabel] = {}
        # fixed widths: a click must not resize the dock (and with it the view and its picture)
        mono = QtGui.QFontDatabase.systemFont(QtGui.QFontDatabase.SystemFont.FixedFont)
        width = QtGui.QFontMetrics(mono).horizontalAdvance("(-0.000, -0.000, -0.000)") + 8
        for key, text, _ in ROWS:
            value = QtWidgets.QLabel("")
            value.setObjectName(f"readout_{key}")
            value.setTextInteractionFlags(QtCore.Qt.TextInteractionFlag.TextSelectableByMouse)
            value.setFont(mono)
            value.setFixedWidth(width)
            value.setToolTip(tr(_C, TIPS[key]))
            name = QtWidgets.QLabel(tr(_C, text))
            name.setToolTip(tr(_C, TIPS[key]))
            if key in VECTOR_COLORS:
                r, g, b = (int(255 * c) for c in VECTOR_COLORS[key])
                name.setText(f'<span style="color: rgb({r},{g},{b})">&#9632;</span> {text}')
            self.labels[key] = value
            form.addRow(name, value)
        self.swatch = QtWidgets.QLabel()
        self.swatch.setFixedHeight(18)
        self.swatch.setFixedWidth(width)
        self.hint.setFixedWidth(width + 70)
        self.hint.setMinimumHeight(self.hint.heightForWidth(width + 70))     # both of its lines, always
        form.addRow("", self.swatch)
        scroll = QtWidgets.QScrollArea()        # the dock may shrink: its form scrolls
        scroll.setWidgetResizable(True)
        scroll.setWidget(body)
        self.setWidget(scroll)
        self.probe: dict | None = None
        self.light_count = 1
        self.show_probe(None)

    def set_light_count(self, n: int) -> None:
        """The state has `n` lights: before a click, the light choice offers each of them."""
        self.light_count = n
        if self.probe is None:
            self.show_probe(None)

    @property
    def chosen_light(self) -> int | None:
        return self.light.currentData()

    def _light_changed(self, _=None) -> None:
        self._fill()
        if self.chosen_light is not None:
            self.light_chosen.emit(self.chosen_light)

    def show_probe(self, probe: dict | None) -> None:
        self.probe = probe
        keep = self.chosen_light
        with signals_blocked(self.light):
            self.light.clear()
            indices = [e["index"] for e in probe.get("lights", [])] if probe is not None else \
                list(range(self.light_count))
            for i in indices:
                self.light.addItem(tr(_C, "light {index}", index=i), i)
            self.light.setCurrentIndex(max(self.light.findData(keep), 0))
        self._fill()

    def _fill(self) -> None:
        probe = self.probe
        for key, text in format_probe(probe, self.chosen_light).items():
            self.labels[key].setText(text)
        if probe is None:
            self.hint.setText(tr(_C, _HINT))
            self.swatch.setStyleSheet("")
            return
        px = probe.get("pixel")
        self.hint.setText(tr(_C, "pixel {x}, {y}", x=px[0], y=px[1]) if px is not None else tr(_C, "picked point"))
        c = np.clip(np.asarray(probe.get("color", (0, 0, 0)), dtype=float), 0, 1)
        r, g, b = (int(round(255 * x)) for x in c[:3])
        self.swatch.setStyleSheet(f"background-color: rgb({r},{g},{b});")
