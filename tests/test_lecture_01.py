"""Lecture 01's specific items: the three bands of Eq. (11) on a figure, and the misprint in Eq. (2)."""

import json
import re
from pathlib import Path

import matplotlib
import numpy as np
import sympy as sp

import railvib_lib as rv
from railvib_lib import derivation
from railvib_lib.lectures import nb01

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

LECTURE = Path(__file__).parent.parent / "notebooks" / "01_track_model.ipynb"


def _cells():
    return json.loads(LECTURE.read_text())["cells"]


def _text(cell):
    return "".join("".join(o.get("text", "")) for o in cell.get("outputs", []))


def _paper_edges():
    """Zero and pole of k_f (Hz) of the paper's tracks, from the parameters (not from sympy)."""
    out = {}
    for support in rv.SUPPORTS:
        for fastener in rv.FASTENERS:
            tr = rv.paper_track(support, fastener)
            pole = np.sqrt((tr.pad.stiffness + tr.bearing.stiffness) / tr.mass) / (2 * np.pi)
            out[support, fastener] = (rv.natural_frequency(tr), pole)
    return out


def test_the_lecture_prints_the_band_edges_at_a_tenth_of_a_hertz():
    printed = "\n".join(_text(c) for c in _cells() if c["cell_type"] == "code")
    for (support, fastener), (zero, pole) in _paper_edges().items():
        name = rv.paper_track(support, fastener).name
        line = next(ln for ln in printed.splitlines() if ln.startswith(name) and "anti-phase" in ln)
        assert re.search(rf"less below\s+{zero:.1f} Hz", line), line
        assert re.search(rf"anti-phase above\s+{pole:.1f} Hz", line), line


def test_the_band_figure_shades_the_edges_it_is_given():
    edges = _paper_edges()
    fig = nb01.sleeper_bands(edges, "booted_sleeper")
    for col, fastener in enumerate(rv.FASTENERS):
        zero, pole = edges["booted_sleeper", fastener]
        for ax in fig.axes[col::2]:
            spans = sorted(p.get_x() for p in ax.patches)   # the three axvspan rectangles
            assert len(spans) == 3 and np.allclose(spans[1:], [zero, pole])
    plt.close(fig)


COMPANION = LECTURE.parent / "checks" / "01_track_model_checks.ipynb"
BOOTED = rv.paper_track("booted_sleeper", "rail_pad")


def _markdown():
    return "\n".join("".join(c["source"]) for c in _cells() if c["cell_type"] == "markdown")


def _printed():
    return "\n".join(_text(c) for c in _cells() if c["cell_type"] == "code")


def test_printed_eq2_is_an_ordinary_derivative_and_the_argument_is_the_physical_one():
    c = derivation.chain()
    printed, read = derivation.PRINTED[2], derivation.PRINTED_READ[2]
    assert printed.has(derivation.x_s_of_t.diff(derivation.t, 2))

    def same(a, b):
        return sp.simplify((a.lhs - a.rhs) - (b.lhs - b.rhs)) == 0

    assert not same(c.eq2, printed) and same(c.eq2, read)
    sources = ["".join(c["source"]) for c in _cells() if c["cell_type"] == "code"]
    # the lecture shows the print and the reading, and argues from Eq. (11) (x_s depends on z) ...
    assert any("PRINTED[2]" in s and "PRINTED_READ[2]" in s for s in sources)
    assert "Eq. (11) below" in _markdown()
    # ... and the companion shows it on the library: X_s varies with z, X_s/X_r does not
    out = "\n".join(_text(c) for c in json.loads(COMPANION.read_text())["cells"])
    assert "verified: the library's X_s depends on z" in out
    assert "verified: X_s(z)/X_r(z) is the same at every z" in out


def test_the_damped_sleeper_curve_is_signed_like_the_undamped_one():
    """Fig. 2, bottom: the damped X_s/X_r goes negative in the anti-phase band (|X_s/X_r| did not)."""
    edges = _paper_edges()
    fig = nb01.sleeper_bands(edges, "booted_sleeper")
    for col, fastener in enumerate(rv.FASTENERS):
        pole = edges["booted_sleeper", fastener][1]
        line = next(ln for ln in fig.axes[2 + col].get_lines() if "damped" in ln.get_label())
        x, y = line.get_xdata(), line.get_ydata()
        assert np.min(y[(x > 1.2 * pole) & (x < 3 * pole)]) < -0.05
    plt.close(fig)


def test_what_sets_the_band_is_k_p_over_k_b_not_the_pad_alone():
    md, printed = _markdown(), _printed()
    assert "The pad does it" not in md and "## 8. What sets the mass-like band: $k_p/k_b$" in md
    phases = [float(m) for m in re.findall(r"^k_b = +\d+ MN/m².*largest phase +([\d.]+)°", printed, re.M)]
    assert len(phases) >= 4 and all(np.diff(phases) < 0)      # the lecture varies k_b alone
    assert re.search(r"k_p = 60, k_b = 15 MN/m².*largest phase 158\.3°", printed)
    # the two supports at the same k_p: the difference that k_p alone cannot explain
    same_kp = [nb01.largest_phase(rv.paper_track(s, "rail_pad"))[0] for s in rv.SUPPORTS]
    assert abs(same_kp[0] - same_kp[1]) > 5
    fig = nb01.cause_figure(BOOTED, [20e6, 100e6], [15e6, 25e6], [300.0, 1000.0])
    assert [ax.get_title() for ax in fig.axes] == [
        "only $k_p$ changes", "only $k_b$ changes", "only $\\rho_l$ changes"]
    assert all(any(t.get_text().startswith("90°") for t in ax.texts) for ax in fig.axes)
    plt.close(fig)


