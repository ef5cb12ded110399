"""A shading state through ParaView: `pvbatch pvrender.py` (ParaView's own representation, light
and camera properties) against `shading-lab render` of the same state JSON, mesh and size.

Threshold, as for the oracle tests: on the surface's interior (the pixels `shading-lab
render` covers, eroded by 2 px: the silhouette, where a rasteriser's tie can go either way,
is left out) per channel mean |ParaView - Shading Lab| <= 1/255 and max <= 3/255.  Both are
VTK's shader on the same llvmpipe (ParaView's VTK 9.2 under GLX, pip's VTK under EGL);
measured on the states below: mean <= 0.001/255, max <= 1/255.  What ParaView cannot
express is named in one warning: `gouraud` is drawn as `phong` (and equals Shading Lab's
phong picture).
"""
from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

import meshio_course as mc
from meshio_course.resources import TEAPOT
from shading_lab.core.state import PRESETS, ShadingState
from shading_lab.paraview import SCRIPT
from shading_lab.render.headless import render_image
from tests.helpers import MAX_TOL, MEAN_TOL, erode, save_failure

STATES = {
    "course_square": ({}, (240, 240)),
    "course_wide": ({}, (320, 240)),
    "course_tall": ({}, (200, 260)),
    "course_off_axis": ({"camera_position": (0.6, -0.3, 4.0)}, (300, 240)),
    "orbit": ({"camera": "orbit", "camera_position": (3.0, 2.0, 4.0)}, (320, 240)),
    "orbit_flat": ({"camera": "orbit", "camera_position": (-2.0, 3.0, 3.0), "interpolation": "flat"}, (320, 240)),
    "specular_only": ({"terms": "specular", "shininess": 64.0}, (240, 240)),
    "coloured_lights": (PRESETS["coloured lights"], (240, 240)),
    "metal": (PRESETS["metal"], (240, 240)),                      # shininess 200: past 128
    "directional": ({"light_positional": False, "light_position": (-1.0, 2.0, 3.0)}, (240, 240)),
    "background": ({"background": (0.9, 0.9, 0.8), "color": (0.2, 0.5, 0.3)}, (240, 240)),
}


def _render_both(paraview, tmp_path, fields, size):
    state = ShadingState(**fields)
    path = tmp_path / "state.json"
    state.save(path)
    out = tmp_path / "paraview.png"
    r = paraview.run("pvbatch", SCRIPT, TEAPOT, "-o", out, "--state", path, "--size", f"{size[0]}x{size[1]}")
    assert r.returncode == 0, r.stderr[:3000]
    warnings = [ln for ln in r.stderr.splitlines() if ln.startswith("shading-lab paraview: warning:")]
    pv = np.asarray(Image.open(out).convert("RGB")).astype(np.float64) / 255.0
    sl = render_image(mc.read(TEAPOT), state, size).astype(np.float64) / 255.0
    return pv, sl, state, warnings


def _interior(sl, state):
    return erode((np.abs(sl - np.asarray(state.background)) > 1.5 / 255).any(axis=2), 2)


def _compare(name, pv, sl, state):
    inner = _interior(sl, state)
    assert inner.sum() > 2000, f"{name}: only {inner.sum()} interior pixels"
    d = np.abs(pv - sl)[inner]
    if not (d.mean() <= MEAN_TOL and d.max() <= MAX_TOL):
        folder = save_failure(f"paraview_{name}", pv, sl)
        raise AssertionError(f"{name}: ParaView vs shading-lab render mean {d.mean() * 255:.3f}/255, "
                             f"max {d.max() * 255:.2f}/255; images in {folder}")


@pytest.mark.parametrize("name", list(STATES))
def test_paraview_draws_the_state_as_shading_lab_render_does(paraview, tmp_path, name):
    fields, size = STATES[name]
    pv, sl, state, warnings = _render_both(paraview, tmp_path, fields, size)
    assert warnings == []
    _compare(name, pv, sl, state)


def test_gouraud_is_warned_and_drawn_as_phong(paraview, tmp_path):
    pv, _, state, warnings = _render_both(paraview, tmp_path, {"interpolation": "gouraud"}, (240, 240))
    assert len(warnings) == 1 and "'gouraud'" in warnings[0]
    phong = ShadingState(**{**state.to_dict(), "interpolation": "phong"})
    _compare("gouraud", pv, render_image(mc.read(TEAPOT), phong, (240, 240)) / 255.0, phong)


def test_every_part_paraview_cannot_express_is_named_in_one_warning(paraview, tmp_path):
    fields = {"interpolation": "gouraud", "normals_source": "area", "crease_angle": 40.0,
              "representation": "wireframe"}
    _, _, _, warnings = _render_both(paraview, tmp_path, fields, (200, 200))
    assert len(warnings) == 1
    for part in ("'gouraud'", "normals_source 'area'", "crease_angle 40", "'wireframe'"):
        assert part in warnings[0], part


def test_shading_lab_paraview_on_two_ranks_draws_the_render_picture(paraview, tmp_path):
    state = ShadingState(camera="orbit", camera_position=(2.0, 3.0, 4.0), shininess=150.0)
    path = tmp_path / "state.json"
    state.save(path)
    out = tmp_path / "two_ranks.png"
    r = subprocess.run([sys.executable, "-m", "shading_lab", "paraview", str(TEAPOT), "-o", str(out),
                        "--state", str(path), "--size", "320x240", "-n", "2"],
                       capture_output=True, text=True, timeout=600, env=paraview.env())
    assert r.returncode == 0, r.stderr[:3000]
    pv = np.asarray(Image.open(out).convert("RGB")).astype(np.float64) / 255.0
    _compare("cli_two_ranks", pv, render_image(mc.read(TEAPOT), state, (320, 240)) / 255.0, state)


def test_the_lighting_paraview_cannot_express_is_named_too(paraview, tmp_path):
    fields = {"specular": "blinn",
              "lights": [{"attenuation": (1.0, 0.5, 0.0), "spot": True, "spot_cutoff": 40.0},
                         {"position": (-2.0, 1.0, 3.0)}]}
    _, _, _, warnings = _render_both(paraview, tmp_path, fields, (200, 200))
    assert len(warnings) == 1
    for part in ("lights 1 to 1", "attenuation", "spotlight", "'blinn'"):
        assert part in warnings[0], part


@pytest.mark.parametrize("fmt", ["ply", "stl", "vtp"])
def test_a_file_cut_short_is_one_line_not_a_crash_of_paraviews_reader(paraview, tmp_path, fmt):
    """ParaView's PLY reader died of SIGSEGV (pvbatch exit 250) on a PLY cut in half: the
    project's own reader checks the file first."""
    whole = tmp_path / f"whole.{fmt}"
    mc.save_any(whole, mc.read(TEAPOT))
    cut = tmp_path / f"cut.{fmt}"
    cut.write_bytes(whole.read_bytes()[:whole.stat().st_size // 2])
    r = paraview.run("pvbatch", SCRIPT, cut, "-o", tmp_path / "out.png", "--size", "64x48")
    lines = r.stderr.strip().splitlines()
    assert r.returncode == 2 and len(lines) == 1, r.stderr[-3000:]
    assert lines[0].startswith(f"shading-lab paraview: error: {cut}:")
    assert not (tmp_path / "out.png").exists()
