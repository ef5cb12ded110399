"""The page in a real browser (headless Chromium through Selenium): the teapot drawn in the
canvas's pixels, the ks slider changing the picture where the specular term lives, two tabs
independent, the picture and state downloads equal to `shading-lab render --state`, uploads."""
from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

from meshio_course import read
from meshio_course.resources import TEAPOT
from shading_lab.core.state import ShadingState
from shading_lab.render.headless import render_image

from .conftest import ENV, WebServer, canvas_pixels, drawn_canvas, new_frame, page_value, set_page_value, wait_for

pytestmark = pytest.mark.slow


def _open_tab(browser, url: str) -> str:
    """A new tab on `url` (a new session); its window handle."""
    browser.switch_to.new_window("tab")
    browser.get(url)
    return browser.current_window_handle


def _silhouette(img: np.ndarray, background=(0.1, 0.1, 0.12)) -> np.ndarray:
    bg = np.round(np.array(background) * 255)
    return np.abs(img.astype(float) - bg).max(axis=2) > 12


def _ks_thumb(browser):
    return browser.find_element("xpath", "//label[@id='s_ks']/ancestor::div[contains(@class,'v-slider')][1]"
                                         "//div[@role='slider']")


def test_the_page_draws_the_teapot_as_shading_lab_render_does(browser, web_server):
    _open_tab(browser, web_server.url)
    img = drawn_canvas(browser)
    h, w = img.shape[:2]
    expected = render_image(read(TEAPOT), ShadingState(), (w, h))
    shown, wanted = _silhouette(img), _silhouette(expected)
    # the same silhouette (a few edge pixels may differ) and the same colours inside it
    assert wanted.sum() > 0.1 * w * h
    assert (shown != wanted).mean() < 0.01
    both = shown & wanted
    assert np.abs(img[both].astype(int) - expected[both]).mean() < 3.0


def test_moving_ks_changes_the_canvas_where_the_specular_term_lives(browser, web_server):
    from selenium.webdriver.common.keys import Keys
    _open_tab(browser, web_server.url)
    before = drawn_canvas(browser)
    h, w = before.shape[:2]
    thumb = _ks_thumb(browser)
    # the thumb stands at its value at once (no glide repainting the page while the frame is drawn)
    assert browser.execute_script("return getComputedStyle(arguments[0].closest('.v-slider-thumb'))"
                                  ".transitionDuration", thumb) == "0s"
    thumb.send_keys(Keys.HOME)                      # ks: 0.5 -> 0
    wait_for(lambda: page_value(browser, "s_ks") == 0, 30, what="ks = 0 in the page")
    after = new_frame(browser, before)
    # where the specular term lives: its picture alone, on black (it adds at most a few levels elsewhere)
    alone = render_image(read(TEAPOT), ShadingState(terms="specular", background=(0, 0, 0)), (w, h))
    specular = alone.max(axis=2) > 6
    changed = np.abs(after.astype(int) - before).max(axis=2) > 8
    assert specular.sum() > 50 and changed.sum() > 50
    # what changed is the specular term: nearly all of it inside where the term is bright
    assert (changed & specular).sum() >= 0.9 * changed.sum()
    assert (changed & specular).sum() >= 0.5 * specular.sum()


def test_two_tabs_keep_their_own_state(browser, web_server):
    first = _open_tab(browser, web_server.url)
    one = drawn_canvas(browser)
    second = _open_tab(browser, web_server.url)
    two = drawn_canvas(browser)
    set_page_value(browser, "s_terms", "diffuse")
    wait_for(lambda: page_value(browser, "s_terms") == "diffuse", 30)
    changed = new_frame(browser, two)
    browser.switch_to.window(first)
    assert page_value(browser, "s_terms") == "all"
    assert np.abs(canvas_pixels(browser).astype(int) - one).max() <= 8
    browser.switch_to.window(second)
    assert np.abs(canvas_pixels(browser).astype(int) - changed).max() <= 8


def _downloaded(browser, name: str):
    path = browser.download_dir / name
    return wait_for(lambda: path if path.exists() and path.stat().st_size > 0 else None, 60,
                    what=f"the download {name}")


