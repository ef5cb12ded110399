"""The atomic writer's promises (`meshio_course.files`): fsync, symbolic links, the umask, nothing
left behind by a killed write."""
from __future__ import annotations

import os
import stat
import subprocess
import sys

import numpy as np
import pytest

import meshio_course as mc
from meshio_course import files


def _mesh():
    return mc.CourseMesh(np.eye(3), [[0, 1, 2]], np.tile([0.0, 0.0, 1.0], (3, 1)))


def _scheme(monkeypatch, tmp_path, scheme):
    """Force the portable named scheme, or check the unnamed one (O_TMPFILE) is there."""
    if scheme == "named":
        monkeypatch.setattr(files, "_unnamed", lambda folder: None)
        return
    fd = files._unnamed(str(tmp_path))
    if fd is None:
        pytest.skip("no O_TMPFILE on this system or file system")
    os.close(fd)


_KILLED_MID_WRITE = """
import os, signal, sys
from meshio_course.files import atomic_path
with atomic_path(sys.argv[1], ".tmp") as tmp:
    with open(tmp, "wb") as f:
        f.write(b"x" * (1 << 20))
        f.flush()
        os.kill(os.getpid(), signal.SIGKILL)
"""


def test_atomic_writes_go_through_a_symbolic_link(tmp_path):
    real = tmp_path / "real.obj"
    real.write_text("old")
    link = tmp_path / "link.obj"
    link.symlink_to(real)
    mc.write(link, _mesh())
    assert link.is_symlink() and os.readlink(link) == str(real)
    assert mc.read(real).n_faces == 1
    assert sorted(p.name for p in tmp_path.iterdir()) == ["link.obj", "real.obj"]


@pytest.mark.parametrize("scheme", ["unnamed", "named"])
def test_atomic_writes_are_flushed_to_disk_before_the_file_gets_its_name(tmp_path, monkeypatch, scheme):
    _scheme(monkeypatch, tmp_path, scheme)
    events = []
    real_fsync, real_replace, real_into_place = os.fsync, os.replace, files._into_place
    monkeypatch.setattr(os, "fsync", lambda fd: (events.append("fsync"), real_fsync(fd))[1])
    monkeypatch.setattr(os, "replace", lambda a, b: (events.append("name"), real_replace(a, b))[1])
    monkeypatch.setattr(files, "_into_place", lambda fd, t: (events.append("name"), real_into_place(fd, t))[1])
    mc.write(tmp_path / "m.obj", _mesh())
    assert events[:2] == ["fsync", "name"] and mc.read(tmp_path / "m.obj").n_faces == 1


@pytest.mark.parametrize("target_exists", [False, True])
def test_a_write_killed_half_way_leaves_nothing_behind(tmp_path, target_exists):
    """On Linux the file being written has no name (O_TMPFILE): a kill leaves no temporary file."""
    fd = files._unnamed(str(tmp_path))
    if fd is None:
        pytest.skip("no O_TMPFILE on this system or file system: the named scheme can leave one")
    os.close(fd)
    target = tmp_path / "out.obj"
    if target_exists:
        target.write_text("old")
    r = subprocess.run([sys.executable, "-c", _KILLED_MID_WRITE, str(target)], capture_output=True, timeout=60)
    assert r.returncode == -9
    assert sorted(p.name for p in tmp_path.iterdir()) == (["out.obj"] if target_exists else [])
    if target_exists:
        assert target.read_text() == "old"


@pytest.mark.parametrize("scheme", ["unnamed", "named"])
def test_atomic_writes_replace_an_existing_file_and_leave_no_temporary(tmp_path, monkeypatch, scheme):
    _scheme(monkeypatch, tmp_path, scheme)
    (tmp_path / "m.obj").write_text("old")
    mc.write(tmp_path / "m.obj", _mesh())
    assert mc.read(tmp_path / "m.obj").n_faces == 1
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.obj"]


def test_an_unnamed_file_the_kernel_will_not_link_is_copied_into_place(tmp_path, monkeypatch):
    """Some kernels refuse linkat for O_TMPFILE files (EXDEV): the file is copied, then renamed."""
    _scheme(monkeypatch, tmp_path, "unnamed")
    monkeypatch.setattr(files, "_link", lambda fd, name: False)
    mc.write(tmp_path / "m.obj", _mesh())
    assert mc.read(tmp_path / "m.obj").n_faces == 1
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.obj"]
    mode = stat.S_IMODE((tmp_path / "m.obj").stat().st_mode)
    assert mode == 0o666 & ~files._UMASK


def test_atomic_writes_never_change_the_process_umask(tmp_path, monkeypatch):
    def no_umask(mask):
        raise AssertionError("os.umask changed while writing")
    monkeypatch.setattr(os, "umask", no_umask)
    mc.write(tmp_path / "m.obj", _mesh())
    mode = stat.S_IMODE((tmp_path / "m.obj").stat().st_mode)
    assert mode == 0o666 & ~files._UMASK


def test_the_umask_is_read_without_changing_it():
    mask = os.umask(0o027)
    try:
        r = subprocess.run([sys.executable, "-c", "from meshio_course import files; print(oct(files._UMASK))"],
                           capture_output=True, text=True, timeout=60)
    finally:
        os.umask(mask)
    assert r.stdout.strip() == "0o27"



def test_a_device_or_pipe_is_never_replaced(tmp_path):
    # as root, a write "to" /dev/null once replaced the device node with a regular file
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    with pytest.raises(OSError, match="not a regular file"):
        with files.atomic_path(fifo, ".ply") as tmp:
            open(tmp, "wb").close()
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode) and sorted(p.name for p in tmp_path.iterdir()) == ["pipe"]


@pytest.mark.parametrize("scheme", ["unnamed", "named"])
def test_a_replaced_file_keeps_its_permissions(tmp_path, monkeypatch, scheme):
    _scheme(monkeypatch, tmp_path, scheme)
    private = tmp_path / "m.obj"
    private.write_text("old")
    private.chmod(0o600)
    mc.write(private, _mesh())
    assert mc.read(private).n_faces == 1 and stat.S_IMODE(private.stat().st_mode) == 0o600


def test_a_file_this_process_may_not_write_is_not_replaced(tmp_path, monkeypatch):
    target = tmp_path / "m.obj"
    target.write_text("old")
    monkeypatch.setattr(files.os, "access", lambda path, how: how != os.W_OK)     # as for a user, not root
    with pytest.raises(OSError, match="read-only"):
        mc.write(target, _mesh())
    assert target.read_text() == "old"
