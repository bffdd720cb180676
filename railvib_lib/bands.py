"""Beyond the paper (2): one-third-octave bands, a standard roughness and insertion loss.

* :func:`third_octave_bands`: base-10 one-third-octave bands (IEC 61260-1).
* :data:`ISO3095_ROUGHNESS_LIMIT`: the ISO 3095:2013 limit spectrum of rail
  roughness, dB re 1 um, in one-third-octave bands of wavelength.
* :func:`roughness_band_levels`: that spectrum seen at a train speed v, in
  frequency bands (f = v / lambda).
* :func:`band_force_levels`: the force into the structure (or the wheel/rail
  force) per band, dB re 1 N.
* :func:`insertion_loss`: per band, 10 log10 of the band-integrated |F_b/R|^2
  of a reference track over that of the track: a dB spectrum against a
  reference track, the usual way to state what a measure gains. Positive =
  better isolation.

Within each band the roughness is taken as white (constant spectral density
in frequency), so a band level of the roughness and the band average of the
squared transfer function |F_b/R|^2 give the band level of the force.
"""

from __future__ import annotations

import numpy as np

from ._validation import check_positive
from .parameters import Track
from .track import force_ratios
from .wheel import Wheel, interaction_force

__all__ = [
    "third_octave_bands",
    "NOMINAL_THIRD_OCTAVE_CENTRES",
    "ISO3095_ROUGHNESS_LIMIT",
    "roughness_band_levels",
    "band_force_levels",
    "insertion_loss",
    "transfer_function",
]

_MANTISSAS = (1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0)
#: Nominal one-third-octave centre frequencies (IEC 61260-1, Annex E), 1 Hz to 20 kHz.
NOMINAL_THIRD_OCTAVE_CENTRES = np.array([round(m * 10**d, 4) for d in range(0, 5) for m in _MANTISSAS])[:44]

#: ISO 3095:2013 limit spectrum of rail roughness: (wavelength in m, level in dB re 1 um),
#: one-third-octave bands of wavelength from 40 cm down to 0.315 cm.
ISO3095_ROUGHNESS_LIMIT = (
    np.array([40, 31.5, 25, 20, 16, 12.5, 10, 8, 6.3, 5, 4,
              3.15, 2.5, 2, 1.6, 1.25, 1, 0.8, 0.63, 0.5, 0.4, 0.315]) / 100.0,
    np.array([17.1, 15.0, 13.0, 11.0, 9.0, 7.0, 4.9, 2.9, 0.9, -1.1, -3.2,
              -5.0, -5.6, -6.2, -6.8, -7.4, -8.0, -8.6, -9.2, -9.8, -10.4, -11.0]),
)


def third_octave_bands(f_low: float, f_high: float):
    """Base-10 one-third-octave bands whose nominal centres lie in [f_low, f_high].

    The exact mid-band frequencies are f_m = 1000 * 10^(n/10) Hz (IEC 61260-1,
    base 10), the band edges f_m * 10^(-1/20) and f_m * 10^(+1/20).

    Parameters
    ----------
    f_low, f_high : float
        Range of the nominal centre frequencies, Hz (1 Hz to 20 kHz).

    Returns
    -------
    centres : numpy.ndarray
        Nominal centre frequencies (10, 12.5, 16, 20, ...), Hz: the labels.
    lower, upper : numpy.ndarray
        Exact band edges, Hz.
    """
    f_low = check_positive("f_low", f_low, "Hz")
    f_high = check_positive("f_high", f_high, "Hz")
    if f_high < f_low:
        raise ValueError(f"f_high must not be below f_low; got f_low = {f_low!r} Hz, f_high = {f_high!r} Hz.")
    n = np.arange(-30, 14)  # 1 Hz ... 20 kHz
    exact = 1000.0 * 10.0 ** (n / 10.0)
    nominal = NOMINAL_THIRD_OCTAVE_CENTRES
    keep = (nominal >= f_low * (1 - 1e-9)) & (nominal <= f_high * (1 + 1e-9))
    if not np.any(keep):
        raise ValueError(f"no one-third-octave band has its centre between {f_low!r} and {f_high!r} Hz.")
    return nominal[keep].copy(), exact[keep] * 10 ** (-1 / 20), exact[keep] * 10 ** (1 / 20)


def _check_bands(bands):
    try:
        centres, lower, upper = (np.asarray(b, dtype=float) for b in bands)
    except (TypeError, ValueError):
        raise ValueError("bands must be the triple (centres, lower, upper) of third_octave_bands; "
                         f"got bands = {bands!r}.") from None
    if not (centres.shape == lower.shape == upper.shape) or centres.ndim != 1 or np.any(upper <= lower) or np.any(lower <= 0):
        raise ValueError("bands must be (centres, lower, upper) arrays of one shape with 0 < lower < upper.")
    return centres, lower, upper


