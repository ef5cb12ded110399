"""The layers run one way, checked over the source of every module (no imports executed).

shading_lab: meshio_course <- core <- render <- qt, web (beside each other, neither importing
the other) <- cli, ParaView's module on the core and the one render module that holds VTK's
lighting numbers without importing VTK (`render.vtk_lighting`). meshio_course inside: the layers
of MESHIO_LAYERS. The format library never imports the application, nothing imports in a cycle,
no private name crosses a package boundary, the test oracle is imported only by tests and
benchmarks, and the imports a module makes inside functions are only of the heavy dependencies
on one list (DEFERRED). Each rule is a function of a module's source, and tests at the end feed each
one a bad snippet, so that every rule can fail.
"""
from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
# source folder -> the package name it installs as
PACKAGES = {"meshio_course": ROOT / "meshio_course", "meshio_course.resources": ROOT / "resources",
            "shading_lab": ROOT / "app", "shading_lab.docs": ROOT / "docs"}
# shading_lab's layers, lowest first; a module may import its own layer and those below
LAYERS = {"docs": 0, "core": 0, "render": 1, "paraview": 1, "qt": 2, "web": 2, "cli": 3}
# the package's one import from above: `shading_lab.show()` loads the notebook front-end on first use
ROOT_MAY_DEFER = "shading_lab.web.jupyter"
# the two front-ends share a layer and never import each other
FRONT_ENDS = ("qt", "web")
# ParaView's module runs inside ParaView's Python, without this project's VTK scene: it may
# import the core, itself, and the render module that holds VTK's numbers without VTK
PARAVIEW_MAY_IMPORT = ("shading_lab.core", "shading_lab.paraview", "shading_lab.render.vtk_lighting")
# meshio_course's layers, lowest first, by the first name below meshio_course ("" is the
# package itself, its public face).  A new module or subpackage goes in the lowest layer
# that holds everything it imports; test_every_library_module_has_a_layer names one missing.
MESHIO_LAYERS = {
    # foundations: they import nothing of the library but each other
    "errors": 0, "files": 0, "jit": 0, "normals": 0, "resources": 0,
    # the mesh and its helpers (unit rows, given-normal repair)
    "mesh": 1,
    # reading and describing meshes: the course format (the `course` subpackage), the other
    # formats, reports, Bezier patches
    "course": 2, "formats": 2, "report": 2, "bezier": 2,
    # what builds on the readers
    "convert": 3, "teapot": 3, "surfaces": 3, "meshio_plugin": 3,
    # the package's public face
    "": 4,
    # the programs
    "cli": 5, "paraview": 5, "__main__": 5,
}
# what a module may import inside a function: dependencies that take a noticeable time to
# load (docs/architecture.md, "Deferred imports", names the modules that defer each)
DEFERRED = ("sympy", "pyvista", "PIL", "vtkmodules.vtkIO",
            "meshio_course.normals._kernels", "meshio_course.course.compiled", "shading_lab.render._cull_kernels",
            "shading_lab.qt.window", "shading_lab.web.launcher", "shading_lab.web.jupyter", "aiohttp",
            "concurrent.futures", "tqdm", "ctypes",
            "meshio_course.cli.commands", "meshio_course.files", "meshio_course.surfaces")


def _modules() -> dict[str, Path]:
    out = {}
    for package, folder in PACKAGES.items():
        for path in folder.rglob("*.py"):
            rel = path.relative_to(folder).with_suffix("")
            parts = [p for p in rel.parts if p != "__init__"]
            name = ".".join([package] + parts)
            if package == "meshio_course" and rel.parts[0] == "resources":
                continue
            if package == "shading_lab" and rel.parts[0] == "docs":
                continue
            out[name] = path
    return out


MODULES = _modules()


def _is_package(name: str) -> bool:
    return MODULES[name].name == "__init__.py"


