"""Solutions stay folded in a real browser: JupyterLab and Voila, in Debian's headless Chromium.

A student opening a full notebook sees each exercise's "Solution (click to show)" closed, with its code
hidden, and the code appears only after a click. Uses the run's shared JupyterLab, Voila and Chromium (``tests/conftest.py``).
"""

from __future__ import annotations

import shutil

import nbformat
import pytest

from railvib_lib.coursefiles import is_solution, notebooks, solution_code
from browser import screenshot_on_failure

NOTEBOOK = next(p for p in notebooks() if p.name.startswith("01_"))


@pytest.fixture
def notebook(served):
    """Lecture 01, copied into this test's served folder."""
    shutil.copy(NOTEBOOK, served / NOTEBOOK.name)
    return served / NOTEBOOK.name


def _first_solution_line():
    nb = nbformat.read(NOTEBOOK, as_version=4)
    cells = [c for c in nb.cells if is_solution(c)]
    line = next(ln.strip() for ln in solution_code(cells[0]).splitlines() if ln.strip().startswith("answer_"))
    return len(cells), line


def check_folded(page, n_solutions, line):
    summaries = page.locator("details > summary", has_text="Solution (click to show)")
    summaries.first.wait_for(timeout=180_000)
    assert summaries.count() == n_solutions
    details = page.locator("details", has=page.locator("summary", has_text="Solution (click to show)"))
    assert all(details.nth(i).get_attribute("open") is None for i in range(details.count()))
    code = details.first.locator("pre").first
    assert not code.is_visible(), "a solution's code is visible before the click"
    summaries.first.scroll_into_view_if_needed()
    summaries.first.click()
    code.wait_for(state="visible", timeout=10_000)
    assert line in code.inner_text()


def test_solutions_folded_in_jupyterlab(notebook, servers, browser, tmp_path):
    n, line = _first_solution_line()
    page = browser.new_page()
    page.goto(servers.lab_url(notebook, notebook.parent.name), timeout=120_000)
    page.locator(".jp-Notebook").first.wait_for(timeout=120_000)
    with screenshot_on_failure(page, tmp_path / "jupyterlab_solutions.png", servers.lab_log):
        check_folded(page, n, line)


def test_solutions_folded_in_voila(notebook, servers, browser, tmp_path):
    n, line = _first_solution_line()
    page = browser.new_page()
    page.goto(servers.voila_url(notebook), timeout=180_000)
    with screenshot_on_failure(page, tmp_path / "voila_solutions.png", servers.voila_log):
        check_folded(page, n, line)
