"""Beyond the paper (5): the moving wheel; a constant and a harmonic load moving along the track.

The paper's wheel stands still while the roughness moves under it (Sect. 4, Fig. 4). Here the
load moves: a constant axle load (the steady deflection bowl that travels with it) and a harmonic
contact force that travels with the wheel (the receptance a moving wheel sees, for Eq. 17).

Conventions
-----------
* SI units; frequencies in Hz at the API; the paper's e^{i omega t}; downward positive; per rail
  (the rail's E = 2.1e11 Pa and rho = 7850 kg/m^3 of :data:`railvib_lib.CHN60` are assumed, not
  given in the paper).
* The load is at z = v t and moves towards +z with the speed v >= 0. The moving coordinate is
  **xi = z - v t: xi > 0 is ahead of the load, xi < 0 behind it.**
* Waves are written e^{i(omega t - k z)}: with omega > 0, a wave with k > 0 travels towards +z.
  In this form Eqs. (1)-(4) give the track's dynamic stiffness in wavenumber and frequency,

      D(k, omega) = E_r I_r k^4 - m_r omega^2 + k_f(omega),      (Eqs. 3-4, X'''' -> k^4)

  with k_f of Eq. (4) from :func:`railvib_lib.foundation_stiffness`.

The wavenumber integral
-----------------------
A load F e^{i Omega t} delta(z - v t) has the space-time spectrum 2 pi F delta(omega - Omega - k v):
the component of wavenumber k is felt by the track at the frequency

    omega = Omega + k v.

The rail deflection, steady in the moving frame, is then x(z, t) = F e^{i Omega t} G(xi) with

    G(xi) = (1 / 2 pi) int_{-inf}^{inf} e^{-i k xi} / D(k, Omega + k v) dk.

Waves ahead of the load (k > 0) are felt at a higher frequency (omega = Omega + k v > Omega), waves
behind at a lower one: the Doppler shift. Omega = 0 is the constant load (omega = k v); v = 0 is
the paper's stationary load, G = :func:`railvib_lib.rail_receptance`.

Damping at negative frequency. omega = Omega + k v is negative for k < -Omega / v. A layer's
dynamic stiffness at omega < 0 is the complex conjugate of its value at |omega| (the condition
for a real force to give a real deflection): the hysteretic k (1 + i eta) becomes
k (1 + i eta sgn(omega)), a viscous i omega c keeps its form, and the rail's E I (1 + i eta_r)
likewise. **The loss factor takes the sign of omega**, so every layer dissipates energy at either
sign of omega (Im K(omega) omega >= 0) and the constant load's deflection is real.

A consequence of the hysteretic (rate-independent) damping: as v -> 0 the constant load's bowl
keeps a small asymmetry (the layers' lag does not vanish with the speed), so the v -> 0 limit
of :func:`moving_load_deflection` has the *even part* Re rail_receptance(track, 0, xi); under the
load (xi = 0) the two are equal.

Two methods
-----------
* ``"residues"``: with layers of the form k (1 + i eta) + i omega c, 1/D(k, Omega + k v) is
  rational in k on each side of k0 = -Omega / v (where the sign of eta flips): 1/D = N(k)/P(k),
  P of degree 6 (the mass layer) or 4-5 (no mass layer). Its partial fractions
  1/D = sum_j c_j / (k - p_j) (c_j the residues at the poles p_j, from the companion matrix)
  are integrated in closed form over each half line: int_0^inf e^{-i u xi}/(u - q) du =
  e^{z} E1(z) - 2 pi i e^{z} [q in the 4th quadrant], z = -i q xi (xi > 0). The second term is
  the classic residue of a pole crossed when the path is turned down the imaginary axis; the
  first (an exponential integral) is the part that the sign change of eta at k0 adds to the
  residue sum. With viscous damping only the E1 parts cancel and the pure residue sum remains.
* ``"fft"``: the trapezoidal rule on a fine, uniform k grid, by FFT, for any layer (measured
  stiffness functions too). The grid is chosen from the wavenumber scales of the problem and
  refined until the error estimates (the change when the spacing is doubled, and the tail beyond
  the range, 1/7 of the change when the range is halved, for a 1/k^4 tail) are below 1e-6 of
  G's largest value; a grid given by the caller that fails this is refused.
``"auto"`` (the default) takes the residues where they apply, else the FFT.

The minimum phase speed (the issue's "41 m/s at 102.7 Hz")
--------------------------------------------------------
Undamped, the dispersion relation E I k^4 = m_r omega^2 - k_f(omega) has a real k in two bands:
from the lower two-mass frequency up to the blocked resonance f_b = sqrt((k_p + k_b)/rho_l)/2 pi,
the pole of k_f (there k_f -> -inf, so k -> inf and the phase speed omega/k -> 0), and above the
upper two-mass frequency (the rail bending on the pad, with a true minimum phase speed, the
classic "critical speed"). For the booted sleeper with the rail pad, f_b = 102.734 Hz; 41 m/s
is the phase speed at 102.724 Hz (wavelength 0.40 m; "102.7 Hz" rounded; at exactly 102.7 Hz it
is 56 m/s), a point on a curve that falls to 0 at f_b. So an undamped continuous two-layer track
has no positive speed below which a moving load sets up no wave: a load at any v meets the slow
sleeper-layer waves at k ~ 2 pi f_b / v (their rail motion is small, they are damped out by
eta = 0.25, and their wavelength soon falls below the sleeper spacing, where the continuous model
no longer holds). :func:`minimum_phase_speed` gives both: ``band="all"`` the infimum (0 m/s at
f_b), ``band="upper"`` the minimum of the upper band.
"""

from __future__ import annotations

import dataclasses
import math
from typing import NamedTuple

import numpy as np
from scipy import interpolate, optimize, special

from ._validation import (as_frequencies, as_positions, check_count, check_positive, is_real_number,
                          real_array, show)
