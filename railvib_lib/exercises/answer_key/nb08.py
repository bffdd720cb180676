"""Notebook 08's answer key: model solutions, 08.2's reference, answers that must fail (lecturer's copy only)."""

import sympy as sp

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

provide("08.3", solution=lambda: _nb08._restoring_loss_factor(1000.0),
        wrong=(lambda: 0.02,                                 # nothing changed
               lambda: 0.04,                                 # just doubled
               lambda: _nb08._in_proportion(1000.0)))        # assumed proportional to eta_r


def _design_solution():
    kp = 0.99 * _nb08._stiffest(_nb08._IL_TARGET)
    return [kp, _nb08._noise_cost(kp)]


def _stiffest():
    return _nb08._stiffest(_nb08._IL_TARGET)


provide("08.4", solution=_design_solution,
        wrong=(lambda: [20e6, _nb08._noise_cost(20e6)],                      # the super-elastic: not the stiffest
               lambda: [45e6, _nb08._noise_cost(45e6)],                      # too stiff: < 10 dB at 80 Hz
               lambda: [_design_solution()[0], _design_solution()[1] + 0.5],  # right pad, wrong cost
               lambda: [_stiffest() / 1e6, 1.0]))                            # MN/m², not N/m²
