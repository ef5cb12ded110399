"""`shading-lab web`'s front door: one session process (`process.py`) per browser tab.

Owned here: the address the user opens.  A request for `/` gives the tab a session process of
its own (its own ShadingState, mesh, scene and trame server on a free port of the same address)
and redirects the tab there: the spare, made before any tab asked, when one is ready or being
made, else a new one.  A spare is made when the front door starts and again whenever no tab's
session runs, so that its making never takes the cores from a tab at work.  `/status` says
how many sessions run and whether a spare waits (JSON).  At most `max_sessions` run at once
(a request over that gets 503 and one line); a session whose tab has gone stops by itself
after `IDLE` seconds without a client, and its memory goes with its process.
Ctrl-C (or SIGTERM) stops the front and every session: one line on stderr, exit 130.
Why processes and not trame's one shared state: docs/web.md.  aiohttp is imported only once
the spare's process has been started (in `_serve`), so that the two start side by side.
"""
from __future__ import annotations

import asyncio
import json
import os
import signal
import sys
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from .settings import CLAIM, ENV, IDLE, MAX_UPLOAD

__all__ = ["serve", "Launcher", "IDLE", "START_TIMEOUT"]

START_TIMEOUT = 60.0    # seconds a session process may take to serve

Started = tuple[asyncio.subprocess.Process, int]      # a session process and its port

if TYPE_CHECKING:
    from aiohttp import web


@dataclass
class Launcher:
    """The front server's sessions: started on demand, counted, reaped, stopped."""

    mesh: str
    host: str = "127.0.0.1"
    max_sessions: int = 16
    idle: int = IDLE
    max_upload: int = MAX_UPLOAD
    children: list[asyncio.subprocess.Process] = field(default_factory=list)     # the tabs' sessions
    started: int = 0
    spare: asyncio.Task | None = None           # the spare's making (its result: Started)
    spare_child: asyncio.subprocess.Process | None = None
    stopping: bool = False

    def running(self) -> int:
        self.children = [c for c in self.children if c.returncode is None]
        return len(self.children)

    def spares(self) -> int:
        """1 while a spare is being made or waits for a tab, else 0."""
        if self.spare is None:
            return 0
        if not self.spare.done():
            return 1
        if self.spare.cancelled() or self.spare.exception() is not None:
            return 0
        return int(self.spare_child is not None and self.spare_child.returncode is None)

    def prepare_spare(self) -> None:
        """Start making the spare session (nothing if one is there or being made)."""
        if not self.spares():
            self.spare = asyncio.ensure_future(self._spawn(spare=True))

    async def start_spare(self) -> None:
        """Start the spare's process now; it is waited for in the background."""
        if not self.spares():
            child = await self._create(spare=True)
            self.spare = asyncio.ensure_future(self._spawn(spare=True, child=child))

    async def start_session(self) -> int:
        """A session process for a tab (the spare if there is one); its port."""
        task, self.spare = self.spare, None
        child, port = None, 0
        if task is not None:
            try:
                child, port = await task
                self.spare_child = None
                assert child.stdin is not None and child.returncode is None
                child.stdin.write(CLAIM)
                await child.stdin.drain()
            except (OSError, RuntimeError, asyncio.TimeoutError, ValueError, AssertionError):
                child = None                    # it died meanwhile: a new one then
        if child is None:
            child, port = await self._spawn()
        self.children.append(child)
        self.started += 1
        return port

    async def _create(self, spare: bool) -> asyncio.subprocess.Process:
        """One session process, started."""
        env = dict(os.environ)
        env[ENV] = json.dumps({"mesh": self.mesh, "host": self.host, "idle": self.idle,
                               "max_upload": self.max_upload, "spare": spare})
        env.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
        child = await asyncio.create_subprocess_exec(
            sys.executable, "-m", "shading_lab.web.process", "--server",
            stdin=asyncio.subprocess.PIPE if spare else asyncio.subprocess.DEVNULL,
            stdout=asyncio.subprocess.PIPE, stderr=asyncio.subprocess.DEVNULL, env=env, start_new_session=True)
        if spare:
            self.spare_child = child
        return child

    async def _spawn(self, spare: bool = False, child: asyncio.subprocess.Process | None = None) -> Started:
        """Start one session process (unless `child` is one) and wait until it serves."""
        if child is None:
            child = await self._create(spare)
        assert child.stdout is not None
        try:
            while True:
                line = await asyncio.wait_for(child.stdout.readline(), START_TIMEOUT)
                if not line:
                    raise RuntimeError("the session process ended before it served")
                if line.startswith(b"PORT "):
                    port = int(line.split()[1])
                    break
        except (asyncio.TimeoutError, RuntimeError, ValueError):
            await self._stop(child)
            raise
        asyncio.ensure_future(self._drain(child))
        return child, port

    async def _drain(self, child: asyncio.subprocess.Process) -> None:
        """Read what the session prints until it ends (a full pipe would block it)."""
        assert child.stdout is not None
        while await child.stdout.readline():
            pass
        await child.wait()
        if child is not self.spare_child and not self.running() and not self.stopping:
            self.prepare_spare()            # no tab at work: the next tab's session, made now

    async def _stop(self, child: asyncio.subprocess.Process) -> None:
        if child.returncode is None:
            child.terminate()
            try:
                await asyncio.wait_for(child.wait(), 10)
            except asyncio.TimeoutError:
                child.kill()
                await child.wait()

    async def stop_all(self) -> None:
        self.stopping = True
        if self.spare is not None and not self.spare.done():
            self.spare.cancel()
        spare = [self.spare_child] if self.spare_child is not None else []
        await asyncio.gather(*(self._stop(c) for c in self.children + spare))
        self.children, self.spare, self.spare_child = [], None, None

    # -- HTTP ----------------------------------------------------------------------
    async def index(self, request: web.Request) -> web.StreamResponse:
        from aiohttp import web
        if self.running() >= self.max_sessions:
            return web.Response(status=503, text=f"shading-lab: all {self.max_sessions} sessions are in use; "
                                                 "close a tab or try again later\n")
        try:
            port = await self.start_session()
        except (OSError, RuntimeError, asyncio.TimeoutError, ValueError) as e:
            return web.Response(status=500, text=f"shading-lab: a session could not start: {e}\n")
        host = request.url.host or self.host
        raise web.HTTPFound(f"{request.url.scheme}://{_bracket(host)}:{port}/")

    async def status(self, request: web.Request) -> web.Response:
        from aiohttp import web
        return web.json_response({"sessions": self.running(), "started": self.started,
                                  "max_sessions": self.max_sessions, "spare": self.spares()})

    def app(self) -> web.Application:
        from aiohttp import web
        app = web.Application()
        app.router.add_get("/", self.index)
        app.router.add_get("/status", self.status)
        return app


