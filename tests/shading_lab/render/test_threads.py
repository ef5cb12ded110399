"""Background threads run at a lower priority than the GUI thread, and only they do."""
from __future__ import annotations

import os
import sys
import threading

import pytest

from shading_lab.render.threads import NICE, lower_this_thread


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="per-thread nice values are Linux's")
def test_a_lowered_thread_and_its_children_run_at_nice_10_and_the_caller_does_not():
    before = os.getpriority(os.PRIO_PROCESS, threading.get_native_id())
    seen = {}

    def child():
        seen["child"] = os.getpriority(os.PRIO_PROCESS, threading.get_native_id())

    def worker():
        lower_this_thread()
        seen["worker"] = os.getpriority(os.PRIO_PROCESS, threading.get_native_id())
        t = threading.Thread(target=child)
        t.start()
        t.join()
    t = threading.Thread(target=worker)
    t.start()
    t.join()
    assert seen == {"worker": max(NICE, before), "child": max(NICE, before)}
    assert os.getpriority(os.PRIO_PROCESS, threading.get_native_id()) == before
