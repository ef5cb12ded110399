"""`meshio_course.jit.njit`: the compiled cache goes to the user's cache folder, nowhere else."""
from __future__ import annotations

import importlib.util
import sys

import numba
import pytest

from meshio_course import jit

KERNEL = '''
from meshio_course.jit import njit


@njit(cache=True)
def twice(x):
    return 2 * x
'''


@pytest.mark.slow
def test_the_cache_is_written_under_cache_dir_and_not_beside_the_source(tmp_path, monkeypatch):
    source = tmp_path / "src" / "kernel_for_the_cache_test.py"
    source.parent.mkdir()
    source.write_text(KERNEL)
    monkeypatch.setattr(jit, "CACHE_DIR", str(tmp_path / "cache"))
    spec = importlib.util.spec_from_file_location("kernel_for_the_cache_test", source)
    module = importlib.util.module_from_spec(spec)
    monkeypatch.setitem(sys.modules, spec.name, module)
    spec.loader.exec_module(module)
    assert module.twice(21) == 42
    cached = [p.name for p in (tmp_path / "cache").rglob("*") if p.is_file()]
    assert any(n.endswith(".nbi") for n in cached) and any(n.endswith(".nbc") for n in cached), cached
    assert not [p for p in source.parent.rglob("*.nb*")]
    assert numba.config.CACHE_DIR == ""          # numba's own setting is left as it was


def test_a_cache_dir_the_user_chose_wins(monkeypatch, tmp_path):
    monkeypatch.setattr(numba.config, "CACHE_DIR", str(tmp_path))
    with jit._our_cache_dir():
        assert numba.config.CACHE_DIR == str(tmp_path)
    assert numba.config.CACHE_DIR == str(tmp_path)


HELPER = '''
from meshio_course.jit import njit


@njit(cache=True, inline="always")
def value():
    return {value}
'''

CALLER = '''
from meshio_course.jit import njit

from helper_for_the_cache_test import value


@njit(cache=True)
def kernel():
    return value()


print(kernel())
'''


@pytest.mark.slow
def test_a_cached_kernel_is_compiled_again_when_a_module_beside_it_changes(tmp_path, python_exe):
    """numba checks only the stamp of a kernel's own file: what it inlines from another module (or
    the constants it took from one) would stay as first compiled.  The cache folder follows every
    module beside the kernel, so an edit there compiles anew."""
    import os
    import subprocess
    src = tmp_path / "src"
    src.mkdir()
    (src / "caller_for_the_cache_test.py").write_text(CALLER)
    env = {**os.environ, "XDG_CACHE_HOME": str(tmp_path / "cache"), "PYTHONPATH": str(src)}
    env.pop("NUMBA_CACHE_DIR", None)
    seen = []
    for value in (1, 22, 1):
        (src / "helper_for_the_cache_test.py").write_text(HELPER.format(value=value))
        done = subprocess.run([python_exe, str(src / "caller_for_the_cache_test.py")], env=env,
                              capture_output=True, text=True, timeout=300)
        assert done.returncode == 0, done.stderr
        seen.append(done.stdout.strip())
    assert seen == ["1", "22", "1"]
