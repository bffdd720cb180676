"""The explorer in a real browser: JupyterLab and Voila in Debian's headless Chromium, driven by Playwright.

One JupyterLab, one Voila and one Chromium serve the whole test run (``tests/conftest.py``'s
``servers`` and ``browser`` fixtures); each test copies its notebooks into a folder of its own in
the served folder and opens them in a new browser context: notebook 05 in JupyterLab, the lecture
page (``notebooks/app/pad_stiffness_explorer.ipynb``) in Voila. Every wait is for a condition
(a readout, a frame count, a file's content, a kernel gone), never a fixed time. The explorer draws its live curves in the browser, on the canvas of an anywidget
(``.railvib-curves canvas``, ``railvib_lib/explorer/live_curves.js``). The explorer tests check
that the widgets render (and no "Error displaying widget"), type a pad stiffness of 20 MN/m^2 into
the slider's readout, check that the peak readout moves to the frequency the library computes on
a fine grid (with the two-mass estimate beside it), drag the handle, and save screenshots in the
test's temporary folder. Others check what a lecturer meets: the arrow keys' step, the readout's
width and the figure's at 1,280 px with the file browser open, saving and reopening with the
kernel shut down (the curves drawn from the saved widget state: with no kernel running, an expected
failure while JupyterLab's widget manager needs a kernel to restore saved widgets, then with a
fresh kernel that has run nothing), the lecture page's live curves drawn from the cached layer
(its time is printed; ``benchmarks/bench_browser.py`` measures it against the 5 s goal), the
canvas's dots where matplotlib would put them, and a Voila page without exercises that frees its
kernel when closed. Chromium comes from Debian (``.ci/run`` installs it); the servers and the
browser are in ``tests/browser.py``.
"""

from __future__ import annotations

import base64
import json
import re
import shutil
import time
from pathlib import Path

import numpy as np
import pytest

import railvib_lib as rv
from browser import (BLUE, CANVAS, CURVE_PIXELS, RED, first_curves_script, lab_menu, open_in_lab,
                     screenshot_on_failure)

NOTEBOOKS = Path(__file__).parent.parent / "notebooks"
NOTEBOOK = NOTEBOOKS / "05_pad_stiffness_explorer.ipynb"
APP = NOTEBOOKS / "app" / "pad_stiffness_explorer.ipynb"
PEAK = re.compile(r"pad-force peak\s*([0-9.]+)\s*Hz")
TF_PEAK = re.compile(r"T_F peak\s*([0-9.]+)\s*Hz")
TWO_MASS = re.compile(r"two-mass \(upper\) = ([0-9.]+)\s*Hz")
#: printed by the last exercise's check cell of the committed notebook (every answer is None)
LAST_OUTPUT = "Exercise 05.4: not answered yet"


def expected_pad_peak(kp_mn: float) -> float:
    """The pad-force peak of the booted-sleeper track, on a 0.005 Hz grid."""
    track = rv.Track(rv.CHN60, rv.Layer(kp_mn * 1e6, 0.25), 300.0, rv.Layer(25e6, 0.25))
    fine = np.linspace(1.0, 600.0, 119801)
    return float(fine[np.argmax(rv.pad_force_transmissibility(track, fine))])


@pytest.fixture
def served_notebooks(served):
    """Notebook 05 and the lecture page, copied into this test's served folder."""
    shutil.copy(NOTEBOOK, served / NOTEBOOK.name)
    shutil.copy(APP, served / APP.name)
    return served


KERNEL_FRAME = "() => Number(document.querySelector('.railvib-curves').dataset.kernelFrame || 0)"


def kernel_frame(page) -> int:
    """How many of the kernel's frames the canvas has drawn (0 before the first)."""
    return page.evaluate(KERNEL_FRAME)


def wait_for_kernel_frame(page, after: int = 0, timeout: float = 60.0) -> int:
    """Wait until the canvas has drawn a frame of the kernel's newer than ``after``."""
    page.wait_for_function(f"() => ({KERNEL_FRAME})() > {after}", timeout=timeout * 1000)
    return kernel_frame(page)


def geometry() -> dict:
    """The live curves' geometry (panel boxes, CSS px; log limits), as the kernel sends it."""
    from railvib_lib.explorer import Explorer

    return Explorer().view.geometry


