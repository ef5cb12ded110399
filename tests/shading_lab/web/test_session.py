"""One tab's session without a browser (`web.session`): a click on the view draws the picked
point's arrows l, v, n and r (h for Blinn-Phong) there, through the render layer's Overlay as in the
window, of the light picked in the panel; a change of the state clears them with the readout.  The
remote view mounts once the page's box for it has kept its size SETTLE seconds."""
from __future__ import annotations

import itertools
from types import SimpleNamespace

import numpy as np
import pytest

from meshio_course import read
from meshio_course.resources import TEAPOT
from shading_lab.core.light import Light
from shading_lab.core.state import ShadingState
from shading_lab.render.headless import render_image
from shading_lab.render.overlays import VECTOR_COLORS
from shading_lab.web import session as session_module
from shading_lab.web.readout import HINT
from shading_lab.web.session import SETTLE, Session

pytestmark = pytest.mark.slow

_names = itertools.count()


def _click(session: Session, x: int, y_up: int) -> None:
    w, h = session.scene.viewport_size
    session.on_click({"position": {"x": x, "y": y_up}, "size": [w, h]})


def _arrow_colors(session: Session) -> list[tuple]:
    return [tuple(round(c, 3) for c in a.GetProperty().GetColor()) for a in session.overlay.actors["vectors"]]


def test_a_click_draws_the_picked_point_s_arrows_there_and_a_change_clears_them():
    state = ShadingState(lights=[Light(), Light(position=(-4.0, 1.0, 2.0))])
    session = Session(None, state, name=f"arrows_{next(_names)}")
    try:
        before = session.view.grab()
        h, w = before.shape[:2]
        _click(session, w // 2, h // 2)
        assert session.page.readout.startswith("p = (")
        # a white ball at p and one arrow each for l, v, n, r in the lecture's colours
        wanted = {tuple(round(c, 3) for c in VECTOR_COLORS[k]) for k in ("l", "v", "n", "r")}
        assert set(_arrow_colors(session)[1:]) == wanted and len(_arrow_colors(session)) == 5
        after = session.view.grab()
        changed = np.abs(after.astype(int) - before).max(axis=2) > 24
        ys, xs = np.nonzero(changed)
        assert changed.sum() > 200                       # the arrows are in the picture
        # around the picked point: within the arrows' reach of it, nothing far away
        assert np.hypot(xs - w / 2, ys - h / 2).max() < 0.35 * h
        assert np.hypot(xs - w / 2, ys - h / 2).min() < 10
        session.page.light_index = 1                     # the panel's light: its l and r
        session._light_picked()
        assert np.abs(session.view.grab().astype(int) - after).max() > 24      # the l and r arrows moved
        session.state.specular = "blinn"                 # the arrows belong to the old state
        assert session.overlay.actors["vectors"] == [] and session.page.readout == HINT
        plain = render_image(read(TEAPOT), state, (w, h))     # the picture again, without the arrows
        assert np.abs(session.view.grab().astype(int) - plain).max() <= 1
        _click(session, w // 2, h // 2)
        halfway = tuple(round(c, 3) for c in VECTOR_COLORS["h"])
        assert halfway in _arrow_colors(session) and tuple(round(c, 3) for c in VECTOR_COLORS["r"]) not in \
            _arrow_colors(session)
        _click(session, 0, 0)                            # the background: no arrows
        assert session.overlay.actors["vectors"] == [] and session.page.readout == HINT
    finally:
        session.close()


class _Loop:
    """The event loop's call_later, by hand: what is scheduled, what was cancelled."""

    def __init__(self) -> None:
        self.calls: list[tuple[float, object, SimpleNamespace]] = []

    def call_later(self, delay: float, fn):
        handle = SimpleNamespace(cancelled=False)
        handle.cancel = lambda: setattr(handle, "cancelled", True)
        self.calls.append((delay, fn, handle))
        return handle


def test_the_remote_view_mounts_once_its_box_has_kept_its_size(monkeypatch):
    loop = _Loop()
    monkeypatch.setattr(session_module.asyncio, "get_event_loop", lambda: loop)
    session = Session(None, name=f"settle_{next(_names)}")
    try:
        box = {"size": {"x": 360, "y": 64, "width": 905, "height": 693}}
        session._box_sized(view_box=None)                # no size yet: nothing to wait for
        assert loop.calls == []
        session._box_sized(view_box=box)
        session._box_sized(view_box=dict(box, size=dict(box["size"], width=600)))     # its layout goes on
        (d1, _, first), (d2, mount, second) = loop.calls
        assert d1 == d2 == SETTLE and first.cancelled and not second.cancelled
        assert not session.page.view_ready
        mount()                                          # SETTLE seconds of the same size
        assert session.page.view_ready
        session._box_sized(view_box=box)                 # mounted: its own resizing from now on
        assert len(loop.calls) == 2
    finally:
        session.close()
