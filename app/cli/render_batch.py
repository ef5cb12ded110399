"""The pictures of one `shading-lab render` run: its inputs times its sweeps, each picture's file name,
and drawing them all in one offscreen window.

`--sweep NAME=V1,V2,...` renders one picture per value of the option NAME (any shading option, or
`light`, light 0's SPEC); values of an option that is itself a list of numbers (`color`, `light`)
are separated by `;`.  Several sweeps render their product.  `-o` names each picture through the
fields `{stem}` (the input's name without its extension), `{name}`, `{index}` (1, 2, ...) and one
per swept option (`{shininess}`, the value as given).  Every name is checked, and every state
built, before the first picture is drawn.  One window draws them all; each picture is the same,
to the last bit, as `shading-lab render` draws it alone.
"""
from __future__ import annotations

import contextlib
import itertools
import os
import string
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from typing import ContextManager

import numpy as np

from meshio_course.cli.interrupt import defer_interrupts
from meshio_course.mesh import CourseMesh

from ..core.state import ShadingState
from ..render.headless import HeadlessView
from ..render.images import format_for, save_image
from .args import UsageError

__all__ = ["Sweep", "Input", "Picture", "Drawn", "parse_sweep", "combinations", "output_names", "read_paths",
           "check_output", "draw", "heartbeat", "swept_label"]

FIELDS = ("stem", "name", "index")
Tick = Callable[[int, int], None]


@dataclass(frozen=True)
class Sweep:
    """One `--sweep`: the state field (or `light`) it varies and its values as given."""

    name: str
    values: tuple[str, ...]


@dataclass
class Input:
    """One mesh to draw: a file, or a built-in surface at a level (`load` makes the mesh)."""

    label: str                    # the file as given, or `--surface NAME`
    stem: str
    name: str
    load: Callable[..., CourseMesh]     # load(progress=tick or None)
    path: str | None = None


@dataclass
class Picture:
    """One picture: which input, under which state, to which file, and what the sweeps chose."""

    input: int
    output: str
    state: ShadingState
    swept: dict[str, str] = field(default_factory=dict)


def parse_sweep(text: str, known: dict[str, str], lists: set[str]) -> Sweep:
    """A Sweep from `NAME=V1,V2,...`; `known` maps each accepted name (`crease-angle`, `interp`)
    to its field, `lists` are the fields whose values are separated by `;`."""
    name, eq, values = text.partition("=")
    key = known.get(name.strip().lower().replace("_", "-"))
    if not eq or key is None:
        raise UsageError(f"--sweep {text!r}: expected NAME=V1,V2,... with NAME one of "
                         f"{', '.join(sorted(set(known)))}")
    parts = tuple(v.strip() for v in values.split(";" if key in lists else ","))
    if not all(parts):
        sep = ";" if key in lists else ","
        raise UsageError(f"--sweep {text!r}: expected values separated by {sep!r}, got an empty one")
    return Sweep(key, parts)


def combinations(sweeps: Sequence[Sweep]) -> list[dict[str, str]]:
    """Every choice of one value per sweep (their product, the first sweep varying slowest)."""
    names = [s.name for s in sweeps]
    for n in names:
        if names.count(n) > 1:
            raise UsageError(f"--sweep {n}: swept twice; give its values in one --sweep")
    return [dict(zip(names, values)) for values in itertools.product(*(s.values for s in sweeps))]


def _fields(template: str) -> list[str]:
    try:
        return [f for _, f, _, _ in string.Formatter().parse(template) if f is not None]
    except ValueError as e:
        raise UsageError(f"-o {template!r}: {e} (write {{{{ and }}}} for a brace)") from None


def read_paths(inputs: Sequence[Input], state: str | None = None) -> dict[str, str]:
    """What the command reads, by real path, and what each is: the input meshes and the
    `--state` file, none of which a picture may be written over."""
    read = {os.path.realpath(i.path): "one of the inputs" for i in inputs if i.path}
    if state:
        read[os.path.realpath(state)] = "the --state file"
    return read


