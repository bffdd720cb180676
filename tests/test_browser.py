"""The explorer in a real browser: JupyterLab and Voila in Debian's headless Chromium, driven by Playwright.

Each test copies the explorer notebook to a temporary folder, starts a server on
a free localhost port, runs the notebook, checks that the widgets render (and
no "Error displaying widget"), types a pad stiffness of 20 MN/m^2 into the
slider's readout, checks that the peak readout moves to the frequency the
library computes on a fine grid (with the two-mass estimate beside it), and
saves screenshots in the test's temporary folder. Chromium comes from Debian (``.ci/run`` installs it).
"""

from __future__ import annotations

import contextlib
import json
import os
import re
import shutil
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import numpy as np
import pytest
from playwright.sync_api import sync_playwright

import railvib_lib as rv

CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = [
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
]
NOTEBOOK = Path(__file__).parent.parent / "notebooks" / "05_pad_stiffness_explorer.ipynb"
TOKEN = "railvib-test-token"
PEAK = re.compile(r"pad-force peak\s*([0-9.]+)\s*Hz")
TWO_MASS = re.compile(r"two-mass \(upper\) = ([0-9.]+)\s*Hz")
#: printed by the last exercise's check cell of the committed notebook (every answer is None)
LAST_OUTPUT = "Exercise 05.4: not answered yet"


def expected_pad_peak(kp_mn: float) -> float:
    """The pad-force peak of the booted-sleeper track, on a 0.005 Hz grid."""
    track = rv.Track(rv.CHN60, rv.Layer(kp_mn * 1e6, 0.25), 300.0, rv.Layer(25e6, 0.25))
    fine = np.linspace(1.0, 600.0, 119801)
    return float(fine[np.argmax(rv.pad_force_transmissibility(track, fine))])


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_for_http(url: str, proc: subprocess.Popen, log: Path, timeout: float = 120.0) -> None:
    """Wait until the server answers url with 200 (or, for url = "tcp:PORT", accepts a connection)."""
    deadline = time.time() + timeout
    while time.time() < deadline:
        if proc.poll() is not None:
            raise RuntimeError(f"server exited early:\n{log.read_text()[-3000:]}")
        try:
            if url.startswith("tcp:"):
                socket.create_connection(("127.0.0.1", int(url[4:])), timeout=5).close()
                return
            with urllib.request.urlopen(url, timeout=5) as r:
                if r.status == 200:
                    return
        except OSError:
            time.sleep(0.5)
    raise RuntimeError(f"server did not answer {url} in {timeout} s:\n{log.read_text()[-3000:]}")


def start_server(cmd, tmp_path: Path, name: str):
    env = dict(os.environ)
    settings = tmp_path / "lab-settings"
    (settings / "@jupyterlab" / "apputils-extension").mkdir(parents=True)
    (settings / "@jupyterlab" / "notebook-extension").mkdir(parents=True)
    # render every cell (JupyterLab 4 otherwise leaves cells far off screen out of the page)
    (settings / "@jupyterlab" / "notebook-extension" / "tracker.jupyterlab-settings").write_text(
        json.dumps({"windowingMode": "none"}))
    # no news or update checks: this machine has no internet
    (settings / "@jupyterlab" / "apputils-extension" / "notification.jupyterlab-settings").write_text(
        json.dumps({"fetchNews": "false", "checkForUpdates": False}))
    env.update(JUPYTERLAB_SETTINGS_DIR=str(settings), JUPYTERLAB_WORKSPACES_DIR=str(tmp_path / "workspaces"),
               JUPYTER_RUNTIME_DIR=str(tmp_path / "runtime"))
    log = tmp_path / f"{name}.log"
    proc = subprocess.Popen(cmd, cwd=tmp_path / "nb", env=env, stdout=log.open("w"), stderr=subprocess.STDOUT)
    return proc, log


def stop(proc: subprocess.Popen) -> None:
    proc.terminate()
    try:
        proc.wait(timeout=20)
    except subprocess.TimeoutExpired:
        proc.kill()


@contextlib.contextmanager
def jupyterlab(workdir: Path, notebook: str):
    """JupyterLab serving workdir/nb; yields (page url of the notebook, server log)."""
    port = free_port()
    proc, log = start_server(
        [sys.executable, "-m", "jupyter", "lab", "--no-browser", f"--port={port}", "--ServerApp.ip=127.0.0.1",
         f"--IdentityProvider.token={TOKEN}", "--ServerApp.root_dir=.", "--LabApp.news_url=",
         "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate", "--allow-root"], workdir, "jupyterlab")
    try:
        wait_for_http(f"http://127.0.0.1:{port}/api/status?token={TOKEN}", proc, log)
        yield f"http://127.0.0.1:{port}/lab/tree/{notebook}?token={TOKEN}", log
    finally:
        stop(proc)


@contextlib.contextmanager
def voila(workdir: Path, notebook: str):
    """Voila serving workdir/nb/notebook; yields (page url, server log)."""
    port = free_port()
    proc, log = start_server(
        [sys.executable, "-m", "voila", "--no-browser", f"--port={port}", "--Voila.ip=127.0.0.1", notebook],
        workdir, "voila")
    try:
        wait_for_http(f"tcp:{port}", proc, log, timeout=180)
        yield f"http://127.0.0.1:{port}/", log
    finally:
        stop(proc)


@pytest.fixture
def workdir(tmp_path):
    (tmp_path / "nb").mkdir()
    shutil.copy(NOTEBOOK, tmp_path / "nb" / NOTEBOOK.name)
    return tmp_path


