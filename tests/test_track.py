"""Tests of the continuous track model (Eqs. 1-13) against independent routes.

Nothing here compares the library with numbers it produced itself: every
expected value comes from a textbook formula, a numerical integral, a finite
difference, an identity or a statement of the paper.
"""

import math
from dataclasses import replace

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


# --------------------------------------------------------------------------- built here, not by the library
def rail_ei(rail: Rail) -> complex:
    """E_r I_r (1 + i eta_r), N m^2, from the rail's E, I and loss factor (not Rail.complex_bending_stiffness)."""
    return rail.youngs_modulus * rail.second_moment * (1 + 1j * rail.loss_factor)


def rail_mass(rail: Rail) -> float:
    """m_r = rho_r A_r, kg/m."""
    return rail.density * rail.area


def layer_k(layer: Layer, w):
    """k (1 + i eta) + i omega c, N/m^2 (not Layer.dynamic_stiffness)."""
    return layer.stiffness * (1 + 1j * layer.loss_factor) + 1j * w * layer.viscous_damping


def layers(track: Track, f):
    """omega, k_p, k_b and D = k_p + k_b - rho_l omega^2, built here."""
    w = 2 * np.pi * np.asarray(f, dtype=float)
    kp, kb = layer_k(track.pad, w), layer_k(track.bearing, w)
    return w, kp, kb, kp + kb - track.mass * w**2


def hetenyi_receptance(ei, a, z):
    """Hetenyi's beam on an elastic foundation: X(z) = beta/(2a) e^{-beta z} (cos beta z + sin beta z).

    beta = (a / 4 EI)^(1/4) (principal root), with a = k_f - m omega^2 and EI complex: the decaying
    (undamped: outgoing) solution of EI X'''' + a X = delta(z), a closed form independent of the
    library's C1, C2 form of Eqs. (9)-(10). ``a`` of shape (nf,), ``z`` scalar or (nz,).
    """
    a = np.asarray(a, dtype=complex)
    z = np.abs(np.asarray(z, dtype=float))
    beta = (a / (4 * ei)) ** 0.25
    b, aa = (beta[..., None], a[..., None]) if z.ndim else (beta, a)
    return b / (2 * aa) * np.exp(-b * z) * (np.cos(b * z) + np.sin(b * z))


def closed_form_receptances(track: Track, f, z):
    """(X_r, X_s) from Hetenyi's form with k_f of Eq. (4) and Eq. (11), every factor built here."""
    w, kp, kb, d = layers(track, f)
    kf = kp * (kb - track.mass * w**2) / d
    xr = hetenyi_receptance(rail_ei(track.rail), kf - rail_mass(track.rail) * w**2, z)
    ratio = np.asarray(kp / d)
    return xr, (ratio[..., None] if np.ndim(z) else ratio) * xr


# --------------------------------------------------------------------------- wavenumber integral
def wavenumber_integral(track: Track, f: float, z: float, which: str = "rail", ei=None, kp=None):
    """X_r(z) or X_s(z) = (1/2 pi) int e^{i kappa z} X(kappa) d kappa by quadrature: (value, tail bound).

    X(kappa) solves Eqs. (2)-(3) in the wavenumber domain, the 2 x 2 field system
        (EI kappa^4 + k_p - m_r omega^2) X_r - k_p X_s = F,   -k_p X_r + (k_p + k_b - rho_l omega^2) X_s = 0,
    by Cramer's rule, with EI(1 + i eta_r), k_p and k_b built here: neither k_f (Eq. 4) nor Eq. (11)
    is used. ``ei`` overrides EI (e.g. a wrong sign of the loss factor, for a test that must fail);
    ``kp`` overrides the pad's k_p at this frequency (a frequency-dependent pad, evaluated by the test).
    """
    w = 2 * math.pi * f
    kp = complex(layer_k(track.pad, w)) if kp is None else complex(kp)
    kb = complex(layer_k(track.bearing, w))
    d = kp + kb - track.mass * w**2
    ei = rail_ei(track.rail) if ei is None else ei
    m = rail_mass(track.rail)
    numerator = d if which == "rail" else kp

    def x_of_kappa(kap):
        return numerator / ((ei * kap**4 + kp - m * w**2) * d - kp**2)

    # the integrand is even in kappa: (1/pi) int_0^inf cos(kappa z) X(kappa) d kappa
    a = kp * (kb - track.mass * w**2) / d - m * w**2  # only for the length scales of the quadrature
    peak = abs(a / ei) ** 0.25
    scale = peak + (m * w**2 / abs(ei)) ** 0.25
    kmax = 200 * scale

    # |X(z = 0)| is about |numerator / D| |beta / 2a|, beta = |a / 4 EI|^(1/4): ask for 1e-10 of that at least
    size = abs(numerator / d) * abs(a / (4 * ei)) ** 0.25 / (2 * abs(a))

    def part(fn):
        g = lambda kap: fn(np.cos(kap * z) * x_of_kappa(kap))  # noqa: E731
        head, _ = integrate.quad(g, 0, kmax, limit=2000, points=[0.5 * peak, peak, 2 * peak, scale],
                                 epsabs=1e-10 * size, epsrel=1e-11)
        return head

    val = (part(np.real) + 1j * part(np.imag)) / math.pi
    # tail: |X(kappa)| < 2 |numerator / (D EI)| / kappa^4 beyond kmax; its integral < that / (3 kmax^3)
    tail_bound = 2 * abs(numerator / (d * ei)) / (3 * kmax**3) / math.pi
    return val, tail_bound


