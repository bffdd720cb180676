"""The course's HTML export: solutions folded, maths typeset with no network, and a student option.

The course is exported once for the module (the lecturer's pages and, with ``--student``, the
student's, side by side). The Chromium test opens pages from ``file://`` in Debian's headless
Chromium (``tests/browser.py``) with every request that is not a file aborted.
"""

import html
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path
from urllib.parse import unquote, urlsplit

import nbformat
import pytest

from railvib_lib.coursefiles import SOLUTION_OPEN, is_solution, notebooks, solution_code, tags

HIDDEN = {"solution", "lecturer"}  # the tags of the cells a student's page must not have
SHOTS = Path(tempfile.gettempdir())


def _plain(fragment: str) -> str:
    return html.unescape(re.sub(r"<[^>]+>", "", fragment))


def _text(page: str) -> str:
    """A page's text: no scripts, no styles, no tags; whitespace collapsed."""
    page = re.sub(r"<(script|style)\b.*?</\1>", " ", page, flags=re.S | re.I)
    return " ".join(_plain(page).split())


def _companions():
    return sorted((notebooks()[0].parent / "checks").glob("*.ipynb"))


def _pages(folder: Path):
    """(notebook, its page) for every lecture and companion."""
    return [(p, folder / (p.stem + ".html")) for p in notebooks()] + \
           [(p, folder / "checks" / (p.stem + ".html")) for p in _companions()]


