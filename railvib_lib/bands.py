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

from ._validation import as_frequencies, check_count, check_positive, real_array, show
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


def _read_only(values) -> np.ndarray:
    """A float array that cannot be changed, nor made writeable again: its memory is an
    immutable bytes object, so ``setflags(write=True)`` fails on it and on its ``.base``."""
    values = np.ascontiguousarray(values, dtype=float)
    return np.frombuffer(values.tobytes(), dtype=float).reshape(values.shape)


_MANTISSAS = (1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0)
#: Nominal one-third-octave centre frequencies (IEC 61260-1, Annex E), 1 Hz to 20 kHz, read-only.
NOMINAL_THIRD_OCTAVE_CENTRES = _read_only([round(m * 10**d, 4) for d in range(0, 5) for m in _MANTISSAS][:44])

#: ISO 3095:2013 limit spectrum of rail roughness: (wavelength in m, level in dB re 1 um),
#: one-third-octave bands of wavelength from 40 cm down to 0.315 cm. A tuple of two
#: read-only arrays: compute with them (``level + 20.0``), but they cannot be overwritten.
ISO3095_ROUGHNESS_LIMIT = (
    _read_only(np.array([40, 31.5, 25, 20, 16, 12.5, 10, 8, 6.3, 5, 4,
                         3.15, 2.5, 2, 1.6, 1.25, 1, 0.8, 0.63, 0.5, 0.4, 0.315]) / 100.0),
    _read_only([17.1, 15.0, 13.0, 11.0, 9.0, 7.0, 4.9, 2.9, 0.9, -1.1, -3.2,
                -5.0, -5.6, -6.2, -6.8, -7.4, -8.0, -8.6, -9.2, -9.8, -10.4, -11.0]),
)

#: Most Gauss-Legendre points per band (see ``points`` in :func:`band_force_levels`).
_MAX_POINTS = 1000
#: Frequencies evaluated at once by the band quadrature (bands are taken in blocks).
_BLOCK = 2**16
_QUANTITIES = {"transmitted": "force into the structure F_b/R", "interaction": "wheel/rail force F/R"}


def third_octave_bands(f_low: float, f_high: float):
    """Base-10 one-third-octave bands whose nominal centres lie in [f_low, f_high].

    The exact mid-band frequencies are f_m = 1000 * 10^(n/10) Hz (IEC 61260-1,
    base 10), the band edges f_m * 10^(-1/20) and f_m * 10^(+1/20).

    Parameters
    ----------
    f_low, f_high : float
        Range of the nominal centre frequencies, Hz (the bands run from 1 Hz to
        20 kHz). ``f_low == f_high`` gives the one band with that nominal centre,
        e.g. ``third_octave_bands(40, 40)``.

    Returns
    -------
    centres : numpy.ndarray
        Nominal centre frequencies (10, 12.5, 16, 20, ...), Hz: the labels.
    lower, upper : numpy.ndarray
        Exact band edges, Hz.

    Raises
    ------
    ValueError
        If f_low or f_high is not a finite number > 0 (inf, nan, None, True,
        text...), if f_high < f_low, or if no nominal centre lies in the range.
    """
    f_low = check_positive("f_low", f_low, "Hz")
    f_high = check_positive("f_high", f_high, "Hz")
    if f_high < f_low:
        raise ValueError(f"f_high must not be below f_low (in Hz); got f_low = {show(f_low)} Hz, "
                         f"f_high = {show(f_high)} Hz.")
    n = np.arange(-30, 14)  # 1 Hz ... 20 kHz
    exact = 1000.0 * 10.0 ** (n / 10.0)
    nominal = NOMINAL_THIRD_OCTAVE_CENTRES
    keep = (nominal >= f_low * (1 - 1e-9)) & (nominal <= f_high * (1 + 1e-9))
    if not np.any(keep):
        raise ValueError(f"no one-third-octave band has its nominal centre between f_low = {show(f_low)} Hz and "
                         f"f_high = {show(f_high)} Hz; the nominal centres run from 1 Hz to 20 kHz "
                         "(1, 1.25, 1.6, 2, 2.5, 3.15, 4, 5, 6.3, 8, 10, ... Hz).")
    return nominal[keep].copy(), exact[keep] * 10 ** (-1 / 20), exact[keep] * 10 ** (1 / 20)


