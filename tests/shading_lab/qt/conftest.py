"""GUI test set-up: real widgets under the Xvfb display that tests/conftest.py starts.

* Every test gets its own settings file (`$SHADING_LAB_SETTINGS` in tmp_path), so
  no test reads or writes the user's settings.
* An autouse fixture fails any test that leaves a QtInteractor open or a VTK
  render window alive (and closes them, so the next test starts clean).
* The GUI tests are skipped, with the reason, where no display can be had
  (no Xvfb installed: `make sysdeps` installs it).
"""
from __future__ import annotations

import gc
import os

import numpy as np
import pytest

os.environ.setdefault("QT_QPA_PLATFORM", "xcb")


def _display_ok() -> tuple[bool, str]:
    from shading_lab.qt.display import display_available
    return display_available()


def pytest_collection_modifyitems(config, items):
    ok, why = _display_ok()
    if ok:
        return
    skip = pytest.mark.skip(reason=f"GUI tests need a display: {why} (install Xvfb: make sysdeps)")
    here = os.path.dirname(__file__)
    for item in items:
        if str(item.fspath).startswith(here) and "no_display" not in item.keywords:
            item.add_marker(skip)


@pytest.fixture(autouse=True)
def _private_settings(tmp_path, monkeypatch):
    path = tmp_path / "settings" / "shading-lab.ini"
    path.parent.mkdir()
    monkeypatch.setenv("SHADING_LAB_SETTINGS", str(path))
    return path


def _render_windows() -> list:
    from vtkmodules.vtkRenderingCore import vtkRenderWindow
    return [o for o in gc.get_objects() if isinstance(o, vtkRenderWindow)]


def find_leaks(before_windows: set[int] | None = None) -> list[str]:
    """Open QtInteractors and live VTK render windows (not in `before_windows`), described."""
    from shading_lab.qt.view import live_interactors
    leaks = [f"QtInteractor {p!r} still open" for p in live_interactors()]
    try:
        import pyvista
        plotters = getattr(pyvista.plotting.plotter, "_ALL_PLOTTERS", {})
        leaks += [f"pyvista plotter {k} not closed" for k, p in list(plotters.items())
                  if not getattr(p, "_closed", True)]
    except Exception:  # noqa: BLE001
        pass
    for w in _render_windows():
        if before_windows is not None and id(w) in before_windows:
            continue
        leaks.append(f"{type(w).__name__} at {id(w):#x} still alive")
    return leaks


@pytest.fixture(autouse=True)
def no_leaked_views(request):
    from PySide6 import QtWidgets
    gc.collect()
    before = {id(w) for w in _render_windows()}
    yield
    app = QtWidgets.QApplication.instance()
    if app is not None:
        app.processEvents()
    gc.collect()
    leaks = find_leaks(before)
    if leaks:
        from shading_lab.qt.view import live_interactors
        for p in live_interactors():
            p.close()
        pytest.fail("leaked VTK views: " + "; ".join(leaks), pytrace=False)


@pytest.fixture
def sphere_mesh():
    """A UV sphere of radius 1 with exact normals (NumPy, independent of the app)."""
    from meshio_course.mesh import CourseMesh
    nu, nv = 40, 20
    th = np.linspace(0, np.pi, nv + 1)
    ph = np.linspace(0, 2 * np.pi, nu, endpoint=False)
    pts = [(0.0, 1.0, 0.0)]
    for t in th[1:-1]:
        for p in ph:
            pts.append((np.sin(t) * np.cos(p), np.cos(t), np.sin(t) * np.sin(p)))
    pts.append((0.0, -1.0, 0.0))
    pts = np.array(pts)
    faces = []
    ring = lambda k: 1 + (k - 1) * nu  # noqa: E731 -- first index of ring k (1-based ring number)
    for j in range(nu):
        faces.append((0, ring(1) + (j + 1) % nu, ring(1) + j))
    for k in range(1, nv - 1):
        a, b = ring(k), ring(k + 1)
        for j in range(nu):
            j1 = (j + 1) % nu
            faces.append((a + j, a + j1, b + j1))
            faces.append((a + j, b + j1, b + j))
    last = len(pts) - 1
    a = ring(nv - 1)
    for j in range(nu):
        faces.append((last, a + j, a + (j + 1) % nu))
    faces = np.array(faces)
    # wind outward: the face normal must point away from the centre
    p = pts
    fn = np.cross(p[faces[:, 1]] - p[faces[:, 0]], p[faces[:, 2]] - p[faces[:, 0]])
    flip = np.einsum("ij,ij->i", fn, p[faces].mean(axis=1)) < 0
    faces[flip] = faces[flip][:, ::-1]
    return CourseMesh(pts, faces, pts.copy())


@pytest.fixture
def sphere_path(tmp_path, sphere_mesh):
    import meshio_course
    path = tmp_path / "sphere.txt"
    meshio_course.write(path, sphere_mesh)
    return path


@pytest.fixture
def window(qtbot, teapot_path, tmp_path):
    from shading_lab.qt.settings import AppSettings
    from shading_lab.qt.window import MainWindow
    settings = AppSettings(tmp_path / "window.ini")
    w = MainWindow(teapot_path, settings=settings, restore_state=False)
    w.resize(1000, 640)
    qtbot.addWidget(w)
    w.show()
    qtbot.waitExposed(w)
    qtbot.wait(20)
    yield w
    w.close()
    qtbot.wait(10)


def erode(mask: np.ndarray, k: int = 2) -> np.ndarray:
    """Pixels whose (2k+1)^2 neighbourhood lies inside `mask` (the silhouette edge masked)."""
    m = mask.copy()
    for _ in range(k):
        inner = m.copy()
        inner[1:, :] &= m[:-1, :]
        inner[:-1, :] &= m[1:, :]
        inner[:, 1:] &= m[:, :-1]
        inner[:, :-1] &= m[:, 1:]
        inner[0, :] = inner[-1, :] = False
        inner[:, 0] = inner[:, -1] = False
        m = inner
    return m


def oracle_picture(view):
    """The NumPy oracle's picture of what `view` shows: (float image 0-255, interior mask)."""
    from tests import oracle
    w, h = view.viewport_size()
    img, mask = oracle.render(view.scene.mesh, view.state, (w, h), model_matrix=view.scene.model_matrix,
                              eye=view.scene.eye())
    return 255.0 * img, erode(mask, 2)


def compare_with_oracle(view) -> tuple[float, float, np.ndarray]:
    """(mean, 99th percentile) of |view - oracle| over interior pixels, in 1/255 units; and the frame."""
    frame = view.image()
    ref, inner = oracle_picture(view)
    assert frame.shape[:2] == ref.shape[:2], (frame.shape, ref.shape)
    assert inner.sum() > 1000, "the surface covers too few pixels to compare"
    diff = np.abs(frame.astype(float) - ref)[inner]
    return float(diff.mean()), float(np.percentile(diff, 99)), frame


def pytest_configure(config):
    config.addinivalue_line("markers", "no_display: a GUI-suite test that runs without a display")
