"""One session process of `shading-lab web`: `python -m shading_lab.web.process`.

Owned here: a session's life as a process (launcher.py starts them).  Its settings come from
the environment variable `settings.ENV`; it prints `PORT n` on stdout once it serves.  A
*spare* (`"spare": true`: the front door keeps one made before any tab asks, docs/web.md) draws
its scene once before it serves, so that its tab finds the mesh read, the scene built and the
renderer's shaders compiled; it waits for its tab without a time limit until the front door
writes `settings.CLAIM` on its stdin, and from then on it is a tab's session as any other (it
stops `idle` seconds without a client).  Its stdin closing before a claim (the front door has
gone) stops it.
"""
from __future__ import annotations

import asyncio
import json
import os
import sys
from typing import Any

from meshio_course.convert import load_any

from .session import Session
from .settings import CLAIM, ENV, IDLE, MAX_UPLOAD

__all__ = ["main", "Claim"]


class Claim:
    """A spare session's wait for its tab: reads the front door's line on `fd` (stdin)."""

    def __init__(self, idle: int, fd: int = 0) -> None:
        self.idle, self.fd = idle, fd
        self.app: Any = None            # wslink's web server (trame's `on_server_bind` gives it)
        self.claimed = False
        self._read = b""

    def bind(self, app: Any = None, **_: Any) -> None:
        self.app = app

    def listen(self, **_: Any) -> None:
        """On the server's event loop: wait for the claim."""
        asyncio.get_event_loop().add_reader(self.fd, self._readable)

    def _readable(self) -> None:
        data = os.read(self.fd, 64)
        self._read += data
        if CLAIM in self._read or not data:
            asyncio.get_event_loop().remove_reader(self.fd)
            if CLAIM in self._read:
                self.take()
            elif self.app is not None:
                asyncio.ensure_future(self.app.stop())        # the front door has gone: so does its spare

    def take(self) -> None:
        """A tab takes this session: trame's idle rule from now on (its stop if no client comes)."""
        self.claimed = True
        if self.app is not None:
            self.app.config["timeout"] = self.idle
            self.app.shutdown_schedule()


def main() -> int:
    """One session process (see the docstring)."""
    settings = json.loads(os.environ.get(ENV, "{}"))
    path = settings.get("mesh")
    mesh = load_any(path) if path else None
    session = Session(mesh)
    session.max_upload = int(settings.get("max_upload", MAX_UPLOAD))
    if path:
        session.mesh_name = session.page.mesh_name = os.path.basename(path)
    idle = int(settings.get("idle", IDLE))
    ctrl = session.server.controller
    if settings.get("spare"):
        session.view.window.Render()        # the shaders compiled and the budget's first frame, before any tab
        claim = Claim(idle)
        ctrl.on_server_bind.add(claim.bind)
        ctrl.on_server_ready.add(claim.listen)
        idle = 0                            # no time limit until claimed
    ctrl.on_server_ready.add(lambda **_: print(f"PORT {session.server.port}", flush=True))
    session.start(host=settings.get("host", "127.0.0.1"), port=0, idle=idle)
    return 0


if __name__ == "__main__":
    sys.exit(main())
