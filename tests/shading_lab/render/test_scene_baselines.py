"""Stored baselines for what the oracle does not model: wireframe, FXAA, transparency, orbit.

Threshold: mean |rendered - baseline| <= 1/255 over all channels, and at most
0.5 % of the pixels differing by more than 32/255 in some channel (thin lines may
move by a pixel between OpenGL drivers).  A failure writes the rendered picture,
the baseline and an amplified difference under tests/failures/.
Regenerate with `make baselines` (python -m tools.make_baselines).
"""
from __future__ import annotations

import numpy as np
import pytest

from shading_lab.core.state import ShadingState
from shading_lab.render.headless import render_image
from tests.helpers import BASELINES, save_failure, teapot, uv_sphere

MEAN_TOL = 1.0 / 255
OUTLIER_TOL = 32.0 / 255
OUTLIER_FRACTION = 0.005

CASES = {
    "wireframe_teapot": (lambda: teapot(), dict(representation="wireframe"), dict(size=(160, 120))),
    "wireframe_sphere_gouraud": (lambda: uv_sphere(16, 8), dict(representation="wireframe",
                                                               interpolation="gouraud"), dict(size=(120, 120))),
    "fxaa_teapot": (lambda: teapot(), dict(ks=0.8, shininess=64.0), dict(size=(160, 120), fxaa=True)),
    "transparent_teapot": (lambda: teapot(), dict(), dict(size=(160, 120), transparent=True)),
    "orbit_teapot": (lambda: teapot(), dict(camera="orbit", camera_position=(3.0, 2.0, 4.0),
                                            la=(0.2, 0.2, 0.6), ld=(1.0, 0.7, 0.4), ls=(0.6, 0.8, 1.0)),
                     dict(size=(160, 120))),
    "terms_specular_teapot_scale2": (lambda: teapot(), dict(terms="specular", shininess=16.0),
                                     dict(size=(80, 60), scale=2)),
}


def render_case(name):
    mesh_fn, state_kw, render_kw = CASES[name]
    return render_image(mesh_fn(), ShadingState(**state_kw), **render_kw)


@pytest.mark.parametrize("name", list(CASES))
def test_matches_stored_baseline(name):
    from PIL import Image
    path = BASELINES / f"{name}.png"
    assert path.exists(), f"missing baseline {path}; run `make baselines`"
    expected = np.asarray(Image.open(path))
    got = render_case(name)
    assert got.shape == expected.shape, (got.shape, expected.shape)
    d = np.abs(got.astype(np.float64) - expected.astype(np.float64)) / 255.0
    mean = d.mean()
    outliers = (d.max(axis=2) > OUTLIER_TOL).mean()
    if not (mean <= MEAN_TOL and outliers <= OUTLIER_FRACTION):
        folder = save_failure(f"baseline_{name}", got, expected)
        raise AssertionError(f"{name}: mean diff {mean * 255:.2f}/255 (limit 1), outliers {outliers:.2%} "
                             f"(limit {OUTLIER_FRACTION:.1%}); images in {folder}")