@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    """The lecturer's and the student's export of the course, made at the same time.

    A failed export fails only the tests that use its pages (``exported.lecturer``, ``.student``).
    """
    base = tmp_path_factory.mktemp("html")
    runs = {"lecturer": [], "student": ["--student"]}
    procs = {name: subprocess.Popen([sys.executable, "-m", "railvib_lib.export", "--out", str(base / name), *flags],
                                    stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
             for name, flags in runs.items()}
    done = {name: (proc.communicate(timeout=900), proc.returncode) for name, proc in procs.items()}

    class Exports:
        def __getattr__(self, name):
            (out, err), status = done[name]
            assert status == 0 and "HTML pages" in out, f"export {runs[name]}: {err[-3000:]}"
            return base / name

    return Exports()


def test_export_folds_solutions(exported):
    n_solutions = 0
    for path in notebooks():
        page = (exported.lecturer / (path.stem + ".html")).read_text(encoding="utf-8")
        nb = nbformat.read(path, as_version=4)
        solutions = [c for c in nb.cells if is_solution(c)]
        n_solutions += len(solutions)
        folded = re.findall(r"<details>.*?</details>", page, flags=re.S)
        assert len([f for f in folded if "Solution (click to show)" in f]) == len(solutions), path.name
        outside = _plain(re.sub(r"<details>.*?</details>", "", page, flags=re.S))
        inside = _plain("".join(folded))
        for cell in solutions:
            assert "".join(cell.source).startswith(SOLUTION_OPEN)
            for line in solution_code(cell).splitlines():
                line = line.strip()
                if len(line) > 12 and not line.startswith("#"):
                    assert line in inside, (path.name, line)
                if re.match(r"answer_\d+\s*=", line):
                    assert line not in outside, f"{path.name}: solution line shown unfolded: {line}"
    assert n_solutions >= 28


def test_export_has_a_page_for_every_companion_with_its_link_back(exported):
    companions = _companions()
    assert len(companions) == 9
    for path in companions:
        page = (exported.lecturer / "checks" / (path.stem + ".html")).read_text(encoding="utf-8")
        lecture = path.stem.removesuffix("_checks")
        assert f'href="../{lecture}.html"' in page, path.name
        assert (exported.lecturer / f"{lecture}.html").read_text(encoding="utf-8").count(
            f'href="checks/{path.stem}.html"'), lecture


def test_a_widget_is_shown_as_its_picture_on_a_page_without_a_kernel(exported):
    """The explorer's output holds a widget view and a PNG: the page shows the PNG."""
    path = next(p for p in notebooks() if p.name.startswith("05_"))
    nb = nbformat.read(path, as_version=4)
    both = [o for c in nb.cells for o in c.get("outputs", [])
            if {"application/vnd.jupyter.widget-view+json", "image/png"} <= set(o.get("data", {}))]
    assert both, "notebook 05 no longer has the explorer's widget output with its PNG"
    page = (exported.lecturer / (path.stem + ".html")).read_text(encoding="utf-8")
    assert "application/vnd.jupyter.widget-view+json" not in page
    for out in both:
        assert out["data"]["image/png"].strip()[:200].replace("\n", "") in page.replace("\n", "")


# --- offline: no CDN, the MathJax the pages name is in the folder ---------------------------------

SCRIPT_SRC = re.compile(r"<script\b[^>]*\bsrc\s*=\s*[\"']([^\"']*)[\"']", re.I)
LINK_HREF = re.compile(r"<link\b[^>]*\bhref\s*=\s*[\"']([^\"']*)[\"']", re.I)
IMPORTS = re.compile(r"""\bimport\s*\(\s*["']([^"']+)["']|@import\s+(?:url\()?["']?([^"')\s;]+)""")


def test_pages_load_nothing_from_the_network_and_their_mathjax_is_in_the_folder(exported):
    """Every script a page loads is a relative path to a file in the folder: no CDN, no absolute
    path (the folder can move). Each page loads MathJax, its configuration files are there, and the
    copy is small (a few MB, not the package's 12 MB)."""
    for folder in (exported.lecturer, exported.student):
        for nb_path, page_path in _pages(folder):
            page = page_path.read_text(encoding="utf-8")
            for cdn in ("cdnjs.cloudflare.com", "unpkg.com", "cdn.jsdelivr.net"):
                assert cdn not in page, (page_path.name, cdn)
            sources = SCRIPT_SRC.findall(page)
            loaded = sources + LINK_HREF.findall(page) + [a or b for a, b in IMPORTS.findall(page)]
            for url in loaded:
                parts = urlsplit(url)
                assert not parts.scheme and not parts.netloc, (page_path.name, url)
                assert not parts.path.startswith("/"), (page_path.name, url)  # relative: the folder can move
            mathjax = [u for u in sources if urlsplit(u).path.endswith("MathJax.js")]
            assert len(mathjax) == 1, (page_path.name, sources)
            for url in sources:
                assert (page_path.parent / unquote(urlsplit(url).path)).resolve().is_file(), (page_path.name, url)
            config = dict(p.split("=", 1) for p in urlsplit(mathjax[0]).query.split("&") if "=" in p)["config"]
            root = (page_path.parent / urlsplit(mathjax[0]).path).resolve().parent
            for name in config.split(","):
                assert (root / "config" / f"{name}.js").is_file(), (page_path.name, name)
        mathjax_dir = folder / "mathjax"
        size = sum(f.stat().st_size for f in mathjax_dir.rglob("*") if f.is_file())
        assert 300_000 < size < 4_000_000, size
        assert "Apache License" in (mathjax_dir / "LICENSE").read_text()


# --- offline: the maths typeset in Chromium with no network ----------------------------------------

RAW_TEX = re.compile(r"\$\s*\\|\\(frac|sqrt|omega|pi|mathrm|left|right|begin|partial|cdot|text|quad)\b")
WAIT_FOR_MATHJAX = "() => new Promise(done => MathJax.Hub.Queue(() => done(true)))"
TYPESET = """() => ({
  math: document.querySelectorAll('span.MathJax').length,
  errors: document.querySelectorAll('.MathJax_Error, merror').length,
  font: MathJax.OutputJax['HTML-CSS'].fontInUse,
  imageFonts: !!MathJax.OutputJax['HTML-CSS'].imgFonts,
  text: [...document.querySelectorAll('.jp-MarkdownCell')].map(c => c.innerText).join('\\n'),
})"""


def _open_offline(context, page_path: Path, failed: list, network: list):
    page = context.new_page()
    page.on("requestfailed", lambda r: failed.append((r.url, r.failure)) if r.url.startswith("file:") else None)
    page.goto(page_path.as_uri(), timeout=120_000)
    page.wait_for_function("window.MathJax && MathJax.isReady === true", timeout=60_000)
    page.evaluate(WAIT_FOR_MATHJAX)
    return page, page.evaluate(TYPESET)


@pytest.fixture
def offline_browser(chromium_session):
    """A new context of the run's Chromium that can open files and nothing else: every other
    request is aborted (and listed)."""
    from browser import new_context

    network = []

    def only_files(route):
        if route.request.url.startswith(("file:", "data:", "about:")):
            route.continue_()
        else:
            network.append(route.request.url)
            route.abort()

    context = new_context(chromium_session)
    context.route("**/*", only_files)
    yield context, network
    context.close()


def test_maths_is_typeset_offline_in_chromium(exported, offline_browser, tmp_path):
    """The export, moved to another folder (as onto a USB stick), opened from file:// with the
    network blocked. Every lecturer's page (a student's page is a subset of its cells; lecture
    01's is opened too) shows its maths typeset with MathJax's web fonts, no MathJax error and no
    raw TeX in its text; MathJax finds every file it loads in the copy. Lecture 01 has more than
    10 formulas, and a solution opened by the reader is typeset too. Screenshots of lecture 01
    and its companion in checks/ go to the temporary folder."""
    context, network = offline_browser
    stick = tmp_path / "usb stick" / "railvib html"
    shutil.copytree(exported.lecturer, stick)
    shutil.copytree(exported.student, stick.parent / "student html")
    shots = {next(p for p in notebooks() if p.name.startswith("01_")).stem + ".html": "railvib_html_offline_01.png",
             next(p for p in _companions() if p.name.startswith("01_")).stem + ".html":
                 "railvib_html_offline_checks_01.png"}
    pages = [page_path for _nb, page_path in _pages(stick)]
    pages.append(stick.parent / "student html" / next(iter(shots)))
    failed = []
    for page_path in pages:
        page, got = _open_offline(context, page_path, failed, network)
        assert got["errors"] == 0, page_path
        assert got["font"] == "STIX-Web" and not got["imageFonts"], (page_path, got["font"])
        raw = RAW_TEX.search(got["text"])
        assert not raw, (page_path, got["text"][max(0, raw.start() - 80):raw.end() + 80])
        if page_path.name in shots:
            assert got["math"] > (10 if page_path.parent != stick / "checks" else 0), (page_path, got["math"])
            page.screenshot(path=str(SHOTS / shots[page_path.name]))
            details = page.locator("details", has_text="Solution (click to show)")
            if page_path.parent == stick and details.count():  # a solution opened by the reader
                details.first.locator("summary").click()
                page.evaluate("() => new Promise(done => MathJax.Hub.Queue(['Rerender', MathJax.Hub], done))")
                opened = details.first.inner_text()
                assert "Solution" in opened and not RAW_TEX.search(opened), opened[:400]
        page.close()
    assert not network, f"the pages asked the network for {network}"
    assert not failed, f"files the pages needed and the folder lacks: {failed}"


# --- the student's pages -------------------------------------------------------------------------------

FOLDED = "<summary>Solution (click to show)</summary>"  # (the index's prose may name the button)
SPLIT = re.compile(r"\]\([^)]*\)|[*`\[\]<>|#]")


def _fragments(cell) -> set:
    """Pieces of a cell's text (source and text outputs), 20 characters or more, whitespace collapsed."""
    text = "".join(cell.source) if isinstance(cell.source, list) else cell.source
    for out in cell.get("outputs", []):
        text += "\n" + "".join(out.get("text", "")) + "\n" + "".join(out.get("data", {}).get("text/plain", ""))
    pieces = set()
    for line in text.splitlines():
        for piece in SPLIT.split(line):
            piece = " ".join(piece.split()).strip(" -:;,.")
            if len(piece) >= 20:
                pieces.add(piece)
    return pieces


def test_student_pages_have_no_solutions(exported):
    """--student: no cell tagged solution or lecturer, no folded "Solution (click to show)" and none of
    those cells' text (that the lecturer's page shows) on any page; the lecturer's pages still
    have every solution folded; the other cells are all there."""
    n_hidden = n_checked = 0
    for nb_path, student_path in _pages(exported.student):
        lecturer_path = exported.lecturer / student_path.relative_to(exported.student)
        nb = nbformat.read(nb_path, as_version=4)
        hidden = [c for c in nb.cells if HIDDEN & set(tags(c))]
        kept = [c for c in nb.cells if not HIDDEN & set(tags(c))]
        student_html = student_path.read_text(encoding="utf-8")
        lecturer_html = lecturer_path.read_text(encoding="utf-8")
        assert FOLDED not in student_html, student_path.name
        assert "celltag_solution" not in student_html and "celltag_lecturer" not in student_html
        assert lecturer_html.count(FOLDED) == sum(map(is_solution, nb.cells)), lecturer_path
        assert len(re.findall(r'<div class="jp-Cell ', student_html)) == len(kept), student_path.name
        n_hidden += len(hidden)
        student_text, lecturer_text = _text(student_html), _text(lecturer_html)
        elsewhere = " ".join(" ".join(_fragments(c)) for c in kept)
        for cell in hidden:
            for piece in _fragments(cell):
                if piece in lecturer_text and piece not in elsewhere:
                    n_checked += 1
                    assert piece not in student_text, f"{student_path.name} shows solution text: {piece}"
    assert n_hidden >= 28
    assert n_checked >= n_hidden, (n_checked, n_hidden)  # the comparison found the solutions' text