from .bands import _check_bands, _check_points, third_octave_bands
from .modes import two_mass_modes
from .parameters import Layer, Track, _shaped
from .track import _check_track, force_ratios, foundation_stiffness, rail_receptance, wavenumbers
from .wheel import (Wheel, _check_wheel, _roughness, contact_receptance, interaction_force,
                    wheel_dynamic_stiffness)

__all__ = [
    "PhaseSpeedMinimum",
    "phase_speed",
    "minimum_phase_speed",
    "moving_load_deflection",
    "dynamic_amplification",
    "moving_contact_receptance",
    "moving_interaction_force",
    "moving_transmitted_force",
    "moving_band_differences",
]

_METHODS = ("auto", "residues", "fft")
#: Relative accuracy the FFT's grid refinement aims at (of the largest |G| over the xi asked for).
_FFT_TOL = 1e-6
_FFT_MAX_POINTS = 2**22
#: |z| above which e^z E1(z) is summed from its asymptotic series (40 terms: error below 1e-16).
_E1_ASYMPTOTIC = 40.0


#: The fastest speed accepted, m/s: the speed of light. (The residue sums lose all precision
#: above about 1e14 m/s; a train runs below about 100 m/s, a track's critical speed is a few
#: hundred m/s.)
MAX_SPEED = 299_792_458.0


# --------------------------------------------------------------------------- input checks
def _speed_array(speed, name: str = "speed") -> np.ndarray:
    arr = real_array(name, speed, "m/s", "a number or a 1-D array of speeds")
    bad = ~np.isfinite(arr) | (arr < 0.0)
    if np.any(bad):
        first = arr[bad].flat[0] if arr.ndim else float(arr)
        raise ValueError(
            f"{name} must be zero or positive and finite (in m/s; the load moves towards +z, so a "
            f"speed is "
            f"never negative); got {name} = {show(first)} m/s.")
    if np.any(arr > MAX_SPEED):
        first = arr[arr > MAX_SPEED].flat[0] if arr.ndim else float(arr)
        raise ValueError(
            f"{name} must be at most the speed of light, {MAX_SPEED:.0f} m/s (a train runs below "
            f"about 100 m/s); got {name} = {show(first)} m/s.")
    return arr


def _one_speed(speed) -> float:
    if not is_real_number(speed) and not (isinstance(speed, np.ndarray) and speed.ndim == 0):
        raise ValueError(f"speed must be one number (in m/s); got speed = {show(speed)}.")
    return float(_speed_array(speed))


def _check_method(method) -> str:
    if not isinstance(method, str) or method not in _METHODS:
        raise ValueError(f"method must be one of {list(_METHODS)}; got method = {show(method)}.")
    return method


def _check_grid(points, k_max):
    if points is not None:
        points = check_count("points", points, minimum=64, maximum=_FFT_MAX_POINTS,
                             what="wavenumber points of the FFT grid")
    if k_max is not None:
        k_max = check_positive("k_max", k_max, "rad/m, the largest wavenumber of the FFT grid")
    return points, k_max


def _rational(track: Track) -> bool:
    """True if both layers are k (1 + i eta) + i omega c, so that 1/D is rational in k."""
    return track.pad.stiffness_function is None and track.bearing.stiffness_function is None


def _method_for(track: Track, method: str) -> str:
    if method == "auto":
        return "residues" if _rational(track) else "fft"
    if method == "residues" and not _rational(track):
        raise ValueError(
            "method='residues' needs layers of the form k (1 + i eta) + i omega c (their 1/D is "
            "rational in k); "
            "this track has a layer given by a stiffness function: use method='fft' (or 'auto').")
    return method


def _is_undamped(track: Track) -> bool:
    """No loss anywhere: the rail, the pad and the bearing all have a real dynamic stiffness."""
    if track.rail.loss_factor > 0:
        return False
    for layer in (track.pad, track.bearing):
        if layer.stiffness_function is not None:
            if np.any(layer.dynamic_stiffness(np.geomspace(0.1, 1e4, 61)).imag != 0):
                return False
        elif layer.stiffness * layer.loss_factor > 0 or layer.viscous_damping > 0:
            return False
    return True


def _bare(track: Track) -> Track:
    """The undamped track with the layers' real static stiffnesses (and no rail damping)."""
    return Track(dataclasses.replace(track.rail, loss_factor=0.0), Layer(track.pad.stiffness),
                 track.mass, Layer(track.bearing.stiffness), track.name)


def _static_support(track: Track) -> None:
    """Refuse a track that carries no static load (reuses the static receptance's message)."""
    rail_receptance(track, 0.0)


# --------------------------------------------------------------------------- phase speed
def _phase_speed_w(bare: Track, w: np.ndarray) -> np.ndarray:
    """omega / k of the real root of Eq. (8) on the undamped track ``bare``, NaN where there is
    none."""
    kp, kb, rho = bare.pad.stiffness, bare.bearing.stiffness, bare.mass
    with np.errstate(all="ignore"):
        pole = (kp > 0) & (kp + kb - rho * w * w == 0)
        kf = np.full(w.shape, np.nan)
        ok = ~pole & np.isfinite(w)
        if ok.any():
            kf[ok] = foundation_stiffness(bare, w[ok] / (2.0 * np.pi)).real
        q = bare.rail.mass_per_length * w * w - kf  # E I k^4, Eq. (8)
        k = np.where(q > 0, np.abs(q) / bare.rail.bending_stiffness, np.nan) ** 0.25
        return w / k


