"""The paper's own statements about Sect. 3 and Fig. 2, checked on the model.

Where the paper says "about", the test states how far the model is from the paper's number, and pins
the model's own number against an independent route: Eq. (12) integrated in closed form is the
two-mass system of the rail mass m_r on the pad k_p over the mass layer rho_l on the bearing k_b (all
per metre), which the test solves itself with numpy (``two_mass``), from the paper's numbers typed
here. The numbers quoted in the comments (224.72 Hz, 6.9 %, ...) are that system's, on this 0.01 Hz grid.
"""

import math

import numpy as np
import pytest
from scipy import optimize
from scipy.linalg import eigh

import railvib_lib as rv
from railvib_lib import paper_track

F = np.linspace(1.0, 600.0, 59901)  # 0.01 Hz steps
SUPPORTS = ("booted_sleeper", "floating_slab")
FASTENERS = ("rail_pad", "super_elastic")

# the paper's Sect. 3, typed here: rho_l (kg/m), k_b and k_p (N/m^2), eta = 0.25; CHN60 with E = 2.1e11 Pa and
# rho = 7850 kg/m^3 (not in the paper)
PAPER = {"booted_sleeper": (300.0, 25e6), "floating_slab": (1000.0, 15e6)}
PADS = {"rail_pad": 100e6, "super_elastic": 20e6}
M_R = 7850.0 * 7.745e-3
ETA = 0.25


def two_mass(support, fastener, f, eta=ETA, m_r=M_R):
    """(F_pad/F, F_b/F): the 2 x 2 system [k_p - m_r w^2, -k_p; -k_p, k_p + k_b - rho_l w^2] x = [1, 0]
    solved by numpy.linalg.solve at every frequency; F_pad = k_p (x_1 - x_2), F_b = k_b x_2."""
    mass, kb = PAPER[support]
    kp = PADS[fastener] * (1 + 1j * eta)
    kb = kb * (1 + 1j * eta)
    w2 = (2 * np.pi * np.atleast_1d(np.asarray(f, dtype=float))) ** 2
    k = np.empty(w2.shape + (2, 2), dtype=complex)
    k[:, 0, 0], k[:, 0, 1], k[:, 1, 0], k[:, 1, 1] = kp - m_r * w2, -kp, -kp, kp + kb - mass * w2
    x = np.linalg.solve(k, np.broadcast_to(np.array([1.0, 0.0], dtype=complex), w2.shape + (2,))[..., None])[..., 0]
    return kp * (x[:, 0] - x[:, 1]), kb * x[:, 1]


def undamped_two_mass_frequencies(support, fastener):
    """(lower, upper) natural frequencies of the undamped two-mass system, Hz (scipy.linalg.eigh of K, M)."""
    mass, kb = PAPER[support]
    kp = PADS[fastener]
    w2 = eigh(np.array([[kp, -kp], [-kp, kp + kb]]), np.diag([M_R, mass]), eigvals_only=True)
    return tuple(np.sqrt(w2) / (2 * np.pi))


def local_maxima(y):
    return np.flatnonzero((y[1:-1] > y[:-2]) & (y[1:-1] > y[2:])) + 1


def test_paper_parameters():
    t = paper_track("booted_sleeper", "rail_pad")
    assert t.rail.area == 7.745e-3 and t.rail.second_moment == 3.217e-5
    assert t.rail.youngs_modulus == 2.1e11 and t.rail.density == 7850.0
    assert t.pad.stiffness == 100e6 and t.pad.loss_factor == 0.25
    assert t.mass == 300.0 and t.bearing.stiffness == 25e6 and t.bearing.loss_factor == 0.25
    t = paper_track("floating_slab", "super_elastic")
    assert t.pad.stiffness == 20e6 and t.mass == 1000.0 and t.bearing.stiffness == 15e6
    assert rv.UIC60.area == pytest.approx(76.70e-4) and rv.UIC60.second_moment == pytest.approx(3038.3e-8)
    assert rv.CHN60.mass_per_length == pytest.approx(60.80, abs=0.01)
    assert rv.CHN60.bending_stiffness == pytest.approx(6.7557e6, rel=1e-4)


def test_natural_frequencies_46_and_19_5_hz():
    assert rv.natural_frequency(paper_track("booted_sleeper")) == pytest.approx(46.0, abs=0.1)
    assert rv.natural_frequency(paper_track("floating_slab")) == pytest.approx(19.5, abs=0.05)


@pytest.mark.parametrize("support", SUPPORTS)
@pytest.mark.parametrize("fastener", FASTENERS)
def test_fig2_curves_are_the_two_mass_system(support, fastener):
    """The independent route of this file reproduces the library's Fig. 2 curves (Eq. 12) to round-off."""
    t = paper_track(support, fastener)
    pad, bearing = two_mass(support, fastener, F)
    np.testing.assert_allclose(rv.pad_force_transmissibility(t, F), np.abs(pad), rtol=1e-11)
    np.testing.assert_allclose(rv.force_transmissibility(t, F), np.abs(bearing), rtol=1e-11)


