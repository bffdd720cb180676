"""Lecture 08 (track decay rate and rail noise): what its cold read asked for.

* The student edition (the lecture without its solutions, the companion, the lectures package and the
  library's docstrings) shows no exercise's answer, neither in its prose nor in its outputs.
* The sympy derivation of Exercise 08.2's closed form, and the library's whole-rail ratio against it
  (moved here from the companion, which ships with the student edition and has no answer key).
* The A-weighting is applied at the exact mid-band frequencies, as the IEC 61672-1 table lists it.
* Solutions print at the precision the model deserves.
"""

import inspect
import re
from pathlib import Path

import nbformat
import numpy as np
import pytest
import sympy as sp

import railvib_lib as rv
from railvib_lib import decay
from railvib_lib.coursefiles import is_solution, solution_code
from railvib_lib.exercises import _nb08
from railvib_lib.exercises.answer_key import expected
from railvib_lib.exercises.answer_key import nb08 as key08
from railvib_lib.lectures import nb08
from railvib_lib.student import student_notebook

ROOT = Path(__file__).parent.parent / "notebooks"
LECTURE = ROOT / "08_decay_rate_and_noise.ipynb"
COMPANION = ROOT / "checks" / "08_decay_rate_and_noise_checks.ipynb"


def _visible_text(nb):
    """Every markdown source and every output text of a notebook."""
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
    floor = expected("08.1")
    ratio = expected("08.2")
    kp = key08._stiffest()
    cost = key08._noise_cost(kp)
    return {
        "08.1": [f"{floor:.3f}", f"{floor:.4f}", f"{floor:#.3g} dB/m", "72 spans"],
        "08.2": [sp.latex(ratio), str(ratio), "4a\\beta", "4 a \\beta", "beta: 0.667", "= 2/3", "is 2/3"],
        "08.3": [f"{expected('08.3'):.3g}", f"{expected('08.3'):.4f}"],
        "08.4": [f"{kp / 1e6:.1f} MN", f"{kp / 1e6:.1f} MN/m²", f"rail noise {cost:+.1f} dB",
                 f"costs {cost:+.1f} dB"],
    }


def test_the_student_edition_of_lecture_08_shows_no_answer(answers):
    student = student_notebook(nbformat.read(LECTURE, as_version=4))
    assert not any(is_solution(c) for c in student.cells)
    texts = {"lecture (student edition)": _visible_text(student),
             "companion": _visible_text(nbformat.read(COMPANION, as_version=4)),
             "railvib_lib/lectures/nb08.py": inspect.getsource(nb08)}
    found = [f"{where}: {key} {s!r}" for where, text in texts.items()
             for key, strings in answers.items() for s in strings if s in text]
    assert not found, "answers visible in the student edition:\n" + "\n".join(found)


def test_the_library_docstrings_do_not_give_the_floor_of_exercise_08_1(answers):
    docs = "\n".join(inspect.getdoc(f) or "" for f in (decay, rv.track_decay_rate, rv.band_decay_rate))
    assert "72 spans" not in docs and "0.10 dB/m" not in docs
    assert not any(s in docs for s in answers["08.1"])


def test_the_solutions_are_still_in_the_lecturers_copy(answers):
    """The answers moved into the folded solutions, which the student edition drops."""
    full = nbformat.read(LECTURE, as_version=4)
    solutions = "\n".join(c.source for c in full.cells if is_solution(c))
    assert "72 spans" in solutions and "2/3" in solutions


def test_exercise_08_2_closed_form_by_sympy():
    """Moved from the companion: the four terms of |X|^2 integrated one by one (not the registry)."""
    a, beta, z = sp.symbols("a beta z", positive=True)
    x_two = sp.exp((-beta + sp.I * a) * z) + sp.I * sp.exp((-a - sp.I * beta) * z)
    terms = sp.expand(x_two * sp.conjugate(x_two)).as_ordered_terms()
    energy = sum(sp.integrate(t, (z, 0, sp.oo), conds="none") for t in terms)
    ratio = sp.simplify((10 / sp.log(10)) * 2 / energy / (20 / sp.log(10) * a))
    assert sp.simplify(ratio - expected("08.2")) == 0
    # the exercise's two statements: to first order 2/(1 + 3a/beta), so it tends to 2; 2/3 at a = beta
    eps = sp.Symbol("epsilon", positive=True)
    series = sp.series(ratio.subs(a, eps * beta), eps, 0, 2).removeO()
    assert sp.simplify(series - sp.series(2 / (1 + 3 * eps), eps, 0, 2).removeO()) == 0
    assert sp.simplify(ratio.subs(a, beta)) == sp.Rational(2, 3)


def test_the_whole_rail_ratio_of_the_library_is_exercise_08_2s_closed_form():
    """Moved from the companion (it read the closed form from the registry): on the four tracks."""
    a, beta = sp.symbols("a beta", positive=True)
    closed = sp.lambdify((a, beta), expected("08.2"), "numpy")
    f = np.geomspace(10.0, 5000.0, 200)
    for t in nb08.paper_tracks().values():
        k2 = rv.wavenumbers(t, f)[1]
        ratio = (rv.track_decay_rate(t, f, positions=nb08.FINE)
                 / rv.track_decay_rate(t, f, method="wavenumber"))
        np.testing.assert_allclose(ratio, closed(-k2.real, -k2.imag), rtol=1e-4)


