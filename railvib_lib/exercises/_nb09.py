"""Exercises of notebook 09 (the moving wheel and the wheel flat): the checks.

This module ships with the student edition: it holds no answer. A numeric reference is computed
from the library (:mod:`railvib_lib.moving`, :mod:`railvib_lib.impact`) when a check runs, inside
the lambda given to :func:`register` (or inside the design's property). The symbolic reference of
09.2 and the model solutions are in :mod:`railvib_lib.exercises.answer_key.nb09` (the lecturer's
copy only).
"""

import math
from dataclasses import replace
from functools import lru_cache

import numpy as np
import sympy as sp

import railvib_lib as rv

from ._core import register

# the notebook's symbols (same names and assumptions, so a student's expression matches)
k_w = sp.Symbol("k_w", positive=True)   # Winkler foundation stiffness, N/m^2
EI = sp.Symbol("EI", positive=True)     # the rail's bending stiffness, N m^2
m = sp.Symbol("m", positive=True)       # the rail's mass per length, kg/m

P0 = 70e3                      # N, the assumed static wheel load
FLAT = (1e-3, 0.05)            # m, the flat's depth and length
SPEED_4 = 120 / 3.6            # m/s, 09.4's speed
BOUND_4 = 550e3                # N, 09.4's bound on the peak contact force
SAG_4 = 2e-3                   # m, 09.4's limit on the static rail deflection under P0


# ---------------------------------------------------------------- 09.1: a Winkler critical speed
def _winkler_track(k):
    """The CHN60 rail on a Winkler foundation k (N/m²): no mass layer, a rigid bearing."""
    return rv.Track(rv.CHN60, rv.Layer(k), 0.0, rv.Layer(k * 1e10))


register("09.1", "warm-up", "numeric",
         "the critical speed of the CHN60 rail on a Winkler foundation of 50 MN/m²",
         reference=lambda: float(rv.minimum_phase_speed(_winkler_track(50e6)).speed),
         mistakes=((lambda ref: ref / math.sqrt(2.0),
                    "a factor sqrt(2) is missing: find the minimum of the phase speed squared over k "
                    "again, and take its square root"),
                   (lambda ref: 3.6 * ref, "this is in km/h: give m/s"),
                   (lambda ref: ref / 3.6, "give the speed in m/s, not divided by 3.6"),
                   (lambda ref: ref * 1e-3 ** 0.25,
                    "the stiffness is 50 MN/m² = 50e6 N/m², not 50e3")),
         unit="m/s", rtol=5e-4,
         hint="minimise the phase speed omega/k of the Winkler beam over the wavenumber, as the "
              "lecture does in symbols, then put in the rail's E I and mass per metre",
         written=False)


# ---------------------------------------------------------------- 09.2: the frequency at the critical speed
register("09.2", "core", "derivation",
         "the angular frequency the rail feels at the Winkler critical speed",
         symbols=("k_w", "EI", "m"),
         quantity=("omega", "omega_cr"),
         mistakes=((lambda: sp.sqrt(k_w / m),
                    "that is the cut-on frequency of the beam on its foundation (k -> 0): at the "
                    "critical speed the wavenumber is not zero"),
                   (lambda: (k_w / EI) ** sp.Rational(1, 4),
                    "this is not a frequency: its units are not rad/s. The load feels a wave "
                    "at omega = k v"),
                   (lambda: sp.sqrt(2) * (k_w * EI) ** sp.Rational(1, 4) / sp.sqrt(m),
                    "this has the units of a speed (m/s), not of an angular frequency (rad/s)")),
         hint="the load feels each wavenumber at omega = k v: take the wavenumber where the phase "
              "speed is smallest and multiply by that speed",
         written=True)


# ---------------------------------------------------------------- 09.3: a band difference at another speed
def _interpolated():
    """Linear interpolation in speed of the 20 Hz band between 80 and 160 km/h (a mistake)."""
    d = rv.moving_band_differences(rv.paper_track("floating_slab", "rail_pad"), rv.PAPER_WHEEL,
                                   bands=rv.third_octave_bands(20, 20))
    x80, x160 = d["interaction"][:, 0]
    return float(x80 + (x160 - x80) * (100 - 80) / (160 - 80))


