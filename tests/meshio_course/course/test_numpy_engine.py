"""The NumPy engine against the compiled one: the same statuses, counts, error offsets,
values (bit for bit), marks and token locations on random text, good and bad."""
from __future__ import annotations

import numpy as np
import pytest

from meshio_course.course import compiled, numpy_engine
from meshio_course.course.tokens import POW10, SLOW_FULL

GOOD = ["0", "1", "-2.5", "+.5", "5.", "1e3", "1E-3", "-1.25e+02", "0.1", "-0", "007", "-0.0",
        "3.141592653589793238462643", "1e-310", "123456789012345678901234", "9007199254740993",
        "2.2250738585072011e-308", "nan", "-Inf", "infinity", "NaN", "12345678901234567",
        "0.000000000000000000001234", "1e400", "-9.97231e-09", "40.6266", "18"]
BAD = ["abc", "1.2.3", "--1", "1-2", "+", ".", "1e", "e5", "1e5.3", "1/2", "infin", "nanx",
       "1_0", "0x10", "\u00e9".encode().decode("latin-1"), "1e+", "+-1"]
SEPARATORS = [" ", "\n", "\r\n", "\t", "  ", "\r", " # a comment 1 2\n", "// c\n", "#\n",
              "\n\n", " // x y\r\n"]


def _text(rng, n, bad_rate):
    parts = []
    for _ in range(n):
        pool = BAD if rng.random() < bad_rate else GOOD
        parts.append(pool[rng.integers(len(pool))])
        if rng.random() < 0.05:
            parts.append("#glued 5 6" if rng.random() < 0.5 else "//glued")
        parts.append(SEPARATORS[rng.integers(len(SEPARATORS))])
    return "".join(parts).encode("latin-1")


def _run(module, data, stop, cap, marks):
    buf = np.frombuffer(data, dtype=np.uint8)
    out = np.full(cap, -7.0)
    m = np.array([marks[0], marks[1], -1, -1] + [-1] * (len(marks) > 2), dtype=np.int64)
    slow = [np.empty(1 << 16, dtype=np.int64) for _ in range(3)]
    count, pos = 0, 0
    while True:
        status, pos, count, n_slow, err = module.scan(buf, pos, buf.shape[0], out, count, stop,
                                                      POW10, *slow, 0, m)
        for j in range(n_slow):
            k = slow[0][j]
            if k < cap:
                out[k] = float(bytes(buf[slow[1][j]:slow[2][j]]))
        if status != SLOW_FULL:
            return status, pos, count, err, out, m


@pytest.mark.slow
@pytest.mark.parametrize("seed", range(40))
def test_scan_agrees_with_the_compiled_kernel(seed, monkeypatch):
    if seed % 3 == 0:
        monkeypatch.setattr(numpy_engine, "_SCAN_BLOCK", 61)     # many blocks of lines
    rng = np.random.default_rng(seed)
    data = _text(rng, int(rng.integers(1, 400)), bad_rate=0.0 if seed % 2 else 0.01)
    stop = int(rng.integers(1, 500)) if seed % 5 == 0 else np.iinfo(np.int64).max
    cap = int(rng.integers(0, 500))
    marks = (int(rng.integers(0, 50)), int(rng.integers(0, 300))) + ((-1,) if seed % 4 else ())
    a = _run(compiled, data, stop, cap, marks)
    b = _run(numpy_engine, data, stop, cap, marks)
    if a[0] == compiled.BAD_TOKEN:           # the caller raises: status, count and offset matter
        assert (a[0], a[2], a[3]) == (b[0], b[2], b[3])
    else:
        assert a[:4] == b[:4]
        np.testing.assert_array_equal(a[4].view(np.int64), b[4].view(np.int64))   # bit for bit
        np.testing.assert_array_equal(a[5], b[5])


