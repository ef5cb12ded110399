"""VTK's XML PolyData (VTP): ascii, base64 and appended arrays, raw or zlib/LZMA-compressed, read and checked.

The XML is parsed by expat with no document type (so no entities) and at most 32 elements
deep.  Each `Piece` gives its point count and its `Points`, `PointData` normals (the array its
`Normals` attribute names), `Polys` and `Strips` (`connectivity`, `offsets`); verts, lines,
cell data and other arrays are read past.  Every array's size is known before it is read
(offsets must rise to the connectivity's length); a binary block's header is checked against
the bytes there are, and compressed blocks are inflated no further than the sizes they
announce, which may not exceed 1100 times their compressed size (deflate's limit is 1032).
LZ4 compression (no decoder in Python's library) is refused with a message saying so.
"""
from __future__ import annotations

import base64
import binascii
import lzma
import zlib
from typing import Any
from xml.parsers import expat

import numpy as np

from ..errors import VtpError
from ..mesh import CourseMesh
from ._common import fail, finish, polygons, strips
from ._text import TokenError, integers, take

__all__ = ["read"]

_TYPES = {"Int8": "i1", "UInt8": "u1", "Int16": "i2", "UInt16": "u2", "Int32": "i4", "UInt32": "u4",
          "Int64": "i8", "UInt64": "u8", "Float32": "f4", "Float64": "f8"}
_DEPTH = 32
_RATIO = 1100
_CELLS = ("Polys", "Strips")
_PIECE = ("VTKFile", "PolyData", "Piece")


class _Refused(Exception):
    """Raised inside expat's handlers; turned into the one-line error outside."""


class _Array:
    def __init__(self, attrs: dict):
        self.attrs = attrs
        self.text: list[str] = []


class _Document:
    """The parts of the XML a mesh needs, collected while expat parses."""

    def __init__(self):
        self.root: dict | None = None
        self.pieces: list[dict] = []
        self.appended: dict | None = None
        self.stack: list[str] = []
        self.array: _Array | None = None

    def start(self, name, attrs):
        stack = self.stack
        if len(stack) >= _DEPTH:
            raise _Refused(f"XML nested deeper than {_DEPTH} elements: not a VTP file")
        where = tuple(stack)
        stack.append(name)
        if not where:
            self.root = attrs if name == "VTKFile" else None
            if self.root is None:
                raise _Refused(f"the XML's root element is <{name[:30]}>, not <VTKFile>")
        elif name == "Piece" and where == ("VTKFile", "PolyData"):
            self.pieces.append({"attrs": attrs, "Normals": None})
        elif name == "PointData" and where == _PIECE:
            self.pieces[-1]["normals_name"] = attrs.get("Normals")
        elif name == "DataArray" and where[:3] == _PIECE and len(where) == 4:
            self.array = self._wanted(where[3], attrs)
        elif name == "AppendedData" and where == ("VTKFile",):
            self.appended = attrs

    def _wanted(self, parent, attrs):
        piece = self.pieces[-1]
        if parent == "Points":
            key = "Points"
        elif parent == "PointData" and attrs.get("Name") == piece.get("normals_name"):
            key = "Normals"
        elif parent in _CELLS and attrs.get("Name") in ("connectivity", "offsets"):
            key = (parent, attrs["Name"])
        else:
            return None
        if piece.get(key) is not None:
            return None
        array = _Array(attrs)
        piece[key] = array
        return array

    def end(self, name):
        self.stack.pop()
        if name == "DataArray":
            self.array = None

    def text(self, data):
        if self.array is not None and self.stack[-1] == "DataArray":
            self.array.text.append(data)


def _no_doctype(*_):
    raise _Refused("a document type declaration: a VTP file has none")


