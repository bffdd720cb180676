"""The continuous track model of the paper, Eqs. (1)-(13).

Conventions
-----------
* Time dependence e^{i omega t}; ``f`` is in Hz at the API, omega = 2 pi f.
* Downward displacement and force are positive. A damped receptance therefore
  has a non-positive imaginary part.
* Per rail (half track). Rail: Euler beam; pad, mass and bearing continuous.
  The rail's own loss factor (``Rail.loss_factor``, default 0 as in the paper)
  multiplies E_r I_r by (1 + i eta_r).

Misprints in the paper, and what is implemented
-----------------------------------------------
* Sect. 2, after Eq. (8): "those with negative real parts are for the wave
  propagating in the positive direction ..., and those with negative real parts
  in the negative direction". The second "negative" should read "positive".
  For z > 0 the solution must decay or radiate away from the load, so the two
  roots with Re k < 0 are kept (Eq. 9). When the track is undamped one of them
  is purely imaginary; the radiation condition selects k = -i|k| (the wave
  e^{i(omega t - |k| z)} travels towards +z).
* Eq. (6) vs Eq. (10): integrating Eq. (3) across z = 0 gives the jump of shear
  force E I [X'''] = F; by symmetry X''' is odd, so E I X'''(0+) = +F/2.
  Eq. (10) is what this condition gives. The printed Eq. (6),
  ``-E I X'''(0) = F/2``, has the wrong sign: with it the static receptance
  would be negative (the rail would rise under a downward load). Eq. (10) is
  implemented.
* Sect. 3: "rho_r = 300 kg/m and 1000 kg/m" is the mass layer rho_l.

Output shapes
-------------
Every function takes ``f`` as a number or a 1-D array (and ``z`` likewise, where it
takes ``z``; a 0-d array counts as a number) and returns an array of shape
``f.shape + z.shape``: ``(len(f), len(z))`` for two arrays, ``(len(f),)`` or
``(len(z),)`` when the other is a number, and a numpy scalar (``numpy.complex128``
or ``numpy.float64``) when both are numbers. Element ``[i, j]`` is the value at
``f[i]`` and ``z[j]``, whatever the shapes.

Singular points
---------------
An undamped track (loss factors and viscous damping 0) has frequencies where the
model divides by zero. Where the quantity has a finite limit, that limit is
returned; where it is truly unbounded a ``ValueError`` says what happens there:

* the *blocked* resonance of the mass layer, k_p + k_b = rho_l omega^2: the
  sleeper/slab resonates between the pad and the bearing, the foundation under the
  rail is infinitely stiff (k_f unbounded), the rail is held still (X_r = 0, and the
  interaction force is finite), the total forces are finite (F_pad = F,
  F_b = -k_b F / k_p), while the mass layer's own response collapses into a spike
  under the load (X_s unbounded at the load, integral -F/k_p);
* the two natural frequencies of the track as a two-mass system, where the rail
  moves as a whole (k_f = m_r omega^2, wavenumber 0): X_r and the total forces are
  unbounded;
* 0 Hz on a track without static support (k_p = 0 or k_b = 0): the static
  deflection is infinite.

Input range
-----------
Inputs so far out of range that the arithmetic would overflow are refused with a
ValueError naming the input, before anything is computed: any of |k_p|, |k_b|,
rho_l omega^2 and m_r omega^2 beyond 1e70 N/m^2 (``_RANGE_LIMIT``), e.g. a loss factor
of 1e300, rho_l = 1e300 kg/m, or a frequency above 9.2e32 Hz for rho_l = 300 kg/m
(5.0e32 Hz for 1000 kg/m; the model is meant for frequencies up to a few kHz).

The bounded ratios (:func:`force_ratios`, :func:`force_transmissibility`,
:func:`pad_force_transmissibility`) are the exception for the frequency: where only the
frequency is absurd they are computed divided through by omega^4, without overflow, and
return their high-frequency limits T_F -> |k_p k_b| / (m_r rho_l omega^4) and
|F_pad/F| -> |k_p| / (m_r omega^2) (|k_s| / (m_r omega^2), k_s = k_p k_b / (k_p + k_b),
for both without a mass layer), which reach 0 where they fall below the smallest
floating-point number (T_F beyond about 1e83 Hz for the paper's tracks). A layer with
viscous damping c is still refused where omega c exceeds 1e70 N/m^2 (1.6e65 Hz for
c = 1e4 N s/m^2).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from ._validation import as_frequencies, as_positions, check_finite_result, show
from .beams import beam_green, check_beam, decaying_pair as _decaying_pair
from .parameters import Layer, Track, _shaped

__all__ = [
    "foundation_stiffness",
    "wavenumbers",
    "rail_receptance",
    "mass_receptance",
    "force_transmissibility",
    "pad_force_transmissibility",
    "force_transmissibility_density",
    "force_ratios",
    "natural_frequency",
]

#: The largest stiffness-like term (|k_p|, |k_b|, rho_l omega^2, m_r omega^2 in N/m^2; for the
#: wheel M omega^2, k_H in N/m) the model accepts. The formulas multiply up to four such terms,
#: so 1e70 keeps every product far below the overflow of double precision (about 1.8e308);
#: a real track is below about 1e12. The force ratios scale the inertias instead (_ratios).
_RANGE_LIMIT = 1e70


def _check_track(track) -> Track:
    if not isinstance(track, Track):
        raise ValueError(
            "track must be a railvib_lib.Track (e.g. paper_track('booted_sleeper', 'rail_pad')); "
            f"got track = {show(track)}."
        )
    return track


# --------------------------------------------------------------------------- input range
def _log_distance(value: float, ordinary: float) -> float:
    """How many decades ``value`` is from an ordinary value (0 for 0)."""
    return abs(math.log10(value / ordinary)) if value > 0 else 0.0


def _frequency_or(f: float, ordinary_f: float, other: str, value: float, ordinary: float) -> str:
    """Which of the frequency and another input is the absurd one, in words."""
    if _log_distance(f, ordinary_f) >= _log_distance(value, ordinary):
        return (f"the frequency f = {show(f)} Hz is out of range (the model is meant for frequencies up to "
                "a few kHz)")
    return f"{other} is out of range"


def _layer_culprit(layer: Layer, role: str, f: float, k: complex) -> str:
    if layer.stiffness_function is not None:
        return f"the {role}'s stiffness function gives {show(complex(k))} N/m^2 there, which is out of range"
    parts = {
        "stiffness": layer.stiffness,
        "loss_factor": layer.stiffness * layer.loss_factor,
        "viscous_damping": 2.0 * np.pi * f * layer.viscous_damping,
    }
    biggest = max(parts, key=parts.get)
    if biggest == "stiffness":
        return f"the {role} stiffness = {show(layer.stiffness)} N/m^2 is out of range"
    if biggest == "loss_factor":
        return (f"the {role}'s loss_factor = {show(layer.loss_factor)} is out of range (elastomers have loss "
                "factors of at most about 1.5)")
    return _frequency_or(f, 1e3, f"the {role}'s viscous_damping = {show(layer.viscous_damping)} N s/m^2",
                         layer.viscous_damping, 1e5)


def _check_range(result: str, f: np.ndarray, bound: float, terms, unit: str = "N/m^2") -> None:
    """Refuse inputs whose terms exceed _RANGE_LIMIT, naming the input that is out of range.

    ``bound`` is an upper bound of every term (the check is then one comparison in the usual
    case); ``terms()`` gives (description, values of shape f.shape, culprit(i) -> str).
    """
    if bound <= _RANGE_LIMIT:  # False for NaN
        return
    for description, values, culprit in terms():
        values = np.broadcast_to(values, f.shape)
        bad = ~(values <= _RANGE_LIMIT)  # also catches inf and NaN
        if bad.any():
            i = int(np.argmax(bad))
            raise ValueError(
                f"{result} cannot be computed at f = {show(f[i])} Hz: {description} = {float(values[i]):.3g} "
                f"{unit} is beyond the {_RANGE_LIMIT:.0e} {unit} this model can compute without overflowing; "
                f"{culprit(i)}."
            )


# --------------------------------------------------------------------------- the layers
class _Terms(NamedTuple):
    """The track's terms on a 1-D frequency grid (no validation of finiteness)."""

    f: np.ndarray  # Hz, 1-D
    w2: np.ndarray  # omega^2
    kp: np.ndarray  # pad dynamic stiffness, N/m^2
    kb: np.ndarray  # bearing dynamic stiffness, N/m^2
    num: np.ndarray  # k_b - rho_l omega^2
    d: np.ndarray  # D = k_p + k_b - rho_l omega^2, the denominator of Eqs. (4) and (11)
    kf: np.ndarray  # Eq. (4), with a finite placeholder where `blocked`
    blocked: np.ndarray  # D = 0 with k_p != 0: undamped blocked resonance, k_f infinite


