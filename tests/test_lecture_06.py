"""The force into the structure of a discrete track (lecture 06), against independent routes.

``discrete_transmitted_force`` (a finite row, Green's-function superposition) and
``periodic_transmitted_force`` (an infinite row, closed form by lattice sums) are checked against:
the static limit (all the load reaches the ground), a hand-built linear system with the sleeper
masses as unknowns and a free-rail Green's function written here, each other (long rows converge to
the closed form), and the smeared continuous track at low frequency.
"""

import math
from dataclasses import replace

import numpy as np
import pytest

import railvib_lib as rv
from railvib_lib.discrete import discrete_transmitted_force, periodic_transmitted_force

L = 0.6
DAMPED_RAIL = replace(rv.CHN60, loss_factor=0.02)


def booted(n=241, rail=DAMPED_RAIL, pad=100e6, eta=0.25):
    """The paper's booted-sleeper track with the rail pad, on sleepers every 0.6 m."""
    return rv.DiscreteTrack(rail, rv.Layer(pad * L, eta), 300.0 * L, rv.Layer(25e6 * L, eta), L, n)


def euler_green(rail, f, x):
    """Free Euler beam, -(e^{-s|x|} + i e^{-i s|x|}) / (4 EI s^3); EI (1 + i eta), written here."""
    ei = rail.youngs_modulus * rail.second_moment * (1 + 1j * rail.loss_factor)
    s = (rail.density * rail.area * (2 * math.pi * f) ** 2 / ei) ** 0.25
    ax = np.abs(np.asarray(x, dtype=float))
    return -(np.exp(-s * ax) + 1j * np.exp(-1j * s * ax)) / (4 * ei * s**3)


def hand_built(track, f, a, green):
    """F_b / F from 2N unknowns (rail at the sleepers, sleeper displacements), one direct solve.

    Rail:    X_m = g(z_m - a) - sum_n g(z_m - z_n) K_p (X_n - Y_n)      (pad forces on the rail)
    Sleeper: -M w^2 Y_n = K_p (X_n - Y_n) - K_b Y_n
    F_b = sum_n K_b Y_n. No K_s, no lumping of the sleeper into the support.
    """
    z = track.positions
    n = len(z)
    w2 = (2 * math.pi * f) ** 2
    kp = track.pad.stiffness * (1 + 1j * track.pad.loss_factor)
    kb = track.bearing.stiffness * (1 + 1j * track.bearing.loss_factor)
    g = green(track.rail, f, z[:, None] - z[None, :])
    a_mat = np.zeros((2 * n, 2 * n), complex)
    a_mat[:n, :n] = np.eye(n) + kp * g
    a_mat[:n, n:] = -kp * g
    a_mat[n:, :n] = -kp * np.eye(n)
    a_mat[n:, n:] = (kp + kb - track.sleeper_mass * w2) * np.eye(n)
    rhs = np.concatenate([green(track.rail, f, z - a), np.zeros(n)])
    y = np.linalg.solve(a_mat, rhs)[n:]
    return kb * y.sum()


@pytest.mark.parametrize("fn", [discrete_transmitted_force, periodic_transmitted_force])
@pytest.mark.parametrize("beam", ["euler", "timoshenko"])
@pytest.mark.parametrize("a", [0.0, L / 2, 0.1])
def test_at_0_hz_all_the_load_reaches_the_ground(fn, beam, a):
    assert abs(fn(booted(), 0.0, load_at=a, beam=beam) - 1) < 1e-6
    assert abs(fn(booted(), 1e-3, load_at=a, beam=beam) - 1) < 1e-4


def test_at_0_hz_also_on_a_short_row():
    assert abs(discrete_transmitted_force(booted(n=5), 0.0, load_at=L / 2) - 1) < 1e-9


@pytest.mark.parametrize("f", [3.0, 45.0, 200.0, 700.0, 1500.0])
@pytest.mark.parametrize("a", [0.0, 0.2])
def test_a_few_sleepers_against_a_hand_built_linear_system(f, a):
    track = booted(n=7)
    expected = hand_built(track, f, a, euler_green)
    got = discrete_transmitted_force(track, f, load_at=a)
    assert abs(got / expected - 1) < 1e-8


