"""Beyond the paper (3): the track decay rate (EN 15461) and the rail's radiated sound.

A softer fastener decouples the rail from the sleeper or slab, so bending
waves travel further along the rail and the rail radiates more rolling noise.
The measured quantity is the track decay rate (TDR, dB/m) of

    EN 15461:2008+A1:2010, *Railway applications - Noise emission -
    Characterisation of the dynamic properties of track sections for pass by
    noise measurements*.

* :data:`EN15461_POSITIONS`: the standard's 29 measurement positions, in
  sleeper spans from the excitation point (mid-span on a discrete track).
* :func:`track_decay_rate`: the TDR per frequency, by the standard's sum over
  the positions (``method="en15461"``) or from the wavenumber of the least
  decaying wave (``method="wavenumber"``).
* :func:`band_decay_rate`: the TDR in one-third-octave bands, as the standard
  reports it.
* :func:`rail_sound_power_change`: how much more (or less) sound the rail
  radiates on one track than on a reference track, with the same wheel and
  roughness, from |v(0)|^2 / TDR.

The EN sum and the wave's own decay rate are *not* the same number on a rail
with a near field: see the Notes of :func:`track_decay_rate`.
"""

from __future__ import annotations

import math

import numpy as np

from ._validation import (
    as_frequencies,
    check_count,
    check_finite_result,
    check_positive,
    real_array,
    show,
)
from .bands import _check_bands
from .discrete import DiscreteTrack, discrete_rail_receptance
from .parameters import Track
from .track import rail_receptance, wavenumbers
from .wheel import Wheel, contact_receptance, interaction_force, wheel_dynamic_stiffness

__all__ = [
    "EN15461_POSITIONS",
    "track_decay_rate",
    "band_decay_rate",
    "rail_sound_power_change",
]

#: 10 log10(e) = 4.3429... dB: the "4.343" of EN 15461.
_DB_E = 10.0 / math.log(10.0)
#: Default sleeper span for a continuous track, m (the paper gives none).
DEFAULT_SPACING = 0.6
_METHODS = ("en15461", "wavenumber")
_QUANTITIES = {"receptance": 0, "mobility": 2, "accelerance": 4}  # band weight omega^n of |X|^2
_MAX_POINTS = 1000


def _read_only(values) -> np.ndarray:
    """A float array that cannot be changed, nor made writeable again: its memory is an
    immutable bytes object, so ``setflags(write=True)`` fails on it and on its ``.base``."""
    values = np.ascontiguousarray(values, dtype=float)
    return np.frombuffer(values.tobytes(), dtype=float).reshape(values.shape)


#: Frequencies x positions evaluated at once by the decay rate's EN sum (memory, not speed:
#: about 90 B each in the transfer responses' intermediates, so some 40 MB a block).
_BLOCK_VALUES = 2**19

#: The 29 measurement positions of EN 15461, in sleeper spans from the excitation
#: point: every quarter span up to 2.5 spans, then 3, 3.5, 4, 5, 6, 7, 8, 10, 12,
#: 16, 20, 24, 30, 36, 42, 48, 54 and 66 spans. On a discrete track the excitation
#: is at mid-span, so the positions 0.5, 1.5, 2.5 and 3.5 are above sleepers and
#: the whole-span positions are at mid-span. Read-only.
EN15461_POSITIONS = _read_only(
    [0.0, 0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0, 2.25, 2.5,
     3.0, 3.5, 4.0, 5.0, 6.0, 7.0, 8.0, 10.0, 12.0, 16.0, 20.0, 24.0,
     30.0, 36.0, 42.0, 48.0, 54.0, 66.0]
)


# --------------------------------------------------------------------------------------------
# checks
# --------------------------------------------------------------------------------------------

def _kind(track, name: str = "track") -> str:
    if isinstance(track, Track):
        return "continuous"
    if isinstance(track, DiscreteTrack):
        return "discrete"
    raise ValueError(
        f"{name} must be a railvib_lib.Track (continuous, e.g. paper_track('booted_sleeper', 'rail_pad')) "
        f"or a railvib_lib.DiscreteTrack; got {name} = {track!r}."
    )


def _check_method(method) -> str:
    if not isinstance(method, str) or method not in _METHODS:
        raise ValueError(
            "method must be 'en15461' (the standard's sum over its measurement positions) or 'wavenumber' "
            f"(the decay of the least-decaying wave, continuous track only); got method = {show(method)}."
        )
    return method


