"""`signals_blocked`: set widgets to a value without their signals echoing back into the state.

Every place that mirrors the state into a widget uses this one context manager instead of a
`blockSignals(True)` / `blockSignals(False)` pair or a `_syncing` flag, so an exception while
setting the value can never leave a widget deaf.
"""
from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager

from PySide6 import QtCore


@contextmanager
def signals_blocked(*objects: QtCore.QObject) -> Iterator[None]:
    """Block the signals of `objects` inside the block; each gets back its previous setting."""
    before = [o.blockSignals(True) for o in objects]
    try:
        yield
    finally:
        for o, was in zip(objects, before):
            o.blockSignals(was)
