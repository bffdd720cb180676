"""Lecture 09 (the moving wheel and the wheel flat): what its own helpers and exercises need.

* The helpers of :mod:`railvib_lib.lectures.nb09` return what the lecture reads from them
  (histories per speed and track, peaks sorted by speed) and figures with labelled axes.
* The student edition (the lecture without its solutions, the companion, the lectures package)
  shows no exercise's answer.
* Nothing in ``_nb09`` (shipped to students), called with the statements' data, returns an answer.
* The lecture's sympy steps: the Winkler critical speed and Exercise 09.2's frequency.
"""

import contextlib
import inspect
import io
import itertools
import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import nbformat  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
import sympy as sp  # noqa: E402

import railvib_lib as rv  # noqa: E402
from railvib_lib.coursefiles import is_solution  # noqa: E402
from railvib_lib.exercises import EXERCISES, _nb09, check  # noqa: E402
from railvib_lib.exercises.answer_key import expected, solution  # noqa: E402
from railvib_lib.exercises.answer_key import nb09 as key09  # noqa: E402
from railvib_lib.lectures import nb09  # noqa: E402
from railvib_lib.student import student_notebook  # noqa: E402

ROOT = Path(__file__).parent.parent / "notebooks"
LECTURE = ROOT / "09_moving_load_and_impact.ipynb"
COMPANION = ROOT / "checks" / "09_moving_load_and_impact_checks.ipynb"


def _visible_text(nb):
    parts = []
    for cell in nb.cells:
        if cell.cell_type == "markdown":
            parts.append(cell.source)
        for out in cell.get("outputs", []):
            parts.append(out.get("text", ""))
            for key in ("text/plain", "text/latex", "text/markdown", "text/html"):
                parts.append("".join(out.get("data", {}).get(key, "")))
    return "\n".join(parts)


@pytest.fixture(scope="module")
def answers():
    """Strings that would give an exercise's answer away, as the notebooks would print them."""
    c1, d3, kp = expected("09.1"), expected("09.3"), key09._softest()
    return {"09.1": [f"{c1:.1f} m/s", f"{c1:.0f} m/s", f"{c1:.4g}"],
            "09.2": [sp.latex(expected("09.2")), "sqrt(2)*sqrt(k_w)", "\\sqrt{2} \\sqrt{k_{w}}"],
            "09.3": [f"{d3:+.2f}", f"{d3:.3f}", f"{d3:+.1f} dB"],
            "09.4": [f"{kp / 1e6:.1f} MN", f"{kp / 1e6:.0f} MN/m²", f"{kp:.3g}"]}


def test_the_student_edition_of_lecture_09_shows_no_answer(answers):
    student = student_notebook(nbformat.read(LECTURE, as_version=4))
    assert not any(is_solution(c) for c in student.cells)
    texts = {"lecture (student edition)": _visible_text(student),
             "companion": _visible_text(nbformat.read(COMPANION, as_version=4)),
             "railvib_lib/lectures/nb09.py": inspect.getsource(nb09)}
    found = [f"{where}: {key} {s!r}" for where, text in texts.items()
             for key, strings in answers.items() for s in strings if s in text]
    assert not found, "answers visible in the student edition:\n" + "\n".join(found)


def test_the_companion_reads_nothing_from_the_exercises():
    source = "\n".join(c.source for c in nbformat.read(COMPANION, as_version=4).cells)
    assert "railvib_lib.exercises" not in source and "expected(" not in source


def test_no_helper_of_09_called_with_an_exercises_own_data_returns_its_answer():
    data = [50e6, 120 / 3.6, 100 / 3.6, 550e3, 2e-3, 70e3, 1e-3, 0.05, 20.0, "floating_slab",
            "rail_pad", "booted_sleeper", "super_elastic"]
    arg_sets = [()] + [(x,) for x in data] + list(itertools.permutations(data[:6], 2))
    keys = [k for k in EXERCISES if k.startswith("09.") and EXERCISES[k].kind in ("numeric", "design")]
    for name in dir(_nb09):
        obj = getattr(_nb09, name)
        if not callable(obj) or isinstance(obj, type) or getattr(obj, "__module__", "") != _nb09.__name__:
            continue
        if name in ("_design", "_peak"):
            continue        # the property itself; a peak force (N), slow to call for every argument
        for args in arg_sets:
            try:
                with contextlib.redirect_stdout(io.StringIO()):
                    value = obj(*args)
            except Exception:
                continue
            if value is None or isinstance(value, (bool, str, tuple, dict)) or callable(value):
                continue
            if not isinstance(value, (int, float, np.floating)):
                continue
            with contextlib.redirect_stdout(io.StringIO()):
                assert not any(check(k, value) for k in keys), f"_nb09.{name}{args} passes a check"


