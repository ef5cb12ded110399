"""The compiled kernels of `cull.py` (numba, loaded on first use there): project the points,
then keep the faces that can cover a pixel centre."""
from __future__ import annotations

import math

from meshio_course.jit import njit

_BIG = 4              # pixel centres in a triangle's box above which it is kept untested


@njit(cache=True, nogil=True)
def _project(points, mvp, width, height, xs, ys, ok):
    for i in range(points.shape[0]):
        x, y, z = points[i, 0], points[i, 1], points[i, 2]
        w = mvp[3, 0] * x + mvp[3, 1] * y + mvp[3, 2] * z + mvp[3, 3]
        if w > 1e-12:
            xs[i] = ((mvp[0, 0] * x + mvp[0, 1] * y + mvp[0, 2] * z + mvp[0, 3]) / w + 1.0) * 0.5 * width
            ys[i] = ((mvp[1, 0] * x + mvp[1, 1] * y + mvp[1, 2] * z + mvp[1, 3]) / w + 1.0) * 0.5 * height
            ok[i] = True
        else:
            ok[i] = False


@njit(cache=True, nogil=True, inline="always")
def _inside(px, py, ax, ay, bx, by, cx, cy, s, margin):
    """Pixel centre (px, py) inside triangle abc (orientation s = +-1), or within margin."""
    for k in range(3):
        if k == 0:
            x0, y0, x1, y1 = ax, ay, bx, by
        elif k == 1:
            x0, y0, x1, y1 = bx, by, cx, cy
        else:
            x0, y0, x1, y1 = cx, cy, ax, ay
        ex, ey = x1 - x0, y1 - y0
        e = s * (ex * (py - y0) - ey * (px - x0))
        if e < -margin * math.sqrt(ex * ex + ey * ey):
            return False
    return True


@njit(cache=True, nogil=True)
def _covering(faces, xs, ys, ok, width, height, margin, keep):
    count = 0
    for f in range(faces.shape[0]):
        a, b, c = faces[f, 0], faces[f, 1], faces[f, 2]
        if not (ok[a] and ok[b] and ok[c]):
            keep[count] = f
            count += 1
            continue
        ax, ay, bx, by, cx, cy = xs[a], ys[a], xs[b], ys[b], xs[c], ys[c]
        i0 = math.ceil(max(min(ax, bx, cx) - margin - 0.5, 0.0))
        i1 = math.floor(min(max(ax, bx, cx) + margin - 0.5, width - 1.0))
        if i0 > i1:
            continue
        j0 = math.ceil(max(min(ay, by, cy) - margin - 0.5, 0.0))
        j1 = math.floor(min(max(ay, by, cy) + margin - 0.5, height - 1.0))
        if j0 > j1:
            continue
        if (i1 - i0 + 1) * (j1 - j0 + 1) > _BIG:
            keep[count] = f
            count += 1
            continue
        s = 1.0 if (bx - ax) * (cy - ay) - (by - ay) * (cx - ax) >= 0.0 else -1.0
        hit = False
        for i in range(int(i0), int(i1) + 1):
            for j in range(int(j0), int(j1) + 1):
                if _inside(i + 0.5, j + 0.5, ax, ay, bx, by, cx, cy, s, margin):
                    hit = True
                    break
            if hit:
                break
        if hit:
            keep[count] = f
            count += 1
    return count