def _triple_or_pair(name, value, count, what):
    """``value`` unpacked into ``count`` items, or a ValueError naming ``name``."""
    if value is None or isinstance(value, (str, bytes, bool, np.bool_)):
        parts = None
    else:
        try:
            parts = tuple(value)
        except TypeError:
            parts = None
    if parts is None or len(parts) != count:
        raise ValueError(f"{name} must be {what}; got {name} = {show(value)}.")
    return parts


def _check_bands(bands):
    """(centres, lower, upper) as 1-D float arrays, checked: finite, > 0, lower < upper, centre inside."""
    what = ("the triple (centres, lower, upper) of band centres and band edges in Hz, "
            "as returned by third_octave_bands")
    parts = _triple_or_pair("bands", bands, 3, what)
    names = ("bands[0] (the band centres)", "bands[1] (the lower band edges)", "bands[2] (the upper band edges)")
    arrays = [np.atleast_1d(real_array(name, part, "Hz", "a number or a 1-D array of frequencies"))
              for name, part in zip(names, parts)]
    centres, lower, upper = arrays
    if not (centres.shape == lower.shape == upper.shape):
        raise ValueError(f"bands must be {what}: three arrays of one length; got {centres.size} centres, "
                         f"{lower.size} lower edges and {upper.size} upper edges.")
    if centres.size == 0:
        raise ValueError(f"bands must be {what}, with at least one band; got empty arrays.")
    for name, arr in zip(names, arrays):
        bad = np.flatnonzero(~np.isfinite(arr) | (arr <= 0.0))
        if bad.size:
            i = int(bad[0])
            raise ValueError(f"{name} must be finite and greater than zero (in Hz); got {show(arr[i])} Hz "
                             f"in band {i} (counting from 0).")
    bad = np.flatnonzero(lower >= upper)
    if bad.size:
        i = int(bad[0])
        raise ValueError(f"bands: each lower band edge must be below its upper edge; band {i} (counting from 0) "
                         f"has lower = {show(lower[i])} Hz and upper = {show(upper[i])} Hz.")
    bad = np.flatnonzero((centres < lower) | (centres > upper))
    if bad.size:
        i = int(bad[0])
        raise ValueError(f"bands: each band centre must lie between its band's edges; band {i} (counting from 0) "
                         f"has centre {show(centres[i])} Hz outside {show(lower[i])} to {show(upper[i])} Hz. "
                         "Are they in the order (centres, lower, upper)?")
    return centres, lower, upper


def _check_spectrum(spectrum):
    """log10(wavelength / 1 m) in increasing order and the levels in that order, checked."""
    what = ("the pair (wavelengths in m, levels in dB re 1 um) of two 1-D arrays of one length, "
            "like ISO3095_ROUGHNESS_LIMIT")
    lam, level = _triple_or_pair("spectrum", spectrum, 2, what)
    lam = real_array("spectrum[0] (the wavelengths)", lam, "m", "a 1-D array of wavelengths")
    level = real_array("spectrum[1] (the levels)", level, "dB re 1 um", "a 1-D array of levels")
    if lam.ndim != 1 or lam.size < 2:
        raise ValueError("spectrum[0] (the wavelengths) must be a 1-D array of at least two wavelengths in m "
                         f"(interpolation needs two points); got {show(lam)}.")
    if level.shape != lam.shape:
        raise ValueError(f"spectrum must have one level per wavelength; got {lam.size} wavelengths in spectrum[0] "
                         f"and {level.size} levels in spectrum[1].")
    bad = np.flatnonzero(~np.isfinite(lam) | (lam <= 0.0))
    if bad.size:
        raise ValueError("spectrum[0] (the wavelengths) must be finite and greater than zero (in m); "
                         f"got {show(lam[bad[0]])} m.")
    bad = np.flatnonzero(~np.isfinite(level))
    if bad.size:
        raise ValueError("spectrum[1] (the levels) must be finite numbers (in dB re 1 um); "
                         f"got {show(level[bad[0]])} dB at the wavelength {show(lam[bad[0]])} m.")
    order = np.argsort(lam)
    x = np.log10(lam[order])
    same = np.flatnonzero(np.diff(x) <= 0.0)
    if same.size:
        raise ValueError("spectrum[0] (the wavelengths) must all differ; got "
                         f"{show(lam[order][same[0]])} m and {show(lam[order][same[0] + 1])} m.")
    return x, level[order]


