"""The model's results the explorer shows: two-mass modes, a track's peaks, the rail-noise figure.

The pad peak is the *upper* natural frequency of a two-mass system per metre of rail: the rail
mass m_r on the pad k_p, over the sleeper or slab rho_l on the bearing k_b
(:func:`two_mass_natural_frequencies`). In that mode the sleeper moves against the rail
(X_s/X_r < 0, :func:`two_mass_modes`), so the pad is squeezed from both sides and the frequency
is above the single-mass sqrt(k_p/m_r)/2pi, which holds the sleeper still. The rail's bending
stiffness E_r I_r plays no part: it drops out of the total pad and bearing forces (Eq. 12).

The closed forms here are numpy, so they cost microseconds; the tests check them against the
derivation chain's two-mass step (:func:`railvib_lib.derivation.two_mass_frequencies`, sympy)
and against a numerical eigenvalue solve.

The rail's Young's modulus (2.1e11 Pa) and density (7850 kg/m^3) are not in the paper; they are
assumed (:data:`railvib_lib.CHN60`).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from ._validation import as_frequencies, check_count, real_array, show
from .bands import roughness_band_levels, third_octave_bands
from .decay import track_decay_rate
from .parameters import Track
from .track import _check_track, force_ratios, rail_receptance
from .wheel import PAPER_WHEEL, interaction_force

__all__ = ["frozen", "DEFAULT_FREQUENCIES", "DECAY_RAIL_LOSS_FACTOR", "NOISE_BANDS", "NOISE_SPEED",
           "two_mass_natural_frequencies", "two_mass_modes", "peak_frequency", "curves",
           "upper_mode_peak", "track_peaks", "with_rail_damping", "rail_noise_level",
           "rail_noise_power"]

def frozen(values) -> np.ndarray:
    """A read-only array that cannot be made writeable again (its memory is an immutable bytes
    object, so ``setflags(write=True)`` raises, on it and on its ``.base``): for presets."""
    values = np.ascontiguousarray(values, dtype=float)
    return np.frombuffer(values.tobytes(), dtype=float).reshape(values.shape)


#: The explorer's frequency grid: 2,000 points from 1 to 600 Hz (read-only).
DEFAULT_FREQUENCIES = frozen(np.linspace(1.0, 600.0, 2000))
#: The rail loss factor of the decay view and the rail-noise figure. The paper's rail has none,
#: and then only the pad damps the rail's waves; a real rail's own damping is about 0.02.
DECAY_RAIL_LOSS_FACTOR = 0.02
#: The rail-noise range: the one-third-octave bands 250-2,000 Hz (centres).
NOISE_BANDS = (250.0, 2000.0)
#: The train speed of the rail-noise figure's roughness (ISO 3095 limit), m/s: 80 km/h, as in
#: notebook 08.
NOISE_SPEED = 80 / 3.6


def two_mass_modes(track: Track) -> dict:
    """The undamped modes of the two-mass system behind Eq. (12): frequencies and shapes.

    Per metre of rail: M = diag(m_r, rho_l), K = [[k_p, -k_p], [-k_p, k_p + k_b]], with the
    layers' real static stiffnesses, so det(K - omega^2 M) = 0 gives

        omega^2 = a/2 -+ sqrt(a^2/4 - k_p k_b / (m_r rho_l)),  a = k_p/m_r + (k_p + k_b)/rho_l,

    the lower root written as (k_p k_b / (m_r rho_l)) / omega_upper^2 (no cancellation for a
    stiff pad). The rail's row of K omega^2 M gives the shape X_s/X_r = 1 - m_r omega^2 / k_p.

    Parameters
    ----------
    track : Track
        The layered track (its rail mass per length m_r = rho_r A_r, kg/m).

    Returns
    -------
    dict
        ``"lower"``, ``"upper"``: natural frequencies, Hz; ``"lower_shape"``,
        ``"upper_shape"``: X_s/X_r of each mode (-): > 0 in the lower mode (rail and
        sleeper move together), < 0 in the upper (the sleeper moves against the rail).
        All NaN if the mass layer has no mass.

    Raises
    ------
    ValueError
        If ``track`` is not a Track, or the frequencies overflow (stiffnesses and masses far
        outside any track's).
    """
    _check_track(track)
    kp, kb = float(track.pad.stiffness), float(track.bearing.stiffness)
    m_r, rho = float(track.rail.mass_per_length), float(track.mass)
    nan = float("nan")
    if not rho > 0 or not m_r > 0 or not kp > 0:
        return {"lower": nan, "upper": nan, "lower_shape": nan, "upper_shape": nan}
    with np.errstate(all="ignore"):  # numpy scalars: overflow gives inf, caught below
        a = np.float64(kp) / m_r + (np.float64(kp) + kb) / rho
        product = np.float64(kp) / m_r * (kb / rho)
        upper2 = a / 2 + np.sqrt(max(a * a / 4 - product, 0.0))
        lower2 = product / upper2
    if not (np.isfinite(upper2) and np.isfinite(lower2) and upper2 > 0):
        raise ValueError(
            "the two-mass frequencies are out of floating-point range for this track: "
            f"k_p = {show(kp)} N/m^2, k_b = {show(kb)} N/m^2, rho_l = {show(rho)} kg/m, "
            f"m_r = {show(m_r)} kg/m; use values nearer a real track's.")
    return {"lower": float(np.sqrt(lower2) / (2 * math.pi)),
            "upper": float(np.sqrt(upper2) / (2 * math.pi)),
            "lower_shape": float(1 - m_r * lower2 / kp), "upper_shape": float(1 - m_r * upper2 / kp)}


def two_mass_natural_frequencies(track: Track) -> tuple:
    """Undamped natural frequencies of the two-mass system behind Eq. (12), Hz.

    The rail mass m_r = rho_r A_r on the pad k_p, over the sleeper or slab rho_l
    on the bearing k_b, all per metre of rail, with the layers' real static
    stiffnesses. The rail's bending stiffness does not enter: it drops out of
    the total pad and bearing forces. (Closed form: :func:`two_mass_modes`.)

    Parameters
    ----------
    track : Track
        The layered track.

    Returns
    -------
    tuple of float
        (lower, upper), Hz. The upper one is the pad resonance, the pad-force
        peak (the sleeper moving against the rail; :func:`upper_mode_peak`);
        the lower one is near the T_F peak (rail and sleeper moving together
        on the bearing). NaN if the mass layer has no mass.
    """
    modes = two_mass_modes(track)
    return modes["lower"], modes["upper"]


def peak_frequency(f: np.ndarray, y: np.ndarray) -> float:
    """Frequency of the highest value of y, refined by a parabola through the three points around it (Hz)."""
    i = int(np.argmax(y))
    if 0 < i < len(y) - 1:
        y0, y1, y2 = y[i - 1], y[i], y[i + 1]
        denom = y0 - 2 * y1 + y2
        if denom < 0 and np.isclose(f[i + 1] - f[i], f[i] - f[i - 1]):
            shift = 0.5 * (y0 - y2) / denom
            return float(f[i] + shift * (f[i + 1] - f[i]))
    return float(f[i])


def curves(track: Track, f=None, wheel=PAPER_WHEEL) -> dict:
    """The explorer's four curves for one track.

    Parameters
    ----------
    track : Track
        The layered track.
    f : array_like, optional
        Frequencies in Hz; default :data:`DEFAULT_FREQUENCIES`.
    wheel : Wheel, optional
        The wheel of the right panel.

    Returns
    -------
    dict of str to numpy.ndarray
        ``"pad"`` |F_pad|/F and ``"infrastructure"`` T_F = |F_b|/F (Fig. 2, Eqs. 12-13);
        ``"wheel_rail"`` the wheel/rail force (Eq. 17) and ``"transmitted"`` the force
        into the infrastructure, N, for a 1 um roughness (Fig. 5).
    """
    f = DEFAULT_FREQUENCIES if f is None else as_frequencies(f)
    pad, bearing = force_ratios(track, f)
    force = np.abs(interaction_force(track, wheel, f))
    return {"pad": np.abs(pad), "infrastructure": np.abs(bearing), "wheel_rail": force,
            "transmitted": force * np.abs(bearing)}


def _highest_resonance(f, y, above=-math.inf) -> float:
    """The highest interior local maximum (a resonance, not the edge of the grid) above a
    frequency, Hz; NaN if there is none."""
    interior = np.flatnonzero((y[1:-1] > y[:-2]) & (y[1:-1] > y[2:])) + 1
    interior = interior[f[interior] > above]
    if not len(interior):
        return float("nan")
    i = interior[np.argmax(y[interior])]
    return peak_frequency(f[i - 1:i + 2], y[i - 1:i + 2])


def upper_mode_peak(f, pad, track: Track) -> float:
    """The peak of the pad-force transmissibility that belongs to the upper two-mass mode, Hz.

    The highest interior local maximum of ``pad`` = |F_pad/F| above the geometric mean
    sqrt(f_1 f_2) of the two undamped two-mass frequencies. The pad force peaks at both
    modes; for the paper's tracks the upper peak is the higher one, but not for soft pads:
    on the booted sleeper below about 7.2 MN/m^2 (where sqrt(k_p/m_r) comes close to
    sqrt(k_b/rho_l)) the lower mode's peak is the higher, and the highest value of
    |F_pad/F| is then the lower mode, not the pad resonance.

    Parameters
    ----------
    f : numpy.ndarray
        Frequencies, Hz (increasing).
    pad : numpy.ndarray
        |F_pad/F| on ``f``.
    track : Track
        The track (for its two-mass frequencies).

    Returns
    -------
    float
        Hz, refined by a parabola; NaN if |F_pad/F| has no peak above sqrt(f_1 f_2) on ``f``
        (a bearing much stiffer than the pad, where the pad's resonance is the lower mode,
        or an upper mode beyond the grid).
    """
    f, pad = as_frequencies(f), real_array("pad", pad, what="|F_pad/F| on the frequencies")
    if f.ndim != 1 or f.shape != pad.shape:
        raise ValueError(f"f and pad must be 1-D arrays of one length (|F_pad/F| at each frequency); "
                         f"got shapes {f.shape} and {pad.shape}.")
    lower, upper = two_mass_natural_frequencies(track)
    split = math.sqrt(lower * upper) if np.isfinite(lower) and np.isfinite(upper) else -math.inf
    return _highest_resonance(f, pad, split)


def track_peaks(track: Track, f=None, wheel=PAPER_WHEEL, *, curves_=None) -> dict:
    """The peaks and the one-line estimates the explorer shows, for any track, Hz.

    Parameters
    ----------
    track : Track
        The layered track.
    f : array_like, optional
        Frequencies in Hz; default :data:`DEFAULT_FREQUENCIES` (the explorer's grid).
    wheel : Wheel, optional
        The wheel for the wheel/rail resonance.
    curves_ : dict, optional
        The :func:`curves` of this track on ``f``, if already computed.

    Returns
    -------
    dict
        ``"pad"``: the pad-force peak of the upper mode, the pad resonance
        (:func:`upper_mode_peak`; NaN if there is none); ``"pad_highest"``: the
        frequency of the highest value of |F_pad/F| (the same peak on the paper's
        tracks; the lower mode for soft pads, on the booted sleeper below about
        7.2 MN/m^2); ``"infrastructure"``: highest peak of T_F; ``"wheel_rail"``:
        highest resonance peak of the wheel/rail force above 30 Hz (the coupled
        wheel-track resonance; NaN where it lies lower, as on the slab with pads of
        about 10 MN/m^2 and softer); ``"pad_estimate"``: sqrt(k_p/m_r)/2pi, the rail on
        the pad over a sleeper held still; ``"two_mass_estimate"`` and
        ``"two_mass_lower"``: the upper and lower undamped two-mass frequencies
        (:func:`two_mass_natural_frequencies`); ``"mass_spring_estimate"``:
        sqrt(k_b/rho_l)/2pi, the sleeper or slab alone on its bearing (NaN without a
        mass layer, rho_l = 0).
    """
    _check_track(track)
    f = DEFAULT_FREQUENCIES if f is None else as_frequencies(f)
    if f.ndim != 1 or f.size < 3:
        raise ValueError("f must be a 1-D grid of at least 3 frequencies in Hz (to find peaks on it); "
                         f"got {f.size} of shape {f.shape}.")
    c = curves(track, f, wheel) if curves_ is None else curves_
    above = f > 30.0
    lower, upper = two_mass_natural_frequencies(track)
    return {
        "pad": upper_mode_peak(f, c["pad"], track),
        "pad_highest": peak_frequency(f, c["pad"]),
        "infrastructure": peak_frequency(f, c["infrastructure"]),
        "wheel_rail": _highest_resonance(f[above], c["wheel_rail"][above]),
        "pad_estimate": math.sqrt(track.pad.stiffness / track.rail.mass_per_length) / (2 * math.pi),
        "two_mass_estimate": upper,
        "two_mass_lower": lower,
        "mass_spring_estimate": (math.sqrt(track.bearing.stiffness / track.mass) / (2 * math.pi)
                                 if track.mass > 0 else float("nan")),
    }


def with_rail_damping(track: Track, loss_factor: float = DECAY_RAIL_LOSS_FACTOR) -> Track:
    """The same track with the rail's loss factor set (for the decay rate and rail noise)."""
    _check_track(track)
    return dataclasses.replace(track, rail=dataclasses.replace(track.rail, loss_factor=loss_factor))


def _rail_vibration_over_decay(track, wheel, f):
    """|v_0/R|^2 / Delta at f: the rail's velocity at the wheel under the Eq. (17) force per unit
    roughness, squared, over the EN 15461 decay rate."""
    v0 = 2 * np.pi * f * rail_receptance(track, f) * interaction_force(track, wheel, f, roughness=1.0)
    return np.abs(v0) ** 2 / track_decay_rate(track, f)


def rail_noise_level(track: Track, wheel=PAPER_WHEEL, bands=NOISE_BANDS, speed: float = NOISE_SPEED,
                     points: int = 16) -> float:
    """The rail's sound power summed over one-third-octave bands, for the ISO 3095 roughness, dB.

    Per band b: L_b = 10 log10(mean over the band of |v_0/R|^2 / Delta) + L_R,b, with v_0 the
    rail's velocity at the wheel under the Eq. (17) contact force per unit roughness R, Delta
    the EN 15461 track decay rate (:func:`railvib_lib.track_decay_rate`) and L_R,b the ISO 3095
    limit roughness in that band at the train speed (:func:`railvib_lib.roughness_band_levels`);
    then the energy sum over the bands. The same figure as notebook 08's: the same radiation
    efficiency on both tracks, a long rail, the sleeper's and the wheel's sound left out. The
    reference is arbitrary: only differences mean anything.

    Parameters
    ----------
    track : Track
        The layered track (give the rail a loss factor: :func:`with_rail_damping`).
    wheel : Wheel, optional
        The wheel of Eq. (17).
    bands : (float, float), optional
        The first and last band centres, Hz; default 250-2,000 Hz.
    speed : float, optional
        Train speed, m/s; default 80 km/h.
    points : int, optional
        Log-spaced frequencies per band (trapezoid rule).

    Returns
    -------
    float
        dB (arbitrary reference).
    """
    points = check_count("points", points, minimum=2, maximum=10_000,
                         what="frequencies per band of the trapezoid rule")
    _, lower, upper = bands_ = third_octave_bands(*bands)
    fb = lower[:, None] * (upper / lower)[:, None] ** np.linspace(0.0, 1.0, points)[None, :]
    q = _rail_vibration_over_decay(track, wheel, fb.ravel()).reshape(fb.shape)
    mean = np.trapezoid(q, fb, axis=1) / (upper - lower)
    levels = 10 * np.log10(mean) + roughness_band_levels(bands_, speed)
    return float(10 * np.log10(np.sum(10 ** (levels / 10))))


def rail_noise_power(track: Track, wheel=PAPER_WHEEL, bands=NOISE_BANDS, points: int = 100) -> float:
    """Relative sound power radiated by the rail, for a roughness *white in frequency*.

    The integral over frequency of |v_0|^2 / Delta (as :func:`rail_noise_level`, but with a
    roughness of the same amplitude at every frequency: 1 m per Hz^0.5, a common scale that
    cancels in a change). A white roughness weights the high bands more than a real one does;
    notebook 08 and the explorer's readout use the ISO 3095 roughness
    (:func:`rail_noise_level`).

    Parameters
    ----------
    track : Track
        The layered track (give the rail a loss factor: :func:`with_rail_damping`).
    wheel : Wheel, optional
        The wheel of Eq. (17).
    bands : (float, float), optional
        The first and last band centres, Hz; the integral runs between their outer edges.
    points : int, optional
        Log-spaced frequencies of the trapezoid rule.

    Returns
    -------
    float
        m^2/s^2 per (dB/m), times Hz: a relative power.
    """
    points = check_count("points", points, minimum=2, maximum=1_000_000,
                         what="frequencies of the trapezoid rule")
    _, lower, upper = third_octave_bands(*bands)
    f = np.geomspace(lower[0], upper[-1], points)
    return float(np.trapezoid(_rail_vibration_over_decay(track, wheel, f), f))
