"""Discrete sleepers and the Timoshenko rail, against independent routes."""

import math
from dataclasses import replace

import numpy as np
import pytest
from scipy import integrate

import railvib_lib as rv
from railvib_lib import CHN60, DiscreteTrack, Layer

DAMPED_RAIL = replace(CHN60, loss_factor=0.02)


def booted(spacing=0.6, n=241, rail=DAMPED_RAIL):
    """The paper's booted-sleeper track with the rail pad, on discrete sleepers."""
    return DiscreteTrack(rail, Layer(100e6 * spacing, 0.25), 300.0 * spacing, Layer(25e6 * spacing, 0.25), spacing, n)


def wavenumber_integral(rail, f, x, beam):
    """(1/pi) int_0^inf cos(kappa x) W/F d kappa, with W/F from the beam equations in the wavenumber domain."""
    w2 = (2 * math.pi * f) ** 2
    ei, gak = rail.complex_bending_stiffness, rail.complex_shear_stiffness
    ra, ri = rail.density * rail.area, rail.density * rail.second_moment

    def wf(kap):
        if beam == "euler":
            return 1 / (ei * kap**4 - ra * w2)
        d2 = gak + ei * kap**2 - ri * w2
        return 1 / (gak * kap**2 * (ei * kap**2 - ri * w2) / d2 - ra * w2)

    scale = (ra * w2 / abs(ei)) ** 0.25
    kmax = 400 * scale
    total = 0j
    for part, unit in ((np.real, 1), (np.imag, 1j)):
        total += unit * integrate.quad(lambda k: part(np.cos(k * x) * wf(k)), 0, kmax, limit=4000,
                                       points=np.linspace(0.2, 3, 15) * scale, epsabs=0, epsrel=1e-10)[0]
    if beam == "timoshenko" and x == 0:
        total += 1 / (gak * kmax)  # the tail: W/F -> 1/(kappa G A kappa^2), shear-dominated
    return total / math.pi


@pytest.mark.parametrize("beam", ["euler", "timoshenko"])
@pytest.mark.parametrize("f", [50.0, 800.0, 2500.0])
@pytest.mark.parametrize("x", [0.0, 0.45])
def test_free_beam_green_function_matches_wavenumber_integral(beam, f, x):
    rail = replace(CHN60, loss_factor=0.05)
    got = rv.free_beam_green(rail, [f], x, beam)[0]
    assert got == pytest.approx(wavenumber_integral(rail, f, x, beam), rel=2e-6)


def test_euler_green_function_is_cremer_heckl():
    f = np.array([100.0, 1000.0])
    w = 2 * np.pi * f
    kappa = (CHN60.mass_per_length * w**2 / CHN60.bending_stiffness) ** 0.25
    np.testing.assert_allclose(rv.free_beam_green(CHN60, f, 0.0), -(1 + 1j) / (4 * CHN60.bending_stiffness * kappa**3))


def test_dense_sleepers_tend_to_the_continuous_model():
    dense = booted(spacing=0.1, n=601)
    f = np.array([10.0, 46.0, 100.0, 200.0, 400.0])
    cont = rv.rail_receptance(rv.smeared(dense), f)
    np.testing.assert_allclose(rv.discrete_rail_receptance(dense, f), cont, rtol=2e-3)
    np.testing.assert_allclose(rv.discrete_rail_receptance(dense, f, load_at=0.05), cont, rtol=2e-3)
    # ... and coarser sleepers depart more (so the comparison can fail)
    coarse = booted(spacing=0.6)
    err_coarse = np.abs(rv.discrete_rail_receptance(coarse, [400.0]) / rv.rail_receptance(rv.smeared(coarse), 400.0) - 1)
    err_dense = np.abs(rv.discrete_rail_receptance(dense, [400.0]) / cont[-1] - 1)
    assert err_coarse > 3 * err_dense


