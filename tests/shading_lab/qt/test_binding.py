"""The Qt binding must keep Python's reference counts: PySide6 6.12.0 on Python 3.11 drops a
reference to None on every void call and to True/False on every signal emit, so a window
crashes ("deallocating None") after a few thousand frames.  pyproject pins it below 6.12."""
from __future__ import annotations

import sys

from PySide6 import QtCore, QtWidgets


class _Emitter(QtCore.QObject):
    sig = QtCore.Signal(float)


def test_qt_calls_keep_refcounts_of_none_and_bools(qapp):
    label = QtWidgets.QLabel()
    e = _Emitter()
    e.sig.connect(lambda v: None)
    before = sys.getrefcount(None), sys.getrefcount(True), sys.getrefcount(False)
    for _ in range(500):
        qapp.processEvents()
        label.setText("x")
        e.sig.emit(1.0)
    after = sys.getrefcount(None), sys.getrefcount(True), sys.getrefcount(False)
    drift = [a - b for a, b in zip(after, before)]
    assert all(abs(d) < 100 for d in drift), f"reference counts drifted by {drift} over 500 Qt calls"
