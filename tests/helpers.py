"""Helpers shared by the shading tests (test meshes, masks, comparisons, failure images).

Thresholds (stated once, used by every oracle comparison):
* interior pixels: covered in the oracle, eroded by 2 px (the silhouette edge masked);
* in `flat` mode also pixels whose centre lies within 1/64 px of a triangle edge
  (there the GPU's tie-breaking rule picks one of two differently shaded faces);
* per channel: mean |VTK - oracle| <= 1/255 and max <= 3/255.
"""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np

import meshio_course
from meshio_course.mesh import CourseMesh
from meshio_course.resources import TEAPOT
from shading_lab.render.headless import render_image
from shading_lab.render.images import save_image
from tests import oracle

ROOT = Path(__file__).resolve().parent.parent
FAILURES = ROOT / "tests" / "failures"
BASELINES = ROOT / "tests" / "baselines"
MEAN_TOL = 1.0 / 255
MAX_TOL = 3.0 / 255
EDGE_TOL_PX = 1.0 / 64


def uv_sphere(nu: int = 24, nv: int = 12, radius: float = 1.0, exact_normals: bool = True) -> CourseMesh:
    """A UV sphere (poles on z), outward winding, normals = the exact sphere normals."""
    pts = [[0.0, 0.0, 1.0]]
    for i in range(1, nv):
        th = np.pi * i / nv
        for j in range(nu):
            ph = 2 * np.pi * j / nu
            pts.append([np.sin(th) * np.cos(ph), np.sin(th) * np.sin(ph), np.cos(th)])
    pts.append([0.0, 0.0, -1.0])
    pts = np.array(pts)
    f = [[0, 1 + j, 1 + (j + 1) % nu] for j in range(nu)]
    for i in range(nv - 2):
        for j in range(nu):
            a = 1 + i * nu + j
            b = 1 + i * nu + (j + 1) % nu
            f += [[a, a + nu, b + nu], [a, b + nu, b]]
    last = len(pts) - 1
    base = 1 + (nv - 2) * nu
    f += [[last, base + (j + 1) % nu, base + j] for j in range(nu)]
    return CourseMesh(pts * radius, np.array(f), pts if exact_normals else None)


def hemisphere_bowl(nu: int = 24, nv: int = 8) -> CourseMesh:
    """The back half (z <= 0) of a unit sphere, open toward +z: seen from +z one looks inside."""
    s = uv_sphere(nu, 2 * nv)
    keep = np.all(s.points[s.faces][:, :, 2] <= 1e-9, axis=1)
    faces = s.faces[keep]
    used = np.unique(faces)
    remap = -np.ones(len(s.points), dtype=np.int64)
    remap[used] = np.arange(len(used))
    return CourseMesh(s.points[used], remap[faces], s.normals[used])


def teapot():
    return meshio_course.read(TEAPOT)


def erode(mask: np.ndarray, k: int = 2) -> np.ndarray:
    m = mask.copy()
    for _ in range(k):
        e = m.copy()
        e[1:] &= m[:-1]
        e[:-1] &= m[1:]
        e[:, 1:] &= m[:, :-1]
        e[:, :-1] &= m[:, 1:]
        e[1:, 1:] &= m[:-1, :-1]
        e[:-1, :-1] &= m[1:, 1:]
        e[1:, :-1] &= m[:-1, 1:]
        e[:-1, 1:] &= m[1:, :-1]
        m = e
    return m


def interior(details: dict, interpolation: str) -> np.ndarray:
    m = erode(details["mask"], 2)
    if interpolation == "flat":
        m &= details["edge"] > EDGE_TOL_PX
    return m


def save_failure(name: str, rendered: np.ndarray, expected: np.ndarray) -> Path:
    """Write rendered, expected and a difference image under tests/failures/; returns the folder."""
    FAILURES.mkdir(parents=True, exist_ok=True)
    r = np.asarray(rendered)
    e = np.asarray(expected)
    if r.dtype != np.uint8:
        r = np.clip(np.rint(r * 255), 0, 255).astype(np.uint8)
    if e.dtype != np.uint8:
        e = np.clip(np.rint(e * 255), 0, 255).astype(np.uint8)
    d = np.abs(r.astype(int) - e.astype(int))
    diff = np.clip(d * 16, 0, 255).astype(np.uint8)       # amplified
    save_image(FAILURES / f"{name}_rendered.png", r)
    save_image(FAILURES / f"{name}_expected.png", e)
    save_image(FAILURES / f"{name}_diff.png", diff[..., :3] if diff.shape[-1] == 4 else diff)
    return FAILURES


