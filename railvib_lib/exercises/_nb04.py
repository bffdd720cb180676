"""Exercises of notebook 04 (wheel/rail interaction, Eqs. 14-17 and Fig. 5): the checks.

This module ships to students: it holds no answer. A numeric reference is computed from the
library when a check runs (inside the exercise's judge); the derivation's reference and every
model solution are in the lecturer's answer key (``answer_key/nb04.py``). No helper here
returns an exercise's answer, whatever its arguments: each reference is computed inside its
exercise's ``reference`` lambda, and the helpers build tracks or compute wrong variants.
"""

from dataclasses import replace

import numpy as np
import sympy as sp

import railvib_lib as rv

from . import _core
from ._core import register

# ----------------------------------------------------------------------------- 04.1
_BARE = 700.0  # the paper's wheel (unsprung) mass, kg
_F41 = 100.0  # Hz


register("04.1", "warm-up", "numeric", "receptance of the bare 700 kg wheel at 100 Hz",
         reference=lambda: float(np.real(rv.wheel_receptance(rv.Wheel(_BARE), _F41))),  # real
         mistakes=((lambda: -1.0 / (_BARE * _F41**2),
                    "this uses omega = 100 rad/s: at f = 100 Hz the angular frequency is "
                    "omega = 2 pi f"),
                   (lambda: -1.0 / (_BARE * 2 * np.pi * _F41),
                    "omega is not squared: a mass's inertia force grows with the square of the "
                    "frequency"),
                   (lambda: complex(rv.wheel_receptance(rv.PAPER_WHEEL, _F41)),
                    "this is the wheel on its suspension under the bogie (rv.PAPER_WHEEL); the "
                    "question asks for the bare 700 kg mass")),
         unit="m/N", rtol=1e-3,
         hint="write Newton's law for the bare mass in amplitudes, with omega in rad/s, and read "
              "alpha^w off in the sign convention of Eq. (16), X_w = -alpha^w F")

# ----------------------------------------------------------------------------- 04.2
_KMH, _F42 = 80.0, 100.0  # km/h, Hz

register("04.2", "warm-up", "numeric", "roughness wavelength that excites 100 Hz at 80 km/h",
         reference=lambda: (_KMH / 3.6) / _F42,
         mistakes=((lambda ref: 3.6 * ref,
                    "the speed is still in km/h: convert it to m/s first (divide by 3.6)"),
                   (lambda ref: 1.0 / ref,
                    "this is in 1/m, the number of wavelengths per metre: the answer is a length"),
                   (lambda ref: ref / (2 * np.pi),
                    "this divides by omega = 2 pi f: one wavelength passes per period 1/f, not "
                    "per radian"),
                   (lambda ref: 3.6**2 * ref,
                    "the km/h were converted the wrong way: 1 m/s is 3.6 km/h")),
         unit="m", rtol=1e-3,
         hint="the wheel rolls over one wavelength of roughness per period of the force it "
              "excites: how far does it travel in one period? Work in m and s")

# ----------------------------------------------------------------------------- 04.3


def _vehicle_symbols():
    from railvib_lib.derivation import M_B, M_w, c_ps, k_ps
    from railvib_lib.symbols import omega

    return M_w, M_B, k_ps, c_ps, omega


def _bogie_mistake(which):
    """Typical wrong answers to 04.3 (sympy expressions, all wrong)."""
    M_w, M_B, k_ps, c_ps, omega = _vehicle_symbols()
    if which == "wheel":  # the wheel's own receptance, the chain's alpha^w
        from railvib_lib import derivation

        return derivation.wheel_receptance()
    return {"bare": -1 / (M_w * omega**2), "rigid": -1 / ((M_w + M_B) * omega**2),
            "held": sp.Integer(0)}[which]


register("04.3", "core", "derivation",
         "how far the free bogie moves, X_B/f_w, under a force on the wheel",
         symbols=("M_w", "M_B", "k_ps", "c_ps", "omega"),
         quantity=("alpha^Bw", "alpha_Bw", "alpha_B", "X_B/f_w"),
         mistakes=((lambda: _bogie_mistake("wheel"),
                    "this is the wheel's own receptance X_w/f_w: the question asks how far the "
                    "bogie moves, X_B/f_w"),
                   (lambda: _bogie_mistake("rigid"),
                    "this is wheel and bogie as one rigid mass (an infinite damper): the "
                    "suspension lets the bogie lag behind the wheel"),
                   (lambda: _bogie_mistake("bare"),
                    "this is the bare wheel's receptance: it has neither suspension nor bogie"),
                   (lambda: _bogie_mistake("held"),
                    "the bogie is free, not held: the suspension pulls it along")),
         hint="write Newton's law in amplitudes for each body (the suspension acts on both, in "
              "opposite directions), then solve the pair for the bogie's X_B, not for X_w",
         slips=((lambda e: -e,
                      "the sign is wrong: check the sign convention (downward positive, "
                      "e^{i omega t}) in both Newton's laws, and which way the suspension pulls "
                      "each body"),
                     (lambda e: e.xreplace({s: -s for s in e.free_symbols
                                            if _core.normalised(s.name) == "cps"}),
                      "the damper's sign is wrong: with e^{i omega t} its force is "
                      "+i omega c_ps times the stretch, as the spring's is +k_ps times it")),
         written=True)


# ----------------------------------------------------------------------------- 04.4
_F44 = 80.0  # Hz
_R44 = 1e-6  # m, 1 um of roughness


def _slab_pad():
    return rv.paper_track("floating_slab", "rail_pad")


