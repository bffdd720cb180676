"""The wheel flat in the time domain (railvib_lib/impact.py, issue 23, items 3-4).

Against independent routes.

Every reference here is a closed form typed in the test, a frequency-domain result of the library's
Eq. (17) (a different method from the time stepping), a conservation law, or a limit.
"""

import math

import numpy as np
import pytest

import railvib_lib as rv
from railvib_lib import impact as im

W = rv.PAPER_WHEEL
P0 = 70e3
BOOTED = rv.paper_track("booted_sleeper", "rail_pad")
SLAB_SOFT = rv.paper_track("floating_slab", "super_elastic")


# ------------------------------------------------------------------ the contact and the flat
def test_hertz_constant_linearises_to_the_papers_k_h():
    c_h = im.hertz_constant(1.14e9, P0)
    delta0 = (P0 / c_h) ** (2 / 3)
    assert delta0 == pytest.approx(3 * P0 / (2 * 1.14e9), rel=1e-12)  # k_H = 3 P0 / (2 delta_0)
    h = 1e-9
    slope = c_h * ((delta0 + h) ** 1.5 - (delta0 - h) ** 1.5) / (2 * h)
    assert slope == pytest.approx(1.14e9, rel=1e-7)


def test_flat_profile_is_the_haversine_dip():
    x = np.array([-0.01, 0.0, 0.0125, 0.025, 0.0375, 0.05, 0.06])
    r = im.flat_profile(x, 1e-3, 0.05)
    np.testing.assert_allclose(r, [0, 0, -0.5e-3, -1e-3, -0.5e-3, 0, 0], atol=1e-15)


# ------------------------------------------------------------------ impulse responses, causality
def test_impulse_response_of_an_oscillator_matches_its_closed_form():
    m, k, c = 2.0, 8e5, 200.0  # zeta = 0.08: decayed (e^-33) before the 0.66 s window wraps
    w_n = math.sqrt(k / m)
    zeta = c / (2 * math.sqrt(k * m))
    w_d = w_n * math.sqrt(1 - zeta**2)
    def receptance(f):
        w = 2 * np.pi * f
        return 1 / (k - m * w**2 + 1j * w * c)

    t, h = im.impulse_response(receptance, 1e-5, 2**16)
    pos = (t > 0) & (t < 0.2)
    exact = np.exp(-zeta * w_n * t[pos]) * np.sin(w_d * t[pos]) / (m * w_d)
    assert np.max(np.abs(h[pos] - exact)) < 1e-3 * np.max(np.abs(exact))
    assert np.max(np.abs(h[t < -1e-3])) < 1e-3 * np.max(np.abs(exact))  # causal


def test_rail_impulse_response_integrates_to_the_winkler_static_receptance():
    ct = im.causal_track(BOOTED)
    dt = 2e-5
    t, h = im.rail_impulse_response(ct, dt, 0.2)
    kf = 100e6 * 25e6 / 125e6  # Eq. (4) at 0 Hz: the pad and the bearing in series
    beta = (kf / (4 * rv.CHN60.bending_stiffness)) ** 0.25
    assert h.sum() * dt == pytest.approx(beta / (2 * kf), rel=1e-6)  # beam on a Winkler foundation
    _, hb = im.bearing_impulse_response(ct, dt, 0.2)
    assert hb.sum() * dt == pytest.approx(1.0, rel=1e-9)  # statically the bearing carries the load


def test_causality_viscous_equivalent_causal_hysteretic_not():
    ct = im.causal_track(BOOTED)
    fractions = []
    for dt in (4e-5, 1e-5):
        t, h = im.rail_impulse_response(ct, dt, 0.1)
        fractions.append(np.abs(h[t < 0]).max() / np.abs(h).max())
        assert np.abs(h[t < -1e-3]).max() < 1e-3 * np.abs(h).max()
    # what remains before t = 0 is the sampling's ringing at the sqrt(t) start:
    # it halves when dt is quartered
    assert fractions[1] == pytest.approx(fractions[0] / 2, rel=0.05) and fractions[0] < 0.015
    t, h = im.rail_impulse_response(BOOTED, 1e-5, 0.1)  # the paper's hysteretic layers
    assert np.abs(h[t < -1e-3]).max() > 0.03 * np.abs(h).max()  # 30 times the causal bound above