# the model's crossing T_F = 1 above f_n, in units of f_n (the two-mass system's, to +-0.001)
CROSSING = {("booted_sleeper", "rail_pad"): 1.309, ("booted_sleeper", "super_elastic"): 1.468,
            ("floating_slab", "rail_pad"): 1.378, ("floating_slab", "super_elastic"): 1.403}


@pytest.mark.parametrize("support", SUPPORTS)
@pytest.mark.parametrize("fastener", FASTENERS)
def test_transmissibility_one_at_low_f_above_one_near_fn_below_one_above_sqrt2_fn(support, fastener):
    """"Close to one at low frequencies and greater than one around the natural frequency ... Above sqrt(2)
    times the natural frequency, the force transmissibility becomes less than one."

    sqrt(2) f_n is exact for one mass on a hysteretic spring (checked below in that limit); on the paper's
    tracks the rail mass and the pad move the crossing to 1.31-1.47 f_n (CROSSING): 7 % below to 4 % above.
    """
    t = paper_track(support, fastener)
    mass, kb = PAPER[support]
    fn = math.sqrt(kb / mass) / (2 * math.pi)  # typed here, not rv.natural_frequency
    assert rv.natural_frequency(t) == pytest.approx(fn, rel=1e-12)
    tf = rv.force_transmissibility(t, F)
    assert rv.force_transmissibility(t, 0.5) == pytest.approx(abs(two_mass(support, fastener, 0.5)[1][0]), rel=1e-12)
    assert abs(rv.force_transmissibility(t, 0.5) - 1) < 0.01
    at_fn = rv.force_transmissibility(t, fn)
    assert at_fn == pytest.approx(abs(two_mass(support, fastener, fn)[1][0]), rel=1e-12)
    assert at_fn > 3.2  # "greater than one": 3.3 to 4.2 at f_n
    # the crossing, by Brent's method on the library and on the two-mass system
    model = optimize.brentq(lambda x: rv.force_transmissibility(t, x) - 1.0, fn, 2 * fn, xtol=1e-12)
    reference = optimize.brentq(lambda x: abs(two_mass(support, fastener, x)[1][0]) - 1.0, fn, 2 * fn, xtol=1e-12)
    assert model == pytest.approx(reference, rel=1e-9)
    assert model / fn == pytest.approx(CROSSING[support, fastener], abs=1e-3)
    assert abs(model / (math.sqrt(2) * fn) - 1) < 0.08  # the paper's sqrt(2) f_n, within 8 %
    # one crossing only: above it the track isolates everywhere up to 600 Hz, below it (above 1 Hz) it does not
    assert np.all(tf[F > model] < 1.0) and np.all(tf[F < model] > 1.0)


def test_sqrt2_fn_is_exact_for_one_mass_on_a_hysteretic_spring():
    """The paper's sqrt(2) f_n in its own limit: a rigid pad and a rail of negligible mass."""
    from dataclasses import replace

    base = paper_track("booted_sleeper", "rail_pad")
    light = replace(base.rail, density=1e-6)
    t = rv.Track(light, rv.Layer(1e15, 0.25), base.mass, base.bearing)
    fn = math.sqrt(25e6 / 300.0) / (2 * math.pi)
    cross = optimize.brentq(lambda x: rv.force_transmissibility(t, x) - 1.0, fn, 2 * fn, xtol=1e-12)
    assert cross == pytest.approx(math.sqrt(2) * fn, rel=1e-6)
    # |k_b (1 + i eta) / (k_b (1 + i eta) - M w^2)| at 2 f_n, where M w^2 = 4 k_b: |1 + i/4| / |-3 + i/4|
    w2 = (2 * math.pi * 2 * fn) ** 2
    one_mass = abs(25e6 * (1 + 0.25j) / (25e6 * (1 + 0.25j) - 300.0 * w2))  # = sqrt(1.0625 / 9.0625)
    assert one_mass == pytest.approx(math.sqrt(1.0625 / 9.0625), rel=1e-12)
    assert rv.force_transmissibility(t, 2 * fn) == pytest.approx(one_mass, rel=1e-6)


# the pad-force peaks on the 0.01 Hz grid (two-mass system): Hz
PAD_PEAK = {("booted_sleeper", "rail_pad"): 224.72, ("booted_sleeper", "super_elastic"): 102.41,
            ("floating_slab", "rail_pad"): 210.28, ("floating_slab", "super_elastic"): 94.15}


