"""The plugin on a pvserver: `mpiexec -n 2 pvserver` on the loopback address, pvpython connected
to it as a client loads the plugin on the server through the loader, opens the teapot there
(in pieces, one per server rank) under a shading state, and saves a picture equal to the
serial pvbatch one within test_parallel's threshold (at most 0.1% of the pixels differ, none
by more than 2/255)."""
from __future__ import annotations

import shutil
import socket
import subprocess
import time

import numpy as np
from PIL import Image

from shading_lab.paraview import SCRIPT
from tests.helpers import save_failure

from .conftest import SCRIPTS
from .test_parallel import big  # noqa: F401 - the same 262k-face teapot

RANKS = 2


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def test_a_client_of_two_pvserver_ranks_draws_the_serial_picture(paraview, tmp_path, big):  # noqa: F811
    serial = tmp_path / "serial.png"
    r = paraview.run("pvbatch", SCRIPT, big, "-o", serial, "--size", "400x300")
    assert r.returncode == 0, r.stderr[-3000:]
    port = _free_port()
    pvserver = shutil.which("pvserver")
    assert pvserver, "not installed: pvserver (make test-paraview installs ParaView)"
    server = subprocess.Popen([paraview.paths["mpiexec"], "-n", str(RANKS), pvserver, f"--server-port={port}"],
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=paraview.env())
    try:
        seen = []
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline:
            line = server.stdout.readline()
            seen.append(line)
            if "Accepting connection" in line or not line:
                break
        assert any("Accepting connection" in ln for ln in seen), "".join(seen)
        out = tmp_path / "client.png"
        r = paraview.run("pvpython", SCRIPTS / "client_render.py", port, SCRIPT, big, "-o", out,
                         "--size", "400x300")
        assert r.returncode == 0, r.stderr[-3000:]
    finally:
        server.terminate()
        try:
            server.wait(timeout=30)
        except subprocess.TimeoutExpired:
            server.kill()
    a = np.asarray(Image.open(serial).convert("RGB")).astype(int)
    b = np.asarray(Image.open(out).convert("RGB")).astype(int)
    d = np.abs(a - b).max(axis=2)
    if not (np.count_nonzero(d) <= 0.001 * d.size and d.max() <= 2):
        folder = save_failure("paraview_pvserver", b.astype(np.uint8), a.astype(np.uint8))
        raise AssertionError(f"{np.count_nonzero(d)} pixels differ, by up to {d.max()}/255; images in {folder}")
    assert (a != a[0, 0]).any(axis=2).mean() > 0.2          # the teapot is in the picture