@pytest.mark.parametrize("block", [None, 61])
def test_the_last_non_integer_is_marked_alike(block, monkeypatch):
    """The fifth mark: the last token not written as an integer, far before the end of the
    text, with comments that hold non-integers after it; -1 where every token is one."""
    if block:
        monkeypatch.setattr(numpy_engine, "_SCAN_BLOCK", block)
    ints = b"".join(b"%d %d # 0.5\n// 1e3\n" % (k, k + 1) for k in range(60))
    every = np.iinfo(np.int64).max
    for data, want in ((b"1 2.5 3 -1e3 7\n" + ints, 3), (b"4 +5 -6\n" + ints, -1)):
        assert [_run(mod, data, every, 0, (0, 0, -1))[5][4] for mod in (compiled, numpy_engine)] == [want, want]


@pytest.mark.parametrize("seed", range(20))
def test_locations_agree_with_the_compiled_kernel(seed):
    rng = np.random.default_rng(100 + seed)
    data = _text(rng, int(rng.integers(1, 300)), bad_rate=0.05)
    buf = np.frombuffer(data, dtype=np.uint8)
    for target in list(rng.integers(0, 400, 12)) + [0, 10 ** 6]:
        assert compiled.locate_token(buf, int(target)) == numpy_engine.locate_token(buf, int(target))


def test_blocks_of_a_large_buffer_locate_like_one(monkeypatch):
    rng = np.random.default_rng(7)
    data = _text(rng, 3000, bad_rate=0.0)
    buf = np.frombuffer(data, dtype=np.uint8)
    whole = [numpy_engine.locate_token(buf, t) for t in (0, 1234, 2999, 5000)]
    monkeypatch.setattr(numpy_engine, "_BLOCK", 97)       # many blocks, lines across them
    assert [numpy_engine.locate_token(buf, t) for t in (0, 1234, 2999, 5000)] == whole
    assert whole == [compiled.locate_token(buf, t) for t in (0, 1234, 2999, 5000)]


def test_index_helpers_agree_with_the_compiled_kernel(monkeypatch):
    monkeypatch.setattr(numpy_engine, "_BLOCK", 5)
    for values in ([3.0, 1.0, 7.0, 2.0, 9.0, 0.0, 4.0], [1.0, 2.5, 3.0], [np.nan, 1.0, 5.0],
                   [2.0, 1e16, 1.0], []):
        v = np.array(values, dtype=np.float64)
        assert compiled.index_stats(v) == numpy_engine.index_stats(v)
    a = np.array([3.0, 1.0, 7.0, 2.0, 9.0, 0.0, 4.0, 1.0])
    b = a.copy()
    compiled.to_indices_inplace(a, 1)
    numpy_engine.to_indices_inplace(b, 1)
    np.testing.assert_array_equal(a.view(np.int64), b.view(np.int64))


def _wide_tokens(rng, count):
    """Numbers of 16 to 19 significant digits (the compiled kernel's two-double path) and exact
    midpoints between neighbouring doubles written with 19 and 20 digits (its hand-back)."""
    from decimal import Decimal, getcontext
    getcontext().prec = 40
    out = []
    for k in range(count):
        digits = str(int(rng.integers(1, 10))) + "".join(str(d) for d in rng.integers(0, 10, int(rng.integers(15, 19))))
        e = int(rng.integers(-30, 30))
        out.append([f"{digits[0]}.{digits[1:]}e{e}", f"-{digits}e{e}", f"{digits[:5]}.{digits[5:]}",
                    f"0.{digits}", digits][k % 5])
        x = float(rng.uniform(1, 2)) * 10.0 ** int(rng.integers(-5, 5))
        mid = (Decimal(x) + Decimal(np.nextafter(x, np.inf))) / 2
        out += [format(mid, ".18e"), format(mid, ".19e")]
    return out


def test_numbers_of_16_to_19_digits_agree_bit_for_bit():
    rng = np.random.default_rng(11)
    tokens = _wide_tokens(rng, 4000)
    data = ("\n".join(tokens) + "\n").encode()
    a = _run(compiled, data, np.iinfo(np.int64).max, len(tokens), (0, 0))
    b = _run(numpy_engine, data, np.iinfo(np.int64).max, len(tokens), (0, 0))
    assert a[:4] == b[:4] and a[0] == compiled.OK
    np.testing.assert_array_equal(a[4].view(np.int64), b[4].view(np.int64))
    np.testing.assert_array_equal(b[4], [float(t) for t in tokens])


