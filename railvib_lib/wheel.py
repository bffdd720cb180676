"""Wheel/rail interaction under a roughness excitation, Eqs. (14)-(17).

The wheel stands still and the combined wheel and rail roughness r moves
between wheel and rail (Fig. 4): a relative displacement excitation. The
contact is a linearised Hertzian spring k_H.

Sign convention (Eq. 14): downward x_w and x_r are positive; r is positive for
an asperity and negative for a dip. The contact force F = k_H (x_w - x_r + r)
pushes the rail down and the wheel up, so X_r = alpha^r F and X_w = -alpha^w F,
where alpha^w and alpha^r are ordinary point receptances (displacement per unit
force acting in the same direction).

Every function takes ``f`` as a number or a 1-D array (a 0-d array counts as a
number) and returns an array of the shape of ``f``, a numpy scalar for a number,
as in :mod:`railvib_lib.track`. Where an undamped part makes a formula divide by
zero, the finite limit is returned if there is one (the rail held at the track's
blocked resonance, the wheel held where its bogie resonates on an undamped
suspension); otherwise a ValueError says what happens physically. Inputs so far out
of range that the arithmetic would overflow are refused, naming the input.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ._validation import (as_frequencies, check_finite_result, check_non_negative, check_positive,
                          is_real_number, show)
from .parameters import Track, _shaped
from .track import _check_range, _check_track, _frequency_or, _rail, _rail_reasons, _ratios, _terms

@dataclass(frozen=True)
class Wheel:
    """One wheel with its share of the bogie: an eighth of a vehicle.

    Parameters
    ----------
    mass : float
        Unsprung mass M_w (wheel and its share of the axle), kg. > 0.
    bogie_mass : float, optional
        Sprung (bogie) mass above the primary suspension, kg. 0 means the
        unsprung mass alone.
    suspension_stiffness : float, optional
        Primary suspension stiffness, N/m.
    suspension_damping : float, optional
        Primary suspension viscous damping, N s/m.
    contact_stiffness : float, optional
        Linearised Hertzian contact stiffness k_H, N/m (the paper: 1140 MN/m). > 0.

    Notes
    -----
    Above the bogie the car body is a static load (its suspension is far
    softer than the frequencies considered), which does not enter the dynamics.
    """

    mass: float
    bogie_mass: float = 0.0
    suspension_stiffness: float = 0.0
    suspension_damping: float = 0.0
    contact_stiffness: float = 1.14e9

    def __post_init__(self):
        object.__setattr__(self, "mass", check_positive("mass", self.mass, "kg"))
        object.__setattr__(self, "bogie_mass", check_non_negative("bogie_mass", self.bogie_mass, "kg"))
        object.__setattr__(
            self, "suspension_stiffness", check_non_negative("suspension_stiffness", self.suspension_stiffness, "N/m")
        )
        object.__setattr__(
            self, "suspension_damping", check_non_negative("suspension_damping", self.suspension_damping, "N s/m")
        )
        object.__setattr__(
            self, "contact_stiffness", check_positive("contact_stiffness", self.contact_stiffness, "N/m")
        )


#: The paper's wheel (Sect. 4): M_w = 700 kg, bogie M_B = 800 kg, primary suspension
#: k_ps = 9.35e5 N/m and c_ps = 2.5e5 N s/m, k_H = 1140 MN/m. The paper is ambiguous
#: here: it calls the vehicle above the primary suspension a static load, yet gives the
#: bogie and suspension. This is the reading that uses every parameter given (a free
#: bogie on the suspension, notebook 04's reading B); ``Wheel(700.0)`` is the other
#: (the wheel alone). At 100 Hz they differ by about 23 % in |alpha^w|.
PAPER_WHEEL = Wheel(
    mass=700.0, bogie_mass=800.0, suspension_stiffness=9.35e5, suspension_damping=2.5e5, contact_stiffness=1.14e9
)


def _check_wheel(wheel) -> Wheel:
    if not isinstance(wheel, Wheel):
        raise ValueError(f"wheel must be a railvib_lib.Wheel (e.g. PAPER_WHEEL); got wheel = {show(wheel)}.")
    return wheel


def _wheel_stiffness(wheel: Wheel, f1: np.ndarray, result: str):
    """K_w = 1/alpha^w on a 1-D grid, and where it is infinite (the undamped bogie resonance, wheel held)."""
    with np.errstate(all="ignore"):
        w = 2.0 * np.pi * f1
        ks = wheel.suspension_stiffness + 1j * w * wheel.suspension_damping  # primary suspension
        kb = -wheel.bogie_mass * w**2 + 0j  # the bogie, a free mass above it

        def mass_or_f(mass, label):
            return lambda i: _frequency_or(f1[i], 1e3, f"the {label} = {show(mass)} kg", mass, 1e3)

        w_max = float(w.max()) if w.size else 0.0
        bound = max((wheel.mass + wheel.bogie_mass) * w_max * w_max, wheel.contact_stiffness,
                    wheel.suspension_stiffness + wheel.suspension_damping * w_max)
        _check_range(result, f1, bound, lambda: (
            ("the wheel's inertia M_w omega^2", wheel.mass * w**2, mass_or_f(wheel.mass, "mass M_w")),
            ("the bogie's inertia M_B omega^2", wheel.bogie_mass * w**2, mass_or_f(wheel.bogie_mass, "bogie_mass M_B")),
            ("the suspension's dynamic stiffness |k_ps + i omega c_ps|", np.abs(ks), lambda i: (
                f"the suspension_stiffness = {show(wheel.suspension_stiffness)} N/m is out of range"
                if wheel.suspension_stiffness >= w[i] * wheel.suspension_damping else
                _frequency_or(f1[i], 1e3, f"the suspension_damping = {show(wheel.suspension_damping)} N s/m",
                              wheel.suspension_damping, 1e5))),
            ("the contact stiffness k_H", wheel.contact_stiffness,
             lambda i: f"the contact_stiffness = {show(wheel.contact_stiffness)} N/m is out of range"),
        ), unit="N/m")
        # the suspension in series with the bogie: 1/K = 1/K_ps + 1/K_B (0 if either is absent);
        # K_ps + K_B = 0 is the bogie resonating on an undamped suspension with the wheel held: K infinite
        product, total = ks * kb, ks + kb
        if wheel.suspension_damping > 0 and wheel.bogie_mass > 0 and not (f1 == 0).any():
            # Im K_ps = omega c_ps > 0: K_ps + K_B != 0, and K_ps K_B = 0 only by underflow, where 0 is right
            blocked = np.zeros(f1.shape, dtype=bool)
            series = product / total
        else:
            absent = (ks == 0) | (kb == 0)
            blocked = ~absent & (total == 0)
            series = np.where(absent | blocked, 0.0, product / np.where(blocked, 1.0, total))
        return series - wheel.mass * w**2, blocked


def _wheel_resonance(wheel: Wheel, f: float) -> str:
    return (
        "the wheel and its bogie on an undamped suspension are exactly at their natural frequency as a free "
        "two-mass system (the two masses in anti-phase on the suspension), where the wheel's dynamic stiffness is 0 "
        "and alpha^w is unbounded; give the suspension some damping (suspension_damping > 0), or move the "
        "frequency slightly"
    )


def _wheel_blocked(wheel: Wheel, consequence: str) -> str:
    return (
        "the bogie is exactly at its resonance on an undamped suspension, M_B omega^2 = k_ps = "
        f"{show(wheel.suspension_stiffness)} N/m, with the wheel held still: the suspension and bogie in series are "
        f"infinitely stiff, so {consequence}; give the suspension some damping (suspension_damping > 0), or move "
        "the frequency slightly"
    )


def _too_small_f(wheel: Wheel, f: float) -> str | None:
    """The reason when the wheel's receptance is too large for a float at a tiny frequency."""
    if f <= 0:
        return None
    decades = -math.log10(wheel.mass + wheel.bogie_mass) - 2.0 * math.log10(2.0 * math.pi * f)
    if decades < 300:
        return None
    return (
        f"the wheel receptance there is about -1/((M_w + M_B) omega^2) = -1e{decades:.0f} m/N, too large for a "
        "floating-point number: a free wheel has no static receptance, it grows without bound as f -> 0. Use "
        "wheel_dynamic_stiffness (which tends to 0), or larger frequencies"
    )


