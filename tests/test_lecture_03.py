"""Lecture 03 (force transmissibility) and its figures module, railvib_lib.lectures.nb03.

The issue's items: the mode shapes and the sqrt(2) f_n marks are drawn from the right numbers, the
slow quadrature is not in the lecture, and frequencies are printed to 0.1 Hz.
"""

import json
import re
from pathlib import Path

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

import railvib_lib as rv  # noqa: E402
from railvib_lib import explorer  # noqa: E402
from railvib_lib.lectures import nb03  # noqa: E402

ROOT = Path(__file__).parent.parent / "notebooks"
LECTURE = ROOT / "03_force_transmissibility.ipynb"
COMPANION = ROOT / "checks" / "03_force_transmissibility_checks.ipynb"
TRACKS = [rv.paper_track(s, p) for s in rv.SUPPORTS for p in rv.FASTENERS]


def _outputs(path):
    for cell in json.loads(path.read_text())["cells"]:
        for out in cell.get("outputs", []):
            yield "".join(out.get("text", "")) + "".join(
                "".join(out.get("data", {}).get(k, "")) for k in ("text/plain", "text/markdown"))


@pytest.mark.parametrize("path", [LECTURE, COMPANION], ids=lambda p: p.name)
def test_frequencies_are_printed_to_a_tenth_of_a_hertz(path):
    false_precision = [m.group(0) for text in _outputs(path)
                       for m in re.finditer(r"(?<![\d.])[1-9]\d*\.\d{2,}\s*Hz", text)]
    assert not false_precision, f"{path.name} prints {false_precision}"


def test_the_lecture_does_no_quadrature_and_dumps_no_source():
    code = "\n".join("".join(c["source"]) for c in json.loads(LECTURE.read_text())["cells"]
                     if c["cell_type"] == "code")
    assert not re.search(r"integrate\.|quad\(|quad_vec|getsource", code)


@pytest.mark.parametrize("track", TRACKS, ids=lambda t: t.name)
def test_mode_shapes_are_the_eigenvectors_of_the_two_mass_system(track):
    freqs, shapes = nb03.mode_shapes(track)
    np.testing.assert_allclose(freqs, explorer.two_mass_natural_frequencies(track), rtol=1e-10)
    kp, kb = track.pad.stiffness, track.bearing.stiffness
    K = np.array([[kp, -kp], [-kp, kp + kb]])
    m = np.array([track.rail.mass_per_length, track.mass])
    for f, x in zip(freqs, shapes):
        assert x[0] == pytest.approx(1.0)
        np.testing.assert_allclose(K @ x, (2 * np.pi * f) ** 2 * m * x, rtol=0, atol=1e-6 * kp)
    assert shapes[0, 1] > 0 > shapes[1, 1]  # lower mode in phase, upper in anti-phase


def test_booted_sleeper_upper_mode_ratio_is_the_readme_value():
    _, shapes = nb03.mode_shapes(rv.paper_track("booted_sleeper", "rail_pad"))
    assert shapes[1, 1] == pytest.approx(-0.21, abs=0.005)


def test_fig2_marks_sqrt2_fn_and_the_true_crossings():
    fig = nb03.fig2_with_crossings(np.geomspace(1.0, 600.0, 200))
    for ax, support in zip(fig.axes, rv.SUPPORTS):
        fn = rv.natural_frequency(rv.paper_track(support))
        vertical = [line.get_xdata()[0] for line in ax.lines if line.get_linestyle() == ":"]
        assert any(abs(x - np.sqrt(2) * fn) < 1e-9 for x in vertical)
        dots = [line.get_xdata()[0] for line in ax.lines if line.get_marker() == "o"]
        assert len(dots) == 2
        for x, fastener in zip(dots, rv.FASTENERS):
            track = rv.paper_track(support, fastener)
            assert rv.force_transmissibility(track, x) == pytest.approx(1.0, abs=1e-9)
            assert x > fn
    matplotlib.pyplot.close(fig)


def test_mode_shapes_figure_has_a_panel_per_track():
    fig = nb03.mode_shapes_figure(TRACKS)
    assert sum(ax.get_visible() for ax in fig.axes) == len(TRACKS)
    matplotlib.pyplot.close(fig)


# --------------------------------------------------------------------------- the cold read's items

def _stream_outputs(path):
    for cell in json.loads(path.read_text())["cells"]:
        for out in cell.get("outputs", []):
            yield "".join(out.get("text", ""))


