"""shading_lab.qt.signals: `signals_blocked` silences its objects inside the block only, gives each
back its own earlier setting (an object blocked before stays blocked), also after an exception."""
from __future__ import annotations

import pytest
from PySide6 import QtCore

from shading_lab.qt.signals import signals_blocked


class Echo(QtCore.QObject):
    said = QtCore.Signal(int)


@pytest.fixture
def echoes(qapp):
    heard = []
    a, b = Echo(), Echo()
    a.said.connect(lambda v: heard.append(("a", v)))
    b.said.connect(lambda v: heard.append(("b", v)))
    return a, b, heard


def test_signals_are_silent_inside_the_block_and_heard_after_it(echoes):
    a, b, heard = echoes
    with signals_blocked(a, b):
        a.said.emit(1)
        b.said.emit(2)
    assert heard == []
    a.said.emit(3)
    b.said.emit(4)
    assert heard == [("a", 3), ("b", 4)]


def test_an_object_blocked_before_stays_blocked_and_nesting_unwinds(echoes):
    a, b, heard = echoes
    b.blockSignals(True)
    with signals_blocked(a, b):
        with signals_blocked(a):
            pass
        a.said.emit(1)                  # still inside the outer block
    a.said.emit(2)
    b.said.emit(3)
    assert heard == [("a", 2)] and b.signalsBlocked()


def test_an_exception_inside_the_block_leaves_no_object_deaf(echoes):
    a, b, heard = echoes
    with pytest.raises(RuntimeError):
        with signals_blocked(a, b):
            raise RuntimeError("a widget refused the value")
    a.said.emit(5)
    assert heard == [("a", 5)] and not b.signalsBlocked()