def _check_flag(name, value) -> bool:
    if not isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name} must be True or False; got {name} = {show(value)}.")
    return bool(value)


def _check_quantity(quantity) -> str:
    if not isinstance(quantity, str) or quantity not in _QUANTITIES:
        raise ValueError("quantity must be 'transmitted' (the force into the structure, F_b/R) or 'interaction' "
                         f"(the wheel/rail force, F/R); got quantity = {show(quantity)}.")
    return quantity


def _check_points(points) -> int:
    return check_count("points", points, minimum=1, maximum=_MAX_POINTS, what="Gauss-Legendre points per band")


def roughness_band_levels(bands, speed: float, spectrum=ISO3095_ROUGHNESS_LIMIT, extrapolate: bool = False):
    """Roughness band levels in frequency bands at a train speed, dB re 1 um.

    A roughness of wavelength lambda passed at speed v excites f = v / lambda,
    so a one-third-octave band of wavelength becomes a one-third-octave band of
    frequency. A band's level is the spectrum read at the band's (nominal)
    centre f_c only, at lambda = v / f_c, interpolated linearly in
    log10(lambda) between the spectrum's two neighbouring points (not averaged
    over the band's wavelengths, and not linear in lambda).

    Parameters
    ----------
    bands : tuple
        (centres, lower, upper) from :func:`third_octave_bands`, Hz; or made by
        hand: finite, > 0, lower < upper, each centre between its edges.
    speed : float
        Train speed v, m/s (finite, > 0).
    spectrum : tuple, optional
        (wavelength in m, level in dB re 1 um): two 1-D arrays of one length, at
        least two distinct finite wavelengths > 0 (any order) and finite levels;
        default the ISO 3095 limit.
    extrapolate : bool, optional
        Outside the spectrum's wavelength range the result is NaN unless this
        is True; then the first (or last) two points' slope in dB per decade of
        wavelength is continued. Say so wherever extrapolated values are used.

    Returns
    -------
    numpy.ndarray
        dB re 1 um per band (NaN where not covered).

    Raises
    ------
    ValueError
        For a bad ``bands``, ``speed``, ``spectrum`` or ``extrapolate``, and if a
        level comes out infinite (spectrum levels so large that the numbers
        overflow).
    """
    speed = check_positive("speed", speed, "m/s")
    centres, _, _ = _check_bands(bands)
    x, y = _check_spectrum(spectrum)
    extrapolate = _check_flag("extrapolate", extrapolate)
    with np.errstate(over="ignore", under="ignore", divide="ignore", invalid="ignore"):
        ratio = speed / centres  # lambda = v / f_c, m
        # log10(v / f_c); at absurd speeds or centres, where v / f_c over- or underflows,
        # as log10(v) - log10(f_c), which cannot
        ok = np.isfinite(ratio) & (ratio >= np.finfo(float).tiny)
        xq = np.where(ok, np.log10(ratio), np.log10(speed) - np.log10(centres))
        out = np.interp(xq, x, y, left=np.nan, right=np.nan)
        if extrapolate:
            lo, hi = xq < x[0], xq > x[-1]
            out[lo] = y[0] + (xq[lo] - x[0]) * (y[1] - y[0]) / (x[1] - x[0])
            out[hi] = y[-1] + (xq[hi] - x[-1]) * (y[-1] - y[-2]) / (x[-1] - x[-2])
    covered = np.ones(xq.shape, dtype=bool) if extrapolate else (xq >= x[0]) & (xq <= x[-1])
    bad = np.flatnonzero(covered & ~np.isfinite(out))
    if bad.size:
        i = int(bad[0])
        raise ValueError(f"spectrum gives a roughness level that is not finite in the {show(centres[i])} Hz band: "
                         f"its levels (from {show(y.min())} to {show(y.max())} dB re 1 um) are too large for the "
                         "numbers to interpolate; give the levels in dB re 1 um (the ISO 3095 limit runs from "
                         "-11 to +17.1 dB).")
    return out


