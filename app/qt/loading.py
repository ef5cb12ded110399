"""Loading a mesh file for the window: off the GUI thread, with progress and cancel.

`read_mesh(path, progress=None)` is `meshio_course.load_any` (any format, recognised
by content) with every failure, expected or not, as `file_errors.LoadError`: one line naming
the file (with what sort of problem it is, for the window's own words), never a traceback in
front of the user.  `meshio_course.ReadCancelled` passes
through when `progress` returned False.

`MeshLoader` runs `read_mesh` in a QThread, then `prepare(mesh, stop)` when given (what
the window needs before the mesh can go on screen, such as the stand-in of a large mesh:
the GUI thread only swaps it in; `stop()` turns True once the load is cancelled, and
`prepare` should then leave soon).  For a file larger than `threshold_bytes` it shows a
QProgressDialog (busy at first, then reading the first 80%, preparing the rest; one size
throughout, so Cancel stays where it was) whose Cancel button stops the work at its next chunk
or stage; smaller files load without a dialog (they
take a few milliseconds).  It emits `loaded(mesh, extra, path)` (extra: what `prepare` returned),
`failed(error, path)` (error: the LoadError) or `cancelled(path)`, always on the GUI thread, and exactly one of
them per `start`.  `warm_up()` loads the reader's compiled tokenizer in a background
thread beforehand (the window does once its first frame is on screen), so that the first large
file's progress moves at once.
"""
from __future__ import annotations

import gc
import os
import threading
from collections.abc import Callable

from PySide6 import QtCore, QtWidgets

from meshio_course import ReadCancelled, warm_up
from meshio_course.convert import load_any
from meshio_course.mesh import CourseMesh

from ..render.threads import lower_this_thread
from .file_errors import LoadError
from .language import again, composed, tr

__all__ = ["read_mesh", "MeshLoader", "DIALOG_THRESHOLD"]

DIALOG_THRESHOLD = 2_000_000   # bytes: above this a progress dialog shows
READ_SHARE = 800               # of 1000 steps: the reading; `prepare` has the rest
_C = "MeshLoader"
NAME_CHARS = 48                # a longer file name is cut in the middle in the progress dialog


_warm_up_started = threading.Event()


def _warm_up() -> None:
    lower_this_thread()
    try:
        warm_up()
    except Exception:  # noqa: BLE001 -- the same failure comes again, as one line, when a file is read
        return
    gc.freeze()          # numba's objects live as long as the program, as start-up's (window.start)


