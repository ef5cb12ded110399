"""How a mesh goes on screen on this machine, decided in one place: `plan_mesh` and `MeshPlan`.

Three ways, by the frame times the window's `lod.FrameBudget` has learnt:

* drawn whole;
* drawn whole when still, by an interaction stand-in while the user turns the camera or
  drags a slider (`interaction_size`: the mesh would miss `lod.INTERACTIVE_FRAME`);
* heavy: even a still frame would miss `lod.STILL_FRAME`, so the view draws a stand-in
  always (made once, here) and the full mesh's still frames come from a thread of their
  own (`still_renderer.py`), shown pixel for pixel.

`plan_mesh` also checks that the mesh can be drawn (`check_drawable`), once per load: the
window asks it (in the loader's thread for a large file), and the views, the 2x2 view and
the still renderer's scene take the `MeshPlan` it returns and trust it.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from meshio_course.mesh import CourseMesh

from ..core.state import ShadingState
from .lod import INTERACTIVE_FRAME, FrameBudget, stand_in

__all__ = ["MeshPlan", "plan_mesh", "check_drawable", "interaction_size"]


def check_drawable(mesh: CourseMesh) -> None:
    """ValueError (one line) unless `mesh` has (n, 3) finite points and (m, 3) faces in range."""
    p0, f0 = np.asarray(mesh.points), np.asarray(mesh.faces)
    if p0.ndim != 2 or p0.shape[1] != 3 or f0.ndim != 2 or f0.shape[1] != 3:
        raise ValueError("the mesh needs (n, 3) points and (m, 3) faces")
    if p0.shape[0] == 0 or f0.shape[0] == 0:
        raise ValueError("the mesh has no faces to draw")
    if f0.min() < 0 or f0.max() >= p0.shape[0]:
        raise ValueError("a face refers to a vertex that does not exist")
    if not np.all(np.isfinite(p0)):
        raise ValueError("the mesh has coordinates that are not finite numbers")


@dataclass(frozen=True, eq=False)
class MeshPlan:
    """A mesh that passed `check_drawable`, and how it is drawn: `stand_in` is a heavy mesh's
    stand-in (what the views' scenes draw), None for a mesh drawn whole.  Made by `plan_mesh`."""

    mesh: CourseMesh
    stand_in: CourseMesh | None = None

    @property
    def heavy(self) -> bool:
        return self.stand_in is not None

    @property
    def drawn(self) -> CourseMesh:
        """What a view's scene draws: the stand-in of a heavy mesh, else the mesh itself."""
        return self.stand_in if self.stand_in is not None else self.mesh

    def full(self) -> MeshPlan:
        """The plan that draws the full mesh itself (the still frames of a heavy one)."""
        return self if self.stand_in is None else MeshPlan(self.mesh)


def plan_mesh(mesh: CourseMesh, state: ShadingState, budget: FrameBudget | None = None,
              stop: Callable[[], bool] | None = None) -> MeshPlan:
    """Check `mesh` (ValueError) and decide how it is drawn under `budget` (None: whole, as
    offscreen pictures are); a heavy mesh's stand-in is made here, from the shading geometry
    of `state`.  `stop`: as for `lod.cluster` (`lod.Stopped` when it says so)."""
    check_drawable(mesh)
    if budget is None or not budget.heavy(mesh.n_faces):
        return MeshPlan(mesh)
    return MeshPlan(mesh, stand_in(mesh, state, budget.triangles_for(INTERACTIVE_FRAME), stop))


def interaction_size(budget: FrameBudget | None, n_faces: int) -> int | None:
    """Triangles of the interaction stand-in of a mesh of `n_faces` drawn whole, or None when
    it needs none; sizes come a factor sqrt(2) apart, so a budget that wavers a little keeps
    its stand-in."""
    target = None if budget is None else budget.stand_in_size(n_faces)
    if target is None:
        return None
    return int(2 ** (round(2 * np.log2(target)) / 2))