@pytest.mark.parametrize("path", [LECTURE, COMPANION], ids=lambda p: p.name)
def test_no_output_gives_away_the_answer_of_exercise_03_3(path):
    """The crossing of the slab with the soft fastener (Ex. 03.3) is printed nowhere, nor its ratio."""
    from railvib_lib.exercises.answer_key import expected

    answer = expected("03.3")
    ratio = answer / rv.natural_frequency(rv.paper_track("floating_slab"))
    for text in _outputs(path):
        assert f"{answer:.1f}" not in text and f"{answer:.2f}" not in text, path.name
        assert not re.search(rf"{answer:.1f}\s*Hz\s+{ratio:.2f}", text), path.name


def test_the_fig2_legend_prints_no_crossing_frequency():
    from railvib_lib.exercises.answer_key import expected

    fig = nb03.fig2_with_crossings(np.geomspace(1.0, 600.0, 200))
    labels = [text.get_text() for ax in fig.axes for text in ax.get_legend().get_texts()]
    assert labels and not any(f"{expected('03.3'):.1f}" in label for label in labels)
    assert not any(re.search(r"\d+\.\d\s*Hz", label) for label in labels), labels
    matplotlib.pyplot.close(fig)


def test_the_lecture_prints_no_ratio_beyond_three_significant_figures():
    """2.155, 1.001, 1.4142: a ratio is printed to 2-3 significant figures; only a frequency of
    100 Hz or more has four digits (to 0.1 Hz), and Hz and dB have at most one decimal."""
    bad = []
    for text in _stream_outputs(LECTURE):
        for m in re.finditer(r"(?<![\w.])[-+]?(\d+)\.(\d+)(?![\d.eE])(\s*(Hz|dB))?", text):
            whole, decimals, unit = m.group(1), m.group(2), m.group(4)
            significant = len((whole + decimals).lstrip("0"))
            if unit and len(decimals) > 1:
                bad.append(m.group(0))
            elif significant > 3 and not (len(decimals) == 1 and int(whole) >= 100):
                bad.append(m.group(0))
    assert not bad, bad


def test_delta_is_defined_before_the_prose_uses_it():
    cells = json.loads(LECTURE.read_text())["cells"]
    first_use = next(i for i, c in enumerate(cells)
                     if c["cell_type"] == "markdown" and "\\Delta" in "".join(c["source"]))
    defined = [i for i, c in enumerate(cells) if c["cell_type"] == "code"
               for out in c.get("outputs", [])
               if "\\Delta =" in "".join(out.get("data", {}).get("text/latex", ""))]
    assert defined and defined[0] <= first_use + 1


def test_the_lecture_names_no_unintroduced_lecturer_one_liner():
    text = "\n".join("".join(c["source"]) for c in json.loads(LECTURE.read_text())["cells"])
    assert "one-liner" not in text and "lecturer's" not in text


def test_a_heavier_slab_hardly_changes_the_resonance_peak_as_the_03_5_solution_says():
    """Ex. 03.5's solution: the design mass lowers f_n and leaves the T_F resonance peak within 5 %."""
    from dataclasses import replace

    slab = rv.paper_track("floating_slab", "super_elastic")
    band, f = np.arange(80.0, 600.01, 0.1), np.linspace(1.0, 600.0, 59901)
    rho = next(r for r in np.arange(1000.0, 5001.0, 100.0)
               if rv.force_transmissibility(replace(slab, mass=r), band).max() < 0.09)
    heavier = replace(slab, mass=rho)
    peak, peak_heavy = (rv.force_transmissibility(t, f).max() for t in (slab, heavier))
    assert abs(peak_heavy / peak - 1) < 0.05
    assert rv.natural_frequency(heavier) < 0.75 * rv.natural_frequency(slab)


def test_band_edges_are_the_sign_changes_and_start_at_the_pole_without_damping():
    from dataclasses import replace

    f = np.linspace(1.0, 600.0, 59901)
    for fastener in rv.FASTENERS:
        track = rv.paper_track("booted_sleeper", fastener)
        undamped = replace(track, pad=rv.Layer(track.pad.stiffness, 0.0),
                           bearing=rv.Layer(track.bearing.stiffness, 0.0))
        pole = np.sqrt((track.pad.stiffness + track.bearing.stiffness) / track.mass) / (2 * np.pi)
        edges0, g0 = nb03.band_edges(undamped, f)
        edges, _ = nb03.band_edges(track, f)
        assert len(edges0) == len(edges) == 3 and g0.shape == f.shape
        assert abs(edges0[1] - pole) < 0.011 and edges[1] > pole + 1.0


