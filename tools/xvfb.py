"""A private X server for the Qt tests, the screenshot and the GUI benchmark: `ensure_display`.

Returns $DISPLAY when one is set, else starts Xvfb on a free display number (Xvfb picks
it and tells through -displayfd) and stops it when the interpreter exits.
"""
from __future__ import annotations

import atexit
import os
import shutil
import subprocess

__all__ = ["ensure_display"]

_XVFB: subprocess.Popen | None = None


def ensure_display(size: str = "1600x1000x24") -> str:
    """Return $DISPLAY, starting a private Xvfb (stopped at exit) when none is set."""
    global _XVFB
    os.environ.setdefault("QT_QPA_PLATFORM", "xcb")
    if os.environ.get("DISPLAY"):
        return os.environ["DISPLAY"]
    exe = shutil.which("Xvfb")
    if exe is None:
        raise RuntimeError("no DISPLAY and no Xvfb to start one (install it: make sysdeps)")
    r, w = os.pipe()
    # -noreset: without it the server resets whenever its last client leaves, and a client
    # connecting during that reset is turned away (programs that connect again and again,
    # such as pvbatch runs, then fail now and then)
    _XVFB = subprocess.Popen([exe, "-displayfd", str(w), "-screen", "0", size, "-nolisten", "tcp", "-noreset"],
                             pass_fds=(w,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(w)
    with os.fdopen(r) as f:
        number = f.readline().strip()
    if not number:
        _XVFB.kill()
        raise RuntimeError("Xvfb did not start")
    atexit.register(_stop_xvfb)
    os.environ["DISPLAY"] = f":{number}"
    return os.environ["DISPLAY"]


def _stop_xvfb() -> None:
    if _XVFB is not None and _XVFB.poll() is None:
        _XVFB.terminate()
        try:
            _XVFB.wait(5)
        except subprocess.TimeoutExpired:
            _XVFB.kill()
