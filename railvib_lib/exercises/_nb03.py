"""Exercises of notebook 03 (force transmissibility, Eqs. 12-13 and Figs. 2-3): the checks.

This module ships to students: it holds no answer. A numeric reference is computed from the
library when a check runs (inside the exercise's judge); the derivation's reference and every
model solution are in the lecturer's answer key (``answer_key/nb03.py``). No helper here
returns an exercise's answer, whatever its arguments: each reference is computed inside its
exercise's ``reference`` lambda, and the helpers build tracks or compute wrong variants.
"""

from dataclasses import replace

import numpy as np
import sympy as sp
from scipy.optimize import brentq

import railvib_lib as rv

from ._core import register


def _track(support="booted_sleeper", fastener="rail_pad"):
    return rv.paper_track(support, fastener)


# ----------------------------------------------------------------------------- 03.1
_F31 = 150.0  # Hz


_SLIPS31 = {"undamped": (0.0, 0.0, True, 1.0), "pad only": (0.25, 0.0, True, 1.0),
            "bearing only": (0.0, 0.25, True, 1.0), "no rail": (0.25, 0.25, False, 1.0),
            "omega = f": (0.25, 0.25, True, 1.0 / (2 * np.pi))}


def _slipped_tf(slip):
    """|k_p k_b / Delta| at 150 Hz on the booted sleeper with the rail pad, with one typical slip.

    ``slip`` is a key of ``_SLIPS31`` (no damping, one layer damped only, no rail mass, omega
    taken as f); every one of them gives a wrong value.
    """
    eta_p, eta_b, with_rail, scale = _SLIPS31[slip]
    t = _track()
    w2 = (2 * np.pi * _F31 * scale) ** 2
    kp, kb = t.pad.stiffness * (1 + 1j * eta_p), t.bearing.stiffness * (1 + 1j * eta_b)
    mr = t.rail.mass_per_length if with_rail else 0.0
    return float(abs(kp * kb / (kp * (kb - t.mass * w2) - mr * w2 * (kp + kb - t.mass * w2))))


register("03.1", "warm-up", "numeric", "T_F at 150 Hz from the closed form of Eq. (12)",
         reference=lambda: float(rv.force_transmissibility(_track(), _F31)),
         mistakes=((lambda: _slipped_tf("undamped"),
                    "this is the undamped T_F: give both layers the complex stiffness "
                    "k (1 + 0.25 i)"),
                   (lambda: _slipped_tf("pad only"),
                    "only the pad is damped here: the bearing has the loss factor 0.25 too"),
                   (lambda: _slipped_tf("bearing only"),
                    "only the bearing is damped here: the pad has the loss factor 0.25 too"),
                   (lambda: _slipped_tf("no rail"),
                    "the rail's own mass is missing: m_r = rho_r A_r sits on the pad"),
                   (lambda: _slipped_tf("omega = f"),
                    "this is T_F at omega = 150 rad/s: the frequency is f = 150 Hz, "
                    "omega = 2 pi f")),
         rtol=1e-3, unit="",
         hint="put the track's numbers into the closed form, with complex stiffnesses for both "
              "layers and omega in rad/s, then take the modulus")


# ----------------------------------------------------------------------------- 03.2
def _stiffer_rail(track):
    """``track`` with its rail's Young's modulus doubled."""
    return replace(track, rail=replace(track.rail, youngs_modulus=2 * track.rail.youngs_modulus))


register("03.2", "core", "numeric", "force per metre under the load when E_r is doubled",
         reference=lambda: float(
             rv.force_transmissibility_density(_stiffer_rail(_track()), 10.0, 0.0)
             / rv.force_transmissibility_density(_track(), 10.0, 0.0)),
         mistakes=((lambda: 1.0,
                    "that is the total force, which does not change; the force per metre under "
                    "the load does, as a stiffer rail spreads the load further"),
                   (lambda ref: 1.0 / ref,
                    "inverted: a stiffer rail spreads the load over a longer length, so the force "
                    "per metre under the load falls"),
                   (lambda: 2.0 ** -0.5,
                    "too strong: this is what a square-root law would give; find how the length "
                    "the load is spread over grows with E_r I_r"),
                   (lambda: 0.5,
                    "the force per metre does not scale as 1/E_r: only the length the load is "
                    "spread over changes, and it grows much more slowly than E_r")),
         rtol=5e-4, unit="",
         hint="the total stays the same, so follow the length over which the rail spreads the "
              "load: how does it scale with E_r I_r in the static beam on a Winkler foundation?",
         written=True)


# ----------------------------------------------------------------------------- 03.3
def _tf_minus_one(track):
    """f (Hz) -> T_F(f) - 1 on ``track``, for a root search."""
    return lambda x: rv.force_transmissibility(track, x) - 1.0


def _fn(support):
    return rv.natural_frequency(_track(support))


