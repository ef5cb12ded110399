"""`shading-lab render [FILE ...] -o OUT`: offscreen pictures of meshes, no Qt imported.

Every shading-state field is an option (`--ka 0.1 --interp phong --specular blinn ...`),
applied over `--state FILE.json` when given.  `--light SPEC` (repeatable) sets light 0,
1, ...: SPEC is `x,y,z` (the position q) followed by `:key=value` items, `la=`, `ld=`,
`ls=` (colours), `att=a,b,c`, `spot=sx,sy,sz` (a spotlight with that axis), `cutoff=`
(degrees), `exponent=`, and the words `directional`, `positional`, `off`, `on`; a light
the state already has keeps what the SPEC does not name.  `--surface NAME` renders a
built-in exact surface (`--level N`, default its automatic ladder's finest candidate)
instead of FILE (with no FILE given; `--level` only with it).  The picture is PNG, JPEG or
TIFF by extension, written atomically.  Several FILEs and `--sweep` render a batch in one
window (`render_batch.py`); `--json`, `-q`, `-v` and progress are the kit's (`Output`).  Bad
input exits 2 with one line on stderr; options that would be ignored are errors.  The
shading options, their help, choices and ranges come from the declarations in
`core/options.py`.
"""
from __future__ import annotations

import argparse
import dataclasses
import functools
import os
import sys
from pathlib import Path
from typing import Any

from meshio_course.cli.args import OneLineParser, glue_negative_values, quiet_broken_pipe
from meshio_course.cli.interrupt import defer_interrupts
from meshio_course.cli.output import Output, add_output_options
from meshio_course.convert import load_any, sniff
from meshio_course.resources import TEAPOT

from .. import __version__
from ..core.light import Light, make_light
from ..core.options import LIGHT_OPTIONS, STATE_OPTIONS, Option
from ..core.picture_size import MAX_SIZE
from ..core.state import LIGHT0_ALIASES, MAX_LIGHTS, ShadingState, ShadingStateError
from ..render.contact_sheet import contact_sheet, thumbnail
from ..render.images import ImageSaveError, format_for, save_image
from ..render.tessellation import LADDERS, mesher
from .args import UsageError, parse_size
from .render_batch import (
    Input,
    Picture,
    check_output,
    combinations,
    draw,
    heartbeat,
    output_names,
    parse_sweep,
    read_paths,
    swept_label,
)
from .topics import add_help_topic

__all__ = ["build_parser", "main", "parse_light", "shading_options"]

_ALIASES = {"interpolation": ["--interp"], "normals_source": ["--normals"], "camera_position": ["--eye"]}
# the options of light 0 under their names from before --light was repeatable
_LIGHT0_OPTIONS = ("la", "ld", "ls", "light_positional")
_SPEC_KEYS = {o.spec_key: name for name, o in LIGHT_OPTIONS.items() if o.spec_key}
_CONE = ("spot_cutoff", "spot_exponent")     # what only a spotlight uses
_SPEC_WORDS = {"directional": ("positional", False), "positional": ("positional", True),
               "off": ("on", False), "on": ("on", True)}


def shading_options() -> dict[str, tuple[Option, str]]:
    """Each shading option of the command: field name -> (its declaration, its help text)."""
    out = {}
    for name, o in STATE_OPTIONS.items():
        if o.kind != "lights":
            out[name] = (o, f"{o.help}; {o.range_text()} (default {o.default!r})")
    for name in _LIGHT0_OPTIONS:
        o = LIGHT_OPTIONS[LIGHT0_ALIASES[name]]
        out[name] = (o, f"light 0: {o.help}; {o.range_text()}")
    return out


def _option_value(name: str, option: Option, text: str) -> Any:
    if option.kind == "flag":
        t = text.strip().lower()
        if t in ("1", "true", "yes", "on"):
            return True
        if t in ("0", "false", "no", "off"):
            return False
        raise ShadingStateError(f"{name}: expected true or false, got {text!r}")
    if option.kind == "number":
        try:
            return float(text)
        except ValueError:
            raise ShadingStateError(f"{name}: expected a number, got {text!r}") from None
    if option.optional and text.strip().lower() in ("none", ""):
        return None
    return text  # a choice or a vector "x,y,z": the state validates it


