"""Lecture 02 (waves in the rail): the items of its issue stay fixed, and its figure module works.

The notebook's outputs are checked by strict nbval; these tests read the committed lecture and
recompute what it prints by independent routes (a sign scan of the library's k_f).
"""

import json
import re
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import brentq

import railvib_lib as rv
from railvib_lib.lectures import nb02

LECTURE = Path(__file__).parent.parent / "notebooks" / "02_rail_waves.ipynb"


def cells():
    return json.loads(LECTURE.read_text())["cells"]


def outputs():
    text = ""
    for cell in cells():
        for out in cell.get("outputs", []):
            text += "".join(out.get("text", "")) + "".join(out.get("data", {}).get("text/latex", ""))
    return text


def prose():
    return "\n".join("".join(c["source"]) for c in cells() if c["cell_type"] == "markdown")


def scan_edges(track):
    """Where m_r omega^2 - Re k_f changes sign, 0-600 Hz (Hz), from the library's k_f."""
    m = track.rail.mass_per_length

    def gap(f):
        return m * (2 * np.pi * f) ** 2 - np.real(rv.foundation_stiffness(track, f))

    grid = np.linspace(0.05, 600.0, 6000)
    change = np.nonzero(np.diff(np.sign(gap(grid))))[0]
    return [brentq(gap, grid[i], grid[i + 1]) for i in change]


def test_item1_the_cut_on_frequencies_of_the_four_tracks_are_printed_at_0_1_hz_and_right():
    printed = re.findall(r"^(.+?)\s+cut-on\s+([\d.]+), cut-off\s+([\d.]+), cut-on\s+([\d.]+) Hz",
                         outputs(), flags=re.M)
    names = {t.name: t for t in (rv.paper_track(s, p) for s in rv.SUPPORTS for p in rv.FASTENERS)}
    found = {name.strip(): values for name, *values in printed if name.strip() in names}
    assert set(found) == set(names)
    for name, values in found.items():
        assert all(re.fullmatch(r"\d+\.\d", v) for v in values), values  # 0.1 Hz
        assert np.allclose([float(v) for v in values], scan_edges(names[name]), atol=0.051)
    assert "dispersion" in prose().lower()


def test_item2_im_k1_is_positive_at_50_hz_and_the_lecture_says_what_it_means():
    k1, _ = rv.wavenumbers(rv.paper_track("booted_sleeper", "rail_pad"), 50.0)
    assert k1.imag > 0
    assert "verified: at 50 Hz the kept k1 has Im k1 > 0" in outputs()
    assert "Re k sets the decay, Im k the direction of the phase" in prose()


def test_item3_passivity_identity_and_signs_are_shown():
    text = outputs()
    assert "1/k_f of Eq. (4) is this sum: True" in text
    assert "each term has Im <= 0: True True" in text


def test_item4_exercise_02_3_asks_for_a_moment_in_kn_m_not_a_deflection():
    answer = next("".join(c["source"]) for c in cells()
                  if "answer" in c.get("metadata", {}).get("tags", []) and "answer_3" in "".join(c["source"]))
    assert "kN m" in answer and "mm" not in answer and "deflection" not in answer


def test_item5_the_misprint_eq1_for_eq3_is_shown():
    text = outputs()
    assert "Eq. (1) has X_s: True and k_f: False" in text
    assert "Eq. (3) without its delta term is Eq. (5): True" in text
    assert 'Rewriting Eq. (3)' in prose()


def test_module_undamped_and_slowest_decay():
    track = rv.paper_track("floating_slab", "super_elastic")
    und = nb02.undamped(track)
    assert und.pad.loss_factor == 0 and und.bearing.loss_factor == 0
    assert und.pad.stiffness == track.pad.stiffness and und.mass == track.mass
    f = np.array([10.0, 50.0, 300.0])
    k1, k2 = rv.wavenumbers(track, f)
    expected = 20 * np.log10(np.e) * np.minimum(-k1.real, -k2.real)
    assert np.allclose(nb02.slowest_decay(track, f), expected)


