"""Issue 24, the left-overs: regression tests that failed on the code before them.

* free_beam_green took x only as a number or a 1-D array (a 2-D x was refused);
* T_F and |F_pad/F| were refused above about 1e33 Hz ("out of range") although their
  arithmetic allows any frequency once the inertias are scaled out: they now return their
  high-frequency limits, which are checked against closed forms computed here;
* found while checking the README's "bad input" list: modes took a track that is not a Track
  (AttributeError) and divided by a zero mass (ZeroDivisionError); moving took any speed (NaN
  with RuntimeWarnings from about 1e16 m/s); impact's impulse responses took any dt (a
  MemoryError, or numpy's "Maximum allowed size exceeded").
"""

import math
import warnings

import numpy as np
import pytest

import railvib_lib as rv
from railvib_lib import CHN60, Layer, Track, impact, modes


@pytest.fixture(autouse=True)
def no_runtime_warnings():
    """As with ``-W error``: a RuntimeWarning (overflow, invalid value) fails the test."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        yield


# --------------------------------------------------------------------------- free_beam_green, any x
F = np.array([10.0, 100.0, 1000.0])
X2 = np.array([[0.0, 0.5, -1.5], [2.0, 3.5, 7.0]])  # m; a 2-D grid of positions


@pytest.mark.parametrize("beam", ["euler", "timoshenko"])
def test_free_beam_green_takes_a_2d_x_as_the_1d_call_reshaped(beam):
    got = rv.free_beam_green(CHN60, F, X2, beam)
    assert got.shape == F.shape + X2.shape
    flat = rv.free_beam_green(CHN60, F, X2.ravel(), beam)
    np.testing.assert_array_equal(got, flat.reshape(F.shape + X2.shape))
    # a number f: the shape of x; a 3-D x; a 0-d x
    np.testing.assert_array_equal(rv.free_beam_green(CHN60, 100.0, X2, beam),
                                  flat[1].reshape(X2.shape))
    assert rv.free_beam_green(CHN60, F, np.ones((2, 1, 4)), beam).shape == (3, 2, 1, 4)
    assert rv.free_beam_green(CHN60, F, np.array(0.5), beam).shape == F.shape


def test_free_beam_green_at_one_point_of_a_2d_x_is_the_closed_form():
    f, x = 100.0, X2[1, 2]  # 7 m
    ei, m = CHN60.youngs_modulus * CHN60.second_moment, CHN60.density * CHN60.area
    s = ((2 * math.pi * f) ** 2 * m / ei) ** 0.25
    closed = -(math.exp(-s * x) + 1j * complex(math.cos(s * x), -math.sin(s * x))) / (4 * ei * s**3)
    got = rv.free_beam_green(CHN60, [f], X2)[0, 1, 2]
    assert got == pytest.approx(closed, rel=1e-12)


@pytest.mark.parametrize("x,match", [
    (np.array([[0.0, np.nan]]), r"position x must be a finite distance .*\(in m\); got nan m"),
    ([[0.0, 1.0], [2.0]], r"position x must be a number or an array of positions"),
    ([["a", "b"]], r"position x must be .*got text"),
    (np.ma.masked_array([[1.0, 2.0]], mask=[[0, 1]]), r"position x must be plain numbers, not a"),
])
def test_free_beam_green_still_checks_x_of_any_shape(x, match):
    with pytest.raises(ValueError, match=match):
        rv.free_beam_green(CHN60, 10.0, x)


def test_the_track_functions_still_take_z_only_as_a_number_or_1d():
    """A decision, not a fix: rail_receptance and relatives keep their 1-D z (documented)."""
    with pytest.raises(ValueError, match=r"position z must be a number or a 1-D array .*\(2, 3\)"):
        rv.rail_receptance(rv.paper_track(), 10.0, X2)


# ------------------------------------------------------------------------ T_F at huge frequencies
M_R = CHN60.density * CHN60.area  # kg/m


def _limits(track, f):
    """|k_p k_b| / (m_r rho_l omega^4) and |k_p| / (m_r omega^2), for constant-stiffness layers."""
    kp = abs(complex(track.pad.stiffness, track.pad.stiffness * track.pad.loss_factor))
    kb = abs(complex(track.bearing.stiffness, track.bearing.stiffness * track.bearing.loss_factor))
    w2 = (2 * math.pi * f) ** 2
    return kp * kb / (M_R * track.mass * w2) / w2, kp / (M_R * w2)


@pytest.mark.parametrize("support", ["booted_sleeper", "floating_slab"])
@pytest.mark.parametrize("f", [1e33, 3e33, 1e40, 1e60])
def test_the_force_ratios_at_a_huge_frequency_are_their_limits(support, f):
    track = rv.paper_track(support)
    t_f, pad = _limits(track, f)
    assert rv.force_transmissibility(track, f) == pytest.approx(t_f, rel=1e-12)
    assert rv.pad_force_transmissibility(track, [f])[0] == pytest.approx(pad, rel=1e-12)
    pad_c, bearing_c = rv.force_ratios(track, f)
    assert pad_c.real < 0 and bearing_c.real > 0  # -k_p / (m_r w^2) and k_p k_b / (m_r rho_l w^4)


def test_the_force_ratios_are_continuous_where_the_scaled_form_takes_over():
    track = rv.paper_track()
    edge = math.sqrt(1e70 / track.mass) / (2 * math.pi)  # rho_l omega^2 = 1e70 N/m^2: 9.2e32 Hz
    f = edge * np.array([1 - 1e-9, 1 + 1e-9])
    np.testing.assert_allclose(rv.force_transmissibility(track, f), _limits(track, f)[0],
                               rtol=1e-12)


def test_the_force_ratios_fall_to_zero_where_their_limit_is_below_the_smallest_float():
    track = rv.paper_track()
    f = np.array([1e100, 1e200, 1e300])
    assert np.all(rv.force_transmissibility(track, f) == 0.0)  # below 1e-300 from about 1e83 Hz
    pad = rv.pad_force_transmissibility(track, f)  # below it from about 1e164 Hz
    assert pad[0] == pytest.approx(_limits(track, 1e100)[1], rel=1e-12) and pad[0] > 0
    assert np.all(pad[1:] == 0.0)


def test_without_a_mass_layer_the_ratios_tend_to_the_series_stiffness_over_the_rail_inertia():
    track = Track(CHN60, Layer(1e8, 0.25), 0.0, Layer(25e6, 0.25))
    f = 1e40
    kp, kb = 1e8 * (1 + 0.25j), 25e6 * (1 + 0.25j)
    limit = abs(kp * kb / (kp + kb)) / (M_R * (2 * math.pi * f) ** 2)
    assert rv.force_transmissibility(track, f) == pytest.approx(limit, rel=1e-12)
    assert rv.pad_force_transmissibility(track, f) == pytest.approx(limit, rel=1e-12)


def test_the_receptances_at_a_huge_frequency_are_still_refused_naming_f():
    with pytest.raises(ValueError, match=r"f = 1e\+40 Hz is out of range"):
        rv.rail_receptance(rv.paper_track(), 1e40)


# --------------------------------------------------------------------------- found for the README
@pytest.mark.parametrize("fn", [modes.two_mass_modes, modes.two_mass_natural_frequencies,
                                modes.with_rail_damping,
                                lambda t: modes.upper_mode_peak([1.0, 2.0], [0.0, 1.0], t)])
def test_modes_refuse_a_track_that_is_not_a_track_by_name(fn):
    with pytest.raises(ValueError, match=r"track must be a railvib_lib.Track.*got track = None"):
        fn(None)


def test_track_peaks_without_a_mass_layer_has_no_mass_spring_estimate():
    peaks = modes.track_peaks(Track(CHN60, Layer(1e8, 0.25), 0.0, Layer(25e6, 0.25)))
    assert math.isnan(peaks["mass_spring_estimate"]) and math.isnan(peaks["two_mass_estimate"])


@pytest.mark.parametrize("call", [
    lambda v: rv.moving_load_deflection(rv.paper_track(), v, 0.0),
    lambda v: rv.dynamic_amplification(rv.paper_track(), [20.0, v]),
    lambda v: rv.moving_contact_receptance(rv.paper_track(), 100.0, v),
])
@pytest.mark.parametrize("v", [1e16, 1e300])
def test_a_speed_faster_than_light_is_refused_by_name(call, v):
    with pytest.raises(ValueError, match=r"speed must be at most the speed of light, 299792458"):
        call(v)


def test_the_speed_of_light_itself_is_still_computed():
    x = rv.moving_load_deflection(rv.paper_track(), rv.moving.MAX_SPEED, 0.0)
    assert np.isfinite(x) and 0 < abs(x) < rv.moving_load_deflection(rv.paper_track(), 0.0, 0.0)


@pytest.mark.parametrize("fn,dt,duration", [(impact.rail_impulse_response, 1e-12, 0.1),
                                            (impact.bearing_impulse_response, 1e-36, 1e-34)])
def test_an_impulse_response_window_too_long_for_memory_is_refused_naming_dt(fn, dt, duration):
    with pytest.raises(ValueError, match=rf"dt = {dt:g} s is too small .* give dt >= 2.38e-07 s"):
        fn(rv.paper_track(), dt, duration)


def test_impulse_response_refuses_n_beyond_the_window_limit():
    with pytest.raises(ValueError, match=r"n must be an even whole number .* at most 4194304"):
        impact.impulse_response(lambda f: np.ones_like(f, dtype=complex), 1e-3, 2**40)
