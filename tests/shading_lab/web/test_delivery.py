"""The remote view's frames (`web.delivery.FrameDelivery`) against a stand-in for trame-vtk's
image delivery: a stand-in's frames go smaller and coarser, the picture itself at the page's
size and full quality, and the page's size is known whatever the frame being drawn."""
from __future__ import annotations

from types import SimpleNamespace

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
