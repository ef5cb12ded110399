"""The independent oracle: a NumPy z-buffer rasteriser that evaluates the lecture's Phong formula.

Owned here: the reference picture every VTK rendering is tested against, and the per-pixel
explanation (`probe`) the window's own picking (`shading_lab.core.picking`) is checked
against.  It is test-only (the layer test keeps it out of the packages), so it stays
independent of what it checks: it uses only the formula (`core.phong`), the cameras
(`core.camera`) and what is shaded (`core.geometry`); no VTK, no Qt, nothing of the VTK
scene, and its own rasteriser, face normals and unit rows.

Interpolation.  `phong`: n = normalize(sum b_i n_i) per pixel with
perspective-correct barycentrics b_i; `flat`: the face's geometric normal (from
its winding); both flip n on back-facing triangles (two-sided lighting, as VTK
does) and evaluate l and v per pixel.  `gouraud`: the formula at each vertex
(with its own p, n, l, v), clamped to [0, 1], then the colours interpolated.

Pixels: column x from the left, row y from the top; a pixel is covered when its
centre lies inside a triangle (edges inclusive).  Triangles with a vertex behind
the orbit camera are skipped (no near-plane clipping).
"""
from __future__ import annotations

import numpy as np

from shading_lab.core.camera import DEPTH_FLIP, model_matrix_for, orbit_clipping, orbit_projection, orbit_view
from shading_lab.core.geometry import normals_to_world, points_to_world, shading_geometry
from shading_lab.core.phong import shade

__all__ = ["render", "render_details", "probe", "rasterize"]


def unit(a, fallback=(0.0, 0.0, 1.0)) -> np.ndarray:
    """Rows of `a` scaled to unit length; `fallback` where a row is zero or not finite (the
    oracle's own, on purpose: it shares no helper with what it checks)."""
    a = np.asarray(a, dtype=np.float64)
    with np.errstate(over="ignore", invalid="ignore"):
        n = np.sqrt(np.einsum("...i,...i->...", a, a))[..., None]
    ok = np.isfinite(n) & (n > 1e-12)
    if ok.all():
        return a / n
    return np.where(ok, a / np.where(ok, n, 1.0), np.asarray(fallback, dtype=np.float64))


# --------------------------------------------------------------------------- rasteriser
class _Frame:
    """The mesh transformed for one picture: world points and normals, window coordinates."""

    def __init__(self, mesh, state, size, model_matrix=None, eye=None):
        w, h = int(size[0]), int(size[1])
        if w < 1 or h < 1:
            raise ValueError(f"size must be positive, got {size!r}")
        self.size = (w, h)
        self.state = state
        points, faces, normals = shading_geometry(mesh, state)
        M = model_matrix_for(points, state.camera, w / h) if model_matrix is None \
            else np.asarray(model_matrix, dtype=np.float64)
        self.M = M
        self.faces = faces
        self.pw = points_to_world(M, points)
        self.nw = normals_to_world(M, normals)
        e = self.pw[faces[:, 1]] - self.pw[faces[:, 0]], self.pw[faces[:, 2]] - self.pw[faces[:, 0]]
        self.fnw = unit(np.cross(*e)) if faces.size else np.zeros((0, 3))
        hom = np.c_[self.pw, np.ones(len(self.pw))]
        self.eye = np.asarray(state.camera_position if eye is None else eye, dtype=np.float64)
        if state.camera == "course":
            clip = hom @ DEPTH_FLIP.T
        else:
            near, far = orbit_clipping(self.eye)
            clip = hom @ (orbit_projection(w / h, near, far) @ orbit_view(self.eye)).T
        self.wclip = clip[:, 3]
        with np.errstate(divide="ignore", invalid="ignore"):
            ndc = clip[:, :3] / clip[:, 3:4]
        self.sx = (ndc[:, 0] + 1.0) * (w / 2.0)
        self.sy = (ndc[:, 1] + 1.0) * (h / 2.0)
        self.sz = ndc[:, 2]