def _bracket(host: str) -> str:
    return f"[{host}]" if ":" in host and not host.startswith("[") else host


async def _serve(launcher: Launcher, port: int, ready: asyncio.Event | None = None) -> None:
    stop = asyncio.Event()
    loop = asyncio.get_running_loop()
    for sig in (signal.SIGINT, signal.SIGTERM):
        loop.add_signal_handler(sig, stop.set)
    runner = None
    try:
        await launcher.start_spare()    # the first tab's session, made while the front door starts
        from aiohttp import web
        runner = web.AppRunner(launcher.app(), access_log=None, handle_signals=False)
        await runner.setup()
        site = web.TCPSite(runner, launcher.host, port)
        await site.start()
        bound = runner.addresses[0][1] if runner.addresses else port
        print(f"Shading Lab: open http://{_bracket(launcher.host)}:{bound}/ (Ctrl-C stops it)", flush=True)
        if ready is not None:
            ready.set()
        await stop.wait()
    finally:
        await launcher.stop_all()
        if runner is not None:
            await runner.cleanup()


def serve(mesh: str, host: str = "127.0.0.1", port: int = 8080, max_sessions: int = 16, idle: int = IDLE,
          max_upload: int = MAX_UPLOAD) -> int:
    """Serve until Ctrl-C or SIGTERM; 130 then (2 when the address cannot be bound).
    `max_upload`: bytes of one uploaded mesh."""
    launcher = Launcher(os.path.abspath(mesh), host, max_sessions, idle, max_upload)
    try:
        asyncio.run(_serve(launcher, port))
    except OSError as e:
        print(f"shading-lab: error: cannot serve on {host}:{port}: {e.strerror or e}", file=sys.stderr)
        return 2
    print("interrupted", file=sys.stderr)
    return 130