def phase_speed(track: Track, f) -> np.ndarray:
    """Phase speed omega / k of the propagating bending wave of the undamped track, m/s.

    The undamped dispersion relation of the continuous track, Eq. (8) with k real:
    E_r I_r k^4 - m_r omega^2 + k_f(omega) = 0, with k_f of Eq. (4) for the layers' real static
    stiffnesses (their loss factors, viscous damping and the rail's loss factor set to 0). Where
    m_r omega^2 > k_f(omega) one root k > 0 is real (a wave that travels); elsewhere all four roots
    are complex and the wave is evanescent.

    Parameters
    ----------
    track : Track
        The layered track (the rail's E = 2.1e11 Pa, rho = 7850 kg/m^3 are assumed for CHN60).
    f : float or array_like
        Frequency in Hz (>= 0), scalar or 1-D.

    Returns
    -------
    numpy.ndarray of float
        omega / k in m/s, shape of ``f`` (a numpy scalar for a scalar ``f``); NaN where no real
        wavenumber exists (below the lower two-mass frequency, from the blocked resonance
        f_b = sqrt((k_p + k_b)/rho_l)/2 pi to the upper two-mass frequency, and at f_b itself).

    Notes
    -----
    Just below f_b the foundation stiffness tends to -infinity, the wavenumber to infinity and
    the phase speed to 0 (the sleeper or slab resonating between pad and bearing): see the
    module's notes and :func:`minimum_phase_speed`.
    """
    _check_track(track)
    f = as_frequencies(f)
    return _shaped(_phase_speed_w(_bare(track), 2.0 * np.pi * np.atleast_1d(f)), f.shape)


class PhaseSpeedMinimum(NamedTuple):
    """The slowest phase speed of a track's bending waves: ``speed`` (m/s) at ``frequency`` (Hz)."""

    speed: float
    frequency: float


def minimum_phase_speed(track: Track, band: str = "all") -> PhaseSpeedMinimum:
    """The slowest phase speed of the undamped track's bending waves (see :func:`phase_speed`).

    Parameters
    ----------
    track : Track
        The layered track (static real stiffnesses; damping ignored).
    band : {"all", "upper"}, optional
        ``"all"`` (default): the infimum over every frequency with a travelling wave: the speed
        that a moving load must stay below to set up no wave on the undamped track. With a mass
        layer and a pad it is 0 m/s, approached as f -> f_b = sqrt((k_p + k_b)/rho_l)/2 pi from
        below (the pole of k_f in Eq. 4), and ``frequency`` is f_b. ``"upper"``: the minimum over
        the band above the upper two-mass frequency, where the rail bends on the pad: the
        analogue of the classic critical speed sqrt(2) (k E I)^{1/4} / sqrt(m) of a beam on a
        Winkler foundation (Mathews 1958; Fryba), a true minimum.
        Without a mass layer the two coincide: the Winkler track with k = k_p k_b/(k_p + k_b).

    Returns
    -------
    PhaseSpeedMinimum
        ``(speed, frequency)``, m/s and Hz. A track without support (k_p = 0, or no mass layer and
        k_b = 0) gives (0, 0): the free rail's phase speed (E I / m_r)^{1/4} sqrt(omega) -> 0.

    Raises
    ------
    ValueError
        For a bad track or band.
    """
    _check_track(track)
    if not isinstance(band, str) or band not in ("all", "upper"):
        raise ValueError(f"band must be 'all' or 'upper'; got band = {show(band)}.")
    bare = _bare(track)
    kp, kb, rho = bare.pad.stiffness, bare.bearing.stiffness, bare.mass
    m = bare.rail.mass_per_length
    if rho > 0 and kp > 0:
        w_b = math.sqrt((kp + kb) / rho)
        if band == "all":
            return PhaseSpeedMinimum(0.0, w_b / (2.0 * math.pi))
        w_lo = 2.0 * math.pi * two_mass_modes(bare)["upper"]
    else:
        # the Winkler constant, Eq. (4) at rho_l = 0
        k_w = float(foundation_stiffness(bare, 0.0).real)
        if k_w <= 0:
            return PhaseSpeedMinimum(0.0, 0.0)
        w_lo = math.sqrt(k_w / m)  # cut-on
    # c(omega) -> inf at the cut-on and as omega -> inf: a grid, then a bounded refinement
    w = w_lo * (1.0 + np.geomspace(1e-8, 1e4, 4001))
    c = _phase_speed_w(bare, w)
    i = int(np.nanargmin(c))
    lo, hi = w[max(i - 1, 0)], w[min(i + 1, w.size - 1)]
    res = optimize.minimize_scalar(lambda x: float(_phase_speed_w(bare, np.array([x]))[0]),
                                   bounds=(lo, hi),
                                   method="bounded", options={"xatol": 1e-10 * hi})
    w_min = float(res.x) if res.fun <= c[i] else float(w[i])
    return PhaseSpeedMinimum(float(min(res.fun, c[i])), w_min / (2.0 * math.pi))


def _refuse_undamped(track: Track, speeds: np.ndarray, what: str) -> None:
    """An undamped track: refuse the speeds at or above its slowest phase speed (the integral
    diverges)."""
    if not np.any(speeds > 0) or not _is_undamped(track):
        return
    crit = minimum_phase_speed(track, "all")
    bad = np.atleast_1d(speeds) >= crit.speed
    bad &= np.atleast_1d(speeds) > 0
    if not bad.any():
        return
    v = float(np.atleast_1d(speeds)[bad][0])
    if crit.speed == 0.0 and track.mass > 0:
        slowest = (f"the slowest bending wave has a phase speed of 0 m/s: just below the blocked "
                   f"resonance "
                   f"f_b = {crit.frequency:.6g} Hz (the sleeper/slab layer resonating between pad "
                   f"and bearing) "
                   "the waves of the undamped track are as slow as you like, so every speed above "
                   "0 outruns them")
    else:
        slowest = (f"the load outruns the slowest bending wave, {crit.speed:.6g} m/s (its phase "
                   f"speed at "
                   f"{crit.frequency:.6g} Hz, the track's critical speed)")
    raise ValueError(
        f"speed = {show(v)} m/s is at or above a critical speed of this undamped track, and "
        f"{what}: the integral "
        f"does not converge ({slowest}); the wavenumber integral then has poles on the real axis. "
        f"Give the pad or "
        "the bearing a loss factor (e.g. loss_factor=0.25), or use a speed below the critical "
        "speed.")


