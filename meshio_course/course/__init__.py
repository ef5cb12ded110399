"""The course format: `read` and `write`, the piece reader, and the token rules and engines
they share with the other formats' text readers.

    tokens        the rules: tokens, comments, the number grammar, line and column
    stream        a file in chunks through an engine, and which engine reads it
    compiled      the numba engine (loaded on the first large read)
    numpy_engine  the NumPy engine (small files, and Python without numba)
    reader        read, warm_up, sniff_wavefront and CourseFormatError's messages
    writer        write
    pieces        read_piece: one share of a file's faces and the points they use
    parallel      read_shared: a file read by a group of processes, each its share of the bytes
    ranges        the shared read's bookkeeping: byte ranges, token layout, owned rows
    exchange      the rows a shared read moves between its processes
    collective    the group of processes and its two collective operations
    phases        per-phase timings of a read, only when asked (MESHIO_COURSE_PROFILE=1)
"""
from __future__ import annotations

from .reader import read, sniff_wavefront, warm_up
from .writer import write

__all__ = ["read", "write", "warm_up", "sniff_wavefront"]