def test_the_winkler_critical_speed_and_the_frequency_there_by_sympy():
    """The lecture's route: v^2(k) from Eq. (8) with omega = k v, minimised over k."""
    k, v, kw, ei, m = sp.symbols("k v k_w EI m", positive=True)
    v2 = sp.solve(sp.Eq(k**4, (m * k**2 * v**2 - kw) / ei), v**2)[0]
    k_star = sp.solve(sp.diff(v2, k), k)[0]
    c_cr = sp.simplify(sp.sqrt(v2.subs(k, k_star)))
    assert sp.simplify(c_cr - sp.sqrt(2) * (kw * ei) ** sp.Rational(1, 4) / sp.sqrt(m)) == 0
    assert sp.simplify(k_star * c_cr - expected("09.2")) == 0
    ref = float(c_cr.subs({kw: 50e6, ei: rv.CHN60.bending_stiffness, m: rv.CHN60.mass_per_length}))
    assert expected("09.1") == pytest.approx(ref, rel=1e-8)


def test_exercise_09_4_softest_fastener_is_set_by_the_impact_not_the_sag():
    kp = key09._softest()
    assert 50e6 < kp < 100e6
    assert _nb09._sag(kp) < _nb09.SAG_4                       # the sag is not the binding limit
    assert _nb09._peak(kp) == pytest.approx(_nb09.BOUND_4, rel=2e-3)
    with contextlib.redirect_stdout(io.StringIO()):
        assert check("09.4", solution("09.4"))
        assert not check("09.4", 1.2 * kp)                    # meets both, not the softest


def test_impact_sweep_and_peaks_of():
    tracks = {k: t for k, t in nb09.paper_tracks().items() if k[0] == "booted_sleeper"}
    hists = nb09.impact_sweep(tracks, [120.0, 45.0], duration=0.06)
    assert set(hists) == {(s, k) for s in (45.0, 120.0) for k in tracks}
    kmh, peak = nb09.peaks_of(hists, ("booted_sleeper", "rail_pad"))
    np.testing.assert_array_equal(kmh, [45.0, 120.0])
    assert peak[1] == hists[120.0, ("booted_sleeper", "rail_pad")].peak_force
    direct = rv.impact_force(tracks["booted_sleeper", "rail_pad"], rv.PAPER_WHEEL, 120 / 3.6,
                             *nb09.FLAT, 0.06).peak_force
    assert peak[1] == pytest.approx(direct, rel=1e-12)
    _, bearing = nb09.peaks_of(hists, ("booted_sleeper", "rail_pad"), "peak_bearing_force")
    assert np.all(bearing > nb09.P0)


@pytest.mark.parametrize("make", ["phase", "moving", "bands", "reason"])
def test_figures_have_labelled_axes(make):
    tracks = nb09.paper_tracks()
    if make == "phase":
        fig = nb09.fig_phase_speed(tracks, np.geomspace(10.0, 2000.0, 200))
    elif make == "moving":
        fig = nb09.fig_moving_load(tracks["floating_slab", "rail_pad"], (0, 160), tracks,
                                   np.linspace(0.0, 500.0, 11))
    elif make == "bands":
        diffs = {k: rv.moving_band_differences(t, rv.PAPER_WHEEL, points=4,
                                               bands=rv.third_octave_bands(20, 40))
                 for k, t in tracks.items()}
        fig = nb09.fig_band_differences(diffs)
    else:
        keys = [("booted_sleeper", "rail_pad")]
        hists = nb09.impact_sweep({keys[0]: tracks[keys[0]]}, [20.0, 120.0], duration=0.06)
        fig = nb09.fig_reason(hists, (20.0, 120.0), keys)
    for ax in fig.axes:
        assert ax.get_xlabel()
    assert any(ax.get_ylabel() for ax in fig.axes)
    plt.close(fig)


def test_the_flat_passes_in_the_times_the_lecture_prints():
    assert 1e3 * nb09.FLAT[1] / (20 / 3.6) == pytest.approx(9.0)
    assert 1e3 * nb09.FLAT[1] / (120 / 3.6) == pytest.approx(1.5)
    assert math.isclose(nb09.P0, 70e3)
