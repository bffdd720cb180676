"""Exercises of notebook 05 (the pad-stiffness explorer): the checks, no answers.

Every reference and every design property is computed here from the library
(:mod:`railvib_lib.track`, :mod:`railvib_lib.wheel`) when a check runs, never from the notebook or
from the explorer's widgets, so a check does not depend on where a slider was left. The model
solutions and the symbolic reference live in the answer key (``answer_key/nb05.py``), which the
student edition does not ship. Every helper here takes an argument: none returns a passing answer.
"""

import numpy as np
import sympy as sp
from scipy.optimize import brentq

import railvib_lib as rv
from railvib_lib.symbols import k_b, k_p, m_r, rho_l

from ._core import register

_ETA = 0.25                      # the paper's loss factor of both layers
_SLEEPER, _BOOT = 300.0, 25e6    # the paper's booted sleeper: rho_l (kg/m), k_b (N/m^2)
_RAIL_PAD = 100e6                # the paper's rail pad, N/m^2
_WHEEL_LOAD = 100e3              # static wheel load on one rail, N


def _booted(kp, mass=_SLEEPER, eta=_ETA):
    """The paper's booted-sleeper track (CHN60 rail) with pad k_p (N/m^2) and sleeper mass (kg/m)."""
    return rv.Track(rv.CHN60, rv.Layer(float(kp), eta), float(mass), rv.Layer(_BOOT, eta))


def _pad_peak(track, lo=1.0, hi=600.0, step=0.01):
    """Frequency of the highest pad-force transmissibility on a fine grid from lo to hi, Hz."""
    f = np.arange(lo, hi + step / 2, step)
    return float(f[np.argmax(rv.pad_force_transmissibility(track, f))])


def _upper_pad_peak(track, hi=5000.0):
    """The pad resonance: the pad-force peak of the upper mode, Hz (None if there is none).

    The highest-frequency interior maximum of |F_pad/F| on a 0.5 Hz grid from 1 Hz to ``hi``
    (the lower mode's peak, or the edge of a search window, is never taken for it), refined on a
    0.005 Hz grid around it.
    """
    f = np.arange(1.0, hi, 0.5)
    t = rv.pad_force_transmissibility(track, f)
    interior = np.flatnonzero((t[1:-1] > t[:-2]) & (t[1:-1] >= t[2:])) + 1
    if interior.size == 0:
        return None
    return _pad_peak(track, f[interior[-1]] - 0.5, f[interior[-1]] + 0.5, 0.005)


def _static_deflection(kp):
    """Static rail deflection under the wheel load, m: real static stiffnesses (no loss factor) at 0 Hz."""
    return float(_WHEEL_LOAD * np.real(rv.rail_receptance(_booted(kp, eta=0.0), 0.0)))


def _force_100(kp):
    """|wheel/rail force| at 100 Hz for a 1 um roughness, N (the paper's wheel, booted sleeper)."""
    return float(np.abs(rv.interaction_force(_booted(kp), rv.PAPER_WHEEL, 100.0)))


def _number(answer, name, unit, lo, hi):
    if isinstance(answer, sp.Basic) and not answer.is_number:
        raise ValueError(f"{name} must be a number, not a formula")
    value = float(np.real_if_close(complex(answer)).real)
    if not np.isfinite(value) or not lo <= value <= hi:
        raise ValueError(f"{name} must be between {lo:g} and {hi:g} {unit}")
    return value


def _shown(value, limit, decimals):
    """``value`` with ``decimals`` decimals, or more until it no longer rounds to ``limit``."""
    while decimals < 6 and round(value, decimals) == round(limit, decimals):
        decimals += 1
    return f"{value:.{decimals}f}"


# ----------------------------------------------------------------------------- 05.1
register("05.1", "warm-up", "numeric", "the pad that puts the pad-force peak at 150 Hz",
         reference=lambda: brentq(lambda kp: _pad_peak(_booted(kp), 100.0, 200.0) - 150.0,
                                  20e6, 100e6, xtol=1e3),
         mistakes=((lambda: rv.CHN60.mass_per_length * (2 * np.pi * 150.0) ** 2,
                    "this pad puts the single-mass estimate, a sleeper held still, at 150 Hz; the "
                    "sleeper moves against the rail and lifts the real peak: read the explorer's "
                    "pad-force peak, not the estimate"),
                   (lambda: _RAIL_PAD * 150.0 / _pad_peak(_booted(_RAIL_PAD), 200.0, 250.0),
                    "this scales k_p in proportion to the frequency; the peak moves roughly with "
                    "the square root of k_p")),
         rtol=0.025, unit="N/m²",   # a peak within 1 % of 150 Hz is within about 2 % in k_p
         hint="move the pad slider until the readout's pad-force peak says 150 Hz: the peak rises "
              "with k_p, so step up when it is low and down when it is high")


