"""The installed program: build the sdist, build the wheel from it, install the wheel into a fresh
virtual environment and run the commands from a folder outside the checkout.

The fresh environment gets the dependencies through a .pth line naming the test
environment's site-packages (which holds the dependencies and only an editable hook of
the project, which a .pth-added folder does not run), so nothing is downloaded and the
project itself can come from nowhere but the wheel.
"""
from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import sysconfig
import tarfile
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
DATA = ("meshio_course/resources/teapot.course", "meshio_course/resources/teapot.obj",
        "meshio_course/resources/newell_teapot.txt")


def _run(args, **kw):
    kw.setdefault("capture_output", True)
    kw.setdefault("text", True)
    kw.setdefault("timeout", 300)
    return subprocess.run([str(a) for a in args], **kw)


def _source_copy(dest: Path) -> Path:
    """The files a clean clone has (git's list when there is one), copied to `dest`."""
    listed = _run(["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"], cwd=ROOT)
    if listed.returncode == 0:
        names = [n for n in listed.stdout.split("\0") if n]
    else:
        names = [str(p.relative_to(ROOT)) for p in ROOT.rglob("*") if p.is_file()
                 and not str(p.relative_to(ROOT)).startswith((".venv", ".git", "build"))]
    for name in names:
        src = ROOT / name
        if src.is_file():
            (dest / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dest / name)
    return dest


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """(sdist, wheel): the sdist from a copy of the checkout, the wheel from the unpacked sdist."""
    tmp = tmp_path_factory.mktemp("dist")
    src = _source_copy(tmp / "src")
    out = tmp / "out"
    out.mkdir()
    hooks = "import sys; from setuptools import build_meta as b; print(getattr(b, sys.argv[1])(sys.argv[2]))"
    r = _run([sys.executable, "-c", hooks, "build_sdist", out], cwd=src)
    assert r.returncode == 0, r.stderr[-3000:]
    assert "SetuptoolsDeprecationWarning" not in r.stderr, r.stderr[-3000:]
    sdist = out / r.stdout.strip().splitlines()[-1]
    with tarfile.open(sdist) as tar:
        tar.extractall(tmp / "unpacked", filter="data")
    unpacked = next((tmp / "unpacked").iterdir())
    r = _run([sys.executable, "-c", hooks, "build_wheel", out], cwd=unpacked)
    assert r.returncode == 0, r.stderr[-3000:]
    assert "SetuptoolsDeprecationWarning" not in r.stderr, r.stderr[-3000:]
    return sdist, out / r.stdout.strip().splitlines()[-1]


