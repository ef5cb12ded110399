"""shading_lab.web.delivery: `FrameDelivery` against stand-ins of trame-vtk's delivery protocol.

The frames: a stand-in's go smaller and coarser, the picture itself at the page's size and full
quality, and the page's size is known whatever the frame being drawn.  The looks: it looks again
until the encoded frame has gone (then runs what waited for it), follows one push at a time,
stops after LOOKS looks, and with no event loop runs what waits at once; the looks are counted,
never timed (POLL is set to 0)."""
from __future__ import annotations

import asyncio
from types import SimpleNamespace

import pytest

from shading_lab.web import delivery
from shading_lab.web.delivery import INTERACTIVE_QUALITY, INTERACTIVE_RATIO, STILL_QUALITY, FrameDelivery


class _Delivery:
    """What FrameDelivery uses of trame-vtk's image delivery protocol."""

    def __init__(self) -> None:
        self.tracking_views: dict[str, dict] = {}
        self.last_stale_time: dict[str, float] = {}
        self.app = SimpleNamespace(AddObserver=lambda *_: 0)

    def push_render(self, view: str) -> None:
        pass

    def get_global_id(self, window: object) -> int:
        return 7


def _delivery() -> tuple[FrameDelivery, _Delivery]:
    d = _Delivery()
    server = SimpleNamespace(protocol=SimpleNamespace(getLinkProtocols=lambda: [d]))
    return FrameDelivery(server, object()), d


def test_a_stand_in_s_frames_go_smaller_and_coarser_and_the_picture_itself_whole():
    frames, d = _delivery()
    frames.detail(True)             # no page yet: kept for the frames to come
    assert (frames.ratio, frames.quality) == (INTERACTIVE_RATIO, INTERACTIVE_QUALITY) and INTERACTIVE_RATIO < 1
    d.tracking_views["7"] = {"quality": STILL_QUALITY, "ratio": 1, "originalSize": [905, 693]}
    frames.detail(True)
    assert d.tracking_views["7"]["ratio"] == INTERACTIVE_RATIO
    assert d.tracking_views["7"]["quality"] == INTERACTIVE_QUALITY
    assert frames.page_size() == (905, 693)             # the page's, not the smaller frame's
    frames.detail(False)
    assert d.tracking_views["7"]["ratio"] == 1 and d.tracking_views["7"]["quality"] == STILL_QUALITY == 100


def test_without_a_page_there_is_no_page_size():
    frames, d = _delivery()
    assert frames.page_size() is None
    d.tracking_views["7"] = {"quality": 100, "ratio": 1}
    assert frames.page_size() is None



class App:
    def __init__(self):
        self.observers = []

    def AddObserver(self, event, fn):  # noqa: N802 (VTK's name)
        self.observers.append((event, fn))


class Protocol:
    """The delivery protocol's public names: a frame stays stale for `stale_looks` pushes."""

    def __init__(self, stale_looks):
        self.app = App()
        self.tracking_views = {"7"}
        self.last_stale_time = {"7": 1.0}
        self.pushes = []
        self.stale_looks = stale_looks

    def get_global_id(self, window):
        return 7

    def push_render(self, view):
        self.pushes.append(view)
        if len(self.pushes) >= self.stale_looks:
            self.last_stale_time[view] = 0


class Links:
    def __init__(self, *protocols):
        self.protocols = protocols

    def getLinkProtocols(self):  # noqa: N802
        return self.protocols


class Server:
    def __init__(self, protocol):
        self.protocol = Links(object(), protocol)       # the first link is not the delivery


@pytest.fixture(autouse=True)
def no_wait(monkeypatch):
    monkeypatch.setattr(delivery, "POLL", 0.0)


async def _settle(fd):
    """Until the frame followed now has gone (the wait's limit only keeps a broken run from hanging)."""
    gone = asyncio.Event()
    fd.after_sent(gone.set)
    await asyncio.wait_for(gone.wait(), 30)


def test_it_looks_until_the_frame_has_gone_then_runs_what_waited():
    protocol = Protocol(stale_looks=3)
    fd = FrameDelivery(Server(protocol), window="the window")
    ran = []

    async def main():
        fd.pushed()
        fd.after_sent(lambda: ran.append("still frame"))
        assert ran == []                                  # the frame has not gone yet
        await _settle(fd)

    asyncio.run(main())
    assert protocol.pushes == ["7", "7", "7"] and ran == ["still frame"]
    assert sorted(e for e, _ in protocol.app.observers) == ["EndInteractionEvent", "UpdateEvent"]


def test_a_second_push_while_looking_follows_the_same_frame(monkeypatch):
    monkeypatch.setattr(delivery, "LOOKS", 5)
    protocol = Protocol(stale_looks=10 ** 9)              # never sent: each chain of looks runs LOOKS times
    fd = FrameDelivery(Server(protocol), window=None)

    async def main():
        fd.pushed()
        fd.pushed()
        protocol.app.observers[0][1]()                    # a push the protocol made itself
        await _settle(fd)

    asyncio.run(main())
    assert len(protocol.pushes) == 5 and len(protocol.app.observers) == 2      # one chain; observed once


def test_it_stops_after_looks_looks(monkeypatch):
    monkeypatch.setattr(delivery, "LOOKS", 5)
    protocol = Protocol(stale_looks=10 ** 9)
    fd = FrameDelivery(Server(protocol), window=None)
    ran = []

    async def main():
        fd.pushed()
        fd.after_sent(lambda: ran.append(1))
        await _settle(fd)

    asyncio.run(main())
    assert len(protocol.pushes) == 5 and ran == [1]


def test_a_view_no_page_shows_is_done_at_once_and_without_a_loop_nothing_waits():
    protocol = Protocol(stale_looks=1)
    protocol.tracking_views = set()
    fd = FrameDelivery(Server(protocol), window=None)

    async def main():
        fd.pushed()
        await _settle(fd)

    asyncio.run(main())
    assert protocol.pushes == []
    ran = []
    fd.pushed()                                           # no running loop: a session tested alone
    fd.after_sent(lambda: ran.append(1))
    assert ran == [1]
