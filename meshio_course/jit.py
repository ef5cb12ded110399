"""numba's `njit` for the project's kernels, with their compiled cache in the user's cache folder.

numba keeps what a `cache=True` function compiles beside its source, in `__pycache__` inside
site-packages, where `pip uninstall` leaves it behind (some twenty files).  `njit` here is
numba's, but it points that cache at `CACHE_DIR`: the user's cache folder (platformdirs;
`~/.cache/shading-lab/numba/<numba's version>/<sources>` on Linux), one subfolder per installed
copy of the source, so two environments never share a stale kernel.  numba checks only the stamp
of a kernel's own file, so what the kernel inlines from a module beside it (or the constants it
took from one) would stay as first compiled; `<sources>` is a digest of the stamps of every module
in the kernel's folder, so any edit there compiles anew; those folders go once unused for
UNUSED_DAYS, or beyond the KEEP used last.  A `NUMBA_CACHE_DIR` the user set wins (as it is).  Other
libraries' numba functions are cached where numba puts them: the folder is numba's setting
only while one of ours is decorated (at import, in one thread).  Where platformdirs is missing
(ParaView's Python with Debian's python3-numba, say), the folder is XDG's: `$XDG_CACHE_HOME`,
else `~/.cache`.
"""
from __future__ import annotations

import contextlib
import functools
import hashlib
import importlib
import importlib.util
import os
import shutil
import time
from collections.abc import Callable, Iterator
from typing import Any

import numba


def _cache_root() -> str:
    """The user's cache folder: platformdirs' where it is installed (a dependency of the
    project), else XDG's rule, which platformdirs follows on Linux (ParaView's Python with
    Debian's numba has no platformdirs)."""
    if importlib.util.find_spec("platformdirs") is None:
        return os.environ.get("XDG_CACHE_HOME", "").strip() or os.path.expanduser("~/.cache")
    platformdirs = importlib.import_module("platformdirs")
    return os.path.dirname(platformdirs.user_cache_dir("shading-lab", appauthor=False))


__all__ = ["njit", "CACHE_DIR"]

# one folder per numba version: numba keeps one index per function and drops an index another
# version wrote, so two environments over one checkout (a venv's numba, Debian's in ParaView's
# Python) would otherwise compile anew each time the other had run
CACHE_DIR = os.path.join(_cache_root(), "shading-lab", "numba", numba.__version__)
# numba's settings (NUMBA_* read at import); set at run time, which its stubs do not say
_config: Any = numba.config


KEEP = 64                   # source states whose kernels stay cached (folders, checkouts, edits)
UNUSED_DAYS = 30            # and none unused for longer


@functools.cache
def _sources_folder(root: str, folder: str) -> str:
    """root/<digest of the stamps of the modules in `folder`>, used now (its time set); its
    siblings unused for UNUSED_DAYS, and the least recently used beyond KEEP, removed."""
    stamps = []
    with contextlib.suppress(OSError):
        for entry in sorted(os.scandir(folder), key=lambda e: e.name):
            if entry.name.endswith(".py"):
                st = entry.stat()
                stamps.append(f"{entry.name} {st.st_mtime_ns} {st.st_size}")
    digest = hashlib.sha1("\n".join([folder, *stamps]).encode()).hexdigest()[:16]
    path = os.path.join(root, digest)
    with contextlib.suppress(OSError):
        os.makedirs(path, exist_ok=True)
        os.utime(path)
        others = sorted((e for e in os.scandir(root) if e.is_dir() and e.name != digest),
                        key=lambda e: e.stat().st_mtime, reverse=True)
        stale = time.time() - UNUSED_DAYS * 86400
        for rank, old in enumerate(others, start=1):
            if rank >= KEEP or old.stat().st_mtime < stale:
                shutil.rmtree(old.path, ignore_errors=True)
    return path


@contextlib.contextmanager
def _our_cache_dir(func: Callable[..., Any] | None = None) -> Iterator[None]:
    """numba's cache folder set to CACHE_DIR (for `func`, the subfolder of its folder's sources)
    while a function is decorated (numba fixes a function's cache location then), unless the
    user chose one (NUMBA_CACHE_DIR)."""
    before = _config.CACHE_DIR
    if before:
        yield
        return
    code = getattr(func, "__code__", None)
    _config.CACHE_DIR = (_sources_folder(CACHE_DIR, os.path.dirname(os.path.abspath(code.co_filename)))
                         if code is not None else CACHE_DIR)
    try:
        yield
    finally:
        _config.CACHE_DIR = before


def njit(*args: Any, **kwargs: Any) -> Callable[..., Any]:
    """`numba.njit(...)` as a decorator (`@njit(cache=True, ...)`), its cache under CACHE_DIR."""
    if args and callable(args[0]):
        func, *signatures = args
        with _our_cache_dir(func):
            return numba.njit(*signatures, **kwargs)(func)

    def decorate(func: Callable[..., Any]) -> Callable[..., Any]:
        with _our_cache_dir(func):
            return numba.njit(*args, **kwargs)(func)

    return decorate
