"""Lecture 05 (the pad-stiffness explorer): the fixes of its cold read.

Each solution states what it prints (a ``text`` fence after its code; that running it prints
exactly that is checked in tests/test_student_edition.py, where the solutions run); the denominator of Eq. (12) is shown as det(K - omega^2 M), with its sign;
the lecture prints the reduction over the paper's band, not only at 100 Hz; frequencies to 0.1 Hz.
"""

import json
import re
from pathlib import Path

import nbformat
import pytest

from railvib_lib.coursefiles import is_solution, solution_code

ROOT = Path(__file__).parent.parent / "notebooks"
LECTURE = ROOT / "05_pad_stiffness_explorer.ipynb"
COMPANION = ROOT / "checks" / "05_pad_stiffness_explorer_checks.ipynb"
TEXT_FENCE = re.compile(r"```text\n(.*?)```", re.S)


def _outputs(path):
    for cell in json.loads(path.read_text())["cells"]:
        for out in cell.get("outputs", []):
            yield "".join(out.get("text", "")) + "".join(
                "".join(out.get("data", {}).get(k, "")) for k in ("text/plain", "text/markdown",
                                                                  "text/latex"))


def stated_outputs(nb):
    """{exercise number: the text its solution says it prints}."""
    stated = {}
    for cell in nb.cells:
        if is_solution(cell):
            number = re.search(r"\banswer_(\d+)\s*=", solution_code(cell)).group(1)
            fences = TEXT_FENCE.findall(cell.source)
            assert len(fences) == 1, f"solution {number} states no output (a ```text fence)"
            stated[number] = fences[0].strip()
    return stated


# Every solution prints what it says: checked where the solutions run, once per lecture, in
# tests/test_student_edition.py (test_student_notebook_runs_unanswered_then_with_its_solutions).


def test_the_denominator_of_eq12_is_det_with_its_sign():
    latex = [t for t in _outputs(LECTURE) if "12, denominator" in t]
    assert latex and all(r"\det" in t and r"\Delta" not in t for t in latex)
    assert all(re.search(r"=\s*k_\{b\} k_\{p\}", t) for t in latex), latex


def test_the_reduction_is_printed_over_the_band_not_only_at_100_hz():
    text = "\n".join(_outputs(LECTURE))
    assert re.search(r"most: \d+\.\d dB less at \d+\.\d Hz; at 80, 100 and 180 Hz", text)
    assert "low peak 30.9 Hz" in text  # the damper test: without it the low peak rises


@pytest.mark.parametrize("path", [LECTURE, COMPANION], ids=lambda p: p.name)
def test_frequencies_are_printed_to_a_tenth_of_a_hertz(path):
    false_precision = [m.group(0) for text in _outputs(path)
                       for m in re.finditer(r"(?<![\d.])[1-9]\d*\.\d{2,}\s*Hz", text)]
    assert not false_precision, f"{path.name} prints {false_precision}"


def test_solutions_state_no_false_precision():
    nb = nbformat.read(LECTURE, as_version=4)
    for text in stated_outputs(nb).values():
        assert not re.search(r"\d\.\d{2,}\s*(Hz|MN/m²)", text), text


# ---------------------------------------------------------------- issue 21 / issue 24 item 2
def test_05_3_judges_the_pad_resonance_for_every_mass(capsys):
    """check("05.3", 10.0) said "correct, peak at 150.00 Hz": the edge of a 150-300 Hz window.

    The check now finds the upper mode's interior peak on a wide grid (about 596 Hz at 10 kg/m),
    so the verdict is monotonic in the mass: wrong below a threshold, right above it.
    """
    import numpy as np

    from railvib_lib.exercises import check

    assert check("05.3", 10.0) is False
    assert "595.8 Hz" in capsys.readouterr().out
    verdicts = [check("05.3", m) for m in np.geomspace(1.0, 1500.0, 30)]
    assert verdicts == sorted(verdicts) and verdicts[-1] and not verdicts[0]


def test_the_student_edition_shows_no_pad_window_of_05_4():
    """The lecture printed the whole passing window of 05.4 (21.47-27.16 MN/m²) after the question."""
    from railvib_lib.student import student_notebook

    for path in (LECTURE, COMPANION):
        nb = student_notebook(nbformat.read(path, as_version=4))
        text = "\n".join(c.source for c in nb.cells) + "\n".join(
            "".join(o.get("text", "")) + "".join(o.get("data", {}).get("text/plain", ""))
            for c in nb.cells if c.cell_type == "code" for o in c.outputs)
        assert not re.search(r"(?<![\d.])(21\.[45]|27\.[12])\d*\s*MN/m²", text), path.name
        assert "window_figure" not in text
