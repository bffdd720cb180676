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

_TWO_PI = 2 * 3.141592653589793


def undamped(support, fastener):
    """One of the paper's tracks with the loss factors set to zero."""
    tr = rv.paper_track(support, fastener)
    return rv.Track(tr.rail, rv.Layer(tr.pad.stiffness), tr.mass, rv.Layer(tr.bearing.stiffness))


def light_slab(pad_stiffness, loss_factor=0.0):
    """Exercise 01.4's track: the lighter floating slab with a pad of ``pad_stiffness`` (N/m²)."""
    return rv.Track(rv.CHN60, rv.Layer(pad_stiffness, loss_factor), LIGHT_SLAB_MASS,
                    rv.Layer(LIGHT_SLAB_BEARING, loss_factor))


def edges_by_hand(kb, rho, kps, with_bearing=True):
    """[sqrt(k_b/rho), sqrt((k_p + k_b)/rho) for each k_p] / (2 pi), in Hz (k_b only if asked)."""
    return ([(kb / rho) ** 0.5 / _TWO_PI]
            + [((kp + (kb if with_bearing else 0.0)) / rho) ** 0.5 / _TWO_PI for kp in kps])


def _pole_from_library(track):
    """The pole of the library's undamped k_f (Hz), where 1/k_f changes sign: by bisection."""
    from scipy.optimize import brentq

    def flexibility(f):
        try:
            return float((1.0 / rv.foundation_stiffness(track, f)).real)
        except ValueError:  # the library refuses the exact pole, where 1/k_f = 0
            return 0.0

    zero = rv.natural_frequency(track)
    return float(brentq(flexibility, zero * 1.0001, 20.0 * zero, xtol=1e-12))


def _edges_from_library(pads):
    """[zero, pole for each pad stiffness in ``pads``] (Hz) of the lighter slab (the library)."""
    tracks = [light_slab(kp) for kp in pads]
    return [rv.natural_frequency(tracks[0])] + [_pole_from_library(tr) for tr in tracks]


# ---------------------------------------------------------------- 01.1: derive Eq. (4)
register("01.1", "core", "derivation", "derive k_f, Eq. (4), from Eqs. (1)-(2)",
         symbols=("k_p", "k_b", "rho_l", "omega"), quantity=("k_f",),
         mistakes=((lambda: k_p + k_b - rho_l * omega**2,
                    "this is only the denominator: k_f is k_p times X_r - X_s, divided by X_r"),
                   # (the static value k_f(0) is a typical mistake too, but it is 01.2's answer: it
                   # is in the answer key's must-fail list, not here, which the students have)
                   (lambda: k_p * (k_b + rho_l * omega**2) / (k_p + k_b + rho_l * omega**2),
                    "the sign of the inertia is wrong: with x = X e^{i omega t}, a mass gives "
                    "-rho_l omega^2 X_s"),
                   (lambda: k_p**2 / (k_p + k_b - rho_l * omega**2),
                    "this is k_p X_s / X_r, the pad's pull from the sleeper alone: the pad's force "
                    "on the rail is k_p (X_r - X_s)")),
         hint="put x = X e^{i omega t} in both equations; the mass equation gives X_s in terms "
              "of X_r at each z; put that into the rail equation and keep the foundation's part "
              "of the coefficient of X_r (not the rail's own inertia)",
         written=True)


# ---------------------------------------------------------------- 01.2: no mass layer
register("01.2", "warm-up", "symbolic", "Eq. (4) without the mass layer (rho_l = 0)",
         symbols=("k_p", "k_b"), quantity=("k_f",),
         mistakes=((lambda: k_p + k_b,
                    "these springs are in parallel; here one force goes through both"),
                   (lambda: k_p * k_b / (k_p - k_b),
                    "a sign is wrong: both flexibilities are positive"),
                   (lambda: k_p, "this is the pad alone, as if the bearing were rigid"),
                   (lambda: k_b, "this is the bearing alone, as if the pad were rigid")),
         hint="set rho_l = 0 in the chain's Eq. (4) and simplify; think of the force through "
              "each spring",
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
         hint="use kf_static with the slab track's k_p and k_b (in N/m²); give k_f(0) in N/m², "
              "within 1 %",
         written=True)


# ---------------------------------------------------------------- 01.4: zero and poles of k_f
register("01.4", "core", "numeric",
         "zero and poles of k_f on a lighter floating slab, with either fastener",
         reference=lambda: _edges_from_library(PADS),
         mistakes=((lambda ref: [ref[0], ref[2], ref[1]],
                    "the two poles are swapped: give the rail pad's pole first"),
                   (lambda: edges_by_hand(LIGHT_SLAB_BEARING, LIGHT_SLAB_MASS, PADS,
                                          with_bearing=False),
                    "these poles have k_p alone: at the pole the slab sits between both springs"),
                   (lambda: edges_by_hand(15e6, 1000.0, PADS),
                    "these are the paper's floating slab (1000 kg/m): this slab has 500 kg/m"),
                   (lambda: edges_by_hand(25e6, 300.0, PADS),
                    "these are the paper's booted sleeper: this slab has 500 kg/m on 15 MN/m²")),
         unit="Hz", rtol=5e-4, atol=0.05,  # to 0.1 Hz, as the statement asks
         hint="the zero is where the numerator of Eq. (4) vanishes, the pole where its "
              "denominator does; put in this slab's numbers, and give "
              "[zero, pole with the rail pad, pole with the super-elastic fastener] in Hz",
         written=True)


# ---------------------------------------------------------------- 01.5: damping at the zero
register("01.5", "stretch", "symbolic", "the damped k_f at the undamped zero of k_f",
         symbols=("k_p", "k_b", "eta"), quantity=("k_f",),
         mistakes=((lambda: sp.I * eta * k_b,
                    "this is only the limit k_p -> oo: keep the pad, in series"),
                   (lambda: sp.Integer(0),
                    "this is the undamped value: with damping k_f is not zero there"),
                   (lambda: k_p * sp.I * eta * k_b / (k_p + sp.I * eta * k_b),
                    "the pad is still real: make both springs complex"),
                   (lambda: k_p * (1 + sp.I * eta) * k_b * (1 + sp.I * eta)
                    / (k_p * (1 + sp.I * eta) + k_b * (1 + sp.I * eta)),
                    "this is k_f(0), the damped springs in series without the mass: put in "
                    "omega = sqrt(k_b/rho_l)")),
         hint="make both springs complex in one substitution (simultaneous=True), and only then "
              "put in the undamped zero with the static, real k_b; any symbol named eta works "
              "(sp.Symbol('eta') or the notebook's eta)",
         written=True)
