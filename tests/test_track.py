"""Tests of the continuous track model (Eqs. 1-13) against independent routes.

Nothing here compares the library with numbers it produced itself: every
expected value comes from a textbook formula, a numerical integral, a finite
difference, an identity or a statement of the paper.
"""

import math

import numpy as np
import pytest
from scipy import integrate

import railvib_lib as rv
from railvib_lib import CHN60, Layer, Rail, Track, paper_track

PAPER_TRACKS = [(s, p) for s in ("booted_sleeper", "floating_slab") for p in ("rail_pad", "super_elastic")]


def undamped(track: Track) -> Track:
    return Track(track.rail, Layer(track.pad.stiffness), track.mass, Layer(track.bearing.stiffness))


# --------------------------------------------------------------------------- limits
def test_static_limit_is_the_winkler_beam():
    """At 0 Hz the track is a Winkler beam on pad and bearing in series (Hetenyi)."""
    track = undamped(paper_track("booted_sleeper", "rail_pad"))
    k = 1.0 / (1.0 / track.pad.stiffness + 1.0 / track.bearing.stiffness)  # series, N/m^2
    ei = 2.1e11 * 3.217e-5
    beta = (k / (4.0 * ei)) ** 0.25
    z = np.linspace(0.0, 6.0, 61)
    winkler = beta / (2.0 * k) * np.exp(-beta * z) * (np.cos(beta * z) + np.sin(beta * z))
    got = rv.rail_receptance(track, [0.0], z)[0]
    np.testing.assert_allclose(got.real, winkler, rtol=1e-10, atol=1e-12 * winkler[0])
    np.testing.assert_allclose(got.imag, 0.0, atol=1e-12 * winkler[0])
    assert got[0].real > 0  # a downward load pushes the rail down (Eq. 6 as printed would not)


def test_static_limit_with_hysteretic_damping_uses_complex_winkler_stiffness():
    track = paper_track("floating_slab", "super_elastic")
    kp, kb = track.pad.stiffness * (1 + 0.25j), track.bearing.stiffness * (1 + 0.25j)
    k = kp * kb / (kp + kb)
    ei = track.rail.bending_stiffness
    beta = (k / (4.0 * ei)) ** 0.25  # principal root, Re beta > 0
    expected = beta / (2.0 * k)
    assert rv.rail_receptance(track, 0.0) == pytest.approx(expected, rel=1e-10)


def free_beam_receptance(rail: Rail, f):
    """Point receptance of a free infinite Euler beam (Cremer & Heckl): Y = (1-i)/(4 m' c_B)."""
    w = 2 * np.pi * np.asarray(f)
    kappa = (rail.mass_per_length * w**2 / rail.bending_stiffness) ** 0.25
    mobility = (1 - 1j) * w / (4 * rail.bending_stiffness * kappa**3)
    return mobility / (1j * w)


def test_high_frequency_limit_is_the_free_beam():
    track = paper_track("booted_sleeper", "rail_pad")
    f = np.array([2000.0, 5000.0, 20000.0])
    err = np.abs(rv.rail_receptance(track, f) / free_beam_receptance(track.rail, f) - 1)
    # The support stiffness k_p becomes small next to m_r omega^2; the error ~ k_p/(m_r omega^2).
    ratio = track.pad.stiffness / (track.rail.mass_per_length * (2 * np.pi * f) ** 2)
    assert np.all(err < 2 * ratio)
    assert err[-1] < 2e-4
    assert np.all(np.diff(err) < 0)


def test_zero_frequency_transmissibility_is_one():
    for s, p in PAPER_TRACKS:
        t = paper_track(s, p)
        assert rv.force_transmissibility(t, 0.0) == pytest.approx(1.0, abs=1e-12)
        assert rv.pad_force_transmissibility(t, 0.0) == pytest.approx(1.0, abs=1e-12)


