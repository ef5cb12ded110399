"""benchmarks/bench_normals.py: what it says when it has nothing to compare with."""
from __future__ import annotations

from benchmarks import bench_normals as bench


def test_without_any_peer_it_says_so_and_fails(monkeypatch, capsys):
    monkeypatch.setattr(bench, "first_call", lambda cache_dir=None: 0.0)
    monkeypatch.setattr(bench.study, "peer_methods", lambda notice=None: [])
    small = bench.grid(8, 4, torus=True)
    monkeypatch.setattr(bench, "meshes", lambda cells, quick: {"torus 8x4": small})
    rc = bench.main(["--faces", "file", "--weightings", "area", "--repeat", "1"])
    out = capsys.readouterr().out
    assert rc != 0
    assert "no cell below the fastest peer" not in out
    assert "no peer was measured" in out


def test_a_small_mesh_is_timed_more_often_and_a_large_one_as_asked():
    from benchmarks.bench_normals import MIN_TIMED, runs_for
    assert runs_for(102_400, 3) == -(-MIN_TIMED // 102_400) == 20      # the torus: 20 runs
    assert runs_for(409_600, 3) == 5 and runs_for(10 ** 7, 3) == 3
    assert runs_for(10 ** 7, 9) == 9 and runs_for(1000, 3) == runs_for(0, 3) == 50
