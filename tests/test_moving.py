"""Tests of railvib_lib.moving: the moving constant load and the moving wheel (issue 23, items 1-2).

Every check is against a route independent of the code under test: closed forms typed here
(the Winkler beam under a moving load, Fryba's solution; its critical speed; the dispersion
relation of Eqs. 4 and 8), a different numerical method (FFT against the residue sum,
scipy.integrate.quad of the wavenumber integral typed here, np.roots of a quartic typed here),
limits (v -> 0 against the stationary receptance) and identities (reciprocity, the k = 0 total).
"""

import math

import mpmath
import numpy as np
import pytest
from scipy import integrate

import railvib_lib as rv
from railvib_lib import moving as mv

EI = rv.CHN60.bending_stiffness  # E = 2.1e11 Pa assumed (not in the paper)
M_R = rv.CHN60.mass_per_length  # rho = 7850 kg/m^3 assumed
TRACKS = [rv.paper_track(s, f) for s in ("booted_sleeper", "floating_slab")
          for f in ("rail_pad", "super_elastic")]
KMH80, KMH160 = 80 / 3.6, 160 / 3.6


def winkler(k, loss_factor=0.0, viscous=0.0):
    """A beam on a Winkler foundation: no mass layer, a bearing so stiff that k_f = k (to 1e-10)."""
    return rv.Track(rv.CHN60, rv.Layer(k, loss_factor, viscous), 0.0, rv.Layer(k * 1e10))


def fryba(k, v, xi):
    """Undamped beam on a Winkler foundation under a unit load moving at v (Fryba; Mathews 1958),
    m/N."""
    lam = (k / (4 * EI)) ** 0.25
    c_cr = math.sqrt(2) * (k * EI) ** 0.25 / math.sqrt(M_R)
    a, b = math.sqrt(1 - (v / c_cr) ** 2), math.sqrt(1 + (v / c_cr) ** 2)
    xi = np.abs(xi)
    shape = np.cos(lam * b * xi) + a / b * np.sin(lam * b * xi)
    return lam / (2 * k * a) * np.exp(-lam * a * xi) * shape


def eq4(kp, kb, rho, w):
    """k_f of Eq. (4), typed here, for complex layer stiffnesses."""
    return kp * (kb - rho * w**2) / (kp + kb - rho * w**2)


# --------------------------------------------------------------------------- phase speed
def test_phase_speed_of_winkler_beam_and_its_critical_speed():
    k = 40e6 * 1e10 / (1 + 1e10)  # the pad in series with the stiff bearing
    track = winkler(40e6)
    f = np.array([50.0, 183.0, 400.0, 1000.0])
    w = 2 * np.pi * f
    expected = np.where(M_R * w**2 > k, w / (np.abs(M_R * w**2 - k) / EI) ** 0.25, np.nan)
    np.testing.assert_allclose(mv.phase_speed(track, f), expected, rtol=1e-12)
    assert np.isnan(mv.phase_speed(track, 50.0))  # below cut-on, evanescent
    c_cr = math.sqrt(2) * (k * EI) ** 0.25 / math.sqrt(M_R)
    low = mv.minimum_phase_speed(track)
    assert low.speed == pytest.approx(c_cr, rel=1e-9)
    assert low.frequency == pytest.approx(math.sqrt(2 * k / M_R) / (2 * math.pi), rel=1e-4)
    assert mv.minimum_phase_speed(track, "upper") == pytest.approx(low)


@pytest.mark.parametrize("track", TRACKS, ids=lambda t: t.name)
def test_phase_speed_solves_the_dispersion_relation(track):
    kp, kb, rho = track.pad.stiffness, track.bearing.stiffness, track.mass
    f = np.linspace(1.0, 600.0, 3000)
    c = mv.phase_speed(track, f)
    w = 2 * np.pi * f
    ok = np.isfinite(c)
    assert ok.sum() > 1000 and (~ok).sum() > 100
    k = w[ok] / c[ok]
    residual = EI * k**4 - M_R * w[ok] ** 2 + eq4(kp, kb, rho, w[ok])
    assert np.all(np.abs(residual) <= 1e-9 * (EI * k**4 + M_R * w[ok] ** 2))
    # evanescent where m_r omega^2 < k_f (typed): no real k
    assert np.all(M_R * w[~ok] ** 2 - eq4(kp, kb, rho, w[~ok]) <= 0)


