"""Wavefront OBJ (`v`, `vn`, `vt`, `f` lines), read and checked: every index in range, every number a number.

`v x y z [w]` (or `v x y z r g b`, vertex colours) gives a point, `vn` a normal, `vt` a
texture coordinate (counted, so that `f` lines may name one), `f` a polygon of corners `v`,
`v/vt`, `v/vt/vn` or `v//vn` with 1-based indices (negative ones count back from the line),
fanned into triangles.  Indices must be integers that name an existing line of their kind.
When every corner names a normal, a point whose corners all name the same normal takes it;
a point whose corners name different normals is split into one point per normal.  Lines,
points, groups, materials and the other statements of the format are read past; `#` starts a
comment; a line ending in a backslash continues on the next.
"""
from __future__ import annotations

import re

import numpy as np

from ..errors import ObjError
from ..mesh import CourseMesh
from ._common import finish, polygons
from ._text import TokenError, take

__all__ = ["read"]

_IGNORED = {b"o", b"g", b"s", b"l", b"p", b"mtllib", b"usemtl", b"vp", b"cstype", b"deg", b"bmat",
            b"step", b"curv", b"curv2", b"surf", b"parm", b"trim", b"hole", b"scrv", b"sp", b"end",
            b"con", b"mg", b"bevel", b"c_interp", b"d_interp", b"lod", b"shadow_obj", b"trace_obj",
            b"ctech", b"stech", b"maplib", b"usemap", b"call", b"csh"}
_NOT_INDEX = np.ones(256, bool)           # bytes that cannot be in a corner or between corners
_NOT_INDEX[list(b"0123456789+-/ \t\n\v\f\r")] = False
_INDEX = re.compile(rb"[+-]?[0-9]+")
_HUGE = 2 ** 53          # indices beyond this are out of range anyway: kept at this size


_KINDS = (b"v", b"vn", b"vt", b"f")
_SPACE = np.zeros(256, bool)
_SPACE[[9, 10, 11, 12, 13, 32]] = True


class _Lines:
    """The statements of an OBJ file, by kind: `text[k]` the bodies of the `k` lines, one per
    line; `lines[k]` their line numbers; `counts[k]` the words on each; `before` the v, vt and
    vn lines that come before each f line.  Sorted by the first bytes of every line in NumPy;
    a file with statements NumPy cannot sort so (indented, continued, commented at the end)
    is read line by line."""

    def __init__(self, path: str, data: bytes):
        sorted_ = _sort_lines(path, data)
        if sorted_ is None:
            sorted_ = _walk_lines(path, data)
        self.text, self.lines, self.before = sorted_
        self.counts = {k: _words_per_line(self.text[k], len(self.lines[k])) for k in _KINDS}


def _word_starts(b: np.ndarray) -> np.ndarray:
    """Offsets of the first byte of every word (a run of non-space bytes) in b."""
    space = _SPACE[b]
    start = ~space
    start[1:] &= space[:-1]
    return np.flatnonzero(start)


def _words_per_line(text: bytes, lines: int) -> np.ndarray:
    b = np.frombuffer(text, np.uint8)
    line = np.searchsorted(np.flatnonzero(b == 10), _word_starts(b))
    return np.bincount(line, minlength=lines)[:lines]


def _sort_lines(path, data):
    buf = np.frombuffer(data + b"   \n", np.uint8)
    size = len(data)
    ends = np.flatnonzero(buf[:size] == 10)
    starts = np.r_[0, ends + 1]
    ends = np.r_[ends, size]
    if starts[-1] == size:
        starts, ends = starts[:-1], ends[:-1]
    b0, b1, b2 = buf[starts], buf[starts + 1], buf[starts + 2]
    sp1, sp2 = (b1 == 32) | (b1 == 9), (b2 == 32) | (b2 == 9)
    kind = {b"v": (b0 == 118) & sp1, b"vn": (b0 == 118) & (b1 == 110) & sp2,
            b"vt": (b0 == 118) & (b1 == 116) & sp2, b"f": (b0 == 102) & sp1}
    blank = (ends - starts <= 1) & ((b0 == 13) | (b0 == 10) | (ends == starts))
    comment = b0 == 35
    other = ~(kind[b"v"] | kind[b"vn"] | kind[b"vt"] | kind[b"f"] | blank | comment)
    if np.count_nonzero(buf[:size] == 35) != np.count_nonzero(comment) or b"\\\n" in data \
            or b"\\\r\n" in data:
        return None                   # a comment after a statement, or a continued line
    for i in np.flatnonzero(other):
        words = data[starts[i]:ends[i]].split(None, 1)
        if words and (words[0] in _KINDS or words[0] not in _IGNORED):
            return None               # indented statements, or an unknown one: walk to say which
    text, lines = {}, {}
    for key, mask in kind.items():
        idx = np.flatnonzero(mask)
        lines[key] = idx + 1
        if idx.size and idx[-1] - idx[0] + 1 == idx.size:       # one block of lines: a slice
            block = data[starts[idx[0]] + len(key) + 1:ends[idx[-1]]] + b"\n"
            text[key] = block.replace(b"\n" + key + b" ", b"\n ").replace(b"\n" + key + b"\t", b"\n ")
        else:
            text[key] = _one_per_line(buf, np.minimum(starts[idx] + len(key) + 1, ends[idx]), ends[idx])
    seen = {k: np.cumsum(kind[k]) for k in (b"v", b"vt", b"vn")}
    fl = np.flatnonzero(kind[b"f"])
    before = np.stack([seen[b"v"][fl], seen[b"vt"][fl], seen[b"vn"][fl]], axis=1)
    return text, lines, before


