"""File > Export Screenshot: the headless renderer's picture, atomic, never overwriting silently."""
from __future__ import annotations

import numpy as np
from PIL import Image

from shading_lab.render.headless import render_image


def _export(window, path, size=(320, 200), scale=1, transparent=False, overwrite=False):
    window.act_export.trigger()
    dlg = window.export_dialog
    assert dlg.isVisible()
    dlg.path.setText(str(path))
    dlg.width_spin.setValue(size[0])
    dlg.height_spin.setValue(size[1])
    dlg.scale.setValue(scale)
    dlg.transparent.setChecked(transparent)
    dlg.overwrite.setChecked(overwrite)
    dlg.buttons.button(dlg.buttons.StandardButton.Save).click()
    return dlg


def test_export_png_equals_headless_render(window, tmp_path):
    window.state.update(ka=0.3, ks=0.8, shininess=64.0)
    out = tmp_path / "shot.png"
    _export(window, out)
    got = np.asarray(Image.open(out).convert("RGB"))
    want = render_image(window.view.mesh, window.state.copy(), (320, 200))
    assert got.shape == (200, 320, 3)
    assert np.array_equal(got, want)
    # and it is the picture in the window's state: lit teapot pixels in the middle
    assert got[100, 160].astype(int).sum() > 60


def test_export_scale_transparent_tiff_and_jpeg(window, tmp_path):
    tif = tmp_path / "shot.tif"
    _export(window, tif, size=(100, 80), scale=2, transparent=True)
    im = Image.open(tif)
    assert im.format == "TIFF" and im.size == (200, 160) and im.mode == "RGBA"
    a = np.asarray(im)
    assert a[0, 0, 3] == 0 and a[80, 100, 3] == 255     # background transparent, surface opaque
    jpg = tmp_path / "shot.jpg"
    dlg = _export(window, jpg, size=(100, 80))
    assert Image.open(jpg).format == "JPEG"
    assert not dlg.transparent.isEnabled()


def test_export_never_silently_overwrites(window, tmp_path):
    out = tmp_path / "keep.png"
    out.write_bytes(b"precious")
    dlg = _export(window, out)
    assert out.read_bytes() == b"precious"
    assert dlg.isVisible() and "exists" in dlg.error_label.text()
    dlg.overwrite.setChecked(True)
    dlg.buttons.button(dlg.buttons.StandardButton.Save).click()
    assert Image.open(out).format == "PNG"
    assert not list(tmp_path.glob(".*"))          # no temporary file left behind


def test_export_to_a_missing_folder_is_an_error(window, tmp_path):
    dlg = _export(window, tmp_path / "no" / "such" / "x.png")
    assert "does not exist" in dlg.error_label.text()
    dlg.reject()
