"""Many clients at once over the websocket, without a browser: each of CLIENTS tabs opens
`shading-lab web`'s front door, connects to its session as the page does (wslink's protocol:
msgpack messages in chunks, `wslink.hello`, then trame's `trame.state.update` and
`trame.state.get`), moves sliders for a bounded number of steps, all of them concurrently, and
reads back its session's state: its own values only, no error; once they have left, no session is
left but the spare the front door makes for the next tab (loopback only)."""
from __future__ import annotations

import asyncio
import itertools
import json

import aiohttp
import msgpack
import pytest
from wslink.chunking import UnChunker, generate_chunks

from shading_lab.core.options import STATE_OPTIONS
from shading_lab.web.panel import log_value

from .conftest import WebServer, wait_for
from .test_launcher import _children, _status

pytestmark = pytest.mark.slow

CLIENTS = 8
MOVES = 40
SECRET = "wslink-secret"        # trame's default: the sessions are served on the loopback address


class Tab:
    """One tab's websocket to its session: wslink calls, their replies awaited."""

    def __init__(self, ws: aiohttp.ClientWebSocketResponse) -> None:
        self.ws, self.unchunker, self.ids = ws, UnChunker(), itertools.count(1)
        self.client = "c0"

    async def call(self, method: str, *args, system: bool = False):
        key = "system:c0:0" if system else f"rpc:{self.client}:{next(self.ids)}"
        packed = msgpack.packb({"wslink": "1.0", "id": key, "method": method, "args": list(args), "kwargs": {}})
        for chunk in generate_chunks(packed, 4 * 2**20):
            await self.ws.send_bytes(chunk)
        while True:                   # the state the session publishes meanwhile is not this reply
            msg = await asyncio.wait_for(self.ws.receive(), 120)
            assert msg.type == aiohttp.WSMsgType.BINARY, msg
            reply = self.unchunker.process_chunk(msg.data)
            if reply is not None and reply.get("id") == key:
                assert "error" not in reply, reply["error"]
                return reply.get("result")

    async def hello(self) -> None:
        self.client = (await self.call("wslink.hello", {"secret": SECRET}, system=True))["clientID"]
        self.unchunker.set_max_message_size(64 * 2**20)        # authenticated: the page's state may follow

    async def set(self, **values) -> None:
        await self.call("trame.state.update", [{"key": k, "value": v} for k, v in values.items()])


async def _one_tab(front: str, k: int) -> dict:
    async with aiohttp.ClientSession() as http:
        async with http.get(front) as page:                  # the front door redirects to a session
            assert page.status == 200, await page.text()
            base = str(page.url.origin()) + "/"
        assert base != front
        async with http.ws_connect(base.replace("http://", "ws://") + "ws", max_msg_size=0) as ws:
            tab = Tab(ws)
            await tab.hello()
            for i in range(MOVES):                           # a drag: ks and shininess's notches, step by step
                await tab.set(s_ks=round(0.05 + 0.1 * k + 0.001 * i, 4), s_shininess_notch=100 * k + i)
            state = (await tab.call("trame.state.get"))["state"]
            return {"session": base, "ks": state["s_ks"], "shininess": state["s_shininess"], "error": state["error"]}


async def _all_tabs(front: str) -> list[dict]:
    return await asyncio.gather(*(_one_tab(front, k) for k in range(CLIENTS)))


def test_many_clients_move_sliders_at_once_each_seeing_only_its_own_state():
    server = WebServer("--max-sessions", str(CLIENTS), "--idle", "3")
    try:
        tabs = asyncio.run(_all_tabs(server.url))
        assert len({t["session"] for t in tabs}) == CLIENTS              # each tab its own session
        shininess = STATE_OPTIONS["shininess"]
        for k, tab in enumerate(tabs):
            assert tab["error"] == ""
            assert tab["ks"] == round(0.05 + 0.1 * k + 0.001 * (MOVES - 1), 4)      # its last move, no other's
            # worked out by its session from the notch (the page's log slider), not echoed
            assert tab["shininess"] == pytest.approx(log_value(shininess, 100 * k + MOVES - 1))
        wait_for(lambda: _status(server)["sessions"] == 0, 120, 1.0, "the sessions to stop once the tabs left")
        wait_for(lambda: len(_children(server.process.pid)) == _status(server)["spare"] <= 1, 30, 0.5,
                 "the session processes to end (but the spare for the next tab)")
        assert json.loads(json.dumps(_status(server)))["started"] == CLIENTS
    finally:
        code, err = server.stop()
    assert code == 130 and err.strip() == "interrupted"
