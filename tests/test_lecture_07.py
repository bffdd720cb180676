"""Lecture 07 and its companion: the items of issue 20 for notebook 07 stay fixed."""

import json
import re
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import sympy as sp  # noqa: E402

import railvib_lib as rv  # noqa: E402
from railvib_lib import derivation  # noqa: E402
from railvib_lib.lectures import nb07  # noqa: E402

ROOT = Path(__file__).parent.parent / "notebooks"
LECTURE = ROOT / "07_insertion_loss.ipynb"
COMPANION = ROOT / "checks" / "07_insertion_loss_checks.ipynb"


def cells(path):
    return [("".join(c["source"]), c) for c in json.loads(path.read_text())["cells"]]


def section(path, heading):
    """The markdown of the cell that opens ``heading``."""
    return next(s for s, c in cells(path) if c["cell_type"] == "markdown" and s.startswith(heading))


def test_the_site_level_is_drawn_on_the_bars_at_the_value_the_text_states():
    text = section(LECTURE, "## 6.")
    stated = re.search(r"seldom exceed about (\d+) dB", text)
    assert stated, "section 6 no longer states the level measured on site"
    code = next(s for s, c in cells(LECTURE) if c["cell_type"] == "code" and "site =" in s)
    drawn = float(re.search(r"site = ([\d.]+)", code).group(1))
    assert drawn == float(stated.group(1))
    assert "site if" in code or "site)" in code, "the site level is not passed to the bar chart"
    fig, ax = plt.subplots()
    nb07.bar_chart(ax, [np.array([1.0, -1.0])], ["x"], np.array([10.0, 12.5]), "t", site_level=drawn)
    lines = [ln for ln in ax.get_lines() if ln.get_linestyle() == "--"]
    assert lines and np.allclose(lines[0].get_ydata(), drawn)
    assert "general knowledge" in lines[0].get_label()
    plt.close(fig)


def test_the_upper_bound_lists_the_axle_load_the_axles_and_the_flat_roughness():
    text = section(LECTURE, "## 6.").lower()
    assert "quasi-static axle load" in text and "20 hz" in text
    assert "axles" in text and "interact through the rail" in text
    assert "held flat" in text
    assert "flat alternative" in section(LECTURE, "The library reads the table").lower()
    # the cell that shows the flat alternative's effect
    assert any("flat_spectrum()" in s and "real_roughness_insertion_loss" in s
               for s, c in cells(LECTURE) if c["cell_type"] == "code")


def test_the_flat_spectrum_holds_the_40_cm_level():
    bands = rv.third_octave_bands(10, 1000)
    flat = rv.roughness_band_levels(bands, 120 / 3.6, nb07.flat_spectrum())
    table = rv.roughness_band_levels(bands, 120 / 3.6)
    assert np.allclose(np.where(np.isnan(table), 17.1, table), flat)


def test_the_companion_checks_the_band_level_and_the_insertion_loss_without_the_function_under_test():
    sources = [s for s, c in cells(COMPANION) if c["cell_type"] == "code"]
    brute = next(s for s in sources if "brute =" in s)
    trap = next(s for s in sources if "il_trap" in s)
    cell = next(s for s in sources if "def h_chain" in s)
    chain_def = cell[cell.index("def h_chain"):].split("\n\n")[0]      # the function alone
    assert "derivation.evaluate" in chain_def and "transfer_function(" not in chain_def
    for s in (brute, trap):
        assert "h_chain" in s and "transfer_function(" not in s
    # and the lecture no longer labels a check "verified"
    assert not any("verify(" in s for s, c in cells(LECTURE) if c["cell_type"] == "code")


def test_the_eq2_check_can_fail():
    z = derivation.z

    def z_orders(eq):
        return sorted({d.variables.count(z) for d in eq.atoms(sp.Derivative)})

    c = derivation.chain()
    assert z_orders(c.eq2) == [0] and z_orders(derivation.PRINTED_READ[2]) == [0]
    d_l = sp.Symbol("D_l", positive=True)
    _, with_bending = derivation.eq1_eq2(c.lagrangian - d_l / 2 * derivation.x_s.diff(z, 2) ** 2)
    assert 4 in z_orders(with_bending)
    assert any("eq1_eq2(slab_energy)" in s for s, c in cells(COMPANION) if c["cell_type"] == "code")


# ---------------------------------------------------------------- the cold read of the split lecture


def lecture_outputs():
    return "\n".join("".join(o.get("text", "")) for s, c in cells(LECTURE) if c["cell_type"] == "code"
                     for o in c.get("outputs", []))


def prose():
    return "\n".join(s for s, c in cells(LECTURE) if c["cell_type"] == "markdown"
                     and "solution" not in c.get("metadata", {}).get("tags", []))