# --------------------------------------------------------------------------- wavenumber integral
def wavenumber_integral(track: Track, f: float, z: float) -> complex:
    """X_r(z) = (1/2 pi) int e^{i kappa z} / (EI kappa^4 + k_f - m omega^2) d kappa, by quadrature.

    k_f here is recomputed from Eq. (4) with plain Python complex arithmetic.
    """
    w = 2 * math.pi * f
    kp = track.pad.stiffness * (1 + 1j * track.pad.loss_factor)
    kb = track.bearing.stiffness * (1 + 1j * track.bearing.loss_factor)
    kf = kp * (kb - track.mass * w**2) / (kp + kb - track.mass * w**2)
    ei, m = track.rail.bending_stiffness, track.rail.mass_per_length
    a = kf - m * w**2
    # the integrand is even in kappa: (1/pi) int_0^inf cos(kappa z) / (EI kappa^4 + a)
    scale = abs(a / ei) ** 0.25 + abs(m * w**2 / ei) ** 0.25
    kmax = 200 * scale

    def part(fn):
        g = lambda kap: fn(np.cos(kap * z) / (ei * kap**4 + a))  # noqa: E731
        head, _ = integrate.quad(g, 0, kmax, limit=2000, points=[scale], epsabs=0, epsrel=1e-11)
        # tail: |integrand| < 1/(EI kappa^4); integral from kmax < 1/(3 EI kmax^3)
        return head

    val = (part(np.real) + 1j * part(np.imag)) / math.pi
    tail_bound = 1 / (3 * ei * kmax**3) / math.pi
    return val, tail_bound


@pytest.mark.parametrize("support,fastener", PAPER_TRACKS)
@pytest.mark.parametrize("f", [0.0, 20.0, 46.0, 103.0, 200.0, 450.0])
@pytest.mark.parametrize("z", [0.0, 0.7, 2.5])
def test_receptance_matches_wavenumber_integral(support, fastener, f, z):
    track = paper_track(support, fastener)
    expected, tail = wavenumber_integral(track, f, z)
    got = rv.rail_receptance(track, f, z)
    x0 = abs(rv.rail_receptance(track, f))
    assert abs(got - expected) <= 1e-7 * x0 + tail


def complex_quad(func, length_scale, period, zmax):
    """int_0^zmax func(z) dz for complex func, piecewise over a few oscillation periods."""
    edges = np.arange(0.0, zmax + period, 4 * period)
    tol = 1e-13 * abs(func(0.0)) * length_scale
    total = 0j
    for a, b in zip(edges[:-1], edges[1:]):
        for part, unit in ((np.real, 1), (np.imag, 1j)):
            val, _ = integrate.quad(lambda z: part(func(z)), a, b, limit=200, epsabs=tol, epsrel=1e-11)
            total += unit * val
    return total


def decay_and_period(track, f):
    k1, k2 = rv.wavenumbers(track, f)
    decay = min(-k1.real, -k2.real)
    period = 2 * np.pi / max(abs(k1.imag), abs(k2.imag), decay)
    return decay, period


# --------------------------------------------------------------------------- Eq. 12 by quadrature
@pytest.mark.parametrize("support,fastener", PAPER_TRACKS)
@pytest.mark.parametrize("f", [0.0, 15.0, 46.0, 91.0, 204.0, 600.0])
def test_closed_form_eq12_matches_quadrature(support, fastener, f):
    track = paper_track(support, fastener)
    kb = track.bearing.stiffness * (1 + 1j * track.bearing.loss_factor)
    xs = lambda z: kb * rv.mass_receptance(track, f, z)  # noqa: E731
    decay, period = decay_and_period(track, f)
    fb = 2 * complex_quad(xs, 1 / decay, period, 50.0 / decay)  # symmetric in z
    assert rv.force_transmissibility(track, f) == pytest.approx(abs(fb), rel=1e-7)
    assert rv.force_ratios(track, f)[1] == pytest.approx(fb, rel=1e-7)


