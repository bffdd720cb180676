"""The teaching notebooks follow the course's rules (their outputs are checked by nbval)."""

import json
import re
from pathlib import Path

import pytest

from railvib_lib.coursefiles import SOLUTION_OPEN, check_key, is_answer, is_check, is_solution, solution_code
from railvib_lib.exercises import EXERCISES, answer_key

NOTEBOOKS = sorted((Path(__file__).parent.parent / "notebooks").glob("[0-9][0-9]_*.ipynb"))
TEACHING = [p for p in NOTEBOOKS if p.name != "00_index.ipynb"]
# the lectures' companions (cross-checks) and the lecture page follow the same rules of form
EVERY = NOTEBOOKS + sorted((Path(__file__).parent.parent / "notebooks").glob("*/*.ipynb"))
STATEMENT = re.compile(r"\*\*Exercise (\d\d)\.(\d+) \((warm-up|core|stretch), "
                       r"(numeric|symbolic|derivation|design)\)\.\*\*")


def load(path):
    return json.loads(path.read_text())


def src(cell):
    return "".join(cell["source"])


def test_there_are_numbered_notebooks_and_an_index():
    names = [p.name for p in NOTEBOOKS]
    assert "00_index.ipynb" in names
    assert len(names) >= 4


@pytest.mark.parametrize("path", EVERY, ids=lambda p: p.name)
def test_executed_top_to_bottom_without_trailing_semicolons(path):
    n = 0
    for cell in load(path)["cells"]:
        s = src(cell)
        if cell["cell_type"] != "code" or not s.strip():
            continue
        n += 1
        assert cell["execution_count"] == n, f"code cell {n} of {path.name} is not executed in order"
        assert not any(o.get("output_type") == "error" for o in cell["outputs"])
        lines = [ln for ln in s.rstrip().splitlines() if ln.strip() and not ln.strip().startswith("#")]
        assert not lines or not lines[-1].rstrip().endswith(";"), f"trailing ';' in {path.name}"
        if "NBVAL_IGNORE_OUTPUT" in s:
            assert re.search(r"widget|Explorer|time", s), "NBVAL_IGNORE_OUTPUT only on widget or timing cells"


@pytest.mark.parametrize("path", EVERY, ids=lambda p: p.name)
def test_code_lines_fit_a_projector(path):
    for i, cell in enumerate(load(path)["cells"]):
        if cell["cell_type"] == "code" or is_solution(cell):
            code = src(cell) if cell["cell_type"] == "code" else solution_code(cell)
            for line in code.splitlines():
                assert len(line) <= 100, f"{path.name} cell {i}: {len(line)} characters: {line[:60]}..."


@pytest.mark.parametrize("path", TEACHING, ids=lambda p: p.name)
def test_teaching_structure(path):
    cells = load(path)["cells"]
    text = "\n".join(src(c) for c in cells if c["cell_type"] == "markdown")
    first, last = src(cells[0]), src(cells[-1])
    assert "Learning objectives" in first
    for heading in ("What it takes", "Why it matters", "A 90-minute lecture"):
        assert heading in first, f"{path.name}: the first cell has no '{heading}'"
    assert "What we've learned" in last
    assert re.search(r"\]\(\d\d_\w+\.ipynb\)", first) and re.search(r"\]\(\d\d_\w+\.ipynb\)", last)
    assert "Eq. (" in text or "Fig. " in text


@pytest.mark.parametrize("path", TEACHING, ids=lambda p: p.name)
def test_exercises_are_graded_checked_out_of_view_and_folded(path):
    cells = load(path)["cells"]
    nn = path.name[:2]
    statements = [(i, m) for i, c in enumerate(cells) if c["cell_type"] == "markdown"
                  for m in STATEMENT.finditer(src(c))]
    keys = [f"{m.group(1)}.{m.group(2)}" for _, m in statements]
    assert len(keys) >= 4, f"{path.name}: {len(keys)} exercises"
    assert all(k.startswith(nn + ".") for k in keys)
    registered = sorted(k for k in EXERCISES if k.startswith(nn + "."))
    assert sorted(keys) == registered, f"{path.name}: statements {keys}, registry {registered}"
    for (_, m), key in zip(statements, keys):
        ex = EXERCISES[key]
        assert (m.group(3), m.group(4)) == (ex.level, ex.kind), f"{key}: label differs from the registry"
    checks = [(i, c) for i, c in enumerate(cells) if is_check(c)]
    assert sorted(check_key(c) for _, c in checks) == sorted(keys)
    for i, cell in checks:
        key = check_key(cell)
        number = key.split(".")[1]
        assert re.fullmatch(rf'_ = check\("{key}", answer_{number}\)\s*', src(cell)), \
            f"{path.name} cell {i}: a check cell is just check(key, answer); no expected value in view"
        assert is_answer(cells[i - 1]) and re.match(rf"answer_{number} = None\b", src(cells[i - 1])), \
            f"{path.name}: the cell before check {key} is its answer cell, answer_{number} = None"
    solutions = [c for c in cells if is_solution(c)]
    assert len(solutions) == len(keys)
    for cell in solutions:
        s = src(cell)
        assert cell["cell_type"] == "markdown" and s.startswith(SOLUTION_OPEN) and s.rstrip().endswith("</details>")
        assert solution_code(cell).strip()
    # placed where the concept is taught, not all at the end
    first_exercise = statements[0][0]
    assert first_exercise < 0.6 * len(cells), f"{path.name}: the first exercise is at cell {first_exercise}"


def _printed_numbers(cell):
    text = ""
    for out in cell.get("outputs", []):
        text += "".join(out.get("text", ""))
        for key in ("text/plain", "text/latex", "text/html"):
            text += "".join(out.get("data", {}).get(key, ""))
    for m in re.finditer(r"(?<![\w.])[-+]?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?", text):
        yield float(m.group(0))


@pytest.mark.parametrize("path", TEACHING, ids=lambda p: p.name)
def test_no_numeric_answer_is_printed_above_its_question(path):
    import numpy as np

    cells = load(path)["cells"]
    for i, cell in enumerate(cells):
        if cell["cell_type"] != "markdown":
            continue
        for m in STATEMENT.finditer(src(cell)):
            ex = EXERCISES[f"{m.group(1)}.{m.group(2)}"]
            if ex.kind != "numeric":
                continue
            value = np.ravel(np.asarray(answer_key.expected(ex.key), dtype=complex))
            if value.size != 1 or value[0].imag or value[0] == 0:
                continue
            target = abs(value[0].real)
            for j in range(i):
                for x in _printed_numbers(cells[j]):
                    # printed to 3 significant figures or better
                    assert abs(abs(x) - target) > 5e-4 * target, \
                        f"{path.name}: the answer to {ex.key} ({target:.4g}) is printed in cell {j}, above it"
