"""Every other-format file that crashed VTK's readers or was read as half a mesh, opened in the window
through File > Open (read at once) and in the background loader: the window lives, says one line,
and the model on screen stays."""
from __future__ import annotations

import numpy as np
import pytest

from tests.meshio_course.formats.test_untrusted_formats import REFUSED


def _assert_still_shows(window, before, frame_before, name):
    box = window.last_message
    assert box is not None and box.isVisible()
    text = box.informativeText()
    assert box.text() == f"Could not open {name}"
    assert "\n" not in text and name in text and "Traceback" not in text, text
    box.close()
    assert window.view.mesh is before and window.current_path.endswith("teapot.course")
    assert np.array_equal(window.view.image(), frame_before)


@pytest.mark.parametrize("label", list(REFUSED))
def test_file_open_of_a_reported_file_keeps_the_window_and_the_model(window, qtbot, tmp_path, label):
    content, fragment = REFUSED[label]
    path = tmp_path / "untrusted.dat"
    path.write_bytes(content)
    before, frame_before = window.view.mesh, window.view.image()
    window.act_open.trigger()
    dlg = window.file_dialog
    dlg.selectFile(str(path))
    dlg.accept()
    qtbot.waitUntil(lambda: window.last_message is not None and window.last_message.isVisible())
    assert fragment in window.last_message.informativeText()
    _assert_still_shows(window, before, frame_before, path.name)
    window.panel.sliders["ka"].slider.setValue(500)          # and the window still works
    assert window.state.ka == pytest.approx(0.5)


def test_the_background_loader_refuses_every_reported_file_too(window, qtbot, tmp_path):
    window.loader.threshold_bytes = 0           # every file through the loading thread
    before, frame_before = window.view.mesh, window.view.image()
    for k, (label, (content, fragment)) in enumerate(REFUSED.items()):
        path = tmp_path / f"untrusted-{k}.dat"
        path.write_bytes(content)
        with qtbot.waitSignal(window.loader.failed, timeout=60000) as failed:
            window.open_path(path)
        assert fragment in str(failed.args[0]), (label, str(failed.args[0]))
        _assert_still_shows(window, before, frame_before, path.name)