def wheel_dynamic_stiffness(wheel: Wheel, f) -> np.ndarray:
    """Dynamic stiffness of the wheel at the contact point, 1/alpha^w, N/m.

    K_w = -M_w omega^2 + K_ps K_B / (K_ps + K_B), with K_ps = k_ps + i omega c_ps
    the primary suspension and K_B = -M_B omega^2 the bogie: the suspension and
    the bogie in series act as a dynamic stiffness attached to the wheel mass.

    Parameters
    ----------
    wheel : Wheel
        The wheel.
    f : float or array_like
        Frequency in Hz (>= 0), scalar or 1-D; 0 Hz gives 0 (a free body).

    Returns
    -------
    numpy.ndarray of complex
        N/m, shape of ``f`` (a numpy scalar for a scalar ``f``).

    Raises
    ------
    ValueError
        For bad input, or where the bogie resonates on an undamped suspension
        (M_B omega^2 = k_ps): there K_w is unbounded.
    """
    _check_wheel(wheel)
    f = as_frequencies(f)
    f1 = np.atleast_1d(f)
    name = "the wheel dynamic stiffness"
    kw, blocked = _wheel_stiffness(wheel, f1, name)
    if blocked.any():
        check_finite_result(name, np.where(blocked, np.nan, 0.0), f1, _wheel_blocked(wheel, "K_w is unbounded"))
    kw = check_finite_result(name, kw, f1, "the arithmetic overflows at these inputs: the wheel is far outside "
                             "the range of a real one")
    return _shaped(kw, f.shape)


