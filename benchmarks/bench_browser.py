"""Benchmark of the explorer where the lecturer waits: in the browser, old (ipympl) and new, in one run.

Serves the explorer in Voila (the lecture page) and in JupyterLab (notebook 05, Run All, the
JupyterLab defaults), in Debian's headless Chromium driven by Playwright, twice each: the OLD
explorer of commit 9014ab5 (``railvib_lib/explorer.py``, ipympl: the kernel renders the figure
and sends PNG frames) and the NEW one of the working tree (``railvib_lib/explorer/``, an
anywidget: the kernel sends the curves as arrays and the browser draws them on a canvas). The old
path is commit 9014ab5's ``railvib_lib/`` and ``notebooks/``, exported with ``git archive`` into
a temporary folder that goes first on the servers' ``PYTHONPATH`` (ahead of the installed
package); each kernel is asked, at the end, which ``railvib_lib`` it imported (the old explorer
is a module file ``explorer.py``, the new one a package), and a wrong one stops the run.

Method, the same for both: the page's pad-stiffness slider handle gets key presses
(ArrowLeft), each after the page has settled (no websocket traffic for 0.3 s). Inside the page a
keydown listener stamps each press and a ``requestAnimationFrame`` loop compares a cheap checksum
of the explorer's canvas (every 7th pixel; ``.jupyter-matplotlib-canvas-div canvas`` for the old
path, ``.railvib-curves canvas`` for the new) with the one before the press: the latency is the
time to the first animation frame whose pixels differ. The readout's latency (its text changed)
is measured the same way. Playwright counts the bytes that went over the page's websockets (both
directions) per key press. For the new path the canvas's own draw time (``dataset.drawMs``) is
printed too, and how many presses it drew from the frames the kernel had sent ahead (the pad
slider's next values, ``LiveCurves.show_ahead``: the browser draws them the moment the slider gets
there, then the kernel's own frame follows with the same numbers); the rest wait for the kernel. In Voila it also times the page request to the live curves drawn: an init script's
``requestAnimationFrame`` loop finds the first frame on which the canvas shows the live curves
(at least 200 pixels of C0 blue and 200 of C3 red: for the new path inside the left panel, so the
static layer's legend does not count; for the old path anywhere, since ipympl's first picture is
the whole figure), in ms since the navigation started. The new path's static layer comes from
this machine's cache, which the benchmark warms first (an ``Explorer()`` and its snapshot in this
process), as any lecture after the first on a machine finds it.

Old and new run under the same load: for each front end both servers run at once and both pages
are open; the Voila pages are loaded one after the other (old, then new), then the key presses
alternate between the two pages in blocks of 5 (old, new, old, ...; the page in use is brought to
the front). The machine's load average is printed with the results.

Prints, for each of the four, the median and the 90th percentile of both latencies, the median
websocket bytes per update and (Voila) the time to the live curves; then, per front end, the
ratios new/old of the medians and the 90th percentiles. The goal (issue 22): key press ->
changed pixels <= 35 ms median and <= 70 ms 90th percentile with the new drawing, in both front
ends, at 2,000 frequencies with both panels; the page shows its live curves <= 5 s after the
request.

Run:  python benchmarks/bench_browser.py [--presses 30] [--only voila|lab] [--path old|new|both]
                                         [--shots DIR]
"""

from __future__ import annotations

import argparse
import ast
import os
import shutil
import subprocess
import sys
import tempfile
import time
from contextlib import ExitStack
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))
from browser import (CANVAS, OLD_CANVAS, REPO, chromium, first_curves_script, jupyterlab,  # noqa: E402
                     kernel_eval, lab_menu, open_in_lab, voila)

OLD_COMMIT = "9014ab5"
LAB_NOTEBOOK = Path("notebooks") / "05_pad_stiffness_explorer.ipynb"
VOILA_NOTEBOOK = Path("notebooks") / "app" / "pad_stiffness_explorer.ipynb"
BLOCK = 5  # key presses per turn when old and new alternate