def _terms(track: Track, f1: np.ndarray, result: str, inertia_limit: bool = True) -> _Terms:
    """The terms on the grid, after the range check.

    ``inertia_limit=False`` (for :func:`_ratios`, which scales the inertias) lets an inertia
    rho_l omega^2 or m_r omega^2 beyond _RANGE_LIMIT through where the frequency is the absurd
    input (as :func:`_frequency_or` decides); an absurd mass is refused as always.
    """
    with np.errstate(all="ignore"):
        w = 2.0 * np.pi * f1
        w2 = w * w
        kp = track.pad._on_grid(f1, check_overflow=False)  # an overflow fails the range check below
        kb = track.bearing._on_grid(f1, check_overflow=False)
        m_r = track.rail.mass_per_length
        w_max = float(w.max()) if w.size else 0.0
        w2_max = w_max * w_max
        bound = max(track.pad._largest(kp, w_max), track.bearing._largest(kb, w_max), max(track.mass, m_r) * w2_max)
        f_far = np.where(f1 > 0, np.abs(np.log10(f1 / 1e3)), 0.0)  # decades from 1 kHz

        def inertia(mass: float, ordinary: float) -> np.ndarray:
            if inertia_limit:
                return mass * w2
            return np.where(f_far >= _log_distance(mass, ordinary), 0.0, mass * w2)

        _check_range(result, f1, bound, lambda: (
            ("the pad's dynamic stiffness |k_p|", np.abs(kp),
             lambda i: _layer_culprit(track.pad, "pad", f1[i], kp[i])),
            ("the bearing's dynamic stiffness |k_b|", np.abs(kb),
             lambda i: _layer_culprit(track.bearing, "bearing", f1[i], kb[i])),
            ("the inertia of the mass layer rho_l omega^2", inertia(track.mass, 1e3),
             lambda i: _frequency_or(f1[i], 1e3, f"the mass per metre rho_l = {show(track.mass)} kg/m",
                                     track.mass, 1e3)),
            ("the inertia of the rail m_r omega^2", inertia(m_r, 60.0),
             lambda i: _frequency_or(f1[i], 1e3, f"the rail's mass per metre m_r = rho_r A_r = {m_r:.6g} kg/m",
                                     m_r, 60.0)),
        ))
        num = kb - track.mass * w2
        d = kp + num
        blocked = d == 0
        if blocked.any():
            blocked &= kp != 0
            kf = np.where(kp == 0, 0.0, kp * num / np.where(blocked, 1.0, d))
        else:
            kf = kp * num / d
    return _Terms(f1, w2, kp, kb, num, d, kf, blocked)