def wheel_receptance(wheel: Wheel, f) -> np.ndarray:
    """Point receptance of the wheel alpha^w, m/N, in the sign convention of Eq. (16).

    alpha^w is the wheel's displacement per unit force acting on it in the same
    direction; in Eq. (16) the contact force on the wheel is -F, so X_w = -alpha^w F.
    For the unsprung mass alone alpha^w = -1/(M_w omega^2).

    Parameters
    ----------
    wheel : Wheel
        The wheel.
    f : float or array_like
        Frequency in Hz, > 0 (a free wheel has no static receptance), scalar or 1-D.

    Returns
    -------
    numpy.ndarray of complex
        m/N, shape of ``f`` (a numpy scalar for a scalar ``f``). 0 where the bogie
        resonates on an undamped suspension (the wheel is held there).

    Raises
    ------
    ValueError
        At 0 Hz, where the wheel moves as a rigid body and alpha^w is unbounded; at a
        frequency so small that alpha^w is too large for a float; at the natural
        frequency of a wheel and bogie on an undamped suspension.
    """
    _check_wheel(wheel)
    f = as_frequencies(f)
    f1 = np.atleast_1d(f)
    if np.any(f1 == 0):
        raise ValueError(
            "the wheel receptance is unbounded at f = 0 Hz: a wheel (with its bogie) is free to move as a "
            "rigid body. Use frequencies > 0, or wheel_dynamic_stiffness, which is 0 there."
        )
    kw, blocked = _wheel_stiffness(wheel, f1, "the wheel receptance")
    with np.errstate(all="ignore"):
        alpha = np.where(blocked, 0.0, 1.0 / np.where(kw == 0, np.nan, kw))
    finite = np.isfinite(alpha)
    if not finite.all():
        i = int(np.argmax(~finite))
        reason = _too_small_f(wheel, f1[i]) or _wheel_resonance(wheel, f1[i])
        check_finite_result("the wheel receptance", alpha, f1, reason)
    return _shaped(alpha, f.shape)


def contact_receptance(wheel: Wheel) -> float:
    """Receptance of the linearised contact spring, alpha^c = 1/k_H, m/N (Eq. 16)."""
    _check_wheel(wheel)
    return 1.0 / wheel.contact_stiffness


def _roughness(roughness, f: np.ndarray) -> np.ndarray:
    if isinstance(roughness, np.ma.MaskedArray):
        raise ValueError("roughness must be plain numbers, not a masked array (its mask would be ignored); "
                         "pass roughness.filled(...) instead.")
    r = np.asarray(roughness)
    if r.dtype.kind == "O" and r.size and all(is_real_number(v) for v in r.flat):
        r = r.astype(float)  # fractions.Fraction: a real number, as everywhere else
    if not np.issubdtype(r.dtype, np.number) or r.dtype.kind == "b":
        raise ValueError(
            f"roughness must be a number or an array of numbers in m (complex amplitudes allowed); "
            f"got roughness = {show(roughness)}."
        )
    if r.ndim and r.shape != f.shape:
        raise ValueError(
            f"roughness must be a scalar or an array with one value per frequency (shape {f.shape}); "
            f"got an array of shape {r.shape}."
        )
    if not np.all(np.isfinite(r)):
        raise ValueError(f"roughness must be finite (in m); got roughness = {show(roughness)}.")
    return r


