"""PLY (the Stanford polygon format), ASCII and binary of either byte order, read and checked; written binary.

The header's elements and properties give every size: a count must be a non-negative integer,
a property type one of PLY's eight, and the body must hold exactly what they announce (binary:
the bytes, then nothing but whitespace; ASCII: the numbers, none left over).  The `vertex`
element gives the points (`x y z`) and, when it has all three of `nx ny nz`, the normals; the
`face` element's `vertex_indices` (or `vertex_index`) list gives polygons, fanned into
triangles.  Other elements and properties are read past.  Lists of one length are read in
one NumPy view; lists of mixed lengths are walked one by one, each count checked first.  The
header and the binary body are read here, the ASCII body in `ply_ascii.py`.
"""
from __future__ import annotations

import re

import numpy as np

from ..errors import PlyError
from ..mesh import CourseMesh, unit_rows
from ._common import fail, finish, polygons
from .ply_ascii import read_body

__all__ = ["read", "write"]

_TYPES = {"char": "i1", "int8": "i1", "uchar": "u1", "uint8": "u1", "short": "i2", "int16": "i2",
          "ushort": "u2", "uint16": "u2", "int": "i4", "int32": "i4", "uint": "u4", "uint32": "u4",
          "float": "f4", "float32": "f4", "double": "f8", "float64": "f8"}
_FORMATS = {"ascii": None, "binary_little_endian": "<", "binary_big_endian": ">"}
_HEADER_LIMIT = 1 << 20
_END = re.compile(rb"^end_header[ \t]*\r?\n", re.M)
_COUNT = re.compile(r"[0-9]+")


def _at(path: str, line: int, message: str) -> PlyError:
    return PlyError(path, line, None, f"PLY header: {message}", "header")


class _Element:
    def __init__(self, name: str, count: int, line: int):
        self.name, self.count, self.line = name, count, line
        self.props: list[tuple] = []     # (name, type) or (name, count type, item type)

    def scalar_only(self) -> bool:
        return all(len(p) == 2 for p in self.props)


def _header(path: str, data: bytes):
    """(format byte order or None, [elements], body offset)."""
    found = _END.search(data, 0, min(len(data), _HEADER_LIMIT))
    if found is None:
        raise fail(PlyError, path, "PLY header without an 'end_header' line in its first 1 MiB", kind="header")
    lines = data[:found.start()].decode("ascii", "replace").splitlines()
    if not lines or lines[0].strip() != "ply":
        raise fail(PlyError, path, "PLY header: the first line must be 'ply'", kind="header")
    order, seen_format, elements = None, False, []
    for no, line in enumerate(lines[1:], start=2):
        w = line.split()
        if not w or w[0] in ("comment", "obj_info"):
            continue
        if w[0] == "format":
            if seen_format or len(w) != 3 or w[1] not in _FORMATS:
                raise _at(path, no, "expected 'format ascii|binary_little_endian|"
                                                    "binary_big_endian 1.0', once")
            order, seen_format = _FORMATS[w[1]], True
        elif w[0] == "element":
            if len(w) != 3 or _COUNT.fullmatch(w[2]) is None:
                raise _at(path, no, f"expected 'element NAME COUNT' with a "
                                                    f"non-negative integer count, found '{line.strip()}'")
            elements.append(_Element(w[1], int(w[2]), no))
        elif w[0] == "property":
            if not elements:
                raise _at(path, no, "a property before any element")
            if len(w) == 5 and w[1] == "list":
                if w[2] not in _TYPES or w[3] not in _TYPES or _TYPES[w[2]][0] == "f" or _TYPES[w[3]][0] == "f":
                    raise _at(path, no, "expected 'property list COUNT_TYPE INDEX_TYPE "
                                                        "NAME' with integer types")
                elements[-1].props.append((w[4], _TYPES[w[2]], _TYPES[w[3]]))
            elif len(w) == 3 and w[1] in _TYPES:
                elements[-1].props.append((w[2], _TYPES[w[1]]))
            else:
                raise _at(path, no, f"expected 'property TYPE NAME' with TYPE one of "
                                                    f"{', '.join(sorted(set(_TYPES)))}, found '{line.strip()}'")
        else:
            raise _at(path, no, f"unknown PLY header line '{line.strip()[:40]}'")
    if not seen_format:
        raise fail(PlyError, path, "PLY header without a 'format' line", kind="header")
    for e in elements:
        if e.count and not e.props:
            raise _at(path, e.line, f"element '{e.name}' has {e.count} records but no properties")
    return order, elements, found.end()


