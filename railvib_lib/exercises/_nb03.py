"""Exercises of notebook 03 (force transmissibility, Eqs. 12-13 and Figs. 2-3).

Every expected value is computed here from the library (or, for the derivation,
from a free-body diagram typed here), out of the student's view: never from the
notebook's own cells.
"""

from dataclasses import replace

import numpy as np
import sympy as sp

import railvib_lib as rv

from ._core import register


def _track(support="booted_sleeper", fastener="rail_pad"):
    return rv.paper_track(support, fastener)


# ----------------------------------------------------------------------------- 03.1
def _tf_100():
    return float(rv.force_transmissibility(_track(), 100.0))


def _two_mass_tf(f, eta_p, eta_b, with_rail=True):
    """|k_p k_b / Delta| written out with numpy (the model answer and two wrong variants)."""
    t = _track()
    w2 = (2 * np.pi * f) ** 2
    kp, kb = t.pad.stiffness * (1 + 1j * eta_p), t.bearing.stiffness * (1 + 1j * eta_b)
    mr = t.rail.mass_per_length if with_rail else 0.0
    return float(abs(kp * kb / (kp * (kb - t.mass * w2) - mr * w2 * (kp + kb - t.mass * w2))))


register("03.1", "warm-up", "numeric", "T_F at 100 Hz from the closed form of Eq. (12)",
         expected=_tf_100,
         solution=lambda: _two_mass_tf(100.0, 0.25, 0.25),
         wrong=(lambda: _two_mass_tf(100.0, 0.0, 0.0),                  # damping forgotten
                lambda: _two_mass_tf(100.0, 0.25, 0.25, with_rail=False),  # rail mass forgotten
                lambda: _two_mass_tf(100.0 / (2 * np.pi), 0.25, 0.25)),   # Hz used as rad/s
         rtol=1e-3,
         hint="use complex stiffnesses k (1 + 0.25 i) for both layers, omega = 2 pi f in rad/s, "
              "and the rail mass m_r = rho_r A_r")


# ----------------------------------------------------------------------------- 03.2
def _local_ratio(f=10.0):
    """New/old force per metre under the load when E_r is doubled (exactly 2^(-1/4) at any f)."""
    t = _track()
    stiffer = replace(t, rail=replace(t.rail, youngs_modulus=2 * t.rail.youngs_modulus))
    return float(rv.force_transmissibility_density(stiffer, f, 0.0)
                 / rv.force_transmissibility_density(t, f, 0.0))


register("03.2", "core", "numeric", "force per metre under the load when E_r is doubled",
         expected=_local_ratio,
         solution=lambda: 2.0 ** -0.25,
         wrong=(lambda: 1.0,              # the total does not change, the local force does
                lambda: 2.0 ** 0.25,      # inverted
                lambda: 2.0 ** -0.5,      # the factor for E_r x 4
                lambda: 0.5),             # as if it scaled with 1/E
         rtol=1e-6,
         hint="the total force stays the same; a stiffer rail spreads it over a longer length "
              "1/beta, with beta = (k_f(0)/4 E_r I_r)^(1/4); by Eq. (8) both wavenumbers scale "
              "as (E_r I_r)^(-1/4) at every frequency")


# ----------------------------------------------------------------------------- 03.3
def _crossing(track):
    from scipy.optimize import brentq

    fn = rv.natural_frequency(track)
    return float(brentq(lambda x: rv.force_transmissibility(track, x) - 1.0, fn, 2 * fn,
                        xtol=1e-10))


register("03.3", "core", "numeric", "where the slab track with the soft fastener starts to isolate",
         expected=lambda: _crossing(_track("floating_slab", "super_elastic")),
         solution=lambda: 27.33,
         wrong=(lambda: np.sqrt(2) * rv.natural_frequency(_track("floating_slab")),  # the rule
                lambda: rv.natural_frequency(_track("floating_slab")),                # f_n itself
                lambda: _crossing(_track("booted_sleeper", "super_elastic"))),       # other track
         unit="Hz", rtol=2e-3,
         hint="solve T_F(f) = 1 for f between f_n and 2 f_n on the full model "
              "(rv.force_transmissibility and scipy.optimize.brentq)")


# ----------------------------------------------------------------------------- 03.4
def _rigid_pad_lower():
    """Free body of the rigid pad: rail and mass layer move together, (m_r + rho_l) on k_b."""
    from railvib_lib.symbols import k_b, m_r, omega, rho_l

    w = sp.solve(sp.Eq((m_r + rho_l) * omega**2, k_b), omega)
    return [s for s in w if s.subs({k_b: 2.5e7, m_r: 60, rho_l: 300}).is_positive][0]


def _wrong_lower(which):
    from railvib_lib.symbols import k_b, m_r, rho_l

    return {"f_n": sp.sqrt(k_b / rho_l), "rail": sp.sqrt(k_b / m_r),
            "difference": sp.sqrt(k_b / (rho_l - m_r))}[which]


def _rigid_pad_solution():
    from railvib_lib.symbols import k_b, m_r, rho_l

    return sp.sqrt(k_b) / sp.sqrt(m_r + rho_l)


register("03.4", "core", "derivation", "the lower two-mass frequency with a rigid pad",
         expected=_rigid_pad_lower,
         solution=_rigid_pad_solution,
         wrong=(lambda: _wrong_lower("f_n"), lambda: _wrong_lower("rail"),
                lambda: _wrong_lower("difference")),
         hint="with k_p -> oo the rail and the sleeper move as one body on the bearing; "
              "take omega^2 of c.two_mass.lower, put k_p = 1/epsilon and expand in epsilon")


# ----------------------------------------------------------------------------- 03.5
_BAND = np.arange(80.0, 600.0 + 1e-9, 0.1)  # Hz: the paper's 80 Hz to 600 Hz
_LIMIT = 0.1
_HEAVIEST = 5000.0  # kg per metre of one rail: heavier slabs are not built


def _slab_design(answer):
    rho = float(answer)  # may raise -> reported as not evaluable
    if not np.isfinite(rho) or not 100.0 <= rho <= _HEAVIEST:
        return False, f"rho_l must be a slab mass between 100 and {_HEAVIEST:.0f} kg per metre of rail"
    track = replace(_track("floating_slab", "super_elastic"), mass=rho)
    tf = rv.force_transmissibility(track, _BAND)
    worst = float(tf.max())
    if worst < _LIMIT:
        return True, f"T_F stays below {_LIMIT:g} from 80 to 600 Hz (largest {worst:.3f})"
    return False, f"T_F reaches {worst:.3f} at {_BAND[tf.argmax()]:.1f} Hz"


register("03.5", "stretch", "design", "a slab mass for T_F < 0.1 from 80 to 600 Hz",
         property=_slab_design,
         solution=lambda: 2500.0,
         wrong=(lambda: 1000.0,     # the paper's slab
                lambda: 1500.0,     # not heavy enough: the pad-resonance peak is still too high
                lambda: 20000.0),   # beyond what can be built
         hint="above 80 Hz the largest T_F is the second peak, at the pad resonance; "
              "a heavier slab lowers k_b/(k_b - rho_l omega^2) there")