def _parse(path: str, data: bytes):
    """(document, appended bytes or text or None)."""
    at = data.find(b"<AppendedData")
    xml, tail = data, None
    if at >= 0:
        close = data.find(b">", at)
        if close < 0:
            raise fail(VtpError, path, "VTP: the <AppendedData> tag is not closed")
        xml = data[:close + 1] + b"</AppendedData></VTKFile>"
        tail = data[close + 1:]
    doc = _Document()
    parser = expat.ParserCreate()
    parser.buffer_text = True
    parser.StartElementHandler = doc.start
    parser.EndElementHandler = doc.end
    parser.CharacterDataHandler = doc.text
    parser.StartDoctypeDeclHandler = _no_doctype
    parser.EntityDeclHandler = _no_doctype
    try:
        parser.Parse(xml, True)
    except _Refused as e:
        raise fail(VtpError, path, f"VTP: {e}") from None
    except expat.ExpatError as e:
        raise _xml_error(path, e) from None
    if tail is not None:
        under = tail.find(b"_")
        if under < 0 or tail[:under].strip():
            raise fail(VtpError, path, "VTP: appended data must start with '_'")
        tail = tail[under + 1:]
        if (doc.appended or {}).get("encoding", "raw") == "base64":
            tail = tail[:tail.find(b"</AppendedData")] if b"</AppendedData" in tail else tail
    return doc, tail


def _xml_error(path, e):
    return VtpError(path, e.lineno, e.offset + 1, f"VTP: not well-formed XML: "
                             f"{expat.ErrorString(e.code)}")


