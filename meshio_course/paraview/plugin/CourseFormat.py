"""ParaView plugin: Shading Lab's course mesh format as a reader (CourseMeshReader).

Load this file with Tools > Manage Plugins > Load New..., with `LoadPlugin(path, ns=globals())`
in pvpython or pvbatch (`remote=True`, the default, loads it on pvserver too), or put its
folder on PV_PLUGIN_PATH.  The reader is `meshio_course.paraview.algorithm.CourseReader`:
the points, normals and faces `meshio_course.read` gives, in pieces under MPI.

ParaView's Python is its own (Debian's python3 with Debian's NumPy, say), not the one
Shading Lab was installed into: this file makes the package it belongs to importable there,
and nothing else of that installation (its NumPy, numba or Qt would be other builds of
libraries ParaView has loaded), by a finder for the one name `meshio_course` in the folder
that holds this package, appended after ParaView's own finders.  That has to happen before
`meshio_course` is imported, hence the imports below the finder.  Without numba there, the
reader runs its NumPy tokenizer and NumPy normals.
"""
import importlib.abc
import importlib.machinery
import importlib.util
import sys
from pathlib import Path
from typing import Any


class OnlyThese(importlib.abc.MetaPathFinder):
    """Finds the named top-level packages in the given folders, and nothing else."""

    def __init__(self) -> None:
        self.packages: dict[str, Path] = {}

    def add(self, name: str, folder: str | Path) -> None:
        self.packages[name] = Path(folder)

    def find_spec(self, name: str, path: object = None,
                  target: object = None) -> importlib.machinery.ModuleSpec | None:
        folder = self.packages.get(name)
        if folder is None:
            return None
        return importlib.util.spec_from_file_location(name, folder / "__init__.py",
                                                      submodule_search_locations=[str(folder)])


def expose(name: str, folder: str | Path) -> None:
    """Make the package `name` in `folder` importable, after every other finder."""
    # by the class's name: ParaView may run this file again, which makes a new class
    finder: Any = next((f for f in sys.meta_path if type(f).__name__ == "OnlyThese"), None)
    if finder is None:
        finder = OnlyThese()
        sys.meta_path.append(finder)
    finder.add(name, folder)


expose("meshio_course", Path(__file__).resolve().parents[2])

from paraview.util.vtkAlgorithm import smdomain, smhint, smproperty, smproxy  # noqa: E402

from meshio_course import __version__  # noqa: E402
from meshio_course.paraview.algorithm import EXTENSIONS, CourseReader  # noqa: E402

paraview_plugin_name = "CourseFormat"
paraview_plugin_version = __version__


@smproxy.reader(name="CourseMeshReader", label="Course Mesh Reader",
                extensions=list(EXTENSIONS), file_description="Course mesh files", support_reload=False)
class CourseMeshReader(CourseReader):
    """The course-format reader as a ParaView proxy: FileName and IndexBase."""

    @smproperty.stringvector(name="FileName", panel_visibility="never")
    @smdomain.filelist()
    @smhint.filechooser(extensions=list(EXTENSIONS), file_description="Course mesh files")
    def SetFileName(self, name: str) -> None:
        CourseReader.SetFileName(self, name)

    @smproperty.intvector(name="IndexBase", default_values=-1)
    @smdomain.xml('<EnumerationDomain name="enum"><Entry value="-1" text="Detect"/>'
                  '<Entry value="0" text="0-based"/><Entry value="1" text="1-based"/></EnumerationDomain>')
    def SetIndexBase(self, base: int) -> None:
        CourseReader.SetIndexBase(self, base)