def test_causal_track_has_the_papers_loss_at_each_resonance():
    ct = im.causal_track(BOOTED)
    modes = rv.modes.two_mass_modes(BOOTED)
    kp = ct.pad.dynamic_stiffness(modes["upper"])
    kb = ct.bearing.dynamic_stiffness(modes["lower"])
    assert kp == pytest.approx(100e6 * (1 + 0.25j), rel=1e-12)
    assert kb == pytest.approx(25e6 * (1 + 0.25j), rel=1e-12)
    # its contact force (Eq. 17) stays within 3.5 dB of the paper's hysteretic track, 10 Hz - 2 kHz
    f = rv.third_octave_bands(10, 2000)[0]
    for track in (BOOTED, SLAB_SOFT):
        causal = rv.interaction_force(im.causal_track(track), W, f)
        ratio = np.abs(causal / rv.interaction_force(track, W, f))
        assert np.all(np.abs(20 * np.log10(ratio)) < 3.5)


# ------------------------------------------------------------------ the checks
def test_static_load_is_carried_without_roughness():
    dt = 2e-5
    hist = im.contact_history(BOOTED, W, np.zeros(2000), dt, static_load=P0)
    np.testing.assert_allclose(hist.contact_force, P0, rtol=1e-12)
    np.testing.assert_allclose(hist.bearing_force, P0, rtol=1e-9)
    kf = 100e6 * 25e6 / 125e6
    beta = (kf / (4 * rv.CHN60.bending_stiffness)) ** 0.25
    np.testing.assert_allclose(hist.rail_displacement, P0 * beta / (2 * kf), rtol=1e-9)
    np.testing.assert_allclose(hist.wheel_displacement - hist.rail_displacement,
                               3 * P0 / (2 * 1.14e9), rtol=1e-9)


@pytest.mark.parametrize("contact, track", [("linear", BOOTED), ("hertz", SLAB_SOFT)])
def test_sinusoidal_roughness_reproduces_eq17_in_the_steady_state(contact, track):
    """A 0.1 um sinusoid, ramped on over 50 ms; the last 0.15 s of 0.4 s fitted by a sinusoid."""
    dt, duration, amp = 4e-5, 0.4, 1e-7
    t = np.arange(int(duration / dt)) * dt
    ramp = 0.5 - 0.5 * np.cos(np.pi * np.clip(t / 0.05, 0, 1))
    late = t > duration - 0.15
    for f0 in (50.0, 150.0, 500.0):
        rough = amp * ramp * np.sin(2 * np.pi * f0 * t)
        hist = im.contact_history(track, W, rough, dt, contact=contact)
        basis = np.column_stack([np.cos(2 * np.pi * f0 * t[late]), np.sin(2 * np.pi * f0 * t[late]),
                                 np.ones(late.sum()), t[late]])
        coef = np.linalg.lstsq(basis, hist.contact_force[late] - P0, rcond=None)[0]
        eq17 = abs(rv.interaction_force(im.causal_track(track), W, f0, amp))
        assert math.hypot(coef[0], coef[1]) == pytest.approx(eq17, rel=0.01)


def test_a_small_flat_with_linear_contact_is_eq17_over_all_frequencies():
    """The whole transient against the inverse FFT of Eq. (17) applied to the flat's spectrum."""
    ct = im.causal_track(SLAB_SOFT)
    hist = im.impact_force(SLAB_SOFT, W, 80 / 3.6, 1e-6, 0.05, 0.2, contact="linear")
    n, big = hist.t.size, 1 << 18
    r = np.zeros(big)
    r[:n] = hist.roughness
    f = np.fft.rfftfreq(big, hist.dt)
    reference = np.fft.irfft(rv.interaction_force(ct, W, f, np.fft.rfft(r)), big)[:n]
    dyn = hist.contact_force - P0
    assert np.max(np.abs(dyn - reference)) < 0.01 * np.max(np.abs(reference))
    spectrum = rv.interaction_force(ct, W, f, np.fft.rfft(r)) * rv.force_ratios(ct, f)[1]
    fb = np.fft.irfft(spectrum, big)[:n]
    assert np.max(np.abs(hist.bearing_force - P0 - fb)) < 0.01 * np.max(np.abs(fb))


def test_momentum_balance_over_an_impact():
    """The impulse of F - P0 equals the loss of the wheel's and bogie's momentum, at every step."""
    hist = im.impact_force(BOOTED, W, 80 / 3.6, 1e-3, 0.05, 0.2)
    force = hist.contact_force
    impulse = np.concatenate([[0.0], np.cumsum(0.5 * (force[1:] + force[:-1]) - P0)])
    impulse *= hist.dt
    momentum = W.mass * hist.wheel_velocity + W.bogie_mass * hist.bogie_velocity
    np.testing.assert_allclose(impulse, -momentum, atol=1e-9 * np.abs(impulse).max())
    assert np.abs(impulse).max() > 1.0  # an impact worth checking: over 1 N s