@pytest.mark.parametrize("glued", ["1#a b", "1//a b", "-2.5e3#", "7//", "nan#x", "0.5//x y"])
def test_a_comment_glued_to_a_token_ends_it_in_both(glued):
    for data in (f"3 {glued}\n4 5\n".encode(), f"3 {glued}".encode()):
        a = _run(compiled, data, np.iinfo(np.int64).max, 8, (0, 0))
        b = _run(numpy_engine, data, np.iinfo(np.int64).max, 8, (0, 0))
        assert a[:4] == b[:4] and a[0] == compiled.OK
        np.testing.assert_array_equal(a[4].view(np.int64), b[4].view(np.int64))
        np.testing.assert_array_equal(a[5], b[5])
        buf = np.frombuffer(data, np.uint8)
        assert [compiled.locate_token(buf, t) for t in range(4)] == \
            [numpy_engine.locate_token(buf, t) for t in range(4)]


TETRA = b"4 4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0 2 1\n0 1 3\n0 3 2\n1 2 3\n"
# the reader's edge cases (tests/test_course_reader_edges.py) where the tokenizer matters,
# each with the chunk size it needs (None: the reader's own)
READER_EDGES = {
    "header_after_many_chunks": (b"# comment\n" * 200 + TETRA, 256),
    "header_split_across_chunks": (b"4\n" + b"# comment\n" * 100 + b"4" + TETRA[3:], 256),
    "header_after_a_megabyte_of_comments": (b"# a comment line to fill the first buffer\n" * 30_000 + TETRA, None),
    "header_on_a_long_last_line": (b"# generated\n3 1 " + b"0 0 0 1 0 0 0 1 0 " + b" " * 300_000 + b"0 1 2", 4096),
    "header_count_beyond_2_53": (b"99999999999999999999 1\n" + b"0 0 0\n" * 10, None),
    "comment_glued_hash": (b"3 1#a b c d\n0 0 0\n1 0 0\n0 1 0\n0 1 x\n", None),
    "comment_glued_slashes": (b"3 1//a b c d\n0 0 0\n1 0 0\n0 1 0\n0 1 x\n", None),
    "comment_ends_a_fraction": (b"3 1\n0 0 0\n1 0 0\n0 1 0\n0 1 0.5//x\n", None),
    "normal_that_underflows": (b"3 1\n0 0 0\n1 0 0\n0 1 0\n1e-161 0 0\n0 0 1\n0 0 1\n0 1 2\n", None),
    "normal_that_overflows": (b"3 1\n0 0 0\n1 0 0\n0 1 0\n1.7e308 0.577 0.577\n0 0 1\n0 0 1\n0 1 2\n", None),
    "subnormal_normal": (b"3 1\n0 0 0\n1 0 0\n0 1 0\n3e-320 4e-320 0\n0 0 1\n0 0 1\n0 1 2\n", None),
    "awkward_text": (b"\xef\xbb\xbf# c\r\n3 1 // c\r0 0 0\t\n1 0 0 # x\r\n0 1 0\n\n0 1 q\n", None),
}


@pytest.mark.parametrize("name", sorted(READER_EDGES))
def test_read_through_either_tokenizer_is_the_same(tmp_path, monkeypatch, name):
    """`read` streaming through the NumPy tokenizer gives what it gives through the compiled
    one: the same arrays bit for bit and warnings, or the same one-line error."""
    import meshio_course as mc
    from meshio_course.course import stream
    data, chunk = READER_EDGES[name]
    path = tmp_path / "m.obj"
    path.write_bytes(data)
    if chunk:
        monkeypatch.setattr(stream, "CHUNK", chunk)
    got = []
    for small in (-1, 1 << 62):           # the compiled engine, then the NumPy engine
        monkeypatch.setattr(stream, "SMALL_FILE", small)
        try:
            mesh = mc.read(path)
            got.append((mesh.points.tobytes(), mesh.normals.tobytes(), mesh.faces.tobytes(), mesh.warnings))
        except mc.CourseFormatError as e:
            got.append(str(e))
    assert got[0] == got[1]