def _check_beam(beam) -> str:
    if not isinstance(beam, str) or beam not in ("euler", "timoshenko"):
        raise ValueError(f"beam must be 'euler' or 'timoshenko'; got beam = {show(beam)}.")
    return beam


def _check_quantity(quantity) -> str:
    if not isinstance(quantity, str) or quantity not in _QUANTITIES:
        raise ValueError(
            "quantity must be 'receptance', 'mobility' or 'accelerance' (the response whose mean square is "
            f"averaged over each band); got quantity = {show(quantity)}."
        )
    return quantity


def _check_points(points) -> int:
    return check_count("points", points, minimum=2, maximum=_MAX_POINTS,
                       what="frequencies per band for the trapezoid rule")


def _check_positions(positions) -> np.ndarray:
    if positions is None:
        return np.asarray(EN15461_POSITIONS)
    p = real_array("positions", positions, "sleeper spans", "a 1-D array of distances from the excitation point")
    if p.ndim != 1 or p.size < 2:
        raise ValueError("positions must be a 1-D array of at least two distances from the excitation point, "
                         f"in sleeper spans (like EN15461_POSITIONS); got positions = {show(p)}.")
    if not np.all(np.isfinite(p)):
        raise ValueError(f"positions must be finite (in sleeper spans); got positions = {show(p)}.")
    if p[0] != 0.0:
        raise ValueError("positions must start at 0, the excitation point: the EN 15461 sum divides every "
                         f"response by the one there; got positions[0] = {show(p[0])}.")
    if np.any(np.diff(p) <= 0.0):
        i = int(np.flatnonzero(np.diff(p) <= 0.0)[0])
        raise ValueError("positions must increase strictly (in sleeper spans); got "
                         f"positions[{i}] = {show(p[i])} followed by positions[{i + 1}] = {show(p[i + 1])}.")
    return p


def _span(track, kind: str, spacing, name: str = "track") -> float:
    """The sleeper span: ``spacing`` (default 0.6 m) for a Track, the track's own for a DiscreteTrack."""
    if kind == "continuous":
        return DEFAULT_SPACING if spacing is None else check_positive("spacing", spacing, "m")
    if spacing is not None:
        s = check_positive("spacing", spacing, "m")
        if not math.isclose(s, track.spacing, rel_tol=1e-9, abs_tol=0.0):
            raise ValueError(
                f"spacing = {show(s)} m conflicts with the sleeper spacing of {name}, a DiscreteTrack "
                f"({show(track.spacing)} m): a discrete track's positions are measured in its own spans. "
                "Leave spacing out (or pass the track's own)."
            )
    return track.spacing


def _check_length(track: DiscreteTrack, positions: np.ndarray, name: str = "track") -> None:
    """The supported length must reach beyond the farthest position (load at mid-span, +x side)."""
    half = (track.n_sleepers - 1) // 2  # sleepers at -half..half spans; the load at +0.5 span
    need = int(math.ceil(positions[-1] + 0.5 - 1e-9))  # the sleeper at or beyond the farthest point
    need = max(need, 1)
    if half < need:
        raise ValueError(
            f"{name} (a DiscreteTrack) is too short for the decay-rate positions: with the load at mid-span, the "
            f"farthest position is {show(float(positions[-1]) + 0.5)} spans from the middle sleeper "
            f"({show(round((positions[-1] + 0.5) * track.spacing, 6))} m), but its last sleeper is at {half} spans "
            f"(n_sleepers = {track.n_sleepers}). Use n_sleepers >= {2 * need + 1}."
        )


# --------------------------------------------------------------------------------------------
# the computations
# --------------------------------------------------------------------------------------------

def _weights(p: np.ndarray) -> np.ndarray:
    """EN 15461 weights Delta x_n (in the units of p): half the distance between the neighbours,
    (x_1 - x_0)/2 for the first point and x_N - x_{N-1} for the last."""
    w = np.empty_like(p)
    w[0] = 0.5 * (p[1] - p[0])
    w[1:-1] = 0.5 * (p[2:] - p[:-2])
    w[-1] = p[-1] - p[-2]
    return w


def _transfer(track, kind: str, f1: np.ndarray, x: np.ndarray, span: float, beam: str) -> np.ndarray:
    """Transfer receptances X(x_n)/F, m/N, shape (len(f1), len(x)); x measured from the load."""
    if kind == "continuous":
        return rail_receptance(track, f1, x, beam=beam)
    return discrete_rail_receptance(track, f1, x=0.5 * span + x, load_at=0.5 * span, beam=beam)