def test_smeared_properties():
    t = rv.smeared(booted())
    assert t.pad.stiffness == pytest.approx(100e6) and t.mass == pytest.approx(300.0)
    assert t.bearing.stiffness == pytest.approx(25e6) and t.pad.loss_factor == 0.25


def test_number_of_sleepers_has_converged():
    f = np.array([20.0, 300.0, 1000.0, 1500.0, 3000.0])
    for beam in ("euler", "timoshenko"):
        a = rv.discrete_rail_receptance(booted(n=241), f, beam=beam)
        b = rv.discrete_rail_receptance(booted(n=361), f, beam=beam)
        np.testing.assert_allclose(a, b, rtol=5e-3)


def test_timoshenko_with_huge_shear_modulus_tends_to_euler_apart_from_rotary_inertia():
    stiff_shear = replace(CHN60, shear_modulus=CHN60.shear_modulus * 1e6)
    f = np.array([20.0, 200.0, 2000.0])
    timo = rv.free_beam_green(stiff_shear, f, 0.0, "timoshenko")
    euler = rv.free_beam_green(CHN60, f, 0.0, "euler")
    kappa = (CHN60.mass_per_length * (2 * np.pi * f) ** 2 / CHN60.bending_stiffness) ** 0.25
    rotary = CHN60.second_moment / CHN60.area * kappa**2  # (radius of gyration x wavenumber)^2
    err = np.abs(timo / euler - 1)
    assert np.all(err < rotary) and np.all(err > 0.1 * rotary)  # what is left is rotary inertia, of that order
    # with the real shear modulus the difference is much larger at high frequency
    real = rv.free_beam_green(CHN60, f[-1:], 0.0, "timoshenko")
    assert abs(real[0] / euler[-1] - 1) > 5 * err[-1]


def test_euler_pinned_pinned_frequency():
    L = 0.6
    expected = (math.pi / L) ** 2 * math.sqrt(CHN60.bending_stiffness / CHN60.mass_per_length) / (2 * math.pi)
    assert rv.pinned_pinned_frequency(CHN60, L) == pytest.approx(expected, rel=1e-12)
    assert 1400 < expected < 1500


def test_timoshenko_pinned_pinned_frequency_has_the_span_wavenumber():
    f_pp = rv.pinned_pinned_frequency(CHN60, 0.6, "timoshenko")
    k1, k2 = rv.timoshenko_wavenumbers(CHN60, f_pp)
    assert min(abs(k1 - (-1j * math.pi / 0.6)), abs(k2 - (-1j * math.pi / 0.6))) < 1e-8 * math.pi / 0.6
    assert f_pp < rv.pinned_pinned_frequency(CHN60, 0.6)  # shear and rotary inertia soften the rail


@pytest.mark.parametrize("beam", ["euler", "timoshenko"])
def test_pinned_pinned_peak_appears_at_mid_span(beam):
    t = booted()
    f = np.linspace(600.0, 2000.0, 281)
    mid = np.abs(rv.discrete_rail_receptance(t, f, load_at=0.3, beam=beam))
    above = np.abs(rv.discrete_rail_receptance(t, f, load_at=0.0, beam=beam))
    f_peak = f[np.argmax(mid / above)]
    assert abs(f_peak / rv.pinned_pinned_frequency(t.rail, 0.6, beam) - 1) < 0.1


@pytest.mark.parametrize("beam", ["euler", "timoshenko"])
def test_symmetry_and_reciprocity(beam):
    t = booted(n=61)
    f = np.array([80.0, 700.0, 1800.0])
    x = np.array([0.17, 1.3])
    np.testing.assert_allclose(rv.discrete_rail_receptance(t, f, x, beam=beam),
                               rv.discrete_rail_receptance(t, f, -x, beam=beam), rtol=1e-9)
    a, b = 0.13, 1.9
    ab = rv.discrete_rail_receptance(t, f, b, load_at=a, beam=beam)
    ba = rv.discrete_rail_receptance(t, f, a, load_at=b, beam=beam)
    np.testing.assert_allclose(ab, ba, rtol=1e-9)


