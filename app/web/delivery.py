"""The remote view's frames sent as soon as VTK has encoded them: `FrameDelivery`.

trame-vtk's image delivery renders a frame and hands it to VTK's encoder thread
(vtkWebApplication); when the JPEG is not ready at once it looks again once, half a second
later (`delta_stale_time_before_render`), and a frame still not ready then is only sent with the
next change.  So every change would show half a second late, or one change late.  After each
push this module looks again every POLL seconds, on the server's event loop, until the frame has
gone (a look costs no render: the encoded picture is taken if it is there), for at most LOOKS
looks; `after_sent` runs what must wait for that (a heavy mesh's still frame is asked for then).

A frame of a stand-in (while a drag lasts, or a heavy mesh's before its still frame comes) is
a passing picture: `detail(True)` sends the next frames at INTERACTIVE_RATIO of the page's size
and JPEG quality INTERACTIVE_QUALITY (a quarter of the pixels to render, encode, send and
decode), as trame's own interactive ratio and quality do while the mouse turns a view;
`detail(False)` the picture itself at the page's size and quality 100.  `page_size()` is the
page's size whatever the ratio of the frame being drawn.  The names it uses are the delivery
protocol's public ones.  No trame import here.
"""
from __future__ import annotations

import asyncio
from collections.abc import Callable
from typing import Any

__all__ = ["FrameDelivery", "POLL", "LOOKS", "INTERACTIVE_RATIO", "INTERACTIVE_QUALITY", "STILL_QUALITY"]

POLL = 0.001        # seconds between two looks for the encoded frame (a look: no render)
LOOKS = 2000        # looks at most (two seconds)
INTERACTIVE_RATIO = 0.5     # a stand-in's frame: its size against the page's
INTERACTIVE_QUALITY = 80    # and its JPEG quality
STILL_QUALITY = 100


class FrameDelivery:
    """Follows the pushes of one render window's remote view (`server`: the trame server)."""

    def __init__(self, server: Any, window: Any) -> None:
        self.server, self.window = server, window
        self._protocol: Any = None
        self._looking = False
        self._then: list[Callable[[], None]] = []        # to call once the frame has gone
        self.quality, self.ratio = STILL_QUALITY, 1.0     # of the frames pushed from now on

    def _delivery(self) -> Any:
        if self._protocol is None:
            protocol = getattr(self.server, "protocol", None)
            for p in protocol.getLinkProtocols() if protocol is not None else ():
                if hasattr(p, "push_render") and hasattr(p, "last_stale_time"):
                    self._protocol = p
                    # the pushes the delivery makes itself (the end of a drag on the view) too
                    for event in ("UpdateEvent", "EndInteractionEvent"):
                        p.app.AddObserver(event, lambda *_: self.pushed())
        return self._protocol

    def _tracked(self) -> dict | None:
        """The delivery's record of this window's view (its size, quality, ratio), if a page shows it."""
        d = self._delivery()
        return d.tracking_views.get(str(d.get_global_id(self.window))) if d is not None else None

    def detail(self, interactive: bool) -> None:
        """The next frames: a stand-in's (smaller, coarser) or the picture itself."""
        self.quality, self.ratio = (INTERACTIVE_QUALITY, INTERACTIVE_RATIO) if interactive else (STILL_QUALITY, 1.0)
        tracked = self._tracked()
        if tracked is not None:
            tracked["quality"], tracked["ratio"] = self.quality, self.ratio

    def page_size(self) -> tuple[int, int] | None:
        """The size of the page's view (a frame at ratio 1), once a page shows this window."""
        tracked = self._tracked()
        size = tracked.get("originalSize") if tracked is not None else None
        return (int(size[0]), int(size[1])) if size else None

    def pushed(self) -> None:
        """A frame was just pushed: follow it until it has been sent."""
        self._delivery()
        if self._looking:
            return
        try:
            loop = asyncio.get_running_loop()
        except RuntimeError:
            return            # not serving (a test of the session alone)
        self._looking = True
        loop.call_later(POLL, self._look, loop, 0)

    def after_sent(self, fn: Callable[[], None]) -> None:
        """Call `fn` once the frame pushed last has gone (at once when none is being followed)."""
        if self._looking:
            self._then.append(fn)
        else:
            fn()

    def _done(self) -> None:
        self._looking = False
        then, self._then = self._then, []
        for fn in then:
            fn()

    def _look(self, loop: asyncio.AbstractEventLoop, looks: int) -> None:
        d = self._delivery()
        view = str(d.get_global_id(self.window)) if d is not None else ""
        if d is None or view not in d.tracking_views or not d.last_stale_time.get(view, 0):
            self._done()                      # sent (or no page shows this view)
            return
        d.push_render(view)                   # no render: the encoded frame, if it is ready
        if looks + 1 >= LOOKS:
            self._done()
            return
        loop.call_later(POLL, self._look, loop, looks + 1)