@pytest.mark.parametrize("name", ["phase", "static", "propagation", "along", "dispersion", "decay"])
def test_module_figures_have_labelled_axes(name):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    track = rv.paper_track("booted_sleeper", "rail_pad")
    tracks = [rv.paper_track(s, p) for s in rv.SUPPORTS for p in rv.FASTENERS]
    edges = [scan_edges(t) for t in tracks]
    fig = {"phase": lambda: nb02.phase_figure(track, 50.0),
           "static": lambda: nb02.static_figure(nb02.undamped(track)),
           "propagation": lambda: nb02.propagation_figure(track, edges[0]),
           "along": lambda: nb02.along_rail_figure(track, [70.0, 400.0]),
           "dispersion": lambda: nb02.dispersion_figure(tracks, edges),
           "decay": lambda: nb02.decay_figure(tracks[:2], edges[:2], [(100, 220), (60, 100)])}[name]()
    for ax in fig.axes:  # shared axes are labelled in the first column and the last row
        spec = ax.get_subplotspec()
        assert ax.get_ylabel() or not spec.is_first_col()
        assert ax.get_xlabel() or not spec.is_last_row()
    plt.close(fig)


# --- the cold read (fix02): each test below fails on the text before the fix --------------------

PRINTS = re.compile(r"It prints:\s*```text\n(.*?)```", re.S)


# Each solution shows what it prints, and that is what it prints (a7): checked where the
# solutions run, once per lecture, in tests/test_student_edition.py
# (test_student_notebook_runs_unanswered_then_with_its_solutions, STATES_EVERY_OUTPUT).


def test_a7_exercises_02_1_to_02_3_sit_in_sect_4_in_order_the_static_one_after_eqs_9_10():
    """Issue 21, round 2: the statements read in order (02.1 the derivation, 02.2 the static zero)."""
    text = [("".join(c["source"])) for c in cells()]
    at = {k: next(i for i, s in enumerate(text) if s.startswith(f"**Exercise 02.{k} "))
          for k in (1, 2, 3)}
    sect4 = next(i for i, s in enumerate(text) if s.startswith("## 4."))
    sect5 = next(i for i, s in enumerate(text) if s.startswith("## 5."))
    eq10 = next(i for i, s in enumerate(text) if "derivation.eq10(c.eq9, c.eq6)" in s)
    assert sect4 < at[1] < eq10 < at[2] < at[3] < sect5
    assert 'check("02.1", answer_1)' in text[at[1] + 2]
    assert 'check("02.2", answer_2)' in text[at[2] + 2]
    assert "booted-sleeper track with the rail pad" in text[at[2]]
    assert "that undamped" not in text[at[2]]


def test_issue21_round2_no_helper_returns_an_answer_and_the_hints_give_no_formula(capsys):
    """The shipped module has no named helper that, given the exercise's data, returns its answer."""
    from railvib_lib.exercises import _nb02, check, exercise

    for name in ("_static_first_zero", "_static_moment_knm", "_wavelength", "_sign_changes"):
        assert not hasattr(_nb02, name), name
    assert not exercise("02.1").judge.mistakes   # each was a trivial transform of the answer
    check("02.2", 12345.0)
    hint = capsys.readouterr().out.split("not yet:", 1)[1]
    assert not re.search(r"3\s*\*?\s*(pi|π)|beta|/\s*\(?4", hint), hint


def test_issue21_round2_02_4_asks_what_the_lecture_does_not_state():
    text = [("".join(c["source"])) for c in cells()]
    statement = next(s for s in text if s.startswith("**Exercise 02.4 "))
    assert "Which one propagates" not in statement and "free rail" in statement


def test_c1_the_answer_to_02_5_is_printed_nowhere_in_the_student_edition():
    from railvib_lib.coursefiles import for_students, is_check
    from railvib_lib.exercises.answer_key import expected

    statement = next("".join(c["source"]) for c in cells()
                     if "".join(c["source"]).startswith("**Exercise 02.5 "))
    assert "paper_track" not in statement and "rv.Layer(50e6, 0.25), 400.0" in statement  # not Sect. 7
    answer = np.ravel(expected("02.5"))
    numbers = []
    for cell in cells():
        if is_check(cell) or not for_students(cell):  # the student edition drops these
            continue
        for out in cell.get("outputs", []):
            text = "".join(out.get("text", "")) + "".join(out.get("data", {}).get("text/plain", ""))
            numbers += [float(x) for x in re.findall(r"(?<![\w.])\d+\.\d+", text)]
    for value in answer:  # issue 21: the first cut-on too (the old track's, 41.9 Hz, is printed)
        assert all(abs(x - value) > 0.005 * value for x in numbers), value