def _imports(name: str, source: str | None = None):
    """(imported module, line, inside a function or class body?, only for type checking?) for
    every import in module `name` (its file's source unless `source` is given)."""
    tree = ast.parse(MODULES[name].read_text(encoding="utf-8") if source is None else source)
    base = name if name in MODULES and _is_package(name) else name.rpartition(".")[0]
    nested_nodes, typing_nodes = set(), set()
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            nested_nodes.update(id(sub) for sub in ast.walk(node) if sub is not node)
        if isinstance(node, ast.If) and ast.unparse(node.test) in ("TYPE_CHECKING", "typing.TYPE_CHECKING"):
            typing_nodes.update(id(sub) for stmt in node.body for sub in ast.walk(stmt))
    for node in ast.walk(tree):
        flags = (id(node) in nested_nodes, id(node) in typing_nodes)
        if isinstance(node, ast.Import):
            for a in node.names:
                yield (a.name, node.lineno, *flags)
        elif isinstance(node, ast.ImportFrom):
            mod = _absolute(base, node.module, node.level)
            for a in node.names:
                full = f"{mod}.{a.name}"
                yield (full if full in MODULES else mod), node.lineno, *flags


def _absolute(base: str, module: str | None, level: int) -> str:
    """The absolute module of `from <level dots><module> import ...` in package `base`."""
    if not level:
        return module or ""
    parts = base.split(".")
    parts = parts[:len(parts) - level + 1]
    return ".".join(parts + ([module] if module else []))


def _project_target(mod: str) -> str | None:
    """The project module `mod` names (a module, or the package holding a name), else None."""
    while mod:
        if mod in MODULES:
            return mod
        mod = mod.rpartition(".")[0]
    return None


def _layer(name: str) -> int | None:
    """The layer of a shading_lab module; the package itself (its version) is below them all
    and `python -m shading_lab` above them."""
    parts = name.split(".")
    if parts[0] != "shading_lab":
        return None
    if len(parts) == 1:
        return 0
    return max(LAYERS.values()) if parts[1] == "__main__" else LAYERS.get(parts[1])


def _library_layer(name: str) -> int | None:
    """The layer of a meshio_course module (MESHIO_LAYERS), None when it has none."""
    parts = name.split(".")
    if parts[0] != "meshio_course":
        return None
    return MESHIO_LAYERS.get(parts[1] if len(parts) > 1 else "")


def _package_of(name: str) -> str:
    """The package a module belongs to: itself for a package, its parent for a module file."""
    return name if name in MODULES and _is_package(name) else name.rpartition(".")[0]


def _private_crossing(importer: str, path: str) -> str | None:
    """The private part of dotted `path` (a module or a name in one) when module `importer`
    may not reach it: its first `_name` component (dunders are public) belongs to a package
    other than the importer's.  None when `path` is public or the importer's own."""
    parts = path.split(".")
    for i, part in enumerate(parts):
        if part.startswith("_") and not (part.startswith("__") and part.endswith("__")):
            owner = ".".join(parts[:i])
            if _project_target(owner) is None or _package_of(owner) == _package_of(importer):
                return None
            return ".".join(parts[:i + 1])
    return None


def _private_imports(name: str, source: str | None = None) -> list[str]:
    """Every private name module `name` imports, or reaches as `module._name`, from another
    package or subpackage of the project."""
    text = MODULES[name].read_text(encoding="utf-8") if source is None else source
    tree = ast.parse(text)
    base = _package_of(name)
    bad, aliases = [], {}
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                paths = [a.name]
                aliases[a.asname or a.name.split(".")[0]] = a.name if a.asname else a.name.split(".")[0]
                bad += [f"{name}:{node.lineno} imports {hit}" for p in paths if (hit := _private_crossing(name, p))]
        elif isinstance(node, ast.ImportFrom):
            mod = _absolute(base, node.module, node.level)
            for a in node.names:
                full = f"{mod}.{a.name}"
                if full in MODULES:
                    aliases[a.asname or a.name] = full
                if hit := _private_crossing(name, full):
                    bad.append(f"{name}:{node.lineno} imports {hit}")
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and node.value.id in aliases:
            if hit := _private_crossing(name, f"{aliases[node.value.id]}.{node.attr}"):
                bad.append(f"{name}:{node.lineno} reaches {hit}")
    return bad


