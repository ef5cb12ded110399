"""Memory per piece: reading piece 1 of 2 or of 8 of a course file raises the resident set's
high-water mark less than reading the whole file, through the NumPy engine that ParaView's
Python runs (a subprocess each, small chunks so that the arrays dominate)."""
from __future__ import annotations

import subprocess

import pytest

import meshio_course as mc
from meshio_course.teapot import build_teapot
from tests import corpus

_PEAK = """
import sys
import meshio_course as mc
from meshio_course.course import stream
from meshio_course.course.pieces import read_piece
stream.CHUNK = 1 << 16                               # small chunks: the arrays dominate
stream.SMALL_FILE = 1 << 62                          # the NumPy engine, as ParaView's Python runs
mc.read(sys.argv[1])                                 # warm: imports and caches
def rss(key):
    with open("/proc/self/status") as f:
        return next(int(line.split()[1]) for line in f if line.startswith(key))
with open("/proc/self/clear_refs", "w") as f:
    f.write("5")                                     # reset the high-water mark
before = rss("VmRSS:")
mc.read(sys.argv[2]) if sys.argv[3] == "1" else read_piece(sys.argv[2], 1, int(sys.argv[3]))
print(rss("VmHWM:") - before)
"""


@pytest.mark.slow
def test_memory_falls_with_the_number_of_pieces(tmp_path, python_exe):
    path = tmp_path / "teapot.obj"
    mc.write(path, build_teapot(64))                 # 262k faces, 12 MB
    small = tmp_path / "small.obj"
    small.write_text(corpus.tetra_text())
    peaks = []
    for pieces in (1, 2, 8):
        r = subprocess.run([python_exe, "-c", _PEAK, str(small), str(path), str(pieces)],
                           capture_output=True, text=True, timeout=300)
        assert r.returncode == 0, r.stderr
        peaks.append(int(r.stdout.split()[-1]))
    whole, half, eighth = peaks                      # kB above the resident set before the read
    assert eighth < half < whole and eighth < 0.5 * whole, peaks
