"""Level of detail (render/lod.py): the frame budget, clustering and the background cache."""
from __future__ import annotations

import numpy as np
import pytest

from shading_lab.render.lod import INTERACTIVE_FRAME, FrameBudget, LodCache, Stopped, cluster


def test_the_budget_learns_this_machines_frame_time():
    """Frames of 10k and 1M triangles measured at 5 ms and 205 ms: t = 3 ms + 0.2 us per triangle."""
    b = FrameBudget()
    for n, s in [(10_000, 0.005), (1_000_000, 0.205), (10_000, 0.009), (1_000_000, 0.4)]:
        b.record(n, s)           # the slower repeats (the machine busy) do not count
    rate = 0.2 / 990_000
    assert b.rate == pytest.approx(rate, rel=1e-9)
    assert b.seconds_for(500_000) == pytest.approx(0.005 + rate * 490_000, rel=1e-9)
    target = b.stand_in_size(2_000_000)
    assert b.seconds_for(target) <= INTERACTIVE_FRAME and b.seconds_for(1.3 * target) > 0.8 * INTERACTIVE_FRAME
    assert b.stand_in_size(100_000) is None               # it draws in time by itself
    assert b.heavy(1_000_000) and not b.heavy(400_000)    # 0.2 s and 0.08 s against STILL_FRAME, 0.1 s
    # a machine four times slower gets a stand-in a quarter of the size
    slow = FrameBudget()
    for n, s in [(10_000, 0.012), (1_000_000, 0.81)]:
        slow.record(n, s)
    assert slow.stand_in_size(2_000_000) == pytest.approx(target / 4, rel=0.1)


def test_before_it_has_seen_two_sizes_the_budget_keeps_its_default_rate():
    b = FrameBudget(default_rate=1e-6)
    for _ in range(3):
        b.record(50_000, 0.06)
    assert b.rate == 1e-6 and b.seconds_for(50_000) == pytest.approx(0.06)


def test_frames_too_small_to_fit_a_line_still_correct_the_overhead():
    """The window's teapot (1k triangles) then a 40k stand-in measured at 39 ms: no line yet
    (40k is under FIT_TRIANGLES), but the 40k frames are what they are, and call for less."""
    b = FrameBudget()
    for n, s in [(1_024, 0.005)] * 3 + [(40_000, 0.039)] * 3:
        b.record(n, s)
    assert b.rate == 4e-7 and b.seconds_for(40_000) == pytest.approx(0.039)
    assert b.stand_in_size(40_000) is not None


def test_the_windows_first_frame_already_sizes_the_overhead():
    """A window shows the teapot once (21 ms) before a large file is opened: the stand-in made
    then must fit a 30 fps frame with that overhead, not with the default one."""
    b = FrameBudget()
    b.record(1_024, 0.021)
    assert b.seconds_for(1_024) == pytest.approx(0.021)
    target = b.triangles_for(INTERACTIVE_FRAME)
    assert b.seconds_for(target) <= INTERACTIVE_FRAME


def test_cluster_hits_the_budget_and_keeps_the_shape(big_teapot):
    points, faces, normals = big_teapot
    p, f, n = cluster(points, faces, normals, 20_000)
    assert 0.7 * 20_000 <= len(f) <= 1.3 * 20_000
    assert f.min() >= 0 and f.max() < len(p)
    assert not ((f[:, 0] == f[:, 1]) | (f[:, 1] == f[:, 2]) | (f[:, 0] == f[:, 2])).any()
    np.testing.assert_allclose(np.linalg.norm(n, axis=1), 1.0, atol=1e-12)
    lo, hi = points.min(0), points.max(0)
    size = (hi - lo).max()
    np.testing.assert_allclose(p.min(0), lo, atol=0.02 * size)
    np.testing.assert_allclose(p.max(0), hi, atol=0.02 * size)
    # every stand-in vertex lies near the original surface: its nearest original point is close
    sample = p[:: max(1, len(p) // 300)]
    d = np.array([np.linalg.norm(points - s, axis=1).min() for s in sample])
    assert d.max() < 0.01 * size
    # and faces keep their orientation: stand-in face normals agree with the clustered normals
    fn = np.cross(p[f[:, 1]] - p[f[:, 0]], p[f[:, 2]] - p[f[:, 0]])
    agree = np.einsum("ij,ij->i", fn, n[f].sum(1)) > 0
    assert agree.mean() > 0.97


def test_cache_computes_once_in_the_background(big_teapot, monkeypatch):
    import threading

    import shading_lab.render.lod as lod
    points, faces, normals = big_teapot
    runs, ready = [], threading.Event()
    real = lod.cluster

    def counting(*args):
        runs.append(threading.current_thread().name)
        return real(*args)
    monkeypatch.setattr(lod, "cluster", counting)
    cache = LodCache()
    try:
        assert cache.request("k", points, faces, normals, 10_000, done=lambda key: ready.set()) is None
        assert cache.request("k", points, faces, normals, 10_000) is None      # pending: not twice
        assert ready.wait(60)
        first = cache.get("k")
        assert first is not None and len(first[1]) < len(faces)
        again = cache.request("k", points, faces, normals, 10_000)
        assert again is first                                                 # served from the cache
        assert len(runs) == 1 and runs[0].startswith("lod")                   # once, off this thread
    finally:
        cache.close()


@pytest.mark.parametrize("after", [0, 1, 3])
def test_cluster_stops_between_its_steps_when_asked(big_teapot, after):
    points, faces, normals = big_teapot
    asked = []

    def stop():
        asked.append(1)
        return len(asked) > after
    with pytest.raises(Stopped):
        cluster(points, faces, normals, 20_000, stop)
    assert len(asked) == after + 1          # it left at the first question answered yes


def test_a_mesh_a_little_too_slow_for_the_frame_gets_a_stand_in():
    b = FrameBudget()
    b.assume(0.018, 4e-7)                 # 40k triangles: 34 ms, just over a 30 fps frame
    target = b.stand_in_size(40_000)
    assert target is not None and b.seconds_for(target) < INTERACTIVE_FRAME
