"""The teaching notebooks follow the course's rules (their outputs are checked by nbval)."""

import json
import re
from pathlib import Path

import pytest

NOTEBOOKS = sorted((Path(__file__).parent.parent / "notebooks").glob("[0-9][0-9]_*.ipynb"))


def load(path):
    return json.loads(path.read_text())


def test_there_are_numbered_notebooks_and_an_index():
    names = [p.name for p in NOTEBOOKS]
    assert "00_index.ipynb" in names
    assert len(names) >= 4


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_executed_top_to_bottom_without_trailing_semicolons(path):
    n = 0
    for cell in load(path)["cells"]:
        src = "".join(cell["source"])
        if cell["cell_type"] != "code" or not src.strip():
            continue
        n += 1
        assert cell["execution_count"] == n, f"code cell {n} of {path.name} is not executed in order"
        assert not any(o.get("output_type") == "error" for o in cell["outputs"])
        lines = [ln for ln in src.rstrip().splitlines() if ln.strip() and not ln.strip().startswith("#")]
        assert not lines or not lines[-1].rstrip().endswith(";"), f"trailing ';' in {path.name}"
        if "NBVAL_IGNORE_OUTPUT" in src:
            assert re.search(r"widget|Explorer|time", src), "NBVAL_IGNORE_OUTPUT only on widget or timing cells"


@pytest.mark.parametrize("path", [p for p in NOTEBOOKS if p.name != "00_index.ipynb"], ids=lambda p: p.name)
def test_teaching_structure(path):
    cells = load(path)["cells"]
    text = "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "markdown")
    first, last = "".join(cells[0]["source"]), "".join(cells[-1]["source"])
    assert "Learning objectives" in first
    assert "What we've learned" in last
    assert re.search(r"\]\(\d\d_\w+\.ipynb\)", first) and re.search(r"\]\(\d\d_\w+\.ipynb\)", last)
    exercises = re.findall(r"\*\*(?:Exercise|Question) \d", text)
    solutions = [c for c in cells if c["metadata"].get("jupyter", {}).get("source_hidden")]
    checks = [c for c in cells if c["cell_type"] == "code" and "check_answer(answer_" in "".join(c["source"])]
    assert len(exercises) >= 2
    assert len(solutions) >= len(exercises)
    assert len(checks) >= 2 * len(exercises)  # a checking cell and a solution that checks again
    assert "Eq. (" in text or "Fig. " in text
