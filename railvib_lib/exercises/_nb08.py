"""Exercises of notebook 08 (track decay rate, EN 15461, and the rail's noise): the checks.

This module ships with the student edition: it holds no answer. A numeric reference is computed
from the library (:mod:`railvib_lib.decay`, :mod:`railvib_lib.bands`, :mod:`railvib_lib.wheel`)
when a check runs, inside the lambda given to :func:`register` (or inside the design's property);
no helper here computes an asked quantity, whatever its arguments. The symbolic reference of 08.2 and the model solutions are in
:mod:`railvib_lib.exercises.answer_key.nb08` (the lecturer's copy only).
"""

import math
from dataclasses import replace

import numpy as np
import sympy as sp
from scipy.optimize import brentq

import railvib_lib as rv

from ._core import register

# the notebook's symbols (same names and assumptions, so a student's expression matches)
a = sp.Symbol("a", positive=True)         # decay of the propagating wave, 1/m (k2 = -a - i beta)
beta = sp.Symbol("beta", positive=True)   # its wavenumber, rad/m

DB_E = 10.0 / math.log(10.0)   # 4.343 dB: 10 log10(e)
SPACING = 0.6                  # m, the sleeper span of the EN positions on a continuous track
RAIL_LOSS = 0.02               # the notebook's rail loss factor eta_r
SPEED = 80.0 / 3.6             # m/s: the notebook's primary roughness, ISO 3095 limit at 80 km/h


def _rail(eta=RAIL_LOSS):
    return replace(rv.CHN60, loss_factor=eta)


def _paper(support, fastener, eta=RAIL_LOSS):
    return rv.paper_track(support, fastener, rail=_rail(eta))


# ---------------------------------------------------------------- 08.1: the floor of the EN sum
def _en_weights(p):
    """Delta x_n: (x1 - x0)/2, then half the distance between the neighbours, the last x_N - x_(N-1)."""
    p = np.asarray(p, dtype=float)
    w = np.empty_like(p)
    w[0] = 0.5 * (p[1] - p[0])
    w[1:-1] = 0.5 * (p[2:] - p[:-2])
    w[-1] = p[-1] - p[-2]
    return w


_POSITIONS = np.asarray(rv.EN15461_POSITIONS, dtype=float)

register("08.1", "warm-up", "numeric", "the smallest TDR the EN 15461 sum can return (L = 0.6 m)",
         reference=lambda: float(DB_E / (np.sum(_en_weights(_POSITIONS)) * SPACING)),
         mistakes=((lambda: float(DB_E / (_POSITIONS[-1] * SPACING)),
                    "this divides by the farthest position (66 spans, DR_min): the sum holds the "
                    "weights, whose total is not 66 spans"),
                   (lambda: float(2 * DB_E / (np.sum(_en_weights(_POSITIONS)) * SPACING)),
                    "this uses 20 log10(e): the EN formula's ratios are of |X|^2, so 10 log10(e)"),
                   (lambda: float(DB_E / np.sum(_en_weights(_POSITIONS))), "this is per span, not per metre: the spans are 0.6 m long"),
                   (lambda: float(DB_E / (len(_POSITIONS) * SPACING)),
                    "this counts the positions: the sum weights each by its Delta x_n")),
         unit="dB/m", rtol=5e-3,
         hint="with no decay every ratio in the sum is one, so only the weights are left: add them "
              "up with the standard's rule for the first and the last, then turn spans into metres",
         written=True)


# ---------------------------------------------------------------- 08.2: the near-field factor
register("08.2", "core", "derivation", "the EN continuum TDR over the wave's own decay rate, exactly",
         symbols=("a", "beta"),
         quantity=("ratio", "Delta_EN/Delta_w", "r"),
         mistakes=((lambda: 2 / (1 + 3 * a / beta),
                    "that is the first-order form for a << beta the exercise quotes: give the exact ratio"),
                   (lambda: sp.Integer(2), "that is the limit a << beta only: give the exact ratio"),
                   (lambda: 2 * beta / (a + beta), "that is the example in the answer cell, not a "
                    "derivation")),
         hint="write |X|^2 as X times its conjugate, integrate its four terms one by one from 0 to "
              "infinity (sympy's conds='none' helps), and use the notebook's positive symbols a and beta",
         written=True)


# ---------------------------------------------------------------- 08.3: a rail loss factor that restores the decay
def _band_tdr(support, fastener, eta, centre):
    return float(rv.band_decay_rate(_paper(support, fastener, eta),
                                    rv.third_octave_bands(centre, centre))[0])


def _in_proportion(centre):
    """The naive guess: 0.02 times the ratio of the two tracks' band TDRs."""
    return RAIL_LOSS * (_band_tdr("booted_sleeper", "rail_pad", RAIL_LOSS, centre)
                        / _band_tdr("booted_sleeper", "super_elastic", RAIL_LOSS, centre))


