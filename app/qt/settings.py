"""What the window remembers between runs: geometry, last folder, recent files, the last shading state.

A thin wrapper over QSettings in INI format, so that the file is plain text that a
person (or a test) can read and break.  Every value is read defensively: a
missing, malformed or out-of-range value falls back to its default and leaves a
one-line notice in `notices` (the window shows them) instead of failing.

Where the file lives: `$SHADING_LAB_SETTINGS` when set (the test suite points it
at a temporary file, so tests never touch the user's settings), else the path
given to `AppSettings(path=...)`, else Qt's per-user configuration folder
(`~/.config/ShadingLab/shading-lab.ini` on Linux).
"""
from __future__ import annotations

import json
import math
import os
from collections.abc import Sequence
from typing import TYPE_CHECKING

from PySide6 import QtCore

from ..core.state import ShadingState, ShadingStateError
from .language import mark

if TYPE_CHECKING:
    import numpy as np

__all__ = ["AppSettings", "MAX_RECENT", "ENV_VAR"]

MAX_RECENT = 10
ENV_VAR = "SHADING_LAB_SETTINGS"
ORGANIZATION = "ShadingLab"
APPLICATION = "shading-lab"
SETTINGS_VERSION = 1
# the notices, in English: they are made before the window's language is known (it is a setting),
# and the window shows them translated (`language.from_templates`)
NOTICES = (mark("AppSettings", "settings file {path} is not a valid settings file; using defaults"),
           mark("AppSettings", "settings file {path} cannot be read; using defaults"),
           mark("AppSettings", "settings file {path} is not a Shading Lab settings file; using defaults"),
           mark("AppSettings", "settings: {key} is unreadable; using the default"),
           mark("AppSettings", "settings: window/geometry is malformed; using the default size"),
           mark("AppSettings", "settings: files/last_folder is not a folder; using the current folder"),
           mark("AppSettings", "settings: files/recent is malformed; starting an empty list"),
           mark("AppSettings", "settings: view/orbit_eye is malformed; the orbit camera starts at its fitted view"),
           mark("AppSettings", "settings: the saved shading state is invalid ({why}); using the lecture's defaults"))


def default_path() -> str:
    env = os.environ.get(ENV_VAR)
    if env:
        return env
    folder = QtCore.QStandardPaths.writableLocation(QtCore.QStandardPaths.StandardLocation.GenericConfigLocation)
    if not folder:
        folder = os.path.join(os.path.expanduser("~"), ".config")
    return os.path.join(folder, ORGANIZATION, APPLICATION + ".ini")