@pytest.fixture(scope="module")
def fresh(built, tmp_path_factory):
    """A fresh virtual environment with the wheel installed: (its bin folder, its site-packages)."""
    venv = tmp_path_factory.mktemp("venv") / "fresh"
    r = _run([sys.executable, "-m", "venv", "--without-pip", venv])
    assert r.returncode == 0, r.stderr
    python = venv / "bin" / "python"
    r = _run([sys.executable, "-m", "pip", "--python", python, "install", "--no-deps", "--no-index",
              "--no-compile", "-q", built[1]])
    assert r.returncode == 0, r.stderr[-3000:]
    site = Path(_run([python, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"]).stdout.strip())
    (site / "dependencies.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    return venv / "bin", site


@pytest.fixture
def outside(tmp_path):
    """A working folder outside the checkout and an environment with no path into it."""
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME", "VIRTUAL_ENV")}
    env["SHADING_LAB_SETTINGS"] = str(tmp_path / "settings.ini")
    work = tmp_path / "work"
    work.mkdir()
    return work, env


def test_the_wheel_holds_the_packages_their_data_and_the_licence(built):
    names = zipfile.ZipFile(built[1]).namelist()
    for name in DATA + ("meshio_course/py.typed", "shading_lab/py.typed", "shading_lab/core/phong.py",
                        "shading_lab/qt/view/scene_view.py", "meshio_course/normals/_kernels.py",
                        "meshio_course/paraview/plugin/CourseFormat.py", "meshio_course/paraview/loader.py",
                        "shading_lab/paraview/pvrender.py", "meshio_course/course/numpy_engine.py",
                        "shading_lab/qt/i18n/shading_lab_ko.qm"):
        assert name in names, name
    assert any(n.endswith(".dist-info/licenses/LICENSE") for n in names)
    tops = {n.split("/")[0] for n in names}
    assert tops == {"meshio_course", "shading_lab", f"{Path(built[1]).name.split('-')[0]}-"
                    f"{Path(built[1]).name.split('-')[1]}.dist-info"}, tops
    meta = zipfile.ZipFile(built[1]).read(next(n for n in names if n.endswith("METADATA"))).decode()
    assert "License-Expression: MIT" in meta


def test_the_wheel_ships_the_user_pages_and_not_the_measurement_logs(built):
    from shading_lab.docs import PAGES

    wheel = zipfile.ZipFile(built[1])
    names = set(wheel.namelist())
    for page in PAGES:
        assert f"shading_lab/docs/{page}" in names, page
        text = wheel.read(f"shading_lab/docs/{page}").decode()
        for target in re.findall(r"\]\(([^)\s]+)\)", text):
            if not re.match(r"[a-z]+:|#", target):
                assert f"shading_lab/docs/{target.split('#')[0]}" in names, (page, target)
    logs = {p.name for p in (ROOT / "benchmarks" / "results").iterdir()}
    assert "runs.md" in logs and "normals_speed_accuracy.md" in logs
    assert not {n.rsplit("/", 1)[-1] for n in names} & logs


def test_the_sdist_holds_the_data_tests_and_docs(built):
    with tarfile.open(built[0]) as tar:
        names = {n.split("/", 1)[1] for n in tar.getnames() if "/" in n}
    for name in ("resources/teapot.course", "resources/teapot.obj", "resources/newell_teapot.txt", "LICENSE",
                 "CHANGELOG.md", "README.md", "tests/package/test_wheel.py", "docs/architecture.md", "pyproject.toml",
                 "app/qt/i18n/shading_lab_ko.ts", "app/qt/i18n/shading_lab_ko.qm"):
        assert name in names, name


def test_the_installed_packages_come_from_the_wheel(fresh, outside):
    bin_, site = fresh
    work, env = outside
    r = _run([bin_ / "python", "-c", "import shading_lab, meshio_course, meshio_course.resources as r; "
              "print(shading_lab.__file__); print(meshio_course.__file__); print(r.TEAPOT)"], cwd=work, env=env)
    assert r.returncode == 0, r.stderr
    for line in r.stdout.splitlines():
        assert line.startswith(str(site)), line
    r = _run([sys.executable, "-m", "pip", "--python", bin_ / "python", "check"], cwd=work, env=env)
    assert r.returncode == 0, r.stdout + r.stderr


def test_shading_lab_render_on_the_bundled_teapot(fresh, outside):
    bin_, _ = fresh
    work, env = outside
    r = _run([bin_ / "shading-lab", "render", "-o", "teapot.png", "--size", "96x72"], cwd=work, env=env)
    assert r.returncode == 0, r.stderr
    data = (work / "teapot.png").read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 500


def test_course_mesh_info_on_the_bundled_teapot(fresh, outside):
    bin_, site = fresh
    work, env = outside
    teapot = site / "meshio_course" / "resources" / "teapot.obj"
    r = _run([bin_ / "course-mesh", "info", teapot], cwd=work, env=env)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert len(lines) == 4 and lines[0].startswith("Center: (") and lines[1].startswith("Box length in x")


def test_the_headless_fallback_of_shading_lab(fresh, outside):
    bin_, _ = fresh
    work, env = outside
    for k in ("DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"):
        env.pop(k, None)
    r = _run([bin_ / "shading-lab"], cwd=work, env=env)
    assert r.returncode == 0, r.stderr
    assert "no display" in r.stderr and (work / "teapot.png").stat().st_size > 1000
    assert r.stdout.splitlines()[0].startswith("Center: (")


@pytest.mark.parametrize("command", [["shading-lab", "--version"], ["course-mesh", "--version"],
                                     ["python", "-m", "shading_lab", "--version"],
                                     ["python", "-m", "meshio_course", "--version"]])
def test_versions_and_module_entry_points(fresh, outside, command):
    bin_, _ = fresh
    work, env = outside
    r = _run([bin_ / command[0], *command[1:]], cwd=work, env=env)
    assert r.returncode == 0, r.stderr
    name = "course-mesh" if "meshio_course" in command or "course-mesh" in command else "shading-lab"
    assert r.stdout.strip().startswith(name) and r.stdout.strip().split()[-1][0].isdigit()


def test_uninstall_leaves_nothing_behind_and_numba_caches_in_the_users_folder(built, tmp_path):
    """Install, compile the kernels (normals of a file that has none), uninstall: not one file of
    the packages is left in site-packages; numba's cache is in the user's cache folder."""
    venv = tmp_path / "venv"
    assert _run([sys.executable, "-m", "venv", "--without-pip", venv]).returncode == 0
    python = venv / "bin" / "python"
    pip = [sys.executable, "-m", "pip", "--python", python]
    r = _run([*pip, "install", "--no-deps", "--no-index", "-q", built[1]])
    assert r.returncode == 0, r.stderr[-3000:]
    site = Path(_run([python, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"]).stdout.strip())
    (site / "dependencies.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME", "VIRTUAL_ENV",
                                                             "NUMBA_CACHE_DIR")}
    env.update(HOME=str(tmp_path / "home"), XDG_CACHE_HOME=str(tmp_path / "cache"))
    work = tmp_path / "work"
    work.mkdir()
    (work / "tri.course").write_text("4 2\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 1 2\n1 3 2\n")
    r = _run([venv / "bin" / "course-mesh", "convert", "tri.course", "tri.ply"], cwd=work, env=env)
    assert r.returncode == 0, r.stderr[-3000:]
    cached = [p for p in (tmp_path / "cache" / "shading-lab" / "numba").rglob("*.nbi")]
    assert cached, "the kernels were not cached in the user's cache folder"
    r = _run([*pip, "uninstall", "-y", "-q", "shading-lab"])
    assert r.returncode == 0, r.stderr[-3000:]
    left = sorted(str(p.relative_to(site)) for p in site.rglob("*")
                  if p.relative_to(site).parts[0] in ("meshio_course", "shading_lab"))
    assert left == [], left