def test_phase_speed_falls_to_zero_at_the_pole_of_kf():
    track = rv.paper_track("booted_sleeper", "rail_pad")
    f_b = math.sqrt((100e6 + 25e6) / 300) / (2 * math.pi)
    assert f_b == pytest.approx(102.734, abs=1e-3)
    # the "41 m/s at 102.7 Hz": 41 m/s is at 102.724 Hz, a wavelength of 0.40 m
    c = float(mv.phase_speed(track, 102.724))
    assert c == pytest.approx(41.2, abs=0.1) and c / 102.724 == pytest.approx(0.40, abs=0.005)
    below = f_b * (1 - np.geomspace(1e-3, 1e-9, 7))
    c = mv.phase_speed(track, below)
    # k_f ~ -1/(f_b - f), so k ~ (f_b - f)^(-1/4): the phase speed falls by 10^(-1/4) a decade, to 0
    np.testing.assert_allclose(c[1:] / c[:-1], 10 ** -0.25, rtol=1e-3)
    assert c[-1] < 2.5
    assert np.isnan(mv.phase_speed(track, f_b * (1 + 1e-6)))
    assert mv.minimum_phase_speed(track) == (0.0, pytest.approx(f_b, rel=1e-12))


@pytest.mark.parametrize("track", TRACKS, ids=lambda t: t.name)
def test_upper_band_minimum_is_a_minimum_above_the_upper_two_mass_frequency(track):
    kp, kb, rho = track.pad.stiffness, track.bearing.stiffness, track.mass
    a = kp / M_R + (kp + kb) / rho  # the two-mass frequencies, typed
    upper = math.sqrt(a / 2 + math.sqrt(a * a / 4 - kp * kb / (M_R * rho))) / (2 * math.pi)
    low = mv.minimum_phase_speed(track, "upper")
    assert low.frequency > upper
    f = low.frequency * np.array([0.98, 0.995, 1.005, 1.02])
    w = 2 * np.pi * f
    typed = w / ((M_R * w**2 - eq4(kp, kb, rho, w)) / EI) ** 0.25
    assert np.all(typed > low.speed)
    # above the pole k_f > k_p: a beam on the pad alone (Winkler) bounds it from below
    assert low.speed > math.sqrt(2) * (kp * EI) ** 0.25 / math.sqrt(M_R)


# --------------------------------------------------------------------------- the moving constant
# load
@pytest.mark.parametrize("track", TRACKS, ids=lambda t: t.name)
def test_slow_load_has_the_static_bowl(track):
    xi = np.linspace(-8.0, 8.0, 33)
    static = np.real(rv.rail_receptance(track, 0.0, xi))
    x = mv.moving_load_deflection(track, 1e-3, xi)
    even = 0.5 * (x + x[::-1])
    np.testing.assert_allclose(even, static, atol=1e-9 * np.abs(static).max())
    assert x[16] == pytest.approx(static[16], rel=1e-9)  # under the load
    # hysteretic damping is rate-independent: the lag stays; the bowl is deeper behind the load
    assert x[14] > x[18]


def test_slow_load_on_undamped_track_is_the_static_receptance():
    track = winkler(60e6)
    xi = np.linspace(-5.0, 5.0, 21)
    static = rv.rail_receptance(track, 0.0, xi).real
    for method in ("residues", "fft"):
        np.testing.assert_allclose(mv.moving_load_deflection(track, 0.01, xi, method=method),
                                   static,
                                   rtol=2e-6, atol=2e-6 * static.max())
    bare = rv.Track(rv.CHN60, rv.Layer(100e6), 300.0, rv.Layer(25e6))
    np.testing.assert_allclose(mv.moving_load_deflection(bare, 0.0, xi),
                               rv.rail_receptance(bare, 0.0, xi).real,
                               rtol=1e-10, atol=1e-12 * static.max())


@pytest.mark.parametrize("track", TRACKS, ids=lambda t: t.name)
@pytest.mark.parametrize("speed", [KMH80, KMH160, 300 / 3.6, 250.0, 700.0])
def test_fft_against_residues(track, speed):
    xi = np.linspace(-6.0, 6.0, 25)
    a = mv.moving_load_deflection(track, speed, xi, method="residues")
    b = mv.moving_load_deflection(track, speed, xi, method="fft")
    np.testing.assert_allclose(b, a, atol=2e-6 * np.abs(a).max())


