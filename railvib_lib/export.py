"""The course as HTML that works offline: ``python -m railvib_lib.export --out DIR [--student]``.

Each notebook is converted with nbconvert's HTML exporter (the ``lab`` template). A solution is
a markdown cell holding a ``<details>`` element, so in the HTML it stays folded until the reader
clicks "Solution (click to show)", as it does in JupyterLab, Voila and on GitHub.

``--student`` writes the student's pages instead: the solution cells and the lecturer's cells
(tags ``solution``, ``lecturer``) are removed before conversion
(:func:`railvib_lib.student.student_notebook`), so no solution text is in the page at all.

The pages need no network. The maths is typeset by a local MathJax 2.7 copied into
``DIR/mathjax/`` and loaded with a relative URL (``mathjax/MathJax.js``, ``../mathjax/...`` from
``DIR/checks/``), so the folder works when moved, zipped or opened from a USB stick. That MathJax
comes from the PyPI package ``jupyter-server-mathjax`` (pinned in ``requirements.txt``; its
files are in ``jupyter_server_mathjax/static/``). MathJax is (c) The MathJax Consortium, under
the Apache License 2.0; its LICENSE file is copied with it. Only what the pages load is copied
(:data:`MATHJAX_FILES`, about 2 MB of the package's 12 MB): MathJax.js, the combined
configuration ``TeX-AMS-MML_HTMLorMML-full`` with ``Safe``, the TeX input with its extensions, the
HTML-CSS output with its STIX-Web fonts; not the SVG output, the translations or the
accessibility extension. The template's other CDN scripts are dropped: require.js (no output of
the course uses it) and mermaid (the course has no mermaid diagrams).
"""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import nbformat

from .coursefiles import NOTEBOOK_DIR, command_line, notebooks

__all__ = ["export_html", "static", "mathjax_source", "MATHJAX_FILES", "MATHJAX_CONFIG"]

WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"

#: The MathJax configuration the pages load (``MathJax.js?config=...``): the one Jupyter uses
#: with this MathJax, whose output is HTML-CSS (this copy of MathJax has no CommonHTML output).
MATHJAX_CONFIG = "TeX-AMS-MML_HTMLorMML-full,Safe"
#: What of ``jupyter_server_mathjax/static`` is copied into ``DIR/mathjax`` (glob patterns).
#: Fonts, TeX extensions and HTML-CSS parts load on demand, by what a formula uses, so each of
#: those families is copied whole.
MATHJAX_FILES = (
    "LICENSE",
    "MathJax.js",
    "config/TeX-AMS-MML_HTMLorMML-full.js",
    "config/Safe.js",
    "extensions/Safe.js",  # the config's ",Safe"
    "extensions/HelpDialog.js",  # MathJax's menu: "About", "Help"
    "extensions/FontWarnings.js",
    "extensions/MatchWebFonts.js",
    "extensions/HTML-CSS/*.js",
    "extensions/TeX/*.js",
    "jax/element/mml/**/*.js",
    "jax/input/TeX/*.js",
    "jax/output/HTML-CSS/**/*.js",
    "fonts/HTML-CSS/STIX-Web/woff/*.woff",
)

# The lab template with the local MathJax and without its CDN scripts (require.js, mermaid).
# MathJax's HTML-CSS output is told to use the STIX-Web fonts, the only ones copied.
TEMPLATE = "railvib_offline.html.j2"
TEMPLATE_TEXT = r"""{%- extends 'index.html.j2' -%}
{% from 'mathjax.html.j2' import mathjax %}
{%- block html_head_js_requirejs -%}{%- endblock html_head_js_requirejs -%}
{%- block html_head_js_mermaidjs -%}{%- endblock html_head_js_mermaidjs -%}
{%- block html_head_js_mathjax -%}
<script type="text/x-mathjax-config">
MathJax.Hub.Config({
    "HTML-CSS": {availableFonts: [], preferredFont: null, webFont: "STIX-Web", imageFont: null,
                 linebreaks: {automatic: true}},
    MathMenu: {showRenderer: false, showFontMenu: false}
});
</script>
<style type="text/css">
/* the hidden MathML for screen readers would ask for TeX fonts this copy does not have */
.MJX_Assistive_MathML [mathvariant] { font-family: inherit !important; }
</style>
{{ mathjax(resources.mathjax_url) }}
{%- endblock html_head_js_mathjax -%}
"""


