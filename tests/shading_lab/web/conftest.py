"""The web page's fixtures: a `shading-lab web` server in a child process, and headless Chromium
driven by Selenium (Debian's chromium and chromium-driver, installed by `make sysdeps`).

Without Chromium the browser tests skip saying so, except under CI, where the set-up installs it and a skip would
hide that it did not.
"""
from __future__ import annotations

import base64
import io
import os
import re
import shutil
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
DRIVER = shutil.which("chromedriver")
ENV = dict(os.environ, VTK_DEFAULT_OPENGL_WINDOW="vtkEGLRenderWindow")


class WebServer:
    """`shading-lab web --port 0` in a child process: its address, stopped by SIGINT."""

    def __init__(self, *args: str) -> None:
        self.process = subprocess.Popen([sys.executable, "-m", "shading_lab", "web", "--port", "0", *args],
                                        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=ENV,
                                        start_new_session=True)
        assert self.process.stdout is not None
        line = self.process.stdout.readline()
        found = re.search(r"http://[^ ]+/", line)
        if not found:
            _, err = self.stop()
            raise AssertionError(f"no address printed: {line!r} {err}")
        self.url = found.group(0)

    def stop(self) -> tuple[int, str]:
        if self.process.poll() is None:
            self.process.send_signal(signal.SIGINT)
        try:
            _, err = self.process.communicate(timeout=30)
        except subprocess.TimeoutExpired:
            self.process.kill()
            _, err = self.process.communicate()
        return self.process.returncode, err


@pytest.fixture(scope="module")
def web_server():
    server = WebServer()
    yield server
    server.stop()


def _need_chromium() -> None:
    if CHROMIUM and DRIVER:
        return
    why = "Debian's chromium and chromium-driver are not installed (make sysdeps installs them)"
    if os.environ.get("CI"):
        pytest.fail(why)
    pytest.skip(why)


@pytest.fixture(scope="module")
def browser(tmp_path_factory):
    """A headless Chromium (1280x900, downloads into `browser.download_dir`)."""
    _need_chromium()
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    downloads = tmp_path_factory.mktemp("downloads")
    options = webdriver.ChromeOptions()
    for arg in ("--headless=new", "--no-sandbox", "--disable-gpu", "--window-size=1280,900",
                "--disable-dev-shm-usage", "--force-device-scale-factor=1"):
        options.add_argument(arg)
    options.binary_location = CHROMIUM
    options.add_experimental_option("prefs", {"download.default_directory": str(downloads),
                                              "download.prompt_for_download": False})
    driver = webdriver.Chrome(options=options, service=Service(DRIVER))
    driver.download_dir = downloads
    driver.set_page_load_timeout(120)
    yield driver
    driver.quit()


# the remote view shows each frame as an image behind its (transparent) canvas: its pixels, drawn
# into a canvas of their own and read back as PNG
_READ_VIEW = """
const img = document.querySelector('.v-main img');
if (!img || !img.complete || !img.naturalWidth) return '';
const c = document.createElement('canvas');
c.width = img.naturalWidth; c.height = img.naturalHeight;
c.getContext('2d').drawImage(img, 0, 0);
return c.toDataURL('image/png');
"""


def canvas_pixels(driver) -> np.ndarray:
    """The picture the remote view shows, as (h, w, 3) uint8: its pixels, not the DOM."""
    from PIL import Image
    url = driver.execute_script(_READ_VIEW)
    if not url:
        return np.zeros((0, 0, 3), np.uint8)
    data = base64.b64decode(url.split(",", 1)[1])
    return np.asarray(Image.open(io.BytesIO(data)).convert("RGB"))


def wait_for(predicate, timeout: float = 90.0, every: float = 0.5, what: str = "the page"):
    end = time.monotonic() + timeout
    while True:
        value = predicate()
        if value is not None and value is not False:
            return value
        if time.monotonic() > end:
            raise AssertionError(f"timed out after {timeout:g} s waiting for {what}")
        time.sleep(every)


def drawn_canvas(driver, timeout: float = 90.0) -> np.ndarray:
    """The canvas once a picture is in it (not one flat colour)."""
    def ready():
        img = canvas_pixels(driver)
        return img if img.size and img.reshape(-1, 3).std(axis=0).max() > 5 else None
    return wait_for(ready, timeout, what="the remote view's first frame")


def page_value(driver, key: str):
    return driver.execute_script("return window.trame.state.get(arguments[0])", key)


def set_page_value(driver, key: str, value) -> None:
    driver.execute_script("window.trame.state.set(arguments[0], arguments[1])", key, value)


def new_frame(driver, before: np.ndarray, timeout: float = 60.0) -> np.ndarray:
    """The canvas once it differs from `before`."""
    def changed():
        img = canvas_pixels(driver)
        return img if img.shape == before.shape and np.abs(img.astype(int) - before).max() > 8 else None
    return wait_for(changed, timeout, what="a new frame")
