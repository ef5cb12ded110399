"""The body of an ASCII PLY: its numbers read by the shared text tokenizer, then cut into the
elements the header announced (`read_body`), every record's list lengths and indices checked,
each error at the line and column of the number it names.
"""
from __future__ import annotations

import numpy as np

from ..course.tokens import line_col
from ..errors import PlyError
from ._common import fail
from ._text import TokenError, integers, take, token_offset

__all__ = ["read_body"]


def read_body(path: str, data: bytes, elements: list, pos: int) -> tuple[dict, dict]:
    """{element name: {property: array}} from the body's numbers, checked against the header."""
    guess = sum(e.count * sum(1 if len(p) == 2 else 4 for p in e.props) for e in elements)
    try:
        values, count, _ = take(data, pos, cap=guess + 1)
        if count > guess + 1:
            values, count, _ = take(data, pos, cap=count)
    except TokenError as t:
        raise fail(PlyError, path, "PLY: expected a number", data, t.offset, "number") from None
    tables: dict = {}
    places: dict = {}
    k = 0
    for e in elements:
        table, after, first = _ascii_element(path, data, pos, values, count, e, k)
        tables.setdefault(e.name, table)
        places.setdefault(e.name, lambda r, a=k, f=first: line_col(data, token_offset(data, pos, a + f(r))))
        k = after
    if k < count:
        at = token_offset(data, pos, k)
        raise fail(PlyError, path, f"PLY: extra data after the last element ('{elements[-1].name}'): the elements "
                         f"take {k} numbers, the file has {count}", data, at, "count")
    return tables, places


def _short(path, data, e, count):
    line, _ = line_col(data, len(data))
    return PlyError(path, line, None, f"truncated PLY: element '{e.name}' ({e.count} records) "
                                               f"needs more numbers than the {count} the file has", "count")


def _ascii_element(path, data, pos, values, count, e, k):
    if e.scalar_only():
        width = len(e.props)
        need = e.count * width
        if k + need > count:
            raise _short(path, data, e, count)
        rec = values[k:k + need].reshape(e.count, width)
        return ({name: rec[:, i] for i, (name, _) in enumerate(e.props)}, k + need,
                lambda r: r * width)
    layout = _first_layout(values, count, e, k)
    if layout is not None:
        stride = sum(c or 1 for c in layout)
        rec = values[k:k + stride * e.count].reshape(e.count, stride)
        col, same = 0, True
        for c in layout:
            if c:
                same = same and bool((rec[:, col] == c - 1).all())
            col += c or 1
        if same:
            return (_ascii_uniform(path, data, pos, e, rec, layout, k), k + stride * e.count,
                    lambda r: r * stride)
    return _ascii_walk(path, data, pos, values, count, e, k)


def _first_layout(values, count, e, k):
    """Per property of the first record: 0 for a scalar, 1 + length for a list; None when the
    element cannot be one view (no records, a bad length, too few numbers)."""
    layout, at = [], k
    for p in e.props:
        if at >= count:
            return None
        if len(p) == 2:
            layout.append(0)
            at += 1
            continue
        c = values[at]
        if not (c >= 0 and c == np.floor(c)) or at + 1 + c > count:
            return None
        layout.append(1 + int(c))
        at += 1 + int(c)
    stride = at - k
    if not e.count or k + stride * e.count > count:
        return None
    return layout


def _ascii_uniform(path, data, pos, e, rec, layout, k):
    out, col = {}, 0
    for p, c in zip(e.props, layout):
        if c:
            block = rec[:, col + 1:col + c]
            rows = max(1, (1 << 20) // max(c - 1, 1))          # a block of rows at a time
            for r0 in range(0, e.count, rows):
                part = block[r0:r0 + rows].reshape(-1)
                def where(q, r0=r0, c=c, col=col):
                    return k + (r0 + q // (c - 1)) * rec.shape[1] + col + 1 + q % (c - 1)
                _check_integers(path, data, pos, e, p, part, where)
            out[p[0]] = (block.astype(np.int64).reshape(-1), np.arange(e.count + 1, dtype=np.int64) * (c - 1))
            col += c
        else:
            out[p[0]] = rec[:, col]
            col += 1
    return out


def _check_integers(path, data, pos, e, p, items, token_of):
    bad = integers(items)
    if bad >= 0:
        raise fail(PlyError, path, f"PLY: element '{e.name}': list '{p[0]}' holds '{items[bad]:g}': expected "
                         "an integer", data, token_offset(data, pos, token_of(bad)))


def _ascii_walk(path, data, pos, values, count, e, k):
    """Records of mixed list lengths, one at a time, each length checked before it is used."""
    if k + e.count * len(e.props) > count:
        raise _short(path, data, e, count)
    starts = [np.empty(e.count, np.int64) if len(p) == 3 else None for p in e.props]
    lengths = [np.empty(e.count, np.int64) if len(p) == 3 else None for p in e.props]
    scalars = [np.empty(e.count) if len(p) == 2 else None for p in e.props]
    record = np.empty(e.count, np.int64)
    j = k
    for r in range(e.count):
        record[r] = j - k
        for i, p in enumerate(e.props):
            if j >= count:
                raise _short(path, data, e, count)
            v = values.item(j)
            if len(p) == 2:
                scalars[i][r] = v
                j += 1
                continue
            if not (v >= 0 and v == int(v)):
                raise fail(PlyError, path, f"PLY: record {r} of element '{e.name}': list '{p[0]}' has length "
                                 f"'{v:g}': expected a non-negative integer", data,
                           token_offset(data, pos, j))
            c = int(v)
            if j + 1 + c > count:
                raise _short(path, data, e, count)
            starts[i][r], lengths[i][r] = j + 1, c
            j += 1 + c
    out = {}
    for i, p in enumerate(e.props):
        if len(p) == 2:
            out[p[0]] = scalars[i]
            continue
        offsets = np.zeros(e.count + 1, np.int64)
        np.cumsum(lengths[i], out=offsets[1:])
        idx = np.repeat(starts[i] - offsets[:-1], lengths[i]) + np.arange(int(offsets[-1]))
        items = values[idx]
        _check_integers(path, data, pos, e, p, items, lambda q, idx=idx: int(idx[q]))
        out[p[0]] = (items, offsets)
    return out, j, lambda r: int(record[r])