class AppSettings:
    """Typed, forgiving access to the program's QSettings file."""

    def __init__(self, path: str | os.PathLike | None = None):
        if path is None:
            path = default_path()
        self.path = os.fspath(path)
        self.notices: list[str] = []
        self._qs = QtCore.QSettings(self.path, QtCore.QSettings.Format.IniFormat)
        status = self._qs.status()
        if status == QtCore.QSettings.Status.FormatError:
            self._notice(f"settings file {self.path} is not a valid settings file; using defaults")
            self._reset_file()
        elif status == QtCore.QSettings.Status.AccessError:
            self._notice(f"settings file {self.path} cannot be read; using defaults")
        elif self._qs.allKeys() and self._get("meta/version") is None or \
                not self._qs.allKeys() and os.path.exists(self.path) and os.path.getsize(self.path) > 0:
            self._notice(f"settings file {self.path} is not a Shading Lab settings file; using defaults")
            self._reset_file()
        self._qs.setValue("meta/version", SETTINGS_VERSION)

    # -- helpers --------------------------------------------------------------
    def _notice(self, text: str) -> None:
        self.notices.append(text)

    def _reset_file(self) -> None:
        """Start from an empty file (the corrupt one is kept beside it as .corrupt)."""
        try:
            if os.path.exists(self.path):
                os.replace(self.path, self.path + ".corrupt")
        except OSError:
            pass
        self._qs = QtCore.QSettings(self.path, QtCore.QSettings.Format.IniFormat)
        self._qs.clear()

    def _get(self, key: str):
        try:
            return self._qs.value(key)
        except Exception:  # a value Qt cannot decode
            self._notice(f"settings: {key} is unreadable; using the default")
            return None

    def sync(self) -> None:
        self._qs.sync()

    def clear(self) -> None:
        self._qs.clear()
        self._qs.sync()

    # -- geometry ---------------------------------------------------------------
    def geometry(self) -> QtCore.QByteArray | None:
        v = self._get("window/geometry")
        if v is None:
            return None
        if isinstance(v, QtCore.QByteArray):
            return v
        if isinstance(v, (bytes, bytearray)):
            return QtCore.QByteArray(bytes(v))
        if isinstance(v, str):
            try:
                return QtCore.QByteArray(bytes.fromhex(v))
            except ValueError:
                pass
        self._notice("settings: window/geometry is malformed; using the default size")
        return None

    def set_geometry(self, data: QtCore.QByteArray) -> None:
        self._qs.setValue("window/geometry", bytes(data.data()).hex())

    # -- last folder --------------------------------------------------------------
    def last_folder(self) -> str:
        v = self._get("files/last_folder")
        if isinstance(v, str) and v and os.path.isdir(v):
            return v
        if v not in (None, ""):
            self._notice("settings: files/last_folder is not a folder; using the current folder")
        return os.getcwd()

    def set_last_folder(self, folder: str) -> None:
        self._qs.setValue("files/last_folder", os.fspath(folder))

    # -- recent files ---------------------------------------------------------------
    def recent_files(self) -> list[str]:
        v = self._get("files/recent")
        if v is None or v == "":
            return []
        if isinstance(v, str):
            try:
                v = json.loads(v)
            except json.JSONDecodeError:
                v = None
        if not isinstance(v, list) or not all(isinstance(p, str) for p in v):
            self._notice("settings: files/recent is malformed; starting an empty list")
            return []
        out: list[str] = []
        for p in v:
            if p and p not in out:
                out.append(p)
        return out[:MAX_RECENT]

    def set_recent_files(self, paths: list[str]) -> None:
        self._qs.setValue("files/recent", json.dumps(list(paths)[:MAX_RECENT]))

    def add_recent_file(self, path: str) -> list[str]:
        path = os.path.abspath(os.fspath(path))
        files = [p for p in self.recent_files() if p != path]
        files.insert(0, path)
        files = files[:MAX_RECENT]
        self.set_recent_files(files)
        return files

    # -- the orbit camera's view ----------------------------------------------------------
    def orbit_eye(self) -> tuple[float, float, float] | None:
        """Where the orbit camera stood when the window closed (None: at its fitted home)."""
        v = self._get("view/orbit_eye")
        if v is None or v == "":
            return None
        try:
            eye = tuple(float(x) for x in json.loads(v)) if isinstance(v, str) else None
        except (json.JSONDecodeError, TypeError, ValueError):
            eye = None
        if eye is None or len(eye) != 3 or not all(math.isfinite(x) for x in eye) or not any(eye):
            self._notice("settings: view/orbit_eye is malformed; the orbit camera starts at its fitted view")
            return None
        return eye

    def set_orbit_eye(self, eye: Sequence[float] | np.ndarray | None) -> None:
        self._qs.setValue("view/orbit_eye", "" if eye is None else json.dumps([float(x) for x in eye]))

    # -- shading state ----------------------------------------------------------------
    def language(self) -> str | None:
        """The language chosen last in View > Language ("en", "ko"), or None (the system's then)."""
        value = self._get("window/language")
        return value if isinstance(value, str) and value else None

    def set_language(self, code: str) -> None:
        self._qs.setValue("window/language", code)

    def state(self) -> ShadingState | None:
        v = self._get("shading/state")
        if v is None or v == "":
            return None
        try:
            if not isinstance(v, str):
                raise ShadingStateError(f"expected JSON text, got {type(v).__name__}")
            return ShadingState.from_dict(json.loads(v))
        except (json.JSONDecodeError, ShadingStateError, TypeError) as e:
            self._notice(f"settings: the saved shading state is invalid ({str(e).splitlines()[0]}); "
                         "using the lecture's defaults")
            return None

    def set_state(self, state: ShadingState) -> None:
        self._qs.setValue("shading/state", json.dumps(state.to_dict(), sort_keys=True))
