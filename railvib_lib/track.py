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
"""

from __future__ import annotations

import math

import numpy as np

from ._validation import as_frequencies, as_positions, check_finite_result
from .beams import beam_green, check_beam, decaying_pair as _decaying_pair
from .parameters import Track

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


def _check_track(track) -> Track:
    if not isinstance(track, Track):
        raise ValueError(
            "track must be a railvib_lib.Track (e.g. paper_track('booted_sleeper', 'rail_pad')); "
            f"got track = {track!r}."
        )
    return track


def _layers(track: Track, f: np.ndarray):
    """omega^2, k_p, k_b and D = k_p + k_b - rho_l omega^2 (the denominator of Eqs. 4 and 11)."""
    w2 = (2.0 * np.pi * f) ** 2
    kp = track.pad.dynamic_stiffness(f)
    kb = track.bearing.dynamic_stiffness(f)
    return w2, kp, kb, kp + kb - track.mass * w2


def _foundation(track: Track, f: np.ndarray) -> np.ndarray:
    w2, kp, kb, d = _layers(track, f)
    with np.errstate(divide="ignore", invalid="ignore"):
        return kp * (kb - track.mass * w2) / d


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
        k_f in N/m^2 (per metre of rail), shape of ``f``.

    Raises
    ------
    ValueError
        For bad input, or at the exact blocked-mass resonance of an undamped track
        (where k_f is infinite).
    """
    _check_track(track)
    f = as_frequencies(f)
    return check_finite_result("the foundation stiffness k_f", _foundation(track, f), f)


def _wavenumbers(track: Track, f: np.ndarray):
    """k1, k2 without validation (may contain inf/NaN at undamped singular points)."""
    ei = track.rail.complex_bending_stiffness
    w2 = (2.0 * np.pi * f) ** 2
    with np.errstate(divide="ignore", invalid="ignore"):
        lam = (track.rail.mass_per_length * w2 - _foundation(track, f)) / ei  # k^4, Eq. (8)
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
        Wavenumbers in 1/m, shape of ``f``. ``k1**2 = -k2**2``; ``Re k1 < 0``
        and ``Re k2 <= 0``.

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
    f = as_frequencies(f)
    k1, k2 = _wavenumbers(track, f)
    check_finite_result("the wavenumber", k1, f)
    return k1, k2


def _rail_receptance(track: Track, f: np.ndarray, z: np.ndarray, beam: str = "euler") -> np.ndarray:
    # Eqs. (9)-(10) with F = 1 (k^4 = q / E I, q = m_r omega^2 - k_f): they satisfy dX/dz(0) = 0 and
    # E I d3X/dz3(0+) = +F/2. With beam="timoshenko", the same load on a Timoshenko rail.
    w2 = (2.0 * np.pi * f) ** 2
    with np.errstate(divide="ignore", invalid="ignore"):
        q = track.rail.mass_per_length * w2 - _foundation(track, f)
    return beam_green(track.rail, w2, q, np.abs(z), beam)


def rail_receptance(track: Track, f, z=0.0, beam: str = "euler") -> np.ndarray:
    """Rail receptance X_r(z)/F for a harmonic point load at z = 0, Eqs. (9)-(10).

    Parameters
    ----------
    track : Track
        The layered track.
    f : float or array_like
        Frequency in Hz (>= 0), scalar or 1-D. 0 Hz gives the static answer.
    z : float or array_like, optional
        Distance from the load along the rail, m. The response is symmetric in z.
    beam : {"euler", "timoshenko"}, optional
        The paper's Euler rail (default), or a Timoshenko rail (beyond the paper:
        shear deformation and rotary inertia; see notebook 06).

    Returns
    -------
    numpy.ndarray of complex
        Receptance in m/N (displacement per unit force, downward positive).
        Shape of ``f`` for a scalar ``z``; ``f.shape + z.shape`` (i.e.
        ``(len(f), len(z))``) for an array ``z``. For a damped track
        ``Im <= 0``.

    Notes
    -----
    Uses Eq. (10) for C1, C2, which satisfies E I X'''(0+) = +F/2, the shear
    jump across the load; the sign in the printed Eq. (6) is a misprint.
    """
    _check_track(track)
    check_beam(beam)
    f = as_frequencies(f)
    z = as_positions(z)
    return check_finite_result("the rail receptance", _rail_receptance(track, f, z, beam), f)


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
        Distance from the load along the rail, m.

    Returns
    -------
    numpy.ndarray of complex
        m/N, same shape rules as :func:`rail_receptance`.
    """
    _check_track(track)
    f = as_frequencies(f)
    z = as_positions(z)
    _, kp, _, d = _layers(track, f)
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.asarray(kp / d)
        ratio = ratio[..., None] if z.ndim else ratio
        xs = ratio * _rail_receptance(track, f, z)
    return check_finite_result("the mass-layer receptance", xs, f)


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
        Dimensionless ratios, shape of ``f``.
    """
    _check_track(track)
    f = as_frequencies(f)
    w2, kp, kb, d = _layers(track, f)
    m_r = track.rail.mass_per_length
    delta = kp * (kb - track.mass * w2) - m_r * w2 * d
    with np.errstate(divide="ignore", invalid="ignore"):
        pad = kp * (kb - track.mass * w2) / delta
        bearing = kp * kb / delta
    check_finite_result("the transmitted force", bearing, f)
    return check_finite_result("the pad force", pad, f), bearing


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
        Dimensionless, shape of ``f``. 1 at 0 Hz for any track.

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
        Dimensionless, shape of ``f``.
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
        Distance from the load along the rail, m.

    Returns
    -------
    numpy.ndarray of float
        In 1/m (force per metre of track per unit applied force); shape rules of
        :func:`rail_receptance`. Unlike the total, this local value depends on
        E_r I_r, which sets how far the load spreads along the rail.
    """
    f = as_frequencies(f)
    z = as_positions(z)
    xs = mass_receptance(track, f, z)
    kb = track.bearing.dynamic_stiffness(f)
    kb = np.asarray(kb)
    return np.abs((kb[..., None] if z.ndim else kb) * xs)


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
            f"got mass = {track.mass!r} kg/m."
        )
    return math.sqrt(track.bearing.stiffness / track.mass) / (2.0 * math.pi)