@pytest.mark.parametrize("support,fastener", PAPER_TRACKS)
@pytest.mark.parametrize("f", [0.0, 20.0, 46.0, 103.0, 200.0, 450.0])
@pytest.mark.parametrize("z", [0.0, 0.7, 2.5])
def test_receptance_matches_wavenumber_integral(support, fastener, f, z):
    track = paper_track(support, fastener)
    expected, tail = wavenumber_integral(track, f, z)
    got = rv.rail_receptance(track, f, z)
    x0 = abs(wavenumber_integral(track, f, 0.0)[0])
    assert abs(got - expected) <= 1e-7 * x0 + tail


def test_hetenyi_closed_form_is_the_wavenumber_integral():
    """The two independent routes of these tests agree with each other (so either can stand for the model)."""
    base = paper_track("floating_slab", "super_elastic")
    track = Track(replace(base.rail, loss_factor=0.05), base.pad, base.mass, base.bearing)
    for f in (0.0, 19.5, 95.0, 700.0):
        xr, xs = closed_form_receptances(track, f, np.array([0.0, 0.9]))
        for j, zj in enumerate((0.0, 0.9)):
            assert xr[j] == pytest.approx(wavenumber_integral(track, f, zj)[0], rel=1e-7, abs=1e-7 * abs(xr[0]))
            assert xs[j] == pytest.approx(wavenumber_integral(track, f, zj, "mass")[0], rel=1e-7, abs=1e-7 * abs(xs[0]))


# --------------------------------------------------------------------------- issue 15, item 5: the rail's damping
@pytest.mark.parametrize("eta_r", [0.02, 0.1])
@pytest.mark.parametrize("f", [150.0, 600.0, 1500.0, 3000.0])
def test_damped_rail_matches_wavenumber_integral(eta_r, f):
    """Rail.loss_factor > 0 on the continuous track, against the integral with E_r I_r (1 + i eta_r) built here.

    The same integral with E_r I_r (1 - i eta_r) (a sign slip) is far outside the tolerance at these
    frequencies, so a wrong sign of the rail's loss factor cannot pass; nor can an ignored one.
    """
    base = paper_track("booted_sleeper", "rail_pad")
    track = Track(replace(base.rail, loss_factor=eta_r), base.pad, base.mass, base.bearing)
    z = np.array([0.0, 0.3, 1.1])
    got = {"rail": rv.rail_receptance(track, f, z), "mass": rv.mass_receptance(track, f, z)}
    for which in ("rail", "mass"):
        x0 = abs(wavenumber_integral(track, f, 0.0, which)[0])
        for j, zj in enumerate(z):
            expected, tail = wavenumber_integral(track, f, zj, which)
            assert abs(got[which][j] - expected) <= 1e-7 * x0 + tail, (which, zj)
    x0 = abs(got["rail"][0])
    ei = base.rail.youngs_modulus * base.rail.second_moment
    flipped, _ = wavenumber_integral(track, f, 0.0, ei=ei * (1 - 1j * eta_r))
    ignored, _ = wavenumber_integral(track, f, 0.0, ei=ei)
    assert abs(flipped - got["rail"][0]) > 1e-3 * x0 and abs(ignored - got["rail"][0]) > 1e-3 * x0


