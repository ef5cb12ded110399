"""Two operations the compiled normals need that numba does not write by itself, as numba
intrinsics (its documented extension API, LLVM IR): `_add`, a vertex's four sums updated as one
four-wide vector operation, and `_prefetch` / `_prefetch_write`, LLVM's cache hint for a row a
loop will need.  Why each pays is measured in docs/normals.md."""
from __future__ import annotations

from collections.abc import Callable
from typing import Any, cast

from llvmlite import ir
from numba import types
from numba.core import cgutils
from numba.extending import intrinsic


def _row(context: Any, builder: Any, sig: Any, args: Any) -> Any:
    """The address of row args[1] (an integer of any type) of the 2-d array args[0]."""
    aryty = sig.args[0]
    ary = context.make_array(aryty)(context, builder, args[0])
    row = context.cast(builder, args[1], sig.args[1], types.intp)
    return cgutils.get_item_pointer(context, builder, aryty, ary, [row, context.get_constant(types.intp, 0)],
                                    wraparound=False)


@intrinsic
def _add_row(typingctx: Any, acc: Any, v: Any, w: Any, cx: Any, cy: Any, cz: Any,
         cn: Any) -> tuple[Any, Callable[..., Any]]:
    """acc[v] += w * (cx, cy, cz, cn) for a C-ordered (n, 4) float64 `acc`, as one four-wide
    load, multiply, add and store: LLVM leaves the four scalar updates apart (measured: the
    fourth column then costs as much as the other three save; docs/normals.md).  The multiply
    and add may fuse, as `fastmath={"contract"}` lets the scalar code: the same bits."""
    if not (isinstance(acc, types.Array) and acc.ndim == 2 and acc.layout == "C"
            and acc.dtype == types.float64):
        raise TypeError("_add needs a C-ordered 2-d float64 array of four columns")

    def codegen(context: Any, builder: Any, sig: Any, args: Any) -> Any:
        row = _row(context, builder, sig, args)
        f64 = ir.DoubleType()
        vec = ir.VectorType(f64, 4)
        ptr = builder.bitcast(row, vec.as_pointer())
        terms = ir.Constant(vec, ir.Undefined)
        for c, x in enumerate(args[3:]):
            terms = builder.insert_element(terms, context.cast(builder, x, sig.args[3 + c], types.float64),
                                           ir.Constant(ir.IntType(32), c))
        wide = ir.Constant(vec, ir.Undefined)
        wv = context.cast(builder, args[2], sig.args[2], types.float64)
        for c in range(4):
            wide = builder.insert_element(wide, wv, ir.Constant(ir.IntType(32), c))
        product = builder.fmul(wide, terms, flags=("contract",))
        builder.store(builder.fadd(builder.load(ptr, align=8), product, flags=("contract",)), ptr, align=8)
        return context.get_dummy_value()
    return types.void(acc, v, w, cx, cy, cz, cn), codegen


# called as _add(acc, v, w, cx, cy, cz, cn): numba supplies the typing context itself
_add = cast(Callable[..., None], _add_row)


def _prefetcher(write: bool) -> Callable[..., Any]:
    """An intrinsic that asks the cache for row `row` of the 2-d array `arr`, to be read or (with
    `write`) updated: LLVM's prefetch, a hint, which never faults, whatever the row."""
    @intrinsic
    def prefetch(typingctx: Any, arr: Any, row: Any) -> tuple[Any, Callable[..., Any]]:
        def codegen(context: Any, builder: Any, sig: Any, args: Any) -> Any:
            ptr = _row(context, builder, sig, args)
            i8p = ir.IntType(8).as_pointer()
            i32 = ir.IntType(32)
            fnty = ir.FunctionType(ir.VoidType(), [i8p, i32, i32, i32])
            fn = builder.module.declare_intrinsic("llvm.prefetch", [i8p], fnty)
            # (address, read 0 / write 1, locality 3: keep in every level, data cache)
            builder.call(fn, [builder.bitcast(ptr, i8p), ir.Constant(i32, int(write)),
                              ir.Constant(i32, 3), ir.Constant(i32, 1)])
            return context.get_dummy_value()
        return types.void(arr, row), codegen
    return prefetch


_prefetch = _prefetcher(False)
_prefetch_write = _prefetcher(True)