def _blocked_reason(track: Track, t: _Terms, i: int, consequence: str) -> str:
    return (
        f"the undamped mass layer is exactly at its blocked resonance, k_p + k_b = rho_l omega^2 = "
        f"{float(track.mass * t.w2[i]):.6g} N/m^2: the sleeper/slab resonates between the pad and the bearing, "
        f"and the foundation under the rail is infinitely stiff; {consequence}. Give the pad "
        "or the bearing a loss factor (e.g. loss_factor=0.25), or move the frequency slightly"
    )


def _refuse_blocked(name: str, track: Track, t: _Terms, consequence: str) -> None:
    if t.blocked.any():
        i = int(np.argmax(t.blocked))
        check_finite_result(name, np.where(t.blocked, np.nan, 0.0), t.f, _blocked_reason(track, t, i, consequence))


def _no_support(track: Track, t: _Terms, i: int) -> str | None:
    """At 0 Hz with k_p = 0 or k_b = 0: the reason, else None."""
    if t.f[i] != 0:
        return None
    missing = [name for name, k in (("pad stiffness k_p", t.kp[i]), ("bearing stiffness k_b", t.kb[i])) if k == 0]
    if not missing:
        return None
    return (
        f"the track has no static support, its {' and its '.join(missing)} {'is' if len(missing) == 1 else 'are'} "
        "0 N/m^2, so nothing carries a static load and the static deflection is infinite; give "
        f"{'it' if len(missing) == 1 else 'them'} a stiffness > 0, or use frequencies > 0"
    )


