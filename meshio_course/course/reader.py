"""The course format's reader: `read`, `warm_up`, `open_mesh` (`files.open_mesh` raising a
CourseFormatError), `sniff_wavefront`, and every message of a `CourseFormatError`.

The format (the lecture's `teapot.obj`): a header `n m`, then n vertex lines `x y z`, n
normal lines (optional), and m face lines `i j k`; the token rules are in `tokens`.  The
file is streamed in chunks (`stream`) through one engine, chosen by the file's size, so
memory stays near the size of the arrays and a progress callback can cancel.
"""
from __future__ import annotations

import io
import os
from collections.abc import Callable
from typing import BinaryIO

import numpy as np

from .. import files
from ..errors import CourseFormatError, ReadCancelled
from ..mesh import CourseMesh, settle_given
from . import stream
from .tokens import line_col, token_text

__all__ = ["read", "warm_up", "open_mesh", "sniff_wavefront", "check_head", "settle_base",
           "check_index_base"]

_INT64_MAX = np.iinfo(np.int64).max
_WAVEFRONT_KEYWORDS = {b"v", b"vn", b"vt", b"vp", b"f", b"o", b"g", b"s", b"l",
                       b"mtllib", b"usemtl"}


def open_mesh(path: str | os.PathLike[str]) -> BinaryIO:
    """`files.open_mesh` for the course reader: what cannot be a mesh file is a CourseFormatError
    (the reader that was asked refuses it; the shared read agrees on that class)."""
    return files.open_mesh(path, CourseFormatError)


def check_index_base(index_base: int | None) -> None:
    """The ValueError for an `index_base` argument other than 0, 1 or None."""
    if index_base not in (None, 0, 1):
        raise ValueError(f"index_base must be 0, 1 or None, got {index_base!r}")


def settle_base(n: int, m: int, lo: float, hi: float, index_base: int | None) -> tuple[int, list[str]]:
    """(base, warnings): the index base of a file of n vertices and m faces whose face indices
    run from `lo` to `hi`, the one rule of every course reader.  `index_base` 0 or 1 is taken as
    asked; None detects: 1-based when the indices run from 1 to n, else 0-based, with a warning
    where the smallest index is neither 0 nor (with n the largest) 1."""
    check_index_base(index_base)
    if index_base is not None:
        return index_base, []
    if m and lo == 1 and hi == n:
        return 1, []
    if m and lo != 0:
        return 0, [f"index base unclear (smallest index {lo:.0f}, largest {hi:.0f}, "
                   f"{n} vertices): read as 0-based"]
    return 0, []


def _first_word(head: bytes) -> bytes:
    for raw in head.splitlines():
        line = raw.split(b"#", 1)[0].split(b"//", 1)[0].strip()
        if line:
            return line.split()[0]
    return b""


def sniff_wavefront(head: bytes) -> bool:
    """True when the first meaningful word of `head` is a Wavefront OBJ keyword."""
    return _first_word(head) in _WAVEFRONT_KEYWORDS


def _looks_binary(head: bytes) -> int:
    """Offset of the first byte that makes `head` binary, or -1 when it looks like text."""
    nul = head.find(b"\x00")
    if nul >= 0:
        return nul
    sample = head[:4096]
    if not sample:
        return -1
    arr = np.frombuffer(sample, dtype=np.uint8)
    odd = (arr < 9) | ((arr > 13) & (arr < 32)) | (arr == 127)
    if odd.mean() > 0.05:
        return int(np.argmax(odd))
    try:
        sample.decode("utf-8")
    except UnicodeDecodeError as e:
        if e.start < len(sample) - 4:  # a cut multi-byte character at the end is fine
            return e.start
    return -1


def _describe(k: int, n: int, m: int, with_normals: bool | None) -> str:
    """What body token number k is (for messages); with_normals None: not known yet."""
    axes = "xyz"
    if k < 3 * n:
        return f"coordinate {axes[k % 3]} of vertex {k // 3}"
    if with_normals is None:      # the section is known only once all numbers are counted
        return f"number {k + 1} after the header (a normal component or a face index)"
    k -= 3 * n
    if with_normals and k < 3 * n:
        return f"component {axes[k % 3]} of normal {k // 3}"
    if with_normals:
        k -= 3 * n
    return f"index {k % 3 + 1} of face {k // 3}"


