"""The independent oracle: a NumPy z-buffer rasteriser that evaluates the lecture's Phong formula.

Owned here: the reference picture every VTK rendering is tested against, the
per-pixel explanation the GUI shows (`probe`), and the definitions both the
oracle and the VTK scene share (no VTK, no Qt imported):

* `shading_geometry(mesh, state)`: the points, faces and unit vertex normals that
  are shaded (normals source, crease splitting, repair of bad normals);
* `model_matrix_for(points, state, aspect)`: the model matrix of each camera mode;
* `orbit_view(eye)` / `orbit_projection(...)`: the orbit camera's conventions.

The formula, per colour channel, in world (scene) coordinates:

    I = Ka La + Kd Ld max(l.n, 0) + Ks Ls max(r.v, 0)^shininess,   r = 2 (l.n) n - l,

with the specular term 0 where l.n <= 0 and 0^0 taken as 1 (shininess 0: the
highlight fills the lit side).  l = (q - p)/|q - p| for a positional light
(l = n when p sits on the light) or q/|q| for a directional one ("from q toward
the origin"; +z when q = 0); v = (c - p)/|c - p| with c = `camera_position`.
Points go through the model matrix M, normals through its inverse transpose.

Cameras.  `course`: identity view and projection, up to the depth flip
F = diag(1, 1, -1, 1): NDC = F M p, so larger z is nearer the viewer (an identity
projection alone would make OpenGL's depth test keep the farthest fragment).
`orbit`: perspective, vertical field of view 30 degrees, looking from c at the
origin with +y up (+z up when c lies on the y axis), M = fit_matrix(points, 1).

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

import math

import numpy as np

__all__ = ["render", "render_details", "probe", "shade", "rasterize", "shading_geometry", "model_matrix_for",
           "orbit_view", "orbit_projection", "ORBIT_VIEW_ANGLE", "DEPTH_FLIP"]

ORBIT_VIEW_ANGLE = 30.0
DEPTH_FLIP = np.diag([1.0, 1.0, -1.0, 1.0])
_TINY = 1e-12


# --------------------------------------------------------------------------- shared definitions
def _unit(a: np.ndarray, fallback=(0.0, 0.0, 1.0)) -> np.ndarray:
    a = np.asarray(a, dtype=np.float64)
    n = np.linalg.norm(a, axis=-1, keepdims=True)
    ok = np.isfinite(n) & (n > _TINY)
    out = np.where(ok, a / np.where(ok, n, 1.0), np.asarray(fallback, dtype=np.float64))
    return out


def _area_normals(points, faces) -> np.ndarray:
    """Area-weighted vertex normals (zero where no valid face): the repair fallback."""
    p, f = np.asarray(points, np.float64), np.asarray(faces, np.int64)
    acc = np.zeros_like(p)
    if f.size:
        fn = np.cross(p[f[:, 1]] - p[f[:, 0]], p[f[:, 2]] - p[f[:, 0]])
        for k in range(3):
            np.add.at(acc, f[:, k], fn)
    return acc


def _repair_normals(points, faces, normals) -> np.ndarray:
    """Unit normals; zero-length or non-finite ones are replaced by the area-weighted
    normal of their faces, and by +z where the vertex has no valid face."""
    n = np.array(normals, dtype=np.float64)
    length = np.linalg.norm(n, axis=1)
    bad = ~np.isfinite(length) | (length <= _TINY)
    if bad.any():
        n[bad] = _area_normals(points, faces)[bad]
    return _unit(n)


def shading_geometry(mesh, state):
    """(points, faces, unit normals) that are shaded for `mesh` under `state`.

    normals_source `file` takes `mesh.normals`; `constant`, `area`, `angle`, `max`
    compute them with `meshio_course.normals.vertex_normals`.  crease_angle > 0
    splits vertices along sharper edges (`split_creases`) and recomputes the
    normals with the chosen weighting (`angle` for the file source).  Normals that
    are zero or not finite are repaired (see `_repair_normals`).
    """
    points = np.asarray(mesh.points, dtype=np.float64)
    faces = np.asarray(mesh.faces, dtype=np.int64)
    source = state.normals_source
    weighting = source if source != "file" else getattr(mesh, "weighting", "angle")
    _nm = None
    if source != "file" or state.crease_angle > 0:   # numba kernels: import only when needed
        try:
            from meshio_course import normals as _nm
        except ImportError:  # pragma: no cover - the normals module is part of the project
            _nm = None
    if state.crease_angle > 0 and _nm is not None and hasattr(_nm, "split_creases"):
        points, faces, _ = _nm.split_creases(points, faces, state.crease_angle)
        normals = _nm.vertex_normals(points, faces, weighting)
    elif source == "file" or _nm is None:
        normals = mesh.normals
    else:
        normals = _nm.vertex_normals(points, faces, source)
    return points, faces, _repair_normals(points, faces, normals)


def model_matrix_for(points, state, aspect: float) -> np.ndarray:
    """The model matrix of the camera mode: fit_matrix with the window's aspect in
    `course` (aspect-corrected, hence non-uniform), with aspect 1 in `orbit`."""
    from meshio_course.mesh import fit_matrix
    return fit_matrix(points, aspect if state.camera == "course" else 1.0)


def orbit_up(eye) -> np.ndarray:
    e = _unit(np.asarray(eye, dtype=np.float64))
    return np.array([0.0, 0.0, 1.0]) if abs(e[1]) > 0.999 else np.array([0.0, 1.0, 0.0])


def orbit_view(eye) -> np.ndarray:
    """4x4 look-at matrix from `eye` to the origin (OpenGL: the camera looks down -z)."""
    eye = np.asarray(eye, dtype=np.float64)
    back = _unit(eye)                      # +z of the camera frame
    right = _unit(np.cross(orbit_up(eye), back))
    up = np.cross(back, right)
    v = np.eye(4)
    v[0, :3], v[1, :3], v[2, :3] = right, up, back
    v[:3, 3] = -v[:3, :3] @ eye
    return v


def orbit_projection(aspect: float, near: float, far: float, angle: float = ORBIT_VIEW_ANGLE):
    f = 1.0 / math.tan(math.radians(angle) / 2.0)
    p = np.zeros((4, 4))
    p[0, 0], p[1, 1] = f / aspect, f
    p[2, 2], p[2, 3] = (near + far) / (near - far), 2.0 * near * far / (near - far)
    p[3, 2] = -1.0
    return p


def orbit_clipping(eye) -> tuple[float, float]:
    """Near and far planes that hold the fitted model (inside the sphere of radius sqrt(3))."""
    d = float(np.linalg.norm(eye))
    r = math.sqrt(3.0) * 1.01
    return max(d - r, d * 1e-3, 1e-4), d + r


# --------------------------------------------------------------------------- the formula
def shade(p, n, state, *, eye=None, split=False):
    """The lecture's formula at points `p` (k, 3) with unit normals `n` (k, 3), world frame.

    Returns the colour (k, 3) (not clamped), or with `split=True` a dict with
    l, v, r, ndotl, rdotv and the ambient, diffuse, specular terms (k, 3) each.
    Only the terms `state.terms` selects are added into the colour.
    """
    p = np.asarray(p, dtype=np.float64).reshape(-1, 3)
    n = np.asarray(n, dtype=np.float64).reshape(-1, 3)
    Ka, Kd, Ks = (np.asarray(k, dtype=np.float64) for k in state.coefficients())
    La, Ld, Ls = (np.asarray(x, dtype=np.float64) for x in (state.la, state.ld, state.ls))
    q = np.asarray(state.light_position, dtype=np.float64)
    c = np.asarray(state.camera_position if eye is None else eye, dtype=np.float64)
    if state.light_positional:
        d = q - p
        dist = np.linalg.norm(d, axis=1, keepdims=True)
        at = dist <= _TINY
        l = np.where(at, n, d / np.where(at, 1.0, dist))
    else:
        l = np.broadcast_to(_unit(q), p.shape)
    d = c - p
    dist = np.linalg.norm(d, axis=1, keepdims=True)
    at = dist <= _TINY
    v = np.where(at, n, d / np.where(at, 1.0, dist))
    ndotl = np.einsum("ij,ij->i", n, l)
    r = 2.0 * ndotl[:, None] * n - l
    rdotv = np.einsum("ij,ij->i", r, v)
    lit = ndotl > 0
    with np.errstate(divide="ignore", invalid="ignore", over="ignore", under="ignore"):
        spec = np.where(lit, np.power(np.maximum(rdotv, 0.0), state.shininess), 0.0)
    spec = np.nan_to_num(spec, nan=0.0)
    ambient = np.broadcast_to(Ka * La, p.shape)
    diffuse = (Kd * Ld)[None, :] * np.maximum(ndotl, 0.0)[:, None]
    specular = (Ks * Ls)[None, :] * spec[:, None]
    t = state.terms
    color = ((ambient if t in ("all", "ambient") else 0.0)
             + (diffuse if t in ("all", "diffuse") else 0.0)
             + (specular if t in ("all", "specular") else 0.0)) + np.zeros(p.shape)
    if not split:
        return color
    return {"l": l, "v": v, "r": r, "ndotl": ndotl, "rdotv": rdotv, "ambient": np.array(ambient),
            "diffuse": diffuse, "specular": specular, "color": color}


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
        M = model_matrix_for(points, state, w / h) if model_matrix is None \
            else np.asarray(model_matrix, dtype=np.float64)
        self.M = M
        self.faces = faces
        self.pw = points @ M[:3, :3].T + M[:3, 3]
        N = np.linalg.inv(M[:3, :3]).T
        self.nw = _unit(normals @ N.T)
        e = self.pw[faces[:, 1]] - self.pw[faces[:, 0]], self.pw[faces[:, 2]] - self.pw[faces[:, 0]]
        self.fnw = _unit(np.cross(*e)) if faces.size else np.zeros((0, 3))
        hom = np.c_[self.pw, np.ones(len(self.pw))]
        if state.camera == "course":
            self.eye = np.asarray(state.camera_position if eye is None else eye, dtype=np.float64)
            clip = hom @ DEPTH_FLIP.T
        else:
            self.eye = np.asarray(state.camera_position if eye is None else eye, dtype=np.float64)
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
        x0 = np.where(ok, px, 0); x1 = x0.copy()
        y0 = np.where(ok, py, 0); y1 = y0.copy()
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
        vert = shade(frame.pw, frame.nw, st, eye=frame.eye, split=True)
        vcol = np.clip(vert["color"], 0.0, 1.0)
        out = {"color": np.einsum("ij,ijk->ik", bary, vcol[tri])}
        if split:
            n = _unit(np.einsum("ij,ijk->ik", bary, frame.nw[tri]))
            pix = shade(p, n, st, eye=frame.eye, split=True)
            out.update({k: pix[k] for k in ("l", "v", "r", "ndotl", "rdotv")})
            for k in ("ambient", "diffuse", "specular"):
                out[k] = np.einsum("ij,ijk->ik", bary, vert[k][tri])
            out.update(p=p, n=n)
        return out
    if st.interpolation == "flat":
        n = frame.fnw[face] * sign
    else:
        n = _unit(np.einsum("ij,ijk->ik", bary, frame.nw[tri])) * sign
    res = shade(p, n, st, eye=frame.eye, split=True)
    res.update(p=p, n=n)
    return res


def render_details(mesh, state, size=(800, 600), model_matrix=None, *, eye=None) -> dict:
    """Like `render`, with the rasteriser's buffers: a dict with image, mask, face
    ((h, w) triangle index, -1 on the background), front (facing) and edge (pixel
    centre's distance to its triangle's nearest edge, in pixels)."""
    frame = _Frame(mesh, state, size, model_matrix, eye)
    face, bary, front, edge = rasterize(frame)
    mask = face >= 0
    w, h = frame.size
    img = np.empty((h, w, 3))
    img[:] = np.asarray(state.background, dtype=np.float64)
    if mask.any():
        vals = _pixel_values(frame, face[mask], bary[mask], front[mask])
        img[mask] = np.clip(vals["color"], 0.0, 1.0)
    return {"image": img, "mask": mask, "face": face, "front": front, "edge": edge}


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

    Returns None on the background, else a dict of float arrays: p, n, l, v, r
    (world frame; n after any back-face flip), ndotl, rdotv, ambient, diffuse,
    specular (RGB terms, each already multiplied by its light colour; in
    `gouraud` they are interpolated from the vertices), color (RGB, clamped:
    the sum of the terms `state.terms` selects), and face (the triangle index).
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
    out = {k: np.asarray(v)[0].copy() if np.ndim(v) else float(v) for k, v in vals.items()}
    for k in ("ndotl", "rdotv"):
        out[k] = float(out[k])
    out["color"] = np.clip(out["color"], 0.0, 1.0)
    out["face"] = int(fi)
    out["front"] = bool(front[y, x])
    return out