def parse_light(text: str, base: Light, index: int) -> Light:
    """Light `index` from a --light SPEC (see the module docstring), over `base`."""
    where = f"--light {index + 1} (lights[{index}])"
    head, *items = text.split(":")
    fields: dict[str, Any] = {"position": head}
    for item in items:
        key, eq, value = item.partition("=")
        key = key.strip().lower()
        if not eq and key in _SPEC_WORDS:
            name, flag = _SPEC_WORDS[key]
            fields[name] = flag
        elif eq and key in _SPEC_KEYS:
            fields[_SPEC_KEYS[key]] = value
            if key == "spot":
                fields["spot"] = True
        else:
            raise ShadingStateError(f"{where}: unknown item {item!r}; expected x,y,z then :key=value "
                                    f"({', '.join(_SPEC_KEYS)}) or :{', :'.join(_SPEC_WORDS)}")
    for name in [n for n, o in LIGHT_OPTIONS.items() if o.kind == "number"]:
        if name in fields:
            try:
                fields[name] = float(fields[name])
            except ValueError:
                raise ShadingStateError(f"{where}: {name}: expected a number, got {fields[name]!r}") from None
    light = make_light({**dataclasses.asdict(base), **fields}, f"lights[{index}]")
    cone = [LIGHT_OPTIONS[n].spec_key + "=" for n in _CONE if n in fields]
    if cone and not light.spot:
        raise ShadingStateError(f"{where}: {' and '.join(cone)} shape a spotlight's cone, and this light is "
                                "not one: add :spot=sx,sy,sz (the cone's axis)")
    return light


def build_parser() -> OneLineParser:
    p = OneLineParser(prog="shading-lab render", error_name="shading-lab",
                      description="Render a mesh offscreen with the Phong model and save PNG/JPEG/TIFF.")
    p.add_argument("--version", action="version", version=f"shading-lab {__version__}")
    p.add_argument("file", metavar="FILE", nargs="*",
                   help="mesh: course format, OBJ, PLY, STL, VTP, VTK (default: the bundled teapot); several "
                        "render one after the other in one window")
    p.add_argument("-o", "--output", metavar="OUT", required=True,
                   help="picture to write (.png, .jpg, .tif); for several pictures a pattern with the fields "
                        "{stem}, {name}, {index} and each swept option, such as 'out/{stem}-{shininess}.png'")
    p.add_argument("--sweep", action="append", metavar="NAME=V1,V2,...", default=[],
                   help="one picture per value of the option NAME (any shading option, or light); values "
                        "of colours, points and lights are separated by ';'; several sweeps: their product")
    p.add_argument("--contact-sheet", metavar="FILE", help="also write every picture, captioned, on one sheet")
    add_output_options(p, json_help="print what was read and written, with sizes and seconds, as one JSON "
                                    "document on stdout")
    p.add_argument("--size", default="800x600", help="WIDTHxHEIGHT in pixels (default 800x600)")
    p.add_argument("--scale", type=float, default=1.0, help="multiply the size (default 1)")
    p.add_argument("--transparent", action="store_true", help="transparent background (PNG/TIFF)")
    p.add_argument("--fxaa", action="store_true", help="smooth edges with FXAA")
    p.add_argument("--surface", choices=sorted(LADDERS), help="render this built-in exact surface, not FILE")
    p.add_argument("--level", type=int, help="with --surface: the tessellation level (default: the finest of "
                                             "the surface's automatic ladder; --help-topic lod)")
    p.add_argument("--state", help="a shading state JSON file (options below override it)")
    p.add_argument("--light", action="append", metavar="SPEC", default=[],
                   help=f"light 0, 1, ... (up to {MAX_LIGHTS}): x,y,z" + _spec_items())
    p.add_argument("--directional", action="store_true", help="light 0 is directional (from q)")
    for name, (option, text) in shading_options().items():
        flags = ["--" + name.replace("_", "-")] + _ALIASES.get(name, [])
        p.add_argument(*flags, dest="f_" + name, metavar=_metavar(option), default=None,
                       help=text.replace("%", "%%"))
    add_help_topic(p)
    return p


def _spec_items() -> str:
    """The items of `--light SPEC` after its x,y,z, from the light's declared options."""
    value = {"color": "r,g,b", "attenuation": "a,b,c", "direction": "sx,sy,sz"}
    keys = [f"[:{o.spec_key}={value.get(o.kind, o.unit or 'N')}]" for o in LIGHT_OPTIONS.values() if o.spec_key]
    return "".join(keys + [f"[:{w}]" for w in _SPEC_WORDS])


def _metavar(option: Option) -> str:
    """What the usage line shows for an option's value: its declared choices, else its kind."""
    if option.kind == "choice":
        return "{" + ",".join(map(str, option.choices)) + "}"
    if option.kind == "flag":
        return "{true,false}"
    return {"number": "N", "color": "R,G,B"}.get(option.kind, "X,Y,Z")