register("03.3", "core", "numeric", "where the slab track with the soft fastener starts to isolate",
         reference=lambda: float(brentq(_tf_minus_one(_track("floating_slab", "super_elastic")),
                                        _fn("floating_slab"), 2 * _fn("floating_slab"),
                                        xtol=1e-10)),
         mistakes=((lambda: np.sqrt(2) * rv.natural_frequency(_track("floating_slab")),
                    "this is sqrt(2) f_n, the rule of one mass on a spring: the full model's "
                    "T_F crosses one elsewhere; solve T_F = 1 on it"),
                   (lambda: rv.natural_frequency(_track("floating_slab")),
                    "this is f_n itself, where T_F is above one: the track isolates only above "
                    "a higher frequency"),
                   (lambda: brentq(_tf_minus_one(_track("floating_slab", "rail_pad")),
                                   _fn("floating_slab"), 2 * _fn("floating_slab")),
                    "this is the floating slab with the rail pad: the exercise's track has the "
                    "super-elastic fastener"),
                   (lambda: brentq(_tf_minus_one(_track("booted_sleeper", "super_elastic")),
                                   _fn("booted_sleeper"), 2 * _fn("booted_sleeper")),
                    "this is the booted sleeper's crossing: the exercise's track is the floating "
                    "slab")),
         rtol=2e-3, unit="Hz",
         hint="start at f_n, where T_F > 1, and search upwards on the full model "
              "(rv.force_transmissibility) for where T_F comes down to one",
         written=True)


# ----------------------------------------------------------------------------- 03.4
def _symbols():
    from railvib_lib.symbols import k_b, m_r, rho_l

    return k_b, m_r, rho_l


def _lower_mistake(which):
    """Typical wrong answers to 03.4 (sympy expressions, all wrong)."""
    k_b, m_r, rho_l = _symbols()
    return {"f_n": sp.sqrt(k_b / rho_l), "rail": sp.sqrt(k_b / m_r),
            "difference": sp.sqrt(k_b / (rho_l - m_r)),
            "reduced": sp.sqrt(k_b * (m_r + rho_l) / (m_r * rho_l))}[which]


register("03.4", "core", "derivation", "the lower two-mass frequency with a rigid pad",
         symbols=("k_b", "m_r", "rho_l"),
         quantity=("omega", "omega_lower", "omega_1"),
         mistakes=((lambda: _lower_mistake("f_n"),
                    "that is omega_n = sqrt(k_b/rho_l), the mass layer alone: with a rigid pad the "
                    "rail cannot move on its own"),
                   (lambda: _lower_mistake("rail"),
                    "that is the rail alone on the bearing: with a rigid pad the mass layer moves "
                    "too"),
                   (lambda: _lower_mistake("difference"),
                    "the rail's mass does not subtract from the mass layer's"),
                   (lambda: _lower_mistake("reduced"),
                    "that is a reduced mass, for two bodies vibrating against each other; with a "
                    "rigid pad they do not")),
         hint="with a rigid pad, ask which masses are forced to move together and which spring "
              "then carries them; or expand omega^2 of c.two_mass.lower in epsilon = 1/k_p",
         slips=((lambda e: sp.sqrt(e),
                      "this is omega^2, in (rad/s)^2: the question asks for omega itself"),
                     (lambda e: 2 * sp.pi * e,
                      "this is a frequency f in Hz, omega/(2 pi): the question asks for the "
                      "angular frequency omega in rad/s"),
                     (lambda e: -e, "this is the negative root: a natural frequency omega is "
                                    "positive")),
         written=True)



# ----------------------------------------------------------------------------- 03.5
_BAND = np.arange(80.0, 600.0 + 1e-9, 0.1)  # Hz: the paper's 80 Hz to 600 Hz
_LIMIT = 0.1
_LIGHTEST, _HEAVIEST = 100.0, 5000.0  # kg per metre of one rail: heavier slabs are not built


def _slab_design(answer):
    try:
        rho = float(answer)
    except (TypeError, ValueError, OverflowError):
        return False, "rho_l is one number, a slab mass in kg per metre of rail"
    if not np.isfinite(rho) or not _LIGHTEST <= rho <= _HEAVIEST:
        return False, (f"rho_l must be a slab mass between {_LIGHTEST:.0f} and {_HEAVIEST:.0f} kg "
                       "per metre of rail (if you gave tonnes, multiply by 1000)")
    track = replace(_track("floating_slab", "super_elastic"), mass=rho)
    tf = rv.force_transmissibility(track, _BAND)
    worst = float(tf.max())
    if worst < _LIMIT:
        return True, f"T_F stays below {_LIMIT:g} from 80 to 600 Hz (largest {worst:.3f})"
    return False, f"T_F reaches {worst:.3f} at {_BAND[tf.argmax()]:.1f} Hz"


register("03.5", "stretch", "design", "a slab mass for T_F < 0.1 from 80 to 600 Hz",
         property=_slab_design,
         hint="find which peak of T_F is the largest above 80 Hz, and how the slab's mass changes "
              "what the slab passes on there; then try a few masses",
         written=True)