def _roles(path: str, elements):
    """(vertex element, face element or None, face list property name or None)."""
    vertex = next((e for e in elements if e.name == "vertex"), None)
    if vertex is None:
        raise fail(PlyError, path, "PLY header without a 'vertex' element", kind="header")
    names = {p[0] for p in vertex.props if len(p) == 2}
    missing = [c for c in "xyz" if c not in names]
    if missing:
        raise fail(PlyError, path, f"PLY 'vertex' element without the propert{'y' if len(missing) == 1 else 'ies'} "
                         f"{', '.join(missing)}", kind="header")
    face = next((e for e in elements if e.name == "face"), None)
    if face is None:
        return vertex, None, None
    lists = [p[0] for p in face.props if len(p) == 3]
    key = next((k for k in ("vertex_indices", "vertex_index") if k in lists), None)
    if key is None:
        raise fail(PlyError, path, "PLY 'face' element without a 'vertex_indices' list property",
                   kind="header")
    return vertex, face, key


# --------------------------------------------------------------------------- binary
def _binary(path: str, data: bytes, order: str, elements, pos: int):
    """{element name: {property: array}} and the offset after the last element."""
    tables: dict = {}
    places: dict = {}
    for e in elements:
        start = pos
        table, pos, starts = _binary_element(path, data, order, e, pos)
        tables.setdefault(e.name, table)
        places.setdefault(e.name, lambda r, a=start, s=starts: f" (byte {s(r) + a})")
    rest = data[pos:]
    if rest.strip():
        raise fail(PlyError, path, f"PLY: {len(rest)} bytes after the last element ('{elements[-1].name}'): "
                         "expected the end of the file", kind="count")
    return tables, places


def _scalar_dtype(order: str, props) -> np.dtype:
    return np.dtype([(f"p{i}", order + t) for i, (_, t) in enumerate(props)])


def _binary_element(path, data, order, e, pos):
    if e.scalar_only():
        dt = _scalar_dtype(order, e.props)
        need = e.count * dt.itemsize
        if len(data) - pos < need:
            raise _truncated(path, e, need, len(data) - pos)
        rec = np.frombuffer(data, dt, count=e.count, offset=pos)
        return ({name: rec[f"p{i}"] for i, (name, _) in enumerate(e.props)}, pos + need,
                lambda r: r * dt.itemsize)
    uniform = _uniform_lists(data, order, e, pos)
    if uniform is not None:
        return uniform
    return _walk_lists(path, data, order, e, pos)


def _truncated(path, e, need, have):
    return fail(PlyError, path, f"truncated PLY: element '{e.name}' ({e.count} records) needs at least {need} "
                      f"bytes, the file has {have} left", kind="count")


def _uniform_lists(data, order, e, pos):
    """The element read as one structured view when every record's lists have the lengths of
    the first record's; None when they do not (or the data is too short to tell)."""
    fields, at = [], pos
    for i, p in enumerate(e.props):
        size = np.dtype(p[1]).itemsize
        if at + size > len(data):
            return None
        if len(p) == 2:
            fields.append((f"p{i}", order + p[1]))
            at += size
            continue
        c = int(np.frombuffer(data, order + p[1], count=1, offset=at)[0])
        if c < 0 or at + size + c * np.dtype(p[2]).itemsize > len(data):
            return None
        fields.append((f"c{i}", order + p[1]))
        fields.append((f"p{i}", order + p[2], (c,)))
        at += size + c * np.dtype(p[2]).itemsize
    dt = np.dtype(fields)
    if e.count == 0 or len(data) - pos < e.count * dt.itemsize:
        return None
    rec = np.frombuffer(data, dt, count=e.count, offset=pos)
    for i, p in enumerate(e.props):
        if len(p) == 3 and not (rec[f"c{i}"] == dt[f"p{i}"].shape[0]).all():
            return None
    out = {}
    for i, p in enumerate(e.props):
        v = rec[f"p{i}"]
        if len(p) == 3:
            out[p[0]] = (v.reshape(-1), np.arange(e.count + 1, dtype=np.int64) * dt[f"p{i}"].shape[0])
        else:
            out[p[0]] = v
    return out, pos + e.count * dt.itemsize, lambda r: r * dt.itemsize


