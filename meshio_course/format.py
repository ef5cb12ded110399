"""The course mesh format: `read`, `write` and `CourseFormatError`.

The format (the lecture's `teapot.obj`): a header `n m`, then n vertex lines
`x y z`, n normal lines (optional), and m face lines `i j k`.  Tokens are
separated by any whitespace; `#` and `//` start comments to the end of the line.
Files over `SMALL_FILE` are streamed in chunks through the compiled tokenizer
(`_scan`), so memory stays near the size of the arrays and a progress callback can
cancel; smaller ones are split by Python, with the same rules and errors.  Every
message of a `CourseFormatError` is written in this module.
"""
from __future__ import annotations

import importlib.util
import io
import os
import re
import stat

import numpy as np

from .files import atomic_path
from .mesh import CourseMesh, settle_given

__all__ = ["read", "write", "warm_up", "CourseFormatError", "ReadCancelled", "sniff_wavefront", "open_mesh"]

CHUNK = 8 << 20
# files up to this size are tokenised without the compiled kernel (numba is slow to load)
SMALL_FILE = 1 << 20
_COMMENT = re.compile(rb"(?:#|//)[^\r\n]*")
_NUMBER = re.compile(rb"[+-]?(?:(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?|(?i:infinity|inf|nan))")
_INTEGER = re.compile(rb"[+-]?\d+")
_ONLY_NUMBER_CHARS = re.compile(rb"[0-9eE.+\-\s]*")
_NOT_INTEGER_CHARS = re.compile(rb"[^0-9+\-\s]")
_SLOW_CAP = 1 << 16
# a token ends at whitespace, '#' or '//' (as in _scan); comments run to the end of the line
_TOKEN_OR_COMMENT = re.compile(rb"(?:#|//)[^\r\n]*|(?:[^\s#/]|/(?!/))+")
_INT64_MAX = np.iinfo(np.int64).max
_WAVEFRONT_KEYWORDS = {b"v", b"vn", b"vt", b"vp", b"f", b"o", b"g", b"s", b"l",
                       b"mtllib", b"usemtl"}


class CourseFormatError(ValueError):
    """Bad course-format input: carries `path`, `line`, `col` and `message`."""

    def __init__(self, path, line, col, message):
        self.path = os.fspath(path) if path is not None else "<input>"
        self.line = line
        self.col = col
        self.message = message
        where = self.path
        if line is not None:
            where += f":{line}"
            if col is not None:
                where += f":{col}"
        super().__init__(f"{where}: {message}")


class ReadCancelled(Exception):
    """The progress callback asked the reader to stop."""


def open_mesh(path):
    """`path` opened for reading in binary, or a CourseFormatError for what cannot be a mesh
    file: a missing path, a folder, a device, a FIFO or a socket.  The path is opened without
    blocking and then checked, so a FIFO with no writer is refused, not waited on."""
    path = os.fspath(path)
    flags = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_CLOEXEC", 0)
    try:
        fd = os.open(path, flags)
    except FileNotFoundError:
        raise CourseFormatError(path, None, None, "no such file") from None
    except IsADirectoryError:
        raise CourseFormatError(path, None, None, "is a folder, not a mesh file") from None
    except OSError as e:
        raise CourseFormatError(path, None, None, f"cannot open: {e.strerror}") from None
    mode = os.fstat(fd).st_mode
    if not stat.S_ISREG(mode):
        os.close(fd)
        if stat.S_ISDIR(mode):
            raise CourseFormatError(path, None, None, "is a folder, not a mesh file")
        raise CourseFormatError(path, None, None, "not a regular file (a device, pipe or socket): "
                                "expected a mesh file")
    return os.fdopen(fd, "rb")


def _line_col(data: bytes, offset: int) -> tuple[int, int]:
    """(line, column), 1-based, of byte `offset` of `data`; a line ends at LF, CR LF or a lone CR."""
    head = data[:offset]
    line = head.count(b"\n") + head.count(b"\r") - head.count(b"\r\n") + 1
    cr = head.rfind(b"\r")
    if cr == len(head) - 1 and data[offset:offset + 1] == b"\n":
        cr = head.rfind(b"\r", 0, cr)                # the CR of a CR LF that offset splits
        line -= 1
    start = max(head.rfind(b"\n"), cr) + 1
    return line, offset - start + 1


