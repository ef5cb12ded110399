"""How every command ends on Ctrl-C (one line `interrupted` on stderr, exit 130, no output file)
and when the reader of its output leaves (`quiet_broken_pipe`, exit 0).

A command's console entry point hands its work to `run_command`:

    def main(argv: list[str] | None = None) -> int:
        return run_command(_run, argv)           # _run(argv) -> exit code

    def _run(argv: list[str]) -> int:
        from .commands import run               # the heavy imports (NumPy, VTK) go here, so that
        return run(argv)                        # Ctrl-C while they load is handled as well

`run_command` takes over SIGINT first.  The first Ctrl-C makes SIGINT ignored from then on and
raises KeyboardInterrupt in the main thread, so that the `finally` blocks it unwinds through
(`meshio_course.files.atomic_path` among them, which every writer uses) run to their end and
leave no partial file; `run_command` then prints `interrupted` and returns 130.

Some moments must not be unwound: an import (an extension module interrupted while it
initialises can crash the process, and VTK's loader turns the exception into an ImportError),
numba compiling or loading its cache (llvmlite's callbacks from C print the exception and
lose it), and a section a command marks with `defer_interrupts()` (a C++ library calling
back into Python).  There the interrupt waits: a watchdog thread, woken by the signal itself
(`signal.set_wakeup_fd`), raises it in the main thread as soon as the import or the section
has ended.  The watchdog also covers a main thread stuck in compiled code that never returns
to Python (a numba kernel, a VTK writer): `GRACE_S` after Ctrl-C it removes the files being
written (`files.discard_unfinished`), prints the same line and ends the process with 130.

With `argv=None` (a console script) SIGINT stays ignored once the command has finished and
flushed its output, so the interpreter's own shutdown cannot be interrupted into a traceback;
with a list (a test calling `main([...])`) the previous handler is restored.  Outside the
main thread, where no signal handler can be installed, the command simply runs.

A Ctrl-C whose KeyboardInterrupt a library swallows (raised inside a callback from C, which
prints "Exception ignored") still ends the command with the line and 130, when it finishes;
what it wrote is complete.

What is left uncovered is the interpreter's own start-up and the import of the entry point's
module: keep that module's imports light (`meshio_course` itself loads nothing on import, and
this module loads ctypes and `meshio_course.files` on first use, in the watchdog).
"""
from __future__ import annotations

import contextlib
import os
import signal
import sys
import threading
import time
from collections.abc import Callable, Iterator
from types import FrameType

__all__ = ["run_command", "defer_interrupts", "quiet_broken_pipe", "INTERRUPTED", "EXIT_INTERRUPTED",
           "GRACE_S"]

INTERRUPTED = "interrupted"
EXIT_INTERRUPTED = 130          # 128 + SIGINT, what a shell reports for a command ended by Ctrl-C
GRACE_S = 1.0                   # how long the main thread has to end by itself after Ctrl-C
_POLL_S = 0.01                  # how often the watchdog looks whether a waiting interrupt can go


# modules whose code must not be unwound mid-way: the import system, and numba and llvmlite,
# which compile and load their cache through callbacks from C (where an exception is printed
# and lost)
_FRAGILE = ("importlib", "numba", "llvmlite")


def _fragile(frame: FrameType | None) -> bool:
    """Whether `frame` (a thread's innermost frame) runs inside an import or numba's machinery."""
    while frame is not None:
        if str(frame.f_globals.get("__name__", "")).startswith(_FRAGILE):
            return True
        frame = frame.f_back
    return False


