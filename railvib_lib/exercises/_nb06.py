"""Exercises of notebook 06 (discrete sleepers and a Timoshenko rail): the checks, no answers.

Every reference is computed here from the library (never from the notebook), when a check runs.
The model solutions and the symbolic reference live in the answer key (``answer_key/nb06.py``),
which the student edition does not ship. Every helper here takes an argument: none returns a
passing answer.
"""

from dataclasses import replace
from functools import lru_cache

import numpy as np
import sympy as sp

import railvib_lib as rv
from railvib_lib.symbols import A_r, E_r, I_r, rho_r
from ._core import register

# the notebook's symbols (same names and assumptions, so a student's expression matches)
G = sp.Symbol("G", positive=True)          # shear modulus, Pa
kappa = sp.Symbol("kappa", positive=True)  # Timoshenko shear coefficient
L = sp.Symbol("L", positive=True)          # sleeper spacing, m

SPACING = 0.6   # m, the notebook's sleeper spacing
RAIL_LOSS = 0.02  # the notebook's rail loss factor for the discrete model


def _shown(value, limit, decimals):
    """``value`` with ``decimals`` decimals, or more until it no longer rounds to ``limit``."""
    while decimals < 6 and round(value, decimals) == round(limit, decimals):
        decimals += 1
    return f"{value:.{decimals}f}"


# ---------------------------------------------------------------- 06.1 Timoshenko cut-off
register("06.1", "warm-up", "numeric", "the cut-on frequency of the Timoshenko rail's second wave",
         reference=lambda: float(np.sqrt(rv.CHN60.shear_coefficient * rv.CHN60.shear_modulus
                                         * rv.CHN60.area
                                         / (rv.CHN60.density * rv.CHN60.second_moment))
                                 / (2 * np.pi)),
         mistakes=((lambda ref: ref / np.sqrt(rv.CHN60.shear_coefficient),
                    "the shear coefficient kappa is missing: the shear stiffness of the section is "
                    "kappa G A_r, not G A_r"),
                   (lambda ref: ref * np.sqrt(rv.CHN60.youngs_modulus / rv.CHN60.shear_coefficient
                                              / rv.CHN60.shear_modulus),
                    "this uses Young's modulus E_r where the shear stiffness kappa G of the section "
                    "belongs")),
         unit="Hz", rtol=1e-3,   # 1e-3: "about 5000 Hz", read off Figure 1, is not accepted
         hint="the second wave cuts on where one root s = k^2 passes through zero: look at the term "
              "of the dispersion relation without k, and answer in Hz")


# ---------------------------------------------------------------- 06.2 shear-only pinned-pinned
def _euler_pp(spacing):
    """omega^2 of the Euler rail's pinned-pinned mode sin(pi z / spacing), symbolic."""
    return E_r * I_r * (sp.pi / spacing) ** 4 / (rho_r * A_r)


register("06.2", "core", "derivation",
         "the pinned-pinned frequency of a rail that shears (no rotary inertia)",
         symbols=("E_r", "I_r", "rho_r", "A_r", "G", "kappa", "L"), aliases={"L_sym": "L"},
         quantity=("omega**2", "omega^2", "omega_pp**2", "omega2"),
         mistakes=((lambda: _euler_pp(L),
                    "this is the Euler rail's pinned-pinned omega^2: with chi = 0 the shear term "
                    "kappa G A_r is still there"),
                   (lambda: E_r * I_r * (sp.pi / L) ** 4 / (rho_r * A_r + rho_r * I_r * (sp.pi / L) ** 2),
                    "this is the rotary inertia's correction (the Rayleigh beam), not the shear's: "
                    "put chi = 0 and keep G finite")),
         hint="with chi = 0 the relation is linear in omega^2: substitute the mode's k and solve; "
              "use the notebook's symbols E_r, I_r, rho_r, A_r, G, kappa and L_sym",
         written=True)


# ---------------------------------------------------------------- 06.3 a sleeper spacing (design)
TARGET = 1000.0   # Hz
RANGE = (0.4, 0.8)  # m, sensible sleeper spacings


def _spacing_design(answer):
    if isinstance(answer, sp.Basic) and not answer.is_number:
        return False, "expected a spacing in m, a number"
    spacing = float(answer)
    lo, hi = RANGE
    if not lo <= spacing <= hi:
        return False, f"a sleeper spacing is between {lo} and {hi} m; got {spacing:g} m"
    f_pp = rv.pinned_pinned_frequency(rv.CHN60, spacing, beam="timoshenko")
    shown = _shown(f_pp, TARGET, 0)
    if f_pp < TARGET:
        return False, (f"with a Timoshenko rail f_pp = {shown} Hz at {spacing:.3f} m, below "
                       f"{TARGET:.0f} Hz")
    wider = rv.pinned_pinned_frequency(rv.CHN60, spacing + 0.01, beam="timoshenko")
    if wider >= TARGET:
        return False, (f"f_pp = {shown} Hz at {spacing:.3f} m: still above {TARGET:.0f} Hz with a "
                       "spacing at least 1 cm wider, so you can save sleepers")
    return True, (f"f_pp = {shown} Hz at {spacing:.3f} m, and 1 cm wider would be "
                  f"{_shown(wider, TARGET, 0)} Hz")


