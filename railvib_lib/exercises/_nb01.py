"""Exercises of notebook 01 (the track model, Eqs. 1-4): the checks, and no answer.

A numeric reference is computed from the library (hand-written numpy in :mod:`railvib_lib.track`)
when the check runs; a formula is compared with reference values at sample points (the model
solutions and the reference expressions are in ``answer_key/nb01.py``, which the student edition
does not ship). The mistakes below are wrong answers, each with the message that names it.
"""

import sympy as sp

import railvib_lib as rv
from railvib_lib.symbols import k_b, k_p, omega, rho_l

from ._core import register

#: The loss factor of Exercise 01.5 (any symbol named ``eta`` is the same to the check).
eta = sp.Symbol("eta", positive=True)

#: Exercise 01.4's track: a floating slab of half the paper's mass, on the paper's slab bearing.
LIGHT_SLAB_MASS = 500.0  # kg/m
LIGHT_SLAB_BEARING = 15e6  # N/m²
PADS = (100e6, 20e6)  # N/m²: the rail pad, the super-elastic fastener


def undamped(support, fastener):
    """One of the paper's tracks with the loss factors set to zero."""
    tr = rv.paper_track(support, fastener)
    return rv.Track(tr.rail, rv.Layer(tr.pad.stiffness), tr.mass, rv.Layer(tr.bearing.stiffness))


def light_slab(pad_stiffness, loss_factor=0.0):
    """Exercise 01.4's track: the lighter floating slab with a pad of ``pad_stiffness`` (N/m²)."""
    return rv.Track(rv.CHN60, rv.Layer(pad_stiffness, loss_factor), LIGHT_SLAB_MASS,
                    rv.Layer(LIGHT_SLAB_BEARING, loss_factor))


def _flexibility(track, f):
    """Re 1/k_f (m²/N) of the library's k_f on ``track`` at ``f`` Hz (0 where k_f is infinite)."""
    try:
        return float((1.0 / rv.foundation_stiffness(track, f)).real)
    except ValueError:  # the library refuses the exact pole, where 1/k_f = 0
        return 0.0


def _bisect(fn, lo, hi):
    """The root of ``fn`` between ``lo`` and ``hi`` (scipy's brentq, imported when first used)."""
    from scipy.optimize import brentq

    return float(brentq(fn, lo, hi, xtol=1e-12))


def _paper_edges(support):
    """[zero, pole with the rail pad, pole with the super-elastic fastener] (Hz) of one of the
    paper's supports ("booted_sleeper" or "floating_slab"), undamped: a wrong answer to 01.4,
    whose slab is not one of the paper's. The poles by bisection on the library's 1/k_f."""
    tracks = [undamped(support, fastener) for fastener in ("rail_pad", "super_elastic")]
    zero = rv.natural_frequency(tracks[0])
    return [zero] + [_bisect(lambda f, tr=tr: _flexibility(tr, f), zero * 1.0001, 20.0 * zero)
                     for tr in tracks]


# ---------------------------------------------------------------- 01.1: derive Eq. (4)
# (The static value k_f(0) is a typical mistake too: a must-fail answer kept in the answer key, as
# are a wrong sign of the inertia and the pad's pull from the sleeper alone; the hint names them.)
register("01.1", "core", "derivation", "derive k_f, Eq. (4), from Eqs. (1)-(2)",
         symbols=("k_p", "k_b", "rho_l", "omega"), quantity=("k_f",),
         mistakes=((lambda: k_p + k_b - rho_l * omega**2,
                    "this is only the denominator: k_f is k_p times X_r - X_s, divided by X_r"),),
         hint="put x = X e^{i omega t} in both equations (a mass then gives -rho_l omega^2 X_s); "
              "the mass equation gives X_s in terms of X_r at each z; put that into the rail "
              "equation and keep the foundation's part of the coefficient of X_r (not the rail's "
              "own inertia): the pad pulls the rail with k_p (X_r - X_s)",
         written=True)