# ----------------------------------------------------------------------------- 05.2
def _one_liner(kp, kb, ml, mr):
    """omega^2 of the one-liner: the two masses against each other on the pad, k_b = 0."""
    return kp * (1 / mr + 1 / ml)


register("05.2", "core", "derivation", "the one-liner's first-order correction in k_b",
         symbols=("k_p", "k_b", "rho_l", "m_r"),
         quantity=("omega_2**2", "omega2", "omega**2", "omega_2^2"),
         mistakes=((lambda: _one_liner(k_p, k_b, rho_l, m_r),
                    "this is the one-liner itself, with no correction: the question asks for the "
                    "term in k_b as well"),
                   (lambda: _one_liner(k_p, k_b, rho_l, m_r) + k_b / rho_l,
                    "this adds the sleeper's own k_b/rho_l, as if the bearing acted on the sleeper "
                    "alone; in the upper mode the rail moves too, so only part of it counts"),
                   (lambda: _one_liner(k_p, k_b, rho_l, m_r) + k_b / (m_r + rho_l),
                    "this puts the bearing under both masses moving together, which is the lower "
                    "mode's picture, not the upper mode's")),
         hint="differentiate the characteristic equation along its root with respect to k_b, at "
              "k_b = 0 (or expand the chain's upper root in k_b); at k_b = 0 your answer must be "
              "the one-liner. Use the symbols of railvib_lib.symbols",
         written=True)


# ----------------------------------------------------------------------------- 05.3
_PEAK_MAX_3 = 210.0      # Hz
_MASS_MAX_3 = 1500.0     # kg/m


def _sleeper_design(answer):
    mass = _number(answer, "rho_l", "kg/m", 1.0, 1e5)
    if mass > _MASS_MAX_3:
        return False, f"rho_l = {mass:.0f} kg/m is heavier than the {_MASS_MAX_3:.0f} kg/m allowed"
    peak = _upper_pad_peak(_booted(_RAIL_PAD, mass))
    if peak is None:
        return False, f"no pad resonance found with rho_l = {mass:g} kg/m"
    ok = peak < _PEAK_MAX_3
    shown = _shown(peak, _PEAK_MAX_3, 1)
    return ok, (f"The pad-force peak is at {shown} Hz (below {_PEAK_MAX_3:.0f} Hz)" if ok else
                f"the pad-force peak is at {shown} Hz, not below {_PEAK_MAX_3:.0f} Hz")


register("05.3", "stretch", "design", "a sleeper heavy enough to put the rail pad's peak below 210 Hz",
         property=_sleeper_design,
         hint="a heavier mass layer lowers the pad-force peak; an estimate that drops the bearing "
              "puts it too low, so check the real peak, with the bearing and the damping",
         written=True)


# ----------------------------------------------------------------------------- 05.4
_REDUCTION_MIN_4 = 15.0      # dB at 100 Hz, against the paper's rail pad
_DEFLECTION_MAX_4 = 3.5e-3   # m under a 100 kN wheel


def _pad_design(answer):
    kp = _number(answer, "k_p", "N/m²", 1e6, 1e9)
    reduction = 20 * np.log10(_force_100(_RAIL_PAD) / _force_100(kp))
    deflection = _static_deflection(kp)
    problems = []
    if reduction < _REDUCTION_MIN_4:
        problems.append(f"the wheel/rail force at 100 Hz is only "
                        f"{_shown(reduction, _REDUCTION_MIN_4, 1)} dB below the rail pad's "
                        f"(at least {_REDUCTION_MIN_4:.0f} dB asked)")
    if deflection > _DEFLECTION_MAX_4:
        problems.append(f"the static deflection is "
                        f"{_shown(deflection * 1e3, _DEFLECTION_MAX_4 * 1e3, 2)} mm, more than "
                        f"{_DEFLECTION_MAX_4 * 1e3:.1f} mm")
    if problems:
        return False, "; ".join(problems)
    return True, (f"It gives {_shown(reduction, _REDUCTION_MIN_4, 1)} dB less wheel/rail force "
                  f"at 100 Hz and {_shown(deflection * 1e3, _DEFLECTION_MAX_4 * 1e3, 2)} mm "
                  "static deflection")


register("05.4", "core", "design", "a pad for 15 dB less wheel/rail force at 100 Hz, deflection <= 3.5 mm",
         property=_pad_design,
         hint="the force at 100 Hz and the static deflection both change with k_p: scan k_p, "
              "compute both for each pad, and keep the pads that meet both limits",
         written=True)
