"""Contact sheets: thumbnails keep their shape and lose their alpha over white; the sheet lays them
out row by row, each with its caption wrapped to the tile's width."""
from __future__ import annotations

import numpy as np
import pytest

from shading_lab.render.contact_sheet import contact_sheet, thumbnail


def test_contact_sheet_thumbnails_shrink_and_drop_alpha():
    rgba = np.zeros((600, 800, 4), np.uint8)
    rgba[..., 0] = 255
    rgba[:, :400, 3] = 255                     # left half opaque red, right half clear
    t = thumbnail(rgba, 320)
    assert t.shape == (240, 320, 3)
    assert tuple(t[120, 40]) == (255, 0, 0) and tuple(t[120, 280]) == (255, 255, 255)
    with pytest.raises(ValueError):
        contact_sheet([t], ["a", "b"])


def test_the_sheet_lays_tiles_out_in_rows_with_captions_below():
    tiles = [np.full((30, 40, 3), v, np.uint8) for v in (0, 60, 120, 180, 240)]
    sheet = contact_sheet(tiles, ["one", "two", "three", "a caption long enough to wrap over lines", "five"])
    # five tiles: 3 columns, 2 rows; the gap of 8 px around each
    assert sheet.shape[1] == 8 + 3 * (40 + 8)
    assert (sheet[8:38, 8:48] == 0).all() and (sheet[8:38, 56:96] == 60).all()
    row2 = (sheet.shape[0] - 8) // 2 + 8
    assert (sheet[row2:row2 + 30, 8:48] == 180).all()
    below = sheet[38:row2 - 8, 8:48]
    assert (below.min(axis=2) < 128).any()                     # a caption, in black, under the tile
    assert (sheet[38:row2 - 8, 8:48] != 0).any()
    with pytest.raises(ValueError):
        contact_sheet([], [])
