"""The edge markers toward lights outside the view: where the tip goes and which way it points,
computed here by hand for a few clip-space points; and their label's Hangul, drawn from a font file."""
from __future__ import annotations

import os
import shutil
import subprocess

import numpy as np
import pytest

from shading_lab.core.light import Light
from shading_lab.render.light_markers import MARGIN_PX, draws, edge_marker, glyph_point

W, H = 800, 600


def test_a_point_in_the_view_has_no_marker():
    assert edge_marker(np.array([0.5, -0.5, 0.0, 1.0]), W, H) is None
    assert edge_marker(np.array([0.0, 0.0, 0.0, 1.0]), W, H) is None


def test_a_point_to_the_right_points_right_at_the_right_edge():
    tip, u = edge_marker(np.array([3.0, 0.0, 0.0, 1.0]), W, H)
    np.testing.assert_allclose(u, [1.0, 0.0])
    np.testing.assert_allclose(tip, [W - MARGIN_PX, H / 2])


def test_the_lectures_light_in_the_course_view_points_to_the_upper_right_corner():
    # course camera: clip = the scene point (identity view and projection); q = (2, 2, 4)
    tip, u = edge_marker(np.array([2.0, 2.0, 4.0, 1.0]), W, H)
    d = np.array([2.0 * W / 2, 2.0 * H / 2])
    np.testing.assert_allclose(u, d / np.linalg.norm(d))
    assert tip[1] == pytest.approx(H - MARGIN_PX)          # the ray meets the top edge first (W > H)
    assert W / 2 < tip[0] < W - MARGIN_PX


def test_a_point_behind_the_eye_points_to_its_side_not_the_mirror_side():
    # behind the eye w < 0: dividing by w would flip it; the side is that of x, y
    tip, u = edge_marker(np.array([1.0, 1.0, -3.0, -2.0]), W, H)
    assert u[0] > 0 and u[1] > 0


def test_a_point_straight_behind_has_no_side():
    assert edge_marker(np.array([0.0, 0.0, 3.0, -2.0]), W, H) is None


def test_a_directional_lights_glyph_is_its_arrow_at_1_8_along_q():
    np.testing.assert_allclose(glyph_point(Light(position=(0.0, 3.0, 4.0), positional=False)), [0, 1.08, 1.44])
    np.testing.assert_allclose(glyph_point(Light(position=(2.0, 2.0, 4.0))), [2, 2, 4])


# --------------------------------------------------------------------------- the label's font
def _korean_font_file() -> str | None:
    """A font file with Hangul, as fontconfig lists them (make sysdeps installs fonts-nanum)."""
    fc = shutil.which("fc-list")
    if fc is None:
        return None
    files = subprocess.run([fc, "-f", "%{file}\n", ":lang=ko"], capture_output=True, text=True,
                           timeout=30).stdout.split()
    return next((f for f in sorted(files) if f.endswith(".ttf") and draws(f, "광원 조명 0")), None)


def _label_picture(label: str, font_file: str | None) -> np.ndarray:
    """The pixels of a marker labelled `label` (drawn from `font_file`) at the view's edge."""
    from shading_lab.core.state import ShadingState
    from shading_lab.render.headless import HeadlessView
    from shading_lab.render.light_markers import LightMarkers
    with HeadlessView(ShadingState(), (320, 240)) as view:
        markers = LightMarkers(view.scene.renderer)
        markers.label, markers.font_file = label, font_file
        markers.show(True, [Light(position=(40.0, 0.0, 0.0), ld=(1.0, 1.0, 1.0))])
        img = view.grab()
        assert markers.placed, "no marker: the light is in the view"
        text = markers.labels[0].GetTextProperty()
        assert (text.GetFontFile() if font_file else None) == font_file
        assert text.GetFontFamilyAsString() == ("File" if font_file else "Arial")
        markers.close()
    return img


def test_a_korean_label_drawn_from_a_font_with_hangul_shows_its_letters_not_boxes():
    font = _korean_font_file()
    if font is None:
        if os.environ.get("CI"):
            pytest.fail("no font with Hangul: make sysdeps installs fonts-nanum")
        pytest.skip("no font with Hangul installed (make sysdeps installs fonts-nanum)")
    # two words of as many letters: VTK's own font (no Hangul) draws both the same (a box, or
    # nothing, per letter); a font with Hangul draws each word's letters, so the pictures differ,
    # and the label has as many lit pixels as about that many Latin letters at least
    default = [_label_picture(word, None) for word in ("광원 0", "조명 0")]
    hangul = [_label_picture(word, font) for word in ("광원 0", "조명 0")]
    assert np.array_equal(default[0], default[1])
    assert not np.array_equal(hangul[0], hangul[1])
    latin = _label_picture("ab 0", None)
    assert not any(draws(font, word) for word in ("\u0378", "광원\u0378"))    # no glyph at an unassigned code point
    lit = [int((img.max(axis=2) > 128).sum()) for img in (hangul[0], latin)]
    assert lit[0] > lit[1], lit