def _one_line(e: BaseException) -> str:
    return " ".join(str(e).split("\n")[0].split()) or type(e).__name__


def _base_state(args: argparse.Namespace) -> tuple[ShadingState, dict[str, Any]]:
    """The state of --state (or the default) and the updates the options make to it."""
    state = ShadingState.load(args.state) if args.state else ShadingState()
    if len(args.light) > MAX_LIGHTS:
        raise UsageError(f"--light: at most {MAX_LIGHTS} lights, got {len(args.light)}")
    lights = list(state.lights)
    for i, spec in enumerate(args.light):
        base = lights[i] if i < len(lights) else Light()
        lights[i:i + 1] = [parse_light(spec, base, i)]
    updates: dict[str, Any] = {"lights": lights}
    for name, (option, _) in shading_options().items():
        text = getattr(args, "f_" + name, None)
        if text is not None:
            updates[name] = _option_value(name, option, text)
    if args.directional:
        updates["light_positional"] = False
    return state, updates


def _swept_state(state: ShadingState, updates: dict[str, Any], combo: dict[str, str]) -> ShadingState:
    """The state of one picture: `state` with the options' `updates`, then the sweeps' `combo`
    (a bad value names its sweep)."""
    out = state.copy()
    out.update(**updates)
    options = shading_options()
    for name, text in combo.items():
        try:
            if name == "light":
                out.update(lights=[parse_light(text, out.lights[0], 0), *out.lights[1:]])
            else:
                out.update(**{name: _option_value(name, options[name][0], text)})
        except ShadingStateError as e:
            raise UsageError(f"--sweep {name}={text}: {e}") from None
    return out


def _sweep_names() -> tuple[dict[str, str], set[str]]:
    """(every name --sweep accepts -> its field, the fields whose values are lists of numbers)."""
    known = {"light": "light"}
    for name in shading_options():
        for flag in ["--" + name.replace("_", "-"), *_ALIASES.get(name, [])]:
            known[flag[2:]] = name
    lists = {"light"} | {n for n, (o, _) in shading_options().items()
                         if o.kind not in ("number", "choice", "flag")}
    return known, lists


def _inputs(args: argparse.Namespace) -> list[Input]:
    if args.surface:
        if args.file:
            raise UsageError(f"--surface {args.surface} renders a built-in surface: it cannot be given with "
                             f"the file {args.file[0]}")
        name = args.surface
        level = LADDERS[name][0][-1] if args.level is None else args.level

        def surface(progress: object = None) -> Any:
            try:
                return mesher(name)(level)
            except ValueError as e:
                raise UsageError(f"--level {level} for --surface {name}: {_one_line(e)}") from None
        return [Input(f"--surface {name}", name, name, surface)]
    if args.level is not None:
        raise UsageError("--level: the tessellation level of a built-in surface: use it with --surface NAME")
    out = []
    for path in args.file or [str(TEAPOT)]:
        os.stat(path)                   # a missing input is an error before any picture is drawn
        out.append(Input(path, Path(path).stem, Path(path).name, functools.partial(load_any, path), path))
    return out


def plan(args: argparse.Namespace) -> tuple[list[Input], list[Picture], tuple[int, int]]:
    """(the inputs, every picture, the pixel size) of the command `args`; every check that can be
    made before drawing is made here (UsageError, ShadingStateError, OSError)."""
    size = parse_size(args.size)
    if not (args.scale > 0 and args.scale * max(size) <= MAX_SIZE):
        raise UsageError(f"--scale: expected a positive number keeping the picture under {MAX_SIZE} px, "
                         f"got {args.scale:g}")
    pixels = (int(round(size[0] * args.scale)), int(round(size[1] * args.scale)))
    inputs = _inputs(args)
    state, updates = _base_state(args)
    known, lists = _sweep_names()
    sweeps = [parse_sweep(text, known, lists) for text in args.sweep]
    for sweep in sweeps:
        given = bool(args.light) if sweep.name == "light" else getattr(args, "f_" + sweep.name) is not None
        if given:
            raise UsageError(f"--sweep {sweep.name}: the option is also given on its own; give only the sweep")
    combos = combinations(sweeps)
    states = [_swept_state(state, updates, combo) for combo in combos]
    read = read_paths(inputs, args.state)
    names = output_names(args.output, inputs, combos, read)
    if args.transparent:
        for n in names + ([args.contact_sheet] if args.contact_sheet else []):
            if not format_for(n)[1]:
                raise UsageError(f"{n}: JPEG cannot store transparency; use .png or .tiff")
    if args.contact_sheet:
        check_output(args.contact_sheet, read)
        if os.path.realpath(args.contact_sheet) in {os.path.realpath(n) for n in names}:
            raise UsageError(f"--contact-sheet {args.contact_sheet}: is also a picture's name")
    pictures = [Picture(i, names[i * len(combos) + k], states[k], combos[k])
                for i in range(len(inputs)) for k in range(len(combos))]
    return inputs, pictures, pixels