# --------------------------------------------------------------------------- residues
def _pmul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Product of batched polynomials, coefficients lowest degree first, along the last axis."""
    out = np.zeros(a.shape[:-1] + (a.shape[-1] + b.shape[-1] - 1,), dtype=complex)
    for i in range(a.shape[-1]):
        out[..., i:i + b.shape[-1]] += a[..., i:i + 1] * b
    return out


def _padd(*polys: np.ndarray) -> np.ndarray:
    n = max(p.shape[-1] for p in polys)
    out = np.zeros(polys[0].shape[:-1] + (n,), dtype=complex)
    for p in polys:
        out[..., :p.shape[-1]] += p
    return out


def _layer_poly(layer: Layer, omega: np.ndarray, sign: float) -> np.ndarray:
    """k (1 + i sign eta) + i c omega(u) with omega(u) = omega[..., 0] + omega[..., 1] u."""
    k0 = layer.stiffness * (1.0 + 1j * sign * layer.loss_factor)
    return np.stack([k0 + 1j * layer.viscous_damping * omega[..., 0],
                     1j * layer.viscous_damping * omega[..., 1]],
                    axis=-1)


def _d_polys(track: Track, Omega: np.ndarray, v: np.ndarray, sign: float, ks: float):
    """1/D(k, Omega + k v) = num(u) / den(u), u = k / ks, with the loss factors' sign ``sign``.

    D = E I k^4 - m_r omega^2 + K_p (K_b - rho_l omega^2) / Dn (Eqs. 3-4), so
    1/D = Dn / [(E I k^4 - m_r omega^2) Dn + K_p (K_b - rho_l omega^2)],
    with Dn = K_p + K_b - rho_l omega^2.
    """
    rail = track.rail
    omega = np.stack([Omega, v * ks], axis=-1).astype(complex)
    w2 = _pmul(omega, omega)
    kp, kb = _layer_poly(track.pad, omega, sign), _layer_poly(track.bearing, omega, sign)
    dn = _padd(kp, kb, -track.mass * w2)
    bend = np.zeros(Omega.shape + (5,), dtype=complex)
    bend[..., 4] = rail.bending_stiffness * (1.0 + 1j * sign * rail.loss_factor) * ks**4
    bend = _padd(bend, -rail.mass_per_length * w2)
    den = _padd(_pmul(bend, dn), _pmul(kp, _padd(kb, -track.mass * w2)))
    return dn, den


def _horner(c: np.ndarray, x: np.ndarray) -> np.ndarray:
    """sum_i c[..., i] x^i, c of shape (B, n+1), x of shape (B, m)."""
    out = np.zeros(x.shape, dtype=complex) + c[:, -1:]
    for i in range(c.shape[1] - 2, -1, -1):
        out = out * x + c[:, i:i + 1]
    return out


def _poles_residues(num: np.ndarray, den: np.ndarray):
    """Poles u_j and residues c_j of num/den (batched, lowest degree first), polished by Newton
    steps."""
    n = den.shape[1] - 1
    lead = den[:, -1]
    comp = np.zeros((den.shape[0], n, n), dtype=complex)
    comp[:, 1:, :-1] = np.eye(n - 1)
    comp[:, :, -1] = -den[:, :-1] / lead[:, None]
    u = np.linalg.eigvals(comp)
    dder = den[:, 1:] * np.arange(1, n + 1)
    for _ in range(2):
        step = _horner(den, u) / _horner(dder, u)
        u = np.where(np.isfinite(step), u - step, u)
    diff = u[:, :, None] - u[:, None, :]
    diff[:, np.arange(n), np.arange(n)] = 1.0
    res = _horner(num, u) / (lead[:, None] * diff.prod(axis=2))
    return u, res


def _exp_e1(z: np.ndarray) -> np.ndarray:
    """e^z E1(z) (principal branch; on its cut, the negative real axis, the value from above)."""
    z = np.where((z.imag == 0) & (z.real < 0), z.real + 0j, z)
    out = np.empty(z.shape, dtype=complex)
    big = np.abs(z) > _E1_ASYMPTOTIC
    small = ~big
    if small.any():
        zs = z[small]
        out[small] = np.exp(zs) * special.exp1(zs)
    if big.any():
        zb = z[big]
        term = 1.0 / zb
        total = term.copy()
        for n in range(1, 41):
            term = term * (-n / zb)
            total += term
        out[big] = total
    return out


def _half_line(q: np.ndarray, xi: np.ndarray) -> np.ndarray:
    """I(q, xi) = int_0^inf e^{-i u xi} / (u - q) du (xi != 0); at xi = 0 the finite part -Log(-q).

    xi > 0: turn the path down the imaginary axis, u = -i t: int_0^inf e^{-xi t}/(t - i q) dt =
    e^{z} E1(z), z = -i q xi, plus -2 pi i e^{z} if the pole q was crossed (4th quadrant).
    xi < 0: I(q, xi) = conj(I(conj(q), -xi)). The finite parts at xi = 0 differ from the limit by
    a constant (-gamma - log|xi| - i pi/2) that cancels in a sum with sum_j c_j = 0.
    """
    q, xi = np.broadcast_arrays(q, xi)
    neg = xi < 0
    a = np.where(neg, np.conj(q), q)
    x = np.abs(xi)
    out = np.empty(q.shape, dtype=complex)
    zero = x == 0
    with np.errstate(all="ignore"):
        if zero.any():
            out[zero] = -np.log(-q[zero])
        nz = ~zero
        if nz.any():
            aa, xx = a[nz], x[nz]
            z = -1j * aa * xx
            val = _exp_e1(z)
            crossed = (aa.real > 0) & (aa.imag < 0)
            val = np.where(crossed, val - 2j * np.pi * np.exp(np.where(crossed, z, 0.0)), val)
            out[nz] = np.where(neg[nz], np.conj(val), val)
    return out


def _residue_green(track: Track, Omega: np.ndarray, v: np.ndarray, xi: np.ndarray,
                   ks: float) -> np.ndarray:
    """G(xi) for each (Omega, v) of the batch, by partial fractions on the two sides of k0 =
    -Omega/v."""
    out = np.empty((Omega.size, xi.size), dtype=complex)
    for group in (v > 0, v < 0, v == 0):
        if not group.any():
            continue
        Om, vv = Omega[group], v[group]
        with np.errstate(all="ignore"):
            k0 = np.where(vv != 0, -Om / np.where(vv != 0, vv, 1.0), 0.0)[:, None, None]
        # the loss factors' sign right of k0 (k > k0): that of omega = Omega + k v there, i.e. of v
        right = -1.0 if vv[0] < 0 else 1.0
        total = np.zeros((Om.size, xi.size), dtype=complex)
        for sign in (1.0, -1.0):
            num, den = _d_polys(track, Om, vv, sign, ks)
            keep = np.flatnonzero(np.any(den != 0, axis=0))
            den = den[:, :keep[-1] + 1]
            u, c = _poles_residues(num, den)
            p, c = ks * u[:, :, None], ks * c[:, :, None]
            if sign == right:  # int_{k0}^{inf}
                total += (c * _half_line(p - k0, xi[None, None, :])).sum(axis=1)
            else:  # int_{-inf}^{k0}
                total -= (c * _half_line(k0 - p, -xi[None, None, :])).sum(axis=1)
        out[group] = np.exp(-1j * k0[:, :, 0] * xi[None, :]) * total / (2.0 * np.pi)
    return out


# --------------------------------------------------------------------------- FFT
def _inverse_d(track: Track, k: np.ndarray, w: np.ndarray) -> np.ndarray:
    """1/D(k, omega) for real k and omega (any sign): Eq. (4) at |omega|, conjugated for omega <
    0."""
    kf = foundation_stiffness(track, np.abs(w).ravel() / (2.0 * np.pi)).reshape(w.shape)
    ei = track.rail.complex_bending_stiffness
    neg = w < 0
    kf = np.where(neg, np.conj(kf), kf)
    ei = np.where(neg, np.conj(ei), ei)
    with np.errstate(all="ignore"):
        return 1.0 / (ei * k**4 - track.rail.mass_per_length * w * w + kf)


def _scales(track: Track, Omega: float, v: float):
    """The wavenumber of the rail's bending near Omega, and those where omega = Omega + k v meets a
    resonance."""
    bare = _bare(track)
    kf0 = abs(complex(foundation_stiffness(track, 0.0)))
    k_sig = (kf0 / (4.0 * track.rail.bending_stiffness)) ** 0.25  # the static bowl's wavenumber
    if Omega > 0:
        k_sig = max(k_sig, float(np.max(np.abs(np.stack(wavenumbers(track,
                                                                    Omega / (2.0 * np.pi)))))))
    k_res = 0.0
    if v > 0 and track.mass > 0 and track.pad.stiffness > 0:
        modes = two_mass_modes(bare)
        w_b = math.sqrt((bare.pad.stiffness + bare.bearing.stiffness) / track.mass)
        for w_r in (2 * math.pi * modes["lower"], 2 * math.pi * modes["upper"], w_b):
            if not math.isfinite(w_r):
                continue
            for s in (1.0, -1.0):
                k_r = abs((s * w_r - Omega) / v)
                if k_r <= 20.0 * k_sig:
                    k_res = max(k_res, k_r)
    return k_sig, k_res


def _fft_once(track, Omega, v, xi, n, k_half, centre):
    """Trapezoidal rule on n points, spacing 2 k_half / n, about ``centre`` (a node): G at xi, and
    estimates."""
    dk = 2.0 * k_half / n
    idx = np.arange(-(n // 2), n - n // 2)
    k = centre + idx * dk
    # v = 0 with Omega = 0: the limit v -> 0+, where omega = k v has the sign of k
    w = Omega + k * (v if v != 0 or Omega != 0 else 1e-300)
    r = _inverse_d(track, k, w)
    node = idx == 0  # the sign of omega flips here when centre = k0: the mean of the two sides
    jump = bool(np.any(w[node] == 0))
    if jump:
        # omega -> 0+; at 0-, its conjugate
        r_plus = complex(_inverse_d(track, k[node], np.array([1e-300]))[0])
        r[node] = r_plus.real
        # the values just right and left of the node: omega > 0 on the right if v > 0
        r_right, r_left = (r_plus, np.conj(r_plus)) if v > 0 else (np.conj(r_plus), r_plus)

    def at_xi(samples, step):
        m = samples.size
        on_grid = xi / (np.pi / k_half)
        pad = 4 if np.any(np.abs(on_grid - np.round(on_grid)) > 1e-9) else 1
        full = np.zeros(m * pad, dtype=complex)
        shifted = np.fft.ifftshift(samples)  # index 0 <-> k = centre
        half = m // 2
        full[:m - half] = shifted[:m - half]
        full[-half:] = shifted[m - half:] if half else full[-half:]
        g = np.fft.fftshift(np.fft.fft(full)) * step / (2.0 * np.pi)
        d_xi = 2.0 * np.pi / (m * pad * step)
        grid = (np.arange(m * pad) - (m * pad) // 2) * d_xi
        g = g * np.exp(-1j * centre * grid)
        if pad == 1:
            j = np.round(xi / d_xi).astype(int) + (m * pad) // 2
            return g[j]
        spline = interpolate.CubicSpline(grid, g)
        return spline(xi)

    def corrected(samples, step):
        """The trapezoidal sum, with Euler-Maclaurin's h^2/12 term for the jump of 1/D at omega =
        0."""
        g = at_xi(samples, step)
        if not jump:
            return g
        j = samples.size // 2  # the node k = centre = k0
        # one-sided R'
        d_right = (-3.0 * r_right + 4.0 * samples[j + 1] - samples[j + 2]) / (2.0 * step)
        d_left = (3.0 * r_left - 4.0 * samples[j - 1] + samples[j - 2]) / (2.0 * step)
        jump_d = (d_right - d_left) - 1j * xi * (r_right - r_left)  # jump of d/dk [R e^{-i k xi}]
        return g + step**2 / 12.0 * jump_d * np.exp(-1j * centre * xi) / (2.0 * np.pi)

    g = corrected(r, dk)
    coarse = corrected(r[(idx % 2) == 0], 2 * dk)
    inner = np.where(np.abs(idx) <= n // 4, r, 0.0)
    trunc = corrected(inner, dk)
    scale = float(np.max(np.abs(g))) if g.size else 0.0
    # the spacing: the change when it is doubled; the range: the tail of a 1/k^4 integrand beyond
    # k_half
    # is 1/7 of its part between k_half/2 and k_half
    scale = scale if scale > 0 else 1.0
    err_spacing = float(np.max(np.abs(g - coarse))) / scale
    return g, err_spacing, float(np.max(np.abs(g - trunc))) / 7.0 / scale


def _fft_green(track: Track, Omega: float, v: float, xi: np.ndarray, points, k_max) -> np.ndarray:
    k_sig, k_res = _scales(track, Omega, v)
    k0 = -Omega / v if v != 0 else 0.0
    k_half = k_max if k_max is not None else max(128.0 * k_sig, 2.0 * k_res)
    centre = k0 if abs(k0) < k_half else 0.0
    k_half += abs(centre)
    x_max = float(np.max(np.abs(xi))) if xi.size else 0.0
    if points is None:
        dk = min(k_sig / 50.0, 2.0 * np.pi / (8.0 * max(x_max, 1e-12)))
        n = 2 ** int(math.ceil(math.log2(max(2.0 * k_half / dk, 64))))
    else:
        n = points
    while True:
        period = 2.0 * np.pi / (2.0 * k_half / n)
        if x_max >= period / 4:
            if points is not None:
                raise ValueError(
                    f"the FFT grid is too coarse for xi up to {show(x_max)} m: points = "
                    f"{show(points)} over "
                    f"+-{show(k_half)} rad/m repeats the deflection every {period:.4g} m, and xi "
                    f"must stay within "
                    "a quarter of that; use more points (or points=None).")
            n *= 2
            continue
        g, err_spacing, err_range = _fft_once(track, Omega, v, xi, n, k_half, centre)
        err = err_spacing + err_range
        if err <= _FFT_TOL:
            return g
        if points is not None or k_max is not None or n >= _FFT_MAX_POINTS:
            raise ValueError(
                f"the FFT grid is too coarse: with points = {n} and k_max = {k_half:.6g} rad/m the "
                f"integral "
                f"changes by {err:.2g} of its size when the grid spacing or the range is halved "
                f"(the aim is "
                f"{_FFT_TOL:g}); use more points or a larger k_max, or leave both None for the "
                f"automatic grid, "
                "or use method='residues'.")
        if err_range > 0.5 * _FFT_TOL:  # a wider range, with the same spacing
            k_half *= 2.0
        n *= 2


# --------------------------------------------------------------------------- the core
def _green(track: Track, Omega, v, xi, method: str = "residues", points=None,
           k_max=None) -> np.ndarray:
    """G(xi) = (1/2 pi) int e^{-i k xi} / D(k, Omega + k v) dk for a batch of (Omega, v), shape (B,
    M).

    ``v`` may be negative here (the load moving towards -z): used by the tests of reciprocity.
    """
    Omega = np.atleast_1d(np.asarray(Omega, dtype=float))
    v = np.atleast_1d(np.asarray(v, dtype=float))
    Omega, v = np.broadcast_arrays(Omega, v)
    xi = np.atleast_1d(np.asarray(xi, dtype=float))
    if method == "residues":
        kf0 = abs(complex(foundation_stiffness(track, 0.0)))
        ks = (kf0 / (4.0 * track.rail.bending_stiffness)) ** 0.25
        return _residue_green(track, Omega, v, xi, ks)
    return np.stack([_fft_green(track, Om, vv, xi, points, k_max) for Om, vv in zip(Omega, v)])


def _refuse_real_poles(track: Track, Omega: np.ndarray, v: np.ndarray) -> None:
    """An undamped track at v > 0: refuse where D(k, Omega + k v) = 0 has a real root k."""
    if not _is_undamped(track) or not _rational(track):
        return
    kf0 = abs(complex(foundation_stiffness(track, 0.0)))
    ks = (kf0 / (4.0 * track.rail.bending_stiffness)) ** 0.25
    moving = v > 0
    if not moving.any():
        return
    num, den = _d_polys(track, Omega[moving], v[moving], 1.0, ks)
    keep = np.flatnonzero(np.any(den != 0, axis=0))
    u, _ = _poles_residues(num, den[:, :keep[-1] + 1])
    real = np.abs(u.imag) <= 1e-9 * np.abs(u)
    if real.any():
        i = int(np.flatnonzero(real.any(axis=1))[0])
        raise ValueError(
            f"at f = {show(Omega[moving][i] / (2 * np.pi))} Hz and speed = {show(v[moving][i])} "
            f"m/s the harmonic "
            "load on this undamped track sets up travelling waves (Doppler-shifted), so the "
            "wavenumber integral has "
            "poles on the real axis and does not converge: there is no steady state without "
            "damping. Give the pad "
            "or the bearing a loss factor (e.g. loss_factor=0.25).")


# --------------------------------------------------------------------------- the constant load
def moving_load_deflection(track: Track, speed, xi, load=1.0, method: str = "auto", points=None,
                           k_max=None) -> np.ndarray:
    """Steady rail deflection under a constant load moving along the track, in the moving frame, m.

    x(xi) = P G(xi), G(xi) = (1/2 pi) int e^{-i k xi} / D(k, k v) dk with D(k, omega) = E I k^4 -
    m_r omega^2 + k_f(omega) (Eqs. 1-5 in wavenumber, k_f of Eq. 4 with the layers' damping) and
    omega = k v: the component e^{-i k xi} = e^{i (k v t - k z)} of the bowl is felt by the track at
    the frequency k v. The loss factors take the sign of omega (module notes), so x is real.

    Parameters
    ----------
    track : Track
        The layered track (CHN60: E = 2.1e11 Pa, rho = 7850 kg/m^3 assumed).
    speed : float or array_like
        Speed v of the load, m/s, from 0 to the speed of light (:data:`MAX_SPEED`), scalar or
        1-D; the load moves towards +z.
    xi : float or array_like
        Position in the moving frame, xi = z - v t, m: **xi > 0 ahead of the load, xi < 0 behind**.
    load : float, optional
        The load P, N, downward positive (default 1 N: the deflection per newton, m/N).
    method : {"auto", "residues", "fft"}, optional
        The partial-fraction (residue) sum or the FFT over k (module notes). "auto": residues
        when the layers are k (1 + i eta) + i omega c, else the FFT.
    points, k_max : int, float, optional
        The FFT grid (number of points, half-width in rad/m); None chooses and refines it.

    Returns
    -------
    numpy.ndarray of float
        Deflection in m (downward positive), shape ``speed.shape + xi.shape`` (a numpy scalar for
        two numbers). At v = 0: the limit v -> 0+, whose even part is the static
        Re rail_receptance(track, 0, xi) P (equal under the load).

    Raises
    ------
    ValueError
        For a negative or NaN speed, NaN xi or load, an unknown method; a track with no static
        support; a speed at or above a critical speed of an undamped track (where the integral does
        not converge: for an undamped track with a mass layer every speed > 0, see
        :func:`minimum_phase_speed`); an FFT grid given too coarse.
    """
    _check_track(track)
    method = _method_for(track, _check_method(method))
    points, k_max = _check_grid(points, k_max)
    v = _speed_array(speed)
    xi = as_positions(xi, "xi")
    if not is_real_number(load) or not math.isfinite(float(load)):
        raise ValueError(f"load must be a finite number (in N, downward positive); got load = "
                         f"{show(load)}.")
    _static_support(track)
    v1 = np.atleast_1d(v)
    _refuse_undamped(track, v1, "the steady deflection under a moving load does not exist")
    g = _green(track, np.zeros(v1.shape), v1, np.atleast_1d(xi), method, points, k_max)
    return _shaped(float(load) * g.real, v.shape + xi.shape)


def dynamic_amplification(track: Track, speeds, method: str = "auto") -> np.ndarray:
    """Deflection under a moving constant load over the static deflection, x(0; v) / x(0; 0).

    Parameters
    ----------
    track : Track
        The layered track.
    speeds : float or array_like
        Speeds, m/s, from 0 to :data:`MAX_SPEED`, scalar or 1-D.
    method : {"auto", "residues", "fft"}, optional
        As for :func:`moving_load_deflection`.

    Returns
    -------
    numpy.ndarray of float
        Dimensionless, shape of ``speeds``; 1 at v = 0. The static deflection is
        Re rail_receptance(track, 0) (Eqs. 9-10 at 0 Hz), the limit of the moving one as v -> 0.
        For an undamped Winkler beam it is 1 / sqrt(1 - (v / c_cr)^2).

    Raises
    ------
    ValueError
        As :func:`moving_load_deflection`.
    """
    x = moving_load_deflection(track, speeds, 0.0, 1.0, method)
    return x / float(np.real(rail_receptance(track, 0.0)))


# --------------------------------------------------------------------------- the moving harmonic
# load
def moving_contact_receptance(track: Track, f, speed, xi=0.0, method: str = "auto", points=None,
                              k_max=None) -> np.ndarray:
    """Rail receptance seen by a wheel moving at ``speed``: a harmonic load F e^{i 2 pi f t} moving
    with it.

    The moving Green's function G(xi) = (1/2 pi) int e^{-i k xi} / D(k, 2 pi f + k v) dk (module
    notes): the rail's displacement at xi = z - v t, per unit of the load, in the frame of the
    wheel.
    In Eq. (17) the roughness of wavelength v / f gives a contact force at f in the wheel's frame,
    and the rail under the wheel moves by G(0) F. Waves ahead are felt at 2 pi f + k v (k > 0),
    behind at 2 pi f - |k| v: the Doppler shift.

    Parameters
    ----------
    track : Track
        The layered track.
    f : float or array_like
        Frequency of the force in the wheel's frame, Hz (>= 0), scalar or 1-D.
    speed : float
        Speed of the wheel, m/s, from 0 to :data:`MAX_SPEED` (towards +z).
    xi : float or array_like, optional
        Position relative to the wheel, m, xi > 0 ahead (default 0: the contact point).
    method, points, k_max
        As for :func:`moving_load_deflection`.

    Returns
    -------
    numpy.ndarray of complex
        m/N, shape ``f.shape + xi.shape``. At v = 0 it is ``rail_receptance(track, f, xi)``, the
        paper's stationary wheel; at f = 0 (v > 0) it is :func:`moving_load_deflection` per newton.
        Reciprocity: a wheel running towards -z sees at xi what this one sees at -xi (D is even in
        k).

    Raises
    ------
    ValueError
        For bad input; an undamped track at v > 0 (at or above its critical speed, or where the
        load sets up travelling waves); an FFT grid given too coarse.
    """
    _check_track(track)
    method = _method_for(track, _check_method(method))
    points, k_max = _check_grid(points, k_max)
    f = as_frequencies(f)
    v = _one_speed(speed)
    xi = as_positions(xi, "xi")
    if v == 0:
        return rail_receptance(track, f, xi)
    _static_support(track)
    f1 = np.atleast_1d(f)
    Omega = 2.0 * np.pi * f1
    _refuse_undamped(track, np.array([v]), "the moving receptance does not exist")
    _refuse_real_poles(track, Omega, np.full(f1.shape, v))
    g = _green(track, Omega, np.full(f1.shape, v), np.atleast_1d(xi), method, points, k_max)
    return _shaped(g, f.shape + xi.shape)


def _moving_force(track, wheel, f, speed, roughness, method):
    _check_track(track)
    _check_wheel(wheel)
    f = as_frequencies(f)
    f1 = np.atleast_1d(f)
    r1 = np.broadcast_to(_roughness(roughness, f), f.shape).reshape(f1.shape)
    alpha_m = np.atleast_1d(moving_contact_receptance(track, f1, speed, 0.0, method))
    kw = np.atleast_1d(wheel_dynamic_stiffness(wheel, f1))
    with np.errstate(all="ignore"):
        # Eq. (17), finite at 0 Hz
        force = r1 * kw / (1.0 + kw * (contact_receptance(wheel) + alpha_m))
    if not np.all(np.isfinite(force)):
        i = int(np.argmax(~np.isfinite(force)))
        raise ValueError(f"the moving interaction force is not finite at f = {show(f1[i])} Hz: the "
                         f"wheel, the "
                         "contact spring and the track are at an undamped resonance of the coupled "
                         "system.")
    return f, f1, force


def moving_interaction_force(track: Track, wheel: Wheel, f, speed, roughness=1e-6,
                             method: str = "auto"):
    """Wheel/rail force of a wheel moving at ``speed`` over a roughness, Eq. (17) with the moving
    receptance.

    F = R / (alpha^w + alpha^c + alpha^m), alpha^m = :func:`moving_contact_receptance` at xi = 0,
    evaluated as R K_w / (1 + K_w (alpha^c + alpha^m)) with K_w = 1/alpha^w, as
    :func:`railvib_lib.interaction_force` does.

    Parameters
    ----------
    track : Track
        The track.
    wheel : Wheel
        The wheel (e.g. :data:`railvib_lib.PAPER_WHEEL`).
    f : float or array_like
        Frequency in the wheel's frame, Hz (>= 0), scalar or 1-D: a roughness of wavelength v / f.
    speed : float
        Speed, m/s, from 0 to :data:`MAX_SPEED`. At 0 the result is the paper's
        :func:`railvib_lib.interaction_force`.
    roughness : float or array_like, optional
        Complex roughness amplitude R, m (default 1 micrometre), scalar or one per frequency.
    method : {"auto", "residues", "fft"}, optional
        As for :func:`moving_contact_receptance`.

    Returns
    -------
    numpy.ndarray of complex
        Contact force, N, downward on the rail; shape of ``f``.
    """
    f, _, force = _moving_force(track, wheel, f, speed, roughness, method)
    return _shaped(force, f.shape)


def moving_transmitted_force(track: Track, wheel: Wheel, f, speed, roughness=1e-6,
                             method: str = "auto"):
    """Total force into the structure |F_b| under a moving wheel, N: |F_b/F| (Eq. 12) times the
    moving |F|.

    The paper's T_F for a moving load: the total bearing force at time t is the integral of
    k_b X_s over the whole track, which keeps only the wavenumber k = 0 of the deflection; at k = 0
    the Doppler shift k v vanishes, so F_b(t) / F(t) is exactly the stationary F_b/F of Eq. (12) at
    the wheel's frequency f (:func:`railvib_lib.force_ratios`). The motion changes the transmitted
    force only through the contact force. (The force felt at one fixed point of the structure, a
    pier or the ground under it, is Doppler-shifted and is not this total.)

    Parameters
    ----------
    track, wheel, f, speed, roughness, method
        As for :func:`moving_interaction_force`.

    Returns
    -------
    numpy.ndarray of float
        N, shape of ``f``.
    """
    f, f1, force = _moving_force(track, wheel, f, speed, roughness, method)
    _, bearing = force_ratios(track, f1)
    return _shaped(np.abs(np.atleast_1d(bearing) * force), f.shape)


def moving_band_differences(track: Track, wheel: Wheel, speeds=(80 / 3.6, 160 / 3.6), bands=None,
                            points: int = 16, method: str = "auto") -> dict:
    """Moving against stationary wheel, per band, dB: how much the paper's standing wheel errs.

    For each speed and band, 10 log10( int_band |F_moving|^2 df / int_band |F_stationary|^2 df ),
    the same roughness (white in frequency within the band) under both, so it cancels: positive
    when the moving wheel gives the larger force. ``"transmitted"`` weights both by |F_b/F|^2
    (Eq. 12; see :func:`moving_transmitted_force`).

    Parameters
    ----------
    track : Track
        The track.
    wheel : Wheel
        The wheel.
    speeds : float or array_like, optional
        Speeds, m/s (default 80 and 160 km/h).
    bands : tuple, optional
        (centres, lower, upper) in Hz, as :func:`railvib_lib.third_octave_bands` returns
        (default: the one-third-octave bands 20-250 Hz).
    points : int, optional
        Gauss-Legendre points per band (default 16).
    method : {"auto", "residues", "fft"}, optional
        As for :func:`moving_contact_receptance`.

    Returns
    -------
    dict
        ``"centres"`` (Hz), ``"speeds"`` (m/s), ``"interaction"`` and ``"transmitted"``: arrays of
        shape (len(speeds), len(centres)), dB.
    """
    _check_track(track)
    _check_wheel(wheel)
    v = np.atleast_1d(_speed_array(speeds, "speeds"))
    centres, lower, upper = _check_bands(third_octave_bands(20.0,
                                                            250.0) if bands is None else bands)
    points = _check_points(points)
    nodes, weights = np.polynomial.legendre.leggauss(points)
    f = 0.5 * (lower + upper)[:, None] + 0.5 * (upper - lower)[:, None] * nodes[None, :]
    flat = f.ravel()
    stat = np.abs(interaction_force(track, wheel, flat, 1.0)).reshape(f.shape) ** 2
    t2 = np.abs(force_ratios(track, flat)[1]).reshape(f.shape) ** 2
    out = {"centres": centres, "speeds": v, "interaction": np.empty((v.size, centres.size)),
           "transmitted": np.empty((v.size, centres.size))}
    for i, vv in enumerate(v):
        mov = np.abs(moving_interaction_force(track, wheel, flat, float(vv), 1.0,
                                              method)).reshape(f.shape) ** 2
        out["interaction"][i] = 10 * np.log10((mov * weights).sum(1) / (stat * weights).sum(1))
        ratio = (mov * t2 * weights).sum(1) / (stat * t2 * weights).sum(1)
        out["transmitted"][i] = 10 * np.log10(ratio)
    return out