PROBE = r"""
(selector) => {
  const state = {results: [], busy: false};
  window.__railvib = state;
  const canvas = () => document.querySelector(selector);
  const checksum = () => {
    const c = canvas();
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let s = 0;
    for (let i = 0; i < d.length; i += 28) s = (Math.imul(s, 31) + d[i] + 3 * d[i + 1] + 7 * d[i + 2]) | 0;
    return s;
  };
  const readout = () => {
    const r = [...document.querySelectorAll('.widget-html-content')]
      .find(e => e.textContent.includes('pad-force peak'));
    return r ? r.textContent : '';
  };
  const drawMs = () => {
    const el = canvas().closest('.railvib-curves');
    return el && el.dataset.drawMs ? parseFloat(el.dataset.drawMs) : null;
  };
  const predicted = () => {  // presses drawn from the frames sent ahead (new path only)
    const el = canvas().closest('.railvib-curves');
    return el ? Number(el.dataset.predicted || 0) : 0;
  };
  document.addEventListener('keydown', (ev) => {
    if (!['ArrowLeft', 'ArrowRight', 'PageUp', 'PageDown'].includes(ev.key)) return;
    const t0 = performance.now();
    const pixels0 = checksum(), text0 = readout();
    const predicted0 = predicted();
    const rec = {pixels: null, readout: null, draw: null, ahead: null};
    state.busy = true;
    const frame = () => {
      const dt = performance.now() - t0;
      if (rec.pixels === null && checksum() !== pixels0) {
        rec.pixels = dt; rec.draw = drawMs(); rec.ahead = predicted() > predicted0 ? 1 : 0;
      }
      if (rec.readout === null && readout() !== text0) rec.readout = dt;
      if ((rec.pixels === null || rec.readout === null) && dt < 5000) requestAnimationFrame(frame);
      else { state.results.push(rec); state.busy = false; }
    };
    requestAnimationFrame(frame);
  }, true);
}
"""

class Bytes:
    """Counts websocket payload bytes (both directions) and the time of the last frame."""

    def __init__(self, page):
        self.total, self.last = 0, time.monotonic()
        page.on("websocket", self._attach)

    def _attach(self, ws):
        ws.on("framereceived", self._count)
        ws.on("framesent", self._count)

    def _count(self, payload):
        self.total += len(payload.encode() if isinstance(payload, str) else payload)
        self.last = time.monotonic()


class Run:
    """One explorer (old or new) in one front end: its page, its probe and its measurements."""

    def __init__(self, name: str, path: str, page, counter: Bytes, server):
        self.name, self.path, self.page, self.counter, self.server = name, path, page, counter, server
        self.selector = OLD_CANVAS if path == "old" else CANVAS
        self.sizes, self.values, self.first_curves = [], [], None

    def arm(self) -> None:
        """Install the probe and wait until the slider shows its value."""
        page = self.page
        page.evaluate(PROBE, self.selector)
        slider = page.locator(".widget-slider", has_text="pad k_p").first
        slider.scroll_into_view_if_needed()
        self.handle = slider.locator(".noUi-handle").first
        self.readout = slider.locator(".widget-readout").first
        deadline = time.monotonic() + 60
        while not self.readout.inner_text().strip() and time.monotonic() < deadline:
            page.wait_for_timeout(100)  # the cell has only just been drawn (JupyterLab's windowing)
        page.wait_for_timeout(1000)
        self.values.append(float(self.readout.inner_text()))

    def press(self, presses: int, key: str = "ArrowLeft") -> None:
        """Send key presses to the pad slider's handle, each after the page has settled."""
        page = self.page
        page.bring_to_front()
        for _ in range(presses):
            self.handle.focus()
            before = self.counter.total
            page.keyboard.press(key)
            page.wait_for_function("() => !window.__railvib.busy", timeout=10_000)
            while time.monotonic() - self.counter.last < 0.3:  # settled: no websocket traffic for 0.3 s
                page.wait_for_timeout(50)
            self.sizes.append(self.counter.total - before)
            self.values.append(float(self.readout.inner_text()))

    def results(self) -> dict:
        results = self.page.evaluate("() => window.__railvib.results")

        def column(key):
            return np.array([r[key] if r[key] is not None else np.nan for r in results], dtype=float)

        return {"pixels": column("pixels"), "readout": column("readout"), "draw": column("draw"),
                "ahead": column("ahead"),
                "sizes": np.array(self.sizes, dtype=float), "values": np.array(self.values)}

    def check_library(self, old_source: Path | None) -> str:
        """Which railvib_lib the kernel imported; stops the run if it is the wrong one."""
        where = ast.literal_eval(kernel_eval(
            self.server, "[__import__('railvib_lib').__file__, __import__('railvib_lib.explorer').explorer.__file__]"))
        lib, explorer = (Path(p) for p in where)
        if self.path == "old":
            ok = lib.is_relative_to(old_source) and explorer.name == "explorer.py"
        else:
            ok = lib.is_relative_to(REPO) and explorer.name == "__init__.py" and explorer.parent.name == "explorer"
        if not ok:
            raise SystemExit(f"{self.name}: the kernel imported {explorer}, not the {self.path} explorer")
        return str(explorer)


