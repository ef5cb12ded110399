"""Atomic file writing, for every file the project writes: `atomic_path`.

A writer gets a temporary path in the target's folder; when it finishes, the file is
flushed to disk (fsync) and renamed onto the target with the permissions a new file
gets; when it fails, the temporary file is removed.  No reader ever sees a partly
written file.  A target that is a symbolic link is written through: the link's target
is replaced and the link stays.  OSErrors name the target, not the temporary file.
"""
from __future__ import annotations

import contextlib
import os
import tempfile

__all__ = ["atomic_path"]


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


@contextlib.contextmanager
def atomic_path(path, suffix: str = ""):
    """Yield a temporary path beside `path` (beside the file it links to, for a link);
    on success fsync it and rename it onto that file."""
    path = os.fspath(path)
    target = os.path.realpath(path)
    folder = os.path.dirname(target)
    try:
        fd, tmp = tempfile.mkstemp(prefix=".shading-lab-", suffix=suffix, dir=folder)
        os.close(fd)
    except OSError as e:
        raise OSError(e.errno, f"cannot write here: {e.strerror}", path) from None
    try:
        yield tmp
        os.chmod(tmp, 0o666 & ~_UMASK)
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
