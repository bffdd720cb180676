"""The lecturer's answers to notebook 05's exercises (not in the student edition)."""

import numpy as np

import railvib_lib as rv
from railvib_lib.symbols import k_b, k_p, m_r, rho_l

from .._nb05 import _one_liner
from ._provide import provide


def _first_order():
    """omega_2^2 to first order in k_b: the one-liner plus k_b m_r / (rho_l (m_r + rho_l))."""
    return _one_liner(k_p, k_b, rho_l, m_r) + k_b * m_r / (rho_l * (m_r + rho_l))


provide("05.1", solution=lambda: 44.1e6,
        wrong=(lambda: 44.1,                                          # MN/m^2, not N/m^2
               lambda: rv.CHN60.mass_per_length * (2 * np.pi * 150.0) ** 2,  # sleeper held still
               lambda: 100e6 * 150.0 / 224.7))                        # linear, not square-root

provide("05.2", expected=_first_order,
        solution=lambda: ((k_p * (m_r + rho_l) ** 2 + k_b * m_r ** 2)
                          / (m_r * rho_l * (m_r + rho_l))),
        wrong=(lambda: _one_liner(k_p, k_b, rho_l, m_r),               # no correction at all
               lambda: _one_liner(k_p, k_b, rho_l, m_r) + k_b / rho_l,   # the sleeper's k_b/rho_l
               # the correction with the wrong sign (not shipped: its flip is the answer)
               lambda: _one_liner(k_p, k_b, rho_l, m_r) - k_b * m_r / (rho_l * (m_r + rho_l))))

provide("05.3", solution=lambda: 1100.0,
        wrong=(lambda: 300.0,            # the paper's sleeper: 224.7 Hz
               lambda: 1000.0,           # the slab's mass: 210.3 Hz, not below 210 Hz
               lambda: 1 / ((2 * np.pi * 210.0) ** 2 / 100e6 - 1 / rv.CHN60.mass_per_length),
               # ^ the one-liner's mass (1039 kg/m): the real, damped peak is still above 210 Hz
               lambda: 10.0,             # a light mass layer: the pad resonance is near 600 Hz
               lambda: 5000.0))          # low enough, but far too heavy

provide("05.4", solution=lambda: 24e6,
        wrong=(lambda: 20e6,             # the paper's super-elastic fastener: 3.60 mm
               lambda: 100e6,            # the rail pad: 0 dB
               lambda: 35e6))            # stiff enough, but too little reduction