def _oracle_imports(path: Path, source: str | None = None) -> list[str]:
    """Imports of the test oracle (any module named `oracle`) in the file at `path`."""
    tree = ast.parse(path.read_text(encoding="utf-8") if source is None else source)
    bad = []
    for node in ast.walk(tree):
        names = []
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            names = [f"{node.module or ''}.{a.name}" for a in node.names]
        bad += [f"{path.relative_to(ROOT) if path.is_relative_to(ROOT) else path}:{node.lineno} imports {n}"
                for n in names if "oracle" in n.strip(".").split(".")]
    return bad


def _python_files_outside_tests():
    """Every Python file of the checkout but those of tests/, benchmarks/ and hidden or build
    folders (a virtual environment among them)."""
    skip = {"tests", "benchmarks", "build", "dist", "node_modules"}
    for path in ROOT.rglob("*.py"):
        rel = path.relative_to(ROOT).parts
        if rel[0] in skip or any(p.startswith(".") or p.endswith(".egg-info") or p == "__pycache__" for p in rel):
            continue
        yield path


# -- the rules, over the project ------------------------------------------------------------------
def test_every_module_is_seen():
    assert "shading_lab.core.phong" in MODULES and "meshio_course.mesh" in MODULES
    assert "meshio_course.resources" in MODULES and len(MODULES) > 40


def test_only_the_web_front_end_imports_trame():
    bad = [(n, mod) for n in MODULES for mod, *_ in _imports(n)
           if mod.split(".")[0] in ("trame", "trame_vtk", "trame_vuetify", "trame_server", "wslink", "aiohttp")
           and not n.startswith("shading_lab.web")]
    assert bad == []


def test_only_the_paraview_modules_import_paraview():
    bad = [(n, mod) for n in MODULES for mod, *_ in _imports(n)
           if mod.split(".")[0] == "paraview" and ".paraview" not in n]
    assert bad == []


def test_the_format_library_never_imports_the_application_qt_or_rendering():
    bad = [(n, mod, line) for n in MODULES if n.startswith("meshio_course")
           for mod, line, *_ in _imports(n)
           if mod.split(".")[0] in ("shading_lab", "app", "PySide6", "pyvistaqt")
           or mod.startswith("vtkmodules.vtkRendering")]
    assert bad == []


def _downward_violations(name: str, source: str | None = None) -> list[str]:
    """The imports of shading_lab module `name` that break its layers."""
    mine = _layer(name)
    bad = []
    for mod, line, nested, _ in _imports(name, source):
        target = _project_target(mod)
        if target is None or not target.startswith("shading_lab"):
            continue
        if name == "shading_lab" and nested and target == ROOT_MAY_DEFER:
            continue
        theirs = _layer(target)
        if theirs is None or mine is None or theirs > mine:
            bad.append(f"{name}:{line} imports {target} from a higher layer")
        ours, their_part = name.split(".")[1:2], target.split(".")[1:2]
        if ours != their_part and set(ours + their_part) == set(FRONT_ENDS):
            bad.append(f"{name}:{line}: the front-ends qt and web never import each other")
        if name.startswith("shading_lab.paraview") and not target.startswith(PARAVIEW_MAY_IMPORT):
            bad.append(f"{name}:{line}: ParaView's module uses the core and render.vtk_lighting alone")
    return bad


@pytest.mark.parametrize("name", sorted(n for n in MODULES if _layer(n) is not None))
def test_layers_import_only_downwards(name):
    assert _downward_violations(name) == []


def test_every_application_module_has_a_layer():
    assert [n for n in MODULES if n.startswith("shading_lab.") and _layer(n) is None] == []