# --------------------------------------------------------------------------- Eqs. 5, 6 by finite differences
@pytest.mark.parametrize("support,fastener", PAPER_TRACKS)
@pytest.mark.parametrize("f", [0.0, 30.0, 120.0, 300.0])
def test_finite_differences_satisfy_eq5_and_eq6(support, fastener, f):
    track = paper_track(support, fastener)
    ei, m = track.rail.bending_stiffness, track.rail.mass_per_length
    w = 2 * np.pi * f
    kp = track.pad.stiffness * (1 + 0.25j)
    kb = track.bearing.stiffness * (1 + 0.25j)
    kf = kp * (kb - track.mass * w**2) / (kp + kb - track.mass * w**2)
    h = 0.02
    z = np.arange(0.3, 2.0, 0.1)
    stencil = np.array([-2, -1, 0, 1, 2]) * h
    x = rv.rail_receptance(track, f, (z[:, None] + stencil).ravel()).reshape(len(z), 5)
    d4 = (x[:, 0] - 4 * x[:, 1] + 6 * x[:, 2] - 4 * x[:, 3] + x[:, 4]) / h**4
    residual = ei * d4 + (kf - m * w**2) * x[:, 2]
    scale = abs(kf - m * w**2) * np.abs(x[:, 2]) + ei * np.abs(d4)
    assert np.all(np.abs(residual) < 2e-3 * scale)

    # Eq. 6 at 0+: X'(0+) = 0 and E I X'''(0+) = +F/2 (one-sided differences, 2nd order)
    h = 1e-3
    zz = np.arange(6) * h
    xx = rv.rail_receptance(track, f, zz)
    d1 = (-3 * xx[0] + 4 * xx[1] - xx[2]) / (2 * h)
    d3 = (-2.5 * xx[0] + 9 * xx[1] - 12 * xx[2] + 7 * xx[3] - 1.5 * xx[4]) / h**3
    x0 = abs(xx[0])
    assert abs(d1) < 1e-3 * x0 * abs(rv.wavenumbers(track, f)[0])
    assert ei * d3 == pytest.approx(0.5, rel=2e-3)


# --------------------------------------------------------------------------- identities
def test_transmissibility_does_not_depend_on_bending_stiffness_by_quadrature():
    base = paper_track("booted_sleeper", "rail_pad")
    f = 150.0
    totals = []
    for scale in (0.1, 1.0, 10.0):
        rail = Rail("x", base.rail.youngs_modulus * scale, base.rail.density, base.rail.area, base.rail.second_moment)
        t = Track(rail, base.pad, base.mass, base.bearing)
        dens0 = rv.force_transmissibility_density(t, f, 0.0)
        totals.append((rv.force_transmissibility(t, f), dens0))
        kb = t.bearing.dynamic_stiffness(f)
        decay, period = decay_and_period(t, f)
        fb = 2 * complex_quad(lambda z: kb * rv.mass_receptance(t, f, z), 1 / decay, period, 50.0 / decay)
        assert abs(fb) == pytest.approx(totals[0][0], rel=1e-8)
    # ... while the local density at the load does depend on EI (the load spreads)
    assert totals[0][1] > 1.5 * totals[2][1]


def test_wavenumbers_solve_eq8_and_keep_the_decaying_pair():
    track = paper_track("floating_slab", "rail_pad")
    f = np.linspace(0, 3000, 301)
    k1, k2 = rv.wavenumbers(track, f)
    w = 2 * np.pi * f
    lam = (track.rail.mass_per_length * w**2 - rv.foundation_stiffness(track, f)) / track.rail.bending_stiffness
    for k in (k1, k2):
        np.testing.assert_allclose(k**4, lam, rtol=1e-10, atol=0)
        assert np.all(k.real <= 0)
    assert np.all(np.abs(k1 - k2) > 1e-9 * np.abs(k1))  # distinct roots


def test_undamped_root_is_outgoing_and_continuous_in_damping():
    base = paper_track("booted_sleeper", "rail_pad")
    f = np.array([300.0, 800.0, 2000.0])  # above the cut-on: a propagating wave exists
    k1_0, k2_0 = rv.wavenumbers(undamped(base), f)
    assert np.all(k2_0.real == 0) and np.all(k2_0.imag < 0)  # e^{i(wt - |k| z)}: travels to +z
    for eta in (1e-3, 1e-6, 1e-9):
        t = Track(base.rail, Layer(base.pad.stiffness, eta), base.mass, Layer(base.bearing.stiffness, eta))
        k1, k2 = rv.wavenumbers(t, f)
        np.testing.assert_allclose(k1, k1_0, rtol=10 * eta)
        np.testing.assert_allclose(k2, k2_0, rtol=10 * eta)
    # the undamped receptance is then the limit of the damped one
    t = Track(base.rail, Layer(base.pad.stiffness, 1e-8), base.mass, Layer(base.bearing.stiffness, 1e-8))
    np.testing.assert_allclose(rv.rail_receptance(t, f), rv.rail_receptance(undamped(base), f), rtol=1e-6)