def _point(track, kind: str, f1: np.ndarray, span: float, beam: str) -> np.ndarray:
    """Point receptance X(0)/F at the load, m/N (mid-span on a discrete track)."""
    return _transfer(track, kind, f1, np.zeros(1), span, beam)[:, 0]


def _wave_decay(track, kind: str, f1: np.ndarray, beam: str, name: str = "track") -> np.ndarray:
    if kind != "continuous":
        raise ValueError(
            f"method='wavenumber' needs a continuous Track for {name}: a rail on discrete sleepers has no single "
            "wavenumber (its waves are periodic Bloch waves). Use method='en15461'."
        )
    if beam != "euler":
        raise ValueError("method='wavenumber' is available for the Euler rail only (beam='euler'); "
                         f"got beam = {show(beam)}. Use method='en15461' for a Timoshenko rail.")
    k1, k2 = wavenumbers(track, f1)
    # -20 log10(e) Re k of the least-decaying wave (+ 0.0 turns -0.0 into 0.0)
    return 2.0 * _DB_E * np.minimum(-k1.real, -k2.real) + 0.0


def _en_sum(x2: np.ndarray, w: np.ndarray) -> np.ndarray:
    """sum_n |X(x_n)|^2 Delta x_n, with x2 = |X|^2 of shape (..., npos)."""
    return x2 @ w


# --------------------------------------------------------------------------------------------
# public functions
# --------------------------------------------------------------------------------------------

