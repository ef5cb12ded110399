"""The Surface dock: an exact surface at a fixed level, at the automatically chosen level, and Cancel."""
from __future__ import annotations

from PySide6 import QtCore, QtWidgets

from shading_lab.qt.panels.surface_dock import AUTOMATIC
from shading_lab.render.tessellation import LADDERS, choose_level, mesher

LEFT = QtCore.Qt.MouseButton.LeftButton


def cells_on_screen(window) -> int:
    return window.view.scene._poly.GetNumberOfCells()


def pick(combo: QtWidgets.QComboBox, data) -> None:
    """Choose the item holding `data`, as the user would."""
    i = combo.findData(data)
    assert i >= 0, (data, [combo.itemData(k) for k in range(combo.count())])
    combo.setCurrentIndex(i)


def test_panel_lists_the_surfaces_and_each_ladder(window):
    panel = window.surface
    assert [panel.surface.itemData(i) for i in range(panel.surface.count())] == list(LADDERS)
    assert panel.level == AUTOMATIC                          # the default detail
    pick(panel.surface, "torus")
    assert [panel.detail.itemData(i) for i in range(panel.detail.count())] == (
        [AUTOMATIC] + LADDERS["torus"][0] + [LADDERS["torus"][1]])
    assert window.view.mesh.n_faces == 1024                  # nothing replaced the teapot file yet
    view_menu = next(a.menu() for a in window.menuBar().actions() if a.text() == "&View")
    assert panel.toggleViewAction() in view_menu.actions()


def test_fixed_level_shows_that_tessellation_at_once(window, qtbot):
    panel = window.surface
    teapot = window.view.mesh
    pick(panel.surface, "sphere-uv")
    pick(panel.detail, 24)
    assert window.view.mesh is teapot                        # only Show replaces the file's model
    qtbot.mouseClick(panel.show_button, LEFT)
    expected = mesher("sphere-uv")(24)
    assert cells_on_screen(window) == expected.n_faces
    assert window.statusBar().counts.text() == f"{expected.n_points:,} vertices, {expected.n_faces:,} faces"
    assert f"{expected.n_faces} triangles" in panel.info.text() and "fixed level 24" in panel.info.text()
    assert "sphere-uv" in window.windowTitle()
    assert not panel.rechoose_button.isEnabled()             # a fixed level is not re-chosen
    # with the surface on screen, another level applies at once
    pick(panel.detail, 48)
    assert cells_on_screen(window) == mesher("sphere-uv")(48).n_faces
    assert cells_on_screen(window) != expected.n_faces
    shown = window.view.mesh
    window.state.update(ks=0.1, shininess=20.0)              # a state change re-chooses nothing
    assert window.view.mesh is shown


def test_automatic_shows_the_level_choose_level_picks(window, qtbot):
    panel = window.surface
    pick(panel.surface, "sphere-uv")
    assert panel.level == AUTOMATIC
    qtbot.mouseClick(panel.show_button, LEFT)
    size = window.view.viewport_size()
    independent = choose_level("sphere-uv", window.state, size)
    assert panel.choice.level == independent.level
    assert cells_on_screen(window) == mesher("sphere-uv")(independent.level).n_faces
    assert independent.level < LADDERS["sphere-uv"][0][-1]   # coarser than the finest candidate
    assert independent.reason and independent.reason in panel.info.text()
    assert f"at {size[0]}x{size[1]}" in independent.reason
    assert independent.reason in window.statusBar().currentMessage()
    assert panel.progress_dialog is None and not panel.busy and window.updatesEnabled()
    # a state change keeps the choice; Re-choose runs it again on request
    shown = window.view.mesh
    window.state.update(kd=0.5)
    assert window.view.mesh is shown
    assert panel.rechoose_button.isEnabled()
    qtbot.mouseClick(panel.rechoose_button, LEFT)
    assert window.view.mesh is not shown
    again = choose_level("sphere-uv", window.state, window.view.viewport_size())
    assert panel.choice.level == again.level
    assert cells_on_screen(window) == mesher("sphere-uv")(again.level).n_faces


def _cancel_when_the_dialog_shows(panel) -> list:
    """Press the progress dialog's Cancel button as soon as the event loop runs."""
    seen = []

    def press():
        dlg = panel.progress_dialog
        assert dlg is not None and dlg.isVisible()
        seen.append(dlg.labelText())
        dlg.findChild(QtWidgets.QPushButton).click()
    QtCore.QTimer.singleShot(0, press)
    return seen


def test_cancel_during_automatic_keeps_the_previous_model(window, qtbot):
    panel = window.surface
    teapot, teapot_cells = window.view.mesh, cells_on_screen(window)
    # the file's model on screen: cancelled Show keeps it
    pick(panel.surface, "sphere-uv")
    seen = _cancel_when_the_dialog_shows(panel)
    qtbot.mouseClick(panel.show_button, LEFT)
    assert seen and "sphere-uv" in seen[0]
    assert window.view.mesh is teapot and cells_on_screen(window) == teapot_cells
    assert "cancelled" in panel.info.text() and "cancelled" in window.statusBar().currentMessage()
    assert panel.choice is None and not panel.busy and panel.progress_dialog is None
    assert window.updatesEnabled()
    # a fixed level on screen: switching to automatic and cancelling keeps it, and the control
    pick(panel.detail, 16)
    qtbot.mouseClick(panel.show_button, LEFT)
    fixed, fixed_cells = window.view.mesh, cells_on_screen(window)
    assert fixed_cells == mesher("sphere-uv")(16).n_faces
    seen = _cancel_when_the_dialog_shows(panel)
    pick(panel.detail, AUTOMATIC)                            # applies at once: the choice starts
    assert seen
    assert window.view.mesh is fixed and cells_on_screen(window) == fixed_cells
    assert panel.level == 16                                 # the control says what is on screen
    assert panel.show_button.isEnabled()
