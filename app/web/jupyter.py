"""The lab in a Jupyter cell: `shading_lab.show(mesh=None, state=None)` (docs/web.md).

Each call makes a `LabView`: a session of its own (`session.Session`: a new trame server, its
own ShadingState and scene) served from the kernel's event loop on a free loopback port, shown
in the cell as an iframe of that page.  `view.state` is the ShadingState: read it, set it
(`view.state.ks = 0.8`), and the page follows; what the page changes shows there too.
`await view.ready` waits until the server serves.
"""
from __future__ import annotations

import asyncio
import itertools
import os
import socket
from typing import Any

from meshio_course.convert import load_any
from meshio_course.mesh import CourseMesh

from ..core.state import ShadingState
from .session import Session

__all__ = ["LabView", "show"]

_names = itertools.count(1)


def _free_port(host: str) -> int:
    with socket.socket() as s:
        s.bind((host, 0))
        return int(s.getsockname()[1])


class LabView:
    """One lab in a notebook: `state`, `session`, `url`; displays itself as the page."""

    def __init__(self, mesh: CourseMesh | str | os.PathLike | None = None,
                 state: ShadingState | dict[str, Any] | None = None, *, height: int = 640,
                 host: str = "127.0.0.1") -> None:
        try:
            asyncio.get_running_loop()
        except RuntimeError:
            raise RuntimeError("shading_lab.show() runs in a Jupyter notebook, whose kernel runs the event loop "
                               "its page is served on; outside one, run `shading-lab web`") from None
        if isinstance(mesh, (str, os.PathLike)):
            mesh = load_any(mesh)
        if isinstance(state, dict):
            state = ShadingState.from_dict(state)
        self.session = Session(mesh, state, name=f"shading_lab_{next(_names)}")
        self.state = self.session.state
        self.height = int(height)
        self.port = _free_port(host)
        self.url = f"http://{host}:{self.port}/"
        self.task = self.session.start(host=host, port=self.port, exec_mode="task", disable_logging=True)
        self.ready = self.session.server.ready

    def _repr_html_(self) -> str:
        return (f'<iframe src="{self.url}" style="border: none; width: 100%; height: {self.height}px" '
                f'title="Shading Lab"></iframe>')

    def __repr__(self) -> str:
        return f"LabView({self.url})"


def show(mesh: CourseMesh | str | os.PathLike | None = None,
         state: ShadingState | dict[str, Any] | None = None, **options: Any) -> LabView:
    """A new, independent lab on `mesh` (a mesh, a file, or the bundled teapot) under `state`;
    displayed when it is a cell's value."""
    return LabView(mesh, state, **options)