def test_issue21_the_point_receptance_and_02_2s_zero_are_not_shown_to_students():
    from railvib_lib.coursefiles import for_students

    shown = [c for c in cells() if for_students(c)]
    latex = "".join("".join(o.get("data", {}).get("text/latex", "")) for c in shown
                    for o in c.get("outputs", []))
    assert "\\frac{X_{r}{\\left(0 \\right)}}{F}" not in latex
    assert "k_1k_2(k_1+k_2)" not in "".join("".join(c["source"]) for c in shown)
    text = "".join("".join(o.get("text", "")) for c in shown for o in c.get("outputs", []))
    assert "2.54" not in text                     # 02.2's answer, 2.54 m


def test_b1_b2_the_fig_3_comparison_is_between_different_bands_and_the_numbers_hold():
    pad = rv.paper_track("booted_sleeper", "rail_pad")
    soft = rv.paper_track("booted_sleeper", "super_elastic")
    band = np.linspace(60.0, 100.0, 401)
    assert nb02.slowest_decay(pad, band).mean() < nb02.slowest_decay(soft, band).mean()
    text = " ".join(prose().split())
    assert "and it holds" not in text
    assert "*different* bands" in text and "*same* band" in text
    assert "2.3 dB/m" in text and "0.49 and 0.53" in text and "6.1 and 10.1 dB/m" in text


def test_b3_the_k_peak_and_the_decay_peak_are_told_apart():
    track = rv.paper_track("booted_sleeper", "rail_pad")
    f = np.linspace(1.0, 223.0, 22201)
    k_peak = f[np.argmax(np.abs(rv.wavenumbers(track, f)[0]))]
    d_peak = f[np.argmax(nb02.slowest_decay(track, f))]
    assert d_peak - k_peak > 10.0
    assert "the response stays near the load" not in prose()
    assert f"|k| peaks at {k_peak:.1f} Hz" in outputs() and f"the decay peaks at {d_peak:.1f} Hz" in outputs()


def test_b5_b4_the_slab_lowers_the_cut_off_and_02_5_names_the_undamped_pole():
    text = " ".join(prose().split())
    assert "(106.2 → 55.5 Hz)" in text
    assert "*equals* $\\sqrt{(k_p+k_b)/\\rho_l}/2\\pi$" in text


def test_b6_a1_precision_and_the_two_mass_system_in_the_output():
    text = outputs()
    assert "1869" not in text and "0.9275" not in text
    assert "two-mass frequencies 41.7, 224.7 Hz; pole of k_f 102.7 Hz" in text
    assert "undamped: 41.7, 102.7, 224.7 Hz" in text


def test_a2_symbols_do_not_clash():
    text = prose()
    assert "k = k(1+i" not in text and "\\varrho" not in text and "|D|^2" in text
    assert "$s$" not in text and "N/D" in text
    code = "\n".join("".join(c["source"]) for c in cells() if c["cell_type"] == "code")
    assert 'sp.symbols("s ' not in code and "nb02.NEPER_DB" not in code


def test_a5_the_propagation_figure_has_no_unexplained_5_db_line_and_the_dips_are_explained():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    track = rv.paper_track("booted_sleeper", "rail_pad")
    fig = nb02.propagation_figure(track, scan_edges(track))
    labels = [line.get_label() for ax in fig.axes for line in ax.get_lines()]
    plt.close(fig)
    assert "5 dB/m" not in labels
    text = outputs()
    assert "150 Hz: |X_r| dips at z = 1.7 m" in text and "20 Hz: |X_r| dips at z = 2.7 m" in text
    assert "fig = nb02.along_rail_figure(track, freqs)" in "".join(
        "".join(c["source"]) for c in cells())


def test_c3_no_rendered_derivation_output_is_too_long_to_project():
    for cell in cells():
        for out in cell.get("outputs", []):
            latex = "".join(out.get("data", {}).get("text/latex", ""))
            assert len(latex) < 700, latex[:120]