def roughness_band_levels(bands, speed: float, spectrum=ISO3095_ROUGHNESS_LIMIT, extrapolate: bool = False):
    """Roughness band levels in frequency bands at a train speed, dB re 1 um.

    A roughness of wavelength lambda passed at speed v excites f = v / lambda,
    so a one-third-octave band of wavelength becomes a one-third-octave band of
    frequency. The level at the band centre f_c is interpolated linearly in
    log(lambda) at lambda = v / f_c between the spectrum's points.

    Parameters
    ----------
    bands : tuple
        (centres, lower, upper) from :func:`third_octave_bands`.
    speed : float
        Train speed v, m/s.
    spectrum : tuple, optional
        (wavelength in m, level in dB re 1 um); default the ISO 3095 limit.
    extrapolate : bool, optional
        Outside the spectrum's wavelength range the result is NaN unless this
        is True; then the first (or last) two points' slope in dB per decade of
        wavelength is continued. Say so wherever extrapolated values are used.

    Returns
    -------
    numpy.ndarray
        dB re 1 um per band (NaN where not covered).
    """
    speed = check_positive("speed", speed, "m/s")
    centres, _, _ = _check_bands(bands)
    lam, level = (np.asarray(a, dtype=float) for a in spectrum)
    order = np.argsort(lam)
    x, y = np.log10(lam[order]), level[order]
    xq = np.log10(speed / centres)
    out = np.interp(xq, x, y, left=np.nan, right=np.nan)
    if extrapolate:
        lo, hi = xq < x[0], xq > x[-1]
        out[lo] = y[0] + (xq[lo] - x[0]) * (y[1] - y[0]) / (x[1] - x[0])
        out[hi] = y[-1] + (xq[hi] - x[-1]) * (y[-1] - y[-2]) / (x[-1] - x[-2])
    return out


def transfer_function(track: Track, wheel: Wheel, f, quantity: str = "transmitted") -> np.ndarray:
    """Force per unit roughness, N/m: F_b/R into the structure, or F/R at the wheel/rail contact.

    Parameters
    ----------
    track, wheel
        The track and the wheel.
    f : array_like
        Frequencies, Hz.
    quantity : {"transmitted", "interaction"}
        F_b/R (Eqs. 17 and 12) or F/R (Eq. 17).
    """
    if quantity not in ("transmitted", "interaction"):
        raise ValueError(f"quantity must be 'transmitted' or 'interaction'; got quantity = {quantity!r}.")
    f = np.asarray(f, dtype=float)
    h = interaction_force(track, wheel, f.ravel(), roughness=1.0)
    if quantity == "transmitted":
        h = h * force_ratios(track, f.ravel())[1]
    return h.reshape(f.shape)


def _band_mean_square(track, wheel, bands, quantity, points):
    """Band average of |H|^2 over frequency (Gauss-Legendre in each band), (N/m)^2."""
    _, lower, upper = _check_bands(bands)
    nodes, weights = np.polynomial.legendre.leggauss(points)
    half = 0.5 * (upper - lower)[:, None]
    f = 0.5 * (upper + lower)[:, None] + half * nodes[None, :]
    h2 = np.abs(transfer_function(track, wheel, f, quantity)) ** 2
    return 0.5 * (h2 * weights[None, :]).sum(axis=1)  # mean over the band


def band_force_levels(track: Track, wheel: Wheel, bands, speed: float, spectrum=ISO3095_ROUGHNESS_LIMIT,
                      quantity: str = "transmitted", extrapolate: bool = False, points: int = 48):
    """Force level per band, dB re 1 N, for a roughness spectrum at a train speed.

    L_F = L_R + 10 log10(<|H|^2>_band / (1 N/um)^2): the roughness band level (dB re 1 um,
    :func:`roughness_band_levels`) plus the band average of the squared transfer function.

    Parameters
    ----------
    track, wheel
        The track and the wheel.
    bands : tuple
        (centres, lower, upper).
    speed : float
        Train speed, m/s.
    spectrum : tuple, optional
        Roughness spectrum in wavelength (m, dB re 1 um); default ISO 3095 limit.
    quantity : {"transmitted", "interaction"}
        Force into the structure (default) or wheel/rail force.
    extrapolate : bool, optional
        See :func:`roughness_band_levels`.
    points : int, optional
        Gauss-Legendre points per band.

    Returns
    -------
    numpy.ndarray
        dB re 1 N per band (NaN where the roughness is not covered).
    """
    rough = roughness_band_levels(bands, speed, spectrum, extrapolate)
    h2 = _band_mean_square(track, wheel, bands, quantity, points)
    return rough + 10 * np.log10(h2 * 1e-12)


def insertion_loss(track: Track, reference: Track, wheel: Wheel, bands, quantity: str = "transmitted",
                   points: int = 48) -> np.ndarray:
    """Insertion loss of ``track`` against ``reference`` per band, dB.

    IL = 10 log10( int_band |F_b/R|^2_reference df / int_band |F_b/R|^2_track df ):
    how much less force ``track`` passes into the structure than ``reference``
    with the same wheel and the same roughness (white within each band, so the
    roughness cancels). Positive means better isolation.

    Parameters
    ----------
    track, reference : Track
        The track assessed and the reference track.
    wheel : Wheel
        The wheel on both.
    bands : tuple
        (centres, lower, upper) from :func:`third_octave_bands`.
    quantity : {"transmitted", "interaction"}, optional
        Insertion loss of the force into the structure (default) or of the
        wheel/rail force.
    points : int, optional
        Gauss-Legendre points per band.

    Returns
    -------
    numpy.ndarray
        dB per band.
    """
    if not isinstance(points, int) or points < 2:
        raise ValueError(f"points must be a whole number >= 2; got points = {points!r}.")
    ref = _band_mean_square(reference, wheel, bands, quantity, points)
    trk = _band_mean_square(track, wheel, bands, quantity, points)
    return 10 * np.log10(ref / trk)

