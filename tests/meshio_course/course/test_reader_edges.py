"""The course reader at its edges: huge and endless files, headers pushed past the first buffer,
comments glued to tokens, given normals at the ends of floating point, the compiled tokenizer's
fast paths, and what reporting a small file's error costs.  Each test runs through both
tokenizers where the tokenizer matters (Python's for small files, the compiled one for large)."""
from __future__ import annotations

import os
import subprocess
import sys

import numpy as np
import pytest

import meshio_course as mc
import meshio_course.course.reader as reader_module
from meshio_course import CourseFormatError
from meshio_course.course import stream as fmt

TETRA = b"4 4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0 2 1\n0 1 3\n0 3 2\n1 2 3\n"


@pytest.fixture(params=["numpy", "compiled"])
def tokenizer(request, monkeypatch):
    if request.param == "compiled":
        monkeypatch.setattr(fmt, "SMALL_FILE", -1)
    return request.param


def error_of(path) -> CourseFormatError:
    with pytest.raises(CourseFormatError) as info:
        mc.read(path)
    assert "\n" not in str(info.value) and str(path) in str(info.value)
    return info.value


def test_a_header_count_beyond_2_53_is_a_header_error_in_both_tokenizers(tmp_path, tokenizer):
    path = tmp_path / "m.obj"
    path.write_bytes(b"99999999999999999999 1\n" + b"0 0 0\n" * 10)
    err = error_of(path)
    assert (err.line, err.col) == (1, 1)
    assert "header: the number of vertices n is larger than any file can hold (2^53 at most)" in err.message
    assert "found '99999999999999999999'" in err.message


def test_a_header_after_a_megabyte_of_comments_is_found(tmp_path):
    path = tmp_path / "comments.obj"
    path.write_bytes(b"# a comment line to fill the first buffer\n" * 250_000 + TETRA)
    assert os.path.getsize(path) > fmt.CHUNK
    mesh = mc.read(path)
    assert mesh.n_points == 4 and mesh.n_faces == 4


def test_a_header_on_a_long_last_line_is_found(tmp_path):
    """`# generated` then a 1.2 MB mesh on one line with no line break at its end."""
    rng = np.random.default_rng(0)
    n = 40_000
    numbers = " ".join(f"{x:.6f}" for x in rng.random(3 * n)) + " " + " ".join(
        str(i) for i in rng.integers(0, n, 3 * n))
    path = tmp_path / "one_line.obj"
    path.write_bytes(f"# generated\n{n} {n} {numbers}".encode())
    assert os.path.getsize(path) > fmt.SMALL_FILE
    mesh = mc.read(path)
    assert mesh.n_points == n and mesh.n_faces == n


def test_the_header_may_come_after_many_buffers(tmp_path, monkeypatch):
    monkeypatch.setattr(fmt, "SMALL_FILE", -1)
    monkeypatch.setattr(fmt, "CHUNK", 256)
    path = tmp_path / "m.obj"
    path.write_bytes(b"# comment\n" * 200 + TETRA)
    assert mc.read(path).n_faces == 4


@pytest.mark.parametrize("glued", [b"1#a b c d", b"1//a b c d", b"1 #a b c d"])
def test_a_comment_glued_to_a_token_does_not_shift_the_reported_place(tmp_path, tokenizer, glued):
    path = tmp_path / "m.obj"
    path.write_bytes(b"3 " + glued + b"\n0 0 0\n1 0 0\n0 1 0\n0 1 x\n")
    err = error_of(path)
    assert (err.line, err.col) == (5, 5) and err.message.endswith("found 'x'")


@pytest.mark.parametrize("glued", [b"x#c", b"x//c"])
def test_a_bad_token_is_quoted_up_to_a_glued_comment(tmp_path, tokenizer, glued):
    path = tmp_path / "m.obj"
    path.write_bytes(b"3 1\n0 0 0\n1 0 0\n0 1 0\n0 1 " + glued + b"\n")
    err = error_of(path)
    assert (err.line, err.col) == (5, 5) and err.message.endswith("found 'x'")


def test_errors_name_the_token_a_comment_ends(tmp_path, tokenizer):
    path = tmp_path / "m.obj"
    path.write_bytes(b"3 1\n0 0 0\n1 0 0\n0 1 0\n0 1 0.5//x\n")
    err = error_of(path)
    assert (err.line, err.col) == (5, 5) and "expected an integer vertex index, found '0.5'" in err.message


@pytest.mark.parametrize("given, expected", [
    (b"1e-161 0 0", [1.0, 0.0, 0.0]),                      # its squared length underflows
    (b"1.7e308 0.577 0.577", [1.0, 0.577 / 1.7e308, 0.577 / 1.7e308]),   # overflows
    (b"3e-320 4e-320 0", [0.6, 0.8, 0.0]),                 # subnormal components
])
def test_given_normals_are_normalised_after_scaling(tmp_path, tokenizer, given, expected):
    path = tmp_path / "m.obj"
    path.write_bytes(b"3 1\n0 0 0\n1 0 0\n0 1 0\n" + given + b"\n0 0 1\n0 0 1\n0 1 2\n")
    mesh = mc.read(path)
    np.testing.assert_allclose(mesh.normals[0], expected, rtol=2e-16, atol=0)
    assert mesh.warnings == ["1 normal(s) were not unit length (normalised)"]