def track_decay_rate(track, f, spacing=None, method: str = "en15461", positions=None,
                     beam: str = "euler") -> np.ndarray:
    """Track decay rate (TDR) of the rail, dB/m, per frequency (EN 15461).

    Parameters
    ----------
    track : Track or DiscreteTrack
        A continuous track (the paper's model) or a rail on discrete sleepers.
        On a :class:`DiscreteTrack` the load is at mid-span, between the middle
        sleeper (x = 0) and the next one (x = spacing), as the standard asks.
    f : float or array_like
        Frequency in Hz, scalar or 1-D; >= 0 for a Track, > 0 for a DiscreteTrack.
    spacing : float, optional
        Sleeper span L, m, which turns the positions (in spans) into metres.
        For a Track it defaults to 0.6 m (to compare with a DiscreteTrack,
        e.g. its :func:`railvib_lib.smeared` track, pass the discrete track's
        spacing). A DiscreteTrack always uses its own ``spacing``; passing a
        different one raises a ValueError (it would silently be a different
        track).
    method : {"en15461", "wavenumber"}, optional
        ``"en15461"`` (default): the standard's sum over the measurement
        positions x_n = positions x L,

            TDR = 4.343 / sum_n ( |X(x_n)|^2 / |X(x_0)|^2 ) Delta x_n,

        with Delta x_n half the distance between the neighbouring positions,
        (x_1 - x_0)/2 for the first and x_N - x_(N-1) for the last (4.343 =
        10 log10 e). ``"wavenumber"``: -20 log10(e) Re k of the least-decaying
        of the two waves kept in Eq. (9) (continuous Euler track only).
    positions : array_like, optional
        Measurement positions in sleeper spans from the load, starting at 0 and
        increasing; default :data:`EN15461_POSITIONS` (29 positions to 66 spans).
        Only used by ``"en15461"``.
    beam : {"euler", "timoshenko"}, optional
        The rail's beam theory for ``"en15461"`` (``"wavenumber"``: Euler only).

    Returns
    -------
    numpy.ndarray of float
        TDR in dB/m, shape of ``f`` (a numpy scalar for a scalar ``f``).

    Raises
    ------
    ValueError
        For a bad parameter (named in the message), ``method="wavenumber"`` on a
        DiscreteTrack, or a DiscreteTrack too short for the positions (it needs a
        sleeper beyond the farthest one: ``n_sleepers >= 135`` for the standard's
        66 spans).

    Notes
    -----
    *Where the formula comes from.* If the rail vibration decays as one wave,
    |X(x)|^2 = |X(0)|^2 e^{-2 a x}, its level falls by TDR = 20 log10(e) a =
    8.686 a dB/m, and int_0^inf e^{-2 a x} dx = 1/(2a), so TDR = 4.343 |X(0)|^2 /
    int_0^inf |X|^2 dx. The standard replaces the integral by the sum over its
    positions. Its range caps what it can measure: with no decay at all the sum
    is the sum of the weights, so the smallest TDR it can return, while no
    position responds more than the load point, is 4.343 / (that sum x L)
    (notebook 08 asks for its value in Exercise 08.1; not the same as the limit
    DR_min = 4.343 / x_max, x_max = 66 spans, that third-party readings of the
    standard give: there a band below 2 DR_min, or one whose response at the
    farthest position is less than 10 dB below the direct one, is rejected); below about 1 dB/m the 66-span
    window no longer holds the decay and the sum overestimates it (on the
    paper's four tracks with eta_r = 0.02, against the integral to infinity:
    by 2 to 17 % where the TDR is 0.37 to 0.71 dB/m, within 1 % above 1 dB/m).

    *Discrete track length.* The supported length must reach beyond the
    farthest position (the rail continues unsupported beyond the last
    sleeper, and that end reflects). ``n_sleepers = 135`` is the shortest
    that the 66 spans allow; where the decay over the window is small (a
    soft fastener, a short span) use more, e.g. the default 241.

    *The two methods differ, on the Euler rail by up to about a factor of
    two (more in the 66-span window, which adds its own overestimate where
    the decay is small).* The standard
    divides by the response at the load, and there the near-field wave (k_1,
    decaying within about 1/|k| of the load) is as large as the propagating
    one: for the Euler rail of Eqs. (9)-(10), C_2 = i C_1 exactly, so
    |X(0)|^2 = 2 |C_2|^2. Far from the load only the propagating wave is left,
    |X|^2 -> |C_2|^2 e^{-2 a_2 x}, and the continuum limit of the EN sum is
    TDR ~ 2 x 8.686 a_2 / (1 + 3 a_2 / |k|) (k_2 = -a_2 - i|k|) where
    a_2 << |k|, i.e. where a wave propagates: about twice ``"wavenumber"``.
    Where both waves decay at similar rates the two are closer. This factor is
    a property of the Euler rail (k_1 = -i k_2): on a Timoshenko rail
    (``beam="timoshenko"``) the near field at the load is smaller, |X(0)|^2
    over the far field extrapolated to the load falling from about 1.5 at
    500 Hz to 1.0 at 5 kHz (booted sleeper, rail pad, eta_r = 0.02), and the EN
    value approaches the wave's 8.686 a. That smaller near field *lowers* the
    EN value; the Timoshenko rail still reads higher at high frequency because
    its propagating wave decays faster at the same loss factor: a wave decays
    by a = eta omega / (2 c_g) per metre, and the Euler rail's c_g = 2 c_ph
    gives a = eta beta / 4 (the "8.686 beta eta / 4" of the free Euler rail
    only), while the Timoshenko rail's c_g tends to c_ph near the shear-wave
    limit, at a larger beta (about three times the Euler rail's decay at
    5 kHz for the CHN60 rail). A model TDR to be compared with a
    measured one is therefore computed with the EN sum from modelled transfer
    responses, not from a wavenumber. ``"en15461"`` is what a
    measurement gives, and |v(0)|^2 / TDR is then exactly proportional to the
    rail's int |v|^2 dx (see :func:`rail_sound_power_change`); ``"wavenumber"``
    is the propagating wave's own attenuation.

    The receptances come from :func:`railvib_lib.rail_receptance` (continuous,
    all positions at once) or :func:`railvib_lib.discrete_rail_receptance`
    (load at ``spacing / 2``, the positions measured from it towards +x); no
    Python loop over frequencies.

    References
    ----------
    EN 15461:2008+A1:2010, Railway applications - Noise emission -
    Characterisation of the dynamic properties of track sections for pass by
    noise measurements (the positions, and the formula above).

    Examples
    --------
    >>> import dataclasses, railvib_lib as rv
    >>> rail = dataclasses.replace(rv.CHN60, loss_factor=0.02)
    >>> track = dataclasses.replace(rv.paper_track("booted_sleeper", "rail_pad"), rail=rail)
    >>> tdr = rv.track_decay_rate(track, [250.0, 500.0, 1000.0])
    """
    kind = _kind(track)
    method = _check_method(method)
    beam = _check_beam(beam)
    f = as_frequencies(f)
    span = _span(track, kind, spacing)
    f1 = np.atleast_1d(f)
    if method == "wavenumber":
        tdr = _wave_decay(track, kind, f1, beam)
    else:
        p = _check_positions(positions)
        if kind == "discrete":
            _check_length(track, p)
        weights = _weights(p) * span
        tdr = np.empty(f1.shape)
        # in blocks of frequencies: the transfer responses at every position take about 2.6 kB a
        # frequency at the standard's 29 positions, so 10^7 frequencies at once would need 26 GB
        block = max(1, _BLOCK_VALUES // p.size)
        for start in range(0, f1.size, block):
            part = slice(start, start + block)
            x2 = np.abs(_transfer(track, kind, f1[part], p * span, span, beam)) ** 2
            with np.errstate(divide="ignore", invalid="ignore"):
                tdr[part] = _DB_E * x2[:, 0] / _en_sum(x2, weights)
    tdr = check_finite_result("the track decay rate", tdr, f1,
                              "the response at the load is zero or not finite there")
    return tdr.reshape(f.shape)[()]  # a numpy scalar for a scalar f, like the rest of the library


def _band_grid(lower: np.ndarray, upper: np.ndarray, points: int) -> np.ndarray:
    """``points`` log-spaced frequencies from each band's lower to its upper edge, shape (nb, points)."""
    t = np.linspace(0.0, 1.0, points)
    return lower[:, None] * (upper / lower)[:, None] ** t[None, :]


def _band_mean(values: np.ndarray, fb: np.ndarray) -> np.ndarray:
    """Trapezoid-rule mean over each band: values (nb, points, ...), fb (nb, points)."""
    df = np.diff(fb, axis=1)  # (nb, points - 1)
    mid = 0.5 * (values[:, 1:] + values[:, :-1])
    df = df.reshape(df.shape + (1,) * (values.ndim - 2))
    return (mid * df).sum(axis=1) / (fb[:, -1] - fb[:, 0]).reshape((-1,) + (1,) * (values.ndim - 2))


def band_decay_rate(track, bands, spacing=None, method: str = "en15461", points: int = 16,
                    positions=None, beam: str = "euler", quantity: str = "receptance") -> np.ndarray:
    """Track decay rate in frequency bands (one-third octaves), dB/m, as EN 15461 reports it.

    For each band the mean-square transfer response <|X(x_n)|^2> is averaged
    over the band (``points`` log-spaced frequencies from the lower to the upper
    band edge, trapezoid rule in f, divided by the bandwidth), and the EN 15461
    formula is applied to the band averages:

        TDR_band = 4.343 / sum_n ( <|X(x_n)|^2> / <|X(x_0)|^2> ) Delta x_n.

    Parameters
    ----------
    track : Track or DiscreteTrack
        As for :func:`track_decay_rate`.
    bands : tuple
        (centres, lower, upper) in Hz, as returned by
        :func:`railvib_lib.third_octave_bands`.
    spacing : float, optional
        Sleeper span, m; as for :func:`track_decay_rate` (Track: default 0.6 m).
    method : {"en15461", "wavenumber"}, optional
        ``"wavenumber"`` (continuous Euler track only) averages the wave decay
        rate TDR_w(f) with the weight of the point response,
        TDR_band = <|X(0)|^2> / <|X(0)|^2 / TDR_w>: what the band formula above
        gives for a single wave of decay TDR_w(f) at every frequency in the
        band, integrated to infinity. A plain mean of TDR_w would not be what a
        band measurement sees (the band sum is dominated by the frequencies that
        decay least).
    points : int, optional
        Frequencies per band, from 2 to 1000 (default 16). More are needed for
        sharp peaks (a discrete track's pinned-pinned resonance).
    positions : array_like, optional
        As for :func:`track_decay_rate` (default :data:`EN15461_POSITIONS`).
    beam : {"euler", "timoshenko"}, optional
        The rail's beam theory (``"en15461"`` only).
    quantity : {"receptance", "mobility", "accelerance"}, optional
        The response whose mean square is band-averaged: |X|^2, |omega X|^2 or
        |omega^2 X|^2 (the weight omega^0, omega^2, omega^4 across the band). A
        measurement averages what it records, usually accelerance; on the
        paper's tracks this lowers the band TDR by at most 5 % (the 250 Hz band
        with the rail pad), and changes it by 2 % or less from 500 Hz up.

    Returns
    -------
    numpy.ndarray of float
        TDR in dB/m, one value per band.

    Raises
    ------
    ValueError
        For a bad parameter (named in the message); see :func:`track_decay_rate`.

    Notes
    -----
    See :func:`track_decay_rate` for the formula, the standard's floor and why, on the Euler
    rail, ``"en15461"`` is about twice ``"wavenumber"`` where a wave propagates. All band frequencies are computed in one call (no Python
    loop over frequencies).

    References
    ----------
    EN 15461:2008+A1:2010 (band averages of the mean-square transfer function).
    """
    kind = _kind(track)
    method = _check_method(method)
    beam = _check_beam(beam)
    quantity = _check_quantity(quantity)
    points = _check_points(points)
    _, lower, upper = _check_bands(bands)
    span = _span(track, kind, spacing)
    fb = _band_grid(lower, upper, points)
    f1 = fb.ravel()
    weight = (2.0 * np.pi * fb) ** _QUANTITIES[quantity]  # (nb, points)
    if method == "wavenumber":
        tdr_w = _wave_decay(track, kind, f1, beam).reshape(fb.shape)
        x0 = weight * np.abs(_point(track, kind, f1, span, beam).reshape(fb.shape)) ** 2
        with np.errstate(divide="ignore", invalid="ignore"):
            tdr = _band_mean(x0, fb) / _band_mean(x0 / tdr_w, fb)
    else:
        p = _check_positions(positions)
        if kind == "discrete":
            _check_length(track, p)
        x2 = np.abs(_transfer(track, kind, f1, p * span, span, beam)) ** 2
        x2 = weight[..., None] * x2.reshape(fb.shape + (p.size,))
        mean = _band_mean(x2, fb)  # (nb, npos)
        with np.errstate(divide="ignore", invalid="ignore"):
            tdr = _DB_E * mean[:, 0] / _en_sum(mean, _weights(p) * span)
    return check_finite_result("the band track decay rate", tdr, fb[:, 0],
                               "the response at the load is zero or not finite in this band "
                               "(the frequency given is the band's lower edge)")


def _force(track, kind: str, wheel: Wheel, f1: np.ndarray, roughness, alpha: np.ndarray, beam: str):
    """Contact force F of Eq. (17) per frequency, N, given the point receptance ``alpha`` = X_r(0)/F."""
    if kind == "continuous" and beam == "euler":
        return interaction_force(track, wheel, f1, roughness)
    # Eq. (17), F = R K_w / (1 + K_w (alpha_c + alpha_r)), with the discrete (mid-span) or
    # Timoshenko point receptance: the same expression interaction_force evaluates.
    kw = wheel_dynamic_stiffness(wheel, f1)
    with np.errstate(divide="ignore", invalid="ignore"):
        force = roughness * kw / (1.0 + kw * (contact_receptance(wheel) + alpha))
    return check_finite_result("the interaction force", force, f1)


def _check_roughness(roughness, shape, banded: bool):
    if isinstance(roughness, (str, bytes, bool, np.bool_)) or roughness is None:
        raise ValueError(f"roughness must be a number (m), real or complex; got roughness = {show(roughness)}.")
    try:
        r = np.asarray(roughness)
    except Exception:  # ragged lists
        raise ValueError(f"roughness must be a number (m), or one per frequency; got roughness = {roughness!r}.") \
            from None
    if r.dtype.kind not in "iufc":
        raise ValueError(f"roughness must be a number (m), real or complex; got roughness = {roughness!r}.")
    if banded and r.ndim:
        raise ValueError("roughness must be one number with bands: it is taken as white within each band and "
                         f"cancels in the change; got an array of shape {r.shape}.")
    if r.ndim and r.shape != shape:
        raise ValueError(f"roughness must be a number or one value per frequency (shape {shape}); "
                         f"got an array of shape {r.shape}.")
    if not np.all(np.isfinite(r)) or np.any(r == 0):
        raise ValueError("roughness must be finite and not zero (in m): with no roughness there is no force and "
                         f"no sound, and the change is 0/0; got roughness = {show(r)}.")
    return r.astype(complex)


def rail_sound_power_change(track, reference, wheel, f=None, roughness=1e-6, *, bands=None,
                            method: str = "en15461", spacing=None, points: int = 16,
                            positions=None, beam: str = "euler") -> np.ndarray:
    """Change in the sound power radiated by the rail, ``track`` against ``reference``, dB.

    Per frequency,

        Delta L_W = 10 log10( (|omega X_r(0)/F * F|^2 / TDR)_track
                              / (|omega X_r(0)/F * F|^2 / TDR)_reference ),

    with F the wheel/rail contact force of Eq. (17) under the same roughness
    and the same wheel, X_r(0)/F the point receptance at the load (so
    omega X_r(0) F is the rail velocity v(0) at the contact) and TDR the track
    decay rate (:func:`track_decay_rate`). Positive means the rail on ``track``
    is louder.

    Parameters
    ----------
    track, reference : Track or DiscreteTrack
        The track assessed and the reference track (e.g. the super-elastic
        fastener against the rail pad on the same support). On a DiscreteTrack
        the wheel stands at mid-span.
    wheel : Wheel
        The wheel on both, e.g. :data:`railvib_lib.PAPER_WHEEL`.
    f : float or array_like, optional
        Frequencies in Hz (> 0), scalar or 1-D. Give either ``f`` or ``bands``.
    roughness : complex or array_like, optional
        Roughness amplitude R, m (default 1 um), a number or one per frequency;
        with ``bands`` one number. It must not be zero. F is proportional to R,
        so R cancels in the change: it is there so the call reads like
        :func:`railvib_lib.interaction_force`.
    bands : tuple, optional
        (centres, lower, upper) from :func:`railvib_lib.third_octave_bands`.
        Then the result is per band: 10 log10 of the band means of
        |v(0)|^2 / TDR(f) (``points`` log-spaced frequencies per band, trapezoid
        rule), i.e. of the band-integrated rail vibration with a roughness that
        is white within each band.
    method : {"en15461", "wavenumber"}, optional
        The decay rate used for both tracks (default ``"en15461"``).
    spacing : float, optional
        Sleeper span for a continuous track, m (default 0.6 m); see
        :func:`track_decay_rate`.
    points : int, optional
        Frequencies per band with ``bands`` (2 to 1000, default 16).
    positions : array_like, optional
        The decay-rate positions for ``"en15461"``, in sleeper spans (default
        :data:`EN15461_POSITIONS`). A long, fine grid (e.g. every 0.05 span to
        2000 spans on a continuous track) gives the whole rail's
        int_0^inf |v|^2 dx instead of the standard's 66-span window.
    beam : {"euler", "timoshenko"}, optional
        The rail's beam theory for both tracks.

    Returns
    -------
    numpy.ndarray of float
        dB, shape of ``f`` (a numpy scalar for a scalar ``f``), or one value
        per band. 0 for a track against itself.

    Raises
    ------
    ValueError
        For a bad parameter (named in the message), both or neither of ``f``
        and ``bands``, f = 0 (no force, no velocity), or a zero roughness.

    Notes
    -----
    *Why |v(0)|^2 / TDR.* The rail radiates W = rho c sigma P int |v(x)|^2 dx
    (time averages; sigma the radiation efficiency, P the radiating perimeter).
    For one decaying wave v = v(0) e^{-a|x|}: int_0^inf e^{-2 a x} dx = 1/(2a)
    and TDR = 8.686 a, so W is proportional to |v(0)|^2 / TDR. With
    ``method="en15461"`` the relation is exact for any vibration field, near
    field included: the EN sum *is* the (discretised) int_0^inf |v|^2 dx / |v(0)|^2
    over the 66-span window, so |v(0)|^2 / TDR = (4.343)^-1 sum_n |v(x_n)|^2 Delta x_n.
    With ``method="wavenumber"`` |v(0)|^2 also counts the near field at the
    load (on the Euler rail half of |v(0)|^2 where a wave propagates, less
    on a Timoshenko rail), so the absolute power would be up to about 3 dB
    high; in a change between two tracks this partly cancels.
    |v(0)|^2 with the EN TDR is the consistent pair.

    Assumptions: the same radiation efficiency and perimeter on both tracks
    (the same rail); a long rail (infinite, the field symmetric about the
    load; the standard's window of 66 spans); one wheel, or several wheels
    whose contributions add incoherently (no interference between the waves
    of several wheels); vertical vibration only; the sound
    radiated by the sleepers or slab and by the wheel is *not* included, so
    this is the rail's share of rolling noise, not the total; no contact
    filter (the roughness acts at a point); the radiation efficiency, which
    for a rail rises with frequency below about 1 kHz, is the same on both
    tracks at each frequency, so it cancels per frequency but would change
    the weights of a sum over bands.

    References
    ----------
    EN 15461:2008+A1:2010 (the decay rate). The wheel/rail force is Eq. (17)
    of the paper.
    """
    kinds = (_kind(track, "track"), _kind(reference, "reference"))
    if not isinstance(wheel, Wheel):
        raise ValueError(f"wheel must be a railvib_lib.Wheel (e.g. PAPER_WHEEL); got wheel = {wheel!r}.")
    method = _check_method(method)
    beam = _check_beam(beam)
    if (f is None) == (bands is None):
        raise ValueError("give either f (frequencies in Hz) or bands (from third_octave_bands), not "
                         f"{'both' if f is not None else 'neither'}.")
    spans = (_span(track, kinds[0], spacing, "track"), _span(reference, kinds[1], spacing, "reference"))
    if bands is not None:
        points = _check_points(points)
        _, lower, upper = _check_bands(bands)
        fb = _band_grid(lower, upper, points)
        f1 = fb.ravel()
        rough = _check_roughness(roughness, f1.shape, banded=True)
    else:
        f = as_frequencies(f)
        if np.any(f == 0):
            raise ValueError("the rail sound power change needs frequencies f > 0 Hz: at 0 Hz there is no "
                             "contact force and no rail velocity (the change would be 0/0); got f = 0 Hz.")
        f1 = np.atleast_1d(f)
        rough = _check_roughness(roughness, f.shape, banded=False)
        rough = np.atleast_1d(rough) if rough.ndim else rough
    names = ("track", "reference")
    if method == "wavenumber":
        for trk, kind, name in zip((track, reference), kinds, names):
            if kind != "continuous" or beam != "euler":
                _wave_decay(trk, kind, f1[:1], beam, name)  # raises the explanation
    else:
        p = _check_positions(positions)
        for trk, kind, name in zip((track, reference), kinds, names):
            if kind == "discrete":
                _check_length(trk, p, name)
    def power_of(trk, kind, span, name, f1, rough):
        """|v(0)|^2 / TDR of one track at the frequencies f1."""
        if method == "wavenumber":
            alpha = _point(trk, kind, f1, span, beam)
            tdr = _wave_decay(trk, kind, f1, beam, name)
            if np.any(tdr == 0.0):
                raise ValueError(
                    f"with method='wavenumber' the {name} has a wave that does not decay at "
                    f"f = {show(f1[np.flatnonzero(tdr == 0.0)[0]])} Hz (TDR = 0: an undamped rail on undamped "
                    "layers), so |v(0)|^2 / TDR is infinite. Give the rail or a layer a loss factor, or use "
                    "method='en15461', whose 66-span window always gives a finite value.")
            with np.errstate(divide="ignore", invalid="ignore"):
                spread = np.abs(alpha) ** 2 / tdr  # |X(0)|^2 / TDR, m^3/N^2
        else:
            x = _transfer(trk, kind, f1, p * span, span, beam)
            alpha = x[:, 0]
            spread = (np.abs(x) ** 2 @ (_weights(p) * span)) / _DB_E  # = |X(0)|^2 / TDR_EN exactly
        check_finite_result(f"the decay of the {name}", spread, f1)
        force = _force(trk, kind, wheel, f1, rough, alpha, beam)
        with np.errstate(over="ignore"):
            return (2.0 * np.pi * f1) ** 2 * np.abs(force) ** 2 * spread  # |v(0)|^2 / TDR

    # in blocks of frequencies, as the decay rate: 10^6 frequencies needed 3 GB at once
    n_positions = 1 if method == "wavenumber" else p.size
    block = max(1, _BLOCK_VALUES // n_positions)
    per_frequency = np.ndim(rough) and np.size(rough) == f1.size
    power = [np.empty(f1.shape), np.empty(f1.shape)]
    for start in range(0, f1.size, block):
        part = slice(start, start + block)
        r = np.reshape(rough, -1)[part] if per_frequency else rough
        for i, (trk, kind, span, name) in enumerate(zip((track, reference), kinds, spans, names)):
            power[i][part] = power_of(trk, kind, span, name, f1[part], r)
    with np.errstate(divide="ignore", invalid="ignore"):
        if bands is not None:
            ratio = _band_mean(power[0].reshape(fb.shape), fb) / _band_mean(power[1].reshape(fb.shape), fb)
            f_report = fb[:, 0]
        else:
            ratio, f_report = power[0] / power[1], f1
        change = 10.0 * np.log10(ratio)
    change = check_finite_result("the rail sound power change", change, f_report,
                                 "one of the tracks has no decay there or no rail vibration (an undamped "
                                 "track exactly at a resonance, or a rail that does not move)")
    return change if bands is not None else change.reshape(f.shape)[()]