@pytest.fixture
def browser(tmp_path):
    assert Path(CHROMIUM).exists(), "Debian's chromium is needed: apt-get install chromium (.ci/run does)"
    with sync_playwright() as p:
        context = p.chromium.launch_persistent_context(
            user_data_dir=str(tmp_path / "chromium-profile"),  # a new, empty profile
            executable_path=CHROMIUM, headless=True, args=CHROMIUM_ARGS,
            viewport={"width": 1500, "height": 1100},
        )
        try:
            yield context
        finally:
            context.close()


def read_peak(page) -> float:
    text = page.locator(".widget-html-content", has_text="pad-force peak").first.inner_text()
    match = PEAK.search(text)
    assert match, text
    return float(match.group(1))


def read_two_mass(page) -> float:
    text = page.locator(".widget-html-content", has_text="pad-force peak").first.inner_text()
    match = TWO_MASS.search(text)
    assert match, text
    return float(match.group(1))


def set_pad_stiffness(page, value: float) -> None:
    """Type a value into the pad slider's readout, as a student would."""
    slider = page.locator(".widget-slider", has_text="pad k_p").first
    readout = slider.locator(".widget-readout")
    readout.click()
    page.keyboard.press("Control+A")
    page.keyboard.type(f"{value:g}")
    page.keyboard.press("Enter")


@contextlib.contextmanager
def screenshot_on_failure(page, path: Path, log: Path):
    """On any failure, keep a screenshot and show the end of the server's log."""
    try:
        yield
    except Exception:
        page.screenshot(path=str(path))
        print(f"screenshot: {path}\n{log.read_text()[-3000:]}")
        raise


def check_explorer(page, shots: Path, prefix: str) -> None:
    page.locator(".widget-html-content", has_text="pad-force peak").first.wait_for(timeout=180_000)
    page.locator(".jupyter-matplotlib canvas").first.wait_for(timeout=60_000)
    page.wait_for_timeout(1500)
    assert "Error displaying widget" not in page.content()
    page.locator(".jupyter-matplotlib").first.scroll_into_view_if_needed()
    page.screenshot(path=str(shots / f"{prefix}_before.png"))
    before = read_peak(page)
    assert abs(before - expected_pad_peak(100.0)) < 0.5  # the notebook leaves the pad at 100 MN/m^2

    set_pad_stiffness(page, 20.0)
    target = expected_pad_peak(20.0)
    deadline = time.time() + 30
    while time.time() < deadline and abs(read_peak(page) - target) > 0.5:
        page.wait_for_timeout(250)
    assert abs(read_peak(page) - target) < 0.5, (read_peak(page), target)
    # the readout's two-mass estimate sits beside the peak (within 0.5 %)
    assert abs(read_two_mass(page) / target - 1) < 0.005, (read_two_mass(page), target)
    page.wait_for_timeout(1500)  # let ipympl repaint the canvas
    assert "Error displaying widget" not in page.content()
    page.locator(".jupyter-matplotlib").first.scroll_into_view_if_needed()
    page.screenshot(path=str(shots / f"{prefix}_after.png"))

    # and drag the slider's handle with the mouse: the peak follows the new value
    slider = page.locator(".widget-slider", has_text="pad k_p").first
    box = slider.locator(".noUi-handle").first.bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + 40, y, steps=8)
    page.mouse.up()
    deadline = time.time() + 30
    value = float(slider.locator(".widget-readout").inner_text())
    while time.time() < deadline and abs(read_peak(page) - expected_pad_peak(value)) > 0.5:
        page.wait_for_timeout(250)
        value = float(slider.locator(".widget-readout").inner_text())
    assert value > 25.0, value  # the handle moved towards stiffer pads
    assert abs(read_peak(page) - expected_pad_peak(value)) < 0.5, (value, read_peak(page))
    page.wait_for_timeout(1500)
    page.screenshot(path=str(shots / f"{prefix}_dragged.png"))


def test_explorer_in_jupyterlab(workdir, browser):
    with jupyterlab(workdir, NOTEBOOK.name) as (url, log):
        page = browser.new_page()
        page.goto(url, timeout=120_000)
        page.locator(".jp-Notebook").first.wait_for(timeout=120_000)
        # the kernel is started and connected when the status bar says so
        page.locator(".jp-StatusBar-Widget", has_text="Idle").first.wait_for(timeout=120_000)
        page.wait_for_timeout(1000)
        with screenshot_on_failure(page, workdir / "jupyterlab_failure.png", log):
            # as a student would: clear the stored outputs, then run everything
            page.locator(".lm-MenuBar-itemLabel", has_text="Edit").first.click()
            page.locator(".lm-Menu-itemLabel", has_text="Clear Outputs of All Cells").first.click()
            page.get_by_text(LAST_OUTPUT).first.wait_for(state="detached", timeout=30_000)
            page.locator(".lm-MenuBar-itemLabel", has_text="Run").first.click()
            page.locator(".lm-Menu-itemLabel", has_text="Run All Cells").first.click()
            # the last exercise's check prints this when (nearly) every cell has run
            page.get_by_text(LAST_OUTPUT).first.wait_for(state="attached", timeout=240_000)
            page.locator(".jp-Cell").nth(3).scroll_into_view_if_needed()
            check_explorer(page, workdir, "jupyterlab")
    assert (workdir / "jupyterlab_after.png").stat().st_size > 10_000


def test_explorer_in_voila(workdir, browser):
    with voila(workdir, NOTEBOOK.name) as (url, log):
        page = browser.new_page()
        page.goto(url, timeout=180_000)
        with screenshot_on_failure(page, workdir / "voila_failure.png", log):
            check_explorer(page, workdir, "voila")
    assert (workdir / "voila_after.png").stat().st_size > 10_000