@pytest.mark.parametrize("f", [45.0, 700.0, 1500.0])
def test_a_few_sleepers_timoshenko_against_a_hand_built_linear_system(f):
    track = booted(n=5)
    def green(rail, f0, x):
        x = np.abs(np.asarray(x, dtype=float))
        return rv.free_beam_green(rail, f0, x.ravel(), "timoshenko").reshape(x.shape)

    expected = hand_built(track, f, 0.15, green)
    assert abs(discrete_transmitted_force(track, f, load_at=0.15, beam="timoshenko") / expected - 1) < 1e-8


def test_finite_at_the_blocked_frequency_of_an_undamped_support():
    """k_p + k_b = M omega^2: the rail is held at the sleepers, K_s is infinite, F_b is not."""
    track = booted(n=7, eta=0.0)
    f_blocked = math.sqrt((track.pad.stiffness + track.bearing.stiffness) / track.sleeper_mass) / (2 * math.pi)
    at = discrete_transmitted_force(track, f_blocked)
    near = discrete_transmitted_force(track, f_blocked * (1 + 1e-7))
    assert np.isfinite(at) and abs(at / near - 1) < 1e-4
    assert abs(at / hand_built(track, f_blocked * (1 + 1e-9), 0.0, euler_green) - 1) < 1e-4


@pytest.mark.parametrize("beam", ["euler", "timoshenko"])
def test_long_rows_converge_to_the_closed_form(beam):
    f = np.array([300.0, 600.0, 800.0])
    for a in (0.0, L / 2):
        closed = periodic_transmitted_force(booted(), f, load_at=a, beam=beam)
        errors = [np.max(np.abs(discrete_transmitted_force(booted(n=n), f, load_at=a, beam=beam) / closed - 1))
                  for n in (121, 481, 961)]
        assert errors[2] < 1e-3 and errors[2] < errors[1] < errors[0]


@pytest.mark.parametrize("fn", [discrete_transmitted_force, periodic_transmitted_force])
@pytest.mark.parametrize("beam", ["euler", "timoshenko"])
def test_low_frequencies_tend_to_the_smeared_continuous_track(fn, beam):
    f = np.array([0.5, 2.0, 10.0])
    continuous = rv.force_ratios(rv.smeared(booted()), f)[1]
    for a in (0.0, L / 2):
        assert np.max(np.abs(fn(booted(), f, load_at=a, beam=beam) / continuous - 1)) < 1e-3


def test_the_closed_form_is_periodic_and_symmetric_in_the_load_position():
    f = np.array([200.0, 900.0])
    base = periodic_transmitted_force(booted(), f, load_at=0.2, beam="timoshenko")
    for a in (0.2 + L, -0.2, 0.2 - 3 * L):
        assert np.allclose(periodic_transmitted_force(booted(), f, load_at=a, beam="timoshenko"), base,
                           rtol=1e-10, atol=0)


def test_the_sleepers_matter_near_the_pinned_pinned_frequency():
    """Not a trivial copy of the continuous track: above a sleeper, Timoshenko rail, > 1 dB off at 600 Hz."""
    db = 20 * np.log10(abs(periodic_transmitted_force(booted(), 600.0, beam="timoshenko")
                           / rv.force_ratios(rv.smeared(booted()), 600.0)[1]))
    assert -1.6 < db < -1.2


def test_shapes_and_bad_input():
    track = booted(n=5)
    assert np.ndim(discrete_transmitted_force(track, 100.0)) == 0
    assert discrete_transmitted_force(track, [10.0, 100.0]).shape == (2,)
    assert periodic_transmitted_force(track, np.array([0.0, 10.0])).shape == (2,)
    for fn in (discrete_transmitted_force, periodic_transmitted_force):
        with pytest.raises(ValueError, match="beam"):
            fn(track, 100.0, beam="bernoulli")
        with pytest.raises(ValueError, match="frequency"):
            fn(track, -1.0)
        with pytest.raises(ValueError, match="DiscreteTrack"):
            fn(rv.paper_track("booted_sleeper"), 100.0)
        with pytest.raises(ValueError, match="load_at"):
            fn(track, 100.0, load_at=[0.0, 0.3])


