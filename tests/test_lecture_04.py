"""Lecture 04 (wheel/rail interaction) and its figures module, railvib_lib.lectures.nb04.

The cold read's items: the worked solutions of 04.4 and 04.5 show the numbers they print, the
receptance-sum figure says which wheel it draws, the sleeper-spacing test prints widths (not a bare
True), and frequencies are printed to 0.1 Hz.
"""

import contextlib
import io
import json
import re
from dataclasses import replace
from pathlib import Path

import matplotlib
import numpy as np
import pytest
import sympy as sp

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import nbformat  # noqa: E402

import railvib_lib as rv  # noqa: E402
from railvib_lib.coursefiles import is_solution, solution_code  # noqa: E402
from railvib_lib.lectures import nb04  # noqa: E402

ROOT = Path(__file__).parent.parent / "notebooks"
LECTURE = ROOT / "04_wheel_rail_interaction.ipynb"
COMPANION = ROOT / "checks" / "04_wheel_rail_interaction_checks.ipynb"


def _solutions():
    cells = nbformat.read(LECTURE, 4).cells
    return {re.search(r"\banswer_(\d)\s*=", solution_code(c)).group(1): c for c in cells
            if is_solution(c)}


def _outputs(path):
    for cell in json.loads(path.read_text())["cells"]:
        for out in cell.get("outputs", []):
            yield "".join(out.get("text", "")) + "".join(
                "".join(out.get("data", {}).get(k, "")) for k in ("text/plain", "text/markdown"))


@pytest.mark.parametrize("number", ["4", "5"])
def test_worked_solution_shows_what_its_code_prints(number):
    """The solution's "It prints:" block is exactly the output of its code (run here)."""
    cell = _solutions()[number]
    shown = re.search(r"It prints:\s*```text\n(.*?)\n```", cell.source, flags=re.S)
    assert shown, f"solution 04.{number} shows no printed output"
    namespace = {"np": np, "sp": sp, "rv": rv, "replace": replace, "nb04": nb04}
    buffer = io.StringIO()
    with contextlib.redirect_stdout(buffer):
        exec(solution_code(cell), namespace)
    assert buffer.getvalue().rstrip("\n") == shown.group(1)


def test_solution_04_5_prints_the_window_and_the_super_elastic_verdict():
    text = _solutions()["5"].source
    assert "k_p = 23.5 MN/m²" in text and "k_p = 30.5 MN/m²" in text
    assert re.search(r"k_p = 20\.0 MN/m²: max \|F\| =\s+9\d\.\d N .* deflection 1\.80 mm", text)


def test_receptance_sum_legend_names_the_wheel():
    tracks = [rv.paper_track("booted_sleeper", fa) for fa in rv.FASTENERS]
    fig = nb04.receptance_sum_figure(tracks, rv.PAPER_WHEEL, f=np.geomspace(5, 600, 50))
    labels = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    plt.close(fig)
    assert any(lab.startswith("wheel") and "reading B" in lab for lab in labels)


def test_the_spacing_test_prints_widths_and_the_bragg_wavelength():
    text = "\n".join(_outputs(LECTURE))
    assert "of the pole: True" not in text
    widths = re.findall(r"lambda < 2d = 1\.2 m within ([0-9.]+) Hz", text)
    assert len(widths) == 4 and max(map(float, widths)) < 1.0


@pytest.mark.parametrize("path", [LECTURE, COMPANION], ids=lambda p: p.name)
def test_frequencies_are_printed_to_a_tenth_of_a_hertz(path):
    false_precision = [m.group(0) for text in _outputs(path)
                       for m in re.finditer(r"(?<![\d.])[1-9]\d*\.\d{2,}\s*Hz", text)]
    assert not false_precision, f"{path.name} prints {false_precision}"


# --------------------------------------------------------------------------- issue 21

def test_the_library_hands_over_no_answer_to_exercise_04_3(capsys):
    """04.3 used to ask for alpha^w, which derivation.wheel_receptance() returns with no argument
    (and the lecture displays after the exercise). It now asks for X_B/f_w, which neither gives."""
    from railvib_lib import derivation
    from railvib_lib.exercises import check
    from railvib_lib.exercises.answer_key import solution

    assert check("04.3", solution("04.3")) is True
    assert check("04.3", derivation.wheel_receptance()) is False
    assert "X_B/f_w" in capsys.readouterr().out   # the mistake is named


def test_every_written_exercise_has_its_prompt_and_a_model_answer():
    from railvib_lib.coursefiles import is_written, written_answer, written_key
    from railvib_lib.exercises import EXERCISES

    cells = nbformat.read(LECTURE, 4).cells
    prompts = [written_key(c) for c in cells if is_written(c)]
    assert prompts == ["04.3", "04.4", "04.5"] == [k for k in sorted(EXERCISES)
                                                   if k.startswith("04.") and EXERCISES[k].written]
    answers = [written_answer(c) for c in cells if is_solution(c)]
    assert [bool(a) for a in answers] == [False, False, True, True, True]


# --------------------------------------------------------------------------- issue 21, round 2

def test_no_helper_of_04_returns_the_04_4_or_04_1_answer():
    """_nb04._eq17_variant(rv.PAPER_WHEEL) returned 04.4's 278 N; _mass_receptance(700, 2 pi 100)
    04.1's."""
    from railvib_lib.exercises import _core, _nb04

    assert not hasattr(_nb04, "_eq17_variant") and not hasattr(_nb04, "_mass_receptance")
    for slip in ("sign", "no contact", "moduli"):
        ok, message = _core.exercise("04.4").judge(_nb04._slipped_eq17(slip))
        assert not ok and message, slip


def test_04_3_names_a_wrong_sign():
    from railvib_lib.exercises import _core
    from railvib_lib.exercises.answer_key import expected

    ok, message = _core.exercise("04.3").judge(-expected("04.3"))
    assert not ok and "sign" in message


@pytest.mark.parametrize("kp", [23e6, "just below the window", 31e6, 100e6])
def test_04_5_a_failed_design_never_prints_a_passing_number(kp):
    """23 MN/m² was rejected with "1.70 mm (limit 1.7 mm)", which reads as a pass."""
    from railvib_lib.exercises import _core

    judge = _core.exercise("04.5").judge
    if isinstance(kp, str):  # bisect the softest passing k_p, then step just below it
        lo, hi = 20e6, 27e6
        for _ in range(40):
            mid = 0.5 * (lo + hi)
            lo, hi = (lo, mid) if judge(mid)[0] else (mid, hi)
        kp = lo
    ok, message = judge(kp)
    assert not ok
    found = re.findall(r"(just over |)([\d.]+) (?:mm|N)[^(]*\(limit ([\d.]+)", message)
    assert found, message
    for over, value, limit in found:
        assert over or float(value) > float(limit), message
