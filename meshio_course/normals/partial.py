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

from ._numpy import add_in_order, corner_terms, from_sums, radial, sample, scale_of_box, sums

__all__ = ["sums", "corner_terms", "add_in_order", "from_sums", "radial", "sample", "scale_of_box"]
