"""The weightings' names and what the normals functions report: `WEIGHTINGS`, `NormalsReport`,
`EdgeReport`, `OrientReport`, and the edge census they share (NumPy only, no compiled code)."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

__all__ = ["WEIGHTINGS", "NormalsReport", "EdgeReport", "OrientReport", "edges_sorted", "edge_census"]

# the lecture's weightings, in the order the kernels number them
WEIGHTINGS = ("constant", "area", "angle", "max")


@dataclass
class EdgeReport:
    """Edge census: boundary (1 face), manifold (2), non-manifold (>2), and manifold
    edges whose two faces traverse them in the same direction (inconsistent winding)."""
    boundary_edges: int = 0
    manifold_edges: int = 0
    nonmanifold_edges: int = 0
    inconsistent_edges: int = 0


@dataclass
class NormalsReport:
    """What `vertex_normals` met on the way; see the module docstring for the rules."""
    weighting: str
    n_points: int
    n_faces: int
    degenerate_faces: int = 0          # zero area (skipped)
    repeated_index_faces: int = 0      # i == j, j == k or i == k (skipped)
    skipped: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))   # face ids
    isolated: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))  # vertex ids
    cancelled: np.ndarray = field(default_factory=lambda: np.zeros(0, np.int64))  # vertex ids
    boundary_edges: int = 0
    nonmanifold_edges: int = 0
    inconsistent_edges: int = 0

    @property
    def ok(self) -> bool:
        return not (self.degenerate_faces or self.repeated_index_faces or len(self.isolated)
                    or len(self.cancelled) or self.nonmanifold_edges or self.inconsistent_edges)

    def lines(self) -> list[str]:
        out = []
        if self.degenerate_faces:
            out.append(f"{self.degenerate_faces} zero-area face(s) skipped")
        if self.repeated_index_faces:
            out.append(f"{self.repeated_index_faces} face(s) with a repeated index skipped")
        if len(self.isolated):
            out.append(f"{len(self.isolated)} vertex(es) touched by no valid face: "
                       "radial fallback normal")
        if len(self.cancelled):
            out.append(f"{len(self.cancelled)} vertex normal(s) cancelled: heaviest face's "
                       "normal used; run orient() to fix the winding")
        if self.inconsistent_edges:
            out.append(f"{self.inconsistent_edges} edge(s) between oppositely wound faces "
                       "(orient() fixes them)")
        if self.nonmanifold_edges:
            out.append(f"{self.nonmanifold_edges} non-manifold edge(s) (more than two faces)")
        return out


@dataclass
class OrientReport:
    """What `orient` did: faces flipped (ids into the input), components, and what it could not fix."""
    flipped: np.ndarray
    components: int
    closed_components: int
    inverted_components: int          # closed components turned outward by the volume test
    non_orientable_components: int    # e.g. a Moebius strip: some edge stays inconsistent
    nonmanifold_edges: int

    @property
    def n_flipped(self) -> int:
        return int(len(self.flipped))


def edges_sorted(f: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Undirected edge keys of all 3m corners, their sort order and direction flags."""
    a = f[:, [0, 1, 2]].ravel()
    b = f[:, [1, 2, 0]].ravel()
    lo = np.minimum(a, b)
    hi = np.maximum(a, b)
    key = lo * np.int64(n) + hi
    order = np.argsort(key, kind="stable")
    return key, order, (a < b)


def edge_census(f: np.ndarray, n: int) -> EdgeReport:
    """The `EdgeReport` of faces `f` (m, 3) int64 over n vertices (faces with a repeated index left out)."""
    ok = (f[:, 0] != f[:, 1]) & (f[:, 1] != f[:, 2]) & (f[:, 0] != f[:, 2])
    f = f[ok]
    if f.shape[0] == 0:
        return EdgeReport()
    key, order, fwd = edges_sorted(f, n)
    ks = key[order]
    start = np.flatnonzero(np.r_[True, ks[1:] != ks[:-1]])
    count = np.diff(np.r_[start, ks.size])
    rep = EdgeReport(boundary_edges=int((count == 1).sum()),
                     manifold_edges=int((count == 2).sum()),
                     nonmanifold_edges=int((count > 2).sum()))
    two = start[count == 2]
    d = fwd[order]
    rep.inconsistent_edges = int((d[two] == d[two + 1]).sum())
    return rep