def _loose_mass(track: Track, t: _Terms, i: int) -> str | None:
    """k_p = 0 exactly at the undamped natural frequency of the mass layer on its bearing: 0/0."""
    if t.kp[i] != 0 or t.d[i] != 0:
        return None
    return (
        "the pad stiffness k_p is 0, so the mass layer is not connected to the rail, and this is exactly the "
        "natural frequency of the undamped mass layer on its bearing, sqrt(k_b/rho_l)/2pi: its response is "
        "undefined there (0/0); give the pad a stiffness > 0 or the bearing a loss factor, or move the frequency "
        "slightly"
    )


def _generic(track: Track, t: _Terms, i: int) -> str:
    r = track.rail
    return (
        "the arithmetic overflows or loses all precision at these inputs (f = "
        f"{show(t.f[i])} Hz, k_p = {show(complex(t.kp[i]))} N/m^2, k_b = {show(complex(t.kb[i]))} N/m^2, "
        f"rho_l = {show(track.mass)} "
        f"kg/m, E_r I_r = {r.bending_stiffness:.6g} N m^2, m_r = {r.mass_per_length:.6g} kg/m): one of them is far "
        "outside the range of a real track"
    )


def _two_mass_reason(track: Track, t: _Terms, i: int, what: str) -> str:
    return (
        f"the undamped track is exactly at one of its two natural frequencies as a two-mass system (the rail "
        f"mass m_r on the pad, the mass layer rho_l on the bearing), where the foundation stiffness k_f = "
        f"{show(t.kf[i].real)} N/m^2 equals the rail's inertia m_r omega^2: the rail moves up and down as a whole, "
        f"with no bending (wavenumber 0), and {what} unbounded. Give the pad or the bearing a loss factor "
        "(e.g. loss_factor=0.25), or move the frequency slightly"
    )


def _check_result(name: str, values: np.ndarray, track: Track, t: _Terms, reasons) -> np.ndarray:
    """Raise with the first reason that applies at the first frequency where ``values`` is not finite.

    ``reasons`` is a sequence of functions i -> str or None, tried in order; the generic
    overflow message is the fallback.
    """
    finite = np.isfinite(values)
    if finite.all():
        return values
    i = int(np.argwhere(~finite)[0][0])
    for reason in reasons:
        text = reason(i)
        if text:
            break
    else:
        text = _generic(track, t, i)
    return check_finite_result(name, values, t.f, text)


_NO_Z = object()


def _grid(f, z=_NO_Z):
    """Validated f (and z) with their 1-D versions."""
    f = as_frequencies(f)
    if z is _NO_Z:
        return f, np.atleast_1d(f)
    z = as_positions(z)
    return f, np.atleast_1d(f), z, np.atleast_1d(z)