@pytest.mark.parametrize("support", SUPPORTS)
def test_pad_force_peaks_near_200_and_100_hz(support):
    """"For the rail-pad ... the highest force transmissibility appears at about 200Hz, whereas for the
    super-elastic rail-fastener ... at about 100Hz." The model: 224.7 / 210.3 Hz (12 % / 5 % above 200 Hz)
    and 102.4 / 94.2 Hz (within 6 % of 100 Hz)."""
    for fastener in FASTENERS:
        curve = rv.pad_force_transmissibility(paper_track(support, fastener), F)
        reference_curve = np.abs(two_mass(support, fastener, F)[0])
        got, reference = F[np.argmax(curve)], F[np.argmax(reference_curve)]
        assert got == pytest.approx(reference, abs=0.011)
        assert curve.max() == pytest.approx(reference_curve.max(), rel=1e-9)  # and its height (3.1 to 3.9)
        assert got == pytest.approx(PAD_PEAK[support, fastener], abs=0.011)
        # the damped peak sits just above the undamped upper two-mass frequency (by 0.2 % at most)
        upper = undamped_two_mass_frequencies(support, fastener)[1]
        assert 0 <= got / upper - 1 < 0.002 or abs(got - upper) < 0.011
    rail_pad, super_elastic = PAD_PEAK[support, "rail_pad"], PAD_PEAK[support, "super_elastic"]
    assert abs(rail_pad / 200 - 1) < 0.13 and abs(super_elastic / 100 - 1) < 0.06
    # the lecturer's estimate sqrt(k_p/m_r)/2pi: 204 Hz and 91 Hz (the sleeper is not held still: too low)
    m_r = rv.CHN60.mass_per_length
    assert np.sqrt(100e6 / m_r) / (2 * np.pi) == pytest.approx(204, abs=1)
    assert np.sqrt(20e6 / m_r) / (2 * np.pi) == pytest.approx(91.2, abs=0.5)


@pytest.mark.parametrize("fastener", FASTENERS)
def test_pad_force_almost_independent_of_support(fastener):
    """"The force transmitted to the pad or super-elastic rail-fastener is almost not influenced by the base
    support type." The model: the peak moves by 6.9 % (rail pad) or 8.8 % (super-elastic) in frequency and
    13.0 % or 19.0 % in height; above 300 Hz the curves differ by at most 13.1 % or 1.5 %."""
    a = rv.pad_force_transmissibility(paper_track("booted_sleeper", fastener), F)
    b = rv.pad_force_transmissibility(paper_track("floating_slab", fastener), F)
    ra, rb = np.abs(two_mass("booted_sleeper", fastener, F)[0]), np.abs(two_mass("floating_slab", fastener, F)[0])
    shift = F[np.argmax(a)] / F[np.argmax(b)] - 1
    height = a.max() / b.max() - 1
    assert shift == pytest.approx(F[np.argmax(ra)] / F[np.argmax(rb)] - 1, abs=1e-9)
    assert height == pytest.approx(ra.max() / rb.max() - 1, rel=1e-9)
    expected = {"rail_pad": (0.0687, -0.1301, 0.1307), "super_elastic": (0.0877, -0.1903, 0.0151)}[fastener]
    assert shift == pytest.approx(expected[0], abs=2e-4)
    assert height == pytest.approx(expected[1], abs=2e-4)
    band = F > 300
    assert np.max(np.abs(a[band] / b[band] - 1)) == pytest.approx(expected[2], abs=2e-4)


# the two peaks of T_F (Hz, 0.01 Hz grid): near the lower undamped two-mass mode and below the pad peak
TF_PEAKS = {("booted_sleeper", "rail_pad"): (41.79, 215.84), ("booted_sleeper", "super_elastic"): (41.25, 97.17),
            ("floating_slab", "rail_pad"): (18.93, 202.34), ("floating_slab", "super_elastic"): (18.92, 90.41)}


@pytest.mark.parametrize("support", SUPPORTS)
def test_infrastructure_force_has_peaks_at_the_pad_peaks(support):
    """"The force transmissibility to the infrastructure can be seen to have peaks corresponding to the
    frequencies, at which the force transmissibility to the pad ... shows peaks." The model: two peaks,
    one 0.05-0.5 % above the lower undamped two-mass frequency (below f_n), one 3.8-5.1 % below the pad peak."""
    for fastener in FASTENERS:
        t = paper_track(support, fastener)
        tf, tp = rv.force_transmissibility(t, F), rv.pad_force_transmissibility(t, F)
        peaks = F[local_maxima(tf)]
        reference_curve = np.abs(two_mass(support, fastener, F)[1])
        reference = F[local_maxima(reference_curve)]
        assert len(peaks) == 2 and len(reference) == 2
        np.testing.assert_allclose(peaks, reference, atol=0.011)
        # and their heights (4.1 to 4.9 at the lower peak, 0.04 to 0.86 at the upper one)
        np.testing.assert_allclose(tf[local_maxima(tf)], reference_curve[local_maxima(reference_curve)], rtol=1e-9)
        np.testing.assert_allclose(peaks, TF_PEAKS[support, fastener], atol=0.011)
        lower, _ = undamped_two_mass_frequencies(support, fastener)
        assert 0 < peaks[0] / lower - 1 < 0.006 and peaks[0] < rv.natural_frequency(t)
        assert -0.052 < peaks[1] / F[np.argmax(tp)] - 1 < -0.037