def test_no_output_of_the_lecture_prints_a_fastener_that_answers_exercise_07_4():
    from railvib_lib.exercises import EXERCISES
    design = EXERCISES["07.4"].judge
    printed = {float(x) for x in re.findall(r"(\d+(?:\.\d+)?)\s*MN/m²", lecture_outputs())}
    assert printed, "the lecture no longer prints any fastener stiffness: the test is blind"
    assert not [kp for kp in printed if design(kp * 1e6)[0]], "an output answers Exercise 07.4"


def test_each_series_of_the_bars_has_its_own_red_legend_entry():
    fig, ax = plt.subplots()
    nb07.bar_chart(ax, [np.array([1.0, -1.0]), np.array([-1.0, 1.0])], ["a", "b"],
                   np.array([10.0, 12.5]), "t")
    red = [h for h in ax.get_legend().legend_handles if "IL < 0" in h.get_label()]
    assert [h.get_label().split(":")[0] for h in red] == ["a", "b"]
    assert red[0].get_alpha() != red[1].get_alpha()
    plt.close(fig)


def test_the_stated_change_of_the_insertion_loss_with_a_flat_roughness_is_computed():
    m = re.search(r"insertion loss changes by (?:only )?([−-]\d\.\d) to \+(\d\.\d) dB on both supports",
                  section(LECTURE, "## 6."))
    assert m, "section 6 no longer states the signed range of the change on both supports"
    bands, flat = rv.third_octave_bands(10, 1000), nb07.flat_spectrum()
    change = []
    for s in rv.SUPPORTS:
        se, pad = rv.paper_track(s, "super_elastic"), rv.paper_track(s, "rail_pad")
        for v in (60 / 3.6, 80 / 3.6, 120 / 3.6):
            il = [nb07.real_roughness_insertion_loss(se, pad, rv.PAPER_WHEEL, bands, v, spectrum=r)
                  for r in (flat, rv.ISO3095_ROUGHNESS_LIMIT)]
            change.append(il[0] - il[1])
    lo, hi = float(m.group(1).replace("−", "-")), float(m.group(2))
    assert (lo, hi) == (round(min(c.min() for c in change), 1), round(max(c.max() for c in change), 1))


def test_the_amplification_against_direct_fixation_ends_where_the_prose_says():
    text = prose()
    m = re.search(r"only up\s+to the (\d+) Hz \(booted sleeper\) and (\d+) Hz bands \(slab\)", text)
    assert m, "section 5 no longer says where the amplification ends"
    bands = rv.third_octave_bands(10, 1000)
    reference = rv.Track(rv.CHN60, rv.Layer(100e6, 0.25), 0.0, rv.Layer(1e12, 0.0))
    last = [bands[0][rv.insertion_loss(rv.paper_track(s, "rail_pad"), reference, rv.PAPER_WHEEL,
                                       bands) < 0].max() for s in rv.SUPPORTS]
    assert [float(m.group(1)), float(m.group(2))] == last
    assert "amplify below $f_n$" not in text


def test_the_paper_is_quoted_as_printed():
    text = " ".join(prose().split())
    assert ("at certain frequencies in the low frequency region the forces transmitted to the "
            "infrastructure could become a bit larger") in text
    assert "a bit larger at certain low frequencies" not in text


def test_the_quasi_static_load_is_compared_with_the_dynamic_level_at_20_hz():
    text = " ".join(section(LECTURE, "## 6.").split())
    assert "dominate below about 20 Hz" not in text
    m = re.search(r"(\d+\.\d) to (\d+\.\d) dB \(60 km/h\) and (\d+\.\d) to (\d+\.\d) dB \(120 km/h\)", text)
    assert m, "section 6 no longer states the quasi-static load's distance below the dynamic level"
    bands = rv.third_octave_bands(10, 1000)
    j = list(bands[0]).index(20)
    for speed, (a, b) in ((60 / 3.6, m.group(1, 2)), (120 / 3.6, m.group(3, 4))):
        gap = [rv.band_force_levels(tr, rv.PAPER_WHEEL, bands, speed, extrapolate=True)[j]
               - nb07.quasi_static_band_levels(tr, bands, speed)[j]
               for tr in (rv.paper_track(s, p) for s in rv.SUPPORTS for p in rv.FASTENERS)]
        assert (float(a), float(b)) == (round(min(gap), 1), round(max(gap), 1))


def test_the_exercises_ask_for_the_precision_the_model_deserves_and_say_their_units():
    statements = {s[:15]: s for s, c in cells(LECTURE)
                  if c["cell_type"] == "markdown" and s.startswith("**Exercise 07.")}
    assert len(statements) == 5
    assert not any("two decimals" in s for s in statements.values())
    assert "from its lower to its upper edge" not in statements["**Exercise 07.1"]
    assert "10^{-12}" in statements["**Exercise 07.3"] and "N/m" in statements["**Exercise 07.3"]
    assert "$m_r = \\rho_rA_r$" in prose()


