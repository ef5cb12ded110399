"""The expression strings exact surfaces are written in, and the surfaces' errors: `parse_expression`
(numbers, operators, the variables and a fixed set of functions, into sympy; nothing else is
evaluated), `split_components` ("X, Y, Z" at top-level commas), `lambdify` (sympy expressions
into one NumPy function), `SurfaceError` and `NoNormalError`.  sympy loads on first use."""
from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

__all__ = ["SurfaceError", "NoNormalError", "sympy", "parse_expression", "split_components",
           "lambdify", "fmt"]


def sympy() -> Any:
    """sympy, imported on first use (it is slow to load)."""
    import sympy
    return sympy


class SurfaceError(ValueError):
    """A surface expression that cannot be used (one-line message)."""


class NoNormalError(ValueError):
    """The surface has no normal at the requested point (one-line message)."""


FUNCTIONS = ("sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh",
          "exp", "log", "sqrt", "Abs", "abs", "pi", "E", "cbrt")
_TOKEN = re.compile(r"\s*(?:(\d+\.?\d*(?:[eE][+-]?\d+)?|\.\d+(?:[eE][+-]?\d+)?)|([A-Za-z_]\w*)|"
                    r"(\*\*|[-+*/^(),]))")


def parse_expression(text: str, variables: tuple[str, ...], what: str) -> tuple[Any, list[Any]]:
    """Parse one expression string into sympy, allowing only numbers, operators,
    the variables and a fixed set of functions (no attribute access, no eval of names)."""
    sp = sympy()
    from sympy.parsing.sympy_parser import convert_xor, parse_expr, standard_transformations
    if not isinstance(text, str) or not text.strip():
        raise SurfaceError(f"empty {what} expression")
    pos = 0
    s = text.strip()
    while pos < len(s):
        mt = _TOKEN.match(s, pos)
        if not mt or mt.end() == pos:
            raise SurfaceError(f"bad {what} expression {text!r}: unexpected character "
                               f"{s[pos]!r} at column {pos + 1}")
        name = mt.group(2)
        if name and name not in variables and name not in FUNCTIONS:
            allowed = ", ".join(variables)
            raise SurfaceError(f"bad {what} expression {text!r}: unknown name {name!r} "
                               f"(variables are {allowed})")
        pos = mt.end()
    depth = 0
    for ch in s:
        depth += (ch == "(") - (ch == ")")
        if depth < 0:
            break
    if depth:
        raise SurfaceError(f"bad {what} expression {text!r}: unbalanced parentheses")
    local = {v: sp.Symbol(v, real=True) for v in variables}
    local.update({"abs": sp.Abs, "Abs": sp.Abs, "cbrt": sp.cbrt, "E": sp.E, "pi": sp.pi})
    for fn in FUNCTIONS:
        local.setdefault(fn, getattr(sp, fn, None))
    names = {"Integer": sp.Integer, "Float": sp.Float, "Rational": sp.Rational, "Symbol": sp.Symbol}
    try:
        # first unevaluated, so that a tower of powers (9**9**9**9) is refused before sympy
        # computes its integer, which would run for ever
        _check_powers(parse_expr(s, local_dict=local, global_dict={**names, "Add": sp.Add, "Mul": sp.Mul,
                                                                     "Pow": sp.Pow},
                                 transformations=standard_transformations + (convert_xor,), evaluate=False),
                      text, what)
        expr = parse_expr(s, local_dict=local, global_dict=dict(names),
                          transformations=standard_transformations + (convert_xor,),
                          evaluate=True)
    except SurfaceError:
        raise
    except Exception as exc:  # sympy raises SyntaxError, TypeError, TokenError, ...
        msg = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        msg = re.sub(r"\s*\(<string>, line \d+\)", "", msg)
        raise SurfaceError(f"bad {what} expression {text!r}: {msg}") from None
    if isinstance(expr, tuple):
        raise SurfaceError(f"bad {what} expression {text!r}: expected one expression, "
                           f"found {len(expr)}")
    if not isinstance(expr, sp.Expr):
        raise SurfaceError(f"bad {what} expression {text!r}: not a numeric expression")
    return expr, [local[v] for v in variables]


MAX_EXPONENT = 1000     # the largest exponent of a constant raised to a constant power


def _check_powers(expr: Any, text: str, what: str) -> None:
    """SurfaceError for a constant raised to a constant above MAX_EXPONENT in size (checked
    innermost first, so that no exponent is computed before its own powers passed)."""
    sp = sympy()
    for node in sp.postorder_traversal(expr):
        if isinstance(node, sp.Pow) and not node.exp.free_symbols and not node.base.free_symbols:
            try:
                size = abs(complex(node.exp.evalf(15)))
            except (TypeError, ValueError, OverflowError):
                size = float("inf")
            if not size <= MAX_EXPONENT:
                raise SurfaceError(f"bad {what} expression {text!r}: a constant raised to a power above "
                                   f"{MAX_EXPONENT}")


def split_components(text: str) -> list[str]:
    """Split "X, Y, Z" at top-level commas."""
    parts: list[str] = []
    cur: list[str] = []
    depth = 0
    for ch in text:
        if ch == "(":
            depth += 1
        elif ch == ")":
            depth -= 1
        if ch == "," and depth == 0:
            parts.append("".join(cur))
            cur = []
        else:
            cur.append(ch)
    parts.append("".join(cur))
    return parts


def lambdify(syms: Sequence[Any], exprs: Sequence[Any]) -> Callable[..., np.ndarray]:
    """One NumPy function (..., len(exprs)) of the sympy expressions `exprs` in `syms`."""
    fns = [sympy().lambdify(syms, e, modules="numpy") for e in exprs]

    def call(*args):
        args = np.broadcast_arrays(*[np.asarray(a, dtype=np.float64) for a in args])
        try:
            with np.errstate(all="ignore"):
                out = [np.broadcast_to(np.asarray(fn(*args), dtype=np.float64), args[0].shape)
                       for fn in fns]
        except OverflowError:          # an integer of the expression beyond any float
            raise SurfaceError("a number of the expression is too large for a float (about 1.8e308 at most)") from None
        return np.stack(out, axis=-1)
    return call


def fmt(p: ArrayLike) -> str:
    """A point or a pair as "(a, b, c)", six significant digits."""
    return "(" + ", ".join(f"{float(c):.6g}" for c in np.ravel(p)) + ")"
