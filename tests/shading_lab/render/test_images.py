"""Image files (`shading_lab.render.images`): the atomic save_image and the PNG encoder."""
from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from shading_lab.render.images import ImageSaveError, save_image


def test_save_image_is_atomic(tmp_path, monkeypatch):
    target = tmp_path / "keep.png"
    target.write_bytes(b"old")
    import shading_lab.render.images as io

    def boom(a, level=1):
        raise OSError(28, "No space left on device")
    monkeypatch.setattr(io, "encode_png", boom)
    with pytest.raises(ImageSaveError, match="No space left"):
        save_image(target, np.zeros((4, 4, 3), np.uint8))
    assert target.read_bytes() == b"old"                      # old file intact
    assert [p.name for p in tmp_path.iterdir()] == ["keep.png"]  # no temporary left
    with pytest.raises(ImageSaveError, match="uint8"):
        save_image(tmp_path / "f.png", np.zeros((4, 4), np.float32))


def test_png_encoder_round_trips(tmp_path):
    rng = np.random.default_rng(1)
    for c in (3, 4):
        a = rng.integers(0, 256, (17, 23, c), dtype=np.uint8)
        save_image(tmp_path / f"r{c}.png", a)
        assert (np.asarray(Image.open(tmp_path / f"r{c}.png")) == a).all()