def _label(template: str, name: str) -> str:
    """The progress dialog's label: `template` ("Reading {name}...", translated) with a long name cut
    in the middle."""
    if len(name) > NAME_CHARS:
        name = name[:NAME_CHARS // 2 - 1] + "…" + name[-(NAME_CHARS // 2):]
    return composed(lambda: again(template).format(name=name))


def read_mesh(path: str | os.PathLike, progress: Callable[[int, int], bool] | None = None) -> CourseMesh:
    """Read any supported mesh file into a CourseMesh; LoadError on failure."""
    path = os.fspath(path)
    try:
        return load_any(path, progress=progress)
    except ReadCancelled:
        raise
    except Exception as e:  # noqa: BLE001 -- the user sees one line, never a traceback
        raise LoadError.of(path, e) from None


class _Worker(QtCore.QObject):
    progressed = QtCore.Signal(int, str)      # steps of 1000, what is being done
    done = QtCore.Signal(object, object)
    failed = QtCore.Signal(object)
    cancelled = QtCore.Signal()

    def __init__(self, path: str, cancel_flag: threading.Event, prepare=None):
        super().__init__()
        self.path = path
        self.cancel_flag = cancel_flag
        self.prepare = prepare
        self._name = os.path.basename(path)

    def _progress(self, done: int, total: int) -> bool:
        if total > 0:
            self.progressed.emit(int(READ_SHARE * min(done, total) / total),
                                 _label(tr(_C, "Reading {name}..."), self._name))
        return not self.cancel_flag.is_set()

    @QtCore.Slot()
    def run(self) -> None:
        lower_this_thread()                 # the GUI thread's frames first
        try:
            if self.cancel_flag.is_set():
                raise ReadCancelled("cancelled")
            mesh = read_mesh(self.path, progress=self._progress)
            mesh.bounding_box()                    # computed here, not on the GUI thread
            if self.cancel_flag.is_set():
                raise ReadCancelled("cancelled")
            extra = None
            if self.prepare is not None:
                self.progressed.emit(READ_SHARE, _label(tr(_C, "Preparing {name} for the screen..."), self._name))
                try:
                    extra = self.prepare(mesh, self.cancel_flag.is_set)
                except ValueError as e:
                    raise LoadError.of(self.path, e, "display") from None
                if self.cancel_flag.is_set():
                    raise ReadCancelled("cancelled")
        except ReadCancelled:
            self.cancelled.emit()
        except LoadError as e:
            self.failed.emit(e)
        except BaseException as e:  # noqa: BLE001
            self.failed.emit(LoadError.of(self.path, e))
        else:
            self.done.emit(mesh, extra)


class MeshLoader(QtCore.QObject):
    """Loads one file at a time in a background thread; see the module docstring."""

    loaded = QtCore.Signal(object, object, str)
    failed = QtCore.Signal(object, str)
    cancelled = QtCore.Signal(str)

    def __init__(self, parent: QtWidgets.QWidget | None = None, threshold_bytes: int = DIALOG_THRESHOLD,
                 prepare: Callable | None = None):
        super().__init__(parent)
        self.parent_widget = parent
        self.prepare = prepare
        self.threshold_bytes = threshold_bytes
        self.dialog: QtWidgets.QProgressDialog | None = None
        self._thread: QtCore.QThread | None = None
        self._worker: _Worker | None = None
        self._cancel = threading.Event()
        self._path = ""

    @property
    def busy(self) -> bool:
        return self._thread is not None

    def start(self, path: str | os.PathLike) -> bool:
        """Begin loading `path`; False (and nothing emitted) if a load is already running."""
        if self.busy:
            return False
        self._path = path = os.fspath(path)
        self._cancel = threading.Event()
        try:
            size = os.path.getsize(path)
        except OSError:
            size = 0
        if size > self.threshold_bytes:
            # busy (no range) until the reader's first measure of its progress arrives
            name = os.path.basename(path)
            dlg = QtWidgets.QProgressDialog(_label(tr(_C, "Preparing {name} for the screen..."), name),
                                            tr(_C, "Cancel"), 0, 0, self.parent_widget)
            # one size while it is shown, the widest of its labels': Cancel stays under the pointer
            dlg.setFixedSize(dlg.sizeHint())
            dlg.setLabelText(_label(tr(_C, "Loading {name}..."), name))
            dlg.setWindowTitle(tr("MainWindow", "Shading Lab"))
            dlg.setWindowModality(QtCore.Qt.WindowModality.WindowModal)
            dlg.setMinimumDuration(0)
            dlg.setAutoClose(False)
            dlg.setAutoReset(False)
            dlg.canceled.connect(self.cancel)
            dlg.setValue(0)
            dlg.show()
            self.dialog = dlg
        thread = QtCore.QThread(self)
        worker = _Worker(path, self._cancel, self.prepare)
        worker.moveToThread(thread)
        thread.started.connect(worker.run)
        worker.progressed.connect(self._progressed)
        worker.done.connect(self._on_done)
        worker.failed.connect(self._on_failed)
        worker.cancelled.connect(self._on_cancelled)
        self._thread, self._worker = thread, worker
        thread.start()
        return True

    @staticmethod
    def warm_up() -> None:
        """Load the reader's compiled tokenizer in a background thread, once per process."""
        if not _warm_up_started.is_set():
            _warm_up_started.set()
            threading.Thread(target=_warm_up, name="reader-warm-up", daemon=True).start()

    def cancel(self) -> None:
        """Ask the reader to stop at its next chunk (the dialog's Cancel button does this)."""
        self._cancel.set()

    def wait(self, ms: int = 30000) -> bool:
        """Block until the worker thread ends (for shutdown); True when it did."""
        if self._thread is None:
            return True
        return self._thread.wait(ms)

    # -- worker results (GUI thread) ------------------------------------------------
    @QtCore.Slot(int, str)
    def _progressed(self, steps: int, label: str) -> None:
        """The worker's progress, on the GUI thread: a slot of this object, so that Qt queues it
        across the threads whatever `_on_progress` is (a plain function put in its place would be
        called in the worker's thread, touching the dialog there)."""
        self._on_progress(steps, label)

    def _on_progress(self, steps: int, label: str) -> None:
        if self.dialog is not None:
            if self.dialog.maximum() == 0:
                self.dialog.setRange(0, 1000)
            self.dialog.setValue(steps)
            if self.dialog.labelText() != label:
                self.dialog.setLabelText(label)

    def _finish(self) -> None:
        thread, worker = self._thread, self._worker
        self._thread = self._worker = None
        if thread is not None:
            thread.quit()
            thread.wait()
            thread.deleteLater()
        if worker is not None:
            worker.deleteLater()
        if self.dialog is not None:
            self.dialog.canceled.disconnect(self.cancel)
            self.dialog.close()
            self.dialog.deleteLater()
            self.dialog = None

    def _on_done(self, mesh, extra) -> None:
        self._finish()
        # from a timer (Qt posts a zero-delay single shot at once, with the events already
        # queued): the window's repaint where the dialog was comes in a turn of the event loop
        # of its own, then showing the mesh, rather than both in one stall
        path = self._path
        QtCore.QTimer.singleShot(1, self, lambda: self.loaded.emit(mesh, extra, path))

    def _on_failed(self, error: LoadError) -> None:
        self._finish()
        self.failed.emit(error, self._path)

    def _on_cancelled(self) -> None:
        self._finish()
        self.cancelled.emit(self._path)