def _one_per_line(buf, starts, ends) -> bytes:
    """The bytes buf[starts[i]:ends[i]] of every line i, each followed by a line break (the
    byte at ends[i], a line break or the padding after the last line)."""
    if starts.size == 0:
        return b""
    size = buf.size
    step = np.zeros(size + 1, np.int8)
    step[starts] += 1                     # lines do not overlap: no offset repeats in either
    step[ends + 1] -= 1
    keep = np.cumsum(step[:size], dtype=np.int8).view(bool)
    out = buf[keep].copy()
    breaks = np.cumsum(ends - starts + 1) - 1
    out[breaks] = 10
    return out.tobytes()


def _walk_lines(path, data):
    rows = {k: [] for k in _KINDS}
    lines = {k: [] for k in _KINDS}
    before = []
    raw = data.split(b"\n")
    no, total = 0, len(raw)
    while no < total:
        line, first = raw[no], no
        no += 1
        if b"#" in line:
            line = line.split(b"#", 1)[0]
        while line.rstrip().endswith(b"\\") and no < total:
            line = line.rstrip()[:-1] + b" " + raw[no].split(b"#", 1)[0]
            no += 1
        words = line.split(None, 1)
        if not words:
            continue
        key = words[0]
        if key in rows:
            rows[key].append(words[1].replace(b"\n", b" ") if len(words) > 1 else b"")
            lines[key].append(first + 1)
            if key == b"f":
                before.append((len(rows[b"v"]), len(rows[b"vt"]), len(rows[b"vn"])))
        elif key not in _IGNORED:
            text = key.decode("utf-8", "replace")[:20]
            raise ObjError(path, first + 1, 1, f"OBJ: unknown statement '{text}': "
                                    "expected v, vn, vt, f or another OBJ keyword")
    text = {k: b"".join(r + b"\n" for r in rows[k]) for k in _KINDS}
    return (text, {k: np.array(lines[k], np.int64) for k in _KINDS},
            np.array(before, np.int64).reshape(-1, 3))


def _numbers(path, obj, key, least, most):
    """The first `least` numbers of each `key` line (each line's count checked) as (k, least)."""
    counts = obj.counts[key]
    if counts.size == 0:
        return np.zeros((0, least))
    bad = np.flatnonzero((counts < least) | (counts > most))
    if bad.size:
        k = int(bad[0])
        raise ObjError(path, int(obj.lines[key][k]), None,
                                f"OBJ: '{key.decode()}' with {int(counts[k])} numbers: expected "
                                + (f"{least}" if least == most else f"{least} to {most}"))
    text = obj.text[key]
    try:
        values, _, _ = take(text, 0)
    except TokenError as t:
        k = text.count(b"\n", 0, t.offset)
        found = text.split(b"\n")[k].decode("utf-8", "replace").strip()[:40]
        raise ObjError(path, int(obj.lines[key][k]), None,
                                f"OBJ: '{key.decode()}': expected numbers, found '{found}'", "number") from None
    if (counts == least).all():
        return values.reshape(-1, least)
    starts = np.cumsum(counts) - counts
    return values[starts[:, None] + np.arange(least)]


def _corners(path, obj):
    """(corner fields (c, 3) int64, 0 for a field not given; corners per face)."""
    text = obj.text[b"f"]
    per_face = obj.counts[b"f"]
    count = int(per_face.sum())
    odd = _NOT_INDEX[np.frombuffer(text, np.uint8)]
    if odd.any():
        _bad_corner(path, obj, per_face, _words_before(text, int(np.argmax(odd))))
    fields = _uniform_corners(text, count)
    if fields is not None:
        return fields, per_face
    flat = text.split()
    fields = np.zeros((count, 3), np.int64)
    for k, c in enumerate(flat):
        parts = c.split(b"/")
        if len(parts) > 3 or not parts[0] or not all(_INDEX.fullmatch(p) for p in parts if p):
            _bad_corner(path, obj, per_face, k)
        for j, part in enumerate(parts):
            if part:
                fields[k, j] = max(-_HUGE, min(_HUGE, int(part)))
    return fields, per_face


def _words_before(text: bytes, offset: int) -> int:
    return len(text[:offset].split()) - (0 if offset == 0 or text[offset - 1:offset].isspace() else 1)