def panel_box(panel: int = 0) -> list:
    p = geometry()["panels"][panel]
    return [p["left"], p["top"], p["right"], p["bottom"]]


def curve_pixels(page, box=None) -> list:
    """[blue, red]: the canvas's pixels of the live curves' colours (C0, C3), inside box (CSS px)."""
    return page.evaluate(CURVE_PIXELS, {"selector": CANVAS, "box": box})


def read_peak(page, pattern=PEAK) -> float:
    text = page.locator(".widget-html-content", has_text="pad-force peak").first.inner_text()
    match = pattern.search(text)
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


def check_explorer(page, shots: Path, prefix: str) -> None:
    page.locator(".widget-html-content", has_text="pad-force peak").first.wait_for(timeout=180_000)
    page.locator(CANVAS).first.wait_for(timeout=60_000)
    frame = wait_for_kernel_frame(page)
    assert "Error displaying widget" not in page.content()
    page.locator(".railvib-curves").first.scroll_into_view_if_needed()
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
    frame = wait_for_kernel_frame(page, frame)  # the canvas has drawn the kernel's answer
    assert "Error displaying widget" not in page.content()
    page.locator(".railvib-curves").first.scroll_into_view_if_needed()
    page.screenshot(path=str(shots / f"{prefix}_after.png"))

    # and drag the slider's handle with the mouse: the peak follows the new value
    slider = page.locator(".widget-slider", has_text="pad k_p").first
    slider.scroll_into_view_if_needed()  # (the figure, 420 px and its legend, may have scrolled it away)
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
    wait_for_kernel_frame(page, frame)
    page.locator(".railvib-curves").first.scroll_into_view_if_needed()
    page.screenshot(path=str(shots / f"{prefix}_dragged.png"))


def run_all_in_lab(page, url) -> None:
    """Open notebook 05, clear its stored outputs and run every cell, as a student would."""
    open_in_lab(page, url)
    lab_menu(page, "Edit", "Clear Outputs of All Cells")
    page.get_by_text(LAST_OUTPUT).first.wait_for(state="detached", timeout=30_000)
    lab_menu(page, "Run", "Run All Cells")
    # the last exercise's check prints this when (nearly) every cell has run
    page.get_by_text(LAST_OUTPUT).first.wait_for(state="attached", timeout=240_000)
    page.locator(".jp-StatusBar-Widget", has_text="Idle").first.wait_for(timeout=120_000)


READOUT_LINES = """() => {
  const html = [...document.querySelectorAll('.widget-html-content')]
    .find(e => e.textContent.includes('pad-force peak'));
  return [...html.querySelectorAll('td')].filter(td => td.textContent.trim()).map(td => {
    const r = document.createRange(); r.selectNodeContents(td);
    return [td.textContent, new Set([...r.getClientRects()].map(b => Math.round(b.top))).size];
  });
}"""

FIGURE_FITS = """() => {
  const c = document.querySelector('.railvib-curves canvas');
  const out = c.closest('.jp-OutputArea-output');
  return [c.getBoundingClientRect().right, out.getBoundingClientRect().right, c.width];
}"""


def test_explorer_in_jupyterlab(served_notebooks, servers, browser, tmp_path):
    """Run All in JupyterLab at 1,280 px with the file browser open: the explorer works, its
    readout does not wrap and its figure fits the notebook column."""
    url = servers.lab_url(served_notebooks / NOTEBOOK.name, served_notebooks.name)
    page = browser.new_page()
    with screenshot_on_failure(page, tmp_path / "jupyterlab_failure.png", servers.lab_log):
        run_all_in_lab(page, url)
        assert page.locator(".jp-FileBrowser").first.is_visible()  # JupyterLab opens with it
        page.locator(".jp-Cell").nth(3).scroll_into_view_if_needed()
        check_explorer(page, tmp_path, "jupyterlab")
        lines = page.evaluate(READOUT_LINES)
        assert len(lines) >= 8, lines
        assert all(n == 1 for _text, n in lines), lines  # every cell of the readout on one line
        canvas_right, column_right, width = page.evaluate(FIGURE_FITS)
        assert width > 500 and canvas_right <= column_right, (canvas_right, column_right)
    assert (tmp_path / "jupyterlab_after.png").stat().st_size > 10_000


