"""The formula in VTK's lighting terms for VTK's own shader (ParaView's representations)."""
from __future__ import annotations

import numpy as np

from shading_lab.core.state import ShadingState
from shading_lab.render.vtk_lighting import vtk_one_light


def test_one_light_folds_la_and_carries_ls_over_ld():
    st = ShadingState(ka=0.2, kd=0.6, ks=0.5, color=(0.8, 0.4, 0.2), la=(0.5, 0.5, 1.0),
                      ld=(1.0, 0.5, 0.25), ls=(0.5, 0.5, 0.5))
    v = vtk_one_light(st)
    assert v["ambient"] == 0.2 and v["diffuse"] == 0.6 and v["specular"] == 0.5
    assert np.allclose(v["ambient_color"], [0.4, 0.2, 0.2])                     # tint * La
    light = np.array(v["light_color"]) * v["light_intensity"]
    assert np.allclose(light, [1.0, 0.5, 0.25])                                  # = Ld
    assert np.allclose(np.array(v["specular_color"]) * light, [0.5, 0.5, 0.5])   # VTK's product = Ls
    assert np.allclose(np.array(v["diffuse_color"]) * light, [0.8, 0.2, 0.05])   # tint * Ld


def test_one_light_falls_back_to_a_white_light_when_ld_has_a_zero_channel():
    st = ShadingState(ld=(0.0, 1.0, 1.0), ls=(1.0, 1.0, 1.0), color=(0.5, 0.5, 0.5), ks_color=(1, 1, 1))
    v = vtk_one_light(st)
    assert v["light_intensity"] == 1.0 and v["light_color"] == (1.0, 1.0, 1.0)
    assert np.allclose(v["diffuse_color"], [0.0, 0.5, 0.5])
    assert np.allclose(v["specular_color"], [1.0, 1.0, 1.0])


def test_one_light_that_is_off_leaves_only_darkness():
    v = vtk_one_light(ShadingState(lights=[{"on": False}]))
    assert v["ambient_color"] == (0.0, 0.0, 0.0)
    assert np.allclose(np.array(v["diffuse_color"]) * v["light_intensity"] * np.array(v["light_color"]), 0)
