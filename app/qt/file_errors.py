"""A file the window could not open, said in the window's language: `LoadError`, its `lead`,
`summary` and `status_text`.

The readers' errors (meshio_course.errors) are one English line, `path:line:col: message`, the
line `course-mesh` prints; they also carry what sort of problem it is (`kind`, one of
`errors.KINDS`) and the format whose reader refused the file.  The window says those in its own
words: a lead line ("Could not open teapot.obj"), then where and what ("Line 4, column 5: a
number was expected here."), with the reader's line kept whole as the message box's detail.
In English the reader's own line is the summary: it says more than its category, in the same
language.  docs/window.md ("English and Korean") says why the line itself is not translated.
"""
from __future__ import annotations

import os

from meshio_course.errors import MeshFileError

from .language import composed, current_language, mark, tr

__all__ = ["LoadError", "KIND_TEXTS", "lead", "summary", "status_text"]

_C = "FileErrors"
# what sort of problem (meshio_course.errors.KINDS, and the window's own two), as the window says it
KIND_TEXTS = {
    "missing": mark(_C, "There is no such file."),
    "folder": mark(_C, "This is a folder, not a mesh file."),
    "unreadable": mark(_C, "The file cannot be read: no permission, or not a regular file."),
    "empty": mark(_C, "The file is empty."),
    "binary": mark(_C, "The file holds binary data where text was expected."),
    "format": mark(_C, "The file is in another format than the one being read."),
    "header": mark(_C, "The header (the counts at the top of the file) is missing or not as expected."),
    "number": mark(_C, "A number was expected here."),
    "count": mark(_C, "The file holds fewer or more values than it announces."),
    "index": mark(_C, "A face names a vertex that does not exist, or an index that is not a whole number."),
    "corners": mark(_C, "A face has fewer than 3 corners."),
    "finite": mark(_C, "A coordinate is not a finite number."),
    "memory": mark(_C, "There is not enough memory to load the file."),
    "invalid": mark(_C, "This is not a valid {format} file."),
    "unexpected": mark(_C, "The file could not be read."),
    "display": mark(_C, "The mesh was read but cannot be shown."),
}
# the readers' formats (MeshFileError.format) as "This is not a valid {format} file." names them
FORMAT_NAMES = {"course": mark(_C, "course-format"), "ply": "PLY", "stl": "STL", "vtk": "VTK", "vtp": "VTP",
                "obj": "OBJ", "": mark(_C, "mesh")}


class LoadError(Exception):
    """A file could not be opened: str() is the reader's one line (naming the file); `path`,
    `kind`, `format`, `line` and `col` say the same for the window's own words."""

    def __init__(self, text: str, path: str, kind: str = "unexpected", format: str = "",
                 line: int | None = None, col: int | None = None) -> None:
        super().__init__(text)
        self.text, self.path, self.kind, self.format, self.line, self.col = text, path, kind, format, line, col

    @classmethod
    def of(cls, path: str, exc: BaseException, kind: str = "unexpected") -> LoadError:
        """The error for `exc` raised reading (or showing) `path`: its first line, naming the file."""
        text = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        if path not in text and os.path.basename(path) not in text:
            text = f"{path}: {text}"
        if isinstance(exc, MeshFileError):
            return cls(text, path, exc.kind, exc.format, exc.line, exc.col)
        return cls(text, path, kind)


def lead(error: LoadError) -> str:
    """"Could not open NAME", in the window's language."""
    name = os.path.basename(error.path) or error.path
    return composed(lambda: tr(_C, "Could not open {name}").format(name=name))


def _summary(error: LoadError) -> str:
    if current_language() == "en":
        return error.text
    what = tr(_C, KIND_TEXTS.get(error.kind, KIND_TEXTS["unexpected"])).format(
        format=tr(_C, FORMAT_NAMES.get(error.format, FORMAT_NAMES[""])))
    if error.line is not None and error.col is not None:
        return tr(_C, "Line {line}, column {col}: {what}").format(line=error.line, col=error.col, what=what)
    if error.line is not None:
        return tr(_C, "Line {line}: {what}").format(line=error.line, what=what)
    return what


def summary(error: LoadError) -> str:
    """Where and what, in the window's language (in English, the reader's own line)."""
    return composed(lambda: _summary(error))


def status_text(error: LoadError) -> str:
    """The status bar's one line: the lead and the summary (StatusBar.show_made makes it again)."""
    name = os.path.basename(error.path) or error.path
    return tr(_C, "{lead} - {summary}").format(lead=tr(_C, "Could not open {name}").format(name=name),
                                               summary=_summary(error))
