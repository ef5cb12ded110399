"""Undo and redo of shading changes: `StateHistory` over the one ShadingState.

Every change of the state is one step, except while a gesture is under way
(`begin_gesture` ... `end_gesture`, a slider held): then all its changes are one step.
Undoing puts the state back as it was before the step (one notification, so the panels
and the scene follow as they do for any change) and makes the step redoable; a new change
after an undo drops what could be redone.  No Qt here but the signal that says what can
be undone, for the Edit menu.
"""
from __future__ import annotations

from PySide6 import QtCore

from ..core.state import ShadingState

__all__ = ["StateHistory", "MAX_STEPS"]

MAX_STEPS = 200


class StateHistory(QtCore.QObject):
    changed = QtCore.Signal()          # what can be undone or redone changed

    def __init__(self, state: ShadingState, parent: QtCore.QObject | None = None):
        super().__init__(parent)
        self.state = state
        self._undo: list[dict] = []    # the state before each step
        self._redo: list[dict] = []
        self._before = state.to_dict()
        self._gesture: dict | None = None
        self._applying = False
        self._unsubscribe = state.subscribe(self._state_changed)

    def can_undo(self) -> bool:
        return bool(self._undo)

    def can_redo(self) -> bool:
        return bool(self._redo)

    def _state_changed(self, changed: set[str]) -> None:
        now = self.state.to_dict()
        if not self._applying and self._gesture is None:
            self._push(self._before)
        self._before = now

    def _push(self, snapshot: dict) -> None:
        self._undo.append(snapshot)
        del self._undo[:-MAX_STEPS]
        self._redo.clear()
        self.changed.emit()

    def begin_gesture(self) -> None:
        """From now until `end_gesture`, the changes make one step."""
        if self._gesture is None:
            self._gesture = self.state.to_dict()

    def end_gesture(self) -> None:
        start, self._gesture = self._gesture, None
        if start is not None and start != self.state.to_dict():
            self._push(start)

    def _apply(self, snapshot: dict) -> None:
        self._applying = True
        try:
            self.state.update(**snapshot)
        finally:
            self._applying = False
        self._before = self.state.to_dict()

    def undo(self) -> bool:
        if not self._undo:
            return False
        self._redo.append(self.state.to_dict())
        self._apply(self._undo.pop())
        self.changed.emit()
        return True

    def redo(self) -> bool:
        if not self._redo:
            return False
        self._undo.append(self.state.to_dict())
        self._apply(self._redo.pop())
        self.changed.emit()
        return True

    def detach(self) -> None:
        self._unsubscribe()