def test_the_companion_reads_nothing_from_the_exercises_but_check():
    source = "\n".join(c.source for c in nbformat.read(COMPANION, as_version=4).cells)
    assert "railvib_lib.exercises" not in source and "expected(" not in source


def test_a_weighting_at_the_exact_mid_band_as_the_iec_table():
    bands = rv.third_octave_bands(250, 2000)
    mid = nb08.exact_centres(bands)
    np.testing.assert_allclose(mid[[0, 6]], [251.19, 1000.0], atol=0.01)
    assert round(float(nb08.a_weighting(mid[0])), 1) == -8.6          # the table's value
    assert round(float(nb08.a_weighting(250.0)), 1) == -8.7           # the formula at 250 Hz exactly


def test_the_solutions_print_at_the_models_precision():
    full = nbformat.read(LECTURE, as_version=4)
    code = "\n".join(solution_code(c) for c in full.cells if is_solution(c))
    assert not re.search(r":\+?\.[4-9]f\}", code), "a solution prints a ratio to 4 decimals or more"
    assert not re.search(r":\+?\.[2-9]f\} dB(?!/)", code), "a solution prints a level to 0.01 dB"


def test_the_29_positions_read_more_than_the_whole_rail_on_the_euler_rail():
    """Fig. 2's claim: the closed form is a whole-rail result; the 29 positions read up to 2.30."""
    f = np.geomspace(20.0, 5000.0, 90)
    t = nb08.paper_tracks()["booted_sleeper", "super_elastic"]
    wave = rv.track_decay_rate(t, f, method="wavenumber")
    en29 = rv.track_decay_rate(t, f) / wave
    whole = rv.track_decay_rate(t, f, positions=nb08.FINE) / wave
    assert round(float(en29.max()), 2) == 2.30 and whole.max() < 2.0


def test_the_sound_power_assumptions_include_vertical_motion_and_one_or_incoherent_wheels():
    """Issue 20, item 7: the list of what the rail-noise estimate assumes names both."""
    nb = nbformat.read(LECTURE, as_version=4)
    text = " ".join(c.source for c in nb.cells if c.cell_type == "markdown").lower()
    assert re.search(r"vertical\s+motion", text)
    assert re.search(r"one wheel", text) and "incoherent" in text




# ---------------------------------------------------------------- issue 21, round 2 (the cold read)
def _tags(c):
    return c.get("metadata", {}).get("tags", [])


def test_no_helper_of_08_called_with_an_exercises_own_data_returns_its_answer():
    """Rule 1: nothing named in _nb08 computes an answer, with the statements' data as arguments."""
    import contextlib
    import io
    import itertools

    from railvib_lib.exercises import EXERCISES, check

    data = [0.6, 1000.0, 10.0, 80.0, 0.02, "booted_sleeper", "floating_slab", "super_elastic",
            "rail_pad", _nb08.RAIL_LOSS, _nb08._IL_TARGET]
    arg_sets = [()] + [(x,) for x in data] + list(itertools.permutations(data[:5], 2)) + [
        ("booted_sleeper", "super_elastic", 0.02, 1000.0)]
    keys = [k for k in EXERCISES if k.startswith("08.") and EXERCISES[k].kind == "numeric"]
    for name in dir(_nb08):
        obj = getattr(_nb08, name)
        if not callable(obj) or isinstance(obj, type) or getattr(obj, "__module__", "") != _nb08.__name__:
            continue
        if name in ("_design", "_rail_power_total", "_slab", "_paper", "_rail", "_il_80"):
            continue        # the property itself, and builders of another quantity (slow to call)
        for args in arg_sets:
            try:
                with contextlib.redirect_stdout(io.StringIO()):
                    value = obj(*args)
            except Exception:
                continue
            if value is None or isinstance(value, (bool, str, tuple, dict)) or callable(value):
                continue
            with contextlib.redirect_stdout(io.StringIO()):
                assert not any(check(k, value) for k in keys), f"_nb08.{name}{args} passes a check"
    assert not hasattr(_nb08, "_stiffest") and not hasattr(_nb08, "_noise_cost")


def test_the_companion_computes_08_4_only_in_a_lecturers_cell_and_cites_no_test_file():
    nb = nbformat.read(COMPANION, as_version=4)
    for c in nb.cells:
        if "lecturer" in _tags(c):
            continue
        assert "tests/" not in c.source, c.source[:120]
        assert "cost_of" not in c.source and "kp_limit" not in c.source, c.source[:120]
    assert any("kp_limit = brentq" in c.source for c in nb.cells if "lecturer" in _tags(c))


def test_the_floor_is_not_reached_by_a_rail_that_does_not_decay():
    """The undamped rail reads about twice 08.1's floor (its near field doubles |X(0)|^2)."""
    text = " ".join(s for s in (c.source for c in nbformat.read(LECTURE, as_version=4).cells))
    assert "Only a rail that does not decay reaches" not in text
    assert "barely decays" not in text
    undamped = rv.Track(rv.CHN60, rv.Layer(20e6, 1e-9), 300.0, rv.Layer(25e6, 1e-9))
    ratio = rv.track_decay_rate(undamped, 1000.0) / expected("08.1")
    assert 1.9 < ratio < 2.1
    assert "about twice the floor" in text