@pytest.mark.parametrize("ratio", [0.0, 0.3, 0.7, 0.95])
def test_winkler_beam_against_fryba(ratio):
    k = 40e6
    track = winkler(k)
    k_eff = k / (1 + 1e-10)
    c_cr = math.sqrt(2) * (k_eff * EI) ** 0.25 / math.sqrt(M_R)
    xi = np.linspace(-6.0, 6.0, 49)
    exact = fryba(k_eff, ratio * c_cr, xi)
    np.testing.assert_allclose(mv.moving_load_deflection(track, ratio * c_cr, xi), exact, rtol=1e-9,
                               atol=1e-10 * exact.max())
    np.testing.assert_allclose(mv.moving_load_deflection(track, ratio * c_cr, xi, method="fft"),
                               exact,
                               atol=2e-6 * exact.max())


def test_undamped_winkler_grows_without_bound_and_is_refused_at_critical_speed():
    k = 40e6
    track = winkler(k)
    c_cr = math.sqrt(2) * (k / (1 + 1e-10) * EI) ** 0.25 / math.sqrt(M_R)
    ratio = np.array([0.5, 0.9, 0.99, 0.9999])
    np.testing.assert_allclose(mv.dynamic_amplification(track, ratio * c_cr),
                               1 / np.sqrt(1 - ratio**2), rtol=1e-8)
    for v in (c_cr * (1 + 1e-9), 1.5 * c_cr):
        with pytest.raises(ValueError, match="outruns the slowest bending wave, 735.36"):
            mv.moving_load_deflection(track, v, 0.0)


def test_damped_winkler_peaks_at_critical_speed_and_lags():
    k = 40e6
    track = winkler(k, loss_factor=0.1)
    c_cr = math.sqrt(2) * (k * EI) ** 0.25 / math.sqrt(M_R)
    v = np.linspace(0.6, 1.4, 161) * c_cr
    daf = mv.dynamic_amplification(track, v)
    i = int(np.argmax(daf))
    assert 0.95 < v[i] / c_cr < 1.02 and 2 < daf[i] < 10  # finite, near c_cr
    assert daf[0] < daf[i] and daf[-1] < daf[i]
    xi = np.linspace(-3, 3, 601)
    x = mv.moving_load_deflection(track, c_cr, xi)
    assert xi[np.argmax(x)] < -0.1  # the deepest point trails the load


@pytest.mark.parametrize("xi", [0.0, 1.0, -1.5])
def test_damped_winkler_against_quad(xi):
    k, eta, v = 40e6, 0.1, 500.0
    track = winkler(k, loss_factor=eta)
    # the pad in series with the stiff bearing
    k_eff = k * (1 + 1j * eta) * 1e10 / (1 + 1j * eta + 1e10)

    def integrand(kk):  # k > 0: omega = k v > 0, so +i eta; the k < 0 half is the conjugate
        return (np.exp(-1j * kk * xi) / (EI * kk**4 - M_R * (kk * v) ** 2 + k_eff)).real

    edges = (0, 0.5, 1, 2, 5, 10, 100, 1000)
    val = sum(integrate.quad(integrand, a, b, limit=1000, epsabs=0, epsrel=1e-12)[0]
              for a, b in zip(edges[:-1], edges[1:]))
    # beyond 1000 rad/m, 1/(E I k^4), to leading order
    val += np.cos(1000 * xi) / (3 * EI * 1000.0**3)
    assert mv.moving_load_deflection(track, v, xi) == pytest.approx(val / np.pi, rel=1e-8)


