"""Mesh files opened for reading, whatever their format: `open_mesh`; and atomic file writing,
for every file the project writes: `atomic_path`.

`open_mesh` opens without blocking and then checks, so that a path that cannot be a mesh file (a
missing path, a folder, a device, a FIFO, a socket) is refused at once with a MeshFileError, of
the class the caller names (the course reader's own, or the format-neutral base where the format
is not known yet).

A writer gets a temporary path for a file in the target's folder; when it finishes, the file
is flushed to disk (fsync), given the permissions a new file gets, and put in the target's
place in one step; when it fails, nothing is left.  No reader ever sees a partly written
file.  On Linux the file has no name while it is written (O_TMPFILE): the writer's path is
`/proc/self/fd/N`, and the complete file is linked into the folder (linkat), so a process
killed mid-write leaves nothing behind.  Where the kernel refuses that link, the complete
file is copied to a hidden `.shading-lab-*` file beside the target and renamed over it; on
other systems, or a file system without O_TMPFILE, the writer writes such a hidden file
itself (a kill can leave that one).  The path may not end in the target's extension:
writers must be told their format.  A target that is a symbolic link is written through: the link's target is
replaced and the link stays.  OSErrors name the target, not the temporary file.

`discard_unfinished()` removes the hidden files this process is still writing: for an end that
runs no `finally` block (the command line's Ctrl-C watchdog, `meshio_course.cli.interrupt`).
"""
from __future__ import annotations

import contextlib
import ctypes
import errno
import os
import stat
import tempfile
from collections.abc import Iterator
from typing import BinaryIO

from .errors import MeshFileError

__all__ = ["open_mesh", "atomic_path", "discard_unfinished"]

_PREFIX = ".shading-lab-"
_UNFINISHED: set[str] = set()     # the hidden named files being written, until renamed or removed


def open_mesh(path: str | os.PathLike[str], error: type[MeshFileError] = MeshFileError) -> BinaryIO:
    """`path` opened for reading in binary, or an `error` (MeshFileError or a class beneath it)
    for what cannot be a mesh file: a missing path, a folder, a device, a FIFO or a socket.  The
    path is opened without blocking and then checked, so a FIFO with no writer is refused, not
    waited on."""
    path = os.fspath(path)
    flags = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_CLOEXEC", 0)
    try:
        fd = os.open(path, flags)
    except FileNotFoundError:
        raise error(path, None, None, "no such file", "missing") from None
    except IsADirectoryError:
        raise error(path, None, None, "is a folder, not a mesh file", "folder") from None
    except OSError as e:
        raise error(path, None, None, f"cannot open: {e.strerror}", "unreadable") from None
    mode = os.fstat(fd).st_mode
    if not stat.S_ISREG(mode):
        os.close(fd)
        if stat.S_ISDIR(mode):
            raise error(path, None, None, "is a folder, not a mesh file", "folder")
        raise error(path, None, None, "not a regular file (a device, pipe or socket): "
                    "expected a mesh file", "unreadable")
    return os.fdopen(fd, "rb")


def discard_unfinished() -> None:
    """Remove every hidden file this process is still writing (an unnamed one needs nothing:
    it goes with the process)."""
    for name in list(_UNFINISHED):
        with contextlib.suppress(OSError):
            os.unlink(name)
        _UNFINISHED.discard(name)


def _read_umask() -> int:
    """The process's umask, read once at import: from /proc where Linux offers it, else by
    setting and restoring it (done here, at start-up, before any thread writes files)."""
    try:
        with open("/proc/self/status", encoding="ascii") as f:
            for line in f:
                if line.startswith("Umask:"):
                    return int(line.split()[1], 8)
    except (OSError, ValueError):
        pass
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


_UMASK = _read_umask()


def _unnamed(folder: str):
    """An O_TMPFILE descriptor in `folder`, or None where the system or file system has none."""
    flag = getattr(os, "O_TMPFILE", 0)
    if not flag or not os.path.isdir("/proc/self/fd"):
        return None
    try:
        return os.open(folder, flag | os.O_RDWR | os.O_CLOEXEC, 0o600)
    except OSError as e:
        if e.errno in (errno.EOPNOTSUPP, errno.EISDIR, errno.EINVAL, errno.ENOENT):
            return None           # no O_TMPFILE here (ENOENT: old kernels say so for a folder)
        raise


_AT_FDCWD, _AT_EMPTY_PATH, _AT_SYMLINK_FOLLOW = -100, 0x1000, 0x400


def _libc_linkat():
    try:
        return ctypes.CDLL(None, use_errno=True).linkat
    except (OSError, AttributeError):
        return None


_LINKAT = _libc_linkat()