# --------------------------------------------------------------------------- Eq. (4)
def foundation_stiffness(track: Track, f) -> np.ndarray:
    """Dynamic stiffness k_f of the foundation under the rail, Eq. (4).

    k_f = k_p (k_b - rho_l omega^2) / (k_p + k_b - rho_l omega^2): the pad in
    series with the mass layer on its bearing.

    Parameters
    ----------
    track : Track
        The layered track.
    f : float or array_like
        Frequency in Hz (>= 0), scalar or 1-D.

    Returns
    -------
    numpy.ndarray of complex
        k_f in N/m^2 (per metre of rail), shape of ``f`` (a numpy scalar for a scalar ``f``).

    Raises
    ------
    ValueError
        For bad input, or at the exact blocked-mass resonance of an undamped track,
        k_p + k_b = rho_l omega^2, where k_f is unbounded.
    """
    _check_track(track)
    f, f1 = _grid(f)
    t = _terms(track, f1, "the foundation stiffness k_f")
    _refuse_blocked("the foundation stiffness k_f", track, t,
                    "k_f is unbounded there (the rail itself is held still, X_r = 0)")
    kf = _check_result("the foundation stiffness k_f", t.kf, track, t, ())
    return _shaped(kf, f.shape)


def _wavenumbers(track: Track, f1: np.ndarray, t: _Terms):
    """k1, k2 on the grid t (may contain inf/NaN at undamped singular points)."""
    with np.errstate(all="ignore"):
        lam = (track.rail.mass_per_length * t.w2 - t.kf) / track.rail.complex_bending_stiffness  # k^4, Eq. (8)
        return _decaying_pair(lam)


def wavenumbers(track: Track, f):
    """The two wavenumbers kept in Eq. (9): the roots of Eq. (8) with Re k <= 0.

    Eq. (8): k^4 = (rho_r A_r omega^2 - k_f) / (E_r I_r). Its four roots are
    +-sqrt(p) and +-i sqrt(p) with p^2 = k^4. The two with negative real part
    describe waves decaying away from the load towards +z.

    Parameters
    ----------
    track : Track
        The layered track.
    f : float or array_like
        Frequency in Hz (>= 0), scalar or 1-D.

    Returns
    -------
    k1, k2 : numpy.ndarray of complex
        Wavenumbers in 1/m, shape of ``f`` (numpy scalars for a scalar ``f``).
        ``k1**2 = -k2**2``; ``Re k1 < 0`` and ``Re k2 <= 0``.

    Raises
    ------
    ValueError
        For bad input, or at the blocked-mass resonance of an undamped track, where
        k_f and so the wavenumbers are unbounded.

    Notes
    -----
    The paper's sentence after Eq. (8) says "negative" twice; the roots with
    positive real part belong to the negative direction. For an undamped track
    above the cut-on frequency one root is purely imaginary. It is chosen by the
    radiation condition, k2 = -i|k2| (outgoing wave e^{i(omega t - |k2| z)}),
    which is also the limit of the damped root as the loss factor tends to 0:
    the result is continuous in the damping.
    """
    _check_track(track)
    f, f1 = _grid(f)
    t = _terms(track, f1, "the wavenumber")
    _refuse_blocked("the wavenumber", track, t,
                    "k_f is unbounded there, and so are the wavenumbers of Eq. (8): the rail bends over a vanishing "
                    "length")
    k1, k2 = _wavenumbers(track, f1, t)
    _check_result("the wavenumber", k1 + k2, track, t, ())
    return _shaped(k1, f.shape), _shaped(k2, f.shape)


# --------------------------------------------------------------------------- Eqs. (9)-(11)
def _rail(track: Track, t: _Terms, z1: np.ndarray, beam: str = "euler"):
    """X_r/F on the grid (len(f), len(z)), 0 at the blocked resonance; and q = m_r omega^2 - k_f."""
    # Eqs. (9)-(10) with F = 1 (k^4 = q / E I, q = m_r omega^2 - k_f): they satisfy dX/dz(0) = 0 and
    # E I d3X/dz3(0+) = +F/2. With beam="timoshenko", the same load on a Timoshenko rail.
    with np.errstate(all="ignore"):
        q = track.rail.mass_per_length * t.w2 - t.kf
        x = beam_green(track.rail, t.w2, np.where(t.blocked, -1.0, q), np.abs(z1), beam)
        # blocked resonance: k_f -> infinity holds the rail, X_r -> 0 (as |D|^(3/4) for Euler)
        x = np.where(t.blocked[:, None], 0.0, x)
    return x, q


