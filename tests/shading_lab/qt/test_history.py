"""shading_lab.qt.history: undo and redo round trips put back the exact state (compared with copies
the test takes itself), a gesture is one step, a change after an undo drops the redo, each undo
notifies once, the history keeps MAX_STEPS steps, and a detached history records nothing."""
from __future__ import annotations

import pytest

from shading_lab.core.state import ShadingState
from shading_lab.qt.history import MAX_STEPS, StateHistory


@pytest.fixture
def state():
    return ShadingState(lights=[{}, {"position": (0.0, 4.0, 0.0)}])


@pytest.fixture
def history(qapp, state):
    h = StateHistory(state)
    yield h
    h.detach()


def test_undo_and_redo_walk_the_steps_back_and_forth_exactly(state, history):
    seen = [state.copy()]
    state.update(ka=0.3)
    seen.append(state.copy())
    state.update(kd=0.2, specular="blinn")
    seen.append(state.copy())
    state.set_light(1, on=False, ld=(0.1, 0.2, 0.3))
    seen.append(state.copy())
    for k in (2, 1, 0):
        assert history.undo() is True
        assert state == seen[k]
    assert not history.can_undo() and history.undo() is False and state == seen[0]
    for k in (1, 2, 3):
        assert history.redo() is True
        assert state == seen[k]
    assert not history.can_redo() and history.redo() is False


def test_one_undo_is_one_notification_of_what_it_changed(state, history):
    state.update(ka=0.4, kd=0.1)
    heard = []
    state.subscribe(heard.append)
    history.undo()
    assert heard == [{"ka", "kd"}]
    assert history.can_redo() and not history.can_undo()          # the undo made no step of its own


def test_a_gesture_is_one_step_and_one_that_ends_where_it_began_is_none(state, history):
    before = state.copy()
    history.begin_gesture()
    for v in (0.11, 0.22, 0.33, 0.44):
        state.update(ks=v)
    history.end_gesture()
    assert history.undo() and state == before and not history.can_undo()
    history.redo()
    assert state.ks == 0.44
    history.begin_gesture()
    state.update(ks=0.9)
    state.update(ks=0.44)
    history.end_gesture()
    history.undo()
    assert state == before                                        # the empty gesture left no step


def test_a_change_after_an_undo_drops_what_could_be_redone(state, history):
    state.update(ka=0.3)
    state.update(ka=0.6)
    history.undo()
    state.update(kd=0.05)
    assert not history.can_redo() and history.redo() is False
    after = state.copy()
    history.undo()
    assert state.ka == 0.3 and state.kd != 0.05
    history.redo()
    assert state == after


def test_the_changed_signal_follows_each_step_undo_and_redo(state, history):
    count = []
    history.changed.connect(lambda: count.append(1))
    state.update(ka=0.3)
    history.undo()
    history.redo()
    history.undo()                                                # the redone step, undone again
    assert len(count) == 4
    assert history.undo() is False and len(count) == 4            # nothing more to undo, no signal


def test_the_history_keeps_the_last_max_steps_steps(state, history):
    values = [i / 1000 for i in range(1, MAX_STEPS + 6)]
    for v in values:
        state.update(ka=v)
    for _ in range(MAX_STEPS):
        assert history.undo()
    assert history.undo() is False
    assert state.ka == values[4]                 # the state before the first step kept: after the 5th change


def test_a_detached_history_records_nothing(state, history):
    history.detach()
    state.update(ka=0.7)
    assert not history.can_undo()