class _Command:
    """One run of `run_command`: the line said once (by the main thread or the watchdog), the
    interrupt that waits for an import or a deferred section to end, and the watchdog."""

    def __init__(self) -> None:
        self._said = threading.Lock()
        self.deferred = 0
        self.pending = False
        self.interrupted = False
        self.main_id = threading.get_ident()
        self.done = threading.Event()
        self.read_fd, self.write_fd = os.pipe()
        os.set_blocking(self.write_fd, False)
        self.previous_fd = signal.set_wakeup_fd(self.write_fd, warn_on_full_buffer=False)
        threading.Thread(target=self._watch, name="interrupt-watchdog", daemon=True).start()

    def can_unwind(self, frame: FrameType | None) -> bool:
        return self.deferred == 0 and not _fragile(frame)

    def say(self) -> None:
        """Print the line, unless the watchdog has taken over (then it prints it)."""
        if self._said.acquire(blocking=False):
            _print_line()

    def _watch(self) -> None:
        try:
            if self._woken() and not self._let_it_end():
                if self._said.acquire(blocking=False):
                    from ..files import discard_unfinished
                    discard_unfinished()
                    _print_line()
                    os._exit(EXIT_INTERRUPTED)
        finally:
            os.close(self.read_fd)

    def _woken(self) -> bool:
        """Wait for SIGINT: True when it came, False when the command ended first."""
        while True:
            try:
                data = os.read(self.read_fd, 64)
            except OSError:
                return False
            if not data or self.done.is_set():
                return False
            if signal.SIGINT in data:
                return True

    def _let_it_end(self) -> bool:
        """Give the main thread GRACE_S to end the command, raising a waiting interrupt there
        once it can be; True when it ended."""
        deadline = time.monotonic() + GRACE_S
        while not self.done.wait(_POLL_S):
            if self.pending and self.can_unwind(sys._current_frames().get(self.main_id)):
                self.pending = False
                import ctypes
                ctypes.pythonapi.PyThreadState_SetAsyncExc(ctypes.c_ulong(self.main_id),
                                                           ctypes.py_object(KeyboardInterrupt))
            if time.monotonic() >= deadline:
                return False
        return True

    def stop(self) -> None:
        """The command has ended: the watchdog ends too (its read sees the pipe closed)."""
        self.done.set()
        signal.set_wakeup_fd(self.previous_fd)
        os.close(self.write_fd)


_current: _Command | None = None


def _print_line() -> None:
    try:
        sys.stderr.write(INTERRUPTED + "\n")
        sys.stderr.flush()
    except (OSError, ValueError):
        pass                     # no stderr to print on: the exit status says it


def _on_sigint(signum: int, frame: FrameType | None) -> None:
    """The first Ctrl-C: later ones are ignored; this one unwinds the main thread now, or
    waits for the watchdog (inside an import or a deferred section)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    command = _current
    if command is not None:
        command.interrupted = True
        if not command.can_unwind(frame):
            command.pending = True
            return
    raise KeyboardInterrupt


@contextlib.contextmanager
def defer_interrupts() -> Iterator[None]:
    """A section that Ctrl-C must not unwind mid-way (a C++ library that calls back into
    Python): the interrupt comes when it ends, or the watchdog ends the process `GRACE_S`
    after Ctrl-C.  Outside `run_command` (or in another thread) it does nothing."""
    command = _current
    if command is None or threading.get_ident() != command.main_id:
        yield
        return
    command.deferred += 1
    try:
        yield
    finally:
        command.deferred -= 1
    if command.pending and command.can_unwind(sys._getframe()):
        command.pending = False
        raise KeyboardInterrupt


def quiet_broken_pipe() -> int:
    """The reader of stdout has gone (`... | head -1`): send the rest of the output nowhere, so
    the interpreter's last flush does not complain, and end with 0 as `head` expects."""
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, sys.stdout.fileno())
    os.close(devnull)
    return 0


def _flush_stdout() -> None:
    """The command's output, flushed while Ctrl-C is still handled (a full pipe can block here)."""
    try:
        sys.stdout.flush()
    except BrokenPipeError:
        quiet_broken_pipe()


def run_command(main: Callable[[list[str]], int], argv: list[str] | None = None) -> int:
    """`main(argv)`'s exit code (`argv` default: this process's arguments), or 130 after one line
    `interrupted` on stderr when Ctrl-C comes at any moment of it (see the module's docstring)."""
    global _current
    args = list(sys.argv[1:] if argv is None else argv)
    if threading.current_thread() is not threading.main_thread():
        return main(args)
    command = outer = None
    previous = signal.signal(signal.SIGINT, _on_sigint)
    try:
        try:
            outer, command = _current, _Command()
            _current = command
            code = main(args)
            _flush_stdout()
            if command.interrupted:         # its KeyboardInterrupt was swallowed on the way
                raise KeyboardInterrupt
        except KeyboardInterrupt:
            signal.signal(signal.SIGINT, signal.SIG_IGN)
            if command is not None:
                command.say()
            else:
                _print_line()
            return EXIT_INTERRUPTED
        if argv is None:
            signal.signal(signal.SIGINT, signal.SIG_IGN)
        return code
    finally:
        if command is not None:
            _current = outer
            command.stop()
        if argv is not None:
            signal.signal(signal.SIGINT, previous)
