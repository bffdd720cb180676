"""Wheel/rail interaction under a roughness excitation, Eqs. (14)-(17).

The wheel stands still and the combined wheel and rail roughness r moves
between wheel and rail (Fig. 4): a relative displacement excitation. The
contact is a linearised Hertzian spring k_H.

Sign convention (Eq. 14): downward x_w and x_r are positive; r is positive for
an asperity and negative for a dip. The contact force F = k_H (x_w - x_r + r)
pushes the rail down and the wheel up, so X_r = alpha^r F and X_w = -alpha^w F,
where alpha^w and alpha^r are ordinary point receptances (displacement per unit
force acting in the same direction).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._validation import as_frequencies, check_finite_result, check_non_negative, check_positive
from .parameters import Track
from .track import _check_track, _rail_receptance, force_ratios

__all__ = [
    "Wheel",
    "PAPER_WHEEL",
    "wheel_dynamic_stiffness",
    "wheel_receptance",
    "contact_receptance",
    "interaction_force",
    "transmitted_force",
]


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
        raise ValueError(f"wheel must be a railvib_lib.Wheel (e.g. PAPER_WHEEL); got wheel = {wheel!r}.")
    return wheel


def _wheel_stiffness(wheel: Wheel, f: np.ndarray) -> np.ndarray:
    w = 2.0 * np.pi * f
    ks = np.asarray(wheel.suspension_stiffness + 1j * w * wheel.suspension_damping, dtype=complex)  # suspension
    kb = np.asarray(-wheel.bogie_mass * w**2, dtype=complex)  # the bogie, a free mass above it
    with np.errstate(divide="ignore", invalid="ignore"):
        # the suspension in series with the bogie: 1/K = 1/K_ps + 1/K_B (0 if either is absent)
        series = np.where(ks * kb == 0, 0.0, ks * kb / (ks + kb))
    return series - wheel.mass * w**2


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
        Frequency in Hz (>= 0); 0 Hz gives 0 (a free body).

    Returns
    -------
    numpy.ndarray of complex
        N/m, shape of ``f``.
    """
    _check_wheel(wheel)
    f = as_frequencies(f)
    return check_finite_result("the wheel dynamic stiffness", _wheel_stiffness(wheel, f), f)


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
        Frequency in Hz, > 0 (a free wheel has no static receptance).

    Returns
    -------
    numpy.ndarray of complex
        m/N, shape of ``f``.

    Raises
    ------
    ValueError
        At 0 Hz, where the wheel moves as a rigid body and alpha^w is unbounded.
    """
    _check_wheel(wheel)
    f = as_frequencies(f)
    if np.any(f == 0):
        raise ValueError(
            "the wheel receptance is unbounded at f = 0 Hz: a wheel (with its bogie) is free to move as a "
            "rigid body. Use frequencies > 0, or wheel_dynamic_stiffness, which is 0 there."
        )
    with np.errstate(divide="ignore"):
        alpha = 1.0 / _wheel_stiffness(wheel, f)
    return check_finite_result("the wheel receptance", alpha, f)


def contact_receptance(wheel: Wheel) -> float:
    """Receptance of the linearised contact spring, alpha^c = 1/k_H, m/N (Eq. 16)."""
    _check_wheel(wheel)
    return 1.0 / wheel.contact_stiffness


def _roughness(roughness, f: np.ndarray) -> np.ndarray:
    r = np.asarray(roughness)
    if not np.issubdtype(r.dtype, np.number):
        raise ValueError(f"roughness must be a number or an array of numbers in m; got roughness = {roughness!r}.")
    if r.ndim and r.shape != f.shape:
        raise ValueError(
            f"roughness must be a scalar or an array with one value per frequency (shape {f.shape}); "
            f"got an array of shape {r.shape}."
        )
    if not np.all(np.isfinite(r)):
        raise ValueError(f"roughness must be finite (in m); got roughness = {roughness!r}.")
    return r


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
        Contact force amplitude, N, positive pushing the rail down; shape of ``f``.
    """
    _check_track(track)
    _check_wheel(wheel)
    f = as_frequencies(f)
    r = _roughness(roughness, f)
    kw = _wheel_stiffness(wheel, f)
    with np.errstate(divide="ignore", invalid="ignore"):
        alpha_r = _rail_receptance(track, f, np.asarray(0.0))
        force = r * kw / (1.0 + kw * (1.0 / wheel.contact_stiffness + alpha_r))
    return check_finite_result("the interaction force", force, f)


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
        N, shape of ``f``.
    """
    force = interaction_force(track, wheel, f, roughness)
    return np.abs(force * force_ratios(track, f)[1])

