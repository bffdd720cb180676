"""Servers and a browser for the tests and benchmarks that run the explorer in Chromium.

JupyterLab or Voila on a free localhost port, serving a temporary folder, and Debian's headless
Chromium driven by Playwright (``.ci/run`` installs ``chromium`` with apt-get). Used by
``tests/test_browser*.py`` and ``benchmarks/bench_browser.py``; not a test module itself.
"""

from __future__ import annotations

import contextlib
import json
import os
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

CHROMIUM = "/usr/bin/chromium"
#: The new explorer's canvas (railvib_lib/explorer/live_curves.js) and the old ipympl one (commit 9014ab5).
CANVAS = ".railvib-curves canvas"
OLD_CANVAS = ".jupyter-matplotlib-canvas-div canvas"
#: matplotlib's C0 and C3, the live curves' colours
BLUE, RED = (0x1F, 0x77, 0xB4), (0xD6, 0x27, 0x28)
#: JavaScript: ``(args) => [blue, red]``, the opaque pixels within 60 (sum of |channel
#: differences|) of C0 and of C3 on the canvas ``args.selector``, inside ``args.box`` (CSS px:
#: left, top, right, bottom; times devicePixelRatio) or on the whole canvas; null if no canvas.
CURVE_PIXELS = """(args) => {
  const c = document.querySelector(args.selector);
  if (!c || !c.width || !c.height) return null;
  const k = window.devicePixelRatio || 1, b = args.box;
  const x0 = b ? Math.max(0, Math.floor(b[0] * k)) : 0, y0 = b ? Math.max(0, Math.floor(b[1] * k)) : 0;
  const x1 = b ? Math.min(c.width, Math.ceil(b[2] * k)) : c.width;
  const y1 = b ? Math.min(c.height, Math.ceil(b[3] * k)) : c.height;
  const d = c.getContext('2d').getImageData(x0, y0, x1 - x0, y1 - y0).data;
  let blue = 0, red = 0;
  for (let i = 0; i < d.length; i += 4) {
    if (d[i + 3] < 200) continue;
    const r = d[i], g = d[i + 1], bl = d[i + 2];
    if (Math.abs(r - 31) + Math.abs(g - 119) + Math.abs(bl - 180) < 60) blue++;
    else if (Math.abs(r - 214) + Math.abs(g - 39) + Math.abs(bl - 40) < 60) red++;
  }
  return [blue, red];
}"""


def first_curves_script(selector: str, box=None, least: int = 200) -> str:
    """An init script (``page.add_init_script``): ``window.__firstCurves`` becomes the time, in ms
    since the navigation started, of the first animation frame on which the canvas ``selector``
    has at least ``least`` pixels of C0 blue and ``least`` of C3 red (inside ``box``, as
    :data:`CURVE_PIXELS`); null until then."""
    return """(() => {
  const count = %s;
  const args = %s;
  window.__firstCurves = null;
  const frame = () => {
    const n = count(args);
    if (n && n[0] >= %d && n[1] >= %d) { window.__firstCurves = performance.now(); return; }
    requestAnimationFrame(frame);
  };
  requestAnimationFrame(frame);
})();""" % (CURVE_PIXELS, json.dumps({"selector": selector, "box": box}), least, least)
CHROMIUM_ARGS = [
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
]
TOKEN = "railvib-test-token"
REPO = Path(__file__).resolve().parent.parent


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


def start_server(cmd, workdir: Path, name: str, render_all_cells: bool = True, env=None):
    """Start a server in workdir/nb with its own, empty JupyterLab settings and runtime folders.

    ``render_all_cells``: JupyterLab 4 leaves cells far off screen out of the page (its default
    "windowing"); tests that look for text anywhere in a notebook turn that off. ``env``: extra
    environment variables for the server and its kernels (a value None removes the variable).
    """
    extra = dict(env or {})
    env = {k: v for k, v in os.environ.items() if k not in extra or extra[k] is not None}
    env.update({k: v for k, v in extra.items() if v is not None})
    settings = workdir / "lab-settings"
    (settings / "@jupyterlab" / "apputils-extension").mkdir(parents=True, exist_ok=True)
    (settings / "@jupyterlab" / "notebook-extension").mkdir(parents=True, exist_ok=True)
    if render_all_cells:
        (settings / "@jupyterlab" / "notebook-extension" / "tracker.jupyterlab-settings").write_text(
            json.dumps({"windowingMode": "none"}))
    # no news or update checks: this machine has no internet
    (settings / "@jupyterlab" / "apputils-extension" / "notification.jupyterlab-settings").write_text(
        json.dumps({"fetchNews": "false", "checkForUpdates": False}))
    # a new user data folder too: its notebook-signature database decides which notebooks are trusted
    env.update(JUPYTERLAB_SETTINGS_DIR=str(settings), JUPYTERLAB_WORKSPACES_DIR=str(workdir / "workspaces"),
               JUPYTER_RUNTIME_DIR=str(workdir / "runtime"), JUPYTER_DATA_DIR=str(workdir / "data"))
    log = workdir / f"{name}.log"
    proc = subprocess.Popen(cmd, cwd=workdir / "nb", env=env, stdout=log.open("w"), stderr=subprocess.STDOUT)
    return proc, log


