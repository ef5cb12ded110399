"""pvbatch script: render a mesh under a shading state with ParaView's own properties.

    pvbatch pvrender.py FILE -o out.png [--state state.json] [--size 800x600]
    mpiexec -n 4 pvbatch pvrender.py FILE -o out.png ...    (each rank reads and draws a piece)

`shading-lab paraview` builds and runs this command line.  A FILE in the course format is read
by the course reader plugin (in pieces under MPI), any other by ParaView's own readers after
the project's reader of its format has checked it (ParaView's crash on some broken files); the
state is `ShadingState.load`'s JSON (default: the defaults) and `state.apply_state` applies
it.  What ParaView cannot express of it is one warning on stderr; bad input is one line on
stderr and exit status 2; the picture is written atomically.

Run by pvbatch as a file, never imported: it loads the plugin (through its loader, which
also works on ParaView 5.11.0 with Python 3.11), which makes `meshio_course` importable in
ParaView's Python, makes `shading_lab` importable the same way, and only then imports
either, hence the imports below that.
"""
import errno
import runpy
import sys
from pathlib import Path

from paraview import servermanager, simple

HERE = Path(__file__).resolve().parent
runpy.run_path(str(HERE.parents[1] / "meshio_course" / "paraview" / "loader.py"))
sys.modules["CourseFormat"].expose("shading_lab", HERE.parent)

from meshio_course import MeshFileError  # noqa: E402
from meshio_course.cli.args import OneLineParser  # noqa: E402
from meshio_course.convert import load_any, sniff  # noqa: E402
from meshio_course.files import atomic_path  # noqa: E402
from shading_lab.core.picture_size import picture_size  # noqa: E402
from shading_lab.core.state import ShadingState, ShadingStateError  # noqa: E402
from shading_lab.paraview.state import apply_state  # noqa: E402

NAME = "shading-lab paraview"


class _Bad(Exception):
    """Bad input: one line."""


def _size(text):
    try:
        return picture_size(text)
    except ValueError as exc:
        raise _Bad(str(exc)) from None


def _source(path):
    """The reader of `path`: the course reader for the course format, else ParaView's, once the
    project's own reader of that format has checked the file (ParaView's crash on some broken
    files, a PLY cut short among them: a MeshFileError says what is wrong in one line)."""
    if sniff(path) == "course":
        source = simple.CourseMeshReader(FileName=path)
    else:
        load_any(path)
        source = simple.OpenDataFile(path)
        if source is None:
            raise _Bad(f"{path}: ParaView has no reader for this file")
    source.UpdatePipeline()
    if source.GetDataInformation().GetNumberOfPoints() == 0:
        raise _Bad(f"{path}: nothing to draw (the reader's message is above)")
    return source


def _save_png(view, size, path):
    """The view's picture at `size` (w, h) written as PNG to `path`, whatever its name.

    ParaView's SaveScreenshot picks the format by the name's extension, and `atomic_path`'s
    file may have none (an unnamed file, /proc/self/fd/N): the picture is taken by the same
    screenshot proxy (the composited picture, under MPI) and written by its PNG format's own
    writer (a vtkPNGWriter), given the path.
    """
    controller = servermanager.ParaViewPipelineController()
    options = servermanager.misc.SaveScreenshot()
    controller.PreInitializeProxy(options)
    options.View = view
    options.UpdateDefaultsAndVisibilities("picture.png")
    controller.PostInitializeProxy(options)
    options.ImageResolution = list(size)
    options.TransparentBackground = 0
    writer = options.Format.GetClientSideObject()
    writer.SetInputData(options.SMProxy.CaptureImage())
    writer.SetFileName(str(path))
    writer.Write()
    if writer.GetErrorCode():
        raise OSError(errno.EIO, f"cannot write the picture (VTK's error code {writer.GetErrorCode()})")


def main(argv: list[str]) -> int:
    p = OneLineParser(prog="pvrender.py", error_name=NAME,
                      description="Render a mesh under a shading state with ParaView (pvbatch).")
    p.add_argument("file", metavar="FILE", help="mesh: the course format, or any format ParaView reads")
    p.add_argument("-o", "--output", required=True, help="picture to write (.png)")
    p.add_argument("--state", help="a shading state JSON file (default: the default state)")
    p.add_argument("--size", default="800x600", help="WIDTHxHEIGHT in pixels (default 800x600)")
    args = p.parse_args(argv)
    try:
        if not args.output.lower().endswith(".png"):
            raise _Bad(f"{args.output}: expected a .png picture")
        size = _size(args.size)
        state = ShadingState.load(args.state) if args.state else ShadingState()
        source = _source(args.file)
        view = simple.CreateRenderView()
        warning = apply_state(state, source, view, size)
        simple.Render(view)
        with atomic_path(args.output, ".png") as tmp:
            _save_png(view, size, tmp)
    except (_Bad, ShadingStateError, MeshFileError) as e:
        print(f"{NAME}: error: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        print(f"{NAME}: error: {e.filename + ': ' if e.filename else ''}{e.strerror or e}", file=sys.stderr)
        return 2
    if warning:
        print(f"{NAME}: warning: {warning}", file=sys.stderr)
    return 0


status = main(sys.argv[1:])
if status:                      # only then: sys.exit with a render window still open upsets X
    for old in simple.GetViews():
        simple.Delete(old)
    sys.exit(status)
