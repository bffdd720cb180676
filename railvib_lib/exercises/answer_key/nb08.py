"""Notebook 08's answer key: model solutions, 08.2's reference, answers that must fail (lecturer's copy only)."""

from functools import lru_cache

import sympy as sp
from scipy.optimize import brentq

from .. import _nb08
from .._nb08 import a, beta
from ._provide import provide

provide("08.1", solution=lambda: 4.343 / (72 * 0.6),
        wrong=(lambda: 4.343 / (66 * 0.6),          # the last position, not the sum of the weights
               lambda: 8.686 / (72 * 0.6),          # 20 log10 e instead of 10 log10 e
               lambda: 4.343 / 72,                  # per span, not per metre
               lambda: 4.343 / (29 * 0.6)))         # the number of positions


def _ratio():
    """TDR_EN (continuum) / TDR_wave for X = C1 (e^{k1 z} + i e^{k2 z}), k2 = -a - i beta, k1 = -beta + i a."""
    return 2 * beta * (a + beta) / (a**2 + 4 * a * beta + beta**2)


provide("08.2", expected=_ratio,
        solution=lambda: 2 / (1 + a / beta + 2 * a / (a + beta)),
        wrong=(lambda: 2 / (1 + 3 * a / beta),                       # the approximation for a << beta
               lambda: sp.Integer(2),                                # the near field alone
               lambda: 1 / _ratio(),                                 # upside down
               lambda: _ratio() / 2,                                 # |X(0)|^2 = |C1|^2
               lambda: sp.Eq(sp.Symbol("banana"), _ratio())))        # the wrong left side

@lru_cache(maxsize=None)
def _restoring_loss_factor(centre, support="booted_sleeper"):
    """The eta_r that gives ``support`` + super-elastic the rail pad's TDR in the band ``centre``."""
    target = _nb08._band_tdr(support, "rail_pad", _nb08.RAIL_LOSS, centre)
    return float(brentq(lambda eta: _nb08._band_tdr(support, "super_elastic", eta, centre) - target,
                        0.021, 0.2, xtol=1e-7))


provide("08.3", solution=lambda: _restoring_loss_factor(1000.0),
        wrong=(lambda: 0.02,                                 # nothing changed
               lambda: 0.04,                                 # just doubled
               lambda: _nb08._in_proportion(1000.0)))        # assumed proportional to eta_r


@lru_cache(maxsize=None)
def _stiffest():
    """The k_p (N/m²) where the 80 Hz band's insertion loss falls to 10 dB."""
    return float(brentq(lambda kp: _nb08._il_80(kp) - _nb08._IL_TARGET, 20e6, 60e6, xtol=1.0))


def _noise_cost(kp):
    """Change of the rail's sound power, 250-2000 Hz, slab with k_p against the rail pad's, dB."""
    return (_nb08._rail_power_total(_nb08._slab(kp))
            - _nb08._rail_power_total(_nb08._paper("floating_slab", "rail_pad")))


def _design_solution():
    kp = 0.99 * _stiffest()
    return [kp, _noise_cost(kp)]


provide("08.4", solution=_design_solution,
        wrong=(lambda: [20e6, _noise_cost(20e6)],                      # the super-elastic: not the stiffest
               lambda: [45e6, _noise_cost(45e6)],                      # too stiff: < 10 dB at 80 Hz
               lambda: [_design_solution()[0], _design_solution()[1] + 0.5],  # right pad, wrong cost
               lambda: [_stiffest() / 1e6, 1.0]))                            # MN/m², not N/m²