class _Reader:
    """One read of one file: the stream through its engine, the checks, the errors."""

    def __init__(self, path: str, progress: Callable[[int, int], object] | None):
        self.path = os.fspath(path)
        self.progress = progress
        self.engine = stream.engine_for(0)

    # -- errors -------------------------------------------------------------
    def _whole(self) -> bytes:
        with open_mesh(self.path) as f:
            data = f.read()
        if data.startswith(b"\xef\xbb\xbf"):
            data = b"   " + data[3:]
        return data

    def error_at_token(self, body_index: int, message: str, kind: str, show: bool = True) -> CourseFormatError:
        """The error at token `body_index` of the body (-2, -1: the header's), with its text."""
        data = self._whole()
        start, _ = self.engine.locate_token(np.frombuffer(data, np.uint8), body_index + 2)
        line, col = line_col(data, int(start))
        if show:
            message = f"{message}, found '{token_text(data, int(start))}'"
        return CourseFormatError(self.path, line, col, message, kind)

    def error_at_offset(self, data: bytes, offset: int, message: str, kind: str) -> CourseFormatError:
        line, col = line_col(data, offset)
        return CourseFormatError(self.path, line, col, message, kind)

    def error_at_end(self, message: str, kind: str) -> CourseFormatError:
        data = self._whole()
        line, _ = line_col(data, len(data))
        return CourseFormatError(self.path, line, None, message, kind)

    def not_a_number(self, piece: np.ndarray, bad: stream.TokenError, base_index: int,
                     describe: Callable[[int], str]) -> CourseFormatError:
        """The error for the token of `piece` that is not a number."""
        k = bad.count + base_index
        what = describe(k) if k >= 0 else "header"
        text = token_text(piece[bad.offset:bad.offset + 25].tobytes(), 0)
        return self.error_at_token(k, f"{what}: expected a number, found '{text}'", "header" if k < 0 else "number",
                                   show=False)

    # -- streaming ------------------------------------------------------------
    def read(self, index_base: int | None) -> CourseMesh:
        path = self.path
        f = open_mesh(path)
        with f:
            total = os.fstat(f.fileno()).st_size
            self.engine = stream.engine_for(total)
            self.check_head(f.read(65536))
            f.seek(0)
            n, m, out, count, nonint = self.scan(f, total)
        short, full = 3 * n + 3 * m, 6 * n + 3 * m
        if count == full:
            with_normals = True
        elif count == short:
            with_normals = False
        else:
            if count < short:
                msg = (f"not enough numbers for {n} vertices and {m} faces: expected {full} "
                       f"(with normals) or {short} (without) after the header, found {count}")
                raise self.error_at_end(msg, "count")
            if count > full:
                raise self.error_at_token(full, f"extra data after the {m} faces: expected "
                                          f"{full} numbers after the header, found {count}", "count")
            raise self.error_at_token(short, f"expected {full} numbers after the header (with "
                                      f"normals) or {short} (without) for {n} vertices and {m} "
                                      f"faces, found {count}: number {short + 1}, here, is the first "
                                      "beyond the count without normals", "count", show=False)
        return self.build(out, n, m, with_normals, nonint, index_base)

    def check_head(self, head_bytes: bytes) -> None:
        """The checks of the file's first bytes: not empty, not binary, not Wavefront OBJ."""
        path = self.path
        if head_bytes.startswith(b"\xef\xbb\xbf"):
            head_bytes = b"   " + head_bytes[3:]
        if not head_bytes.strip():
            raise CourseFormatError(path, 1, 1, "empty file: expected a header line 'n m' "
                                    "(number of vertices and faces)", "empty")
        bad = _looks_binary(head_bytes)
        if bad >= 0:
            raise self.error_at_offset(head_bytes, bad, "binary data: expected a course mesh text "
                                       "file (a line 'n m' followed by numbers)", "binary")
        if sniff_wavefront(head_bytes):
            raise CourseFormatError(path, None, None,
                                    "this is a Wavefront OBJ file (v/vn/f lines), not the course "
                                    "format ('n m' then numbers); convert it with "
                                    "'course-mesh convert' or read it with meshio_course.load_any", "format")

    def header(self, head: np.ndarray, head_nonint: Callable[[int], bool]) -> tuple[int, int]:
        """(n, m) from the two header values, or the error that names the bad one."""
        for k in range(2):
            v = head[k]
            what = "number of vertices n" if k == 0 else "number of faces m"
            if head_nonint(k) or not (np.isfinite(v) and v >= 0 and v == int(v)):
                raise self.error_at_token(k - 2, f"header: expected a non-negative integer ({what})", "header")
            if v > 2.0 ** 53:
                raise self.error_at_token(k - 2, f"header: the {what} is larger than any file can hold "
                                          "(2^53 at most)", "header")
        return int(head[0]), int(head[1])

    def no_header(self, count: int) -> CourseFormatError:
        return CourseFormatError(self.path, 1, 1, "expected a header line 'n m' (number of "
                                 f"vertices and faces), found {count} number(s)", "header")

    def run(self, tokens: stream.Tokens, piece: np.ndarray, pos: int, base_index: int,
            describe: Callable[[int], str]) -> int:
        try:
            return tokens.run(piece, pos)
        except stream.TokenError as bad:
            raise self.not_a_number(piece, bad, base_index, describe) from None

    def scan(self, f, total: int):
        """(n, m, values, count, nonint): the file through the engine, chunk by chunk."""
        pieces = stream.chunks(f, total)
        # the header: two non-negative integers, in however many pieces comments push it to
        head = np.zeros(2)
        state = stream.Tokens(self.engine, head, stop=2)
        for piece, done in pieces:
            pos = self.run(state, piece, 0, -2, lambda k: "header")
            if state.count >= 2:
                break
            self.report(done, total)
        else:
            raise self.no_header(state.count)
        n, m = self.header(head, state.not_integer)
        # a file of B bytes holds at most B/2 + 1 numbers: never allocate beyond that
        out = np.empty(min(6 * n + 3 * m, total // 2 + 1), dtype=np.float64)
        body = stream.Tokens(self.engine, out, stop=_INT64_MAX,
                             marks=(min(3 * n, _INT64_MAX), min(6 * n, _INT64_MAX)))
        describe = lambda k: _describe(k, n, m, None)  # noqa: E731
        self.run(body, piece, pos, 0, describe)
        self.report(done, total)
        for piece, done in pieces:
            self.run(body, piece, 0, 0, describe)
            self.report(done, total)
        marks = body.marks

        def nonint(start):
            return int(marks[2] if start == 3 * n else marks[3])
        return n, m, out, body.count, nonint

    def report(self, done: int, total: int) -> None:
        if self.progress is not None and self.progress(done, total) is False:
            raise ReadCancelled(self.path)

    # -- validation -----------------------------------------------------------
    def build(self, out, n, m, with_normals, nonint, index_base) -> CourseMesh:
        points = out[:3 * n].reshape(n, 3)
        bad = ~np.isfinite(points)
        if bad.any():
            k = int(np.argmax(bad.ravel()))
            kind = "NaN" if np.isnan(points.ravel()[k]) else "infinite"
            raise self.error_at_token(k, f"{kind} {_describe(k, n, m, with_normals)}: "
                                      "expected a finite number", "finite")
        fstart = 6 * n if with_normals else 3 * n
        bad = nonint(fstart)
        if bad >= 0:
            raise self.error_at_token(bad, f"{_describe(bad, n, m, with_normals)}: "
                                      "expected an integer vertex index", "index")
        fvals = out[fstart:fstart + 3 * m]
        badpos, lo, hi = self.engine.index_stats(fvals)
        if badpos >= 0:
            raise self.error_at_token(fstart + int(badpos), f"{_describe(fstart + int(badpos), n, m, with_normals)}: "
                                      "expected an integer vertex index", "index")
        base, warnings = settle_base(n, m, lo, hi, index_base)
        if m and (lo - base < 0 or hi - base >= n):
            rel = fvals - base
            k = int(np.argmax((rel < 0) | (rel >= n)))
            expect = (f"expected {base}..{n - 1 + base} ({base}-based)" if n
                      else "the file has no vertices")
            raise self.error_at_token(fstart + k, f"face {k // 3}: vertex index out of range: "
                                      + expect, "index")
        self.engine.to_indices_inplace(fvals, base)       # in the float64 buffer's own memory
        faces = fvals.view(np.int64).reshape(m, 3)
        normals, said = settle_given(points, faces, out[3 * n:6 * n].reshape(n, 3) if with_normals else None)
        warnings += said
        return CourseMesh(points, faces, normals, index_base=base, normals_given=with_normals,
                          warnings=warnings, path=self.path, weighting="angle")


def read(path: str | os.PathLike[str], *, index_base: int | None = None,
         progress: Callable[[int, int], object] | None = None) -> CourseMesh:
    """Read a course-format mesh.

    index_base: None (detect: 1-based when the indices run from 1 to n, else 0-based),
    0 or 1.  progress: optional callable(done_bytes, total_bytes); returning False
    cancels the read with ReadCancelled.  Raises CourseFormatError on bad input.
    """
    return _Reader(os.fspath(path), progress).read(index_base)


def check_head(path: str | os.PathLike[str]) -> int:
    """The size of the course file at `path`, after `read`'s checks of its first 64 KiB (it
    opens, it is not empty, not binary, not Wavefront OBJ): the CourseFormatError `read` raises."""
    reader = _Reader(os.fspath(path), None)
    with open_mesh(reader.path) as f:
        reader.check_head(f.read(65536))
        return os.fstat(f.fileno()).st_size


def warm_up() -> None:
    """Load the compiled engine now: numba's import and its cached machine code take over a
    second, which the first large file read would otherwise wait through before its progress
    first moves.  For a background thread of a program that will read large files."""
    data = b"3 1\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0 0 1\n0 0 1\n0 1 2\n"
    reader = _Reader("<warm-up>", None)
    reader.engine = stream.engine_for(stream.SMALL_FILE + 1)
    n, m, out, _count, nonint = reader.scan(io.BytesIO(data), len(data))
    reader.build(out, n, m, True, nonint, None)
