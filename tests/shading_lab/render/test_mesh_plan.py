"""The one heavy-mesh decision (render.mesh_plan): whole, interaction stand-in, or heavy."""
from __future__ import annotations

import numpy as np
import pytest

from shading_lab.core.state import ShadingState
from shading_lab.render import mesh_plan
from shading_lab.render.lod import FrameBudget, Stopped
from shading_lab.render.mesh_plan import MeshPlan, check_drawable, interaction_size, plan_mesh
from tests.helpers import uv_sphere


def _budget(overhead, rate):
    b = FrameBudget()
    b.assume(overhead, rate)
    return b


def test_a_light_mesh_is_drawn_whole_and_a_heavy_one_by_its_stand_in():
    mesh = uv_sphere(96, 48)                      # 9k triangles
    light = plan_mesh(mesh, ShadingState(), _budget(0.001, 1e-9))
    assert not light.heavy and light.drawn is mesh and light.full() is light
    heavy = plan_mesh(mesh, ShadingState(), _budget(0.002, 1e-4))
    assert heavy.heavy and heavy.drawn is heavy.stand_in and heavy.stand_in.n_faces < mesh.n_faces
    full = heavy.full()
    assert full.mesh is mesh and not full.heavy
    assert not plan_mesh(mesh, ShadingState()).heavy          # no budget: offscreen, drawn whole


def test_planning_checks_the_mesh_once(monkeypatch):
    calls = []
    monkeypatch.setattr(mesh_plan, "check_drawable", lambda mesh: calls.append(mesh))
    mesh = uv_sphere(12, 6)
    plan_mesh(mesh, ShadingState(), _budget(0.002, 1e-4))
    assert calls == [mesh]


@pytest.mark.parametrize("points, faces, message", [
    (np.zeros((3, 2)), np.array([[0, 1, 2]]), "(n, 3) points"),
    (np.zeros((3, 3)), np.zeros((0, 3), dtype=int), "no faces"),
    (np.zeros((3, 3)), np.array([[0, 1, 3]]), "does not exist"),
    (np.array([[0, 0, np.nan], [1, 0, 0], [0, 1, 0]]), np.array([[0, 1, 2]]), "not finite"),
])
def test_an_undrawable_mesh_is_refused_in_one_line(points, faces, message):
    with pytest.raises(ValueError, match=message.replace("(", r"\(").replace(")", r"\)")):
        check_drawable(type("M", (), {"points": points, "faces": faces})())


def test_a_cancelled_plan_stops():
    with pytest.raises(Stopped):
        plan_mesh(uv_sphere(96, 48), ShadingState(), _budget(0.002, 1e-4), stop=lambda: True)


def test_interaction_stand_ins_come_in_steps_of_root_two():
    b = _budget(0.004, 4e-7)                      # about 57k triangles a frame
    assert interaction_size(b, 10_000) is None
    assert interaction_size(None, 10_000_000) is None
    size = interaction_size(b, 10_000_000)
    assert size is not None and abs(np.log2(size) * 2 - round(np.log2(size) * 2)) < 1e-6


def test_a_plan_is_not_compared_by_value():
    mesh = uv_sphere(8, 4)
    assert MeshPlan(mesh) != MeshPlan(mesh)
