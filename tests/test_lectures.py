"""Each of 01-08 is a 90-minute lecture, its cross-checks in a companion under notebooks/checks/.

Size is counted as the course's before-stop check counts it: words of markdown prose (a formula
counts as one word), non-blank code lines, and figures (PNG or SVG outputs). Speed is measured by
``benchmarks/bench_notebooks.py``, not here.
"""

import json
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).parent.parent / "notebooks"
LECTURES = sorted(ROOT.glob("0[1-9]_*.ipynb"))
COMPANIONS = sorted((ROOT / "checks").glob("*.ipynb"))
ALL = sorted(p for p in ROOT.rglob("*.ipynb") if ".ipynb_checkpoints" not in p.parts)

MAX_WORDS, MAX_CODE_LINES, MIN_FIGURES, MAX_STEP_LINES = 2500, 250, 5, 12


def load(path):
    return json.loads(path.read_text())


def src(cell):
    return "".join(cell["source"])


def size(path):
    cells = load(path)["cells"]
    md = [src(c) for c in cells if c["cell_type"] == "markdown"]
    code = [src(c) for c in cells if c["cell_type"] == "code"]
    words = sum(len(re.sub(r"\$\$.*?\$\$|\$[^$]*\$", "X", m, flags=re.S).split()) for m in md)
    lines = sum(1 for s in code for ln in s.splitlines() if ln.strip())
    figures = sum(1 for c in cells if c["cell_type"] == "code" for o in c.get("outputs", [])
                  if {"image/png", "image/svg+xml"} & set(o.get("data", {})))
    return words, lines, figures


def companion_of(lecture):
    return ROOT / "checks" / f"{lecture.stem}_checks.ipynb"


def test_there_are_nine_lectures():
    assert [p.name[:2] for p in LECTURES] == [f"0{n}" for n in range(1, 10)]


@pytest.mark.parametrize("path", LECTURES, ids=lambda p: p.name)
def test_a_lecture_fits_90_minutes(path):
    words, lines, figures = size(path)
    assert words <= MAX_WORDS, f"{path.name}: {words} words of prose (at most {MAX_WORDS})"
    assert lines <= MAX_CODE_LINES, f"{path.name}: {lines} lines of code (at most {MAX_CODE_LINES})"
    assert figures >= MIN_FIGURES, f"{path.name}: {figures} figures (at least {MIN_FIGURES})"


@pytest.mark.parametrize("path", LECTURES, ids=lambda p: p.name)
def test_a_lecture_links_its_companion_and_the_companion_links_back(path):
    companion = companion_of(path)
    assert companion.is_file(), f"{path.name} has no companion {companion.name} in notebooks/checks/"
    lecture_md = "\n".join(src(c) for c in load(path)["cells"] if c["cell_type"] == "markdown")
    assert f"](checks/{companion.name})" in lecture_md, f"{path.name} does not link its companion"
    back = "\n".join(src(c) for c in load(companion)["cells"] if c["cell_type"] == "markdown")
    assert f"](../{path.name})" in back, f"{companion.name} does not link back to {path.name}"
    assert re.search(r"Cross-checks|cross-checks", src(load(companion)["cells"][0]))


def test_every_companion_belongs_to_a_lecture():
    names = {companion_of(p).name for p in LECTURES}
    assert {p.name for p in COMPANIONS} == names


@pytest.mark.parametrize("path", LECTURES, ids=lambda p: p.name)
def test_derivation_steps_are_short_rendered_cells_without_source_dumps(path):
    for i, cell in enumerate(load(path)["cells"]):
        if cell["cell_type"] != "code":
            continue
        s = src(cell)
        assert "getsource" not in s, f"{path.name} cell {i}: a plain-text source dump"
        rendered = any("text/latex" in o.get("data", {}) for o in cell.get("outputs", []))
        n = sum(1 for ln in s.splitlines() if ln.strip())
        if rendered:
            assert n <= MAX_STEP_LINES, f"{path.name} cell {i}: a derivation step of {n} lines"


# a number printed below 1e-12 is round-off: it differs from one CPU to another
_TINY = re.compile(r"(?<![\w.])(\d+(?:\.\d+)?)(?:[eE]([-−]\d+)|\s*(?:\\cdot|\\times|×)\s*10\^\{?([-−]\d+)\}?)")


def tiny_values(text):
    for m in _TINY.finditer(text):
        exponent = int((m.group(2) or m.group(3)).replace("−", "-"))
        value = float(m.group(1)) * 10.0 ** exponent
        if 0 < value < 1e-12:
            yield m.group(0)


def test_the_round_off_scanner_finds_round_off_and_lets_a_bound_pass():
    assert list(tiny_values("largest relative difference: 5.8e-16")) == ["5.8e-16"]
    assert list(tiny_values(r"$3.1 \cdot 10^{-17}$"))
    assert not list(tiny_values("agrees to better than 1e-12; 2.5e-05 m/N; 1e-6 m"))


@pytest.mark.parametrize("path", ALL, ids=lambda p: str(p.relative_to(ROOT)))
def test_no_output_prints_round_off(path):
    found = []
    for i, cell in enumerate(load(path)["cells"]):
        for out in cell.get("outputs", []):
            texts = [out.get("text", "")] + [out.get("data", {}).get(k, "")
                                            for k in ("text/plain", "text/latex", "text/markdown")]
            for t in texts:
                found += [f"cell {i}: {v}" for v in tiny_values("".join(t))]
    assert not found, (f"{path.name} prints values below 1e-12 (round-off; print a bound such as "
                       f"'agrees to better than 1e-12'): " + ", ".join(found))
