"""What the web benchmarks share: headless Chromium (Selenium, Debian's chromium and
chromium-driver), a server started in a child process whose first stdout line names its
address, and the page's remote view read in the page itself.

The remote view (trame-vtk's, in our page and in PyVista's) shows each frame as an <img>: a
new frame is a new image loaded there, timed in the page with performance.now().
"""
from __future__ import annotations

import os
import re
import shutil
import signal
import subprocess
import time

__all__ = ["chromium", "Server", "first_frame", "image_loads", "NEXT_FRAME", "QUIET"]

# the view's image, in our page and in PyVista's (both a Vuetify layout's main area)
_IMG = "document.querySelector('.v-main img')"

FIRST_FRAME = f"""
const i = {_IMG};
if (!i || !i.complete || !i.naturalWidth) return false;
const c = document.createElement('canvas');
c.width = 32; c.height = 32;
const g = c.getContext('2d');
g.drawImage(i, 0, 0, 32, 32);
const d = g.getImageData(0, 0, 32, 32).data;
let lo = 255, hi = 0;
for (let k = 0; k < d.length; k += 4) {{ lo = Math.min(lo, d[k + 1]); hi = Math.max(hi, d[k + 1]); }}
return hi - lo > 20;       // a picture, not one flat colour
"""

# set a key of the page's trame state, as a control does, and time the next image loaded
NEXT_FRAME = f"""
const [key, value, done] = arguments;
const img = {_IMG};
const t0 = performance.now();
window.__loads = [];
const loaded = () => window.__loads.push(performance.now() - t0);
img.addEventListener('load', loaded);
window.__stop = () => img.removeEventListener('load', loaded);
window.trame.state.set(key, value);
const wait = () => window.__loads.length ? done(window.__loads[0]) :
    (performance.now() - t0 > 20000 ? done(-1) : setTimeout(wait, 1));
wait();
"""

# the times (ms after the set) of every image loaded since, once none has come for QUIET seconds
QUIET = 1.0
_SETTLE = """
const [quiet, done] = arguments;
let n = -1, since = performance.now();
const tick = () => {
  if (window.__loads.length !== n) { n = window.__loads.length; since = performance.now(); }
  if (performance.now() - since > quiet * 1000) { window.__stop(); done(window.__loads); }
  else setTimeout(tick, 20);
};
tick();
"""


def chromium(width: int = 1280, height: int = 900):
    """A headless Chromium driven by Selenium."""
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
    binary, driver = shutil.which("chromium"), shutil.which("chromedriver")
    if not (binary and driver):
        raise SystemExit("the web benchmarks need chromium and chromium-driver (make sysdeps)")
    options = webdriver.ChromeOptions()
    for arg in ("--headless=new", "--no-sandbox", "--disable-gpu", f"--window-size={width},{height}",
                "--disable-dev-shm-usage", "--force-device-scale-factor=1"):
        options.add_argument(arg)
    options.binary_location = binary
    browser = webdriver.Chrome(options=options, service=Service(driver))
    browser.set_page_load_timeout(300)
    browser.set_script_timeout(120)
    return browser


class Server:
    """A child process serving a page; `url` from the first line it prints; stopped by SIGINT."""

    def __init__(self, argv: list[str], cwd: str | None = None) -> None:
        env = dict(os.environ, VTK_DEFAULT_OPENGL_WINDOW="vtkEGLRenderWindow")
        self.spawned = time.perf_counter()
        self.process = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True,
                                        env=env, cwd=cwd, start_new_session=True)
        assert self.process.stdout is not None
        line = self.process.stdout.readline()
        found = re.search(r"http://[^ ]+/", line)
        if not found:
            self.stop()
            raise RuntimeError(f"{argv[0]}: no address printed: {line!r}")
        self.url = found.group(0)

    def stop(self) -> None:
        if self.process.poll() is None:
            os.killpg(self.process.pid, signal.SIGINT)
        try:
            self.process.wait(60)
        except subprocess.TimeoutExpired:
            os.killpg(self.process.pid, signal.SIGKILL)
            self.process.wait()


def first_frame(browser, timeout: float = 300.0, every: float = 0.02) -> float:
    """Wait for the view's first picture; the perf_counter time it was seen."""
    end = time.perf_counter() + timeout
    while not browser.execute_script(FIRST_FRAME):
        if time.perf_counter() > end:
            raise RuntimeError(f"no frame in the page after {timeout:g} s")
        time.sleep(every)
    return time.perf_counter()


def image_loads(browser, key: str, value) -> tuple[float, list[float]]:
    """Set `key` to `value` in the page: (ms to the next frame, ms of every frame until QUIET)."""
    first = browser.execute_async_script(NEXT_FRAME, key, value)
    return float(first), [float(t) for t in browser.execute_async_script(_SETTLE, QUIET)]