def test_the_phase_is_explained_and_the_90_degree_line_labelled():
    md = _markdown()
    assert "\\mathrm{Re}\\,k_f < 0" in md and "-\\rho_rA_r\\omega^2" in md
    fig = nb01.damping_figure(BOOTED)
    assert any(t.get_text().startswith("90°") for t in fig.axes[1].texts)
    plt.close(fig)


def test_damping_lowers_the_peak_and_moves_it_up():
    md, printed = _markdown(), _printed()
    assert "a lower pole" not in md
    at = [float(m) for m in re.findall(r"^eta = [\d.]+: peak \|k_f\| = .* at ([\d.]+) Hz", printed, re.M)]
    f_pole = float(np.sqrt(125e6 / 300.0) / (2 * np.pi))
    assert len(at) == 2 and f_pole < at[0] < at[1]
    heights = [nb01.largest_modulus(nb01.undamped(BOOTED, e))[0] for e in (0.05, 0.25)]
    assert heights[0] > heights[1]


def test_the_pad_force_sign_and_the_form_k_p_1_minus_ratio_on_screen():
    md = _markdown()
    assert "$-k_p(X_r - X_s)$" in md and "$-k_f X_r$" in md
    latex = "\n".join("".join(o.get("data", {}).get("text/latex", ""))
                       for c in _cells() if c["cell_type"] == "code" for o in c.get("outputs", []))
    assert r"k_{p} \left(1 - X_{s}/X_{r}\right)" in latex


def test_the_rail_mass_argument_is_gone_and_the_density_is_rounded():
    md, printed = _markdown(), _printed()
    assert "102.1 Hz" not in md and "38735" not in md + printed
    assert "3.9e+04 kg/m³" in printed and "3.9×10⁴ kg/m³" in md
    # the paper's natural frequency is the sleeper alone; with the rail's mass the track is lower
    assert re.search(r"booted sleeper, rail pad: sqrt\(k_b/rho_l\)/2pi = 45\.9 Hz; "
                     r"with the rail's mass, 41\.7 Hz", printed)


def test_exercise_tolerances_and_hints_a_student_can_act_on(capsys):
    from railvib_lib.exercises import check
    from railvib_lib.exercises._core import exercise
    from railvib_lib.symbols import k_b, k_p

    assert check("01.3", 8.6e6)                 # two significant figures pass (the statement: 1 %)
    assert not check("01.3", 8.0e6)
    assert "within 1 %" in _markdown()
    hint = exercise("01.5").hint
    assert "simultaneous=True" in hint and "first" not in hint and "only then" in hint
    # issue 21: a student's own sp.Symbol('eta') (no assumptions) is the same eta to the check
    eta = sp.Symbol("eta")
    assert check("01.5", 1 / (1 / (k_p * (1 + sp.I * eta)) + 1 / (sp.I * eta * k_b)))
    statement = next("".join(c["source"]) for c in _cells()
                     if "".join(c["source"]).startswith("**Exercise 01.5 "))
    assert "another symbol" not in statement and "any symbol named `eta`" in statement
    assert check("01.4", [27.6, 76.3, 42.1])    # 0.1 Hz answers pass
    assert not check("01.4", [27.5, 76.3, 42.1])
    capsys.readouterr()


def test_exercise_01_4_asks_for_a_track_the_lecture_does_not_print():
    """Issue 21: the lecture prints the paper's slab edges (19.5, 54.0, 29.8 Hz), once 01.4's answer."""
    from railvib_lib.coursefiles import for_students
    from railvib_lib.exercises import answer_key

    answer = np.ravel(answer_key.expected("01.4"))
    assert np.allclose(answer, [27.6, 76.3, 42.1], atol=0.05)
    numbers = []
    for cell in _cells():
        if not for_students(cell) or "answer" in cell.get("metadata", {}).get("tags", []):
            continue
        text = "".join(cell["source"]) + _text(cell)
        numbers += [float(x) for x in re.findall(r"(?<![\w.])\d+\.\d+", text)]
    for value in answer:
        assert all(abs(x - value) > 0.005 * value for x in numbers), value


def test_solutions_print_no_false_precision():
    solutions = "\n".join("".join(c["source"]) for c in _cells()
                          if "solution" in c.get("metadata", {}).get("tags", []))
    assert ":.2f} Hz" not in solutions and ":.3f} MN/m²" not in solutions
    assert "kf_at_zero:.1e" not in solutions


def test_issue21_round2_no_helper_returns_an_answer_and_01_5_names_the_larger_flexibility():
    """No named helper of the shipped module returns 01.4's edges; 01.5's model answer is right."""
    from pathlib import Path

    from railvib_lib.exercises import _nb01, check

    for name in ("_edges_from_library", "edges_by_hand", "_pole_from_library"):
        assert not hasattr(_nb01, name), name
    source = Path(_nb01.__file__).read_text()
    assert "01.2's answer" not in source and "a must-fail answer kept in the answer key" in source
    solution = next("".join(c["source"]) for c in _cells()
                    if "solution" in c.get("metadata", {}).get("tags", [])
                    and "answer_5 =" in "".join(c["source"]))
    assert "smaller term wins" not in solution and "larger flexibility" in solution
    from railvib_lib.symbols import k_b, k_p
    conjugate = 1 / (1 / (k_p * (1 - sp.I * _nb01.eta)) - 1 / (sp.I * _nb01.eta * k_b))
    assert not check("01.5", conjugate)