def compare_with_oracle(name, mesh, state, size=(160, 120), *, model_matrix=None,
                        mean_tol=MEAN_TOL, max_tol=MAX_TOL, exclude=None):
    """Render with VTK and the oracle; assert the interior agrees; return (vtk float, details).
    `exclude(details)` may name more pixels to leave out (a bool mask), e.g. a spotlight's
    cone edge, where the formula jumps."""
    img = render_image(mesh, state, size, model_matrix=model_matrix).astype(np.float64) / 255.0
    det = oracle.render_details(mesh, state, size, model_matrix)
    inner = interior(det, state.interpolation)
    if exclude is not None:
        inner &= ~exclude(det)
    assert inner.sum() > 200, f"{name}: too few interior pixels ({inner.sum()}) to compare"
    d = np.abs(img - det["image"])[inner]
    mean, mx = float(d.mean()), float(d.max())
    if not (mean <= mean_tol and mx <= max_tol):
        folder = save_failure(name, img, det["image"])
        raise AssertionError(f"{name}: VTK vs oracle mean {mean * 255:.3f}/255 (limit {mean_tol * 255:.2f}), "
                             f"max {mx * 255:.2f}/255 (limit {max_tol * 255:.2f}); images in {folder}")
    return img, det


def reader_gone(args: list[str], **kw) -> tuple[int, str]:
    """Run `python *args` with its stdout a pipe whose reader has already left (as `| head -1`
    does once it has its line); returns (exit code, stderr)."""
    p = subprocess.Popen([sys.executable, *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, **kw)
    p.stdout.close()
    err = p.stderr.read().decode()
    return p.wait(timeout=120), err


def interrupted_run(args: list[str], *, after: float | str | None = None, when_stderr_has: str | None = None,
                    not_before: float = 0.0, timeout: float = 120, **kw) -> tuple[int, str, float | None]:
    """Run `python *args` with SIGINT's default handler (a non-interactive shell's background
    job ignores SIGINT, and a child inherits that) and send it SIGINT `after` seconds, or once
    its stderr shows `when_stderr_has`, or with after="started" as soon as it runs a second
    thread (Linux: `meshio_course.cli.interrupt`'s watchdog is the first, started once the
    command has taken over Ctrl-C), and in any case no sooner than `not_before` seconds after
    the start; returns (exit code, stderr, seconds from the signal to the exit, None when the
    child ended before the signal)."""
    import signal
    import threading
    import time

    p = subprocess.Popen([sys.executable, *args], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                         text=True, preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL), **kw)
    lines: list[str] = []
    seen = threading.Event()

    def pump():
        for line in p.stderr:
            lines.append(line)
            if when_stderr_has is not None and when_stderr_has in line:
                seen.set()

    reader = threading.Thread(target=pump, daemon=True)
    reader.start()
    start = time.monotonic()
    if when_stderr_has is not None:
        while not seen.wait(0.01) and p.poll() is None and time.monotonic() - start < timeout:
            pass
    elif after == "started":
        import os
        while p.poll() is None and time.monotonic() - start < timeout:
            try:
                if len(os.listdir(f"/proc/{p.pid}/task")) > 1:
                    break
            except FileNotFoundError:
                break
            time.sleep(0.001)
    else:
        time.sleep(float(after or 0.0))
    time.sleep(max(0.0, not_before - (time.monotonic() - start)))
    sent = None
    if p.poll() is None:
        p.send_signal(signal.SIGINT)
        sent = time.monotonic()
    rc = p.wait(timeout=timeout)
    ended = time.monotonic()
    reader.join(timeout=10)
    return rc, "".join(lines), (ended - sent) if sent is not None else None


OWN_PROCESS = "SHADING_LAB_TEST_OWN_PROCESS"


def in_own_process(test_file: str, name: str) -> bool:
    """Whether the caller, test `name` of `test_file`, already runs in a process of its own;
    if not, run it in a fresh pytest process and assert that it passed.  For a test that an
    earlier test's GLX context (any Qt view drawn in the same thread) would change: after one,
    finalizing an EGL window leaves the thread's other EGL windows drawing their background
    only (docs/shading.md), which a fresh process, as a web session or `shading-lab render`
    runs in, never sees."""
    import os
    if os.environ.get(OWN_PROCESS) == "1":
        return True
    done = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider",
                           f"{test_file}::{name}"], env={**os.environ, OWN_PROCESS: "1"},
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stdout[-4000:] + done.stderr[-2000:]
    return False