# --------------------------------------------------------------------------- issue 21

def _shipped_texts(path):
    """Sources and outputs of the cells a student edition keeps (no solution, no lecturer cell)."""
    for cell in json.loads(path.read_text())["cells"]:
        tags = cell.get("metadata", {}).get("tags", [])
        if "solution" in tags or "lecturer" in tags:
            continue
        yield "".join(cell["source"])
        for out in cell.get("outputs", []):
            yield "".join(out.get("text", "")) + "".join(
                "".join(out.get("data", {}).get(k, "")) for k in ("text/plain", "text/latex"))


@pytest.mark.parametrize("path", [LECTURE, COMPANION], ids=lambda p: p.name)
def test_the_factor_of_exercise_03_2_is_stated_only_in_its_solution(path):
    """The companion used to say "by exactly 4^(-1/4) ... at every frequency": 03.2's answer."""
    power = re.compile(r"[24]\s*\^\s*[({]?\s*-\s*1\s*/\s*4")
    assert not [t for t in _shipped_texts(path) if power.search(t)], path.name


def test_the_lower_mode_is_not_explained_above_exercise_03_4():
    """Its written part asks why the lower frequency is below f_n: the prose above it does not say."""
    cells = json.loads(LECTURE.read_text())["cells"]
    statement = next(i for i, c in enumerate(cells) if "**Exercise 03.4" in "".join(c["source"]))
    above = "\n".join("".join(c["source"]) for c in cells[:statement] if c["cell_type"] == "markdown")
    assert "move together on the bearing" not in above


# --------------------------------------------------------------------------- issue 21, round 2

def _module_helpers(module):
    import inspect

    return {name: obj for name, obj in vars(module).items()
            if inspect.isfunction(obj) and obj.__module__ == module.__name__}


def test_no_helper_returns_an_answer_of_notebook_03_from_its_own_data():
    """lectures.nb03._crossing(track) and _nb03._two_mass_tf(150, .25, .25) returned 03.3's and
    03.1's answers; _nb03._local_ratio(track, 10) 03.2's."""
    from railvib_lib.exercises import _nb03

    assert not {"_crossing", "_two_mass_tf", "_local_ratio"} & set(_module_helpers(_nb03))
    assert "_crossing" not in _module_helpers(nb03)
    for slip in _nb03._SLIPS31:
        assert not rv.exercises._core.exercise("03.1").judge(_nb03._slipped_tf(slip))[0], slip


@pytest.mark.parametrize("answer, named", [
    ("k_b/(m_r + rho_l)", "omega^2"), ("sqrt(k_b/(m_r + rho_l))/(2*pi)", "in Hz"),
    ("-sqrt(k_b/(m_r + rho_l))", "negative root")])
def test_03_4_names_the_omega_squared_and_the_hz_slips(answer, named):
    from railvib_lib.exercises._core import exercise

    ok, message = exercise("03.4").judge(answer)
    assert not ok and named in message


def test_the_03_3_written_answer_is_not_stated_in_the_shipped_prose():
    """§3's "Two causes: the rail's mass rides on the mass layer and lowers the crossing" was 03.3's
    written answer; the companion's "move as one body on the bearing" was 03.4's."""
    lecture = "\n".join(_shipped_texts(LECTURE))
    assert "rides on" not in lecture and "lowers the crossing" not in lecture
    assert "as one body" not in "\n".join(_shipped_texts(COMPANION))


@pytest.mark.parametrize("path", [LECTURE, COMPANION], ids=lambda p: p.name)
def test_no_shipped_code_cell_computes_the_03_3_crossing(path):
    """The §3 table's loop used to leave 03.3's crossing in ``x`` (unprinted); the companion's
    ``crossing`` dict held it."""
    for cell in json.loads(path.read_text())["cells"]:
        tags = cell.get("metadata", {}).get("tags", [])
        if cell["cell_type"] != "code" or "lecturer" in tags:
            continue
        src = "".join(cell["source"])
        if "brentq" in src and "force_transmissibility(" in src and "1e11" not in src \
                and "rail_mass" not in src:
            assert "super_elastic" in src, src[:200]   # it excludes the slab with the soft fastener
