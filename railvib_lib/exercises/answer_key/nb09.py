"""Notebook 09's answer key: model solutions, 09.2's reference, answers that must fail
(lecturer's copy only)."""

import math
from functools import lru_cache

import sympy as sp
from scipy.optimize import brentq

import railvib_lib as rv

from .. import _nb09
from .._nb09 import EI, k_w, m
from ._provide import provide


def _winkler(factor=math.sqrt(2.0)):
    return factor * (50e6 * rv.CHN60.bending_stiffness) ** 0.25 / math.sqrt(
        rv.CHN60.mass_per_length)


provide("09.1", solution=lambda: _winkler(),
        wrong=(lambda: _winkler(1.0),              # no sqrt 2
               lambda: 3.6 * _winkler(),           # km/h
               lambda: 1.2 * _winkler()))          # off by 20 %


def _omega_cr():
    """omega = k* c_cr with k* = (k_w/EI)^(1/4), c_cr = sqrt(2) (k_w EI)^(1/4)/sqrt(m)."""
    return sp.sqrt(2 * k_w / m)


provide("09.2", expected=_omega_cr,
        solution=lambda: sp.Eq(sp.Symbol("omega"), sp.sqrt(2) * sp.sqrt(k_w) / sp.sqrt(m)),
        wrong=(lambda: sp.sqrt(k_w / m),                                  # the cut-on
               lambda: (k_w / EI) ** sp.Rational(1, 4),                   # the wavenumber
               lambda: sp.Eq(sp.Symbol("banana"), _omega_cr())))          # the wrong left side


def _band_100(fastener="rail_pad", speed=100 / 3.6):
    return float(rv.moving_band_differences(
        rv.paper_track("floating_slab", fastener), rv.PAPER_WHEEL, speeds=speed,
        bands=rv.third_octave_bands(20, 20))["interaction"][0, 0])


provide("09.3", solution=lambda: round(_band_100(), 2),
        wrong=(lambda: _band_100(speed=100.0),              # m/s for km/h
               lambda: _band_100("super_elastic"),          # the other fastener
               lambda: 0.0,                                 # the standing wheel's answer
               lambda: 0.975,                               # interpolated from the print
               lambda: 1.0))


@lru_cache(maxsize=None)
def _softest():
    """The softest k_p (N/m²) meeting both bounds of 09.4 (each quantity rises as k_p falls)."""
    by_peak = brentq(lambda k: _nb09._peak(k) - _nb09.BOUND_4, 10e6, 400e6, xtol=2e4)
    by_sag = brentq(lambda k: _nb09._sag(k) - _nb09.SAG_4, 1e6, 400e6, xtol=2e4)
    return max(by_peak, by_sag)


provide("09.4", solution=lambda: 1.01 * _softest(),
        wrong=(lambda: 20e6,                                          # the super-elastic: too soft
               lambda: 0.9 * _softest(),   # too soft
               lambda: 200e6,                                         # meets both, not the softest
               lambda: _softest() / 1e6))   # MN/m², not N/m²
