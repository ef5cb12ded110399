"""benchmarks/study_normals.py: the error measure, the study meshes' exact normals, and the charts
and table it writes."""
from __future__ import annotations

import numpy as np
import pytest

from benchmarks import study_normals as study


def test_angular_error_is_accurate_for_tiny_angles():
    a = np.array([[1.0, 0, 0], [1.0, 0, 0], [0, 1.0, 0]])
    t = 1e-9
    b = np.array([[np.cos(t), np.sin(t), 0], [-1.0, 0, 0], [0, 0, 1.0]])
    np.testing.assert_allclose(study.angular_error(a, b), [np.degrees(t), 180.0, 90.0], rtol=1e-9)


def test_study_meshes_have_unit_exact_normals_on_the_surface():
    seen = set()
    for m in study.study_meshes(quick=True):
        seen.add(m.family)
        assert m.exact.shape == m.points.shape
        np.testing.assert_allclose(np.linalg.norm(m.exact, axis=1), 1.0, atol=1e-9)
        assert m.faces.min() >= 0 and m.faces.max() < m.points.shape[0]
        # outward winding: face normals agree with the exact normals almost everywhere
        p, f = m.points.astype(float), m.faces
        fn = np.cross(p[f[:, 1]] - p[f[:, 0]], p[f[:, 2]] - p[f[:, 0]])
        ex = m.exact[f].sum(axis=1)
        assert np.mean(np.einsum("ij,ij->i", fn, ex) > 0) > 0.97, m.family
    assert seen == set(study.FAMILIES)


def test_sliver_torus_really_has_aspect_ratio_1e6():
    m = next(x for x in study.study_meshes(quick=True, families=["sliver torus"]))
    p, f = m.points, m.faces
    e = np.stack([np.linalg.norm(p[f[:, k]] - p[f[:, (k + 1) % 3]], axis=1) for k in range(3)], 1)
    assert (e.max(1) / e.min(1)).max() > 1e5


@pytest.mark.slow
def test_run_study_writes_the_charts_and_table(tmp_path):
    rows = study.run_study(out_dir=tmp_path, quick=True, peers=False, log=lambda s: None,
                           repeat=1, families=["uv sphere", "torus"])
    for name in ("normals_speed_accuracy.png", "normals_convergence.png", "normals_speed_accuracy.md"):
        assert (tmp_path / name).stat().st_size > 1000
    assert (tmp_path / "normals_speed_accuracy.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert not list(tmp_path.glob("*.tmp*"))
    md = (tmp_path / "normals_speed_accuracy.md").read_text()
    assert "| 25x50 | 2300 |" in md and "project max" in md
    assert len(rows) == 2 * 2 * 4
    # max weights are exact on the sphere; the others are not
    sphere = {r["method"]: r for r in rows if r["family"] == "uv sphere" and r["resolution"] == "50x100"}
    assert sphere["project max"]["max"] < 1e-9 < sphere["project angle"]["mean"]
