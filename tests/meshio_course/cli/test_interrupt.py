"""Ctrl-C at any moment of a command: one line `interrupted`, exit 130, no partial output file.

SIGINT is sent to a child process (`tests.helpers.interrupted_run`) at start-up, while the
modules load, while a big file is read, after it is read (normals and writing), and while
the main thread is stuck in compiled code that never looks at signals (the watchdog).
"""
from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time

import pytest

import meshio_course
from meshio_course.cli.interrupt import EXIT_INTERRUPTED, GRACE_S, run_command
from tests.helpers import interrupted_run

pytestmark = pytest.mark.slow


def _leftovers(folder) -> list[str]:
    return sorted(os.listdir(folder))


def _assert_interrupted(rc, err, folder, before):
    assert rc == EXIT_INTERRUPTED, (rc, err)
    lines = err.splitlines()
    assert lines[-1] == "interrupted", err
    assert all(line.startswith("course-mesh: ") for line in lines[:-1]), err   # -v's lines only
    assert _leftovers(folder) == before, "a partial or temporary file was left"


@pytest.mark.skipif(not os.path.isdir("/proc/self/task"), reason="needs Linux's /proc to see the moment")
def test_ctrl_c_as_soon_as_the_command_has_started(tmp_path, big_course):
    """The earliest moment the command covers: its handler just installed, NumPy and the
    subcommands not loaded yet (what comes before is the interpreter's own start-up)."""
    out = tmp_path / "out.ply"
    rc, err, dt = interrupted_run(["-m", "meshio_course", "convert", str(big_course), str(out)],
                                  after="started")
    assert dt is not None
    _assert_interrupted(rc, err, tmp_path, [])


@pytest.fixture(scope="module")
def convert_seconds(big_course, tmp_path_factory) -> float:
    """How long converting `big_course` to OBJ takes here, uninterrupted (its cache warm): the
    shorter of two runs, so that a share of it falls inside a later run however the load moves."""
    out = tmp_path_factory.mktemp("whole") / "out.obj"
    argv = [sys.executable, "-m", "meshio_course", "convert", "-q", "--to", "obj", str(big_course), str(out)]
    subprocess.run(argv, check=True, timeout=300)           # compiles and caches what it needs
    times = []
    for _ in range(2):
        out.unlink()
        start = time.perf_counter()
        subprocess.run(argv, check=True, timeout=300)
        times.append(time.perf_counter() - start)
    return min(times)


@pytest.mark.parametrize("share", [0.25, 0.5])
def test_ctrl_c_while_loading(tmp_path, big_course, convert_seconds, share):
    """At moments spread over the command's own run, as long as it takes on this machine (the
    modules loading, the file being read, the normals, the OBJ writer)."""
    out = tmp_path / "out.obj"
    rc, err, dt = interrupted_run(["-m", "meshio_course", "convert", "--to", "obj", str(big_course), str(out)],
                                  after=share * convert_seconds)
    assert dt is not None, f"the command ended before {share:.0%} of its own uninterrupted run"
    _assert_interrupted(rc, err, tmp_path, [])


@pytest.mark.parametrize("moment", ["recognised as",       # while reading
                                    "read:"])              # normals, then VTK's OBJ writer (C++)
def test_ctrl_c_while_reading_and_writing(tmp_path, big_course, moment):
    out = tmp_path / "out.obj"
    rc, err, dt = interrupted_run(["-m", "meshio_course", "convert", "-v", "--to", "obj", str(big_course),
                                   str(out)], when_stderr_has=moment)
    assert dt is not None, "the command ended before the signal"
    _assert_interrupted(rc, err, tmp_path, [])


@pytest.mark.parametrize("unnamed", [True, False], ids=["O_TMPFILE", "hidden-file"])
def test_ctrl_c_in_the_course_writer_leaves_no_file(tmp_path, big_course, monkeypatch, unnamed):
    """In process, both of atomic_path's schemes: SIGINT from another thread mid-write."""
    import threading

    from meshio_course import files
    if not unnamed:
        monkeypatch.setattr(files, "_unnamed", lambda folder: None)
    mesh = meshio_course.read(big_course)
    out = tmp_path / "out" / "copy.course"
    out.parent.mkdir()
    started = threading.Event()

    def main(argv):
        started.set()
        for _ in range(20):                 # a write takes about a second: one of them is cut
            meshio_course.write(out, mesh)
            out.unlink()
        return 0

    def interrupt():
        started.wait(30)
        import time
        time.sleep(0.3)
        os.kill(os.getpid(), signal.SIGINT)

    threading.Thread(target=interrupt, daemon=True).start()
    assert run_command(main, []) == EXIT_INTERRUPTED
    assert _leftovers(out.parent) == []


def test_ctrl_c_while_checking(tmp_path, big_course):
    rc, err, dt = interrupted_run(["-m", "meshio_course", "info", "--check", "-v", str(big_course)],
                                  when_stderr_has="read:")
    assert dt is not None
    _assert_interrupted(rc, err, tmp_path, [])


def test_ctrl_c_inside_compiled_code_ends_after_the_grace_period(tmp_path):
    """The main thread in a C call that never checks for signals (a long key derivation): the
    watchdog ends the process within GRACE_S, removing the hidden file being written."""
    script = tmp_path / "stuck.py"
    script.write_text(textwrap.dedent(f"""
        import hashlib, sys
        from meshio_course.cli.interrupt import run_command
        from meshio_course.files import atomic_path

        def main(argv):
            with atomic_path({str(tmp_path / "out.bin")!r}) as tmp:
                with open(tmp, "wb") as f:
                    f.write(b"partial")
                    print("writing", file=sys.stderr, flush=True)
                    hashlib.pbkdf2_hmac("sha256", b"x", b"y", 10**9)     # minutes, in C
            return 0

        sys.exit(run_command(main))
    """))
    before = _leftovers(tmp_path)
    rc, err, dt = interrupted_run([str(script)], when_stderr_has="writing")
    assert rc == EXIT_INTERRUPTED and err == "writing\ninterrupted\n", (rc, err)
    assert dt is not None and dt < GRACE_S + 10
    assert _leftovers(tmp_path) == before


def test_in_process_restores_the_previous_handler_and_returns_130():
    def main(argv):
        os.kill(os.getpid(), signal.SIGINT)
        for _ in range(10**6):
            pass
        return 0

    previous = signal.getsignal(signal.SIGINT)
    assert run_command(main, []) == EXIT_INTERRUPTED
    assert signal.getsignal(signal.SIGINT) is previous
    assert run_command(lambda argv: len(argv), ["a", "b"]) == 2


def test_the_entry_module_loads_nothing_heavy_before_taking_over_ctrl_c():
    code = ("import sys, meshio_course.cli.main; "
            "print(sorted(m for m in ('numpy', 'meshio_course.convert', 'argparse') if m in sys.modules))")
    import subprocess
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert r.stdout.strip() == "[]", r.stdout + r.stderr
