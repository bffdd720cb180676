"""The paper's own statements about Sect. 3 and Fig. 2, checked on the model.

Where the paper says "about", the test brackets the value and the exact number
the model gives is in the notebooks and the issue notes.
"""

import numpy as np
import pytest

import railvib_lib as rv
from railvib_lib import paper_track

F = np.linspace(1.0, 600.0, 59901)  # 0.01 Hz steps
SUPPORTS = ("booted_sleeper", "floating_slab")
FASTENERS = ("rail_pad", "super_elastic")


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
def test_transmissibility_one_at_low_f_above_one_near_fn_below_one_above_sqrt2_fn(support, fastener):
    t = paper_track(support, fastener)
    fn = rv.natural_frequency(t)
    tf = rv.force_transmissibility(t, F)
    assert rv.force_transmissibility(t, 0.5) == pytest.approx(1.0, abs=0.01)
    assert rv.force_transmissibility(t, fn) > 1.0
    # the crossing T_F = 1 above f_n: the paper says sqrt(2) f_n (exact for a one-mass
    # system with hysteretic damping); the rail mass and the pad shift it a little.
    cross = F[np.argmax((F > fn) & (tf < 1.0))]
    assert 1.25 * fn < cross < 1.5 * fn
    assert np.all(tf[F > 1.5 * fn] < 1.0)


@pytest.mark.parametrize("support", SUPPORTS)
def test_pad_force_peaks_near_200_and_100_hz(support):
    peak = {p: F[np.argmax(rv.pad_force_transmissibility(paper_track(support, p), F))] for p in FASTENERS}
    assert 190 < peak["rail_pad"] < 240
    assert 85 < peak["super_elastic"] < 115
    # the lecturer's estimate sqrt(k_p/m_r)/2pi: 204 Hz and 91 Hz
    m_r = rv.CHN60.mass_per_length
    assert np.sqrt(100e6 / m_r) / (2 * np.pi) == pytest.approx(204, abs=1)
    assert np.sqrt(20e6 / m_r) / (2 * np.pi) == pytest.approx(91.2, abs=0.5)


@pytest.mark.parametrize("fastener", FASTENERS)
def test_pad_force_almost_independent_of_support(fastener):
    a = rv.pad_force_transmissibility(paper_track("booted_sleeper", fastener), F)
    b = rv.pad_force_transmissibility(paper_track("floating_slab", fastener), F)
    # "almost not influenced by the base support type": the pad peak moves by
    # under 10 % in frequency and under 25 % in height (the model: 6-9 % and 13-19 %)
    assert abs(F[np.argmax(a)] / F[np.argmax(b)] - 1) < 0.1
    assert abs(a.max() / b.max() - 1) < 0.25
    # and well above the pad resonance the two coincide
    band = F > 300
    assert np.max(np.abs(np.log(a[band] / b[band]))) < np.log(1.15)


@pytest.mark.parametrize("support", SUPPORTS)
def test_infrastructure_force_has_peaks_at_the_pad_peaks(support):
    for fastener in FASTENERS:
        t = paper_track(support, fastener)
        tf, tp = rv.force_transmissibility(t, F), rv.pad_force_transmissibility(t, F)
        local_max = np.flatnonzero((tf[1:-1] > tf[:-2]) & (tf[1:-1] > tf[2:])) + 1
        # one peak near the mass-spring resonance, one near the pad peak, no others
        assert len(local_max) == 2
        assert F[local_max[0]] < rv.natural_frequency(t)
        assert abs(F[local_max[1]] / F[np.argmax(tp)] - 1) < 0.1
