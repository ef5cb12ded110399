"""Contact sheets: many pictures side by side in one image, each with its caption below it.

`thumbnail(image, width)` shrinks one picture (kept while a batch renders, so that the full
pictures need not be), and `contact_sheet(thumbnails, labels)` lays them out in a grid,
row by row, on white.  Pictures with an alpha channel are composed over white first.  Pillow
does the resampling and draws the captions with its own font.  No VTK, no Qt.
"""
from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

__all__ = ["thumbnail", "contact_sheet", "TILE_WIDTH"]

TILE_WIDTH = 320        # pixels: the width of each picture on the sheet
_FONT_SIZE = 14
_GAP = 8                # pixels between the tiles and around the sheet


def _rgb(image: np.ndarray) -> np.ndarray:
    a = np.asarray(image)
    if a.ndim != 3 or a.shape[2] not in (3, 4) or a.dtype != np.uint8:
        raise ValueError(f"expected an (h, w, 3 or 4) uint8 image, got {a.dtype} {a.shape}")
    if a.shape[2] == 3:
        return a
    alpha = a[:, :, 3:].astype(np.float32) / 255.0
    return np.round(a[:, :, :3] * alpha + 255.0 * (1.0 - alpha)).astype(np.uint8)


def thumbnail(image: np.ndarray, width: int = TILE_WIDTH) -> np.ndarray:
    """The picture as RGB, shrunk to `width` pixels wide (never enlarged), its shape kept."""
    from PIL import Image
    a = _rgb(image)
    h, w = a.shape[:2]
    if w <= width:
        return a.copy()
    height = max(1, round(h * width / w))
    return np.asarray(Image.fromarray(a).resize((width, height), Image.Resampling.LANCZOS))


def _font(size: int):
    from PIL import ImageFont
    try:
        return ImageFont.load_default(size=size)
    except TypeError:            # Pillow before 10.1: its one bitmap font
        return ImageFont.load_default()


def _wrap(text: str, width: float, measure) -> list[str]:
    """`text` in lines no wider than `width` (by `measure`), broken at spaces; a word too long
    for a line is cut and ends in '...'."""
    lines: list[str] = []
    for word in text.split():
        if lines and measure(lines[-1] + " " + word) <= width:
            lines[-1] += " " + word
            continue
        while len(word) > 3 and measure(word) > width:
            word = word[:-4] + "..."
        lines.append(word)
    return lines or [""]


def contact_sheet(thumbnails: Sequence[np.ndarray], labels: Sequence[str], columns: int | None = None) -> np.ndarray:
    """The thumbnails in a grid of `columns` (default: about square), each captioned with its
    label (wrapped at spaces to the tile's width); (h, w, 3) uint8."""
    from PIL import Image, ImageDraw
    if not thumbnails or len(thumbnails) != len(labels):
        raise ValueError(f"expected as many labels as pictures (at least one), got {len(thumbnails)} "
                         f"pictures and {len(labels)} labels")
    tiles = [_rgb(t) for t in thumbnails]
    cols = columns or math.ceil(math.sqrt(len(tiles)))
    rows = math.ceil(len(tiles) / cols)
    font = _font(_FONT_SIZE)
    measure = ImageDraw.Draw(Image.new("RGB", (1, 1))).textlength
    tile_w = max(t.shape[1] for t in tiles)
    captions = [_wrap(label, tile_w, lambda t: measure(t, font=font)) for label in labels]
    line_h = _FONT_SIZE + 4
    tile_h = max(t.shape[0] for t in tiles) + _GAP // 2 + line_h * max(map(len, captions))
    sheet = Image.new("RGB", (_GAP + cols * (tile_w + _GAP), _GAP + rows * (tile_h + _GAP)), "white")
    draw = ImageDraw.Draw(sheet)
    for i, (tile, lines) in enumerate(zip(tiles, captions)):
        x = _GAP + (i % cols) * (tile_w + _GAP)
        y = _GAP + (i // cols) * (tile_h + _GAP)
        sheet.paste(Image.fromarray(tile), (x, y))
        for k, line in enumerate(lines):
            draw.text((x, y + tile.shape[0] + _GAP // 2 + k * line_h), line, fill="black", font=font)
    return np.asarray(sheet)