def stop(proc: subprocess.Popen) -> None:
    proc.terminate()
    try:
        proc.wait(timeout=20)
    except subprocess.TimeoutExpired:
        proc.kill()


@contextlib.contextmanager
def jupyterlab(workdir: Path, notebook: str, render_all_cells: bool = True, env=None,
               with_process: bool = False):
    """JupyterLab serving workdir/nb; yields (page url of the notebook, server log), and the
    server's process too with ``with_process``. ``env`` as :func:`start_server`."""
    port = free_port()
    proc, log = start_server(
        [sys.executable, "-m", "jupyter", "lab", "--no-browser", f"--port={port}", "--ServerApp.ip=127.0.0.1",
         f"--IdentityProvider.token={TOKEN}", "--ServerApp.root_dir=.", "--LabApp.news_url=",
         "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate", "--allow-root"], workdir, "jupyterlab",
        render_all_cells, env)
    try:
        wait_for_http(f"http://127.0.0.1:{port}/api/status?token={TOKEN}", proc, log)
        url = f"http://127.0.0.1:{port}/lab/tree/{notebook}?token={TOKEN}"
        yield (url, log, proc) if with_process else (url, log)
    finally:
        stop(proc)


@contextlib.contextmanager
def voila(workdir: Path, notebook: str, args=(), env=None):
    """Voila serving workdir/nb/notebook (any extra command-line args); yields (page url, server log, process).

    ``env`` as :func:`start_server`."""
    port = free_port()
    proc, log = start_server(
        [sys.executable, "-m", "voila", "--no-browser", f"--port={port}", "--Voila.ip=127.0.0.1", *args, notebook],
        workdir, "voila", env=env)
    try:
        wait_for_http(f"tcp:{port}", proc, log, timeout=180)
        yield f"http://127.0.0.1:{port}/", log, proc
    finally:
        stop(proc)


@contextlib.contextmanager
def chromium(profile: Path, width: int = 1280, height: int = 1000):
    """Debian's headless Chromium with a new, empty profile; yields a Playwright browser context."""
    from playwright.sync_api import sync_playwright

    assert Path(CHROMIUM).exists(), "Debian's chromium is needed: apt-get install chromium (.ci/run does)"
    with sync_playwright() as p:
        context = p.chromium.launch_persistent_context(
            user_data_dir=str(profile), executable_path=CHROMIUM, headless=True, args=CHROMIUM_ARGS,
            viewport={"width": width, "height": height},
        )
        try:
            yield context
        finally:
            context.close()


@contextlib.contextmanager
def screenshot_on_failure(page, path: Path, log: Path):
    """On any failure, keep a screenshot and show the end of the server's log."""
    try:
        yield
    except Exception:
        page.screenshot(path=str(path))
        print(f"screenshot: {path}\n{log.read_text()[-3000:]}")
        raise


def lab_menu(page, menu: str, item: str) -> None:
    """Click JupyterLab's menu bar entry, then the item."""
    page.locator(".lm-MenuBar-itemLabel", has_text=menu).first.click()
    page.locator(".lm-Menu-itemLabel", has_text=item).first.click()


def open_in_lab(page, url: str) -> None:
    """Open a notebook page in JupyterLab and wait until its kernel is idle."""
    page.goto(url, timeout=120_000)
    page.locator(".jp-Notebook").first.wait_for(timeout=120_000)
    page.locator(".jp-StatusBar-Widget", has_text="Idle").first.wait_for(timeout=120_000)
    page.locator(".jp-Notebook .jp-Cell").first.wait_for(timeout=60_000)


def kernel_processes(server: subprocess.Popen) -> list:
    """The ipykernel processes a server started (its children running ipykernel_launcher)."""
    import psutil

    try:
        children = psutil.Process(server.pid).children(recursive=True)
    except psutil.NoSuchProcess:
        return []
    out = []
    for c in children:
        try:
            if any("ipykernel" in part for part in c.cmdline()):
                out.append(c)
        except psutil.Error:
            pass
    return out


def kernel_eval(server: subprocess.Popen, expression: str, timeout: float = 60.0) -> str:
    """Evaluate an expression in the kernel a server started (its only one) and return its repr.

    A second client on the kernel's connection file (the ``-f`` argument of its command line),
    as ``jupyter console --existing`` would be: the page's own outputs are not touched.
    """
    kernels = kernel_processes(server)
    assert len(kernels) == 1, f"{len(kernels)} kernels running"
    cmd = kernels[0].cmdline()
    return _evaluate(cmd[cmd.index("-f") + 1], expression, timeout)


# --- one JupyterLab, one Voila and one Chromium for the whole test run --------------------------