def test_passive_and_shapes():
    t = booted(n=61)
    f = np.linspace(5.0, 3000.0, 50)
    alpha = rv.discrete_rail_receptance(t, f)
    assert alpha.shape == (50,) and np.all(alpha.imag <= 0)
    assert rv.discrete_rail_receptance(t, f, np.array([0.0, 0.3])).shape == (50, 2)
    assert np.ndim(rv.discrete_rail_receptance(t, 100.0)) == 0


def test_bad_input():
    with pytest.raises(ValueError, match="n_sleepers"):
        booted(n=100)
    with pytest.raises(ValueError, match=r"spacing = -0\.6"):
        DiscreteTrack(CHN60, Layer(6e7), 180.0, Layer(1.5e7), -0.6)
    with pytest.raises(ValueError, match="beam"):
        rv.discrete_rail_receptance(booted(n=11), [10.0], beam="rayleigh")
    with pytest.raises(ValueError, match="f > 0"):
        rv.discrete_rail_receptance(booted(n=11), [0.0, 10.0])
    with pytest.raises(ValueError, match="shear_coefficient"):
        replace(CHN60, shear_coefficient=0.0)


# --------------------------------------------------------------------------- continuous track, Timoshenko rail
@pytest.mark.parametrize("f", [0.0, 60.0, 300.0, 1500.0])
def test_continuous_timoshenko_matches_wavenumber_integral(f):
    """W/F = 1 / (kGA kap^2 (EI kap^2 - rho I w^2) / (kGA + EI kap^2 - rho I w^2) + k_f - rho A w^2)."""
    track = rv.paper_track("booted_sleeper", "rail_pad")
    rail = track.rail
    w2 = (2 * math.pi * f) ** 2
    kf = complex(rv.foundation_stiffness(track, f))
    ei, gak = rail.complex_bending_stiffness, rail.complex_shear_stiffness
    ra, ri = rail.mass_per_length, rail.density * rail.second_moment

    def wf(kap):
        d2 = gak + ei * kap**2 - ri * w2
        return 1 / (gak * kap**2 * (ei * kap**2 - ri * w2) / d2 + kf - ra * w2)

    scale = abs((kf - ra * w2) / ei) ** 0.25 + abs(ra * w2 / ei) ** 0.25
    kmax = 2000 * scale
    val = sum(unit * integrate.quad(lambda k: part(wf(k)), 0, kmax, limit=4000, points=np.linspace(0.2, 4, 20) * scale,
                                    epsabs=0, epsrel=1e-11)[0] for part, unit in ((np.real, 1), (np.imag, 1j)))
    val = (val + 1 / (gak * kmax)) / math.pi  # + tail, W/F -> 1/(kGA kap^2)
    assert rv.rail_receptance(track, f, beam="timoshenko") == pytest.approx(val, rel=1e-6)


def test_continuous_timoshenko_tends_to_euler_with_huge_shear_modulus():
    t = rv.paper_track("floating_slab", "super_elastic")
    stiff = rv.Track(replace(t.rail, shear_modulus=t.rail.shear_modulus * 1e6), t.pad, t.mass, t.bearing)
    f = np.array([0.0, 50.0, 500.0])
    np.testing.assert_allclose(rv.rail_receptance(stiff, f, beam="timoshenko"), rv.rail_receptance(t, f), rtol=2e-2)
    assert abs(rv.rail_receptance(stiff, 0.0, beam="timoshenko") / rv.rail_receptance(t, 0.0) - 1) < 1e-5  # static


def test_dense_timoshenko_sleepers_tend_to_the_continuous_timoshenko_track():
    dense = booted(spacing=0.1, n=601)
    f = np.array([30.0, 150.0, 400.0])
    np.testing.assert_allclose(rv.discrete_rail_receptance(dense, f, beam="timoshenko"),
                               rv.rail_receptance(rv.smeared(dense), f, beam="timoshenko"), rtol=2e-3)