def _library_violations(name: str, source: str | None = None) -> list[str]:
    """The imports of meshio_course module `name` from a higher layer of the library."""
    mine = _library_layer(name)
    bad = []
    for mod, line, _, typing_only in _imports(name, source):
        target = _project_target(mod)
        if typing_only or target is None or not target.startswith("meshio_course"):
            continue
        theirs = _library_layer(target)
        if mine is None or theirs is None or theirs > mine:
            bad.append(f"{name}:{line} imports {target} (layer {theirs}) from layer {mine}")
    return bad


def test_every_library_module_has_a_layer():
    missing = sorted({n.split(".")[1] for n in MODULES if n.startswith("meshio_course.")
                      and _library_layer(n) is None})
    assert missing == [], f"place these in MESHIO_LAYERS: {missing}"


@pytest.mark.parametrize("name", sorted(n for n in MODULES if n.startswith("meshio_course")))
def test_the_library_layers_import_only_downwards(name):
    assert _library_violations(name) == []


@pytest.mark.parametrize("layer, forbidden", [
    ("core", ("vtkmodules", "vtk", "pyvista", "PySide6", "pyvistaqt", "numba")),
    ("render", ("PySide6", "pyvistaqt", "pyvista")),
    ("web", ("PySide6", "pyvistaqt")),
    ("paraview", ("PySide6", "pyvistaqt", "pyvista", "numba", "vtkmodules")),
    ("render.vtk_lighting", ("vtkmodules", "vtk", "pyvista", "PySide6", "pyvistaqt", "numba")),
])
def test_lower_layers_use_no_higher_technology(layer, forbidden):
    bad = [(n, mod, line) for n in MODULES if n.startswith(f"shading_lab.{layer}")
           for mod, line, *_ in _imports(n) if mod.split(".")[0] in forbidden]
    assert bad == []


def test_the_vtk_lighting_numbers_build_on_the_core_alone():
    """What ParaView's module may import of the render layer must not bring the rest along."""
    assert [m for m, *_ in _imports("shading_lab.render.vtk_lighting")
            if (t := _project_target(m)) and not t.startswith(("shading_lab.core", "meshio_course"))] == []


def test_the_display_probe_imports_no_qt():
    assert not [m for m, *_ in _imports("shading_lab.qt.display") if m.startswith("PySide6")]


@pytest.mark.parametrize("name", sorted(MODULES))
def test_no_private_name_crosses_a_package_boundary(name):
    assert _private_imports(name) == []


def test_the_oracle_is_imported_only_by_tests_and_benchmarks():
    assert not any(n.rpartition(".")[2] == "oracle" for n in MODULES)     # not in the packages
    assert [hit for path in _python_files_outside_tests() for hit in _oracle_imports(path)] == []


def test_no_import_cycles():
    graph = {n: {t for m, _, _, typing_only in _imports(n) if not typing_only
                 and (t := _project_target(m)) and t != n} for n in MODULES}
    # a package's __init__ is imported before its submodules: an edge from a submodule up to
    # its own package is that order, not a cycle, unless the package imports the submodule back;
    # imports under `if TYPE_CHECKING:` never run
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(n):
        state[n] = 1
        stack.append(n)
        for t in sorted(graph[n]):
            if state.get(t) == 1:
                cycle = stack[stack.index(t):] + [t]
                raise AssertionError("import cycle: " + " -> ".join(cycle))
            if t not in state:
                visit(t)
        stack.pop()
        state[n] = 2
    for n in sorted(graph):
        if n not in state:
            visit(n)


def test_imports_inside_functions_are_only_deferred_heavy_dependencies():
    bad = [f"{n}:{line} imports {mod}" for n in MODULES for mod, line, nested, _ in _imports(n)
           if nested and not mod.startswith(DEFERRED)]
    assert bad == []


def test_no_defensive_imports_of_the_projects_own_modules():
    bad = []
    for n, path in MODULES.items():
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Try) and any(
                    isinstance(h.type, ast.Name) and h.type.id in ("ImportError", "ModuleNotFoundError")
                    for h in node.handlers):
                bad.append(f"{n}:{node.lineno}: try/except ImportError")
            if (isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id == "hasattr"
                    and isinstance(node.args[0], ast.Name) and _project_target(node.args[0].id) is None
                    and node.args[0].id in ("N", "normals", "surfaces", "teapot", "oracle", "scene")):
                bad.append(f"{n}:{node.lineno}: hasattr on a project module")
    assert bad == []


