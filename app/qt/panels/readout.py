"""The picked-point readout: p, the vectors l, v, n, r, the three Phong terms and the colour.

Shows what `oracle.probe` returned for the clicked pixel (or a hint when the
click missed the surface).  Display only: it edits nothing.
"""
from __future__ import annotations

import numpy as np
from PySide6 import QtCore, QtGui, QtWidgets

from ...render.overlays import VECTOR_COLORS

__all__ = ["PointReadout", "format_probe"]

ROWS = (("p", "p"), ("n", "n"), ("l", "l"), ("v", "v"), ("r", "r"),
        ("ambient", "ambient"), ("diffuse", "diffuse"), ("specular", "specular"), ("color", "I"))
TIPS = {"p": "the surface point (scene coordinates)", "n": "the unit normal at p",
        "l": "unit vector from p toward the light q", "v": "unit vector from p toward the viewer c",
        "r": "the perfect reflector r = 2(l.n)n - l", "ambient": "ka La (RGB)",
        "diffuse": "kd Ld max(l.n, 0) (RGB)", "specular": "ks Ls max(r.v, 0)^shininess (RGB; 0 where l.n <= 0)",
        "color": "I = ambient + diffuse + specular, clamped to [0, 1]"}


def _fmt(v) -> str:
    a = np.asarray(v, dtype=float).ravel()
    return "(" + ", ".join(f"{x:.3f}" for x in a) + ")"


def format_probe(probe: dict | None) -> dict[str, str]:
    """The text of each readout row for `probe`."""
    if probe is None:
        return {k: "" for k, _ in ROWS}
    return {k: (_fmt(probe[k]) if k in probe and probe[k] is not None else "-") for k, _ in ROWS}


class PointReadout(QtWidgets.QDockWidget):
    def __init__(self, parent: QtWidgets.QWidget | None = None):
        super().__init__("Picked point", parent)
        self.setObjectName("PointReadout")
        body = QtWidgets.QWidget()
        form = QtWidgets.QFormLayout(body)
        self.hint = QtWidgets.QLabel("Click the surface to see p and the vectors l, v, n, r there.")
        self.hint.setWordWrap(True)
        form.addRow(self.hint)
        self.labels: dict[str, QtWidgets.QLabel] = {}
        # fixed widths: a click must not resize the dock (and with it the view and its picture)
        mono = QtGui.QFontDatabase.systemFont(QtGui.QFontDatabase.SystemFont.FixedFont)
        width = QtGui.QFontMetrics(mono).horizontalAdvance("(-0.000, -0.000, -0.000)") + 8
        for key, text in ROWS:
            value = QtWidgets.QLabel("")
            value.setObjectName(f"readout_{key}")
            value.setTextInteractionFlags(QtCore.Qt.TextInteractionFlag.TextSelectableByMouse)
            value.setFont(mono)
            value.setFixedWidth(width)
            value.setToolTip(TIPS[key])
            name = QtWidgets.QLabel(text)
            name.setToolTip(TIPS[key])
            if key in VECTOR_COLORS:
                r, g, b = (int(255 * c) for c in VECTOR_COLORS[key])
                name.setText(f'<span style="color: rgb({r},{g},{b})">&#9632;</span> {text}')
            self.labels[key] = value
            form.addRow(name, value)
        self.swatch = QtWidgets.QLabel()
        self.swatch.setFixedHeight(18)
        self.swatch.setFixedWidth(width)
        self.hint.setFixedWidth(width + 70)
        form.addRow("", self.swatch)
        self.setWidget(body)
        self.probe: dict | None = None

    def show_probe(self, probe: dict | None) -> None:
        self.probe = probe
        for key, text in format_probe(probe).items():
            self.labels[key].setText(text)
        if probe is None:
            self.hint.setText("Click the surface to see p and the vectors l, v, n, r there.")
            self.swatch.setStyleSheet("")
            return
        px = probe.get("pixel")
        self.hint.setText(f"pixel {px[0]}, {px[1]}" if px is not None else "picked point")
        c = np.clip(np.asarray(probe.get("color", (0, 0, 0)), dtype=float), 0, 1)
        r, g, b = (int(round(255 * x)) for x in c[:3])
        self.swatch.setStyleSheet(f"background-color: rgb({r},{g},{b});")
