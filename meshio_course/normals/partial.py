"""Angle-weighted vertex normals of a mesh whose faces are shared out among processes: the
weighted sums over a share (`sums`), the normals of sums added up over the shares
(`from_sums`), and what the whole mesh fixes for them: the scale of the frame (`scale_of_box`,
from the box of `sample` of the points) and the radial normal of an isolated vertex (`radial`).

These are the NumPy side's own steps (`vertex_normals` in NumPy is `sums` then `from_sums`).
The sums of shares added up are the whole mesh's bits at every vertex whose faces lie in one
share; at a vertex of several shares, the terms of its corners (`corner_terms`, from each
share, in face order) added as the whole mesh adds them (`add_in_order`) are.
"""
from __future__ import annotations

import math

import numpy as np

from ._numpy import add_in_order, corner_terms, from_sums, radial, sums

__all__ = ["sums", "corner_terms", "add_in_order", "from_sums", "radial", "sample", "scale_of_box"]


def sample(n: int) -> int:
    """The step of the sample of a mesh's n points that fixes the frame's scale: every
    `sample(n)`-th point, from the first."""
    return max(1, n // 4096)


def scale_of_box(lo: np.ndarray, hi: np.ndarray) -> float:
    """The frame's scale (an exact power of two, as `scale_of` of the points) from the box
    [lo, hi] of the sampled points (all infinite: no points)."""
    if not np.isfinite(lo).all():
        return 1.0
    with np.errstate(invalid="ignore"):
        half = float(np.max(np.asarray(hi) * 0.5 - np.asarray(lo) * 0.5))
    if not (half > 0 and math.isfinite(half)):
        return 1.0
    return math.ldexp(1.0, min(1023, max(-1022, -math.frexp(half)[1] - 1)))