# ---------------------------------------------------------------- lecture 06 after its cold read
import json
import re
from pathlib import Path

from railvib_lib.exercises.answer_key import expected
from railvib_lib.lectures import nb06

LECTURE = Path(__file__).resolve().parents[1] / "notebooks" / "06_discrete_supports.ipynb"


def _track(rail=DAMPED_RAIL, spacing=L):
    return rv.DiscreteTrack(rail, rv.Layer(100e6 * spacing, 0.25), 300.0 * spacing,
                            rv.Layer(25e6 * spacing, 0.25), spacing, 241)


def test_the_1_db_limit_does_not_depend_on_the_frequency_grid():
    """The lecture prints the Timoshenko receptance limit twice, from two grids (Sects. 6 and 7).

    Interpolated on the grids (nb06.first_above) they gave 965 and 962 Hz; refined off the grid
    (nb06.error_and_limit) they must agree to 0.5 Hz.
    """
    track = _track()
    f_pp = rv.pinned_pinned_frequency(DAMPED_RAIL, L, "timoshenko")
    grids = (np.union1d(nb06.frequency_grid(rv.CHN60, L, n=60), [600.0, 800.0]),
             np.geomspace(0.3 * f_pp, 1.05 * f_pp, 30))
    limits = [min(nb06.error_and_limit(nb06.receptance_error_db, track, grid, a, "timoshenko")[1]
                  for a in (0.0, L / 2)) for grid in grids]
    assert abs(limits[0] - limits[1]) < 0.5
    assert 955.0 < limits[0] < 975.0


def test_the_force_limit_above_a_sleeper_is_set_by_shear_not_by_f_pp():
    """Stiffening the rail in shear moves the force limit from below 0.5 f_pp to above 0.85 f_pp."""
    f = np.geomspace(100.0, 3000.0, 200)
    ratio = {}
    for name, times, beam in (("G", 1, "timoshenko"), ("G x 1e6", 1e6, "timoshenko"),
                              ("Euler", 1, "euler")):
        rail = replace(DAMPED_RAIL, shear_modulus=times * DAMPED_RAIL.shear_modulus)
        limit = nb06.error_and_limit(nb06.force_error_db, _track(rail), f, 0.0, beam)[1]
        ratio[name] = limit / rv.pinned_pinned_frequency(rail, L, beam)
    assert ratio["G"] < 0.5 < 0.85 < ratio["G x 1e6"]
    assert abs(ratio["G x 1e6"] - ratio["Euler"]) < 0.1


def _outputs_of_the_student_edition():
    """Text of every output the student edition keeps (all but the check cells')."""
    cells = json.loads(LECTURE.read_text())["cells"]
    texts = []
    for cell in cells:
        if cell["cell_type"] != "code" or "check" in cell.get("metadata", {}).get("tags", []):
            continue
        for out in cell.get("outputs", []):
            texts.append("".join(out.get("text", "")))
            texts.append("".join(out.get("data", {}).get("text/plain", "")))
    return "\n".join(texts)


def test_no_numeric_answer_is_printed_in_the_student_edition():
    """The Ex. 06.1 cut-on (5009.8 Hz) used to be printed right after the exercise."""
    text = _outputs_of_the_student_edition()
    for key, unit in (("06.1", "Hz"), ("06.5", "km/h"), ("06.4", "dB")):
        value = float(expected(key))
        for shown in {f"{value:.0f}", f"{value:.1f}", f"{value:.2f}"}:
            assert not re.search(rf"(?<![\d.]){re.escape(shown)}\s*{re.escape(unit)}", text), \
                (key, shown)


def test_figure_1_draws_every_wave_it_lists_and_figure_2_no_hidden_line():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig = nb06.dispersion_figure(rv.CHN60)
    for ax in fig.axes:
        for line in ax.get_lines():
            if not line.get_label().startswith("_"):
                assert np.isfinite(np.asarray(line.get_ydata(), float)).any(), line.get_label()
    fig2 = nb06.pinned_pinned_figure(rv.CHN60)
    labels = [line.get_label() for line in fig2.axes[0].get_lines()]
    assert not any("slope" in label for label in labels)
    plt.close("all")