class _Decoder:
    """Reads a DataArray's values, every size it announces checked before it is used."""

    def __init__(self, path: str, root: dict, appended: bytes | None, encoding: str):
        self.path = path
        order = root.get("byte_order", "LittleEndian")
        if order not in ("LittleEndian", "BigEndian"):
            raise fail(VtpError, path, f"VTP: byte_order '{order[:20]}': expected LittleEndian or BigEndian")
        self.order = "<" if order == "LittleEndian" else ">"
        header = root.get("header_type", "UInt32")
        if header not in ("UInt32", "UInt64"):
            raise fail(VtpError, path, f"VTP: header_type '{header[:20]}': expected UInt32 or UInt64")
        self.header = np.dtype(self.order + _TYPES[header])
        compressor = root.get("compressor")
        self.inflate: Any = {None: None, "vtkZLibDataCompressor": zlib.decompressobj,
                        "vtkLZMADataCompressor": lzma.LZMADecompressor}.get(compressor, False)
        if self.inflate is False:
            hint = " (LZ4: re-save the file with zlib compression)" if "LZ4" in str(compressor) else ""
            raise fail(VtpError, path, f"VTP: compressor '{str(compressor)[:40]}' is not supported{hint}")
        self.appended, self.encoding = appended, encoding

    def values(self, array: _Array, count: int, what: str) -> np.ndarray:
        """The `count` values of `array` (a NumPy array of its type)."""
        a = array.attrs
        kind = a.get("type")
        if kind not in _TYPES:
            raise fail(VtpError, self.path, f"VTP {what}: type '{str(kind)[:20]}': expected one of {', '.join(_TYPES)}")
        dtype = np.dtype(self.order + _TYPES[kind])
        form = a.get("format", "ascii")
        if form == "ascii":
            text = "".join(array.text).encode("ascii", "replace")
            try:
                values, found, _ = take(text, 0, cap=count + 1)
            except TokenError:
                raise fail(VtpError, self.path, f"VTP {what}: expected numbers", kind="number") from None
            if found != count:
                raise fail(VtpError, self.path, f"VTP {what}: expected {count} values, found {found}", kind="count")
            return values
        if form == "binary":
            raw = self._base64("".join(array.text).encode("ascii", "replace"), count, dtype, what)
        elif form == "appended":
            if self.appended is None:
                raise fail(VtpError, self.path, f"VTP {what}: format 'appended' without <AppendedData>")
            offset = a.get("offset", "")
            if not offset.isdigit():
                raise fail(VtpError, self.path, f"VTP {what}: offset '{offset[:20]}': expected a non-negative integer")
            if self.encoding == "base64":
                raw = self._base64(self.appended[int(offset):], count, dtype, what)
            else:
                raw = self._raw(self.appended, int(offset), count, dtype, what)
        else:
            raise fail(VtpError, self.path, f"VTP {what}: format '{form[:20]}': expected ascii, binary or appended")
        return np.frombuffer(raw, dtype, count=count)

    def _raw(self, blob: bytes, at: int, count: int, dtype, what: str) -> bytes:
        h = self.header.itemsize
        if self.inflate is None:
            if at + h > len(blob):
                raise fail(VtpError, self.path, f"VTP {what}: its appended offset {at} lies past the data")
            size = int(np.frombuffer(blob, self.header, 1, at)[0])
            self._check_size(size, count, dtype, what)
            if at + h + size > len(blob):
                raise fail(VtpError, self.path, f"VTP {what}: {size} bytes announced, {len(blob) - at - h} there",
                           kind="count")
            return blob[at + h:at + h + size]
        head = self._block_header(blob[at:], what)
        start = at + h * (3 + len(head[3]))
        return self._blocks(blob, start, head, count, dtype, what)

    def _base64(self, text: bytes, count: int, dtype, what: str) -> bytes:
        text = b"".join(text.split())
        h = self.header.itemsize
        try:
            if self.inflate is None:
                first = _chars(h)
                if text[first - 1:first] == b"=":           # the header encoded on its own
                    head, body = base64.b64decode(text[:first]), base64.b64decode(text[first:])
                else:
                    whole = base64.b64decode(text)
                    head, body = whole[:h], whole[h:]
                if len(head) < h:
                    raise fail(VtpError, self.path, f"VTP {what}: the binary block is too short for its header")
                size = int(np.frombuffer(head, self.header, 1)[0])
                self._check_size(size, count, dtype, what)
                if size > len(body):
                    raise fail(VtpError, self.path, f"VTP {what}: {size} bytes announced, {len(body)} there",
                               kind="count")
                return body[:size]
            lead = base64.b64decode(text[:_chars(h)])[:h]
            n_blocks = np.frombuffer(lead, self.header, 1) if len(lead) == h else np.zeros(0)
            if n_blocks.size == 0 or int(n_blocks[0]) > len(text):
                raise fail(VtpError, self.path, f"VTP {what}: a compressed block header that does not fit the data")
            chars = _chars(h * (3 + int(n_blocks[0])))
            header_bytes = base64.b64decode(text[:chars])
            head = self._block_header(header_bytes, what)
            blob = base64.b64decode(text[chars:])
        except binascii.Error as e:
            raise fail(VtpError, self.path, f"VTP {what}: bad base64 data ({e})") from None
        return self._blocks(blob, 0, head, count, dtype, what)

    def _block_header(self, blob: bytes, what: str):
        """(blocks, block size, last block size, [compressed sizes]) from a compressed header."""
        h = self.header.itemsize
        if len(blob) < 3 * h:
            raise fail(VtpError, self.path, f"VTP {what}: the compressed block header is cut short")
        n, size, last = (int(x) for x in np.frombuffer(blob, self.header, 3))
        if (3 + n) * h > len(blob):
            raise fail(VtpError, self.path, f"VTP {what}: {n} compressed blocks announced, the data cannot hold "
                                  "their sizes")
        sizes = [int(x) for x in np.frombuffer(blob, self.header, n, 3 * h)]
        return n, size, last, sizes

    def _blocks(self, blob: bytes, at: int, head, count: int, dtype, what: str) -> bytes:
        n, size, last, sizes = head
        total = (n - 1) * size + (last or size) if n else 0
        self._check_size(total, count, dtype, what)
        if at + sum(sizes) > len(blob):
            raise fail(VtpError, self.path, f"VTP {what}: compressed blocks of {sum(sizes)} bytes announced, "
                                  f"{len(blob) - at} there")
        if total > _RATIO * max(sum(sizes), 1):
            raise fail(VtpError, self.path, f"VTP {what}: {total} bytes announced from {sum(sizes)} compressed: "
                                  "more than compression can give")
        out = []
        for k, c in enumerate(sizes):
            want = (last or size) if k == n - 1 else size
            try:
                piece = self.inflate().decompress(blob[at:at + c], want + 1)
            except (zlib.error, lzma.LZMAError) as e:
                raise fail(VtpError, self.path, f"VTP {what}: compressed block {k} cannot be inflated ({e})") from None
            if len(piece) != want:
                raise fail(VtpError, self.path, f"VTP {what}: compressed block {k} gives {len(piece)} bytes, "
                                      f"{want} announced")
            out.append(piece)
            at += c
        return b"".join(out)

    def _check_size(self, size: int, count: int, dtype, what: str):
        if size != count * dtype.itemsize:
            raise fail(VtpError, self.path, f"VTP {what}: {size} bytes announced, {count} values of "
                                  f"{dtype.itemsize} bytes expected")