def _link(fd: int, name: str) -> bool:
    """Give the unnamed file `fd` the new name `name`: True when done, False where the kernel
    allows neither way (linkat of the descriptor itself, or of its /proc link).  FileExistsError
    when `name` exists."""
    tries = []
    if _LINKAT is not None:
        tries.append((fd, b"", _AT_EMPTY_PATH))
    tries.append((_AT_FDCWD, f"/proc/self/fd/{fd}".encode(), _AT_SYMLINK_FOLLOW))
    for dirfd, source, flags in tries:
        if _LINKAT is None:
            try:
                os.link(source, name, follow_symlinks=True)
                return True
            except OSError as e:
                code = e.errno or 0
        elif _LINKAT(dirfd, source, _AT_FDCWD, os.fsencode(name), flags) == 0:
            return True
        else:
            code = ctypes.get_errno()
        if code == errno.EEXIST:
            raise FileExistsError(code, os.strerror(code), name)
        if code not in (errno.EXDEV, errno.EPERM, errno.EACCES, errno.ENOENT, errno.EINVAL):
            raise OSError(code, os.strerror(code), name)
    return False


def _hidden_name(folder: str) -> str:
    return os.path.join(folder, f"{_PREFIX}{os.urandom(6).hex()}.tmp")


def _copy_named(fd: int, folder: str) -> str:
    """The unnamed file's bytes copied to a fresh hidden file in `folder`, flushed; its name."""
    out, name = tempfile.mkstemp(prefix=_PREFIX, suffix=".tmp", dir=folder)
    _UNFINISHED.add(name)
    try:
        offset = 0
        while chunk := os.pread(fd, 1 << 20, offset):
            os.write(out, chunk)
            offset += len(chunk)
        os.fchmod(out, stat.S_IMODE(os.fstat(fd).st_mode))       # the mode given to the unnamed file
        os.fsync(out)
    except BaseException:
        os.close(out)
        os.unlink(name)
        _UNFINISHED.discard(name)
        raise
    os.close(out)
    return name


def _into_place(fd: int, target: str) -> None:
    """Give the complete unnamed file `fd` the name `target`, replacing what is there in one step."""
    folder = os.path.dirname(target)
    try:
        if _link(fd, target):
            return
        name = _copy_named(fd, folder)
    except FileExistsError:
        while True:         # a fresh hidden name beside the target, then renamed over it
            name = _hidden_name(folder)
            try:
                _UNFINISHED.add(name)
                if not _link(fd, name):
                    _UNFINISHED.discard(name)
                    name = _copy_named(fd, folder)
                break
            except FileExistsError:
                _UNFINISHED.discard(name)
                continue
    try:
        os.replace(name, target)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(name)
        raise
    finally:
        _UNFINISHED.discard(name)


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike[str], suffix: str = "") -> Iterator[str]:
    """Yield a temporary path for a file beside `path` (beside the file it links to, for a link);
    on success fsync it and put it in that file's place, with the permissions of the file it
    replaces (else the umask's).  OSError, before anything is written, where `path` names
    something other than a regular file (a device, a pipe: replacing it would destroy it) or a
    file this process may not write (as a shell's `>` would refuse)."""
    path = os.fspath(path)
    target = os.path.realpath(path)
    folder = os.path.dirname(target)
    mode = _replaced_mode(path, target)
    try:
        fd = _unnamed(folder)
    except OSError as e:
        raise OSError(e.errno, f"cannot write here: {e.strerror}", path) from None
    if fd is None:
        with _named(path, target, folder, suffix, mode) as tmp:
            yield tmp
        return
    try:
        yield f"/proc/self/fd/{fd}"
        os.fchmod(fd, mode)
        os.fsync(fd)
        _into_place(fd, target)
    except OSError as e:
        raise OSError(e.errno, e.strerror, path) from None
    finally:
        os.close(fd)


def _replaced_mode(path: str, target: str) -> int:
    """The permission bits the written file takes: those of the regular file at `target` it
    replaces, else the umask's; OSError for a target that is no regular file or not writable."""
    try:
        st = os.stat(target)
    except FileNotFoundError:
        return 0o666 & ~_UMASK
    except OSError as e:
        raise OSError(e.errno, e.strerror, path) from None
    if stat.S_ISDIR(st.st_mode):
        raise OSError(errno.EISDIR, os.strerror(errno.EISDIR), path)
    if not stat.S_ISREG(st.st_mode):
        raise OSError(errno.EPERM, "not a regular file (a device, pipe or socket): not written over", path)
    if not os.access(target, os.W_OK):
        raise OSError(errno.EACCES, "the file is read-only: not written over", path)
    return stat.S_IMODE(st.st_mode)


@contextlib.contextmanager
def _named(path: str, target: str, folder: str, suffix: str, mode: int):
    """The portable scheme: a hidden named file beside the target, renamed over it."""
    try:
        fd, tmp = tempfile.mkstemp(prefix=_PREFIX, suffix=suffix, dir=folder)
        _UNFINISHED.add(tmp)
        os.close(fd)
    except OSError as e:
        raise OSError(e.errno, f"cannot write here: {e.strerror}", path) from None
    try:
        yield tmp
        os.chmod(tmp, mode)
        fd = os.open(tmp, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)
        os.replace(tmp, target)
    except OSError as e:
        raise OSError(e.errno, e.strerror, path) from None
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
        _UNFINISHED.discard(tmp)
