"""`shading-lab web`'s front door: one session process (`session.py`) per browser tab.

Owned here: the address the user opens.  A request for `/` starts a new session process
(its own ShadingState, mesh, scene and trame server on a free port of the same address) and
redirects the tab there; `/status` says how many sessions run (JSON).  At most `max_sessions`
run at once (a request over that gets 503 and one line); a session whose tab has gone stops
by itself after `IDLE` seconds without a client, and its memory goes with its process.
Ctrl-C (or SIGTERM) stops the front and every session: one line on stderr, exit 130.
Why processes and not trame's one shared state: docs/web.md.
"""
from __future__ import annotations

import asyncio
import json
import os
import signal
import sys
from dataclasses import dataclass, field

from aiohttp import web

from .files import MAX_UPLOAD
from .session import ENV

__all__ = ["serve", "Launcher", "IDLE", "START_TIMEOUT"]

IDLE = 20               # seconds a session waits for a (returning) client before it stops
START_TIMEOUT = 60.0    # seconds a session process may take to serve


@dataclass
class Launcher:
    """The front server's sessions: started on demand, counted, reaped, stopped."""

    mesh: str
    host: str = "127.0.0.1"
    max_sessions: int = 16
    idle: int = IDLE
    max_upload: int = MAX_UPLOAD
    children: list[asyncio.subprocess.Process] = field(default_factory=list)
    started: int = 0

    def running(self) -> int:
        self.children = [c for c in self.children if c.returncode is None]
        return len(self.children)

    async def start_session(self) -> int:
        """Start one session process; its port."""
        env = dict(os.environ)
        env[ENV] = json.dumps({"mesh": self.mesh, "host": self.host, "idle": self.idle,
                               "max_upload": self.max_upload})
        env.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
        child = await asyncio.create_subprocess_exec(
            sys.executable, "-m", "shading_lab.web.session", "--server",
            stdin=asyncio.subprocess.DEVNULL, stdout=asyncio.subprocess.PIPE, stderr=asyncio.subprocess.DEVNULL,
            env=env, start_new_session=True)
        self.children.append(child)
        self.started += 1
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
        return port

    async def _drain(self, child: asyncio.subprocess.Process) -> None:
        """Read what the session prints until it ends (a full pipe would block it)."""
        assert child.stdout is not None
        while await child.stdout.readline():
            pass
        await child.wait()

    async def _stop(self, child: asyncio.subprocess.Process) -> None:
        if child.returncode is None:
            child.terminate()
            try:
                await asyncio.wait_for(child.wait(), 10)
            except asyncio.TimeoutError:
                child.kill()
                await child.wait()

    async def stop_all(self) -> None:
        await asyncio.gather(*(self._stop(c) for c in self.children))
        self.children = []

    # -- HTTP ----------------------------------------------------------------------
    async def index(self, request: web.Request) -> web.StreamResponse:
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
        return web.json_response({"sessions": self.running(), "started": self.started,
                                  "max_sessions": self.max_sessions})

    def app(self) -> web.Application:
        app = web.Application()
        app.router.add_get("/", self.index)
        app.router.add_get("/status", self.status)
        return app


def _bracket(host: str) -> str:
    return f"[{host}]" if ":" in host and not host.startswith("[") else host


async def _serve(launcher: Launcher, port: int, ready: asyncio.Event | None = None) -> None:
    runner = web.AppRunner(launcher.app(), access_log=None, handle_signals=False)
    await runner.setup()
    site = web.TCPSite(runner, launcher.host, port)
    stop = asyncio.Event()
    loop = asyncio.get_running_loop()
    for sig in (signal.SIGINT, signal.SIGTERM):
        loop.add_signal_handler(sig, stop.set)
    try:
        await site.start()
        bound = runner.addresses[0][1] if runner.addresses else port
        print(f"Shading Lab: open http://{_bracket(launcher.host)}:{bound}/ (Ctrl-C stops it)", flush=True)
        if ready is not None:
            ready.set()
        await stop.wait()
    finally:
        await launcher.stop_all()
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
