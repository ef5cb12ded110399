"""Legacy VTK (`# vtk DataFile`, POLYDATA, ASCII or big-endian BINARY, versions before and after 5.1), read and checked.

The header's four lines, then sections: `POINTS n type`; `POLYGONS` and `TRIANGLE_STRIPS`
(and `VERTICES`, `LINES`, read past), as a count-prefixed list (`POLYGONS cells size`) or as
`OFFSETS` and `CONNECTIVITY` arrays (5.1); `POINT_DATA n` and `CELL_DATA n` with their
attributes (`NORMALS` of the points become the normals; `SCALARS`, `VECTORS`, `FIELD` and the
others are read past), and `METADATA` blocks.  Every count is checked against the bytes or
numbers the file has before anything is read or allocated; offsets must rise from 0 to the
connectivity's length; every index must name a point.  Strips become triangles as VTK
decomposes them.
"""
from __future__ import annotations

import numpy as np

from ..course.tokens import line_col
from ..errors import VtkError
from ..mesh import CourseMesh
from ._common import fail, finish, polygons, strips
from ._text import TokenError, integers, take

__all__ = ["read"]

# vtkIdType is written as 32-bit integers in these files
_TYPES = {"bit": None, "unsigned_char": "u1", "char": "i1", "unsigned_short": "u2", "short": "i2",
          "unsigned_int": "u4", "int": "i4", "unsigned_long": "u8", "long": "i8", "float": "f4",
          "double": "f8", "vtktypeint64": "i8", "vtktypeuint64": "u8", "vtkidtype": "i4"}
_CELLS = ("VERTICES", "LINES", "POLYGONS", "TRIANGLE_STRIPS")


class _Cursor:
    """Reads the file's keyword lines and the data after them, each size checked first."""

    def __init__(self, path: str, data: bytes, binary: bool, pos: int):
        self.path, self.data, self.binary, self.pos = path, data, binary, pos

    def error(self, message: str, offset: int | None = None, kind: str = "invalid") -> VtkError:
        line, col = line_col(self.data, self.pos if offset is None else offset)
        return VtkError(self.path, line, col, f"legacy VTK: {message}", kind)

    def words(self):
        """The next non-blank line's words (as text), or None at the end of the file."""
        data = self.data
        while self.pos < len(data):
            end = data.find(b"\n", self.pos)
            end = len(data) if end < 0 else end
            start, self.pos = self.pos, end + 1
            words = data[start:end].split()
            if words:
                self.start = start
                return [w.decode("ascii", "replace") for w in words]
        return None

    def numbers(self, count: int, dtype: str, what: str) -> np.ndarray:
        """`count` values of `dtype`: raw big-endian bytes (BINARY) or numbers (ASCII)."""
        if dtype is None:
            raise self.error(f"{what}: the 'bit' type is not supported", self.start)
        if self.binary:
            size = count * np.dtype(dtype).itemsize
            if len(self.data) - self.pos < size:
                raise self.error(f"{what}: {count} values need {size} bytes, the file has "
                                 f"{len(self.data) - self.pos} left", self.start, "count")
            out = np.frombuffer(self.data, ">" + dtype, count=count, offset=self.pos)
            self.pos += size
            if self.data[self.pos:self.pos + 1] == b"\n":
                self.pos += 1
            return out
        if count > (len(self.data) - self.pos) // 2 + 1:
            raise self.error(f"{what}: {count} numbers cannot fit in the {len(self.data) - self.pos} "
                             "bytes left", self.start, "count")
        try:
            values, found, self.pos = take(self.data, self.pos, cap=count, stop=True)
        except TokenError as t:
            raise self.error(f"{what}: expected {count} numbers, found something else", t.offset,
                             "number") from None
        if found < count:
            raise self.error(f"{what}: expected {count} numbers, the file has {found}", len(self.data),
                             "count")
        return values

    def count(self, text: str, what: str) -> int:
        if not text.isdigit():
            raise self.error(f"{what}: expected a non-negative integer, found '{text[:20]}'", self.start)
        return int(text)


def _header(path: str, data: bytes):
    """(binary, offset after the DATASET line)."""
    lines: list[bytes] = []
    pos = 0
    while len(lines) < 4 and pos < len(data):
        end = data.find(b"\n", pos)
        end = len(data) if end < 0 else end
        line = data[pos:end].strip()
        if line or len(lines) == 1:
            lines.append(line)
        pos = end + 1
    if len(lines) < 4 or not lines[0].startswith(b"# vtk DataFile Version"):
        raise fail(VtkError, path, "legacy VTK: expected the header '# vtk DataFile Version', a title, "
                         "ASCII or BINARY, and 'DATASET POLYDATA'", kind="header")
    kind = lines[2].upper()
    if kind not in (b"ASCII", b"BINARY"):
        raise fail(VtkError, path, f"legacy VTK: line 3 must be ASCII or BINARY, found "
                         f"'{lines[2].decode('ascii', 'replace')[:20]}'", kind="header")
    dataset = lines[3].split()
    if dataset[:1] != [b"DATASET"] or dataset[1:] != [b"POLYDATA"]:
        found = lines[3].decode("ascii", "replace")[:40]
        raise fail(VtkError, path, f"legacy VTK: expected 'DATASET POLYDATA' (only polygonal data is read), "
                         f"found '{found}'", kind="header")
    return kind == b"BINARY", pos


