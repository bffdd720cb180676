"""railvib_lib.modes: the model results the explorer shows, against independent routes."""

import numpy as np
import pytest
import sympy as sp

import railvib_lib as rv
from railvib_lib import derivation, modes
from railvib_lib.symbols import k_b, k_p, rho_l


def random_tracks(n, seed=3):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        yield rv.Track(rv.CHN60, rv.Layer(10 ** rng.uniform(6, 9), 0.25), 10 ** rng.uniform(1, 4),
                       rv.Layer(10 ** rng.uniform(6, 9), 0.25))


def test_the_closed_form_is_the_derivation_chains_two_mass_step():
    """numpy's closed form against the sympy chain's roots of det(K - w^2 M) (lambdified here)."""
    tm = derivation.chain().two_mass
    args = (k_p, k_b, rho_l, tm.m_r)
    lower, upper = (sp.lambdify(args, e, "math") for e in (tm.lower, tm.upper))
    for track in random_tracks(40):
        x = (track.pad.stiffness, track.bearing.stiffness, track.mass, track.rail.mass_per_length)
        f1, f2 = modes.two_mass_natural_frequencies(track)
        assert f1 == pytest.approx(lower(*x) / (2 * np.pi), rel=1e-9)
        assert f2 == pytest.approx(upper(*x) / (2 * np.pi), rel=1e-9)


def test_the_mode_shapes_solve_the_eigenproblem_and_have_the_right_signs():
    for track in random_tracks(40, seed=5):
        m = modes.two_mass_modes(track)
        kp, kb = track.pad.stiffness, track.bearing.stiffness
        K = np.array([[kp, -kp], [-kp, kp + kb]])
        M = np.diag([track.rail.mass_per_length, track.mass])
        for which in ("lower", "upper"):
            w2 = (2 * np.pi * m[which]) ** 2
            shape = np.array([1.0, m[f"{which}_shape"]])
            residual = (K - w2 * M) @ shape
            assert np.abs(residual).max() < 1e-8 * np.abs(K).max()
        assert m["lower_shape"] > 0 > m["upper_shape"]  # together, then against each other


def test_the_paper_booted_sleeper_moves_against_its_rail_in_the_pad_mode():
    """The explorer's docstrings: X_s/X_r is about -0.21 (booted sleeper, rail pad)."""
    shape = modes.two_mass_modes(rv.paper_track("booted_sleeper", "rail_pad"))["upper_shape"]
    assert round(shape, 2) == -0.21


def test_no_mass_gives_nan_not_an_error():
    track = rv.paper_track()
    object.__setattr__(track, "mass", 0.0)  # bypasses validation, as a corrupted state would
    assert all(np.isnan(x) for x in modes.two_mass_natural_frequencies(track))


@pytest.mark.parametrize("support, change", [("booted_sleeper", 2.3), ("floating_slab", 2.2)])
def test_the_rail_noise_figure_is_notebook_08s(support, change):
    """The readout's rail-noise change (ISO 3095 roughness at 80 km/h, 250-2,000 Hz) is the one
    notebook 08 prints (+2.3 and +2.2 dB), from lectures/nb08.py's own band means; and a change of
    an energy sum lies between the bands' own changes (railvib_lib.decay's per-band route)."""
    from railvib_lib.lectures import nb08

    soft = modes.with_rail_damping(rv.paper_track(support, "super_elastic"))
    stiff = modes.with_rail_damping(rv.paper_track(support, "rail_pad"))
    ours = modes.rail_noise_level(soft) - modes.rail_noise_level(stiff)
    theirs = nb08.noise_total(nb08.paper_track(support, "super_elastic")) - nb08.noise_total(
        nb08.paper_track(support, "rail_pad"))
    assert ours == pytest.approx(theirs, abs=1e-9)
    assert round(ours, 1) == change
    per_band = rv.rail_sound_power_change(soft, stiff, rv.PAPER_WHEEL, bands=rv.third_octave_bands(250, 2000))
    assert per_band.min() < ours < per_band.max()


def test_the_rail_noise_level_converges_and_the_white_roughness_differs():
    soft = modes.with_rail_damping(rv.paper_track("booted_sleeper", "super_elastic"))
    stiff = modes.with_rail_damping(rv.paper_track("booted_sleeper", "rail_pad"))
    fine = modes.rail_noise_level(soft, points=400) - modes.rail_noise_level(stiff, points=400)
    assert modes.rail_noise_level(soft) - modes.rail_noise_level(stiff) == pytest.approx(fine, abs=0.02)
    white = 10 * np.log10(modes.rail_noise_power(soft) / modes.rail_noise_power(stiff))
    assert abs(white - fine) > 0.5  # the roughness matters: the readout must name it


def test_the_readout_names_its_roughness():
    from railvib_lib.explorer import Explorer

    e = Explorer()
    e.controls["pad_stiffness"].value = 20.0
    assert "ISO 3095 limit roughness at 80 km/h" in e.readout.value
    assert "+2.3 dB" in e.readout.value


# issue 24, item 10: the explorer's helpers validate as the library does
@pytest.mark.parametrize("f", [np.ma.masked_array([1.0, 2.0, 3.0], mask=[0, 1, 0]), "100", True,
                               __import__("decimal").Decimal("5")])
def test_curves_refuse_what_the_library_refuses(f):
    with pytest.raises(ValueError, match="frequency"):
        modes.curves(rv.paper_track(), f)


@pytest.mark.parametrize("points", [1, 0, 2.0, True, "16"])
def test_the_noise_figures_refuse_a_bad_number_of_points(points):
    track = modes.with_rail_damping(rv.paper_track())
    with pytest.raises(ValueError, match="points"):
        modes.rail_noise_power(track, points=points)
    with pytest.raises(ValueError, match="points"):
        modes.rail_noise_level(track, points=points)


def test_the_peak_finders_refuse_grids_they_cannot_search():
    with pytest.raises(ValueError, match="f must be a 1-D grid"):
        modes.track_peaks(rv.paper_track(), [100.0, 200.0])
    with pytest.raises(ValueError, match="one length"):
        modes.upper_mode_peak([1.0, 2.0, 3.0], [1.0, 2.0], rv.paper_track())


# The presets DEFAULT_FREQUENCIES and DECAY_FREQUENCIES cannot be made writeable again:
# tests/test_hardening_round2.py, test_a_preset_cannot_be_made_writeable_again.


def test_extreme_tracks_give_finite_frequencies_or_a_value_error():
    """issue 24, item 9: a mass of 1e300 used to overflow in the lambdified expression."""
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        heavy = rv.Track(rv.CHN60, rv.Layer(1e8, 0.25), 1e300, rv.Layer(2.5e7, 0.25))
        lower, upper = modes.two_mass_natural_frequencies(heavy)
        assert 0 < lower < 1e-100  # the sleeper barely moves ...
        held = np.sqrt(1e8 / rv.CHN60.mass_per_length) / (2 * np.pi)
        assert upper == pytest.approx(held, rel=1e-12)  # ... so the rail bounces on a held pad
        extreme = rv.Track(rv.CHN60, rv.Layer(1e300, 0.25), 1e-300, rv.Layer(1e300, 0.25))
        with pytest.raises(ValueError, match="out of floating-point range.*rho_l"):
            modes.two_mass_natural_frequencies(extreme)