register("06.3", "core", "design", "the widest sleeper spacing that keeps the pinned-pinned peak above 1 kHz",
         property=_spacing_design,
         hint="f_pp falls as the spacing grows: find where the Timoshenko rail's f_pp "
              "(rv.pinned_pinned_frequency with beam='timoshenko') crosses 1 kHz, e.g. with a root "
              "finder; an Euler rail overestimates f_pp",
         written=True)


# ---------------------------------------------------------------- 06.4 the split with a soft fastener
def _track(pad_per_metre, beam_rail=None):
    rail = beam_rail or replace(rv.CHN60, loss_factor=RAIL_LOSS)
    return rv.DiscreteTrack(rail, rv.Layer(pad_per_metre * SPACING, 0.25), 300.0 * SPACING,
                            rv.Layer(25e6 * SPACING, 0.25), SPACING, n_sleepers=241)


def _level(track, beam):
    """f (Hz) -> 20 log10 |alpha(mid-span) / alpha(above a sleeper)| of a discrete track, dB."""
    def level(f):
        above = rv.discrete_rail_receptance(track, f, beam=beam)
        mid = rv.discrete_rail_receptance(track, f, load_at=track.spacing / 2, beam=beam)
        return 20 * np.log10(np.abs(mid / above))
    return level


def _near_pp(track, beam):
    """The band 0.9 to 1.1 times the pinned-pinned frequency of a discrete track's rail, Hz."""
    f_pp = rv.pinned_pinned_frequency(track.rail, track.spacing, beam)
    return 0.9 * f_pp, 1.1 * f_pp


def _highest(func, lo, hi, n=121):
    """The largest value of ``func`` on [lo, hi]: the best of ``n`` grid points, refined by a
    bounded minimisation around it (``func`` takes an array or a float)."""
    from scipy.optimize import minimize_scalar

    f = np.linspace(lo, hi, n)
    values = func(f)
    j = int(np.argmax(values))
    step = f[1] - f[0]
    best = minimize_scalar(lambda x: -float(func(x)), bounds=(f[j] - step, f[j] + step),
                           method="bounded", options={"xatol": 1e-2})
    return float(max(-best.fun, values[j]))


register("06.4", "stretch", "numeric", "the pinned-pinned split with the super-elastic fastener",
         # lru_cache: the discrete track is slow, and a check runs its reference and mistakes
         reference=lru_cache(maxsize=None)(
             lambda: _highest(_level(_track(20e6), "timoshenko"),
                              *_near_pp(_track(20e6), "timoshenko"))),
         mistakes=((lru_cache(maxsize=None)(
                       lambda: _highest(_level(_track(100e6), "timoshenko"),
                                        *_near_pp(_track(100e6), "timoshenko"))),
                    "this is the rail pad's split: put the super-elastic fastener's 20 MN/m² "
                    "(times L per support) on the track"),
                   (lru_cache(maxsize=None)(
                       lambda: _highest(_level(_track(20e6), "euler"),
                                        *_near_pp(_track(20e6), "euler"))),
                    "this is the split of an Euler rail: the exercise asks for the Timoshenko rail")),
         unit="dB", rtol=0.0, atol=0.05,          # dB: an absolute tolerance
         hint="the lecture's split function on the discrete track with the soft fastener per "
              "support and the Timoshenko rail; mid-span over above a sleeper, in dB",
         written=True)


# ---------------------------------------------------------------- 06.5 sleeper passing
def _lower_two_mass(track):
    """Lower undamped natural frequency (Hz) of a track's two-mass system, per metre:
    the rail m_r on the pad k_p over the mass layer rho_l on the bearing k_b (numpy eigenvalues)."""
    kp, kb = track.pad.stiffness, track.bearing.stiffness
    stiffness = np.array([[kp, -kp], [-kp, kp + kb]])
    mass = np.diag([track.rail.mass_per_length, track.mass])
    w2 = np.linalg.eigvals(np.linalg.solve(mass, stiffness)).real
    return float(np.sqrt(w2.min()) / (2 * np.pi))


register("06.5", "warm-up", "numeric",
         "the speed at which sleeper passing excites the booted-sleeper resonance",
         reference=lambda: _lower_two_mass(rv.paper_track("booted_sleeper")) * SPACING * 3.6,
         mistakes=((lambda: float(rv.natural_frequency(rv.paper_track("booted_sleeper")))
                    * SPACING * 3.6,
                    "this uses the paper's estimate sqrt(k_b/rho_l)/2pi, not the resonance: take "
                    "the lower two-mass frequency"),
                   (lambda ref: ref * 2 * np.pi,
                    "this uses the angular frequency omega in rad/s; the sleeper-passing frequency "
                    "v/L is in Hz"),
                   (lambda ref: ref / SPACING ** 2,
                    "this divides the frequency by the spacing; the sleeper-passing frequency is "
                    "v/L, so the speed is the frequency times L")),
         unit="km/h", rtol=5e-3,
         hint="match the lecture's sleeper-passing frequency to the lower two-mass frequency (not "
              "the paper's estimate), and mind the units of the speed",
         written=True)
