"""The package list, found rather than kept by hand (everything else is in pyproject.toml).

The application's folder `app/` installs as `shading_lab`, and the bundled data (`resources/`)
and the pages (`docs/`) install as packages of their own (pyproject's package-dir), which
setuptools' `packages.find` cannot rename: the packages are found here, under the folders they
come from, and named as they install.  A folder with no `__init__.py` is found too (the ParaView
plugin's folder, `meshio_course/paraview/plugin`, whose one file ParaView loads).
"""
from setuptools import find_namespace_packages, setup


def _found(folder: str, name: str) -> list[str]:
    """The packages under `folder` (itself included), named as they install under `name`."""
    found = find_namespace_packages(where=".", include=[folder, f"{folder}.*"], exclude=["*__pycache__*"])
    return [name + package[len(folder):] for package in found]


setup(packages=[*_found("meshio_course", "meshio_course"), "meshio_course.resources",
                *_found("app", "shading_lab"), "shading_lab.docs"])