_LIMITED = """
import resource, sys
resource.setrlimit(resource.RLIMIT_AS, (2 << 30, 2 << 30))
import meshio_course as mc
for reader in (mc.read, mc.load_any):
    try:
        reader(sys.argv[1])
    except mc.MeshFileError as e:       # the course reader's class; load_any's, the base
        print(e)
"""


@pytest.mark.parametrize("kind", ["/dev/zero", "/dev/urandom", "fifo"])
def test_streams_and_devices_are_refused_by_read_and_load_any_at_once(tmp_path, kind):
    path = tmp_path / "pipe" if kind == "fifo" else kind
    if kind == "fifo":
        os.mkfifo(path)                 # no writer: opening it for reading would block
    r = subprocess.run([sys.executable, "-c", _LIMITED, str(path)], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0 and r.stderr == "", r.stderr[-400:]
    lines = r.stdout.splitlines()
    assert lines == [f"{path}: not a regular file (a device, pipe or socket): expected a mesh file"] * 2


def test_a_binary_data_error_reads_only_a_bounded_prefix(tmp_path, monkeypatch):
    path = tmp_path / "m.obj"
    path.write_bytes(b"3 1\n0 0 0\n" + b"\x00\x01" * 400_000)
    monkeypatch.setattr(reader_module._Reader, "_whole", lambda self: pytest.fail("read the whole file"))
    err = error_of(path)
    assert (err.line, err.col) == (3, 1) and err.message.startswith("binary data")


def test_a_small_bad_file_is_reported_without_loading_numba(tmp_path):
    path = tmp_path / "bad.obj"
    path.write_bytes(b"3 1#a b c d\n0 0 0\n1 0 0\n0 1 0\n0 1 x\n")
    code = ("import sys, meshio_course as mc\ntry:\n    mc.read(sys.argv[1])\nexcept mc.CourseFormatError as e:\n"
            "    print(e)\nprint(sorted(k for k in sys.modules if k.split('.')[0] == 'numba'))")
    r = subprocess.run([sys.executable, "-c", code, str(path)], capture_output=True, text=True, timeout=120)
    assert r.stdout.splitlines() == [f"{path}:5:5: number 12 after the header (a normal component or a face "
                                     "index): expected a number, found 'x'", "[]"], r.stderr


def test_python_and_compiled_locations_agree_on_awkward_text(tmp_path, monkeypatch):
    """CR, CR LF and LF line ends, tabs, comments of both kinds, a byte-order mark."""
    text = b"\xef\xbb\xbf# c\r\n3 1 // c\r0 0 0\t\n1 0 0 # x\r\n0 1 0\n\n0 1 q\n"
    path = tmp_path / "m.obj"
    path.write_bytes(text)
    python = error_of(path)
    monkeypatch.setattr(fmt, "SMALL_FILE", -1)
    compiled = error_of(path)
    assert (python.line, python.col, python.message) == (compiled.line, compiled.col, compiled.message)
    assert (python.line, python.col) == (7, 5)


def _tokens(rng, count):
    out = []
    for k in range(count):
        digits = "".join(str(d) for d in rng.integers(0, 10, int(rng.integers(15, 20))))
        digits = ("1" if digits[0] == "0" else digits[0]) + digits[1:]
        e = int(rng.integers(-30, 30))
        out.append([f"{digits[0]}.{digits[1:]}e{e}", f"-{digits}e{e}", f"{digits[:5]}.{digits[5:]}",
                    f"0.{digits}"][k % 4])
    return out


@pytest.mark.slow
def test_numbers_of_16_to_19_digits_are_rounded_as_python_rounds_them(tmp_path, monkeypatch):
    """The compiled tokenizer's two-double path (and its hand-back near midpoints) against float()."""
    from decimal import Decimal, getcontext
    rng = np.random.default_rng(3)
    tokens = _tokens(rng, 30_000)
    getcontext().prec = 40
    for _ in range(3000):                       # exact midpoints between neighbouring doubles
        x = float(rng.uniform(1, 2)) * 10.0 ** int(rng.integers(-5, 5))
        mid = (Decimal(x) + Decimal(np.nextafter(x, np.inf))) / 2
        tokens += [format(mid, ".18e"), format(mid, ".19e")]
    n = len(tokens) // 3
    tokens = tokens[:3 * n]
    path = tmp_path / "digits.obj"
    path.write_bytes(f"{n} 0\n".encode() + "\n".join(tokens).encode() + b"\n")
    monkeypatch.setattr(fmt, "SMALL_FILE", -1)
    got = mc.read(path).points.ravel()
    assert np.array_equal(got, np.array([float(t) for t in tokens]))
