"""The interaction stand-in of a scene's full mesh: `InteractionStandIns`.

While the user turns the camera or drags a slider, a mesh too large for an interactive
frame is drawn by a coarser copy (`lod.cluster`), sized by `mesh_plan.interaction_size` from
the budget the window learns, computed once in the background (`lod.LodCache`, made on first
use: a headless render never makes one) and swapped in when ready.  No Qt here.
"""
from __future__ import annotations

import numpy as np

from .drawable import DrawableMesh
from .lod import FrameBudget, LodCache
from .mesh_plan import interaction_size

__all__ = ["InteractionStandIns"]


class InteractionStandIns:
    """Stand-ins of the drawable meshes a scene draws whole; `budget` None: never any."""

    def __init__(self) -> None:
        self.budget: FrameBudget | None = None
        self.current: DrawableMesh | None = None     # the stand-in made ready last
        self._cache: LodCache | None = None

    def forget(self) -> None:
        """A new full mesh: the current stand-in is of the old one."""
        self.current = None

    def for_interaction(self, full: DrawableMesh, model: np.ndarray) -> DrawableMesh | None:
        """What to draw of `full` now that the user interacts: its ready stand-in of the size
        the budget asks for, None while there is none (the full mesh is drawn)."""
        if self.current is None or self.current.key != self.key(full):
            self.current = self.ready(full, model)
        return self.current

    def newer(self, full: DrawableMesh, model: np.ndarray) -> DrawableMesh | None:
        """While interacting: when the budget now asks for another size, its stand-in if it is
        ready (it becomes the current one), else None after starting its computation."""
        key = self.key(full)
        if key is None or (self.current is not None and self.current.key == key):
            return None
        self.request(full)
        lod = self.ready(full, model)
        if lod is not None:
            self.current = lod
        return lod

    def key(self, full: DrawableMesh) -> tuple[int, int] | None:
        """What identifies `full`'s stand-in at the budget's current size (None: it needs none)."""
        target = interaction_size(self.budget, len(full.faces))
        return None if target is None else (id(full), target)

    def request(self, full: DrawableMesh) -> None:
        """Start computing `full`'s stand-in in the background when it needs one."""
        key = self.key(full)
        if key is None:
            return
        if self._cache is None:
            self._cache = LodCache()
        self._cache.request(key, full.points, full.faces, full.normals, key[1])

    def ready(self, full: DrawableMesh, model: np.ndarray) -> DrawableMesh | None:
        """`full`'s stand-in placed under the model matrix `model`, or None while not ready."""
        key = self.key(full)
        if key is None or self._cache is None:
            return None
        got = self._cache.get(key)
        if got is None:
            return None
        lod = DrawableMesh(*got)
        lod.key = key
        lod.place(model)
        return lod

    def wait(self, full: DrawableMesh, timeout: float | None = None) -> bool:
        """Block until `full`'s stand-in is computed (tests, benchmarks); True when there is one."""
        key = self.key(full)
        if key is None or self._cache is None:
            return False
        return self._cache.wait(key, timeout) is not None

    def close(self) -> None:
        if self._cache is not None:
            self._cache.close()
            self._cache = None