def _locate_token(data: bytes, target: int) -> tuple[int, int, int, int]:
    """(line, col, start, end) of token number `target` (header included), as _scan.locate_token."""
    count = 0
    for match in _TOKEN_OR_COMMENT.finditer(data):
        if match.group().startswith((b"#", b"//")):
            continue
        if count == target:
            line, col = _line_col(data, match.start())
            return line, col, match.start(), match.end()
        count += 1
    line, col = _line_col(data, len(data))
    return line, col, len(data), len(data)


def _tokenizer():
    """The streaming tokenizer, imported on first use: the compiled one (numba is slow to load,
    which a small file, split by Python, never needs), or where numba cannot be imported
    (ParaView's own Python) the NumPy one, with the same rules, errors and progress."""
    if importlib.util.find_spec("numba") is None:
        from . import _scan_numpy
        return _scan_numpy
    from . import _scan
    return _scan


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
    def __init__(self, path, progress):
        self.path = os.fspath(path)
        self.progress = progress

    # -- errors -------------------------------------------------------------
    def _whole(self) -> bytes:
        with open_mesh(self.path) as f:
            data = f.read()
        if data.startswith(b"\xef\xbb\xbf"):
            data = b"   " + data[3:]
        return data

    def error_at_token(self, body_index: int, message: str, show=True):
        """The error at token `body_index` of the body (-2, -1: the header's), with its text.
        Small files are searched by Python (no numba to load), large ones by the compiled kernel."""
        data = self._whole()
        if self.compiled:
            line, col, start, end = _tokenizer().locate_token(np.frombuffer(data, np.uint8), body_index + 2)
        else:
            line, col, start, end = _locate_token(data, body_index + 2)
        if show:
            text = data[start:min(end, start + 24)].decode("utf-8", "replace")
            message = f"{message}, found '{text}'"
        return CourseFormatError(self.path, int(line), int(col), message)

    def error_at_offset(self, data: bytes, offset: int, message: str):
        line, col = _line_col(data, offset)
        return CourseFormatError(self.path, line, col, message)

    def error_at_end(self, message: str):
        data = self._whole()
        line, _ = _line_col(data, len(data))
        return CourseFormatError(self.path, line, None, message)

    # -- streaming ------------------------------------------------------------
    def chunks(self, f, total):
        """Yield (uint8 view, done_bytes) pieces ending on a line break (the last: at EOF).

        One reusable buffer: each view is only valid until the next piece is asked for.
        """
        buf = bytearray(min(CHUNK, total + 4096))
        keep = 0                   # bytes of an unfinished line carried to the front
        done = 0
        first = True
        while True:
            if keep == len(buf):   # a line longer than the buffer: move to a bigger one
                bigger = bytearray(2 * len(buf))
                bigger[:keep] = buf
                buf = bigger
            got = f.readinto(memoryview(buf)[keep:])
            size = keep + got
            arr = np.frombuffer(buf, dtype=np.uint8, count=size)
            if first and size >= 3 and bytes(arr[:3]) == b"\xef\xbb\xbf":
                buf[:3] = b"   "  # the byte-order mark: blank it, keeping offsets = columns
            first = False
            if got == 0:
                if size:
                    done += size
                    yield arr, done
                return
            cut = max(buf.rfind(b"\n", 0, size), buf.rfind(b"\r", 0, size)) + 1
            if cut == 0:
                keep = size
                continue
            done += cut
            yield arr[:cut], done
            rest = size - cut
            buf[:rest] = buf[cut:size]
            keep = rest

    def read(self, index_base):
        path = self.path
        f = open_mesh(path)
        with f:
            total = os.fstat(f.fileno()).st_size
            self.compiled = total > SMALL_FILE
            head_bytes = f.read(65536)
            f.seek(0)
            if head_bytes.startswith(b"\xef\xbb\xbf"):
                head_bytes = b"   " + head_bytes[3:]
            if not head_bytes.strip():
                raise CourseFormatError(path, 1, 1, "empty file: expected a header line 'n m' "
                                        "(number of vertices and faces)")
            bad = _looks_binary(head_bytes)
            if bad >= 0:
                raise self.error_at_offset(head_bytes, bad, "binary data: expected a course mesh text "
                                           "file (a line 'n m' followed by numbers)")
            if sniff_wavefront(head_bytes):
                raise CourseFormatError(path, None, None,
                                        "this is a Wavefront OBJ file (v/vn/f lines), not the course "
                                        "format ('n m' then numbers); convert it with "
                                        "'course-mesh convert' or read it with meshio_course.load_any")
            if not self.compiled:
                n, m, out, count, nonint = self.scan_small(f.read())
                self.report(total, total)
            else:
                n, m, out, count, nonint = self.scan_stream(f, total)
        short, full = 3 * n + 3 * m, 6 * n + 3 * m
        if count == full:
            with_normals = True
        elif count == short:
            with_normals = False
        else:
            if count < short:
                msg = (f"not enough numbers for {n} vertices and {m} faces: expected {full} "
                       f"(with normals) or {short} (without) after the header, found {count}")
                raise self.error_at_end(msg)
            if count > full:
                raise self.error_at_token(full, f"extra data after the {m} faces: expected "
                                          f"{full} numbers after the header, found {count}")
            raise self.error_at_token(short, f"expected {full} numbers after the header (with "
                                      f"normals) or {short} (without) for {n} vertices and {m} "
                                      f"faces, found {count}: number {short + 1}, here, is the first "
                                      "beyond the count without normals", show=False)
        return self.build(out, n, m, with_normals, nonint, index_base)

    def header(self, head, head_nonint):
        """(n, m) from the two header values, or the error that names the bad one."""
        for k in range(2):
            v = head[k]
            if head_nonint(k) or not (np.isfinite(v) and 0 <= v <= 2.0 ** 53 and v == int(v)):
                what = "number of vertices n" if k == 0 else "number of faces m"
                raise self.error_at_token(k - 2, f"header: expected a non-negative integer ({what})")
        return int(head[0]), int(head[1])

    def no_header(self, count):
        return CourseFormatError(self.path, 1, 1, "expected a header line 'n m' (number of "
                                 f"vertices and faces), found {count} number(s)")

    def scan_stream(self, f, total):
        """Large files: the compiled tokenizer over one reusable buffer, chunk by chunk."""
        stream = self.chunks(f, total)
        # the header: two non-negative integers, in however many pieces comments push it to
        head = np.zeros(2)
        state = _State(head, stop=2)
        for piece, done in stream:
            pos = state.run(self, piece, 0, base_index=-2, describe=lambda k: "header")
            if state.count >= 2:
                break
            self.report(done, total)
        else:
            raise self.no_header(state.count)
        n, m = self.header(head, state.kinds_bad)
        # a file of B bytes holds at most B/2 + 1 numbers: never allocate beyond that
        out = np.empty(min(6 * n + 3 * m, total // 2 + 1), dtype=np.float64)
        body = _State(out, stop=_INT64_MAX, marks=(min(3 * n, _INT64_MAX), min(6 * n, _INT64_MAX)))
        describe = lambda k: _describe(k, n, m, None)  # noqa: E731
        body.run(self, piece, pos, base_index=0, describe=describe)
        self.report(done, total)
        for piece, done in stream:
            body.run(self, piece, 0, base_index=0, describe=describe)
            self.report(done, total)
        marks = body.marks

        def nonint(start):
            return int(marks[2] if start == 3 * n else marks[3])
        return n, m, out, body.count, nonint

    def scan_small(self, data: bytes):
        """Small files: bytes.split and float(), with no compiled kernel to load.

        Accepts exactly what the compiled tokenizer accepts (`_NUMBER`); the rare
        file with other characters is checked token by token.
        """
        if data.startswith(b"\xef\xbb\xbf"):
            data = b"   " + data[3:]
        if b"#" in data or b"//" in data:
            data = _COMMENT.sub(b" ", data)
        tokens = data.split()
        if _ONLY_NUMBER_CHARS.fullmatch(data) is None:
            bad = next((k for k, t in enumerate(tokens) if _NUMBER.fullmatch(t) is None), None)
        else:
            bad = None
        try:
            values = np.array([float(t) for t in (tokens if bad is None else tokens[:bad])],
                              dtype=np.float64)
        except ValueError:
            bad = next(k for k, t in enumerate(tokens) if _NUMBER.fullmatch(t) is None)
            values = np.array([float(t) for t in tokens[:bad]], dtype=np.float64)
        if bad is not None and bad < 2 or len(values) < 2:
            if bad is not None and bad < 2:
                raise self.error_at_token(bad - 2, "header: expected a number")
            raise self.no_header(len(values))
        n, m = self.header(values[:2], lambda k: _INTEGER.fullmatch(tokens[k]) is None)
        if bad is not None:
            k = bad - 2
            raise self.error_at_token(k, f"{_describe(k, n, m, None)}: expected a number")
        body = tokens[2:]

        def nonint(start):
            faces = b" ".join(body[start:start + 3 * m])
            if _NOT_INTEGER_CHARS.search(faces) is None:
                return -1
            return start + next(k for k, t in enumerate(body[start:start + 3 * m])
                                if _INTEGER.fullmatch(t) is None)
        return n, m, values[2:], len(body), nonint

    def report(self, done, total):
        if self.progress is not None and self.progress(done, total) is False:
            raise ReadCancelled(self.path)

    # -- validation -----------------------------------------------------------
    def build(self, out, n, m, with_normals, nonint, index_base):
        warnings = []
        points = out[:3 * n].reshape(n, 3)
        bad = ~np.isfinite(points)
        if bad.any():
            k = int(np.argmax(bad.ravel()))
            kind = "NaN" if np.isnan(points.ravel()[k]) else "infinite"
            raise self.error_at_token(k, f"{kind} {_describe(k, n, m, with_normals)}: "
                                      "expected a finite number")
        fstart = 6 * n if with_normals else 3 * n
        bad = nonint(fstart)
        if bad >= 0:
            raise self.error_at_token(bad, f"{_describe(bad, n, m, with_normals)}: "
                                      "expected an integer vertex index")
        fvals = out[fstart:fstart + 3 * m]
        badpos, lo, hi = _index_stats(fvals, self.compiled)
        if badpos >= 0:
            raise self.error_at_token(fstart + int(badpos), f"{_describe(fstart + int(badpos), n, m, with_normals)}: "
                                      "expected an integer vertex index")
        if index_base is None:
            if m == 0 or lo == 0:
                base = 0
            elif lo == 1 and hi == n:
                base = 1
            else:
                base = 0
                warnings.append(f"index base unclear (smallest index {lo:.0f}, largest {hi:.0f}, "
                                f"{n} vertices): read as 0-based")
        elif index_base in (0, 1):
            base = index_base
        else:
            raise ValueError(f"index_base must be 0, 1 or None, got {index_base!r}")
        if m and (lo - base < 0 or hi - base >= n):
            rel = fvals - base
            k = int(np.argmax((rel < 0) | (rel >= n)))
            expect = (f"expected {base}..{n - 1 + base} ({base}-based)" if n
                      else "the file has no vertices")
            raise self.error_at_token(fstart + k, f"face {k // 3}: vertex index out of range: "
                                      + expect)
        faces = _to_indices(fvals, base, self.compiled).reshape(m, 3)
        normals, said = settle_given(points, faces, out[3 * n:6 * n].reshape(n, 3) if with_normals else None)
        warnings += said
        return CourseMesh(points, faces, normals, index_base=base, normals_given=with_normals,
                          warnings=warnings, path=self.path, weighting="angle")


def _index_stats(values, compiled: bool):
    """(first non-integral position or -1, min, max) of the float64 face values."""
    if compiled:
        return _tokenizer().index_stats(values)
    if values.size == 0:
        return -1, np.inf, -np.inf
    bad = np.flatnonzero(~((values == np.floor(values)) & (np.abs(values) < 9.0e15)))
    return (int(bad[0]) if bad.size else -1), float(values.min()), float(values.max())


def _to_indices(values, base: int, compiled: bool) -> np.ndarray:
    """int64 indices minus `base` in the float64 buffer's own memory (no second array)."""
    if compiled:
        _tokenizer().to_indices_inplace(values, base)
    else:
        values.view(np.int64)[:] = values.astype(np.int64) - base
    return values.view(np.int64)


class _State:
    """Tokenizer state carried across chunks."""

    def __init__(self, out, stop, marks=(0, 0)):
        self.out = out
        self.stop = stop
        self.count = 0
        self.marks = np.array([marks[0], marks[1], -1, -1], dtype=np.int64)
        self.slow_idx = np.empty(_SLOW_CAP, dtype=np.int64)
        self.slow_start = np.empty(_SLOW_CAP, dtype=np.int64)
        self.slow_end = np.empty(_SLOW_CAP, dtype=np.int64)

    def kinds_bad(self, k):
        return self.marks[2] >= 0 and self.marks[2] <= k

    def run(self, reader, arr, pos, base_index, describe):
        _scan = _tokenizer()
        end = arr.shape[0]
        while True:
            status, pos, self.count, n_slow, err = _scan.scan(
                arr, pos, end, self.out, self.count, self.stop, _scan._POW10,
                self.slow_idx, self.slow_start, self.slow_end, 0, self.marks)
            cap = self.out.shape[0]
            for j in range(n_slow):
                k = self.slow_idx[j]
                if k < cap:
                    self.out[k] = float(bytes(arr[self.slow_start[j]:self.slow_end[j]]))
            if status == _scan.BAD_TOKEN:
                k = self.count + base_index
                what = describe(k) if k >= 0 else "header"
                # where the bad token starts, from the start of the whole file
                text_end = err
                while text_end < end and not (arr[text_end] == 32 or 9 <= arr[text_end] <= 13 or arr[text_end] == 35
                                              or (arr[text_end] == 47 and text_end + 1 < end
                                                  and arr[text_end + 1] == 47)):     # a token ends at '#', '//'
                    text_end += 1
                text = bytes(arr[err:min(text_end, err + 24)]).decode("utf-8", "replace")
                raise reader.error_at_token(k, f"{what}: expected a number, found '{text}'",
                                            show=False)
            if status != _scan.SLOW_FULL:
                return pos


def read(path, *, index_base=None, progress=None) -> CourseMesh:
    """Read a course-format mesh.

    index_base: None (detect: 1-based when the indices run from 1 to n, else 0-based),
    0 or 1.  progress: optional callable(done_bytes, total_bytes); returning False
    cancels the read with ReadCancelled.  Raises CourseFormatError on bad input.
    """
    return _Reader(path, progress).read(index_base)


def warm_up() -> None:
    """Load the compiled tokenizer now: numba's import and its cached machine code take over a
    second, which the first large file read would otherwise wait through before its progress
    first moves.  For a background thread of a program that will read large files."""
    data = b"3 1\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0 0 1\n0 0 1\n0 1 2\n"
    reader = _Reader("<warm-up>", None)
    reader.compiled = True
    n, m, out, _count, nonint = reader.scan_stream(io.BytesIO(data), len(data))
    reader.build(out, n, m, True, nonint, None)


def _format_rows(a: np.ndarray, fmt: str, out, rows=65536, prefix=""):
    line = prefix + " ".join([fmt] * a.shape[1]) + "\n"
    for i in range(0, a.shape[0], rows):
        block = a[i:i + rows]
        out.write((line * block.shape[0]) % tuple(block.ravel().tolist()))


def write(path, mesh, *, precision: int = 6, normals: bool = True) -> None:
    """Write `mesh` in the course format, 0-based, `precision` significant digits.

    Written to a temporary file in the same folder and renamed, so a failed write
    never leaves a partial file behind.
    """
    path = os.fspath(path)
    with atomic_path(path, ".tmp") as tmp:
        with open(tmp, "w", encoding="ascii", newline="\n") as f:
            f.write(f"{mesh.n_points} {mesh.n_faces}\n")
            _format_rows(mesh.points, f"%.{precision}g", f)
            if normals:
                _format_rows(mesh.normals, f"%.{precision}g", f)
            _format_rows(mesh.faces, "%d", f)