def stats(a) -> tuple:
    a = np.asarray(a, dtype=float)
    a = a[np.isfinite(a)]
    return (float(np.median(a)), float(np.percentile(a, 90))) if len(a) else (np.nan, np.nan)


def report(run: Run, r: dict, where: str) -> None:
    def fmt(a):
        m, p = stats(a)
        return f"median {m:6.1f} ms, 90th percentile {p:6.1f} ms" if np.isfinite(m) else "-"

    pixels, values, sizes = r["pixels"], r["values"], r["sizes"]
    missed = int(np.sum(~np.isfinite(pixels)))
    steps = 100 * (values[1:] / values[:-1] - 1)
    print(f"{run.name}: {len(pixels)} key presses, pad {values[0]:.1f} -> {values[-1]:.1f} MN/m² "
          f"(median step {np.median(steps):+.2f} %)")
    print(f"  kernel's explorer: {where}")
    print(f"  key press -> changed figure pixels: {fmt(pixels)}"
          + (f" ({missed} presses changed no pixels in 5 s)" if missed else ""))
    print(f"  key press -> changed readout:       {fmt(r['readout'])}")
    if np.isfinite(r["draw"]).any():
        print(f"  the canvas's own draw (drawMs):     {fmt(r['draw'])}")
        ahead = r["ahead"][np.isfinite(r["ahead"])]
        print(f"  drawn from the frames sent ahead:   {int(ahead.sum())} of {len(pixels)} presses")
    print(f"  websocket bytes per update: median {np.median(sizes):,.0f} "
          f"(min {sizes.min():,.0f}, max {sizes.max():,.0f})")
    if run.first_curves is not None:
        seconds = run.first_curves / 1000
        print(f"  page request -> live curves drawn: {seconds:.2f} s (goal <= 5 s: "
              f"{'met' if seconds <= 5.0 else 'MISSED'})")


def ratios(front: str, old: dict, new: dict, old_run: Run, new_run: Run) -> None:
    print(f"{front}, new/old:")
    for key, label in (("pixels", "key press -> changed pixels"), ("readout", "key press -> changed readout")):
        (mo, po), (mn, pn) = stats(old[key]), stats(new[key])
        print(f"  {label:30s} median {mn:6.1f} / {mo:6.1f} ms = {mn / mo:5.2f}, "
              f"90th percentile {pn:6.1f} / {po:6.1f} ms = {pn / po:5.2f}")
    bo, bn = np.median(old["sizes"]), np.median(new["sizes"])
    print(f"  {'websocket bytes per update':30s} median {bn:,.0f} / {bo:,.0f} = {bn / bo:5.2f}")
    if old_run.first_curves and new_run.first_curves:
        print(f"  {'page request -> live curves':30s} {new_run.first_curves / 1000:.2f} / "
              f"{old_run.first_curves / 1000:.2f} s = {new_run.first_curves / old_run.first_curves:5.2f}")


def export_old(dest: Path) -> Path:
    """Commit 9014ab5's railvib_lib/ and notebooks/ in dest (git archive | tar -x)."""
    dest.mkdir(parents=True)
    archive = subprocess.run(["git", "-C", str(REPO), "archive", OLD_COMMIT, "railvib_lib", "notebooks"],
                             check=True, capture_output=True).stdout
    subprocess.run(["tar", "-x", "-C", str(dest)], input=archive, check=True)
    assert (dest / "railvib_lib" / "explorer.py").is_file()
    return dest


def warm_layer_cache() -> None:
    """The new explorer's static layer and snapshot in this machine's cache, as a lecture after the first finds them."""
    from railvib_lib.explorer import Explorer

    Explorer().snapshot()


def left_panel() -> list:
    """The new explorer's left panel box, CSS px (left, top, right, bottom)."""
    from railvib_lib.explorer import Explorer

    p = Explorer().view.geometry["panels"][0]
    return [p["left"], p["top"], p["right"], p["bottom"]]


def sources(paths, old_source: Path | None):
    """(path, source folder, environment) for each path: the old one first on PYTHONPATH."""
    for path in paths:
        if path == "old":
            yield path, old_source, {"PYTHONPATH": str(old_source)}
        else:
            yield path, REPO, {"PYTHONPATH": None}


