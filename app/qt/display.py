"""Can Qt open a window that hosts VTK here?  Asked before PySide6 is imported.

`display_available()` probes the display itself (an X server that answers, or Wayland)
and `platform_problem()` whether Qt's xcb platform plugin can load: Qt aborts the
whole process when it cannot (a missing `libxcb-cursor0`, say), so the plugin is
loaded here first, where a failure is an exception that names the missing library.
"""
from __future__ import annotations

import ctypes
import ctypes.util
import importlib.util
import os
import re
import sys
from pathlib import Path

__all__ = ["display_available", "platform_problem", "debian_package"]


def display_available() -> tuple[bool, str]:
    """(True, '') when there is a display for Qt to open a window on, else (False, why)."""
    platform = os.environ.get("QT_QPA_PLATFORM", "")
    if platform.split(":")[0] in ("offscreen", "minimal", "vnc"):
        return False, f"QT_QPA_PLATFORM={platform} cannot host a VTK view"
    if sys.platform.startswith("linux") or "bsd" in sys.platform:
        if os.environ.get("WAYLAND_DISPLAY") and not os.environ.get("DISPLAY"):
            return True, ""
        display = os.environ.get("DISPLAY")
        if not display:
            return False, "no display ($DISPLAY is not set)"
        try:
            xcb = ctypes.CDLL(ctypes.util.find_library("xcb") or "libxcb.so.1")
        except OSError:
            return True, ""       # no libxcb to ask: platform_problem() will name it
        xcb.xcb_connect.restype = ctypes.c_void_p
        xcb.xcb_connect.argtypes = [ctypes.c_char_p, ctypes.c_void_p]
        xcb.xcb_connection_has_error.argtypes = [ctypes.c_void_p]
        xcb.xcb_disconnect.argtypes = [ctypes.c_void_p]
        conn = xcb.xcb_connect(display.encode(), None)
        bad = xcb.xcb_connection_has_error(conn)
        xcb.xcb_disconnect(conn)
        if bad:
            return False, f"cannot connect to display {display}"
    return True, ""


def debian_package(library: str) -> str:
    """The Debian package that usually ships `library` (libxcb-cursor.so.0 -> libxcb-cursor0)."""
    m = re.match(r"(lib[\w+.-]*?)\.so\.(\d+)", library)
    if m is None:
        return library
    base, major = m.group(1), m.group(2)
    return (base + ("-" if base[-1].isdigit() else "") + major).lower()


def _xcb_plugin() -> Path | None:
    spec = importlib.util.find_spec("PySide6")
    if spec is None or not spec.submodule_search_locations:
        return None
    plugin = Path(list(spec.submodule_search_locations)[0]) / "Qt" / "plugins" / "platforms" / "libqxcb.so"
    return plugin if plugin.is_file() else None


def platform_problem() -> str | None:
    """None when Qt's platform plugin for this display loads, else one line saying which
    library is missing and how to install it."""
    platform = os.environ.get("QT_QPA_PLATFORM", "xcb" if os.environ.get("DISPLAY") else "")
    if not platform.startswith("xcb") or not sys.platform.startswith("linux"):
        return None
    plugin = _xcb_plugin()
    if plugin is None:
        return None
    try:
        ctypes.CDLL(str(plugin))
    except OSError as e:
        text = str(e).splitlines()[0]
        m = re.search(r"(?:^|/|\s)(lib[\w+.-]+\.so[\w.]*): (.*)$", text)
        if m is None or m.group(1) == plugin.name:
            return f"Qt's xcb platform plugin cannot load: {text}"
        lib, why = m.group(1), m.group(2)
        what = "is missing" if "cannot open shared object file" in why else f"cannot be loaded ({why})"
        return (f"Qt's xcb platform plugin needs {lib}, which {what} "
                f"(on Debian or Ubuntu: sudo apt-get install {debian_package(lib)}, or make sysdeps)")
    return None