def saved_explorer_model(nb: dict) -> dict:
    """The saved notebook's widget state of the explorer's live curves (the anywidget model)."""
    state = nb["metadata"]["widgets"]["application/vnd.jupyter.widget-state+json"]["state"]
    explorer_out = next(o for c in nb["cells"] if "explorer = Explorer()" in "".join(c["source"])
                        for o in c["outputs"] if "application/vnd.jupyter.widget-view+json" in o["data"])
    assert explorer_out["data"]["application/vnd.jupyter.widget-view+json"]["model_id"] in state
    curves = [m for m in state.values() if m["model_module"] == "anywidget" and "geometry" in m["state"]]
    assert len(curves) == 1, [m["model_name"] for m in state.values()]
    return curves[0]


def open_without_kernel(page, folder_url: str, name: str) -> None:
    """A new JupyterLab page on the folder (a new workspace), then the file browser's Open With >
    Notebook (no kernel)."""
    page.goto(folder_url, timeout=120_000)
    item = page.locator(".jp-DirListing-item", has_text=name).first
    item.wait_for(timeout=120_000)
    item.click(button="right")
    page.locator(".lm-Menu-itemLabel", has_text="Open With").first.click()
    page.locator(".lm-Menu-itemLabel", has_text="Notebook (no kernel)").first.click()
    page.locator(".jp-Notebook").first.wait_for(timeout=120_000)


def running_kernels(servers, notebook: Path) -> list:
    """The kernels JupyterLab runs for this notebook."""
    return [s["kernel"] for s in servers.sessions(notebook) if s.get("kernel")]


def saved_with_curves(path: Path) -> dict | None:
    """The saved notebook's explorer model once the file holds it with its ydata buffer (None
    while JupyterLab has not finished writing it)."""
    try:
        model = saved_explorer_model(json.loads(path.read_text()))
    except (ValueError, KeyError, StopIteration, AssertionError):
        return None
    return model if any(tuple(b["path"]) == ("ydata",) for b in model.get("buffers", [])) else None


#: why a notebook opened with no kernel shows "Loading widget..." (checked in jupyterlab_widgets 3.0.17)
NO_KERNEL_REASON = (
    "JupyterLab's widget manager (jupyterlab_widgets 3.0.17) restores a notebook's saved widget state only "
    "with a kernel: WidgetManager.restoreWidgets() calls _loadFromKernel(), which throws 'Kernel not set', "
    "before _loadFromNotebook(), so a notebook opened with no kernel shows 'Loading widget...' "
    "(jupyter-widgets/ipywidgets#3773, #3970)")


def wait_for_curves(page, box, timeout=30.0) -> list:
    """Scroll the explorer's canvas into view and wait until it shows the live curves, blue and
    red, inside box; returns the last [blue, red] count ([0, 0] if there is no canvas)."""
    drawn, deadline = [0, 0], time.time() + timeout
    while time.time() < deadline and min(drawn) < 300:
        canvas = page.locator(CANVAS)
        if canvas.count():
            canvas.first.scroll_into_view_if_needed()
            drawn = curve_pixels(page, box) or [0, 0]
        page.wait_for_timeout(500)
    return drawn


