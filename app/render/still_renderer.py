"""Still frames of a large mesh, rendered in a thread of their own: `StillRenderer`.

A mesh whose full frame takes longer than an interactive frame may is drawn on screen by
its stand-in (`lod.py`); its still frames, the full mesh exactly as `render_image` would
draw it, come from here: one offscreen EGL window and one ShadingScene that only this
thread ever touches (VTK releases the GIL while it renders, so the window's event loop
keeps running).  Requests are keyed (one key per view): a new request replaces the one of
the same key that has not started, so a burst of changes renders once, the last.  Results
and failures reach `done(key, token, image)` and
`failed(key, token, message)` in this thread; the host marshals them to its own.
"""
from __future__ import annotations

import threading
import traceback
from collections.abc import Callable

import numpy as np
from numpy.typing import ArrayLike

from meshio_course.mesh import CourseMesh

from ..core.state import ShadingState
from .headless import HeadlessView
from .mesh_plan import MeshPlan
from .threads import lower_this_thread

__all__ = ["StillRenderer"]


class StillRenderer:
    def __init__(self, done: Callable[..., None], failed: Callable[..., None]):
        self._done, self._failed = done, failed
        self._lock = threading.Condition()
        self._mesh: tuple[CourseMesh | MeshPlan, int] | None = None     # to build, newest only
        self._requests: dict = {}         # key -> (token, state dict, size, orbit eye)
        self._stop = False
        self._thread = threading.Thread(target=self._run, name="still-frames", daemon=True)
        self._thread.start()

    # -- from the host's thread --------------------------------------------------------
    def set_mesh(self, mesh: CourseMesh | MeshPlan, token: int) -> None:
        """Build the scene of `mesh` (in the worker; a `MeshPlan` of the full mesh is not checked
        again); earlier requests are dropped."""
        with self._lock:
            self._mesh = (mesh, token)
            self._requests.clear()
            self._lock.notify()

    def request(self, key: object, token: int, state: ShadingState, size: tuple[int, int],
                orbit_eye: ArrayLike | None = None) -> None:
        """Render the current mesh under `state` at `size` (w, h), the orbit camera at
        `orbit_eye`; replaces a pending request of the same `key`."""
        with self._lock:
            self._requests[key] = (token, state.to_dict(), (int(size[0]), int(size[1])),
                                   None if orbit_eye is None else np.array(orbit_eye, dtype=np.float64))
            self._lock.notify()

    def cancel(self, key: object) -> None:
        with self._lock:
            self._requests.pop(key, None)

    def close(self, timeout: float = 10.0) -> None:
        with self._lock:
            self._stop = True
            self._requests.clear()
            self._mesh = None
            self._lock.notify()
        self._thread.join(timeout)

    # -- the worker --------------------------------------------------------------------
    def _run(self) -> None:
        lower_this_thread()                 # the GUI thread's frames first
        view = None
        state = ShadingState()
        try:
            while True:
                with self._lock:
                    while not (self._stop or self._mesh or self._requests):
                        self._lock.wait()
                    if self._stop:
                        return
                    mesh_job, self._mesh = self._mesh, None
                    key, job = None, None
                    if mesh_job is None:
                        key = next(iter(self._requests))
                        job = self._requests.pop(key)
                if view is None:
                    view = HeadlessView(state, (64, 64), egl=True)   # its scene draws the full mesh
                if mesh_job is not None:
                    mesh, token = mesh_job
                    try:
                        view.scene.set_mesh(mesh)
                    except Exception as e:  # noqa: BLE001 -- the host says why in one line
                        self._failed(None, token, str(e).splitlines()[0] if str(e) else type(e).__name__)
                    continue
                assert job is not None
                token, values, size, eye = job
                try:
                    state.update(**values)
                    if view.size != size:
                        view.resize(*size)
                    view.scene.set_orbit_eye(eye)
                    image = view.grab()
                except Exception as e:  # noqa: BLE001
                    self._failed(key, token, str(e).splitlines()[0] if str(e) else type(e).__name__)
                    continue
                self._done(key, token, image)
        except Exception:  # noqa: BLE001 -- a bug here must not pass silently
            self._failed(None, None, traceback.format_exc().splitlines()[-1])
        finally:
            if view is not None:
                view.close()