def _rail_reasons(track: Track, t: _Terms, q: np.ndarray, what: str):
    """The causes of a non-finite rail response, in the order they are tried."""
    return (
        lambda i: _no_support(track, t, i),
        lambda i: _loose_mass(track, t, i),
        lambda i: _two_mass_reason(track, t, i, what) if q[i] == 0 else None,
    )


def rail_receptance(track: Track, f, z=0.0, beam: str = "euler") -> np.ndarray:
    """Rail receptance X_r(z)/F for a harmonic point load at z = 0, Eqs. (9)-(10).

    Parameters
    ----------
    track : Track
        The layered track.
    f : float or array_like
        Frequency in Hz (>= 0), scalar or 1-D. 0 Hz gives the static answer.
    z : float or array_like, optional
        Distance from the load along the rail, m, scalar or 1-D. The response is
        symmetric in z.
    beam : {"euler", "timoshenko"}, optional
        The paper's Euler rail (default), or a Timoshenko rail (beyond the paper:
        shear deformation and rotary inertia; see notebook 06).

    Returns
    -------
    numpy.ndarray of complex
        Receptance in m/N (displacement per unit force, downward positive), of
        shape ``f.shape + z.shape``: ``(len(f), len(z))`` for two arrays, the shape
        of the array one for an array and a number, a numpy scalar for two numbers.
        For a damped track ``Im <= 0``.

    Raises
    ------
    ValueError
        For bad input; at 0 Hz on a track without static support (k_p or k_b = 0);
        at a natural frequency of an undamped track, where X_r is unbounded.

    Notes
    -----
    Uses Eq. (10) for C1, C2, which satisfies E I X'''(0+) = +F/2, the shear
    jump across the load; the sign in the printed Eq. (6) is a misprint. At the
    blocked resonance of an undamped track (k_p + k_b = rho_l omega^2, k_f
    unbounded) the rail is held still and X_r = 0, its limit.
    """
    _check_track(track)
    check_beam(beam)
    f, f1, z, z1 = _grid(f, z)
    t = _terms(track, f1, "the rail receptance")
    x, q = _rail(track, t, z1, beam)
    _check_result("the rail receptance", x, track, t, _rail_reasons(track, t, q, "X_r is"))
    return _shaped(x, f.shape + z.shape)


_SPIKE = (
    "the rail is held still (X_r = 0), but the load goes into the mass layer over a vanishing length under it: "
    "X_s is unbounded at the load (its integral along the rail stays -F/k_p), and away from the load it has no "
    "limit (with damping it vanishes, while just below this frequency an undamped track carries an ever shorter "
    "wave of growing amplitude)"
)


def _mass(track: Track, t: _Terms, z1: np.ndarray, name: str) -> np.ndarray:
    _refuse_blocked(name, track, t, _SPIKE)
    x, q = _rail(track, t, z1)
    with np.errstate(all="ignore"):
        xs = (t.kp / t.d)[:, None] * x
    return _check_result(name, xs, track, t, _rail_reasons(track, t, q, "X_r and X_s are"))


def mass_receptance(track: Track, f, z=0.0) -> np.ndarray:
    """Receptance of the sleeper/slab layer X_s(z)/F, Eq. (11).

    X_s = k_p / (k_p + k_b - rho_l omega^2) X_r.

    Parameters
    ----------
    track : Track
        The layered track.
    f : float or array_like
        Frequency in Hz (>= 0), scalar or 1-D.
    z : float or array_like, optional
        Distance from the load along the rail, m, scalar or 1-D.

    Returns
    -------
    numpy.ndarray of complex
        m/N, shape ``f.shape + z.shape`` as for :func:`rail_receptance`.

    Raises
    ------
    ValueError
        For bad input; where X_r is unbounded (see :func:`rail_receptance`); at the
        blocked resonance of an undamped track, where X_s collapses into a spike
        under the load (unbounded at the load, no limit elsewhere).
    """
    _check_track(track)
    f, f1, z, z1 = _grid(f, z)
    t = _terms(track, f1, "the mass-layer receptance")
    return _shaped(_mass(track, t, z1, "the mass-layer receptance"), f.shape + z.shape)