def test_the_test_and_benchmark_trees_are_not_imported_by_the_packages():
    bad = [(n, m) for n in MODULES for m, *_ in _imports(n) if m.split(".")[0] in ("tests", "benchmarks", "tools")]
    assert bad == []


# -- each rule can fail: bad snippets ---------------------------------------------------------------
@pytest.mark.parametrize("name, source", [
    ("shading_lab.core.phong", "from ..render.scene import ShadingScene\n"),
    ("shading_lab.render.scene", "from shading_lab.qt.window import MainWindow\n"),
    ("shading_lab.paraview.state", "from ..render.scene import ShadingScene\n"),
    ("shading_lab.web.session", "from ..qt.widgets import Combo\n"),
    ("shading_lab.qt.window", "from ..web.panel import controls\n"),
])
def test_the_application_layer_rule_catches_an_upward_import(name, source):
    assert _downward_violations(name, source)


def test_paraview_may_import_the_vtk_lighting_numbers():
    assert _downward_violations("shading_lab.paraview.state", "from ..render.vtk_lighting import vtk_one_light\n") == []


@pytest.mark.parametrize("name, source", [
    ("meshio_course.mesh", "from .convert import load_any\n"),
    ("meshio_course.normals", "from meshio_course.mesh import CourseMesh\n"),
    ("meshio_course.convert", "from . import cli\n"),
    ("meshio_course.mesh", "import meshio_course\n"),
])
def test_the_library_layer_rule_catches_an_upward_import(name, source):
    assert _library_violations(name, source)


def test_the_library_layer_rule_allows_a_downward_import_and_a_typing_one():
    assert _library_violations("meshio_course.convert", "from .mesh import CourseMesh\n") == []
    assert _library_violations("meshio_course.mesh", "from typing import TYPE_CHECKING\n"
                                                     "if TYPE_CHECKING:\n    from .convert import load_any\n") == []


@pytest.mark.parametrize("name, source", [
    ("meshio_course.formats.obj", "from ..mesh import _frozen\n"),
    ("meshio_course.formats.obj", "from meshio_course.normals._kernels import face_normals\n"),
    ("meshio_course.mesh", "import meshio_course.normals._kernels as K\n"),
    ("shading_lab.qt.window", "from ..render import _vtk\n"),
    ("shading_lab.qt.window", "from ..render.scene import _MATERIAL_FIELDS\n"),
    ("shading_lab.qt.window", "import shading_lab.render.scene as s\nx = s._GEOMETRY_FIELDS\n"),
    ("shading_lab.cli.render", "from meshio_course.course import tokens\nx = tokens._HIDDEN\n"),
])
def test_the_private_name_rule_catches_a_crossing(name, source):
    assert _private_imports(name, source)


@pytest.mark.parametrize("name, source", [
    ("meshio_course.normals", "from . import _kernels\n"),
    ("shading_lab.render.scene", "from ._vtk import vtk_matrix\n"),
    ("shading_lab.cli.paraview", "from .render import _parse_size\n"),
    ("shading_lab.qt.help", "from .. import __version__\n"),
])
def test_the_private_name_rule_allows_a_packages_own(name, source):
    assert _private_imports(name, source) == []


@pytest.mark.parametrize("source", ["from tests import oracle\n", "import tests.oracle\n",
                                    "from tests.oracle import probe\n", "from ..oracle import probe\n",
                                    "from shading_lab import oracle\n"])
def test_the_oracle_rule_catches_an_import(source):
    assert _oracle_imports(ROOT / "app" / "qt" / "window.py", source)


def test_the_oracle_rule_sees_the_packages_and_tools():
    files = {p.relative_to(ROOT).parts[0] for p in _python_files_outside_tests()}
    assert {"app", "meshio_course"} <= files and not files & {"tests", "benchmarks"}