def output_names(template: str, inputs: Sequence[Input], combos: Sequence[dict[str, str]],
                 read: dict[str, str] | None = None) -> list[str]:
    """The file of each picture, inputs in order and for each the combinations in order; a
    UsageError when a field is unknown, two pictures would share a file, or a file cannot be one
    (`check_output`, against `read`: by default `read_paths(inputs)`)."""
    fields = _fields(template)
    known = [*FIELDS, *(combos[0] if combos else {})]
    for f in fields:
        if f not in known:
            raise UsageError(f"-o {template!r}: unknown field {{{f}}}; known: "
                             + ", ".join("{" + k + "}" for k in known))
    names = []
    for i, (inp, combo) in enumerate(itertools.product(inputs, combos)):
        names.append(template.format(stem=inp.stem, name=inp.name, index=i + 1, **combo))
    if len(set(names)) < len(names):
        twice = next(n for n in names if names.count(n) > 1)
        raise UsageError(f"-o {template!r}: {len(names)} pictures, but several would be written to {twice}; "
                         f"name them with fields such as {{stem}}, {{index}} or a swept option")
    read = read_paths(inputs) if read is None else read
    for n in names:
        check_output(n, read)
    return names


def check_output(path: str, read: dict[str, str]) -> None:
    """A UsageError unless a picture can be written to `path` (an image type, a folder that
    exists, not a folder itself, nothing the command reads: `read_paths`)."""
    if os.path.isdir(path):
        raise UsageError(f"{path}: is a folder, not a file name")
    if os.path.realpath(path) in read:
        raise UsageError(f"{path}: is {read[os.path.realpath(path)]}; the pictures never write over an input")
    format_for(path)
    folder = os.path.dirname(path) or "."
    if not os.path.isdir(folder):
        raise UsageError(f"{path}: cannot write: the folder {folder} does not exist")


@dataclass
class Drawn:
    """One picture drawn and written: the picture, its pixels, and the seconds each took."""

    picture: Picture
    image: np.ndarray
    render_s: float
    write_s: float


def draw(inputs: Sequence[Input], pictures: Sequence[Picture], size: tuple[int, int], *,
         transparent: bool = False, fxaa: bool = False,
         on_input: Callable[[int, CourseMesh, float], None] | None = None,
         reading: Callable[[str], ContextManager[Tick | None]] | None = None) -> Iterator[Drawn]:
    """Draw and write every picture, in one offscreen window, each input read once (when its
    first picture is due); yields each picture once written.  `on_input(i, mesh, seconds)`
    hears of each input read; `reading(label)` gives the progress callback of a read.  Ctrl-C
    waits for VTK to finish a call into it (see `defer_interrupts`) and never leaves part of
    a file."""
    state = ShadingState()
    view = HeadlessView(state, size, transparent=transparent, fxaa=fxaa)
    try:
        current = -1
        for pic in pictures:
            if pic.input != current:
                current = pic.input
                t = time.perf_counter()
                with reading(inputs[current].label) if reading else contextlib.nullcontext() as tick:
                    mesh = inputs[current].load(progress=tick)
                if on_input is not None:
                    on_input(current, mesh, time.perf_counter() - t)
                with defer_interrupts():
                    state.update(**pic.state.to_dict())
                    view.scene.set_orbit_eye(None)
                    view.scene.set_mesh(mesh)
                del mesh
            t0 = time.perf_counter()
            with defer_interrupts():
                state.update(**pic.state.to_dict())
                image = view.grab()
            t1 = time.perf_counter()
            save_image(pic.output, image)
            yield Drawn(pic, image, t1 - t0, time.perf_counter() - t1)
    finally:
        view.close()


def swept_label(pic: Picture, inputs: Sequence[Input]) -> str:
    """The picture's caption: its input's stem and what the sweeps chose (`teapot shininess=8`)."""
    return " ".join([inputs[pic.input].stem, *(f"{k}={v}" for k, v in pic.swept.items())])


@contextlib.contextmanager
def heartbeat(tick: Tick | None, total: int) -> Iterator[Callable[[int], None]]:
    """`done(n)` moves the bar to n of `total`; between two calls a thread redraws it every
    half second, so that its clock runs while one long picture is drawn (VTK lets go of the
    interpreter while it renders)."""
    if tick is None:
        yield lambda n: None
        return
    count = [0]
    stop = threading.Event()

    def beat() -> None:
        while not stop.wait(0.5):
            tick(count[0], total)
    tick(0, total)
    thread = threading.Thread(target=beat, name="progress", daemon=True)
    thread.start()

    def done(n: int) -> None:
        count[0] = n
        tick(n, total)
    try:
        yield done
    finally:
        stop.set()
        thread.join()