def test_saved_notebook_reopens_with_its_curves(served_notebooks, servers, browser, tmp_path):
    """Open (not trusted: the fallback picture), Run All, save, shut the kernel down: the saved
    widget state holds the live curves (the anywidget model, its ydata buffer). Reopened with no
    kernel running ("Open With > Notebook (no kernel)"), then with a fresh kernel that has run
    nothing, the explorer's canvas shows the curves drawn from that saved state, not "Error
    displaying widget". The first is an expected failure (xfail) while JupyterLab's widget manager
    needs a kernel to restore saved widgets: NO_KERNEL_REASON."""
    from railvib_lib.explorer import curves

    saved = served_notebooks / NOTEBOOK.name
    box = panel_box(0)
    log = servers.lab_log
    url = servers.lab_url(saved, served_notebooks.name)
    page = browser.new_page()
    with screenshot_on_failure(page, tmp_path / "reopen_failure.png", log):
        open_in_lab(page, url)
        # a fresh clone's notebook is not trusted: the explorer's output is its PNG fallback
        cell = page.locator(".jp-CodeCell", has_text="explorer = Explorer()").first
        cell.scroll_into_view_if_needed()
        assert cell.locator(".jp-OutputArea-output img").count() == 1
        assert "VBox(children" not in cell.inner_text()

        page.locator(".jp-Notebook").first.click()
        lab_menu(page, "Run", "Run All Cells")
        page.locator(CANVAS).first.wait_for(timeout=240_000)
        page.get_by_text(LAST_OUTPUT).first.wait_for(state="attached", timeout=240_000)
        page.locator(".jp-StatusBar-Widget", has_text="Idle").first.wait_for(timeout=120_000)
        wait_for_kernel_frame(page)
        before = saved.read_bytes()
        lab_menu(page, "File", "Save Notebook")
        # wait for the file's content, not its time stamp: a save is done when the file holds it
        deadline, model = time.time() + 60, None
        while time.time() < deadline and model is None:
            model = saved_with_curves(saved) if saved.read_bytes() != before else None
            if model is None:
                page.wait_for_timeout(250)
        assert model is not None, "the saved notebook holds no explorer state with its ydata"
        buffers = {tuple(b["path"]): b for b in model.get("buffers", [])}
        ydata = np.frombuffer(base64.b64decode(buffers["ydata",]["data"]), dtype=np.float32)
        # the notebook leaves the pad at 100 MN/m^2: the first curve is its pad force
        pad = curves(rv.paper_track("booted_sleeper", "rail_pad"))["pad"]
        assert ydata.size > pad.size and np.allclose(ydata[:pad.size], pad, rtol=1e-5)
        assert model["state"]["frame"]["series"][0]["name"] == "pad"
        kernels = [k["id"] for k in running_kernels(servers, saved)]
        assert len(kernels) == 1, kernels
        lab_menu(page, "Kernel", "Shut Down Kernel")
        page.locator(".jp-StatusBar-Widget", has_text="No Kernel").first.wait_for(timeout=60_000)
        page.close()
    deadline = time.time() + 30
    while time.time() < deadline and (running_kernels(servers, saved) or kernels[0] in servers.kernel_ids()):
        time.sleep(0.5)
    assert running_kernels(servers, saved) == [] and kernels[0] not in servers.kernel_ids()

    page = browser.new_page()  # reopen, and start no kernel
    with screenshot_on_failure(page, tmp_path / "reopened_no_kernel_failure.png", log):
        open_without_kernel(page, servers.lab_url(served_notebooks, served_notebooks.name + "-2"),
                            NOTEBOOK.name)
        page.locator(".jp-CodeCell", has_text="explorer = Explorer()").first.scroll_into_view_if_needed()
        without_kernel = wait_for_curves(page, box, timeout=10)
        page.screenshot(path=str(tmp_path / "reopened_no_kernel.png"))
        assert "Error displaying widget" not in page.content()
        assert page.locator(".jp-StatusBar-Widget", has_text="No Kernel").count() >= 1
        assert running_kernels(servers, saved) == []
        page.close()

    page = browser.new_page()  # reopen: JupyterLab starts a fresh kernel, which runs nothing
    with screenshot_on_failure(page, tmp_path / "reopened_failure.png", log):
        open_in_lab(page, servers.lab_url(saved, served_notebooks.name + "-3"))
        drawn = wait_for_curves(page, box)
        page.screenshot(path=str(tmp_path / "reopened.png"))
        assert "Error displaying widget" not in page.content()
        assert min(drawn) >= 300, drawn  # the live curves, blue and red, in the left panel
        # drawn from the saved state: the fresh kernel holds no explorer
        assert servers.lab_kernel_eval(saved, "'explorer' in get_ipython().user_ns") == "False"
    if min(without_kernel) < 300:
        pytest.xfail(f"{NO_KERNEL_REASON}; curve pixels with no kernel: {without_kernel}")


def test_explorer_in_voila(served_notebooks, servers, browser, tmp_path):
    page = browser.new_page()
    page.goto(servers.voila_url(served_notebooks / APP.name), timeout=180_000)
    with screenshot_on_failure(page, tmp_path / "voila_failure.png", servers.voila_log):
        check_explorer(page, tmp_path, "voila")
    assert (tmp_path / "voila_after.png").stat().st_size > 10_000


