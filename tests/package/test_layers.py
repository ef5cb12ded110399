"""The layers run one way, checked over the source of every module (no imports executed).

meshio_course <- core <- render <- qt <- cli, the oracle and ParaView's module on the core
alone; the format library never imports the application, nothing imports in a cycle, and
the imports a module makes inside functions are only of the heavy dependencies it says it
defers.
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
LAYERS = {"docs": 0, "core": 0, "render": 1, "paraview": 1, "qt": 2, "cli": 3}
# what a module may import inside a function: dependencies that take a noticeable time to
# load and that the module's docstring says it loads on first use
DEFERRED = ("numba", "sympy", "pyvista", "PIL", "PySide6", "vtkmodules.vtkIO", "vtkmodules.vtkCommonCore",
            "meshio_course.normals._kernels", "meshio_course._scan", "shading_lab.render._cull_kernels",
            "shading_lab.qt.window", "concurrent.futures")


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


def _imports(name: str):
    """(imported module, line, inside a function or class body?) for every import in `name`."""
    tree = ast.parse(MODULES[name].read_text(encoding="utf-8"))
    base = name if _is_package(name) else name.rpartition(".")[0]
    nested_nodes = set()
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            for sub in ast.walk(node):
                if sub is not node:
                    nested_nodes.add(id(sub))
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                yield a.name, node.lineno, id(node) in nested_nodes
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                parts = base.split(".")
                parts = parts[:len(parts) - node.level + 1]
                mod = ".".join(parts + ([node.module] if node.module else []))
            else:
                mod = node.module
            for a in node.names:
                full = f"{mod}.{a.name}"
                yield (full if full in MODULES else mod), node.lineno, id(node) in nested_nodes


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


def test_every_module_is_seen():
    assert "shading_lab.core.phong" in MODULES and "meshio_course.format" in MODULES
    assert "meshio_course.resources" in MODULES and len(MODULES) > 40


def test_only_the_paraview_modules_import_paraview():
    bad = [(n, mod) for n in MODULES for mod, _, _ in _imports(n)
           if mod.split(".")[0] == "paraview" and ".paraview" not in n]
    assert bad == []


def test_the_format_library_never_imports_the_application_qt_or_rendering():
    bad = [(n, mod, line) for n in MODULES if n.startswith("meshio_course")
           for mod, line, _ in _imports(n)
           if mod.split(".")[0] in ("shading_lab", "app", "PySide6", "pyvistaqt")
           or mod.startswith("vtkmodules.vtkRendering")]
    assert bad == []


@pytest.mark.parametrize("name", sorted(n for n in MODULES if _layer(n) is not None))
def test_layers_import_only_downwards(name):
    mine = _layer(name)
    for mod, line, _ in _imports(name):
        target = _project_target(mod)
        if target is None or not target.startswith("shading_lab"):
            continue
        theirs = _layer(target)
        assert theirs is not None and theirs <= mine, f"{name}:{line} imports {target} from a higher layer"
        if name.startswith("shading_lab.render"):
            assert not target.startswith("shading_lab.oracle"), f"{name}:{line}: the scene must not use the oracle"
        if name.startswith("shading_lab.oracle"):
            assert target.startswith("shading_lab.core"), f"{name}:{line}: the oracle uses the core alone"
        if name.startswith("shading_lab.paraview"):
            assert target.startswith(("shading_lab.core", "shading_lab.paraview", "shading_lab.render.vtk_lighting")), \
                f"{name}:{line}: ParaView's module uses the core alone"


@pytest.mark.parametrize("layer, forbidden", [
    ("core", ("vtkmodules", "vtk", "pyvista", "PySide6", "pyvistaqt", "numba")),
    ("render", ("PySide6", "pyvistaqt", "pyvista")),
    ("paraview", ("PySide6", "pyvistaqt", "pyvista", "numba", "vtkmodules")),
])
def test_lower_layers_use_no_higher_technology(layer, forbidden):
    bad = [(n, mod, line) for n in MODULES if n.startswith(f"shading_lab.{layer}")
           for mod, line, _ in _imports(n) if mod.split(".")[0] in forbidden]
    assert bad == []


def test_the_display_probe_imports_no_qt():
    assert not [m for m, _, _ in _imports("shading_lab.qt.display") if m.startswith("PySide6")]


def test_no_import_cycles():
    graph = {n: {t for m, _, _ in _imports(n) if (t := _project_target(m)) and t != n} for n in MODULES}
    # a package's __init__ is imported before its submodules: an edge from a submodule up to
    # its own package is that order, not a cycle, unless the package imports the submodule back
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
    bad = [f"{n}:{line} imports {mod}" for n in MODULES for mod, line, nested in _imports(n)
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
    bad = [(n, m) for n in MODULES for m, _, _ in _imports(n) if m.split(".")[0] in ("tests", "benchmarks", "tools")]
    assert bad == []