def run_voila(tmp: Path, context, paths, old_source, presses: int, shots, box) -> list:
    runs = []
    with ExitStack() as stack:
        for path, src, env in sources(paths, old_source):
            work = tmp / f"voila-{path}"
            (work / "nb").mkdir(parents=True)
            shutil.copy(src / VOILA_NOTEBOOK, work / "nb" / VOILA_NOTEBOOK.name)
            url, _log, proc = stack.enter_context(voila(work, VOILA_NOTEBOOK.name, env=env))
            runs.append((path, url, proc))
        out = []
        for path, url, proc in runs:  # the page loads one after the other
            page = context.new_page()
            counter = Bytes(page)
            page.add_init_script(first_curves_script(OLD_CANVAS, None) if path == "old"
                                 else first_curves_script(CANVAS, box))
            page.goto(url, timeout=180_000)
            page.wait_for_function("() => window.__firstCurves !== null", timeout=180_000, polling=200)
            run = Run(f"Voila, {path}", path, page, counter, proc)
            run.first_curves = page.evaluate("() => window.__firstCurves")
            page.wait_for_timeout(2000)
            run.arm()
            out.append(run)
        return measure(out, presses, shots, "voila", old_source)


def run_lab(tmp: Path, context, paths, old_source, presses: int, shots) -> list:
    with ExitStack() as stack:
        out = []
        for path, src, env in sources(paths, old_source):
            work = tmp / f"lab-{path}"
            (work / "nb").mkdir(parents=True)
            shutil.copy(src / LAB_NOTEBOOK, work / "nb" / LAB_NOTEBOOK.name)
            url, _log, proc = stack.enter_context(
                jupyterlab(work, LAB_NOTEBOOK.name, render_all_cells=False, env=env, with_process=True))
            page = context.new_page()
            counter = Bytes(page)
            open_in_lab(page, url)
            lab_menu(page, "Run", "Run All Cells")
            selector = OLD_CANVAS if path == "old" else CANVAS
            page.locator(selector).first.wait_for(timeout=240_000)
            page.locator(".jp-StatusBar-Widget", has_text="Idle").first.wait_for(timeout=240_000)
            page.wait_for_timeout(3000)
            run = Run(f"JupyterLab, {path}", path, page, counter, proc)
            run.arm()
            out.append(run)
        return measure(out, presses, shots, "jupyterlab", old_source)


def measure(runs: list, presses: int, shots, front: str, old_source) -> list:
    """Key presses in blocks of BLOCK, alternating between the runs; then their results."""
    done = 0
    while done < presses:
        n = min(BLOCK, presses - done)
        for run in runs:
            run.press(n)
        done += n
    out = []
    for run in runs:
        if shots:
            run.page.bring_to_front()
            run.page.locator(run.selector).first.scroll_into_view_if_needed()
            run.page.screenshot(path=str(Path(shots) / f"bench_{front}_{run.path}.png"))
        out.append((run, run.results(), run.check_library(old_source)))
        run.page.close()
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--presses", type=int, default=30)
    ap.add_argument("--only", choices=("voila", "lab"))
    ap.add_argument("--path", choices=("old", "new", "both"), default="both")
    ap.add_argument("--shots", help="save a screenshot of each page here")
    args = ap.parse_args()
    if args.shots:
        Path(args.shots).mkdir(parents=True, exist_ok=True)
    paths = ("old", "new") if args.path == "both" else (args.path,)
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        old_source = export_old(tmp / "old") if "old" in paths else None
        box = None
        if "new" in paths:
            warm_layer_cache()
            box = left_panel()
        print(f"load average at the start: {', '.join(f'{x:.2f}' for x in os.getloadavg())} "
              f"({os.cpu_count()} cores)", flush=True)
        with chromium(tmp / "profile") as context:
            for front, label in (("voila", "Voila"), ("lab", "JupyterLab")):
                if args.only not in (None, front):
                    continue
                if front == "voila":
                    results = run_voila(tmp, context, paths, old_source, args.presses, args.shots, box)
                else:
                    results = run_lab(tmp, context, paths, old_source, args.presses, args.shots)
                for run, r, where in results:
                    report(run, r, where)
                if len(results) == 2:
                    (old_run, old, _), (new_run, new, _) = results
                    ratios(label, old, new, old_run, new_run)
                print(f"  load average now: {', '.join(f'{x:.2f}' for x in os.getloadavg())}", flush=True)


if __name__ == "__main__":
    main()