def test_viscous_damping_gives_the_plain_residue_sum():
    # with viscous damping only, 1/D is rational on the whole real axis: close the contour below
    # (xi > 0) or above (xi < 0); D = E I k^4 - m v^2 k^2 + i c v k + K, its roots by np.roots
    kk, c, v = 40e6, 2e4, 300.0
    track = rv.Track(rv.CHN60, rv.Layer(kk, 0.0, c), 0.0, rv.Layer(1e30))
    poles = np.roots([EI, 0, -M_R * v**2, 1j * c * v, kk])
    res = 1 / (4 * EI * poles**3 - 2 * M_R * v**2 * poles + 1j * c * v)
    for xi in (0.4, 2.0, -0.7, -3.0):
        side = poles.imag < 0 if xi > 0 else poles.imag > 0
        expected = (-1j if xi > 0 else 1j) * np.sum(res[side] * np.exp(-1j * poles[side] * xi))
        got = mv.moving_load_deflection(track, v, xi)
        assert got == pytest.approx(expected.real, rel=1e-9)
        assert abs(expected.imag) < 1e-12 * abs(expected)


def test_dynamic_amplification_is_one_at_rest():
    for track in TRACKS:
        assert mv.dynamic_amplification(track, 0.0) == pytest.approx(1.0, rel=1e-10)
    assert mv.dynamic_amplification(TRACKS[3], 0.0, method="fft") == pytest.approx(1.0, rel=2e-6)


# --------------------------------------------------------------------------- the moving harmonic
# load
@pytest.mark.parametrize("track", TRACKS, ids=lambda t: t.name)
def test_moving_receptance_tends_to_the_stationary_one(track):
    f = np.array([5.0, 30.0, 60.0, 100.0, 200.0, 500.0])
    xi = np.array([0.0, 1.3])
    stationary = rv.rail_receptance(track, f, xi)
    # under the wheel the change is even in v (reciprocity), O(v^2); off it, O(v): the Doppler shift
    np.testing.assert_allclose(mv.moving_contact_receptance(track, f, 1e-3, 0.0), stationary[:, 0],
                               rtol=1e-6)
    np.testing.assert_allclose(mv.moving_contact_receptance(track, f, 1e-6, xi), stationary,
                               rtol=1e-6)
    change = [mv.moving_contact_receptance(track, f, v, 1.3) - stationary[:, 1] for v in (1e-3,
                                                                                          1e-4)]
    np.testing.assert_allclose(change[0] / change[1], 10.0, rtol=0.05)
    np.testing.assert_array_equal(mv.moving_contact_receptance(track, f, 0.0, xi), stationary)


@pytest.mark.parametrize("track", TRACKS, ids=lambda t: t.name)
def test_reciprocity_under_reversal(track):
    xi = np.array([-2.0, -0.5, 0.0, 0.8, 3.0])
    for f in (0.0, 25.0, 100.0):
        ahead = mv._green(track, 2 * np.pi * f, KMH160, xi)
        reversed_ = mv._green(track, 2 * np.pi * f, -KMH160, -xi)
        np.testing.assert_allclose(reversed_, ahead, rtol=1e-9, atol=1e-12 * np.abs(ahead).max())
        by_fft = mv._green(track, 2 * np.pi * f, -KMH160, -xi, method="fft")
        np.testing.assert_allclose(by_fft, ahead, atol=2e-6 * np.abs(ahead).max())
    # the motion breaks the symmetry of the stationary receptance: ahead != behind
    g = mv.moving_contact_receptance(track, 100.0, KMH160, [-1.0, 1.0])
    assert abs(g[0] - g[1]) > 1e-3 * abs(g[0])


@pytest.mark.parametrize("f,speed", [(100.0, KMH160), (40.0, KMH80)])
def test_moving_receptance_against_quad(f, speed):
    kp, kb, rho, eta = 20e6, 25e6, 300.0, 0.25  # booted sleeper, super-elastic fastener
    track = rv.paper_track("booted_sleeper", "super_elastic")
    big_omega = 2 * np.pi * f

    def inv_d(k):  # omega = Omega + k v; the loss factor takes the sign of omega
        w = big_omega + k * speed
        s = np.sign(w)
        kf = eq4(kp * (1 + 1j * eta * s), kb * (1 + 1j * eta * s), rho, w)
        return 1 / (EI * k**4 - M_R * w**2 + kf)

    k0 = -big_omega / speed
    edges = sorted({-400.0, -100.0, -20.0, -5.0, k0, 0.0, 5.0, 20.0, 100.0, 400.0})
    total = 0j
    for a, b in zip(edges[:-1], edges[1:]):
        total += integrate.quad(lambda k: inv_d(k).real, a, b, limit=500, epsabs=0, epsrel=1e-11)[0]
        total += 1j * integrate.quad(lambda k: inv_d(k).imag, a, b, limit=500, epsabs=0,
                                     epsrel=1e-11)[0]
    total += 2 / (3 * EI * 400.0**3)  # the two tails, 1/(E I k^4) beyond |k| = 400 rad/m
    expected = total / (2 * np.pi)
    for method in ("residues", "fft"):
        got = mv.moving_contact_receptance(track, f, speed, method=method)
        assert abs(got - expected) <= 2e-6 * abs(expected)