register("08.3", "core", "numeric",
         "the rail loss factor that gives the super-elastic booted-sleeper track the rail pad's 1 kHz TDR",
         reference=lambda: float(brentq(
             lambda eta: (_band_tdr("booted_sleeper", "super_elastic", eta, 1000.0)
                          - _band_tdr("booted_sleeper", "rail_pad", RAIL_LOSS, 1000.0)),
             0.021, 0.2, xtol=1e-7)),
         mistakes=((lambda: RAIL_LOSS, "that is the rail's loss factor as it is: find the one that "
                    "restores the rail pad's TDR"),
                   (lambda: 2 * RAIL_LOSS, "doubling eta_r is a guess: solve for the eta_r that gives the "
                    "target TDR"),
                   (lambda: _in_proportion(1000.0), "this assumes the TDR is proportional to eta_r: it "
                    "is not, part of the decay comes from the pads")),
         unit="", rtol=0.02,
         hint="treat the 1 kHz band TDR of the super-elastic track as a function of eta_r and let a "
              "root finder match it to the rail-pad track's value",
         written=True)


# ---------------------------------------------------------------- 08.4: the stiffest pad with 10 dB at 80 Hz, and its noise
_IL_TARGET = 10.0   # dB in the 80 Hz band, against the slab with the rail pad
_TOLERANCE = 0.05   # "stiffest": within 5 % of the true limit


def _slab(kp):
    ref = _paper("floating_slab", "rail_pad")
    return replace(ref, pad=rv.Layer(kp, 0.25), name="")


def _il_80(kp):
    ref = _paper("floating_slab", "rail_pad")
    return float(rv.insertion_loss(_slab(kp), ref, rv.PAPER_WHEEL, rv.third_octave_bands(80, 80))[0])


def _rail_power_total(track, bands=None, speed=SPEED, points=16):
    """Rail sound power summed over the bands, dB (arbitrary reference), ISO 3095 limit at ``speed``:
    sum_b 10^(L_R,b/10) <|v(0)/R|^2 / TDR(f)>_b, the band mean on ``points`` log-spaced frequencies."""
    if bands is None:
        bands = rv.third_octave_bands(250, 2000)
    _, lower, upper = bands
    t = np.linspace(0.0, 1.0, points)
    fb = lower[:, None] * (upper / lower)[:, None] ** t[None, :]
    f = fb.ravel()
    v0 = 2j * np.pi * f * rv.rail_receptance(track, f) * rv.interaction_force(track, rv.PAPER_WHEEL, f, 1.0)
    q = (np.abs(v0) ** 2 / rv.track_decay_rate(track, f)).reshape(fb.shape)
    mean = np.trapezoid(q, fb, axis=1) / (upper - lower)
    rough = 10 ** (rv.roughness_band_levels(bands, speed) / 10)
    return float(10 * np.log10(np.sum(rough * mean)))


def _design(answer):
    try:
        kp, cost = (float(x) for x in answer)
    except (TypeError, ValueError):
        return False, "give answer_4 = [k_p in N/m², noise cost in dB], two numbers"
    if not (np.isfinite(kp) and np.isfinite(cost)):
        return False, "both numbers must be finite"
    if kp < 1e5:
        return False, f"k_p = {kp:.3g} N/m² is far too soft: give it in N/m² (e.g. 50e6 for 50 MN/m²)"
    if kp > 1e10:
        return False, f"k_p = {kp:.3g} N/m² is far stiffer than any fastener; give it in N/m²"
    il = _il_80(kp)
    if il < _IL_TARGET - 1e-6:   # (a student's brentq root may land a hair below 10 dB)
        shown = next(f"{il:.{d}f}" for d in range(2, 10) if round(il, d) < _IL_TARGET or d == 9)
        return False, (f"with k_p = {kp / 1e6:.4g} MN/m² the 80 Hz band has only {shown} dB of insertion "
                       "loss (target 10 dB)")
    # the insertion loss falls as k_p rises: one crossing of the target between 20 and 60 MN/m²
    limit = float(brentq(lambda k: _il_80(k) - _IL_TARGET, 20e6, 60e6, xtol=1.0))
    if kp < (1 - _TOLERANCE) * limit:
        return False, (f"k_p = {kp / 1e6:.4g} MN/m² gives {il:.2f} dB at 80 Hz, but a stiffer pad would too: "
                       "it is not the stiffest (within 5 %)")
    true_cost = _rail_power_total(_slab(kp)) - _rail_power_total(_paper("floating_slab", "rail_pad"))
    if abs(cost - true_cost) > 0.05:
        return False, (f"k_p = {kp / 1e6:.4g} MN/m² is right ({il:.2f} dB at 80 Hz), but its noise cost is "
                       "not (within 0.05 dB)")
    return True, (f"k_p = {kp / 1e6:.4g} MN/m² gives {il:.2f} dB at 80 Hz and makes the rail "
                  f"{true_cost:+.2f} dB louder (250-2000 Hz)")


register("08.4", "stretch", "design",
         "the stiffest slab fastener with >= 10 dB insertion loss at 80 Hz, and its rail-noise cost",
         property=_design,
         hint="the insertion loss in the 80 Hz band falls as k_p rises: find where it crosses 10 dB, "
              "then compare that pad's rail noise with the rail pad's as in §7",
         written=True)
