"""The lecturer's answers to notebook 06's exercises (not in the student edition)."""

import numpy as np
import sympy as sp

import railvib_lib as rv
from railvib_lib.symbols import A_r, E_r, I_r, rho_r

from .._core import EXERCISES
from .._nb06 import SPACING, G, L, _euler_pp, kappa
from ._provide import provide


def _shear_only_pp():
    """omega^2 of the mode sin(pi z / L) without rotary inertia (chi = 0), from the dispersion relation."""
    k2 = -(sp.pi / L) ** 2
    ei, gak = E_r * I_r, kappa * G * A_r
    return sp.simplify(ei * gak * k2 ** 2 / (rho_r * A_r * (gak - ei * k2)))


provide("06.1", solution=lambda: 5009.8,
        wrong=(lambda: 2 * np.pi * 5009.8,          # omega_c, not f_c
               lambda: 5000.0))                     # read off Figure 1: not precise enough

provide("06.2", expected=_shear_only_pp,
        solution=lambda: _euler_pp(L) / (1 + E_r * I_r * (sp.pi / L) ** 2 / (kappa * G * A_r)),
        wrong=(lambda: _euler_pp(L),                                              # Euler
               lambda: _euler_pp(L) / (1 - E_r * I_r * (sp.pi / L) ** 2 / (kappa * G * A_r))))

provide("06.3", solution=lambda: 0.63,
        wrong=(lambda: 0.72,    # designed with an Euler rail: 1.0 kHz for Euler, far below for Timoshenko
               lambda: 0.60,    # above 1 kHz, but 1 cm more would still do
               lambda: 0.30))   # not a sensible spacing

def _mistake(key, i):
    """The value of exercise ``key``'s registered mistake ``i`` (its cache is shared)."""
    return EXERCISES[key].judge.mistakes[i][0]()


provide("06.4", solution=lambda: 4.12,
        wrong=(lambda: _mistake("06.4", 0),   # the rail pad's split
               lambda: _mistake("06.4", 1),   # an Euler rail
               lambda: -4.12))                # above a sleeper over mid-span (not shipped)

provide("06.5", solution=lambda: 41.741 * SPACING * 3.6,
        wrong=(lambda: float(rv.natural_frequency(rv.paper_track("booted_sleeper"))) * SPACING * 3.6,
               lambda: 41.741 * SPACING,              # m/s
               lambda: 3.6 * 41.741 / SPACING))       # f / L
