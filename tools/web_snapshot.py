"""The picture of the web page in docs/web.md: `python -m tools.web_snapshot docs/web.png`.

Starts `shading-lab web` on a free loopback port, opens it in headless Chromium (Selenium,
Debian's chromium and chromium-driver), waits for the remote view's first frame, takes a
screenshot of the page and writes it atomically; then stops the server (Ctrl-C).
"""
from __future__ import annotations

import argparse
import os
import re
import shutil
import signal
import subprocess
import sys
import time

from meshio_course.files import atomic_path

__all__ = ["main"]

_FRAME = "const i = document.querySelector('.v-main img'); return !!(i && i.complete && i.naturalWidth);"


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m tools.web_snapshot")
    p.add_argument("output", help="PNG to write")
    p.add_argument("--size", default="1280x800", help="browser window WIDTHxHEIGHT")
    args = p.parse_args(argv)
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
    chromium, driver_path = shutil.which("chromium"), shutil.which("chromedriver")
    if not (chromium and driver_path):
        print("web_snapshot: chromium and chromium-driver are needed (make sysdeps)", file=sys.stderr)
        return 2
    env = dict(os.environ, VTK_DEFAULT_OPENGL_WINDOW="vtkEGLRenderWindow")
    server = subprocess.Popen([sys.executable, "-m", "shading_lab", "web", "--port", "0"], env=env, text=True,
                              stdout=subprocess.PIPE, start_new_session=True)
    try:
        assert server.stdout is not None
        url = re.search(r"http://[^ ]+/", server.stdout.readline())
        if not url:
            print("web_snapshot: the server printed no address", file=sys.stderr)
            return 1
        options = webdriver.ChromeOptions()
        for arg in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                    f"--window-size={args.size.replace('x', ',')}", "--force-device-scale-factor=1"):
            options.add_argument(arg)
        options.binary_location = chromium
        browser = webdriver.Chrome(options=options, service=Service(driver_path))
        try:
            browser.get(url.group(0))
            end = time.monotonic() + 120
            while not browser.execute_script(_FRAME):
                if time.monotonic() > end:
                    print("web_snapshot: no frame in 120 s", file=sys.stderr)
                    return 1
                time.sleep(0.5)
            time.sleep(1.0)
            png = browser.get_screenshot_as_png()
        finally:
            browser.quit()
        with atomic_path(args.output, ".png") as tmp:
            with open(tmp, "wb") as f:
                f.write(png)
        print(f"wrote {args.output}")
        return 0
    finally:
        server.send_signal(signal.SIGINT)
        server.wait(60)


if __name__ == "__main__":
    sys.exit(main())