def _integers(cur, values, what):
    bad = integers(np.asarray(values, dtype=np.float64)) if values.dtype.kind == "f" else -1
    if bad >= 0:
        raise cur.error(f"{what}: value {bad} is not an integer", cur.start)
    return np.asarray(values).astype(np.int64)


def _cells(cur, words):
    """(offsets, connectivity) of a VERTICES/LINES/POLYGONS/TRIANGLE_STRIPS section."""
    name = words[0]
    if len(words) != 3:
        raise cur.error(f"expected '{name} CELLS SIZE'", cur.start)
    a, b = cur.count(words[1], name), cur.count(words[2], name)
    save = cur.pos
    nxt = cur.words()
    if nxt is not None and nxt[0] == "OFFSETS":
        offsets = _integers(cur, cur.numbers(a, _type(cur, nxt, 1, "OFFSETS"), f"{name} OFFSETS"), name)
        nxt = cur.words()
        if nxt is None or nxt[0] != "CONNECTIVITY":
            raise cur.error(f"{name}: expected 'CONNECTIVITY TYPE' after the offsets")
        conn = _integers(cur, cur.numbers(b, _type(cur, nxt, 1, "CONNECTIVITY"), f"{name} CONNECTIVITY"),
                         name)
        if a == 0 and b == 0:
            return np.zeros(1, np.int64), conn
        if a < 1 or offsets[0] != 0 or offsets[-1] != b or (np.diff(offsets) < 0).any():
            raise cur.error(f"{name}: the offsets must rise from 0 to the connectivity's length {b}",
                            cur.start)
        return offsets, conn
    cur.pos = save
    flat = _integers(cur, cur.numbers(b, "i4", name), name)
    return _counted(cur, name, flat, a)


def _counted(cur, name, flat, cells):
    """(offsets, connectivity) of `cells` count-prefixed lists in `flat`, each count checked."""
    if cells > flat.size:
        raise cur.error(f"{name}: {cells} cells cannot fit in the {flat.size} values announced",
                        cur.start)
    if cells and flat.size == 4 * cells and (flat[::4] == 3).all():
        conn = flat.reshape(cells, 4)[:, 1:].reshape(-1)
        return np.arange(cells + 1, dtype=np.int64) * 3, conn
    offsets = np.zeros(cells + 1, np.int64)
    keep = np.ones(flat.size, bool)
    j = 0
    for c in range(cells):
        if j >= flat.size:
            raise cur.error(f"{name}: cell {c} starts past the {flat.size} values the header "
                            "announces", cur.start)
        k = int(flat[j])
        if k < 0 or j + 1 + k > flat.size:
            raise cur.error(f"{name}: cell {c} announces {k} points, more than the values left",
                            cur.start)
        keep[j] = False
        offsets[c + 1] = offsets[c] + k
        j += 1 + k
    if j != flat.size:
        raise cur.error(f"{name}: {flat.size - j} values left after the {cells} cells", cur.start)
    return offsets, flat[keep]


def _type(cur, words, at, what):
    if len(words) <= at or words[at].lower() not in _TYPES:
        raise cur.error(f"{what}: expected a data type ({', '.join(_TYPES)})", cur.start)
    return _TYPES[words[at].lower()]


def _metadata(cur):
    """Skip a METADATA block: its lines up to the first blank one."""
    data = cur.data
    while cur.pos < len(data):
        end = data.find(b"\n", cur.pos)
        end = len(data) if end < 0 else end
        line, cur.pos = data[cur.pos:end], end + 1
        if not line.strip():
            return