def _frequencies_any_shape(f):
    """``f`` checked as frequencies (as_frequencies) but of any shape: (flat 1-D array, shape)."""
    if not isinstance(f, np.ma.MaskedArray):
        try:
            shape = np.shape(f)
        except Exception:  # ragged lists: as_frequencies says what is wrong
            shape = ()
        if len(shape) > 1:
            return as_frequencies(np.asarray(f).reshape(-1)), shape
    freq = as_frequencies(f)
    return freq.reshape(-1), freq.shape


def transfer_function(track: Track, wheel: Wheel, f, quantity: str = "transmitted") -> np.ndarray:
    """Force per unit roughness, N/m: F_b/R into the structure, or F/R at the wheel/rail contact.

    Parameters
    ----------
    track, wheel
        The track and the wheel.
    f : array_like
        Frequencies, Hz (finite, >= 0), of any shape.
    quantity : {"transmitted", "interaction"}
        F_b/R (Eqs. 17 and 12) or F/R (Eq. 17).

    Returns
    -------
    numpy.ndarray of complex
        N/m, shape of ``f``.

    Raises
    ------
    ValueError
        For a bad ``quantity`` or ``f`` (text, None, True, complex, masked, NaN,
        inf, negative), and where the result is not finite.
    """
    quantity = _check_quantity(quantity)
    flat, shape = _frequencies_any_shape(f)
    # absurd frequencies (e.g. 1e100 Hz) overflow inside the track and wheel models: no
    # RuntimeWarning for the user, the models' own checks raise a ValueError instead
    with np.errstate(over="ignore", under="ignore", divide="ignore", invalid="ignore"):
        h = interaction_force(track, wheel, flat, roughness=1.0)
        if quantity == "transmitted":
            h = h * force_ratios(track, flat)[1]
    if not np.all(np.isfinite(h)):
        i = int(np.flatnonzero(~np.isfinite(h))[0])
        raise ValueError(f"the {_QUANTITIES[quantity]} is not finite at f = {show(flat[i])} Hz: the numbers "
                         "overflow for these track and wheel parameters at this frequency.")
    return h.reshape(shape)


