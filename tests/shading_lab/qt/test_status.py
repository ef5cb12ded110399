"""shading_lab.qt.status: the status bar's message is never cut off (elided on screen, whole in the
tooltip and in currentMessage), and its counters say what the mesh and the last frame are, with
the box centre and lengths (worked out by hand) in the tooltip."""
from __future__ import annotations

import numpy as np
import pytest

from meshio_course.mesh import CourseMesh
from shading_lab.qt.status import StatusBar


@pytest.fixture
def bar(qtbot):
    b = StatusBar()
    qtbot.addWidget(b)
    b.resize(400, 24)
    b.show()
    qtbot.waitExposed(b)
    return b


def test_a_long_message_is_elided_on_screen_and_whole_in_the_tooltip(bar):
    text = "read " + "/very/long/folder" * 30 + "/teapot.course: 3,644 vertices"
    bar.showMessage(text)
    shown = bar.message_label.text()
    assert shown != text and "\u2026" in shown and len(shown) < len(text)
    assert shown.startswith("read ") and shown.endswith("vertices")              # elided in the middle
    assert bar.message_label.toolTip() == text and bar.currentMessage() == text
    bar.show_text("short")
    assert bar.message_label.text() == "short" and bar.currentMessage() == "short"


def test_a_message_with_a_time_clears_itself_and_one_without_stays(bar, qtbot):
    bar.show_text("saved", ms=30)
    assert bar.currentMessage() == "saved"
    qtbot.waitUntil(lambda: bar.currentMessage() == "", timeout=5000)
    bar.show_text("stays", ms=30)
    bar.show_text("stays too")                           # a message without a time stops the clock
    qtbot.wait(100)
    assert bar.currentMessage() == "stays too"


def test_the_counters_by_hand(bar):
    points = np.array([[-1.0, 0.0, 0.5], [3.0, 2.0, -0.5], [0.0, 1.0, 0.0]])
    bar.show_mesh(CourseMesh(np.tile(points, (5000, 1)), np.tile([[0, 1, 2]], (4321, 1))))
    assert bar.counts.text() == "15,000 vertices, 4,321 faces"
    assert bar.counts.toolTip() == "centre (1, 1, 0), box 4 x 2 x 1"
    bar.show_mesh(None)
    assert bar.counts.text() == "no model" and bar.counts.toolTip() == ""
    bar.show_normals("angle")
    assert bar.normals.text() == "normals: angle"
    bar.show_frame(12.4, stand_in=True)
    assert bar.frame.text() == "12 ms LOD" and "level-of-detail" in bar.frame.toolTip()
    bar.show_frame(7.6, stand_in=False)
    assert bar.frame.text() == "8 ms"


def test_a_made_message_is_made_again_on_retranslate(bar):
    made = iter(["first", "second"])
    bar.show_made(lambda: next(made))
    assert bar.currentMessage() == "first"
    bar.retranslate()
    assert bar.currentMessage() == "second"
