"""`shading-lab render [FILE] -o out.png`: an offscreen picture of a mesh, no Qt imported.

Every shading-state field is an option (`--ka 0.1 --interp phong --specular blinn ...`),
applied over `--state FILE.json` when given.  `--light SPEC` (repeatable) sets light 0,
1, ...: SPEC is `x,y,z` (the position q) followed by `:key=value` items, `la=`, `ld=`,
`ls=` (colours), `att=a,b,c`, `spot=sx,sy,sz` (a spotlight with that axis), `cutoff=`
(degrees), `exponent=`, and the words `directional`, `positional`, `off`, `on`; a light
the state already has keeps what the SPEC does not name.  `--surface NAME` renders a
built-in exact surface (`--level N`, default its automatic ladder's finest candidate)
instead of FILE.  The picture is PNG, JPEG or TIFF by extension, written atomically.
Bad input exits 2 with one line on stderr.  The shading options, their help and their ranges
come from the declarations in `core/options.py`.
"""
from __future__ import annotations

import dataclasses
import os
import sys
from typing import Any

from meshio_course.cli.args import OneLineParser, glue_negative_values
from meshio_course.convert import load_any
from meshio_course.resources import TEAPOT

from .. import __version__
from ..core.light import Light, make_light
from ..core.options import LIGHT_OPTIONS, STATE_OPTIONS, Option
from ..core.state import LIGHT0_ALIASES, MAX_LIGHTS, ShadingState, ShadingStateError
from ..render.headless import MAX_SIZE, render_image
from ..render.images import ImageSaveError, format_for, save_image
from ..render.tessellation import LADDERS, mesher
from .args import UsageError, parse_size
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
    p.add_argument("file", metavar="FILE", nargs="?", default=None,
                   help="mesh: course format, OBJ, PLY, STL, VTP, VTK (default: the bundled teapot)")
    p.add_argument("-o", "--output", required=True, help="picture to write (.png, .jpg, .tif)")
    p.add_argument("--size", default="800x600", help="WIDTHxHEIGHT in pixels (default 800x600)")
    p.add_argument("--scale", type=float, default=1.0, help="multiply the size (default 1)")
    p.add_argument("--transparent", action="store_true", help="transparent background (PNG/TIFF)")
    p.add_argument("--fxaa", action="store_true", help="smooth edges with FXAA")
    p.add_argument("--surface", choices=sorted(LADDERS), help="render this built-in exact surface, not FILE")
    p.add_argument("--level", type=int, help="with --surface: the tessellation level (default: the finest of "
                                             "the surface's automatic ladder; --help-topic lod)")
    p.add_argument("--state", help="a shading state JSON file (options below override it)")
    p.add_argument("--light", action="append", metavar="SPEC", default=[],
                   help=f"light 0, 1, ... (up to {MAX_LIGHTS}): x,y,z[:ld=r,g,b][:ls=..][:la=..][:att=a,b,c]"
                        "[:spot=sx,sy,sz][:cutoff=deg][:exponent=e][:directional][:off]")
    p.add_argument("--directional", action="store_true", help="light 0 is directional (from q)")
    for name, (option, text) in shading_options().items():
        flags = ["--" + name.replace("_", "-")] + _ALIASES.get(name, [])
        p.add_argument(*flags, dest="f_" + name, metavar=_metavar(option), default=None,
                       help=text.replace("%", "%%"))
    add_help_topic(p)
    return p


def _metavar(option: Option) -> str:
    """What the usage line shows for an option's value: its declared choices, else its kind."""
    if option.kind == "choice":
        return "{" + ",".join(map(str, option.choices)) + "}"
    if option.kind == "flag":
        return "{true,false}"
    return {"number": "N", "color": "R,G,B"}.get(option.kind, "X,Y,Z")


def _one_line(e: BaseException) -> str:
    return " ".join(str(e).split("\n")[0].split()) or type(e).__name__


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    try:
        args = build_parser().parse_args(glue_negative_values(argv))
    except SystemExit as e:      # a usage error (already printed on one line), --help or --version
        return int(e.code or 0)
    try:
        size = parse_size(args.size)
        if not (args.scale > 0 and args.scale * max(size) <= MAX_SIZE):
            raise UsageError(f"--scale: expected a positive number keeping the picture under {MAX_SIZE} px, "
                         f"got {args.scale:g}")
        if args.surface and args.file is not None:
            raise UsageError(f"--surface {args.surface} renders a built-in surface: it cannot be given with "
                             f"the file {args.file}")
        if args.level is not None and not args.surface:
            raise UsageError("--level: the tessellation level of a built-in surface: use it with --surface NAME")
        if os.path.isdir(args.output):
            raise UsageError(f"{args.output}: is a folder, not a file name")
        if args.transparent and not format_for(args.output)[1]:
            raise UsageError(f"{args.output}: JPEG cannot store transparency; use .png or .tiff")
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
        state.update(**updates)
        if args.surface:
            levels = LADDERS[args.surface][0]
            level = levels[-1] if args.level is None else args.level
            try:
                mesh = mesher(args.surface)(level)
            except ValueError as e:
                raise UsageError(f"--level {level} for --surface {args.surface}: {_one_line(e)}") from None
        else:
            mesh = load_any(args.file or str(TEAPOT))
        image = render_image(mesh, state, size, args.scale, args.transparent, fxaa=args.fxaa)
        save_image(args.output, image)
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
    return 0


if __name__ == "__main__":
    sys.exit(main())