def run(args: argparse.Namespace, out: Output) -> dict[str, Any]:
    """Draw and write every picture of `args` (and the contact sheet); what was read and written
    (the fields of the --json document, documented in the shading page)."""
    inputs, pictures, pixels = plan(args)
    read: list[dict[str, Any]] = []
    written: list[dict[str, Any]] = []
    thumbs = []
    for key in ("read", "draw", "write"):
        out.timings[key] = 0.0

    def on_input(i: int, mesh: Any, seconds: float) -> None:
        inp = inputs[i]
        read.append({"file": inp.path, "surface": None if inp.path else inp.stem,
                     "format": sniff(inp.path) if inp.path else None,
                     "bytes": os.path.getsize(inp.path) if inp.path else None,
                     "n_points": len(mesh.points), "n_faces": len(mesh.faces), "read_s": round(seconds, 6)})
        out.timings["read"] += seconds
        out.detail(f"read {inp.label}: {len(mesh.points)} points, {len(mesh.faces)} faces, {seconds:.3f} s")

    what = f"{len(pictures)} pictures" if len(pictures) > 1 else f"a {pixels[0]}x{pixels[1]} picture"
    with out.progress(f"rendering {what}", unit="picture") as tick, heartbeat(tick, len(pictures)) as done:
        for d in draw(inputs, pictures, pixels, transparent=args.transparent, fxaa=args.fxaa,
                      on_input=on_input, reading=lambda label: out.progress(f"reading {label}")):
            h, w = d.image.shape[:2]
            size = os.path.getsize(d.picture.output)
            written.append({"file": d.picture.output, "input": d.picture.input, "width": w, "height": h,
                            "bytes": size, "swept": d.picture.swept,
                            "render_s": round(d.render_s, 6), "write_s": round(d.write_s, 6)})
            out.timings["draw"] += d.render_s
            out.timings["write"] += d.write_s
            out.detail(f"wrote {d.picture.output} ({w}x{h}, {size} bytes; drawn in {d.render_s:.3f} s, "
                       f"written in {d.write_s:.3f} s)")
            if args.contact_sheet:
                thumbs.append(thumbnail(d.image))
            done(len(written))
    sheet = None
    if args.contact_sheet:
        with out.step("contact_sheet"):
            image = contact_sheet(thumbs, [swept_label(p, inputs) for p in pictures])
            save_image(args.contact_sheet, image)
        sheet = {"file": args.contact_sheet, "width": image.shape[1], "height": image.shape[0],
                 "bytes": os.path.getsize(args.contact_sheet)}
        out.detail(f"wrote {args.contact_sheet} ({image.shape[1]}x{image.shape[0]})")
    return {"version": __version__, "inputs": read, "pictures": written, "contact_sheet": sheet}


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    try:
        # argparse's intermixed parsing cannot be unwound half-way (its clean-up then fails on
        # attributes it has not yet set): Ctrl-C comes once it has ended
        with defer_interrupts():
            args = build_parser().parse_intermixed_args(glue_negative_values(argv))
    except SystemExit as e:      # a usage error (already printed on one line), --help or --version
        return int(e.code or 0)
    out = Output.from_args(args, prog="shading-lab")
    try:
        with out.step("total"):
            fields = run(args, out)
    except (UsageError, ShadingStateError, ImageSaveError) as e:
        print(f"shading-lab: error: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        where = f"{e.filename}: " if e.filename else ""
        print(f"shading-lab: error: {where}{e.strerror or e}", file=sys.stderr)
        return 2
    except ValueError as e:  # MeshFileError is a ValueError; so are empty meshes
        print(f"shading-lab: error: {_one_line(e)}", file=sys.stderr)
        return 2
    if args.json:
        try:
            out.json("render", fields)
            sys.stdout.flush()
        except BrokenPipeError:         # `... --json | head`: the reader left
            return quiet_broken_pipe()
    return 0


if __name__ == "__main__":
    sys.exit(main())
