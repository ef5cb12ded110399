"""STL (stereolithography), binary and ASCII, read and checked; equal corners welded into points.

Binary: an 80-byte header, a triangle count, 50 bytes per triangle; the file's size must be
exactly what the count says.  ASCII: `solid NAME`, then facets of exactly `facet normal nx ny
nz`, `outer loop`, three `vertex x y z`, `endloop`, `endfacet`, and `endsolid`; more solids
may follow.  STL stores each triangle's corners apart: corners with equal coordinates become
one point (in order of first appearance), so the mesh is connected and its normals are
computed with angle weights (the facet normals are not vertex normals).
"""
from __future__ import annotations

import numpy as np

from ..errors import StlError
from ..mesh import CourseMesh, weld
from ._common import fail, finish
from ._text import TokenError, take

__all__ = ["read"]

_FACET = (b"facet", b"normal", None, None, None, b"outer", b"loop",
          b"vertex", None, None, None, b"vertex", None, None, None, b"vertex", None, None, None,
          b"endloop", b"endfacet")
_NUMBERS = [i for i, w in enumerate(_FACET) if w is None]
_CORNERS = _NUMBERS[3:]


def _is_binary(data: bytes) -> bool:
    if len(data) < 84:
        return False
    count = int.from_bytes(data[80:84], "little")
    return len(data) == 84 + 50 * count


def _binary(path: str, data: bytes) -> tuple[np.ndarray, list]:
    count = int.from_bytes(data[80:84], "little")
    rec = np.frombuffer(data, np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")]),
                        count=count, offset=84)
    return rec["v"].astype(np.float64), [lambda k: f" (byte {84 + 50 * k})"]


def _ascii(path: str, data: bytes):
    """(corners (m, 3, 3), where) from the ASCII solids."""
    lines = data.split(b"\n")
    corners, starts = [], []
    no, total = 0, len(lines)
    while no < total:
        words = lines[no].split()
        if not words:
            no += 1
            continue
        if words[0] != b"solid":
            raise _line_error(path, no, "expected 'solid NAME'", words)
        no += 1
        body_start = no
        end = next((i for i in range(no, total) if lines[i].split()[:1] == [b"endsolid"]), None)
        if end is None:
            raise fail(StlError, path, f"ASCII STL: the solid that starts on line {body_start} has no 'endsolid' line")
        corners.append(_facets(path, lines, body_start, end))
        starts.append(body_start)
        no = end + 1
    if not corners:
        raise fail(StlError, path, "ASCII STL without a 'solid'")
    return np.concatenate(corners), [None]



def _facets(path, lines, first, end):
    """The corners of the facets on lines first..end-1, each word in its place (checked in
    NumPy over all words at once; a file that fails is walked line by line to name the line)."""
    words = b"\n".join(lines[first:end]).split()
    if len(words) % len(_FACET):
        _find_bad(path, lines, first, end)
    table = np.array(words, dtype=object).reshape(-1, len(_FACET))
    for i, w in enumerate(_FACET):
        if w is not None and not (table[:, i] == w).all():
            _find_bad(path, lines, first, end)
    try:
        values, _, _ = take(b" ".join(table[:, _CORNERS].ravel().tolist()), 0)
    except TokenError:
        _find_bad(path, lines, first, end)
    return values.reshape(-1, 3, 3)


def _find_bad(path, lines, first, end):
    """Name the first line of lines first..end-1 out of place (the error path); always raises."""
    expect = [(b"facet", 5), (b"outer", 2), (b"vertex", 4), (b"vertex", 4), (b"vertex", 4),
              (b"endloop", 1), (b"endfacet", 1)]
    k = 0
    for no in range(first, end):
        words = lines[no].split()
        if words:
            want, n = expect[k]
            ok = words[0] == want and len(words) == n and (want != b"facet" or words[1] == b"normal") \
                and (want != b"outer" or words[1] == b"loop")
            if ok and want in (b"facet", b"vertex"):
                try:
                    take(b" ".join(words[-3:]), 0)
                except TokenError:
                    ok = False
            if not ok:
                shown = {b"facet": "'facet normal nx ny nz'", b"outer": "'outer loop'",
                         b"vertex": "'vertex x y z'", b"endloop": "'endloop'", b"endfacet": "'endfacet'"}
                raise _line_error(path, no, f"expected {shown[want]}"
                                  + (" or 'endsolid'" if k == 0 else ""), words)
            k = (k + 1) % len(expect)
    raise StlError(path, end + 1, None, "ASCII STL: 'endsolid' in the middle of a facet")


def _line_error(path, no, message, words):
    found = b" ".join(words).decode("utf-8", "replace")[:40]
    return StlError(path, no + 1, None, f"ASCII STL: {message}, found '{found}'")


def read(path: str, data: bytes) -> CourseMesh:
    """The CourseMesh in the STL bytes `data` of `path`."""
    if _is_binary(data):
        corners, (where,) = _binary(path, data)
    elif data.lstrip()[:5] == b"solid":
        corners, (where,) = _ascii(path, data)
    else:
        size = 84 + 50 * int.from_bytes(data[80:84], "little") if len(data) >= 84 else 84
        raise fail(StlError, path, f"binary STL of the wrong size: its count announces {size} bytes, the file "
                         f"has {len(data)}", kind="count")
    flat = corners.reshape(-1, 3)
    bad = ~np.isfinite(flat).all(axis=1)
    if bad.any():
        k = int(np.argmax(bad)) // 3
        raise fail(StlError, path, f"STL triangle {k}{'' if where is None else where(k)}: a NaN or infinite "
                         "coordinate: expected finite numbers", kind="finite")
    first, ids = weld(flat, rel_tol=0)
    return finish(StlError, path, flat[first], ids.reshape(-1, 3))