def test_mass_receptance_is_eq11():
    t = paper_track("booted_sleeper", "super_elastic")
    f = np.linspace(0, 500, 51)
    w2 = (2 * np.pi * f) ** 2
    kp, kb = 20e6 * (1 + 0.25j), 25e6 * (1 + 0.25j)
    np.testing.assert_allclose(rv.mass_receptance(t, f, 1.3), kp / (kp + kb - 300 * w2) * rv.rail_receptance(t, f, 1.3))


def test_shapes():
    t = paper_track()
    f = np.linspace(0, 100, 7)
    z = np.array([0.0, 1.0, 2.0, 4.0])
    assert rv.rail_receptance(t, f).shape == (7,)
    assert rv.rail_receptance(t, f, 1.0).shape == (7,)
    assert rv.rail_receptance(t, f, z).shape == (7, 4)
    assert rv.mass_receptance(t, f, z).shape == (7, 4)
    assert rv.force_transmissibility_density(t, f, z).shape == (7, 4)
    assert rv.force_transmissibility(t, f).shape == (7,)
    np.testing.assert_allclose(rv.rail_receptance(t, f, -z), rv.rail_receptance(t, f, z))
    np.testing.assert_allclose(rv.rail_receptance(t, f, z)[:, 2], rv.rail_receptance(t, f, 2.0))


def test_no_nan_on_paper_tracks_up_to_5khz():
    f = np.linspace(0, 5000, 20001)
    for s, p in PAPER_TRACKS:
        t = paper_track(s, p)
        for out in (
            rv.rail_receptance(t, f),
            rv.mass_receptance(t, f, 3.0),
            rv.force_transmissibility(t, f),
            rv.pad_force_transmissibility(t, f),
            rv.foundation_stiffness(t, f),
        ):
            assert np.all(np.isfinite(out))


def test_frequency_dependent_layer():
    # a pad that stiffens with frequency, as measured super-elastic pads do
    pad = Layer.from_function(lambda f: 20e6 * (1 + 0.5 * f / 100) * (1 + 0.25j))
    assert pad.stiffness == pytest.approx(20e6) and pad.loss_factor == pytest.approx(0.25)
    t = Track(CHN60, pad, 300.0, Layer(25e6, 0.25))
    f = np.array([0.0, 100.0, 200.0])
    # at each frequency it must agree with a constant pad of that stiffness
    for fi in f:
        k = 20e6 * (1 + 0.5 * fi / 100)
        tc = Track(CHN60, Layer(k, 0.25), 300.0, Layer(25e6, 0.25))
        assert rv.rail_receptance(t, f)[list(f).index(fi)] == pytest.approx(rv.rail_receptance(tc, fi), rel=1e-12)
    with pytest.raises(ValueError, match="passive"):
        rv.rail_receptance(Track(CHN60, Layer.from_function(lambda f: 1e7 - 1e6j * f), 300.0, Layer(25e6)), [0, 10.0])


def test_viscous_damping_layer():
    lay = Layer(1e7, loss_factor=0.1, viscous_damping=1e4)
    np.testing.assert_allclose(lay.dynamic_stiffness([0.0, 10.0]), [1e7 + 1e6j, 1e7 + 1e6j + 1j * 2 * np.pi * 10 * 1e4])


def test_scalar_frequency_with_positions_gives_one_row_of_the_grid():
    """A scalar f with an array z is the same as that row of the (f, z) grid (no special case)."""
    track = rv.paper_track("booted_sleeper", "super_elastic")
    zz = np.array([0.0, 0.5, 2.0])
    grid = rv.mass_receptance(track, [80.0, 150.0], zz)
    np.testing.assert_allclose(rv.mass_receptance(track, 150.0, zz), grid[1], rtol=1e-14)
    dens = rv.force_transmissibility_density(track, [80.0, 150.0], zz)
    np.testing.assert_allclose(rv.force_transmissibility_density(track, 150.0, zz), dens[1], rtol=1e-14)