def _band_mean_square_db(track, wheel, lower, upper, quantity, points, which="the track"):
    """10 log10 of the band average of |H|^2 / (1 N/m)^2 (Gauss-Legendre in each band), dB re 1 (N/m)^2.

    <|H|^2>_band = (1 / (f_u - f_l)) int |H|^2 df = (1/2) sum_j w_j |H(f_j)|^2 with the
    Gauss-Legendre nodes mapped to f_j = (f_l + f_u)/2 + (f_u - f_l)/2 x_j. Each band is
    scaled by its largest |H| before squaring, so a level is found even where |H|^2 itself
    would underflow or overflow; the bands are taken in blocks of at most ``_BLOCK``
    frequencies, so memory does not grow with bands x points.
    """
    nodes, weights = np.polynomial.legendre.leggauss(points)
    level = np.empty(lower.shape)
    step = max(1, _BLOCK // points)
    for start in range(0, lower.size, step):
        lo, hi = lower[start:start + step, None], upper[start:start + step, None]
        half = 0.5 * (hi - lo)
        f = np.clip((0.5 * lo + 0.5 * hi) + half * nodes[None, :], lo, hi)  # 0.5 lo + 0.5 hi: no overflow
        h = np.abs(transfer_function(track, wheel, f, quantity))
        scale = h.max(axis=1)
        zero = np.flatnonzero(scale == 0.0)
        if zero.size:
            i = int(zero[0])
            raise ValueError(
                f"bands: the {_QUANTITIES[quantity]} of {which} underflows to zero in band {start + i} "
                f"(counting from 0), {show(lo[i, 0])} to {show(hi[i, 0])} Hz: it is below 1e-308 N per m of "
                "roughness, which happens only far outside the frequencies the model is meant for; use band "
                "edges like those of third_octave_bands (1 Hz to 20 kHz).")
        mean = 0.5 * ((h / scale[:, None]) ** 2 * weights[None, :]).sum(axis=1)  # in (0, 1]
        level[start:start + step] = 10.0 * np.log10(mean) + 20.0 * np.log10(scale)
    return level


def band_force_levels(track: Track, wheel: Wheel, bands, speed: float, spectrum=ISO3095_ROUGHNESS_LIMIT,
                      quantity: str = "transmitted", extrapolate: bool = False, points: int = 48):
    """Force level per band, dB re 1 N, for a roughness spectrum at a train speed.

    L_F = L_R + 10 log10(<|H|^2>_band / (1 N/um)^2): the roughness band level (dB re 1 um,
    :func:`roughness_band_levels`) plus the band average of the squared transfer function
    H = F_b/R (Eqs. 17 and 12) or F/R (Eq. 17), the roughness being white within each band.

    Parameters
    ----------
    track, wheel
        The track and the wheel.
    bands : tuple
        (centres, lower, upper), Hz, from :func:`third_octave_bands` or made by
        hand (finite, > 0, lower < upper, each centre between its edges).
    speed : float
        Train speed, m/s.
    spectrum : tuple, optional
        Roughness spectrum in wavelength (m, dB re 1 um); default ISO 3095 limit.
    quantity : {"transmitted", "interaction"}
        Force into the structure (default) or wheel/rail force.
    extrapolate : bool, optional
        See :func:`roughness_band_levels`.
    points : int, optional
        Gauss-Legendre points per band, a whole number from 1 to 1000 (default
        48, which has converged to about 1e-6 dB for damped tracks). 1 is the
        midpoint rule: |H|^2 at the arithmetic middle (f_l + f_u)/2 of the band.
        At most 1000 because numpy builds the nodes from a points x points
        matrix (8 points^2 bytes, time growing as points^3: 1000 points take
        about half a second, 10^6 would need 8 TB); a smooth band average never
        needs that many. Memory does not grow with bands x points: the bands
        are evaluated in blocks of at most 65 536 frequencies.

    Returns
    -------
    numpy.ndarray
        dB re 1 N per band (NaN where the roughness is not covered).

    Raises
    ------
    ValueError
        For a bad argument (see :func:`roughness_band_levels` for ``bands``,
        ``speed``, ``spectrum`` and ``extrapolate``), and where a band's force
        underflows to zero or overflows (band edges far outside 1 Hz to 20 kHz).
    """
    quantity = _check_quantity(quantity)
    points = _check_points(points)
    rough = roughness_band_levels(bands, speed, spectrum, extrapolate)
    _, lower, upper = _check_bands(bands)
    h2 = _band_mean_square_db(track, wheel, lower, upper, quantity, points)
    with np.errstate(over="ignore", invalid="ignore"):
        out = rough + (h2 - 120.0)  # 10 log10(<|H|^2> x 1e-12): H in N/um
    bad = np.flatnonzero(~np.isnan(rough) & ~np.isfinite(out))
    if bad.size:
        raise ValueError(f"spectrum: the force level in band {int(bad[0])} (counting from 0) is not finite: the "
                         "roughness levels are too large for the numbers; give them in dB re 1 um.")
    return out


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
        (centres, lower, upper), Hz, from :func:`third_octave_bands` or made by
        hand (finite, > 0, lower < upper, each centre between its edges).
    quantity : {"transmitted", "interaction"}, optional
        Insertion loss of the force into the structure (default) or of the
        wheel/rail force.
    points : int, optional
        Gauss-Legendre points per band, a whole number from 1 to 1000; see
        :func:`band_force_levels`.

    Returns
    -------
    numpy.ndarray
        dB per band.

    Raises
    ------
    ValueError
        For a bad argument, and where a band's force underflows to zero (band
        edges far outside 1 Hz to 20 kHz).
    """
    quantity = _check_quantity(quantity)
    points = _check_points(points)
    _, lower, upper = _check_bands(bands)
    ref = _band_mean_square_db(reference, wheel, lower, upper, quantity, points, "the reference")
    trk = _band_mean_square_db(track, wheel, lower, upper, quantity, points, "the track")
    return ref - trk
