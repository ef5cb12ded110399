"""The course format: `read` and `write`, the piece reader, and the token rules and engines
they share with the other formats' text readers.

    tokens        the rules: tokens, comments, the number grammar, line and column
    stream        a file in chunks through an engine, and which engine reads it
    compiled      the numba engine (loaded on the first large read)
    numpy_engine  the NumPy engine (small files, and Python without numba)
    reader        read, warm_up, sniff_wavefront and CourseFormatError's messages
    writer        write
    pieces        read_piece: one share of a file's faces and the points they use
"""
from __future__ import annotations

from .reader import read, sniff_wavefront, warm_up
from .writer import write

__all__ = ["read", "write", "warm_up", "sniff_wavefront"]