def _uniform_corners(text: bytes, count: int):
    """The corner fields read at once when every corner has one form (v, v/vt, v/vt/vn or
    v//vn); None when they do not."""
    if count == 0:
        return None
    slashes, doubled = text.count(b"/"), text.count(b"//")
    if slashes:
        b = np.frombuffer(text, np.uint8)
        corner = np.searchsorted(_word_starts(b), np.flatnonzero(b == 47), side="right") - 1
        per = np.bincount(corner, minlength=count)
        if not (per == per[0]).all():
            return None
    if slashes == 0:
        layout: tuple[int, ...] = (0,)
        spaced = text
    elif doubled == count and slashes == 2 * count:
        layout, spaced = (0, 2), text.replace(b"//", b" ")
    elif doubled == 0 and slashes in (count, 2 * count):
        layout, spaced = (0, 1, 2)[:1 + slashes // count], text.replace(b"/", b" ")
    else:
        return None
    try:
        values, found, _ = take(spaced, 0)
    except TokenError:
        return None
    if found != count * len(layout):
        return None
    fields = np.zeros((count, 3), np.int64)
    fields[:, list(layout)] = np.clip(values.reshape(count, len(layout)), -_HUGE, _HUGE).astype(np.int64)
    return fields


def _bad_corner(path, obj, per_face, k):
    face = int(np.searchsorted(np.cumsum(per_face), k, side="right"))
    corner = k - int(per_face[:face].sum())
    found = obj.text[b"f"].split(b"\n")[face].split()[corner].decode("utf-8", "replace")[:30]
    raise ObjError(path, int(obj.lines[b"f"][face]), None,
                            f"OBJ: face {face}, corner {corner + 1}: expected 'v', 'v/vt', 'v/vt/vn' or "
                            f"'v//vn' with integer indices, found '{found}'", "index")


def _resolve(path, obj, fields, per_face, column, kind, word, total):
    """0-based indices of one corner field (v, vt or vn), checked against the lines of its kind."""
    idx = fields[:, column]
    before = np.repeat(obj.before[:, column], per_face)
    out = np.where(idx < 0, before + idx, idx - 1)
    given = idx != 0 if column else np.ones(idx.shape, bool)     # a vertex is never left out: 0 is bad
    bad = given & ((out < 0) | (out >= total))
    if bad.any():
        k = int(np.argmax(bad))
        face = int(np.searchsorted(np.cumsum(per_face), k, side="right"))
        expect = (f"expected 1..{total}, or a negative index counting back" if total
                  else f"the file has no '{word}' lines")
        shown = "2^53 or more in size" if abs(int(idx[k])) >= _HUGE else int(idx[k])   # as clamped on reading
        raise ObjError(path, int(obj.lines[b"f"][face]), None,
                                f"OBJ: face {face}: {kind} index {shown} out of range: {expect}", "index")
    return out, given


def read(path: str, data: bytes) -> CourseMesh:
    """The CourseMesh in the Wavefront OBJ bytes `data` of `path`."""
    obj = _Lines(path, data)
    points = _numbers(path, obj, b"v", 3, 7)
    vn = _numbers(path, obj, b"vn", 3, 3)
    _numbers(path, obj, b"vt", 1, 3)
    if not obj.lines[b"f"].size:
        return finish(ObjError, path, points, np.zeros((0, 3), np.int64))
    fields, per_face = _corners(path, obj)
    v, _ = _resolve(path, obj, fields, per_face, 0, "vertex", "v", len(points))
    _resolve(path, obj, fields, per_face, 1, "texture coordinate", "vt", len(obj.lines[b"vt"]))
    n, has_n = _resolve(path, obj, fields, per_face, 2, "normal", "vn", len(vn))
    offsets = np.zeros(len(per_face) + 1, np.int64)
    np.cumsum(per_face, out=offsets[1:])
    where = lambda k: (int(obj.lines[b"f"][k]), None)      # noqa: E731
    warnings, normals = [], None
    if has_n.all() and len(vn):
        v, points, normals, split = _with_normals(v, n, points, vn)
        if split:
            warnings.append(f"{split} point(s) were split where their faces give them different normals")
    elif has_n.any():
        warnings.append("some corners name no normal: normals computed with angle weights")
    faces = polygons(ObjError, path, v, offsets, len(points), "OBJ face", where=where)
    return finish(ObjError, path, points, faces, normals, warnings, where=lambda k: (int(obj.lines[b"v"][k]), None))


def _with_normals(v, n, points, vn):
    """(corner vertex, points, normals, points split): one normal per point, points split where
    their corners name different normals; points no corner names get none (computed)."""
    count = len(points)
    first_n = np.full(count, -1, np.int64)
    first_n[v[::-1]] = n[::-1]                    # the first corner's normal of each point
    if (first_n[v] == n).all():
        normals = np.full((count, 3), np.nan)
        used = first_n >= 0
        normals[used] = vn[first_n[used]]
        return v, points, normals, 0
    key = v * (len(vn) + 1) + n
    _, first, inverse = np.unique(key, return_index=True, return_inverse=True)
    order = np.argsort(first)
    rank = np.empty_like(order)
    rank[order] = np.arange(order.size)
    keep = first[order]
    split = len(keep) - len(np.unique(v))
    return rank[inverse], points[v[keep]], vn[n[keep]], split