def test_the_downloaded_picture_is_shading_lab_render_of_the_downloaded_state(browser, web_server, tmp_path):
    _open_tab(browser, web_server.url)
    drawn_canvas(browser)
    set_page_value(browser, "s_kd", 0.4)
    set_page_value(browser, "s_specular", "blinn")
    set_page_value(browser, "picture_width", 320)
    set_page_value(browser, "picture_height", 200)
    wait_for(lambda: page_value(browser, "s_specular") == "blinn", 30)
    browser.find_element("id", "download_state").click()
    state_file = _downloaded(browser, "state.json")
    browser.find_element("id", "download_png").click()
    picture = np.asarray(Image.open(_downloaded(browser, "shading-lab.png")).convert("RGB"))
    assert ShadingState.load(state_file).kd == 0.4 and ShadingState.load(state_file).specular == "blinn"
    out = tmp_path / "cli.png"
    r = subprocess.run([sys.executable, "-m", "shading_lab", "render", "--state", str(state_file), "-o", str(out),
                        "--size", "320x200"], env=ENV, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    cli = np.asarray(Image.open(out).convert("RGB"))
    assert picture.shape == cli.shape == (200, 320, 3)
    assert np.abs(picture.astype(int) - cli).max() <= 1


def test_uploads_a_good_mesh_and_keeps_it_on_a_bad_one(browser, web_server, tmp_path):
    _open_tab(browser, web_server.url)
    before = drawn_canvas(browser)
    assert "Box length in x-direction: 182.723" in browser.find_element("id", "report").text
    good, bad = tmp_path / "tri.txt", tmp_path / "bad.obj"
    good.write_bytes(b"3 1\n0 0 0\n2 0 0\n0 1 0\n0 1 2\n")
    bad.write_bytes(b"v 0 0 0\nf 1 2 9\n")
    browser.find_element("id", "mesh_upload").send_keys(str(good))
    wait_for(lambda: page_value(browser, "mesh_name") == "tri.txt", 60, what="the uploaded mesh")
    wait_for(lambda: "Box length in x-direction: 2" in browser.find_element("id", "report").text, 30)
    triangle = new_frame(browser, before)
    browser.find_element("id", "mesh_upload").send_keys(str(bad))
    error = wait_for(lambda: page_value(browser, "error") or None, 60, what="the upload's error")
    assert error.startswith("bad.obj") and "\n" not in error and str(tmp_path) not in error
    assert wait_for(lambda: browser.find_element("id", "error").text or None, 30) == error
    assert page_value(browser, "mesh_name") == "tri.txt"            # the previous model stays
    assert "Box length in x-direction: 2" in browser.find_element("id", "report").text
    assert np.abs(canvas_pixels(browser).astype(int) - triangle).max() <= 8


def test_a_click_on_the_teapot_shows_the_readout_and_the_arrows(browser, web_server):
    from selenium.webdriver.common.action_chains import ActionChains
    _open_tab(browser, web_server.url)
    before = drawn_canvas(browser)
    assert page_value(browser, "readout").startswith("Click the surface")
    view = browser.find_element("css selector", ".v-main canvas")
    ActionChains(browser).move_to_element(view).click().perform()        # the middle of the teapot
    text = wait_for(lambda: (t := page_value(browser, "readout")) and t.startswith("p = (") and t, 60,
                    what="the readout")
    assert "light 0: l = (" in text and "\n  r = (" in text and "\nI = (" in text
    assert "p = (" in browser.find_element("id", "readout").text
    # the arrows l, v, n, r at the picked point: the canvas changed there, and only around it
    after = new_frame(browser, before)
    h, w = after.shape[:2]
    ys, xs = np.nonzero(np.abs(after.astype(int) - before).max(axis=2) > 24)
    assert len(xs) > 200
    distance = np.hypot(xs - w / 2, ys - h / 2)
    assert distance.min() < 10 and distance.max() < 0.35 * h


def test_an_upload_over_the_limit_is_one_line_in_the_page_and_the_model_stays(browser, tmp_path):
    server = WebServer("--max-upload", "0.01")          # 10,485 bytes
    try:
        _open_tab(browser, server.url)
        before = drawn_canvas(browser)
        big = tmp_path / "big.obj"
        big.write_bytes(b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n" + b"# padding\n" * 1200)   # a good mesh, 12 KB
        browser.find_element("id", "mesh_upload").send_keys(str(big))
        error = wait_for(lambda: page_value(browser, "error") or None, 60, what="the upload's error")
        assert error == f"big.obj: {big.stat().st_size:,} bytes is over the limit of 10,485 bytes"
        assert wait_for(lambda: browser.find_element("id", "error").text or None, 30) == error
        assert page_value(browser, "mesh_name") == "teapot.course"               # the previous model stays
        assert "Box length in x-direction: 182.723" in browser.find_element("id", "report").text
        assert np.abs(canvas_pixels(browser).astype(int) - before).max() <= 8
    finally:
        code, _ = server.stop()
    assert code == 130


def test_a_drag_in_the_orbit_camera_turns_the_model_as_the_window_does(browser, web_server):
    from selenium.webdriver.common.action_chains import ActionChains
    _open_tab(browser, web_server.url)
    course = drawn_canvas(browser)
    set_page_value(browser, "s_camera", "orbit")
    orbit = new_frame(browser, course)
    h, w = orbit.shape[:2]
    view = browser.find_element("css selector", ".v-main canvas")
    ActionChains(browser).move_to_element(view).click_and_hold().move_by_offset(60, 0) \
        .move_by_offset(60, 0).release().perform()
    before = _silhouette(orbit)

    def turned_frame():     # not only the frames of the drag (JPEG at the interactive quality): another outline
        img = canvas_pixels(browser)
        return img if img.shape == orbit.shape and (_silhouette(img) != before).mean() > 0.01 else None
    turned = wait_for(turned_frame, 60, 0.2, "the turned teapot")
    # the eye turned about +y by 0.4 degrees a pixel (the window's rate): of the orbit camera's
    # pictures from eyes turned 0 to 80 degrees, the one from about 48 is what the page shows
    from shading_lab.core.camera import orbit_turn
    teapot, shown = read(TEAPOT), _silhouette(turned)

    def mismatch(degrees: float) -> float:
        eye = orbit_turn(ShadingState().camera_position, -degrees, 0.0)
        picture = render_image(teapot, ShadingState(camera="orbit"), (w, h), orbit_eye=eye)
        return float((shown != _silhouette(picture)).mean())
    angles = list(range(0, 81, 8))
    errors = [mismatch(a) for a in angles]
    best = angles[int(np.argmin(errors))]
    assert abs(best - 48) <= 8 and min(errors) < 0.03, list(zip(angles, errors))
    assert page_value(browser, "readout").startswith("Click the surface")     # a drag is no click