@pytest.mark.parametrize("track", TRACKS, ids=lambda t: t.name)
def test_moving_receptance_fft_against_residues(track):
    f = np.array([10.0, 45.0, 80.0, 160.0, 250.0])
    xi = np.array([-1.0, 0.0, 2.0])
    a = mv.moving_contact_receptance(track, f, KMH160, xi)
    b = mv.moving_contact_receptance(track, f, KMH160, xi, method="fft")
    np.testing.assert_allclose(b, a, atol=2e-6 * np.abs(a).max())


def test_moving_receptance_at_zero_frequency_is_the_moving_load():
    track = rv.paper_track("floating_slab", "super_elastic")
    xi = np.array([-1.0, 0.0, 2.5])
    np.testing.assert_allclose(mv.moving_contact_receptance(track, 0.0, 60.0, xi),
                               mv.moving_load_deflection(track, 60.0, xi), rtol=1e-12)


@pytest.mark.parametrize("track", TRACKS[::3], ids=lambda t: t.name)
def test_total_deflection_is_not_doppler_shifted(track):
    # the integral over the track keeps only k = 0, where omega = Omega: 1 / (k_f - m_r omega^2)
    f = 80.0
    w = 2 * np.pi * f
    eta = 0.25
    kf = eq4(track.pad.stiffness * (1 + 1j * eta), track.bearing.stiffness * (1 + 1j * eta),
             track.mass, w)
    xi = np.linspace(-80.0, 80.0, 32001)
    g = mv.moving_contact_receptance(track, f, KMH160, xi)
    assert integrate.trapezoid(g, xi) == pytest.approx(1 / (kf - M_R * w**2), rel=1e-4)
    f_b = np.abs(rv.force_ratios(track, f)[1])
    moving = mv.moving_transmitted_force(track, rv.PAPER_WHEEL, f, KMH160)
    assert moving == pytest.approx(f_b * abs(mv.moving_interaction_force(track, rv.PAPER_WHEEL, f,
                                                                         KMH160)))


# --------------------------------------------------------------------------- Eq. (17) and the bands
@pytest.mark.parametrize("track", TRACKS, ids=lambda t: t.name)
def test_moving_force_tends_to_eq17(track):
    f = np.array([20.0, 63.0, 125.0, 250.0])
    np.testing.assert_allclose(mv.moving_interaction_force(track, rv.PAPER_WHEEL, f, 1e-3),
                               rv.interaction_force(track, rv.PAPER_WHEEL, f), rtol=1e-6)
    np.testing.assert_allclose(mv.moving_transmitted_force(track, rv.PAPER_WHEEL, f, 1e-3),
                               rv.transmitted_force(track, rv.PAPER_WHEEL, f), rtol=1e-6)
    # Eq. (17) by hand with the moving receptance
    alpha = mv.moving_contact_receptance(track, f, KMH160)
    by_hand = 1e-6 / (rv.wheel_receptance(rv.PAPER_WHEEL,
                                          f) + rv.contact_receptance(rv.PAPER_WHEEL) + alpha)
    np.testing.assert_allclose(mv.moving_interaction_force(track, rv.PAPER_WHEEL, f, KMH160),
                               by_hand, rtol=1e-10)