# --------------------------------------------------------------------------- Eqs. (12)-(13)
def _ratios(track: Track, t: _Terms):
    m_r, rho = track.rail.mass_per_length, track.mass
    with np.errstate(all="ignore"):
        delta = t.kp * t.num - m_r * t.w2 * t.d
        pad = t.kp * t.num / delta
        bearing = t.kp * t.kb / delta
        # Where an inertia exceeds _RANGE_LIMIT (only if _terms was told to let it through) the
        # products above may overflow: there Delta and the numerators are divided by omega^4,
        # with a = k_p / omega^2 and b = k_b / omega^2 (each divided twice by omega, so neither
        # omega^2 nor omega^4 is formed). No mass layer: then F_pad = F_b = F h / (h - m_r),
        # h = k_s / omega^2 with k_s = k_p k_b / (k_p + k_b), which stays finite as h -> 0.
        high = ~(max(rho, m_r) * t.w2 <= _RANGE_LIMIT)
        if high.any():
            w = 2.0 * np.pi * t.f[high]
            a, b = t.kp[high] / w / w, t.kb[high] / w / w
            if rho > 0:
                scaled = a * (b - rho) - m_r * (a + b - rho)
                pad[high], bearing[high] = a * (b - rho) / scaled, a * b / scaled
            else:
                ks = t.kp[high] * t.kb[high] / (t.kp[high] + t.kb[high])
                h = ks / w / w
                scaled = h - m_r
                pad[high] = bearing[high] = h / scaled
            delta[high] = scaled
    reasons = (
        lambda i: _no_support(track, t, i),
        lambda i: _loose_mass(track, t, i),
        lambda i: _two_mass_reason(track, t, i, "the total forces are") if delta[i] == 0 else None,
    )
    _check_result("the transmitted force", bearing, track, t, reasons)
    _check_result("the pad force", pad, track, t, reasons)
    return pad, bearing


def force_ratios(track: Track, f):
    """Complex force ratios F_pad/F and F_b/F, the closed form of Eq. (12).

    Integrating Eq. (3) over z gives (k_f - m_r omega^2) integral X_r dz = F, so
    Eq. (12) becomes

        F_b / F   = k_p k_b / Delta,
        F_pad / F = k_p (k_b - rho_l omega^2) / Delta,
        Delta     = k_p (k_b - rho_l omega^2) - m_r omega^2 (k_p + k_b - rho_l omega^2).

    E_r I_r has dropped out: the *total* forces are those of a two-degree-of-
    freedom system per metre (rail mass m_r on k_p, mass rho_l on k_b).

    Parameters
    ----------
    track : Track
        The layered track.
    f : float or array_like
        Frequency in Hz (>= 0), scalar or 1-D.

    Returns
    -------
    pad, bearing : numpy.ndarray of complex
        Dimensionless ratios, shape of ``f`` (numpy scalars for a scalar ``f``).
        At the blocked resonance of an undamped track they are 1 and -k_b/k_p. At any
        frequency, however large, their value: above about 1e32 Hz (where rho_l omega^2
        or m_r omega^2 exceeds 1e70 N/m^2) it is computed divided through by omega^4,
        and is the high-frequency limit, -k_p / (m_r omega^2) and
        k_p k_b / (m_r rho_l omega^4), or 0 where that is below the smallest float.

    Raises
    ------
    ValueError
        For bad input; at 0 Hz without static support; at the two natural
        frequencies of an undamped track (Delta = 0), where they are unbounded; for a
        stiffness, loss factor, viscous damping or mass far out of range (see the
        module's notes on the input range).
    """
    _check_track(track)
    f, f1 = _grid(f)
    pad, bearing = _ratios(track, _terms(track, f1, "the force ratios", inertia_limit=False))
    return _shaped(pad, f.shape), _shaped(bearing, f.shape)


