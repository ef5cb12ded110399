"""`shading-lab web`'s front door alone (no browser): many concurrent tabs, each its own session
process, bounded by --max-sessions; a session whose client never came or left stops by itself,
and none is left once they have gone but the spare; the spare made before any tab asked serves
the first tab, and stops when the front door goes (loopback only, bounded loops)."""
from __future__ import annotations

import json
import subprocess
import sys
import time
import urllib.error
import urllib.request
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest

from shading_lab.web.settings import ENV as SETTINGS

from .conftest import ENV, WebServer, wait_for

pytestmark = pytest.mark.slow

TABS = 8


def _get(url: str, timeout: float = 120.0) -> tuple[int, str, str]:
    """(status, final URL, body) of a GET that follows redirects."""
    try:
        with urllib.request.urlopen(url, timeout=timeout) as r:
            return r.status, r.geturl(), r.read().decode("utf-8", "replace")
    except urllib.error.HTTPError as e:
        return e.code, url, e.read().decode("utf-8", "replace")


def _status(server: WebServer) -> dict:
    return json.loads(_get(server.url + "status")[2])


def _children(pid: int) -> set[int]:
    out = set()
    for task in Path(f"/proc/{pid}/task").iterdir():
        text = (task / "children").read_text()
        out |= {int(x) for x in text.split()}
    return out


def test_concurrent_tabs_get_their_own_sessions_bounded_and_none_is_left_after():
    server = WebServer("--max-sessions", str(TABS), "--idle", "3")
    try:
        assert server.url.startswith("http://127.0.0.1:")
        with ThreadPoolExecutor(TABS) as pool:
            pages = list(pool.map(lambda _: _get(server.url), range(TABS)))
        assert [status for status, _, _ in pages] == [200] * TABS
        sessions = {url for _, url, _ in pages}
        assert len(sessions) == TABS and server.url not in sessions        # each tab its own server
        assert all("<html" in body.lower() for _, _, body in pages)
        # the sessions stop once no client has come for --idle seconds; meanwhile one more is refused
        # while all are running, or served once some have stopped: never an error
        status, _, body = _get(server.url)
        assert status in (200, 503), body
        if status == 503:
            assert "sessions are in use" in body and len(body.strip().splitlines()) == 1
        wait_for(lambda: _status(server)["sessions"] == 0, 120, 1.0, "the idle sessions to stop")
        wait_for(lambda: len(_children(server.process.pid)) == _status(server)["spare"] <= 1, 30, 0.5,
                 "the session processes to end (but the spare)")
        assert _status(server)["started"] >= TABS
        assert server.process.poll() is None
    finally:
        code, err = server.stop()
    assert code == 130 and err.strip() == "interrupted"


def test_the_spare_made_before_any_tab_serves_the_first_tab_and_waits_past_idle():
    server = WebServer("--idle", "1")
    try:
        wait_for(lambda: _status(server)["spare"] == 1 and len(_children(server.process.pid)) == 1, 120, 0.5,
                 "the spare session")
        spare = _children(server.process.pid)
        time.sleep(3)                       # past --idle: a spare waits for its tab without a time limit
        assert _children(server.process.pid) == spare
        status, url, body = _get(server.url)
        assert status == 200 and "<html" in body.lower() and url != server.url
        assert spare <= _children(server.process.pid)       # the tab got the spare, no new process
        st = _status(server)
        assert st["sessions"] == 1 and st["started"] == 1
        # claimed, it is a tab's session: no client came, so it stops after --idle
        wait_for(lambda: _status(server)["sessions"] == 0, 60, 0.5, "the claimed session to stop")
        assert not spare & _children(server.process.pid)
    finally:
        code, err = server.stop()
    assert code == 130 and err.strip() == "interrupted"


def test_a_spare_stops_when_its_front_door_has_gone():
    env = dict(ENV, **{SETTINGS: json.dumps({"idle": 1, "spare": True})})
    child = subprocess.Popen([sys.executable, "-m", "shading_lab.web.process", "--server"], env=env,
                             stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
    try:
        assert child.stdout is not None and child.stdin is not None
        assert child.stdout.readline().startswith(b"PORT ")
        time.sleep(2)
        assert child.poll() is None             # past idle, unclaimed: still there
        child.stdin.close()                     # the front door's end of its stdin
        assert child.wait(60) == 0
    finally:
        if child.poll() is None:
            child.kill()
            child.wait()