# --------------------------------------------------------------------------- issue 15, item 2: Fig. 3's density
@pytest.mark.parametrize("support,fastener", PAPER_TRACKS)
@pytest.mark.parametrize("f", [10.0, 46.0, 150.0, 400.0])
def test_fig3_density_is_kb_kp_over_d_times_the_wavenumber_integral(support, fastener, f):
    """|k_b X_s(z)|/F = |k_b k_p / D X_r(z)|, with X_r(z) from the wavenumber integral at several z."""
    track = paper_track(support, fastener)
    z = np.array([0.0, 0.6, 1.5, 3.0])
    _, kp, kb, d = layers(track, f)
    got = rv.force_transmissibility_density(track, f, z)
    assert got.shape == z.shape
    scale = abs(kb * kp / d * wavenumber_integral(track, f, 0.0)[0])
    for j, zj in enumerate(z):
        xr, tail = wavenumber_integral(track, f, zj)
        expected = abs(kb * kp / d * xr)
        assert abs(got[j] - expected) <= 1e-7 * scale + abs(kb * kp / d) * tail, zj
        assert rv.force_transmissibility_density(track, f, zj) == pytest.approx(expected, rel=1e-6, abs=1e-7 * scale)
    # with a grid of frequencies too (each row the same, independently)
    f2 = np.array([f, 2 * f])
    grid = rv.force_transmissibility_density(track, f2, z)
    _, kp2, kb2, d2 = layers(track, f2)
    xr2, _ = closed_form_receptances(track, f2, z)
    np.testing.assert_allclose(grid, np.abs((kb2 * kp2 / d2)[:, None] * xr2), rtol=1e-9)


def complex_quad(func, length_scale, period, zmax, nodes=48):
    """int_0^zmax func(z) dz for a complex func of an array z: composite Gauss-Legendre.

    ``nodes`` points on each piece of at most four oscillation periods or one decay length (there the
    rule is exact to round-off for e^{kz}), all in one call of ``func``.
    """
    pieces = max(1, int(np.ceil(zmax / min(4 * period, length_scale))))
    edges = np.linspace(0.0, zmax, pieces + 1)
    x, weights = np.polynomial.legendre.leggauss(nodes)
    half, mid = 0.5 * np.diff(edges), 0.5 * (edges[:-1] + edges[1:])
    z = (mid[:, None] + half[:, None] * x[None, :]).ravel()
    values = np.asarray(func(z)).reshape(pieces, nodes)
    return np.sum(half[:, None] * weights[None, :] * values)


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
        kb = layer_k(t.bearing, 2 * np.pi * f)
        decay, period = decay_and_period(t, f)
        fb = 2 * complex_quad(lambda z: kb * rv.mass_receptance(t, f, z), 1 / decay, period, 50.0 / decay)
        assert abs(fb) == pytest.approx(totals[0][0], rel=1e-8)
    # ... while the local density at the load does depend on EI (the load spreads)
    assert totals[0][1] > 1.5 * totals[2][1]


def eq8_roots(track: Track, f: float):
    """The four roots of Eq. (8), E_r I_r k^4 + (k_f - m_r omega^2) = 0, by numpy.roots (companion matrix).

    k_f from the layers' k (1 + i eta) + i omega c (Eq. 4), E_r I_r (1 + i eta_r): all built here.
    """
    w, kp, kb, d = layers(track, f)
    kf = kp * (kb - track.mass * w**2) / d
    return np.roots([rail_ei(track.rail), 0, 0, 0, kf - rail_mass(track.rail) * w**2])


def assert_same_pair(k1, k2, kept, rtol=1e-9):
    """(k1, k2) is the set ``kept`` of two roots (in either order)."""
    assert len(kept) == 2
    scale = np.max(np.abs(kept))
    a, b = kept
    straight = max(abs(k1 - a), abs(k2 - b))
    crossed = max(abs(k1 - b), abs(k2 - a))
    assert min(straight, crossed) < rtol * scale, (k1, k2, kept)


def test_wavenumbers_solve_eq8_and_keep_the_decaying_pair():
    """Against numpy.roots of Eq. (8)'s quartic: the two roots with Re k < 0 (decaying towards +z)."""
    track = paper_track("floating_slab", "rail_pad")
    f = np.linspace(0, 3000, 301)
    k1, k2 = rv.wavenumbers(track, f)
    for i, fi in enumerate(f):
        roots = eq8_roots(track, fi)
        assert np.sum(roots.real < 0) == 2  # damped: two decaying, two growing, none on the axis
        assert_same_pair(k1[i], k2[i], roots[roots.real < 0])
    assert np.all(np.abs(k1 - k2) > 1e-9 * np.abs(k1))  # distinct roots
    # the same on a track with a damped rail and a viscous pad
    t = Track(replace(CHN60, loss_factor=0.03), Layer(60e6, 0.1, 2e4), 500.0, Layer(40e6, 0.3))
    for fi in (0.0, 35.0, 180.0, 900.0):
        roots = eq8_roots(t, fi)
        assert_same_pair(*rv.wavenumbers(t, fi), roots[roots.real < 0])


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
    """X_s = k_p / D X_r (Eq. 11) with k_p, D and Hetenyi's X_r built here; scalar and array z, column by column."""
    t = paper_track("booted_sleeper", "super_elastic")
    f = np.linspace(0, 500, 51)
    z = np.array([0.0, 0.4, 1.3, 3.0])
    _, xs = closed_form_receptances(t, f, z)
    grid = rv.mass_receptance(t, f, z)
    assert grid.shape == (51, 4)
    np.testing.assert_allclose(grid, xs, rtol=1e-9, atol=1e-12 * np.abs(xs[:, :1]).max())
    for j, zj in enumerate(z):  # an array z is the scalar z, column by column (issue 15, item 3)
        np.testing.assert_allclose(grid[:, j], rv.mass_receptance(t, f, zj), rtol=1e-13)
        np.testing.assert_allclose(rv.mass_receptance(t, f, zj), xs[:, j], rtol=1e-9,
                                   atol=1e-12 * np.abs(xs[:, :1]).max())
    # the mass layer is not the rail: X_s differs from X_r by far more than the tolerance
    assert np.all(np.abs(grid[1:, 0] - rv.rail_receptance(t, f[1:])) > 0.1 * np.abs(grid[1:, 0]))