class SharedServers:
    """JupyterLab and Voila (directory mode) serving one folder, ``root/nb``; each test works in
    its own subfolder of it (:meth:`folder`). Started together (their starts overlap) and stopped
    at the end of the run: ``tests/conftest.py``'s ``servers`` fixture."""

    def __init__(self, root: Path):
        self.root = root
        (root / "nb").mkdir(parents=True, exist_ok=True)
        lab_port, voila_port = free_port(), free_port()
        self.lab, self.lab_log = start_server(
            [sys.executable, "-m", "jupyter", "lab", "--no-browser", f"--port={lab_port}",
             "--ServerApp.ip=127.0.0.1", f"--IdentityProvider.token={TOKEN}", "--ServerApp.root_dir=.",
             "--LabApp.news_url=", "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate",
             "--allow-root"], root, "jupyterlab")
        self.voila, self.voila_log = start_server(
            [sys.executable, "-m", "voila", "--no-browser", f"--port={voila_port}", "--Voila.ip=127.0.0.1"],
            root, "voila")
        self.lab_base = f"http://127.0.0.1:{lab_port}"
        self.voila_base = f"http://127.0.0.1:{voila_port}"
        try:
            wait_for_http(f"{self.lab_base}/api/status?token={TOKEN}", self.lab, self.lab_log)
            wait_for_http(f"tcp:{voila_port}", self.voila, self.voila_log, timeout=180)
        except Exception:
            self.close()
            raise

    def close(self) -> None:
        stop(self.lab)
        stop(self.voila)

    def folder(self, name: str) -> Path:
        """A new, empty subfolder of the served folder, for one test."""
        path = self.root / "nb" / name
        path.mkdir()
        return path

    def relative(self, path: Path) -> str:
        return path.resolve().relative_to((self.root / "nb").resolve()).as_posix()

    def lab_url(self, path: Path, workspace: str) -> str:
        """JupyterLab's page for a notebook (or a folder) in a workspace of its own, so that no
        earlier test's open notebooks are restored."""
        return f"{self.lab_base}/lab/workspaces/{workspace}/tree/{self.relative(path)}?reset&token={TOKEN}"

    def voila_url(self, path: Path) -> str:
        return f"{self.voila_base}/voila/render/{self.relative(path)}"

    def sessions(self, path: Path) -> list:
        """JupyterLab's sessions (notebooks with a kernel) under path."""
        with urllib.request.urlopen(f"{self.lab_base}/api/sessions?token={TOKEN}", timeout=10) as r:
            sessions = json.loads(r.read())
        prefix = self.relative(path)
        return [s for s in sessions if s["path"] == prefix or s["path"].startswith(prefix + "/")]

    def kernel_ids(self) -> list:
        """The ids of every kernel JupyterLab runs."""
        with urllib.request.urlopen(f"{self.lab_base}/api/kernels?token={TOKEN}", timeout=10) as r:
            return [k["id"] for k in json.loads(r.read())]

    def shut_down(self, path: Path) -> None:
        """Shut down JupyterLab's kernels of the notebooks under path."""
        for s in self.sessions(path):
            request = urllib.request.Request(f"{self.lab_base}/api/sessions/{s['id']}?token={TOKEN}",
                                             method="DELETE")
            with contextlib.suppress(OSError):
                urllib.request.urlopen(request, timeout=30).close()

    def lab_kernel_eval(self, notebook: Path, expression: str, timeout: float = 60.0) -> str:
        """Evaluate an expression in the kernel of the notebook's JupyterLab session; its repr."""
        (session,) = [s for s in self.sessions(notebook) if s["path"] == self.relative(notebook)]
        connection = self.root / "runtime" / f"kernel-{session['kernel']['id']}.json"
        return _evaluate(connection, expression, timeout)

    def voila_kernels(self) -> set:
        """The pids of the kernels Voila is running."""
        return {p.pid for p in kernel_processes(self.voila)}


def _evaluate(connection_file, expression: str, timeout: float) -> str:
    from jupyter_client import BlockingKernelClient

    client = BlockingKernelClient(connection_file=str(connection_file))
    client.load_connection_file()
    client.start_channels()
    try:
        client.wait_for_ready(timeout=timeout)
        reply = client.execute_interactive("", silent=True, user_expressions={"out": expression},
                                           timeout=timeout)
        out = reply["content"]["user_expressions"]["out"]
        assert out["status"] == "ok", out
        return out["data"]["text/plain"]
    finally:
        client.stop_channels()


@contextlib.contextmanager
def chromium_browser():
    """Debian's headless Chromium; yields a Playwright Browser. Each test opens its own context
    (:func:`new_context`): a fresh profile's cookies, storage and routes."""
    from playwright.sync_api import sync_playwright

    assert Path(CHROMIUM).exists(), "Debian's chromium is needed: apt-get install chromium (.ci/run does)"
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=CHROMIUM_ARGS)
        try:
            yield browser
        finally:
            browser.close()


def new_context(browser, width: int = 1280, height: int = 1000):
    return browser.new_context(viewport={"width": width, "height": height})
