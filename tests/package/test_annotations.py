"""Every public function of the two packages says its types: each parameter and the return.

Public: a module-level function or a method of a module-level class whose names do not start
with `_` (dunder methods other than `__init__` are left out, as are nested functions), in a
module whose own name does not start with `_`. Read from the source, nothing imported.
"""
from __future__ import annotations

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
FOLDERS = {"meshio_course": ROOT / "meshio_course", "shading_lab": ROOT / "app"}


def _public_functions(tree: ast.Module):
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) and not node.name.startswith("_"):
            yield node.name, node, False
        elif isinstance(node, ast.ClassDef) and not node.name.startswith("_"):
            for item in node.body:
                if isinstance(item, (ast.FunctionDef, ast.AsyncFunctionDef)) and (
                        not item.name.startswith("_") or item.name == "__init__"):
                    yield f"{node.name}.{item.name}", item, True


def missing_annotations(source: str) -> list[str]:
    """The public functions of `source` that leave a parameter or the return unannotated."""
    out = []
    for name, fn, method in _public_functions(ast.parse(source)):
        args = fn.args.posonlyargs + fn.args.args + fn.args.kwonlyargs
        if method and args and args[0].arg in ("self", "cls"):
            args = args[1:]
        args += [a for a in (fn.args.vararg, fn.args.kwarg) if a is not None]
        bare = [a.arg for a in args if a.annotation is None]
        if fn.returns is None and fn.name != "__init__":
            bare.append("return")
        if bare:
            out.append(f"{name}({', '.join(bare)})")
    return out


def _sources():
    for package, folder in FOLDERS.items():
        for path in sorted(folder.rglob("*.py")):
            if any(part.startswith("_") and part != "__init__.py" for part in path.relative_to(folder).parts):
                continue
            yield f"{package}/{path.relative_to(folder)}", path.read_text(encoding="utf-8")


def test_the_check_finds_a_missing_annotation():
    src = "def f(a, b: int) -> int: ...\nclass C:\n    def m(self, x: int): ...\n    def _p(self, y): ...\n"
    assert missing_annotations(src) == ["f(a)", "C.m(return)"]


def test_every_public_function_is_annotated():
    bare = {name: found for name, src in _sources() if (found := missing_annotations(src))}
    assert not bare, "\n".join(f"{n}: {', '.join(f)}" for n, f in bare.items())