def _interaction(track: Track, wheel: Wheel, f, roughness, name: str):
    """The contact force on a 1-D grid, with the track's terms; f validated."""
    _check_track(track)
    _check_wheel(wheel)
    f = as_frequencies(f)
    f1 = np.atleast_1d(f)
    r1 = np.broadcast_to(_roughness(roughness, f), f.shape).reshape(f1.shape)
    t = _terms(track, f1, name)
    kw, wheel_blocked = _wheel_stiffness(wheel, f1, name)
    x, q = _rail(track, t, np.zeros(1))
    alpha_r = x[:, 0]
    with np.errstate(all="ignore"):
        alpha = 1.0 / wheel.contact_stiffness + alpha_r
        denom = 1.0 + kw * alpha
        force = r1 * kw / denom
        if wheel_blocked.any():  # the wheel held (K_w infinite): F = R / (alpha^c + alpha^r)
            force = np.where(wheel_blocked, r1 / alpha, force)
        cut_on = q == 0
        if cut_on.any():  # the rail unbounded at a two-mass frequency of an undamped track: F -> R / alpha^r -> 0
            force = np.where(cut_on & (kw != 0) & ~np.isfinite(alpha_r), 0.0, force)
    reasons = _rail_reasons(track, t, q, "X_r is") + (
        lambda i: (
            "the wheel, the contact spring and the undamped track are exactly at a resonance of the coupled system "
            "(alpha^w + alpha^c + alpha^r = 0), where the contact force is unbounded; give the track or the "
            "suspension some damping, or move the frequency slightly"
        ) if denom[i] == 0 else None,
    )
    finite = np.isfinite(force)
    if not finite.all():
        i = int(np.argmax(~finite))
        for reason in reasons:
            text = reason(i)
            if text:
                break
        else:
            text = ("the arithmetic overflows at these inputs: the wheel or the track is far outside the range of "
                    "a real one")
        check_finite_result(name, force, f1, text)
    return f, t, force


def interaction_force(track: Track, wheel: Wheel, f, roughness=1e-6) -> np.ndarray:
    """Wheel/rail contact force F caused by a roughness R, Eq. (17).

    F = R / (alpha^w + alpha^c + alpha^r), evaluated as
    F = R K_w / (1 + K_w (alpha^c + alpha^r)) with K_w = 1/alpha^w, which is
    finite at 0 Hz (where F = 0: a free wheel simply follows a static step).

    Parameters
    ----------
    track : Track
        The track; alpha^r is its point receptance (Eqs. 9-10 at z = 0).
    wheel : Wheel
        The wheel.
    f : float or array_like
        Frequency in Hz (>= 0), scalar or 1-D.
    roughness : float or array_like, optional
        Complex amplitude R of the combined roughness, m (default 1 micrometre);
        a scalar, or one value per frequency.

    Returns
    -------
    numpy.ndarray of complex
        Contact force amplitude, N, positive pushing the rail down; shape of ``f``
        (a numpy scalar for a scalar ``f``).

    Notes
    -----
    At the blocked resonance of an undamped track (k_p + k_b = rho_l omega^2) the
    rail is held, alpha^r = 0, and F = R K_w / (1 + K_w / k_H). Where the bogie
    resonates on an undamped suspension the wheel is held, and F = R / (alpha^c +
    alpha^r). Both are the limits of the formula.

    Raises
    ------
    ValueError
        For bad input, or at a resonance of an undamped system where F is unbounded.
    """
    f, _, force = _interaction(track, wheel, f, roughness, "the interaction force")
    return _shaped(force, f.shape)


def transmitted_force(track: Track, wheel: Wheel, f, roughness=1e-6) -> np.ndarray:
    """Force into the infrastructure |F_b| caused by a roughness, Eqs. (17) and (12)-(13).

    |F_b| = T_F |F|: the interaction force of Eq. (17) passed through the track.

    Parameters
    ----------
    track, wheel, f, roughness
        As for :func:`interaction_force`.

    Returns
    -------
    numpy.ndarray of float
        N, shape of ``f`` (a numpy scalar for a scalar ``f``).
    """
    f, t, force = _interaction(track, wheel, f, roughness, "the transmitted force")
    _, bearing = _ratios(track, t)
    with np.errstate(all="ignore"):
        fb = np.abs(force * bearing)
    fb = check_finite_result("the transmitted force", fb, t.f,
                             "the arithmetic overflows at these inputs: the wheel or the track is far outside the "
                             "range of a real one")
    return _shaped(fb, f.shape)