def _attribute(cur, words, n, attrs):
    """Read one POINT_DATA/CELL_DATA attribute of n tuples; keep NORMALS in attrs."""
    key = words[0]
    if key == "SCALARS":
        if len(words) not in (3, 4):
            raise cur.error("expected 'SCALARS NAME TYPE [COMPONENTS]'", cur.start)
        comps = cur.count(words[3], "SCALARS components") if len(words) == 4 else 1
        dtype = _type(cur, words, 2, "SCALARS")
        save = cur.pos
        nxt = cur.words()
        if nxt is None or nxt[0] != "LOOKUP_TABLE":
            cur.pos = save
        cur.numbers(n * comps, dtype, "SCALARS")
    elif key == "COLOR_SCALARS":
        comps = cur.count(words[2], "COLOR_SCALARS") if len(words) == 3 else None
        if comps is None:
            raise cur.error("expected 'COLOR_SCALARS NAME COMPONENTS'", cur.start)
        cur.numbers(n * comps, "u1" if cur.binary else "f8", "COLOR_SCALARS")
    elif key == "LOOKUP_TABLE":
        size = cur.count(words[2], "LOOKUP_TABLE") if len(words) == 3 else None
        if size is None:
            raise cur.error("expected 'LOOKUP_TABLE NAME SIZE'", cur.start)
        cur.numbers(4 * size, "u1" if cur.binary else "f8", "LOOKUP_TABLE")
    elif key in ("VECTORS", "NORMALS", "TENSORS", "TENSORS6", "GLOBAL_IDS", "PEDIGREE_IDS"):
        comps = {"VECTORS": 3, "NORMALS": 3, "TENSORS": 9, "TENSORS6": 6}.get(key, 1)
        values = cur.numbers(n * comps, _type(cur, words, 2, key), key)
        if key == "NORMALS":
            attrs.setdefault("NORMALS", values)
    elif key == "TEXTURE_COORDINATES":
        if len(words) != 4:
            raise cur.error("expected 'TEXTURE_COORDINATES NAME DIMENSION TYPE'", cur.start)
        cur.numbers(n * cur.count(words[2], key), _type(cur, words, 3, key), key)
    elif key == "FIELD":
        _field(cur, words)
    else:
        return False
    return True


def _field(cur, words):
    """Read past a FIELD block: its arrays `NAME COMPONENTS TUPLES TYPE` and their values."""
    if len(words) != 3:
        raise cur.error("expected 'FIELD NAME ARRAYS'", cur.start)
    for _ in range(cur.count(words[2], "FIELD")):
        w = cur.words()
        if w is None:
            raise cur.error("FIELD: the file ends before its arrays", len(cur.data))
        if w[0] == "METADATA":
            _metadata(cur)
            w = cur.words()
            if w is None:
                raise cur.error("FIELD: the file ends before its arrays", len(cur.data))
        if w[0] == "NULL_ARRAY":
            continue
        if len(w) != 4:
            raise cur.error("FIELD: expected 'NAME COMPONENTS TUPLES TYPE'", cur.start)
        comps, tuples = cur.count(w[1], "FIELD components"), cur.count(w[2], "FIELD tuples")
        cur.numbers(comps * tuples, _type(cur, w, 3, "FIELD"), "FIELD array")


def read(path: str, data: bytes) -> CourseMesh:
    """The CourseMesh in the legacy VTK bytes `data` of `path`."""
    binary, pos = _header(path, data)
    cur = _Cursor(path, data, binary, pos)
    points, cells, normals = None, {}, None
    context, n_context = None, 0
    while (words := cur.words()) is not None:
        key = words[0]
        if key == "POINTS":
            if len(words) != 3 or points is not None:
                raise cur.error("expected one 'POINTS N TYPE'", cur.start)
            n = cur.count(words[1], "POINTS")
            points = cur.numbers(3 * n, _type(cur, words, 2, "POINTS"), "POINTS").reshape(n, 3)
        elif key in _CELLS:
            if key in cells:
                raise cur.error(f"a second {key} section", cur.start)
            cells[key] = _cells(cur, words)
        elif key in ("POINT_DATA", "CELL_DATA"):
            if len(words) != 2:
                raise cur.error(f"expected '{key} N'", cur.start)
            context, n_context = key, cur.count(words[1], key)
        elif key == "METADATA":
            _metadata(cur)
        elif key == "FIELD" and context is None:
            _field(cur, words)
        else:
            attrs: dict = {}
            if context is None or not _attribute(cur, words, n_context, attrs):
                raise cur.error(f"unknown section '{key[:30]}'", cur.start)
            if context == "POINT_DATA" and "NORMALS" in attrs and normals is None:
                normals = attrs["NORMALS"]
    if points is None:
        raise fail(VtkError, path, "legacy VTK: no POINTS section")
    if normals is not None and len(normals) != 3 * len(points):
        raise fail(VtkError, path, f"legacy VTK: POINT_DATA {len(normals) // 3} does not match the "
                         f"{len(points)} points")
    tris = [np.zeros((0, 3), np.int64)]
    if "POLYGONS" in cells:
        tris.append(polygons(VtkError, path, cells["POLYGONS"][1], cells["POLYGONS"][0], len(points),
                             "legacy VTK polygon"))
    if "TRIANGLE_STRIPS" in cells:
        tris.append(strips(VtkError, path, cells["TRIANGLE_STRIPS"][1], cells["TRIANGLE_STRIPS"][0], len(points),
                           "legacy VTK triangle strip"))
    return finish(VtkError, path, points, np.concatenate(tris),
                  None if normals is None else np.asarray(normals, np.float64).reshape(-1, 3))
