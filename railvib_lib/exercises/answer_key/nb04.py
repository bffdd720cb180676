"""The lecturer's answers to the exercises of notebook 04 (not in the student edition)."""

import numpy as np
import sympy as sp

import railvib_lib as rv

from .._nb04 import _BARE, _F44, _R44, _bogie_mistake, _slab_pad, _slipped_eq17, _vehicle_symbols
from ._provide import provide


def _eq17_by_hand(wheel):
    """|F| of Eq. (17) at 80 Hz, N, for ``wheel`` on the slab track, term by term."""
    total = (complex(rv.wheel_receptance(wheel, _F44)) + 1.0 / wheel.contact_stiffness
             + complex(rv.rail_receptance(_slab_pad(), _F44)))
    return float(abs(_R44 / total))


# 04.1: -1/(M_w omega^2); the sign, omega = f and an unsquared omega must fail.
_W100 = 2 * np.pi * 100.0  # rad/s
provide("04.1", solution=lambda: -1.0 / (_BARE * _W100**2),
        wrong=(lambda: 1.0 / (_BARE * _W100**2),
               lambda: -1.0 / (_BARE * 100.0**2),
               lambda: -1.0 / (_BARE * _W100)))

# 04.2: v / f with v in m/s.
provide("04.2", solution=lambda: 80.0 / 3.6 / 100.0,
        wrong=(lambda: 80.0 / 100.0, lambda: 100.0 / (80.0 / 3.6),
               lambda: 80.0 / 3.6 / (2 * np.pi * 100.0)))


# 04.3: the bogie's motion per unit force on the wheel, X_B/f_w.
def _free_bodies():
    """The two Newton equations of wheel and bogie, solved (a dict for X_w, X_B) and f_w."""
    M_w, M_B, k_ps, c_ps, omega = _vehicle_symbols()
    Xw, XB, fw = sp.symbols("X_w X_B f_w")
    Ks = k_ps + sp.I * omega * c_ps
    wheel = sp.Eq(-M_w * omega**2 * Xw + Ks * (Xw - XB), fw)
    bogie = sp.Eq(-M_B * omega**2 * XB + Ks * (XB - Xw), 0)
    return sp.solve([wheel, bogie], [Xw, XB], dict=True)[0], Xw, XB, fw


def _bogie_reference():
    """By Cramer's rule on the 2x2 system: X_B/f_w = K_s / det, not by sympy's solve."""
    M_w, M_B, k_ps, c_ps, omega = _vehicle_symbols()
    Ks = k_ps + sp.I * omega * c_ps
    det = (Ks - M_w * omega**2) * (Ks - M_B * omega**2) - Ks**2
    return Ks / det


def _bogie_solution():
    sol, _, XB, fw = _free_bodies()
    return sp.factor(sol[XB] / fw)


def _bogie_over_wheel():  # X_B/X_w: a ratio, not a receptance
    sol, Xw, XB, _ = _free_bodies()
    return sp.factor(sol[XB] / sol[Xw])


def _bogie_conjugate_damper():  # K_s = k_ps - i omega c_ps
    M_w, M_B, k_ps, c_ps, omega = _vehicle_symbols()
    return _bogie_reference().subs(c_ps, -c_ps)


provide("04.3", expected=_bogie_reference, solution=_bogie_solution,
        wrong=(lambda: -_bogie_reference(), _bogie_over_wheel, _bogie_conjugate_damper,
               lambda: _bogie_mistake("wheel"), lambda: _bogie_mistake("bare"),
               lambda: -_bogie_solution()))

# 04.4: Eq. (17) term by term, reading B.
provide("04.4", solution=lambda: _eq17_by_hand(rv.PAPER_WHEEL),
        wrong=(lambda: _slipped_eq17("sign"), lambda: _slipped_eq17("no contact"),
               lambda: _slipped_eq17("moduli"), lambda: _eq17_by_hand(rv.Wheel(700.0)),
               lambda: 1e6 * _eq17_by_hand(rv.PAPER_WHEEL)))

# 04.5: 27 MN/m², in the window 23.5-30.5 MN/m²; the rail pad, too stiff a fastener, the
# paper's super-elastic one (92 N but it sags 1.80 mm), too soft a one and MN/m² typed as N/m²
# must fail.
provide("04.5", solution=lambda: 27e6,
        wrong=(lambda: 100e6, lambda: 40e6, lambda: 20e6, lambda: 10e6, lambda: 27.0))