def _walk_lists(path, data, order, e, pos):
    """Records of mixed list lengths, one at a time: each count is checked against the bytes
    left before the list is read."""
    least = sum(np.dtype(p[1]).itemsize for p in e.props)
    if e.count * least > len(data) - pos:
        raise _truncated(path, e, e.count * least, len(data) - pos)
    count_types = [np.dtype(order + p[1]) for p in e.props]
    item_sizes = [np.dtype(p[2]).itemsize if len(p) == 3 else 0 for p in e.props]
    starts = [np.empty(e.count, np.int64) if len(p) == 3 else None for p in e.props]
    lengths = [np.empty(e.count, np.int64) if len(p) == 3 else None for p in e.props]
    scalar_at = [np.empty(e.count, np.int64) if len(p) == 2 else None for p in e.props]
    record = np.empty(e.count, np.int64)
    size, first = len(data), pos
    for r in range(e.count):
        record[r] = pos - first
        for i, p in enumerate(e.props):
            width = count_types[i].itemsize
            if pos + width > size:
                raise fail(PlyError, path, f"truncated PLY: record {r} of element '{e.name}' ends past the "
                                 f"end of the file (byte {size})", kind="count")
            if len(p) == 2:
                scalar_at[i][r] = pos
                pos += width
                continue
            c = int.from_bytes(data[pos:pos + width], "little" if order == "<" else "big",
                               signed=count_types[i].kind == "i")
            if c < 0:
                raise fail(PlyError, path, f"PLY: record {r} of element '{e.name}': list '{p[0]}' has a "
                                 f"negative length {c}")
            pos += width
            if pos + c * item_sizes[i] > size:
                raise fail(PlyError, path, f"truncated PLY: record {r} of element '{e.name}': list '{p[0]}' of "
                                 f"{c} items ends past the end of the file (byte {size})", kind="count")
            starts[i][r], lengths[i][r] = pos, c
            pos += c * item_sizes[i]
    buf = np.frombuffer(data, np.uint8)
    out = {}
    for i, p in enumerate(e.props):
        if len(p) == 2:
            out[p[0]] = _gather(buf, scalar_at[i], np.ones(e.count, np.int64), order + p[1])
        else:
            offsets = np.zeros(e.count + 1, np.int64)
            np.cumsum(lengths[i], out=offsets[1:])
            out[p[0]] = (_gather(buf, starts[i], lengths[i], order + p[2]), offsets)
    return out, pos, lambda r: int(record[r])


def _gather(buf, starts, counts, dtype) -> np.ndarray:
    """The items of `dtype` at byte offsets starts[r] + k * size, k < counts[r], in order (the
    runs do not overlap: a mask over the bytes picks them)."""
    dt = np.dtype(dtype)
    step = np.zeros(buf.size + 1, np.int8)
    np.add.at(step, starts, 1)
    np.add.at(step, starts + counts * dt.itemsize, -1)
    mask = np.cumsum(step[:-1], dtype=np.int8).view(bool)
    return buf[mask].view(dt)


# --------------------------------------------------------------------------- the mesh
def read(path: str, data: bytes) -> CourseMesh:
    """The CourseMesh in the PLY bytes `data` of `path`."""
    order, elements, pos = _header(path, data)
    vertex, face, key = _roles(path, elements)
    if order is None:
        tables, places = read_body(path, data, elements, pos)
    else:
        tables, places = _binary(path, data, order, elements, pos)
    v = tables["vertex"]
    points = np.stack([np.asarray(v[c], dtype=np.float64) for c in "xyz"], axis=1)
    normals = None
    if all(c in v and not isinstance(v[c], tuple) for c in ("nx", "ny", "nz")):
        normals = np.stack([np.asarray(v[c], dtype=np.float64) for c in ("nx", "ny", "nz")], axis=1)
    if face is None:
        faces = np.zeros((0, 3), np.int64)
    else:
        items, offsets = tables["face"][key]
        faces = polygons(PlyError, path, np.asarray(items, dtype=np.int64), offsets, len(points), "PLY face",
                         places["face"])
    del tables, v                    # the body's numbers: freed before the mesh is finished
    return finish(PlyError, path, points, faces, normals, where=places["vertex"])


def write(path: str, mesh: CourseMesh) -> None:
    """Write `mesh` to `path` as binary little-endian PLY, the layout vtkPLYWriter writes:
    float32 x y z nx ny nz per vertex, a uchar count and int32 indices per face.  The normals
    are scaled to unit length first (by their largest component, so that one of 5e-324 keeps
    its direction instead of becoming float32's zero); a zero or non-finite one is written as
    zero, which a reader recomputes."""
    vertex = np.empty(mesh.n_points, np.dtype([("p", "<f4", 3), ("n", "<f4", 3)]))
    vertex["p"], vertex["n"] = mesh.points, unit_rows(mesh.normals, fallback=(0.0, 0.0, 0.0))
    face = np.empty(mesh.n_faces, np.dtype([("c", "u1"), ("i", "<i4", 3)]))
    face["c"], face["i"] = 3, mesh.faces
    header = (f"ply\nformat binary_little_endian 1.0\ncomment written by meshio_course\n"
              f"element vertex {mesh.n_points}\nproperty float x\nproperty float y\nproperty float z\n"
              f"property float nx\nproperty float ny\nproperty float nz\nelement face {mesh.n_faces}\n"
              "property list uchar int vertex_indices\nend_header\n")
    with open(path, "wb") as f:
        f.write(header.encode("ascii"))
        f.write(vertex.tobytes())
        f.write(face.tobytes())