def rasterize(frame: _Frame, pixels=None, max_pairs: int = 1 << 22):
    """Z-buffer the frame's triangles.  Returns (face (h, w) int64, -1 = empty,
    barycentrics (h, w, 3) perspective-correct, front (h, w) bool, edge (h, w):
    distance in pixels from the pixel centre to the nearest edge of its triangle).
    With `pixels=(x, y)` (window coords, y from the bottom) only that pixel is tested."""
    w, h = frame.size
    f = frame.faces
    zbuf = np.full(h * w, np.inf)
    fbuf = np.full(h * w, -1, dtype=np.int64)
    bbuf = np.zeros((h * w, 3))
    frontbuf = np.zeros(h * w, dtype=bool)
    ebuf = np.full(h * w, np.inf)
    if f.size == 0:
        return fbuf.reshape(h, w), bbuf.reshape(h, w, 3), frontbuf.reshape(h, w), ebuf.reshape(h, w)
    X, Y, Z, Wc = frame.sx[f], frame.sy[f], frame.sz[f], frame.wclip[f]
    elen = np.stack([np.hypot(X[:, 2] - X[:, 1], Y[:, 2] - Y[:, 1]),
                     np.hypot(X[:, 0] - X[:, 2], Y[:, 0] - Y[:, 2]),
                     np.hypot(X[:, 1] - X[:, 0], Y[:, 1] - Y[:, 0])], axis=1)
    area = (X[:, 1] - X[:, 0]) * (Y[:, 2] - Y[:, 0]) - (X[:, 2] - X[:, 0]) * (Y[:, 1] - Y[:, 0])
    ok = (np.all(Wc > 0, axis=1) & np.isfinite(area) & (np.abs(area) > 1e-12)
          & np.all(np.isfinite(Z), axis=1))
    x0 = np.ceil(X.min(axis=1) - 0.5)
    x1 = np.floor(X.max(axis=1) - 0.5)
    y0 = np.ceil(Y.min(axis=1) - 0.5)
    y1 = np.floor(Y.max(axis=1) - 0.5)
    if pixels is not None:
        px, py = pixels
        ok &= (x0 <= px) & (px <= x1) & (y0 <= py) & (py <= y1)
        x0 = np.where(ok, px, 0)
        x1 = x0.copy()
        y0 = np.where(ok, py, 0)
        y1 = y0.copy()
    x0, x1 = np.clip(x0, 0, w - 1), np.clip(x1, 0, w - 1)
    y0, y1 = np.clip(y0, 0, h - 1), np.clip(y1, 0, h - 1)
    nx = np.where(ok, x1 - x0 + 1, 0).clip(0).astype(np.int64)
    ny = np.where(ok, y1 - y0 + 1, 0).clip(0).astype(np.int64)
    count = nx * ny
    tris = np.flatnonzero(count)
    # chunks of triangles with at most max_pairs candidate pixels
    csum = np.cumsum(count[tris])
    start = 0
    while start < tris.size:
        base = csum[start - 1] if start else 0
        stop = int(np.searchsorted(csum, base + max_pairs, side="right"))
        stop = max(stop, start + 1)
        t = tris[start:stop]
        start = stop
        cnt = count[t]
        ti = np.repeat(t, cnt)
        local = np.arange(ti.size) - np.repeat(np.cumsum(cnt) - cnt, cnt)
        ix = (x0[ti] + local % nx[ti]).astype(np.int64)
        iy = (y0[ti] + local // nx[ti]).astype(np.int64)
        cx, cy = ix + 0.5, iy + 0.5
        Xt, Yt = X[ti], Y[ti]
        e0 = (Xt[:, 2] - Xt[:, 1]) * (cy - Yt[:, 1]) - (Yt[:, 2] - Yt[:, 1]) * (cx - Xt[:, 1])
        e1 = (Xt[:, 0] - Xt[:, 2]) * (cy - Yt[:, 2]) - (Yt[:, 0] - Yt[:, 2]) * (cx - Xt[:, 2])
        e2 = (Xt[:, 1] - Xt[:, 0]) * (cy - Yt[:, 0]) - (Yt[:, 1] - Yt[:, 0]) * (cx - Xt[:, 0])
        a = area[ti]
        b = np.stack([e0 / a, e1 / a, e2 / a], axis=1)
        tol = -1e-9
        inside = np.all(b >= tol, axis=1)
        z = np.einsum("ij,ij->i", b, Z[ti])
        inside &= (z >= -1.0) & (z <= 1.0)
        ti, ix, iy, b, z = ti[inside], ix[inside], iy[inside], b[inside], z[inside]
        pix = iy * w + ix
        order = np.lexsort((z, pix))
        pix, z, ti, b = pix[order], z[order], ti[order], b[order]
        first = np.r_[True, pix[1:] != pix[:-1]]
        pix, z, ti, b = pix[first], z[first], ti[first], b[first]
        better = z < zbuf[pix]
        pix, z, ti, b = pix[better], z[better], ti[better], b[better]
        zbuf[pix] = z
        fbuf[pix] = ti
        # perspective-correct barycentrics: weight by 1/w of each vertex
        bw = b / Wc[ti]
        bbuf[pix] = bw / bw.sum(axis=1, keepdims=True)
        frontbuf[pix] = area[ti] > 0
        ebuf[pix] = np.min(np.abs(b * area[ti][:, None]) / np.maximum(elen[ti], 1e-300), axis=1)
    # window rows run bottom-up; pictures run top-down
    return (fbuf.reshape(h, w)[::-1], bbuf.reshape(h, w, 3)[::-1], frontbuf.reshape(h, w)[::-1],
            ebuf.reshape(h, w)[::-1])


def _pixel_values(frame: _Frame, face, bary, front, split=False):
    """Shade covered pixels given their face ids (k,), barycentrics (k, 3), facing (k,)."""
    st = frame.state
    tri = frame.faces[face]                                   # (k, 3)
    p = np.einsum("ij,ijk->ik", bary, frame.pw[tri])
    sign = np.where(front, 1.0, -1.0)[:, None]
    if st.interpolation == "gouraud":
        vert = shade(frame.pw, frame.nw, st, frame.eye, split=True)
        vcol = np.clip(vert["color"], 0.0, 1.0)
        out = {"color": np.einsum("ij,ijk->ik", bary, vcol[tri]), "p": p}
        if split:
            # the vectors at the pixel itself, the terms interpolated from the vertices
            n = unit(np.einsum("ij,ijk->ik", bary, frame.nw[tri]))
            out.update({k: v for k, v in shade(p, n, st, frame.eye, split=True).items()
                        if k not in ("ambient", "diffuse", "specular", "color")}, n=n)
            for k in ("ambient", "diffuse", "specular"):
                out[k] = np.einsum("ij,ijk->ik", bary, vert[k][tri])
            for at_pixel, at_vertices in zip(out["lights"], vert["lights"]):
                for k in ("ambient", "diffuse", "specular"):
                    at_pixel[k] = np.einsum("ij,ijk->ik", bary, np.broadcast_to(at_vertices[k], frame.pw.shape)[tri])
        return out
    if st.interpolation == "flat":
        n = frame.fnw[face] * sign
    else:
        n = unit(np.einsum("ij,ijk->ik", bary, frame.nw[tri])) * sign
    res = shade(p, n, st, frame.eye, split=True)
    res.update(p=p, n=n)
    return res


def render_details(mesh, state, size=(800, 600), model_matrix=None, *, eye=None) -> dict:
    """Like `render`, with the rasteriser's buffers: a dict with image, mask, face
    ((h, w) triangle index, -1 on the background), front (facing), edge (pixel
    centre's distance to its triangle's nearest edge, in pixels) and position ((h, w, 3):
    the world point each covered pixel shows, NaN on the background)."""
    frame = _Frame(mesh, state, size, model_matrix, eye)
    face, bary, front, edge = rasterize(frame)
    mask = face >= 0
    w, h = frame.size
    img = np.empty((h, w, 3))
    img[:] = np.asarray(state.background, dtype=np.float64)
    position = np.full((h, w, 3), np.nan)
    if mask.any():
        vals = _pixel_values(frame, face[mask], bary[mask], front[mask])
        img[mask] = np.clip(vals["color"], 0.0, 1.0)
        position[mask] = vals["p"]
    return {"image": img, "mask": mask, "face": face, "front": front, "edge": edge, "position": position}


def render(mesh, state, size=(800, 600), model_matrix=None, *, eye=None):
    """Reference picture of `mesh` under `state`.

    Returns `(image, mask)`: image (h, w, 3) float64 in [0, 1] (background colour
    where nothing is drawn), mask (h, w) bool, True where a triangle covers the
    pixel centre.  `size` is (width, height); `model_matrix` overrides the camera
    mode's fit matrix (e.g. a non-uniform scale); `eye` overrides camera_position.
    """
    d = render_details(mesh, state, size, model_matrix, eye=eye)
    return d["image"], d["mask"]


def probe(mesh, state, size, x, y, model_matrix=None, *, eye=None):
    """Explain pixel (x, y) (column from the left, row from the top) of the picture.

    Returns None on the background, else a dict: p, n, v (world frame; n after any
    back-face flip), ambient, diffuse, specular (RGB sums over the lights, each term
    already multiplied by its light colour; in `gouraud` interpolated from the
    vertices), color (RGB, clamped: the sum of the terms `state.terms` selects), face
    (the triangle index), `lights` (for each light that is on: index, l, r, h, ndotl,
    att, spot and its ambient, diffuse and specular terms), and l, r, ndotl, rdotv of
    the first light that is on.
    """
    frame = _Frame(mesh, state, size, model_matrix, eye)
    w, h = frame.size
    x, y = int(x), int(y)
    if not (0 <= x < w and 0 <= y < h):
        return None
    face, bary, front, _ = rasterize(frame, pixels=(x, h - 1 - y))
    fi = face[y, x]
    if fi < 0:
        return None
    vals = _pixel_values(frame, np.array([fi]), bary[y, x][None], np.array([front[y, x]]), split=True)

    def first(d):
        return {k: (int(v) if k == "index" else np.asarray(v)[0].copy() if np.ndim(v) else float(v))
                for k, v in d.items() if k != "lights"}
    out = first(vals)
    out["lights"] = [first(light) for light in vals["lights"]]
    for d in [out, *out["lights"]]:
        for k in ("ndotl", "rdotv", "ndoth", "att", "spot", "S"):
            if k in d:
                d[k] = float(d[k])
    out["color"] = np.clip(out["color"], 0.0, 1.0)
    out["face"] = int(fi)
    out["front"] = bool(front[y, x])
    return out