def test_wheel_loses_contact_and_the_force_never_pulls():
    hist = im.impact_force(BOOTED, W, 120 / 3.6, 1e-3, 0.05, 0.2)
    assert hist.contact_lost and hist.contact_force.min() == 0.0
    linear = im.impact_force(BOOTED, W, 120 / 3.6, 1e-3, 0.05, 0.2, contact="linear")
    assert linear.contact_force.min() < -P0  # the linear spring would pull the wheel down


def test_time_step_converges():
    peaks = [im.impact_force(BOOTED, W, 80 / 3.6, 1e-3, 0.05, 0.1, dt=dt).peak_force
             for dt in (2.4e-5, 1.2e-5, 6e-6)]
    assert abs(peaks[1] - peaks[2]) < abs(peaks[0] - peaks[1])  # the error shrinks
    assert peaks[0] == pytest.approx(peaks[2], rel=0.005)


def test_record_length_and_window_converge(monkeypatch):
    bands = rv.third_octave_bands(10, 1000)
    short = im.impact_force(BOOTED, W, 80 / 3.6, 1e-3, 0.05, 0.2)
    long = im.impact_force(BOOTED, W, 80 / 3.6, 1e-3, 0.05, 0.4)
    lv_short = im.band_levels(short.t, short.bearing_force - P0, bands)
    lv_long = im.band_levels(long.t, long.bearing_force - P0, bands)
    np.testing.assert_allclose(lv_short, lv_long, atol=0.2)
    monkeypatch.setattr(im, "MIN_WINDOW", 4.0)  # a longer impulse-response window
    wide = im.impact_force(BOOTED, W, 80 / 3.6, 1e-3, 0.05, 0.2)
    np.testing.assert_allclose(wide.contact_force, short.contact_force, rtol=1e-6)


def test_peak_impact_force_is_the_maximum_of_each_history():
    speeds = np.array([40.0, 120.0]) / 3.6
    table = im.peak_impact_force(BOOTED, W, speeds, 1e-3, 0.05, 0.2)
    for i, v in enumerate(speeds):
        hist = im.impact_force(BOOTED, W, v, 1e-3, 0.05, 0.2)
        assert table["peak_force"][i] == hist.contact_force.max()
        assert table["peak_bearing_force"][i] == hist.bearing_force.max()
    assert np.all(table["ratio"] > 1)


# ------------------------------------------------------------------ band levels
def test_band_levels_of_an_exponential_decay_match_the_closed_form():
    a, dt = 50.0, 1e-5  # omega dt <= 0.06 at 1 kHz: the sampled spectrum is the continuous one
    t = np.arange(50000) * dt
    x = np.exp(-a * t)
    x[0] = 0.5  # the trapezoid's half weight at the jump, as the closed form integrates
    centres, lower, upper = rv.third_octave_bands(10, 1000)
    exact = (np.arctan(2 * np.pi * upper / a) - np.arctan(2 * np.pi * lower / a)) / (np.pi * a)
    levels = im.band_levels(t, x, (centres, lower, upper))
    np.testing.assert_allclose(levels, 10 * np.log10(exact), atol=0.05)


def test_band_levels_hold_the_energy_parseval():
    dt = 1e-4
    t = np.arange(5000) * dt
    rng = np.random.default_rng(1)
    x = rng.standard_normal(t.size)
    bands = (np.array([2500.0]), np.array([1e-9]), np.array([0.5 / dt]))
    assert 10 ** (im.band_levels(t, x, bands)[0] / 10) == pytest.approx(np.sum(x**2) * dt,
                                                                         rel=2e-3)


# ------------------------------------------------------------------ refusals
@pytest.mark.parametrize("kwargs, words", [
    ({"speed": -10.0}, "speed"),
    ({"speed": float("nan")}, "speed"),
    ({"flat_depth": 0.06}, "deeper than it is long"),
    ({"duration": 0.01}, "too short"),
    ({"dt": 1e-3}, "too large"),
])
def test_bad_input_is_refused_in_words(kwargs, words):
    args = {"speed": 80 / 3.6, "flat_depth": 1e-3, "flat_length": 0.05, "duration": 0.2}
    dt = kwargs.pop("dt", None)
    args.update(kwargs)
    with pytest.raises(ValueError, match=words):
        im.impact_force(BOOTED, W, args["speed"], args["flat_depth"], args["flat_length"],
                        args["duration"], dt=dt)


def test_bad_options_are_refused():
    with pytest.raises(ValueError, match="damping"):
        im.contact_history(BOOTED, W, np.zeros(10), 1e-5, damping="coulomb")
    with pytest.raises(ValueError, match="contact"):
        im.contact_history(BOOTED, W, np.zeros(10), 1e-5, contact="rigid")
    with pytest.raises(ValueError, match="static_load"):
        im.impact_force(BOOTED, W, 20.0, 1e-3, 0.05, 0.2, static_load=-1.0)
