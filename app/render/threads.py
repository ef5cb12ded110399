"""Background threads at low priority: `lower_this_thread()`, for the threads the render and
Qt layers start.

The window's work off the GUI thread (reading a file, making a stand-in, drawing a large
mesh's still frames) competes with the GUI thread for a machine's few cores; run at a nice
value of 10, the threads it starts (a software rasterizer's among them) inherit it, and the
GUI thread's frames and timers come first.  Linux only (elsewhere a no-op): there a thread's
nice value is its own.
"""
from __future__ import annotations

import os
import sys
import threading

__all__ = ["lower_this_thread", "NICE"]

NICE = 10


def lower_this_thread() -> None:
    """Give the calling thread (and the threads it starts from now on) a nice value of NICE."""
    if not sys.platform.startswith("linux"):
        return
    tid = threading.get_native_id()
    current = os.getpriority(os.PRIO_PROCESS, tid)
    if current < NICE:
        os.setpriority(os.PRIO_PROCESS, tid, NICE)