def test_band_differences_against_a_dense_trapezoid():
    track = rv.paper_track("floating_slab", "rail_pad")
    bands = rv.third_octave_bands(20.0, 250.0)
    out = mv.moving_band_differences(track, rv.PAPER_WHEEL, [KMH80, KMH160], bands)
    assert out["interaction"].shape == out["transmitted"].shape == (2, bands[0].size)
    np.testing.assert_array_equal(out["centres"], bands[0])
    j = int(np.flatnonzero(bands[0] == 100)[0])
    f = np.linspace(bands[1][j], bands[2][j], 801)
    mov = np.abs(mv.moving_interaction_force(track, rv.PAPER_WHEEL, f, KMH160)) ** 2
    stat = np.abs(rv.interaction_force(track, rv.PAPER_WHEEL, f)) ** 2
    expected = 10 * np.log10(integrate.trapezoid(mov, f) / integrate.trapezoid(stat, f))
    assert out["interaction"][1, j] == pytest.approx(expected, abs=1e-4)
    slow = mv.moving_band_differences(track, rv.PAPER_WHEEL, 1e-3, bands)
    assert np.all(np.abs(slow["interaction"]) < 1e-5) and np.all(np.abs(slow["transmitted"]) < 1e-5)


# --------------------------------------------------------------------------- the exponential
# integral
def test_exp_e1_against_mpmath():
    z = np.array([0.3 + 0.1j, -5 + 2j, 30 - 20j, -39 + 0.5j, 41 + 1j, -60 - 3j, 200j, -80 + 0j,
                  1e-3 - 2e-3j])
    expected = np.array([complex(mpmath.exp(x) * mpmath.e1(x)) for x in z])
    # the cut: from above
    expected[7] = complex(mpmath.exp(-80) * mpmath.e1(mpmath.mpc(-80, 1e-300)))
    np.testing.assert_allclose(mv._exp_e1(z), expected, rtol=1e-13)


# --------------------------------------------------------------------------- refusals
@pytest.mark.parametrize("speed", [-1.0, np.nan, np.inf, "fast", None])
def test_bad_speed_is_refused(speed):
    track = TRACKS[0]
    with pytest.raises(ValueError, match="speed"):
        mv.moving_load_deflection(track, speed, 0.0)
    with pytest.raises(ValueError, match="speed"):
        mv.moving_contact_receptance(track, 50.0, speed)
    with pytest.raises(ValueError, match="speed"):
        mv.dynamic_amplification(track, [10.0, speed] if speed is not None else None)


def test_undamped_two_layer_track_is_refused_at_every_speed():
    bare = rv.Track(rv.CHN60, rv.Layer(100e6), 300.0, rv.Layer(25e6))
    with pytest.raises(ValueError, match=r"0 m/s.*102\.734 Hz"):
        mv.moving_load_deflection(bare, 1.0, 0.0)
    with pytest.raises(ValueError, match="does not converge"):
        mv.moving_contact_receptance(bare, 50.0, KMH80)
    # undamped Winkler, below c_cr, above cut-on
    with pytest.raises(ValueError, match="travelling waves"):
        mv.moving_contact_receptance(winkler(40e6), 300.0, KMH80)


def test_other_bad_input_is_refused():
    track = TRACKS[0]
    with pytest.raises(ValueError, match="too coarse"):
        mv.moving_load_deflection(track, KMH80, 0.0, method="fft", points=64)
    with pytest.raises(ValueError, match="too coarse"):
        mv.moving_load_deflection(track, KMH80, 0.0, method="fft", k_max=2.0, points=2**14)
    with pytest.raises(ValueError, match="method"):
        mv.moving_load_deflection(track, KMH80, 0.0, method="laplace")
    with pytest.raises(ValueError, match="xi"):
        mv.moving_load_deflection(track, KMH80, np.nan)
    with pytest.raises(ValueError, match="load"):
        mv.moving_load_deflection(track, KMH80, 0.0, load=np.nan)
    with pytest.raises(ValueError, match="static"):
        mv.moving_load_deflection(rv.Track(rv.CHN60, rv.Layer(0.0), 300.0, rv.Layer(25e6, 0.25)),
                                  KMH80, 0.0)
    measured = rv.Track(rv.CHN60, rv.Layer.from_function(lambda f: 20e6 * (1 + 0.25j) + 0 * f),
                        300.0,
                        rv.Layer(25e6, 0.25))
    with pytest.raises(ValueError, match="residues"):
        mv.moving_load_deflection(measured, KMH80, 0.0, method="residues")
    assert mv.moving_load_deflection(measured, KMH80, 0.0) == pytest.approx(
        mv.moving_load_deflection(TRACKS[1], KMH80, 0.0), rel=2e-6)
    with pytest.raises(ValueError, match="band"):
        mv.minimum_phase_speed(track, "lower")
