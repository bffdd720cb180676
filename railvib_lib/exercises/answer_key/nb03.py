"""The lecturer's answers to the exercises of notebook 03 (not in the student edition)."""

import numpy as np
import sympy as sp

import railvib_lib as rv

from .._nb03 import _F31, _lower_mistake, _slipped_tf, _track
from ._provide import provide


def _two_mass_tf(f, eta_p, eta_b, with_rail=True):
    """|k_p k_b / Delta| of the booted sleeper with the rail pad, written out with numpy."""
    t = _track()
    w2 = (2 * np.pi * f) ** 2
    kp, kb = t.pad.stiffness * (1 + 1j * eta_p), t.bearing.stiffness * (1 + 1j * eta_b)
    mr = t.rail.mass_per_length if with_rail else 0.0
    return float(abs(kp * kb / (kp * (kb - t.mass * w2) - mr * w2 * (kp + kb - t.mass * w2))))


def _crossing(track):
    """The frequency (Hz) above which T_F < 1 on ``track``, between f_n and 2 f_n."""
    from scipy.optimize import brentq

    fn = rv.natural_frequency(track)
    return float(brentq(lambda x: rv.force_transmissibility(track, x) - 1.0, fn, 2 * fn,
                        xtol=1e-10))


# 03.1: the closed form written out; damping forgotten, rail mass forgotten, omega = f must fail.
provide("03.1", solution=lambda: _two_mass_tf(_F31, 0.25, 0.25),
        wrong=(lambda: _two_mass_tf(_F31, 0.0, 0.0),
               lambda: _two_mass_tf(_F31, 0.25, 0.25, with_rail=False),
               lambda: _two_mass_tf(_F31 / (2 * np.pi), 0.25, 0.25),
               lambda: _slipped_tf("pad only")))

# 03.2: 2^(-1/4), the static beam's factor, at every frequency (to 4 significant figures too).
provide("03.2", solution=lambda: 2.0 ** -0.25,
        wrong=(lambda: 1.0, lambda: 2.0 ** 0.25, lambda: 2.0 ** -0.5, lambda: 0.5,
               lambda: 4.0 ** -0.25))


# 03.3: the crossing of the floating slab with the super-elastic fastener, 4 significant figures.
def _crossing_4_figures():
    return float(f"{_crossing(_track('floating_slab', 'super_elastic')):.4g}")


provide("03.3", solution=_crossing_4_figures,
        wrong=(lambda: np.sqrt(2) * rv.natural_frequency(_track("floating_slab")),
               lambda: rv.natural_frequency(_track("floating_slab")),
               lambda: _crossing(_track("booted_sleeper", "super_elastic"))))


# 03.4: the free body of the rigid pad: rail and mass layer move together, (m_r + rho_l) on k_b.
def _rigid_pad_lower():
    from railvib_lib.symbols import k_b, m_r, omega, rho_l

    w = sp.solve(sp.Eq((m_r + rho_l) * omega**2, k_b), omega)
    return [s for s in w if s.subs({k_b: 2.5e7, m_r: 60, rho_l: 300}).is_positive][0]


def _rigid_pad_solution():
    from railvib_lib.symbols import k_b, m_r, rho_l

    return sp.sqrt(k_b) / sp.sqrt(m_r + rho_l)


def _as_frequency_in_hz():
    return _rigid_pad_solution() / (2 * sp.pi)


provide("03.4", expected=_rigid_pad_lower, solution=_rigid_pad_solution,
        wrong=(lambda: _lower_mistake("f_n"), lambda: _lower_mistake("rail"),
               lambda: _lower_mistake("difference"), _as_frequency_in_hz,
               lambda: _rigid_pad_solution() ** 2))

# 03.5: a slab of 2500 kg/m passes; the paper's slab, too light a one and an unbuildable one fail.
provide("03.5", solution=lambda: 2500.0,
        wrong=(lambda: 1000.0, lambda: 1500.0, lambda: 20000.0))