def test_arrow_keys_move_the_pad_by_a_visible_step(served_notebooks, servers, browser, tmp_path):
    """One arrow key press: about 2 % (1.5-3 %); Page Down: about 10 % (8-13 %)."""
    page = browser.new_page()
    page.goto(servers.voila_url(served_notebooks / APP.name), timeout=180_000)
    with screenshot_on_failure(page, tmp_path / "keys_failure.png", servers.voila_log):
        slider = page.locator(".widget-slider", has_text="pad k_p").first
        slider.wait_for(timeout=180_000)
        readout = slider.locator(".widget-readout").first
        handle = slider.locator(".noUi-handle").first
        state = """() => { const d = document.querySelector('.railvib-curves').dataset;
                     return [Number(d.kernelFrame || 0), Number(d.ahead || -1),
                             Number(d.predicted || 0)]; }"""
        for key, low, high in (("ArrowLeft", 1.5, 3.0), ("ArrowRight", 1.5, 3.0), ("PageDown", 8.0, 13.0)):
            # the kernel has answered the last change and sent the next values ahead
            page.wait_for_function(f"() => {{ const s = ({state})(); return s[0] > 0 && s[0] === s[1]; }}",
                                   timeout=30_000)
            frame, _ahead, predicted = page.evaluate(state)
            before = float(readout.inner_text())
            peak = read_peak(page)
            handle.focus()
            page.keyboard.press(key)
            deadline = time.time() + 30
            while time.time() < deadline and read_peak(page) == peak:
                page.wait_for_timeout(100)
            after = float(readout.inner_text())
            step = 100 * abs(after / before - 1)
            assert low <= step <= high, (key, before, after)
            # drawn from the frames sent ahead, before the kernel answered ...
            assert page.evaluate(state)[2] == predicted + 1, (key, page.evaluate(state))
            # ... and then by the kernel's own frame, with the same peak
            page.wait_for_function(f"() => ({state})()[0] > {frame}", timeout=30_000)
            assert abs(read_peak(page) - expected_pad_peak(after)) < 0.5  # the model followed


def test_voila_page_is_the_lecture_page_and_frees_its_kernel(served_notebooks, servers, browser,
                                                              tmp_path):
    """The lecture page: the explorer and its teaching text, no exercises, checks or solutions;
    closing the page shuts its kernel down (culled once idle without a connection, as
    railvib_lib/jupyter_config/voila.json sets)."""
    earlier = servers.voila_kernels()  # other tests' pages, closed and not yet culled
    page = browser.new_page()
    page.goto(servers.voila_url(served_notebooks / APP.name), timeout=180_000)
    with screenshot_on_failure(page, tmp_path / "voila_page_failure.png", servers.voila_log):
        page.locator(CANVAS).first.wait_for(timeout=180_000)
        page.locator(".widget-html-content", has_text="pad-force peak").first.wait_for(timeout=60_000)
        text = page.inner_text("body")
        assert "What to show" in text and "Move the pad stiffness" in text
        for forbidden in ("Replace None", "correct (", "not answered", "Solution", "Exercise", "answer_"):
            assert forbidden not in text, forbidden
        ours = servers.voila_kernels() - earlier
        assert len(ours) == 1, ours  # this page's kernel
        page.close(run_before_unload=True)
        deadline = time.time() + 90
        while time.time() < deadline and ours & servers.voila_kernels():
            time.sleep(1)
        assert not ours & servers.voila_kernels(), "the closed page's kernel is still running"


def test_voila_draws_the_live_curves_from_the_cached_layer(served_notebooks, servers, browser,
                                                           tmp_path):
    """With this machine's layer cache warm, the page's first drawn frame with the live curves
    (blue and red pixels in the left panel) comes after the request; its time is printed. The
    5 s goal is measured where a user waits, by ``benchmarks/bench_browser.py`` (page request ->
    live curves), not asserted here: a timed test fails on a loaded machine."""
    from railvib_lib.explorer import Explorer

    Explorer().snapshot()  # the static layer and the snapshot in this machine's cache, as after a first lecture
    box = panel_box(0)
    page = browser.new_page()
    page.add_init_script(first_curves_script(CANVAS, box))
    with screenshot_on_failure(page, tmp_path / "voila_start_failure.png", servers.voila_log):
        start = time.monotonic()
        page.goto(servers.voila_url(served_notebooks / APP.name), timeout=180_000)
        page.wait_for_function("() => window.__firstCurves !== null", timeout=120_000, polling=100)
        waited = time.monotonic() - start
        first = page.evaluate("() => window.__firstCurves") / 1000  # s since the navigation started
        page.screenshot(path=str(tmp_path / "voila_start.png"))
        print(f"live curves drawn {first:.2f} s after the request ({waited:.2f} s measured from Python)")
        assert 0 < first <= waited + 0.5, (first, waited)
        assert min(curve_pixels(page, box)) >= 200


