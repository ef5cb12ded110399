"""Atomic image files: `save_image(path, image)` writes PNG, JPEG or TIFF by extension.

Owned here: the one place pictures reach the disk, and the one table of image types
(`FORMATS`) that the command line and the export dialog use.  The image goes to a temporary
file in the target folder and is renamed over the target (`os.replace`), so a
reader never sees a half-written picture and a failure leaves no partial file.
Errors are `ImageSaveError` (an OSError) with a one-line message naming the path.
No Qt, no VTK.
"""
from __future__ import annotations

import os
import struct
import zlib

import numpy as np

from meshio_course.files import atomic_path

__all__ = ["save_image", "ImageSaveError", "FORMATS", "format_for", "extension_for",
           "dialog_filter", "encode_png"]

# extension -> (format name, keeps alpha); the first extension of a name is its default
FORMATS = {".png": ("PNG", True), ".jpg": ("JPEG", False), ".jpeg": ("JPEG", False),
           ".tif": ("TIFF", True), ".tiff": ("TIFF", True)}


class ImageSaveError(OSError):
    """A picture could not be written (bad extension, bad image, unwritable place)."""


def format_for(path: str | os.PathLike) -> tuple[str, bool]:
    ext = os.path.splitext(os.fspath(path))[1].lower()
    if ext not in FORMATS:
        raise ImageSaveError(f"{os.fspath(path)}: unknown image type {ext or '(no extension)'!r}; "
                             f"use .png, .jpg, .jpeg, .tif or .tiff")
    return FORMATS[ext]


def extension_for(name: str) -> str:
    """The default extension of the format `name` (PNG, JPEG or TIFF)."""
    return next(ext for ext, (n, _) in FORMATS.items() if n == name)


def dialog_filter() -> str:
    """A Qt file-dialog filter with one entry per format: `PNG (*.png);;JPEG (*.jpg *.jpeg);;...`."""
    names = dict.fromkeys(n for n, _ in FORMATS.values())
    return ";;".join(f"{n} (" + " ".join(f"*{e}" for e, (m, _) in FORMATS.items() if m == n) + ")"
                     for n in names)


def save_image(path: str | os.PathLike, image: np.ndarray, *, quality: int = 95) -> None:
    """Write `image` ((h, w, 3) or (h, w, 4) uint8; row 0 at the top) to `path` atomically."""
    path = os.fspath(path)
    fmt, keeps_alpha = format_for(path)
    a = np.asarray(image)
    if a.dtype != np.uint8 or a.ndim != 3 or a.shape[2] not in (3, 4) or a.shape[0] < 1 or a.shape[1] < 1:
        raise ImageSaveError(f"{path}: expected an (h, w, 3 or 4) uint8 image, got {a.dtype} {a.shape}")
    if a.shape[2] == 4 and not keeps_alpha:
        raise ImageSaveError(f"{path}: {fmt} cannot store transparency; use .png or .tiff")
    if os.path.isdir(path):
        raise ImageSaveError(f"{path}: is a folder, not a file name")
    try:
        with atomic_path(path, os.path.splitext(path)[1]) as tmp:
            with open(tmp, "wb") as f:
                if fmt == "PNG":
                    f.write(encode_png(a))
                else:   # Pillow, loaded here: only JPEG and TIFF need it
                    from PIL import Image
                    img = Image.fromarray(np.ascontiguousarray(a), "RGBA" if a.shape[2] == 4 else "RGB")
                    img.save(f, format=fmt, **({"quality": quality} if fmt == "JPEG" else {}))
    except OSError as e:
        text = e.strerror or str(e)
        raise ImageSaveError(f"{path}: {text if text.startswith('cannot') else 'cannot write: ' + text}") from None


def encode_png(a: np.ndarray, level: int = 1) -> bytes:
    """PNG bytes of an (h, w, 3|4) uint8 image (8-bit RGB/RGBA, filter 'up', zlib `level`).

    Written here rather than through Pillow: it is faster for screenshots (docs/benchmarks.md)
    and keeps the headless command's imports lean."""
    h, w, c = a.shape
    rows = np.ascontiguousarray(a).reshape(h, w * c)
    raw = np.empty((h, w * c + 1), dtype=np.uint8)
    raw[:, 0] = 2                         # filter type 2 (up): each row minus the one above, mod 256
    raw[0, 0] = 0
    raw[0, 1:] = rows[0]
    np.subtract(rows[1:], rows[:-1], out=raw[1:, 1:])

    def chunk(tag: bytes, data: bytes) -> bytes:
        return (struct.pack(">I", len(data)) + tag + data
                + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF))
    ihdr = struct.pack(">IIBBBBB", w, h, 8, 6 if c == 4 else 2, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr)
            + chunk(b"IDAT", zlib.compress(raw.data, level)) + chunk(b"IEND", b""))

