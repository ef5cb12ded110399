"""The page's files: a mesh or a state uploaded, a picture or a state downloaded.

Owned here: what crosses between the browser and the session as bytes.  An uploaded mesh is
written to a private temporary folder under a name made from its base name alone (no path the
page sends reaches the file system), read by the project's own readers (`load_any`, by
content), and deleted; its one-line error names the file as the user knows it.  A picture is
`render_image` (the offscreen path of `shading-lab render`) encoded as PNG; a state is the JSON
`shading-lab render --state` reads.  No trame import here.
"""
from __future__ import annotations

import json
import os
import re
import shutil
import tempfile
from typing import Any

from meshio_course.convert import load_any
from meshio_course.mesh import CourseMesh

from ..core.state import ShadingState, ShadingStateError
from ..render.headless import MAX_SIZE, render_image
from ..render.images import encode_png
from .settings import MAX_UPLOAD

__all__ = ["UploadError", "MAX_UPLOAD", "MAX_PICTURE", "read_upload", "picture_png", "state_json",
           "state_from_upload", "safe_name", "upload_parts"]

MAX_STATE = 1024 * 1024              # bytes of one uploaded state file
MAX_PICTURE = 4096                   # pixels on a side of a downloaded picture (<= MAX_SIZE)
assert MAX_PICTURE <= MAX_SIZE


class UploadError(ValueError):
    """An uploaded file that cannot be used; its message is one line naming the file."""


def safe_name(name: object) -> str:
    """The base name of what the browser calls the file, with only harmless characters."""
    base = re.split(r"[\\/]", str(name or ""))[-1]
    base = re.sub(r"[^A-Za-z0-9._ -]", "_", base).strip(" .")
    return base[:100] or "upload"


def upload_parts(upload: Any) -> tuple[str, bytes | None]:
    """(name, bytes) of what the page's file input sent (a dict, or a list of one: name, content)."""
    if isinstance(upload, list):
        upload = upload[0] if upload else {}
    if not isinstance(upload, dict):
        return "upload", None
    content = upload.get("content")
    if isinstance(content, list):
        content = b"".join(content)
    return str(upload.get("name") or "upload"), bytes(content) if isinstance(content, (bytes, bytearray)) else None


def _one_line(text: str) -> str:
    return " ".join(text.strip().splitlines()[0].split()) if text.strip() else "cannot read it"


def read_upload(name: object, content: bytes | None, limit: int = MAX_UPLOAD) -> CourseMesh:
    """The mesh in an uploaded file's bytes; UploadError (one line, naming `name`) if it is
    empty, over `limit` bytes, or not a mesh the readers take."""
    shown = safe_name(name)
    if not content:
        raise UploadError(f"{shown}: the file is empty")
    if len(content) > limit:
        raise UploadError(f"{shown}: {len(content):,} bytes is over the limit of {limit:,} bytes")
    folder = tempfile.mkdtemp(prefix="shading-lab-upload-")
    path = os.path.join(folder, shown)
    try:
        with open(path, "wb") as f:
            f.write(content)
        try:
            return load_any(path)
        except (ValueError, OSError) as e:          # MeshFileError is a ValueError
            raise UploadError(_one_line(str(e).replace(path, shown))) from None
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def picture_png(mesh: CourseMesh, state: ShadingState, width: int, height: int) -> bytes:
    """The PNG `shading-lab render --state S --size WxH` writes for this mesh and state."""
    w, h = int(width), int(height)
    if not (1 <= w <= MAX_PICTURE and 1 <= h <= MAX_PICTURE):
        raise UploadError(f"picture size: width and height must be 1 to {MAX_PICTURE}, got {w}x{h}")
    return encode_png(render_image(mesh, state, (w, h)))


def state_json(state: ShadingState) -> str:
    """The state as the JSON file `shading-lab render --state` reads."""
    return state.to_json() + "\n"


def state_from_upload(name: object, content: bytes | None) -> ShadingState:
    """The state in an uploaded JSON file; UploadError (one line, naming the file) otherwise."""
    shown = safe_name(name)
    if not content:
        raise UploadError(f"{shown}: the file is empty")
    if len(content) > MAX_STATE:
        raise UploadError(f"{shown}: {len(content):,} bytes is over the limit of {MAX_STATE:,} bytes")
    try:
        data = json.loads(content.decode("utf-8"))
    except UnicodeDecodeError:
        raise UploadError(f"{shown}: not a JSON text file (binary data)") from None
    except json.JSONDecodeError as e:
        raise UploadError(f"{shown}:{e.lineno}:{e.colno}: not valid JSON: {e.msg}") from None
    except (RecursionError, ValueError):
        raise UploadError(f"{shown}: expected a JSON object of state fields") from None
    try:
        return ShadingState.from_dict(data)
    except ShadingStateError as e:
        raise UploadError(f"{shown}: {e}") from None
