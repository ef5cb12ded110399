"""Atomic file writing, for every file the project writes: `atomic_path`.

A writer gets a temporary path in the target's folder; when it finishes the file is
renamed onto the target (with the permissions a new file gets), and when it fails the
temporary file is removed, so no reader ever sees a partly written file.  OSErrors
name the target, not the temporary file.
"""
from __future__ import annotations

import contextlib
import os
import tempfile

__all__ = ["atomic_path"]


@contextlib.contextmanager
def atomic_path(path, suffix: str = ""):
    """Yield a temporary path beside `path`; rename it onto `path` on success."""
    path = os.fspath(path)
    folder = os.path.dirname(os.path.abspath(path))
    try:
        fd, tmp = tempfile.mkstemp(prefix=".shading-lab-", suffix=suffix, dir=folder)
        os.close(fd)
    except OSError as e:
        raise OSError(e.errno, f"cannot write here: {e.strerror}", path) from None
    try:
        yield tmp
        mask = os.umask(0)
        os.umask(mask)
        os.chmod(tmp, 0o666 & ~mask)
        os.replace(tmp, path)
    except OSError as e:
        raise OSError(e.errno, e.strerror, path) from None
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