def test_the_damper_drags_the_bogie_and_its_loss_lowers_the_peak():
    slab, w = rv.paper_track("floating_slab", "rail_pad"), rv.PAPER_WHEEL
    rigid = nb07.low_peak(slab, rv.Wheel(w.mass + w.bogie_mass))
    assert nb07.low_peak_mass(slab, w) < rigid < nb07.low_peak_mass(slab, w, in_phase_only=True)
    assert abs(nb07.low_peak_mass(slab, w) - nb07.low_peak(slab, w)) < 0.002
    assert abs(nb07.bogie_drag(w, 0.0) - 1) < 1e-12          # at rest the bogie moves with the wheel




# ---------------------------------------------------------------- issue 21, round 2 (the cold read)
def _tags(c):
    return c.get("metadata", {}).get("tags", [])


def test_no_helper_of_07_called_with_an_exercises_own_data_returns_its_answer():
    """Rule 1: nothing named in _nb07 computes an answer, with the statements' data as arguments."""
    import contextlib
    import io
    import itertools

    from railvib_lib.exercises import EXERCISES, _nb07, check

    w = rv.PAPER_WHEEL
    heavy = rv.Wheel(w.mass, 2 * w.bogie_mass, w.suspension_stiffness, w.suspension_damping,
                     w.contact_stiffness)
    data = [120.0, 40.0, 100.0, 250.0, 80.0, 2.0, 1.0, 9.0, 3.5e-3, "floating_slab",
            "super_elastic", "booted_sleeper", "rail_pad", heavy, w]
    arg_sets = [()] + [(x,) for x in data] + list(itertools.permutations(data[:6], 2)) + [
        ("floating_slab", "super_elastic", 80.0, 80.0), (120.0, 40.0, 2.0)]
    keys = [k for k in EXERCISES if k.startswith("07.")]
    for name in dir(_nb07):
        obj = getattr(_nb07, name)
        if not callable(obj) or isinstance(obj, type) or getattr(obj, "__module__", "") != _nb07.__name__:
            continue
        for args in arg_sets:
            try:
                with contextlib.redirect_stdout(io.StringIO()):
                    value = obj(*args)
            except Exception:
                continue
            if value is None or isinstance(value, (bool, str, tuple, dict)) or callable(value):
                continue
            with contextlib.redirect_stdout(io.StringIO()):
                assert not any(check(k, value) for k in keys), f"_nb07.{name}{args} passes a check"


def test_07_4_never_prints_a_failing_deflection_or_loss_as_if_it_passed():
    from scipy.optimize import brentq

    from railvib_lib.exercises import EXERCISES, _nb07

    kp_limit = brentq(lambda kp: _nb07._static_deflection(kp) - 3.5e-3, 1e6, 1e9, xtol=1e-3)
    ok, message = EXERCISES["07.4"].judge(kp_limit * (1 - 1e-4))      # sinks a hair over 3.5 mm
    assert not ok
    sunk = float(re.search(r"sinks ([\d.]+) mm", message).group(1))
    assert sunk > 3.5, message
    assert "more than 3.5 mm" not in message
    for value, limit, above in ((3.5004, 3.5, True), (8.996, 9.0, False), (3.6, 3.5, True)):
        printed = float(_nb07._past(value, limit, above))
        assert (printed > limit) == above


def test_the_design_conflict_of_07_4_is_in_the_lecturers_cells_only():
    """Rules 4 and 5: the cells that compute the softest fastener within the limit (it passes 07.4)
    and that show that no fastener meets both (07.4's written part) are tagged lecturer."""
    for path in (LECTURE, COMPANION):
        for s, c in cells(path):
            if any(x in s for x in ("kp_at_limit", "no fastener meets both", "at best 10.5 dB",
                                    "fails the limit")):
                assert "lecturer" in _tags(c), f"{path.name}: {s[:80]!r}"
    headings = [s for s, c in cells(LECTURE) if c["cell_type"] == "markdown" and s.startswith("## 5.")]
    assert len(headings) == 1
    assert not any("lecturer" in _tags(c) for s, c in cells(LECTURE) if s.startswith("## 5."))


def test_07_1s_written_answer_is_not_printed_for_120_km_h():
    """Rule 5: the line "120 km/h ... first covered band 100 Hz" answered 07.1's written part."""
    for s, c in cells(LECTURE):
        for out in c.get("outputs", []):
            text = "".join(out.get("text", ""))
            assert not re.search(r"120 km/h: the 40 cm end", text)
            assert "first covered band 100 Hz" not in text