def _slipped_eq17(slip):
    """|F| of Eq. (17) at 80 Hz, N, on the slab track with the paper's wheel, with one slip.

    ``slip`` is "sign" (the wheel's receptance subtracted), "no contact" (alpha^c left out) or
    "moduli" (the moduli of the receptances added); each gives a wrong value.
    """
    wheel = rv.PAPER_WHEEL
    terms = [complex(rv.wheel_receptance(wheel, _F44)), 1.0 / wheel.contact_stiffness,
             complex(rv.rail_receptance(_slab_pad(), _F44))]
    if slip == "sign":
        terms[0] = -terms[0]
    elif slip == "no contact":
        terms[1] = 0.0
    elif slip == "moduli":
        terms = [abs(a) for a in terms]
    else:
        raise ValueError(f"unknown slip {slip!r}")
    return float(abs(_R44 / sum(terms)))


register("04.4", "core", "numeric",
         "Eq. (17) step by step: |F| at 80 Hz, slab track with the rail pad",
         reference=lambda: float(abs(rv.interaction_force(_slab_pad(), rv.PAPER_WHEEL, _F44,
                                                          _R44))),
         mistakes=((lambda: _slipped_eq17("sign"),
                    "the wheel's receptance has the wrong sign: rv.wheel_receptance is already in "
                    "the convention of Eq. (16), add it as it is"),
                   (lambda: _slipped_eq17("no contact"),
                    "the contact spring is missing: alpha^c = 1/k_H is in series with wheel and "
                    "rail (rv.contact_receptance)"),
                   (lambda: float(abs(rv.interaction_force(_slab_pad(), rv.Wheel(_BARE), _F44,
                                                           _R44))),
                    "this is reading A, the bare 700 kg wheel: use rv.PAPER_WHEEL (reading B)"),
                   (lambda: _slipped_eq17("moduli"),
                    "the moduli of the receptances were added: add them as complex numbers, so "
                    "that they can cancel"),
                   (lambda: float(_R44 / abs(complex(rv.rail_receptance(_slab_pad(), _F44)))),
                    "this is R/|alpha^r|, the track alone: wheel and contact are in series "
                    "with it"),
                   (lambda ref: 1e6 * ref,
                    "this is for a roughness of 1 m: R = 1 um is 1e-6 m")),
         unit="N", rtol=5e-3,
         hint="take each receptance from the library for this track and this wheel at 80 Hz, "
              "keep them complex when you add them, and give R in metres",
         written=True)

# ----------------------------------------------------------------------------- 04.5
#: the design brief of Exercise 04.5 (the notebook prints the same numbers)
DESIGN = {"band": (50.0, 180.0), "max_force": 110.0, "wheel_load": 50e3, "max_deflection": 1.7e-3,
          "loss_factor": 0.25}


def _static_deflection(track):
    """Rail deflection under the static wheel load, m, on the UNDAMPED track.

    A hysteretic loss factor means nothing at 0 Hz (k (1 + i eta) would be a complex
    static spring; Re alpha^r(0) of the damped track is about 4 % low), so the loss
    factors of the pad and of the bearing are set to zero.
    """
    undamped = replace(track, pad=rv.Layer(track.pad.stiffness),
                       bearing=rv.Layer(track.bearing.stiffness))
    return DESIGN["wheel_load"] * float(rv.rail_receptance(undamped, 0.0).real)


def _above(value, limit, digits):
    """``value`` (> ``limit``) printed with at least ``digits`` decimals, and as many more as it
    takes not to round down to the limit: a failed design never reads as a pass."""
    while digits < 9 and float(f"{value:.{digits}f}") <= limit:
        digits += 1
    if float(f"{value:.{digits}f}") <= limit:
        return f"just over {limit:g}"
    return f"{value:.{digits}f}"


def _fastener_design(answer):
    try:
        kp = float(answer)
    except (TypeError, ValueError, OverflowError):
        return False, "k_p is one number, a stiffness per metre of rail in N/m²"
    if not np.isfinite(kp) or not 1e6 <= kp <= 1e9:
        return False, ("k_p is a stiffness per metre of rail in N/m², between 1e6 and 1e9 "
                       f"(you gave {kp:g}; if it was in MN/m², multiply by 10^6)")
    base = rv.paper_track("booted_sleeper", "rail_pad")
    track = replace(base, pad=rv.Layer(kp, DESIGN["loss_factor"]))
    lo, hi = DESIGN["band"]
    f = np.arange(lo, hi + 1e-9, 0.1)
    force = np.abs(rv.interaction_force(track, rv.PAPER_WHEEL, f, 1e-6))
    peak, f_peak = float(force.max()), float(f[np.argmax(force)])
    deflection = _static_deflection(track)
    msgs = []
    if peak > DESIGN["max_force"]:
        msgs.append(f"|F| reaches {_above(peak, DESIGN['max_force'], 1)} N at {f_peak:.1f} Hz "
                    f"(limit {DESIGN['max_force']:g} N)")
    if deflection > DESIGN["max_deflection"]:
        msgs.append(f"the static rail deflection of the undamped track is "
                    f"{_above(deflection * 1e3, DESIGN['max_deflection'] * 1e3, 3)} mm "
                    f"(limit {DESIGN['max_deflection'] * 1e3:g} mm)")
    if msgs:
        return False, "; ".join(msgs)
    return True, (f"max |F| = {peak:.1f} N over {lo:g}-{hi:g} Hz, static deflection "
                  f"{deflection * 1e3:.2f} mm")


register("04.5", "stretch", "design",
         "a fastener for |F| <= 110 N over 50-180 Hz (1 µm) and a static deflection <= 1.7 mm",
         property=_fastener_design,
         hint="test the two requirements separately over a range of k_p, from a few to a few tens "
              "of MN/m², and see how each one changes as the fastener softens and as it stiffens",
         written=True)