register("09.3", "core", "numeric",
         "moving minus standing wheel, 20 Hz band, slab + rail pad, 100 km/h (dB)",
         reference=lambda: float(rv.moving_band_differences(
             rv.paper_track("floating_slab", "rail_pad"), rv.PAPER_WHEEL, speeds=100 / 3.6,
             bands=rv.third_octave_bands(20, 20))["interaction"][0, 0]),
         mistakes=((lambda: float(rv.moving_band_differences(
             rv.paper_track("floating_slab", "rail_pad"), rv.PAPER_WHEEL, speeds=100.0,
             bands=rv.third_octave_bands(20, 20))["interaction"][0, 0]),
             "this is at 100 m/s: the speed is 100 km/h, divide by 3.6"),
                   (lambda: float(rv.moving_band_differences(
                       rv.paper_track("floating_slab", "super_elastic"), rv.PAPER_WHEEL,
                       speeds=100 / 3.6, bands=rv.third_octave_bands(20, 20))["interaction"][0, 0]),
                    "this is the slab with the super-elastic fastener: take the rail pad"),
                   (lambda: 0.6 + (2.1 - 0.6) * (100 - 80) / (160 - 80),
                    "you interpolated between printed speeds: compute it at 100 km/h"),
                   (lambda: _interpolated(),
                    "you interpolated between printed speeds: compute it at 100 km/h")),
         # atol 0.01 dB: tight enough that interpolating between 80 and 160 km/h fails
         unit="dB", rtol=5e-4, atol=0.01,
         hint="call rv.moving_band_differences for one speed (in m/s) and the one band 20 Hz",
         written=True)


# ---------------------------------------------------------------- 09.4: a fastener for an impact
def _booted(kp):
    return replace(rv.paper_track("booted_sleeper", "rail_pad"), pad=rv.Layer(kp, 0.25), name="")


@lru_cache(maxsize=None)
def _peak(kp):
    return float(rv.impact_force(_booted(kp), rv.PAPER_WHEEL, SPEED_4, *FLAT).peak_force)


def _sag(kp):
    return float(P0 * rv.rail_receptance(_booted(kp), 0.0).real)


def _design(answer):
    try:
        kp = float(answer)
    except (TypeError, ValueError):
        return False, "give answer_4 = k_p in N/m², one number"
    if not np.isfinite(kp) or kp < 1e5 or kp > 1e10:
        return False, f"k_p = {answer!r} is not a fastener stiffness in N/m² (e.g. 50e6)"
    sag, peak = _sag(kp), _peak(kp)
    if sag > SAG_4 * (1 + 1e-3):
        return False, f"with k_p = {kp / 1e6:.4g} MN/m² the rail sags {1e3 * sag:.2f} mm under P0"
    if peak > BOUND_4 * (1 + 1e-3):
        return False, (f"with k_p = {kp / 1e6:.4g} MN/m² the peak contact force is "
                       f"{peak / 1e3:.1f} kN, above 550 kN")
    # both the peak and the sag rise as k_p falls: the softest (within 5 %) fails at k_p / 1.05
    softer = kp / 1.05
    if _sag(softer) <= SAG_4 and _peak(softer) <= BOUND_4:
        return False, (f"k_p = {kp / 1e6:.4g} MN/m² meets both limits, but a softer fastener "
                       "would too: it is not the softest (within 5 %)")
    return True, (f"k_p = {kp / 1e6:.4g} MN/m²: peak {peak / 1e3:.1f} kN, static sag "
                  f"{1e3 * sag:.2f} mm")


register("09.4", "stretch", "design",
         "the softest booted-sleeper fastener with a peak impact force <= 550 kN at 120 km/h "
         "and a static sag <= 2 mm",
         property=_design,
         hint="both the peak force at 120 km/h and the sag rise as k_p falls: find where each "
              "meets its limit, and keep the stiffer of the two",
         written=True)