def canvas_pixel(page, x: float, y: float) -> list:
    """The canvas's RGBA at CSS px (x, y) from its top left (times devicePixelRatio)."""
    return page.evaluate("""([selector, x, y]) => {
  const c = document.querySelector(selector), k = window.devicePixelRatio || 1;
  return [...c.getContext('2d').getImageData(Math.round(x * k), Math.round(y * k), 1, 1).data];
}""", [CANVAS, x, y])


def near(rgba, colour, tolerance=90) -> bool:
    return rgba[3] > 200 and sum(abs(a - b) for a, b in zip(rgba[:3], colour)) < tolerance


def test_canvas_draws_where_matplotlib_would(served_notebooks, servers, browser, tmp_path):
    """At 20 MN/m^2 the canvas's pad-peak dot (C0) and T_F-peak dot (C3) sit at the pixels
    matplotlib's own transforms give for the readout's peaks on the explorer's figure."""
    from railvib_lib.explorer import Explorer

    explorer = Explorer()
    fig, ax = explorer.figure, explorer.figure.axes[0]  # the left panel, Fig. 2
    g = explorer.view.geometry["panels"][0]
    track = rv.Track(rv.CHN60, rv.Layer(20e6, 0.25), 300.0, rv.Layer(25e6, 0.25))

    def pixel(x, y):
        """matplotlib's pixel of (x, y) in the left panel, CSS px from the figure's top left."""
        px, py = ax.transData.transform((x, y))
        # the geometry the browser draws with gives the same pixel
        gx = g["left"] + (g["right"] - g["left"]) * np.log10(x / g["xlim"][0]) / np.log10(g["xlim"][1] / g["xlim"][0])
        gy = g["bottom"] - (g["bottom"] - g["top"]) * np.log10(y / g["ylim"][0]) / np.log10(g["ylim"][1] / g["ylim"][0])
        assert abs(gx - px) < 0.5 and abs(gy - (fig.bbox.height - py)) < 0.5, ((gx, gy), (px, py))
        return px, fig.bbox.height - py

    page = browser.new_page()
    page.goto(servers.voila_url(served_notebooks / APP.name), timeout=180_000)
    with screenshot_on_failure(page, tmp_path / "where_failure.png", servers.voila_log):
        page.locator(CANVAS).first.wait_for(timeout=180_000)
        page.locator(".widget-html-content", has_text="pad-force peak").first.wait_for(timeout=60_000)
        frame = wait_for_kernel_frame(page)
        set_pad_stiffness(page, 20.0)
        target = expected_pad_peak(20.0)
        deadline = time.time() + 30
        while time.time() < deadline and abs(read_peak(page) - target) > 0.5:
            page.wait_for_timeout(250)
        wait_for_kernel_frame(page, frame)  # the canvas has drawn the kernel's answer
        page.locator(".railvib-curves").first.scroll_into_view_if_needed()
        page.screenshot(path=str(tmp_path / "where.png"))
        pad_peak, tf_peak = read_peak(page), read_peak(page, TF_PEAK)
        for peak, values, colour in ((pad_peak, rv.pad_force_transmissibility, BLUE),
                                     (tf_peak, rv.force_transmissibility, RED)):
            x, y = pixel(peak, float(values(track, peak)))
            # the dot's centre, and 3 px below it (inside the dot of radius 4.9 px, under the curve)
            for dy in (0.0, 3.0):
                rgba = canvas_pixel(page, x, y + dy)
                print(f"peak {peak} Hz: canvas pixel ({x:.1f}, {y + dy:.1f}) = {rgba}")
                assert near(rgba, colour), (peak, x, y + dy, rgba, colour)