def force_transmissibility(track: Track, f) -> np.ndarray:
    """Force transmissibility to the infrastructure T_F = |F_b|/F, Eqs. (12)-(13).

    Parameters
    ----------
    track : Track
        The layered track.
    f : float or array_like
        Frequency in Hz (>= 0), scalar or 1-D.

    Returns
    -------
    numpy.ndarray of float
        Dimensionless, shape of ``f`` (a numpy scalar for a scalar ``f``). 1 at 0 Hz
        for any track with static support. At an absurdly high frequency its limit
        |k_p k_b| / (m_r rho_l omega^4), without overflow (e.g. 9.3e-153 at 1e40 Hz for
        the booted sleeper), and 0 where that is below the smallest float.

    Raises
    ------
    ValueError
        As :func:`force_ratios`.

    Notes
    -----
    Eq. (12) is integrated in closed form (see :func:`force_ratios`); the result
    does not depend on the rail's bending stiffness.
    """
    return np.abs(force_ratios(track, f)[1])


def pad_force_transmissibility(track: Track, f) -> np.ndarray:
    """Force transmissibility to the rail support (pad), |F_pad|/F (Fig. 2).

    F_pad = integral of k_p (X_r - X_s) dz = integral of k_f X_r dz.

    Parameters
    ----------
    track : Track
        The layered track.
    f : float or array_like
        Frequency in Hz (>= 0), scalar or 1-D.

    Returns
    -------
    numpy.ndarray of float
        Dimensionless, shape of ``f`` (a numpy scalar for a scalar ``f``). At an absurdly
        high frequency its limit |k_p| / (m_r omega^2), without overflow.

    Raises
    ------
    ValueError
        As :func:`force_ratios`.
    """
    return np.abs(force_ratios(track, f)[0])


def force_transmissibility_density(track: Track, f, z) -> np.ndarray:
    """Local force transmitted to the infrastructure per metre, |k_b X_s(z)|/F (Fig. 3).

    Parameters
    ----------
    track : Track
        The layered track.
    f : float or array_like
        Frequency in Hz (>= 0), scalar or 1-D.
    z : float or array_like
        Distance from the load along the rail, m, scalar or 1-D.

    Returns
    -------
    numpy.ndarray of float
        In 1/m (force per metre of track per unit applied force); shape
        ``f.shape + z.shape`` as for :func:`rail_receptance`. Unlike the total, this
        local value depends on E_r I_r, which sets how far the load spreads along
        the rail.

    Raises
    ------
    ValueError
        As :func:`mass_receptance`.
    """
    _check_track(track)
    f, f1, z, z1 = _grid(f, z)
    name = "the transmitted force density"
    t = _terms(track, f1, name)
    xs = _mass(track, t, z1, name)
    with np.errstate(all="ignore"):
        dens = np.abs(t.kb[:, None] * xs)
    dens = _check_result(name, dens, track, t, ())
    return _shaped(dens, f.shape + z.shape)


def natural_frequency(track: Track) -> float:
    """Mass-spring natural frequency of the sleeper/slab on its bearing, Hz.

    f_n = sqrt(k_b / rho_l) / (2 pi), with the real static k_b: the paper's
    46 Hz (booted sleeper) and 19.5 Hz (floating slab).

    Parameters
    ----------
    track : Track
        The layered track; its ``mass`` must be > 0.

    Returns
    -------
    float
        Hz.
    """
    _check_track(track)
    if track.mass <= 0:
        raise ValueError(
            "the natural frequency sqrt(k_b/rho_l)/2pi needs a mass layer; "
            f"got mass = {show(track.mass)} kg/m."
        )
    return math.sqrt(track.bearing.stiffness / track.mass) / (2.0 * math.pi)