@pytest.mark.parametrize("support,fastener", [("booted_sleeper", "rail_pad"), ("floating_slab", "super_elastic")])
@pytest.mark.parametrize("f", [0.0, 25.0, 120.0, 380.0])
def test_mass_receptance_with_an_array_z_matches_the_field_equations(support, fastener, f):
    """Issue 15, item 3: mass_receptance(t, f, z_array) against the 2 x 2 field system integrated over kappa.

    The reference does not use Eq. (11) at all: X_s(kappa) is the second unknown of Eqs. (2)-(3)
    in the wavenumber domain. Both the (f, z) grid and the scalar-f row are checked.
    """
    track = paper_track(support, fastener)
    z = np.array([0.0, 0.5, 1.2, 2.8])
    row = rv.mass_receptance(track, f, z)
    grid = rv.mass_receptance(track, [f, f + 10.0], z)
    x0 = abs(wavenumber_integral(track, f, 0.0, "mass")[0])
    for j, zj in enumerate(z):
        expected, tail = wavenumber_integral(track, f, zj, "mass")
        assert abs(row[j] - expected) <= 1e-7 * x0 + tail, zj
        assert abs(grid[0, j] - expected) <= 1e-7 * x0 + tail, zj
        assert grid[1, j] == pytest.approx(rv.mass_receptance(track, f + 10.0, zj), rel=1e-13)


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
    """A pad that stiffens with frequency, as measured super-elastic pads do, against Hetenyi's form and the
    two-mass system with k_p(f) evaluated here."""
    g = lambda f: 20e6 * (1 + 0.5 * np.asarray(f) / 100) * (1 + 0.25j)  # noqa: E731
    pad = Layer.from_function(g)
    assert pad.stiffness == pytest.approx(20e6) and pad.loss_factor == pytest.approx(0.25)
    t = Track(CHN60, pad, 300.0, Layer(25e6, 0.25))
    f = np.array([0.0, 100.0, 200.0, 450.0])
    w = 2 * np.pi * f
    kp, kb = g(f), 25e6 * (1 + 0.25j)
    d = kp + kb - 300.0 * w**2
    kf = kp * (kb - 300.0 * w**2) / d
    m = rail_mass(CHN60)
    z = np.array([0.0, 0.8])
    xr = hetenyi_receptance(rail_ei(CHN60), kf - m * w**2, z)
    np.testing.assert_allclose(rv.rail_receptance(t, f, z), xr, rtol=1e-9)
    np.testing.assert_allclose(rv.mass_receptance(t, f, z), (kp / d)[:, None] * xr, rtol=1e-9)
    # the total forces: Eq. (12) is the two-mass system (rail m_r on k_p(f), mass rho_l on k_b)
    delta = kp * (kb - 300.0 * w**2) - m * w**2 * d
    np.testing.assert_allclose(rv.force_transmissibility(t, f), np.abs(kp * kb / delta), rtol=1e-12)
    # ... and against the wavenumber integral of the 2 x 2 field system (no Hetenyi, no k_f), k_p(f) from g here
    for i, fi in enumerate(f):
        for j, zj in enumerate(z):
            for which, got in (("rail", rv.rail_receptance(t, fi, zj)), ("mass", rv.mass_receptance(t, fi, zj))):
                expected, tail = wavenumber_integral(t, fi, zj, which, kp=g(fi))
                assert abs(got - expected) <= 1e-7 * abs(xr[i, 0]) + tail, (fi, zj, which)
    # the stiffening is seen: at 450 Hz the pad is 3.25 times as stiff as at 0 Hz, and X_r differs from a constant pad
    const = Track(CHN60, Layer(20e6, 0.25), 300.0, Layer(25e6, 0.25))
    assert abs(rv.rail_receptance(const, 450.0) / xr[-1, 0] - 1) > 0.01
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