def mathjax_source() -> Path:
    """The folder of MathJax's files in the installed ``jupyter-server-mathjax`` package."""
    try:
        import jupyter_server_mathjax
    except ImportError as exc:  # pragma: no cover - a requirement of the course
        raise SystemExit("the offline HTML needs MathJax: python -m pip install jupyter-server-mathjax") from exc
    return Path(jupyter_server_mathjax.__file__).resolve().parent / "static"


def _preloaded(source: Path) -> set:
    """The files the combined configuration already holds (MathJax never loads them on their own)."""
    config = (source / "config" / (MATHJAX_CONFIG.split(",")[0] + ".js")).read_text(encoding="utf-8")
    block = re.search(r"MathJax\.Ajax\.Preloading\((.*?)\);", config, flags=re.S)
    return set(re.findall(r'"\[MathJax\]/([^"]+)"', block.group(1))) if block else set()


def copy_mathjax(out: Path) -> Path:
    """Copy the MathJax the pages load into ``out/mathjax``; return that folder."""
    source, target = mathjax_source(), out / "mathjax"
    preloaded = _preloaded(source)
    for pattern in MATHJAX_FILES:
        files = sorted(source.glob(pattern))
        if not files:
            raise FileNotFoundError(f"{pattern} is missing from {source}: is jupyter-server-mathjax 0.2.6 installed?")
        for path in files:
            if path.relative_to(source).as_posix() in preloaded:
                continue
            dest = target / path.relative_to(source)
            dest.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(path, dest)
    return target


def static(nb):
    """The notebook as a page without a kernel shows it: each widget replaced by its picture.

    A widget's output (the explorer) carries a plain PNG of its figure beside the widget view.
    nbconvert prefers the view, which needs a kernel or the widget manager from the network;
    without them the page shows nothing there. Here the view is dropped wherever a PNG stands
    beside it, and the widget state with it, so the page shows the picture.
    """
    nb = nbformat.from_dict(nb)
    for cell in nb.cells:
        for out in cell.get("outputs", []):
            data = out.get("data", {})
            if WIDGET_VIEW in data and "image/png" in data:
                del data[WIDGET_VIEW]
    nb.metadata.pop("widgets", None)
    return nb


def _exporter(mathjax_url: str):
    from jinja2 import DictLoader
    from nbconvert import HTMLExporter

    return HTMLExporter(template_name="lab", template_file=TEMPLATE, mathjax_url=mathjax_url,
                        extra_loaders=[DictLoader({TEMPLATE: TEMPLATE_TEXT})])


def export_html(out_dir, source_dir=None, student=False) -> list:
    """Write one HTML page per notebook into ``out_dir``, and the MathJax they use; return the pages.

    With ``student``, the pages have no solutions and no lecturer's cells.
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    copy_mathjax(out)
    source = Path(source_dir or NOTEBOOK_DIR)
    pages = [(path, out, "") for path in notebooks(source)]
    pages += [(path, out / "checks", "../") for path in sorted((source / "checks").glob("*.ipynb"))]
    exporters = {}
    written = []
    for path, folder, up in pages:  # the lectures, then their cross-checks in checks/
        if up not in exporters:
            exporters[up] = _exporter(f"{up}mathjax/MathJax.js?config={MATHJAX_CONFIG}")
        nb = nbformat.read(path, as_version=4)
        if student:
            from .student import student_notebook

            nb = student_notebook(nb)
        body, _ = exporters[up].from_notebook_node(static(nb), resources={"metadata": {"name": path.stem}})
        body = body.replace('.ipynb"', '.html"')  # links between the pages
        folder.mkdir(parents=True, exist_ok=True)
        target = folder / (path.stem + ".html")
        target.write_text(body, encoding="utf-8")
        written.append(target)
    return written


def main(argv=None) -> int:
    return command_line(argv, "export", __doc__, "folder for the HTML pages", export_html, "HTML pages",
                        flags=[("student", "the student's pages: no solutions and no lecturer's cells")])


if __name__ == "__main__":
    raise SystemExit(main())