def _chars(nbytes: int) -> int:
    """Base64 characters that encode `nbytes` bytes."""
    return -(-nbytes // 3) * 4


def _count(path, attrs, key, what):
    text = attrs.get(key, "0")
    if not text.isdigit():
        raise fail(VtpError, path, f"VTP {what}: {key}='{text[:20]}': expected a non-negative integer")
    return int(text)


def _cells(path, dec, piece, k, name, points):
    """Triangles of one piece's Polys or Strips."""
    cells = _count(path, piece["attrs"], f"NumberOf{name}", f"piece {k}")
    conn_a, off_a = piece.get((name, "connectivity")), piece.get((name, "offsets"))
    if cells == 0:
        return np.zeros((0, 3), np.int64)
    if conn_a is None or off_a is None:
        raise fail(VtpError, path, f"VTP piece {k}: {cells} {name} without 'connectivity' and 'offsets' arrays")
    ends = _as_int(path, dec.values(off_a, cells, f"piece {k} {name} offsets"), f"piece {k} {name} offsets")
    if (ends < 0).any() or (np.diff(ends) < 0).any():
        raise fail(VtpError, path, f"VTP piece {k}: {name} offsets must not fall (nor be negative)")
    conn = _as_int(path, dec.values(conn_a, int(ends[-1]), f"piece {k} {name} connectivity"),
                   f"piece {k} {name} connectivity")
    offsets = np.r_[0, ends]
    cut = polygons if name == "Polys" else strips
    return cut(VtpError, path, conn, offsets, points, f"VTP piece {k} {name[:-1].lower()}")


def _as_int(path, values, what):
    if values.dtype.kind == "f":
        bad = integers(values)
        if bad >= 0:
            raise fail(VtpError, path, f"VTP {what}: value {bad} is not an integer")
    return values.astype(np.int64)


def read(path: str, data: bytes) -> CourseMesh:
    """The CourseMesh in the VTP bytes `data` of `path`."""
    doc, tail = _parse(path, data)
    if doc.root.get("type") != "PolyData":
        raise fail(VtpError, path, f"VTP: VTKFile type '{str(doc.root.get('type'))[:30]}': expected PolyData")
    if not doc.pieces:
        raise fail(VtpError, path, "VTP: no <Piece> in <PolyData>")
    encoding = (doc.appended or {}).get("encoding", "raw")
    if encoding not in ("raw", "base64"):
        raise fail(VtpError, path, f"VTP: AppendedData encoding '{encoding[:20]}': expected raw or base64")
    dec = _Decoder(path, doc.root, tail, encoding)
    points, normals, faces, base = [], [], [], 0
    for k, piece in enumerate(doc.pieces):
        n = _count(path, piece["attrs"], "NumberOfPoints", f"piece {k}")
        if n and piece.get("Points") is None:
            raise fail(VtpError, path, f"VTP piece {k}: {n} points without a <Points> array")
        comps = piece["Points"].attrs.get("NumberOfComponents", "1") if n else "3"
        if comps != "3":
            raise fail(VtpError, path, f"VTP piece {k}: Points with {comps[:10]} components: expected 3")
        p = dec.values(piece["Points"], 3 * n, f"piece {k} points") if n else np.zeros(0)
        points.append(np.asarray(p, np.float64).reshape(-1, 3))
        if piece.get("Normals") is not None and piece["Normals"].attrs.get("NumberOfComponents") == "3":
            normals.append(np.asarray(dec.values(piece["Normals"], 3 * n, f"piece {k} normals"),
                                      np.float64).reshape(-1, 3))
        else:
            normals.append(None)  # type: ignore[arg-type]
        for name in _CELLS:
            faces.append(_cells(path, dec, piece, k, name, n) + base)
        base += n
    given = None if any(x is None for x in normals) else np.concatenate(normals)
    return finish(VtpError, path, np.concatenate(points), np.concatenate(faces), given)
