"""Opening a replay in headless Chromium (selenium): reading its caption at a time, screenshots.

Used by the replay's tests and by docs/make_screenshots.py. Needs `chromium` and `chromedriver`
(Debian: `apt-get install -y chromium chromium-driver`) and the `selenium` package (test extra).
"""

from __future__ import annotations

import shutil
import tempfile
from contextlib import contextmanager
from pathlib import Path

CHROMIUM_FLAGS = (
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--enable-unsafe-swiftshader",  # WebGL on the CPU (no GPU in CI)
)
BROWSER_NAMES = ("chromium", "chromium-browser", "google-chrome")
DRIVER_NAMES = ("chromedriver", "chromium-driver")
PAGE_TIMEOUT_S = 60.0
"""How long to wait for the page's overlay to show a requested time (not a measurement)."""


def find_browser() -> tuple[str, str] | None:
    """(chromium, chromedriver) executables on PATH, or None if either is missing."""
    browser = next((shutil.which(n) for n in BROWSER_NAMES if shutil.which(n)), None)
    driver = next((shutil.which(n) for n in DRIVER_NAMES if shutil.which(n)), None)
    return (browser, driver) if browser and driver else None


@contextmanager
def headless_chromium(width: int = 1280, height: int = 720):
    """A selenium WebDriver on headless Chromium with a fresh profile; quits on exit."""
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    found = find_browser()
    if found is None:
        raise RuntimeError("chromium and chromedriver are needed: apt-get install -y chromium chromium-driver")
    options = webdriver.ChromeOptions()
    options.binary_location = found[0]
    profile = tempfile.mkdtemp(prefix="dgg-chromium-")
    for flag in (*CHROMIUM_FLAGS, f"--window-size={width},{height}", f"--user-data-dir={profile}"):
        options.add_argument(flag)
    driver = webdriver.Chrome(service=Service(found[1]), options=options)
    try:
        yield driver
    finally:
        driver.quit()
        shutil.rmtree(profile, ignore_errors=True)


def open_replay(driver, filename: str | Path, time: float) -> None:
    """Loads the replay paused at `time` [s] and waits until its overlay shows that time."""
    driver.get(Path(filename).resolve().as_uri() + f"#t={time}")
    wait_for_time(driver, time)


def seek(driver, time: float) -> None:
    """Moves an open replay to `time` [s] (through its `#t=` handler) and waits for the overlay."""
    driver.execute_script(f"window.location.hash = 't={time}';")
    wait_for_time(driver, time)


def wait_for_time(driver, time: float) -> None:
    from selenium.webdriver.support.ui import WebDriverWait

    title = f"t = {time:.2f} s"
    WebDriverWait(driver, PAGE_TIMEOUT_S).until(lambda d: title in d.find_element("id", "dgg-title").text)
    # One more animation frame so the scene (paths, markers, labels) is drawn for that time too.
    driver.execute_async_script("const done = arguments[0]; requestAnimationFrame(() => requestAnimationFrame(done));")


def caption_text(driver) -> str:
    """The caption box's visible text."""
    return driver.find_element("id", "dgg-caption").text


def results_text(driver) -> str:
    """The results card's visible text ('' while it is hidden)."""
    return driver.find_element("id", "dgg-results").text