# ---------------------------------------------------------------- 01.2: no mass layer
# (A sign slip in the denominator is a must-fail answer kept in the answer key.)
register("01.2", "warm-up", "symbolic", "Eq. (4) without the mass layer (rho_l = 0)",
         symbols=("k_p", "k_b"), quantity=("k_f",),
         mistakes=((lambda: k_p + k_b,
                    "these springs are in parallel; here one force goes through both"),
                   (lambda: k_p, "this is the pad alone, as if the bearing were rigid"),
                   (lambda: k_b, "this is the bearing alone, as if the pad were rigid")),
         hint="set rho_l = 0 in the chain's Eq. (4) and simplify; think of the force through "
              "each spring, and check the signs: both springs are positive",
         written=True)


# ---------------------------------------------------------------- 01.3: static stiffness
register("01.3", "warm-up", "numeric",
         "static k_f(0) of the slab track with the super-elastic fastener",
         reference=lambda: float(rv.foundation_stiffness(
             undamped("floating_slab", "super_elastic"), 0.0).real),
         mistakes=((lambda: 35e6, "this is k_p + k_b, the springs in parallel: at 0 Hz they are "
                                  "in series"),
                   (lambda: 20e6, "this is the pad alone: the bearing is in series with it"),
                   (lambda: 15e6, "this is the bearing alone: the pad is in series with it")),
         unit="N/m²", rtol=1e-2,  # the statement asks for 1 %: two or three significant figures
         hint="put the slab track's k_p and k_b into kf_static",
         written=True)


# ---------------------------------------------------------------- 01.4: zero and poles of k_f
register("01.4", "core", "numeric",
         "zero and poles of k_f on a lighter floating slab, with either fastener",
         reference=lambda: [rv.natural_frequency(light_slab(PADS[0]))] + [
             _bisect(lambda f, tr=light_slab(kp): _flexibility(tr, f),  # 1/k_f changes sign
                     1.0001 * rv.natural_frequency(light_slab(kp)),
                     20.0 * rv.natural_frequency(light_slab(kp))) for kp in PADS],
         mistakes=((lambda ref: [ref[0], ref[2], ref[1]],
                    "the two poles are swapped: give the rail pad's pole first"),
                   (lambda ref: [ref[0]] + [(p**2 - ref[0] ** 2) ** 0.5 for p in ref[1:]],
                    "these poles have k_p alone: at the pole the slab sits between both springs"),
                   (lambda: _paper_edges("floating_slab"),
                    "these are the paper's floating slab (1000 kg/m): this slab has 500 kg/m"),
                   (lambda: _paper_edges("booted_sleeper"),
                    "these are the paper's booted sleeper: this slab has 500 kg/m on 15 MN/m²")),
         unit="Hz", rtol=5e-4, atol=0.05,  # to 0.1 Hz, as the statement asks
         hint="the zero is where the numerator of Eq. (4) vanishes, the pole where its "
              "denominator does; put in this slab's numbers, and keep the order [zero, pole with "
              "the rail pad, pole with the super-elastic fastener]",
         written=True)


# ---------------------------------------------------------------- 01.5: damping at the zero
# (A pad left real, and the complex conjugate (the loss factor entered with the opposite sign),
# are typical mistakes too: must-fail answers kept in the answer key; the hint names them.)
register("01.5", "stretch", "symbolic", "the damped k_f at the undamped zero of k_f",
         symbols=("k_p", "k_b", "eta"), quantity=("k_f",),
         mistakes=((lambda: sp.I * eta * k_b,
                    "this is only the limit k_p -> oo: keep the pad, in series"),
                   (lambda: sp.Integer(0),
                    "this is the undamped value: with damping k_f is not zero there"),
                   (lambda: k_p * (1 + sp.I * eta) * k_b * (1 + sp.I * eta)
                    / (k_p * (1 + sp.I * eta) + k_b * (1 + sp.I * eta)),
                    "this is k_f(0), the damped springs in series without the mass: put in "
                    "omega = sqrt(k_b/rho_l)")),
         hint="make both springs complex in one substitution (simultaneous=True), the pad too, "
              "and only then put in the undamped zero with the static, real k_b; with "
              "e^{i omega t} a loss makes a spring k (1 + i eta), not k (1 - i eta) (that is the "
              "complex conjugate, the e^{-i omega t} convention); any symbol named eta works "
              "(sp.Symbol('eta') or the notebook's eta)",
         written=True)
