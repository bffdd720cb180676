"""The lecturer's answers to notebook 01's exercises (not in the student edition)."""

import sympy as sp

from railvib_lib.symbols import k_b, k_p, omega, rho_l

from .._nb01 import PADS, eta
from ._provide import provide


def edges_by_hand(kb, rho, kps):
    """[sqrt(k_b/rho), sqrt((k_p + k_b)/rho) for each k_p] / (2 pi), in Hz (01.4's model answer)."""
    two_pi = 2 * 3.141592653589793
    return [(kb / rho) ** 0.5 / two_pi] + [((kp + kb) / rho) ** 0.5 / two_pi for kp in kps]


def _printed_eq4():
    from railvib_lib.derivation import PRINTED

    return PRINTED[4].rhs


def _kf_derived():
    """Eliminate X_s from the harmonic Eqs. (1)-(2), as a student would (model answer)."""
    from railvib_lib import derivation
    from railvib_lib.symbols import A_r, X_r, X_s, rho_r

    c = derivation.chain()
    rail = derivation.harmonic(c.eq1)
    mass = derivation.harmonic(c.eq2)
    xs = sp.solve(mass, X_s)[0]
    rail_only = sp.expand(rail.subs(X_s, xs))
    return sp.simplify(rail_only.coeff(X_r) + rho_r * A_r * omega**2)


def _damped_at_zero():
    damped = _printed_eq4().subs({k_p: k_p * (1 + sp.I * eta), k_b: k_b * (1 + sp.I * eta)},
                                 simultaneous=True)
    return damped.subs(omega, sp.sqrt(k_b / rho_l))   # k_b here is the real, static k_b


provide("01.1", expected=_printed_eq4, solution=_kf_derived,
        wrong=(lambda: sp.Eq(sp.Symbol("k_p"), _printed_eq4()),          # the wrong left side
               lambda: k_p * (k_b - rho_l * omega**2) / (k_p + k_b + rho_l * omega**2),
               lambda: k_p * k_b / (k_p + k_b - rho_l * omega**2),
               lambda: k_p * k_b / (k_p + k_b),                  # the static value only (01.2's)
               lambda: k_p * (k_b + rho_l * omega**2) / (k_p + k_b + rho_l * omega**2),  # inertia
               lambda: k_p**2 / (k_p + k_b - rho_l * omega**2)))  # k_p X_s/X_r, the sleeper's pull

provide("01.2", expected=lambda: _printed_eq4().subs(rho_l, 0),
        solution=lambda: 1 / (1 / k_p + 1 / k_b),
        wrong=(lambda: k_p * k_b, lambda: (k_p + k_b) / 2,
               lambda: k_p * k_b / (k_p - k_b)))   # a sign

provide("01.3", solution=lambda: 20e6 * 15e6 / (20e6 + 15e6),
        wrong=(lambda: 8.0e6, lambda: 20 * 15 / (20 + 15)))   # 1 % off; in MN/m², not N/m²

provide("01.4", solution=lambda: edges_by_hand(15e6, 500.0, PADS),
        wrong=(lambda: [2 * 3.141592653589793 * x for x in edges_by_hand(15e6, 500.0, PADS)],
               lambda: edges_by_hand(15e6, 500.0, PADS[::-1]),
               lambda: [round(x) for x in edges_by_hand(15e6, 500.0, PADS)]))   # to 1 Hz only

provide("01.5", expected=_damped_at_zero,
        solution=lambda: 1 / (1 / (k_p * (1 + sp.I * eta)) + 1 / (sp.I * eta * k_b)),
        wrong=(lambda: sp.I * eta * k_b,
               lambda: 1 / (1 / (k_p * (1 + sp.I * eta)) + 1 / (sp.I * eta * k_p)),
               lambda: k_p * sp.I * eta * k_b / (k_p + sp.I * eta * k_b),         # the pad real
               lambda: 1 / (1 / (k_p * (1 - sp.I * eta)) - 1 / (sp.I * eta * k_b)),  # conjugate
               lambda: k_p * k_b / (k_p + k_b)))             # undamped k_f(0), 01.2's answer
