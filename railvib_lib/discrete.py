"""Beyond the paper: a rail on discrete sleepers, as an Euler or a Timoshenko beam.

Method: Green's-function superposition (Heckl's method). The rail is a free
infinite beam whose Green's function G(x) is known in closed form; each sleeper
is a point support of dynamic stiffness K_s(omega) (the pad in series with the
sleeper mass on its bearing, the discrete analogue of Eq. (4)). With the
support forces -K_s w(x_n) as unknowns, the rail displacement is

    w(x) = G(x - a) F - sum_n G(x - x_n) K_s w(x_n),

and putting x = x_m gives an N x N linear system, (I + G_ss K_s) w_s = G_sa F.

Why this method: it is exact for the beam model (no mesh, no truncation of
the rail: the rail is infinite and only the number of sleepers is finite), it
works unchanged for Euler and Timoshenko beams (only G changes), the matrix is
small (one unknown per sleeper) and symmetric, so reciprocity holds by
construction, and it vectorises over frequency.

Low frequencies and 0 Hz. A free rail has no static stiffness: G grows like
omega^(-3/2) as omega -> 0 while the answer stays finite, so the system above
cancels huge numbers (at 1e-8 Hz it has no correct digit left). There the
Green's function is split as G(x) = c0 + c2 x^2 + R(x), where only c0 and c2
grow and R has a finite static limit, |x|^3 / (12 E I) (- |x| / (2 kappa G A)
for the Timoshenko rail). c0 and c2 x^2 span the functions 1, x, x^2, so their
part of the sums is carried by three extra unknowns (mu_0 + mu_1 x + mu_2 x^2)
and three extra equations; as omega -> 0 these become the static equilibrium of
the rail: the support forces add up to the load (sum_n P_n = F), their moment
about the load vanishes, and mu_0 + mu_1 x is the rail's rigid-body motion.
This route is used below s L_max = 10 (s the free rail's wavenumber, L_max the
longest distance involved), the ordinary one above (each is the more accurate
one on its side, both to about 1e-11 there), and at 0 Hz it gives the
static answer: a beam on N elastic supports.

Per rail, as in the paper: pad and bearing stiffnesses are per support (N/m),
the sleeper mass is the mass per rail (half a sleeper), kg.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ._validation import (as_frequencies, as_positions, check_count, check_finite_result, check_non_negative,
                          check_positive, is_real_number, show)
from .parameters import Layer, Rail, Track
from .beams import (beam_green, check_beam, decaying_pair, free_green_parts, regular_green, static_free_green_parts,
                    timoshenko_pair)

__all__ = [
    "DiscreteTrack",
    "discrete_rail_receptance",
    "discrete_transmitted_force",
    "periodic_transmitted_force",
    "free_beam_green",
    "support_stiffness",
    "smeared",
    "pinned_pinned_frequency",
    "timoshenko_wavenumbers",
]

#: The low-frequency route is used where (free rail's wavenumber) x (longest distance) <= this.
_LOW_FREQUENCY_SL = 10.0
#: ... and its exact static limit where that product is below this (the terms left out are of this order).
_STATIC_SL = 1e-24
#: The largest stiffness-like term (|k_p|, |k_b|, M omega^2 in N/m; m_r omega^2 in N/m^2) accepted:
#: the formulas multiply a few such terms, so this keeps them far below the overflow of double
#: precision (about 1.8e308). A real track is below about 1e12.
_RANGE_LIMIT = 1e70


def _check_rail(rail) -> Rail:
    if not isinstance(rail, Rail):
        raise ValueError(f"rail must be a Rail (e.g. railvib_lib.CHN60); got rail = {show(rail)}.")
    return rail


def _check_discrete(track) -> "DiscreteTrack":
    if not isinstance(track, DiscreteTrack):
        raise ValueError("track must be a DiscreteTrack (a rail on discrete sleepers, e.g. "
                         f"DiscreteTrack(CHN60, Layer(60e6), 180.0, Layer(15e6), 0.6)); got track = {show(track)}.")
    return track


@dataclass(frozen=True)
class DiscreteTrack:
    """A rail on N discrete supports (sleepers), per rail.

    Parameters
    ----------
    rail : Rail
        The rail.
    pad : Layer
        Rail pad of one support; stiffness in N/m (per support, not per metre).
    sleeper_mass : float
        Sleeper mass per rail (half a sleeper), kg. A finite real number >= 0 of any
        numeric type (int, float, numpy, Fraction); not bool.
    bearing : Layer
        Bearing (boot or ballast) under one support, N/m.
    spacing : float
        Sleeper spacing L, m. > 0.
    n_sleepers : int, optional
        Number of sleepers N, odd (default 241); any integer type, not bool or float.
        They stand at x_n = (n - (N-1)/2) L, n = 0..N-1, so the middle one is at x = 0.

    Raises
    ------
    ValueError
        For a bad parameter (named in the message).
    """

    rail: Rail
    pad: Layer
    sleeper_mass: float
    bearing: Layer
    spacing: float
    n_sleepers: int = 241

    def __post_init__(self):
        _check_rail(self.rail)
        for attr in ("pad", "bearing"):
            if not isinstance(getattr(self, attr), Layer):
                raise ValueError(f"{attr} must be a Layer (stiffness per support, N/m, e.g. Layer(60e6, 0.25)); "
                                 f"got {attr} = {show(getattr(self, attr))}.")
        object.__setattr__(self, "sleeper_mass",
                           check_non_negative("sleeper_mass", self.sleeper_mass, "kg per rail, half a sleeper"))
        object.__setattr__(self, "spacing", check_positive("spacing", self.spacing, "m"))
        n = check_count("n_sleepers", self.n_sleepers, minimum=1, what="sleepers")
        if n % 2 == 0:
            raise ValueError(
                "n_sleepers must be an odd whole number >= 1, so that a sleeper stands under x = 0; "
                f"got n_sleepers = {show(n)}.")
        object.__setattr__(self, "n_sleepers", n)

    @property
    def positions(self) -> np.ndarray:
        """Sleeper positions x_n, m."""
        n = np.arange(self.n_sleepers)
        return (n - (self.n_sleepers - 1) / 2) * self.spacing


# --------------------------------------------------------------------------- the support
def _support_terms(track: DiscreteTrack, f1: np.ndarray, result: str):
    """omega^2, and K_s = beta / alpha as a pair scaled to stay finite, on a 1-D grid.

    alpha = (k_p + d) / nu, beta = k_p d / nu with d = k_b - M omega^2 and nu = max(|k_p|, |d|):
    alpha = 0 is the blocked sleeper (K_s infinite), beta = 0 no support (K_s = 0).
    """
    with np.errstate(all="ignore"):
        w2 = (2.0 * np.pi * f1) ** 2
        kp = np.asarray(track.pad.dynamic_stiffness(f1), dtype=complex).reshape(f1.shape)
        kb = np.asarray(track.bearing.dynamic_stiffness(f1), dtype=complex).reshape(f1.shape)
        inertia = track.sleeper_mass * w2
        for what, values, hint in (
            ("the pad's dynamic stiffness |k_p|", np.abs(kp), f"the pad stiffness = {show(track.pad.stiffness)} N/m"),
            ("the bearing's dynamic stiffness |k_b|", np.abs(kb),
             f"the bearing stiffness = {show(track.bearing.stiffness)} N/m"),
            ("the sleeper's inertia M omega^2", inertia,
             f"the sleeper_mass = {show(track.sleeper_mass)} kg or the frequency"),
            ("the rail's inertia m_r omega^2", track.rail.mass_per_length * w2, "the frequency"),
        ):
            bad = ~(values <= _RANGE_LIMIT)
            if np.any(bad):
                i = int(np.argmax(bad))
                raise ValueError(
                    f"{result} cannot be computed at f = {show(f1[i])} Hz: {what} = {float(values[i]):.3g} is beyond "
                    f"the {_RANGE_LIMIT:.0e} this model can compute without overflowing; {hint} is out of range "
                    "(a real track is below about 1e12 N/m, and the model is meant for frequencies up to a few kHz).")
        d = kb - inertia
        nu = np.maximum(np.abs(kp), np.abs(d))
        nu = np.where(nu > 0, nu, 1.0)
        alpha = kp / nu + d / nu
        beta = kp * (d / nu)
    return w2, kp, kb, alpha, beta


def support_stiffness(track: DiscreteTrack, f) -> np.ndarray:
    """Dynamic stiffness of one support seen by the rail, N/m.

    K_s = k_p (k_b - M omega^2) / (k_p + k_b - M omega^2): the pad in series
    with the sleeper mass M on its bearing (the discrete form of Eq. 4).

    Parameters
    ----------
    track : DiscreteTrack
        The track.
    f : float or array_like
        Frequency in Hz (>= 0), scalar or 1-D.

    Returns
    -------
    numpy.ndarray of complex
        K_s in N/m, shape of ``f``.

    Raises
    ------
    ValueError
        For bad input, or at the blocked-mass frequency of an undamped support,
        M omega^2 = k_p + k_b, where K_s is infinite (the discrete receptance has
        a finite limit there: the rail is held at the sleepers).
    """
    _check_discrete(track)
    f = as_frequencies(f)
    f1 = np.atleast_1d(f)
    w2, kp, kb, alpha, beta = _support_terms(track, f1, "the support stiffness")
    with np.errstate(all="ignore"):
        ks = np.where(alpha == 0, np.inf, beta / np.where(alpha == 0, 1.0, alpha))
    if np.any(alpha == 0):
        i = int(np.argmax(alpha == 0))
        check_finite_result(
            "the support stiffness", ks, f1,
            f"the undamped sleeper is exactly at its blocked resonance, k_p + k_b = M omega^2 = "
            f"{float(track.sleeper_mass * w2[i]):.6g} N/m: it resonates between the pad and the bearing and holds "
            "the rail still, so K_s is infinite. Give the pad or the bearing a loss factor (e.g. loss_factor=0.25), "
            "or move the frequency slightly")
    return ks.reshape(f.shape)[()] if f.ndim == 0 else ks


# --------------------------------------------------------------------------- the free rail
def timoshenko_wavenumbers(rail: Rail, f):
    """The two decaying (or outgoing) wavenumbers of a free Timoshenko beam, 1/m.

    With w = W e^{kx}, phi = Phi e^{kx} in
    -rho A omega^2 w = kappa G A (w'' - phi') + q and
    -rho I omega^2 phi = E I phi'' + kappa G A (w' - phi),
    the dispersion relation is a quadratic in s = k^2:
    E I kappa G A s^2 + omega^2 (E I rho A + rho I kappa G A) s + rho A omega^2 (rho I omega^2 - kappa G A) = 0.

    Parameters
    ----------
    rail : Rail
        The rail (its shear modulus, shear coefficient and loss factor are used).
    f : float or array_like
        Frequency in Hz (>= 0), scalar or 1-D.

    Returns
    -------
    k1, k2 : numpy.ndarray of complex
        k_j = -sqrt(s_j), Re k_j <= 0. A purely imaginary one (undamped rail) is
        the outgoing wave, the limit of the damped root as the loss factor tends to
        0: for the free rail always -i|k| (both waves, also above the cut-off
        frequency sqrt(kappa G A / rho I) / 2 pi, carry energy in the direction of
        their phase). Shape of ``f``.

    Raises
    ------
    ValueError
        For bad input, or a frequency so large that omega^2 overflows.
    """
    _check_rail(rail)
    f = as_frequencies(f)
    with np.errstate(all="ignore"):
        w2 = (2 * np.pi * f) ** 2
        k1, k2 = timoshenko_pair(rail, w2, rail.mass_per_length * w2)
    name = "the Timoshenko wavenumber"
    check_finite_result(name, k1 + k2, f, _overflow_reason(rail))
    return k1, k2


def _overflow_reason(rail: Rail) -> str:
    return (f"the numbers overflow: the frequency, or one of the rail's properties (E = {show(rail.youngs_modulus)} "
            f"Pa, G = {show(rail.shear_modulus)} Pa, rho = {show(rail.density)} kg/m^3, A = {show(rail.area)} m^2, "
            f"I = {show(rail.second_moment)} m^4), is far outside the range of a real rail")


def _free_wavenumbers(rail: Rail, w2: np.ndarray, beam: str):
    """k1, k2 of the free beam (Re k <= 0), no validation."""
    if beam == "euler":
        return decaying_pair(rail.mass_per_length * w2 / rail.complex_bending_stiffness)
    return timoshenko_pair(rail, w2, rail.mass_per_length * w2)


def _too_far(rail: Rail, w2: float, far: float, beam: str) -> str | None:
    """The reason why G is not finite if the distance ``far`` is too large for its phase, else None."""
    with np.errstate(all="ignore"):
        k = np.array(_free_wavenumbers(rail, np.array([w2]), beam))[:, 0]
        lost = (k.real * far > -745.0) & (np.abs(k.imag) * far > 1e15)
    if not np.any(lost):
        return None
    return (f"a distance of {show(far)} m along the rail is too large: the rail is undamped (or nearly), so its "
            "bending wave has not decayed there, and the wave's phase there, "
            f"{float(np.max(np.abs(k.imag[lost]))) * far:.3g} rad, is lost in rounding")


def _free_green(rail: Rail, w2: np.ndarray, ax, beam: str) -> np.ndarray:
    """G(|x|) of the free beam, no validation; w2 (nf,), ax any shape."""
    return beam_green(rail, w2, rail.mass_per_length * w2, ax, beam)


def free_beam_green(rail: Rail, f, x, beam: str = "euler") -> np.ndarray:
    """Receptance of a free infinite beam: displacement at x for a unit force at 0, m/N.

    Euler: G(x) = -(e^{-s|x|} + i e^{-i s|x|}) / (4 E I s^3), s = (rho A omega^2 / E I)^{1/4}
    (Cremer & Heckl; Eqs. 9-10 with k_f = 0). Timoshenko: G = A1 e^{k1|x|} + A2 e^{k2|x|}
    with phi(0+) = 0 and the shear force -F/2 at 0+.

    Parameters
    ----------
    rail : Rail
        The beam.
    f : float or array_like
        Frequencies, Hz, > 0; scalar or 1-D. A free rail has no static receptance: it
        would move as a rigid body. As f -> 0 the receptance grows without bound,
        G -> -(1 + i) / (4 E I s^3), like f^(-3/2); it is returned as long as it is
        a floating-point number (down to about 1e-200 Hz).
    x : float or array_like
        Distance from the load, m: finite numbers, a number or an array of any shape
        (0-D, 1-D, 2-D, ...). The response is symmetric in x.
    beam : {"euler", "timoshenko"}

    Returns
    -------
    numpy.ndarray of complex
        Receptance in m/N, shape ``f.shape + x.shape``: element ``[i, j, k]`` is at ``f[i]``
        and ``x[j, k]``; a numpy scalar for a number f and a number x.

    Raises
    ------
    ValueError
        For bad input; at f = 0 (no static receptance); where the result overflows
        (f so small that it exceeds the largest floating-point number, or absurd inputs).
    """
    _check_rail(rail)
    check_beam(beam)
    f = as_frequencies(f)
    x = as_positions(x, name="position x", any_shape=True)
    if np.any(f <= 0):
        raise ValueError("the free-beam Green's function needs frequencies f > 0 Hz: a free rail has no static "
                         "receptance (it would move as a rigid body); got f = 0 Hz.")
    f1 = np.atleast_1d(f)
    with np.errstate(all="ignore"):
        w2 = (2 * np.pi * f1) ** 2
        g = _free_green(rail, w2, np.abs(x), beam)
    bad = ~np.isfinite(g)
    if np.any(bad):
        i = int(np.argwhere(bad)[0][0])
        reason = _too_far(rail, w2[i], float(np.max(np.abs(x))), beam)
        if reason is None and f1[i] < 1.0:
            reason = ("a free infinite rail has no static receptance: its receptance grows without bound as f -> 0 "
                      "(like f^(-3/2)), and at this frequency it exceeds the largest floating-point number "
                      "(or omega^2 is too small to be represented)")
        check_finite_result("the free-beam receptance", g, f1, reason or _overflow_reason(rail))
    g = g.reshape(f.shape + x.shape)
    return g[()] if g.ndim == 0 else g


# --------------------------------------------------------------------------- the discrete track
def _load_position(load_at) -> float:
    if is_real_number(load_at):  # any real number type, e.g. Fraction
        load_at = float(load_at)
    a = as_positions(load_at, name="load position load_at")
    if a.ndim != 0:
        raise ValueError("load_at must be a single position along the rail, m (one load; for several loads call "
                         f"discrete_rail_receptance once per position); got load_at = {show(load_at)}.")
    return float(a)


def _ordinary_solve(rail, beam, w2, alpha, beta, xn, a, x1, idx, lags, spacing):
    """The Green's-function system with the full G: (alpha I + beta G_ss) y = G_sa, P = beta y."""
    n = len(xn)
    g = _free_green(rail, w2, lags, beam)  # (nc, N)
    gss = g[:, idx]  # (nc, N, N), symmetric Toeplitz
    gsa = _free_green(rail, w2, np.abs(xn - a), beam)  # (nc, N)
    system = alpha[:, None, None] * np.eye(n) + beta[:, None, None] * gss
    y = np.linalg.solve(system, gsa[..., None])[..., 0]
    gxa = _free_green(rail, w2, np.abs(x1 - a), beam)  # (nc, nx)
    gxs = _free_green(rail, w2, np.abs(x1[:, None] - xn[None, :]), beam)  # (nc, nx, N)
    return gxa - np.einsum("fxn,fn->fx", gxs, beta[:, None] * y)


def _low_frequency_solve(rail, beam, w2, static, alpha, beta, xn, a, x1, idx, lags, spacing):
    """The same system with G = c0 + c2 x^2 + R(x) (module notes): finite down to and at 0 Hz.

    Unknowns y (N) and mu (3), with w_s = alpha y, P = beta y, U = [1, xi, xi^2], xi = (x - a) / ell:
        (alpha I + beta R_ss) y + U mu = R_sa
        beta 1^T y - mu_2 / c2'                       = 1     (force balance as omega -> 0)
        beta xi^T y + mu_1 / (2 c2')                   = 0     (moment about the load)
        tau beta (xi^2)^T y - (c2'/c0) mu_0 + mu_2     = 0     (mu_2 -> 0)
    with c2' = c2 ell^2, tau = c2'^2 / c0; X(x) = R(x - a) - sum_n R(x - x_n) P_n - U(x) mu.
    """
    n, nc = len(xn), len(w2)
    parts = free_green_parts(rail, np.where(static, 1.0, w2), beam)
    still = static_free_green_parts(rail, nc, beam)
    parts = [np.where(static, s, p) for p, s in zip(parts, still)]
    inv_c2, c2_c0, c2sq_c0 = parts[5:]
    ell = max(float(np.max(np.abs(xn - a))), float(np.max(np.abs(x1 - a))), spacing)
    xi = (xn - a) / ell
    u = np.stack([np.ones(n), xi, xi * xi], axis=1)  # (N, 3)
    rss = regular_green(parts, lags)[:, idx]
    rsa = regular_green(parts, np.abs(xn - a))
    m = np.zeros((nc, n + 3, n + 3), dtype=complex)
    m[:, :n, :n] = alpha[:, None, None] * np.eye(n) + beta[:, None, None] * rss
    m[:, :n, n:] = u
    # the three constraint rows, scaled to the size of the first block (m/N)
    scale = 1.0 / (np.abs(beta) + np.abs(inv_c2) / ell**2)
    m[:, n, :n] = (scale * beta)[:, None]
    m[:, n, n + 2] = -scale * inv_c2 / ell**2
    m[:, n + 1, :n] = (scale * beta)[:, None] * xi
    m[:, n + 1, n + 1] = scale * inv_c2 / (2 * ell**2)
    m[:, n + 2, :n] = (scale * c2sq_c0 * ell**4 * beta)[:, None] * xi * xi
    m[:, n + 2, n] = -scale * c2_c0 * ell**2
    m[:, n + 2, n + 2] = scale
    rhs = np.zeros((nc, n + 3), dtype=complex)
    rhs[:, :n] = rsa
    rhs[:, n] = scale
    sol = np.linalg.solve(m, rhs[..., None])[..., 0]
    y, mu = sol[:, :n], sol[:, n:]
    xix = (x1 - a) / ell
    rxa = regular_green(parts, np.abs(x1 - a))  # (nc, nx)
    rxs = regular_green(parts, np.abs(x1[:, None] - xn[None, :]))  # (nc, nx, N)
    rigid = mu[:, 0:1] + mu[:, 1:2] * xix + mu[:, 2:3] * xix * xix
    return rxa - np.einsum("fxn,fn->fx", rxs, beta[:, None] * y) - rigid


#: Memory for one block of the N x N solves (bytes): the chunk of frequencies shrinks to fit it.
_SOLVE_BUDGET = 512 * 2**20
#: Above this, even one frequency's N x N system is refused (bytes).
_SOLVE_LIMIT = 2 * 2**30
_BYTES_PER_ENTRY = 56  # a complex N x N system, its factorisation and the Green's matrix


def _fit_chunk(chunk: int, n: int) -> int:
    """The number of frequencies solved together: ``chunk``, or fewer to fit
    :data:`_SOLVE_BUDGET`; a ValueError naming ``n_sleepers`` if one frequency alone is too big."""
    per_frequency = _BYTES_PER_ENTRY * n * n
    if per_frequency > _SOLVE_LIMIT:
        raise ValueError(
            f"n_sleepers = {n} is too many for this machine's memory: the track's {n} x {n} system "
            f"takes about {per_frequency / 2**30:.2f} GB for each frequency (the limit is "
            f"{_SOLVE_LIMIT / 2**30:.0f} GB). A few hundred sleepers are enough for a long track "
            "(the decay rate's 66 spans need 135; the default is 241).")
    return max(1, min(chunk, _SOLVE_BUDGET // per_frequency))


def discrete_rail_receptance(track: DiscreteTrack, f, x=None, load_at=0.0, beam: str = "euler",
                             chunk: int = 32) -> np.ndarray:
    """Rail receptance of a discretely supported track, m/N (Green's-function superposition).

    Parameters
    ----------
    track : DiscreteTrack
        The track.
    f : float or array_like
        Frequencies, Hz, >= 0; scalar or 1-D. 0 Hz gives the static answer (the rail
        as a beam on N elastic supports K_s(0) = k_p k_b / (k_p + k_b)), and the
        receptance is continuous down to it.
    x : float or array_like, optional
        Where the displacement is wanted, m; default: at the load.
    load_at : float, optional
        Position of the harmonic point load, m: a single finite number (a list or
        array, even of one element, is refused). 0 is above the middle sleeper,
        ``spacing / 2`` mid-span.
    beam : {"euler", "timoshenko"}
        The rail's beam theory.
    chunk : int, optional
        Frequencies solved together (memory: chunk x N^2 complex numbers); a whole
        number >= 1 of any integer type.

    Returns
    -------
    numpy.ndarray of complex
        Shape of ``f`` for a scalar (or default) x; ``f.shape + x.shape`` for an array x.

    Raises
    ------
    ValueError
        For bad input; at 0 Hz if the supports have no static stiffness (k_p or
        k_b = 0); where the result is not finite.

    Notes
    -----
    The N x N system is solved for blocks of ``chunk`` frequencies at once
    (batched LAPACK); there is no loop over single frequencies. Below
    s L_max = 10 (s = (m_r omega^2 / E I)^(1/4), L_max the longest distance
    between sleepers, load and response points) the Green's function's terms that
    grow without bound as omega -> 0 are taken out and carried by three extra
    unknowns (see the module's notes), so the answer is accurate down to 0 Hz.
    At the blocked-mass frequency of an undamped support (K_s infinite) the rail
    is held at the sleepers: that limit is returned.
    """
    _check_discrete(track)
    check_beam(beam)
    chunk = check_count("chunk", chunk, minimum=1, what="frequencies solved together")
    f = as_frequencies(f)
    a = _load_position(load_at)
    xs = as_positions(a if x is None else x, name="position x")
    f1 = np.atleast_1d(f)
    x1 = np.atleast_1d(xs)
    name = "the discrete rail receptance"
    rail = track.rail
    xn = track.positions
    n = len(xn)
    chunk = _fit_chunk(chunk, n)
    w2, kp, kb, alpha, beta = _support_terms(track, f1, name)
    if np.any((f1 == 0) & (beta == 0)):
        raise ValueError(
            f"{name} has no static value at 0 Hz: the supports have no static stiffness (K_s(0) = k_p k_b / (k_p + "
            f"k_b) = 0 with k_p = {show(track.pad.stiffness)} N/m and k_b = {show(track.bearing.stiffness)} N/m), "
            "so nothing carries a static load and the free rail would move as a rigid body. Give the pad and the "
            "bearing a stiffness > 0, or use frequencies > 0.")
    lags = np.arange(n) * track.spacing
    idx = np.abs(np.arange(n)[:, None] - np.arange(n)[None, :])
    with np.errstate(all="ignore"):
        span = max(lags[-1], float(np.max(np.abs(x1 - a))), float(np.max(np.abs(x1[:, None] - xn[None, :]))),
                   float(np.max(np.abs(xn - a))), track.spacing)
        k1, k2 = _free_wavenumbers(rail, w2, beam)
        sl = np.maximum(np.abs(k1), np.abs(k2)) * span
        low = ~(sl > _LOW_FREQUENCY_SL)  # also where sl is NaN: the low route then reports it
        static = (f1 == 0) | (sl < _STATIC_SL)
        out = np.empty((len(f1), len(x1)), dtype=complex)
        if n == 1 and np.any(static):
            # one sleeper: statically the rail may turn about it as a rigid body. A load right above it has no
            # moment, so the rail sinks by F / K_s(0) and stays level; a load beside it has no static answer.
            if a != xn[0]:
                raise ValueError(
                    f"{name} has no static value for a rail on a single sleeper with the load beside it (load_at = "
                    f"{show(a)} m): the load's moment about the sleeper turns the rail as a rigid body, without "
                    "limit as f -> 0. Use n_sleepers >= 3, a load at 0, or frequencies > 0.")
            out[static] = (alpha[static] / beta[static])[:, None]
            low = low & ~static
        for route, mask in ((_ordinary_solve, ~low & ~(static & (n == 1))), (_low_frequency_solve, low)):
            where = np.flatnonzero(mask)
            for start in range(0, len(where), chunk):
                j = where[start:start + chunk]
                extra = (static[j],) if route is _low_frequency_solve else ()
                try:
                    out[j] = route(rail, beam, w2[j], *extra, alpha[j], beta[j], xn, a, x1, idx, lags, track.spacing)
                except np.linalg.LinAlgError:
                    out[j] = np.nan
    if not np.all(np.isfinite(out)):
        i = int(np.argwhere(~np.isfinite(out))[0][0])
        ks = show(beta[i] / alpha[i]) if alpha[i] != 0 else "infinite"
        reason = _too_far(rail, w2[i], span, beam) or (
            f"the numbers overflow or the linear system is singular at these inputs (f = {show(f1[i])} Hz, K_s = {ks} "
            f"N/m, spacing = {show(track.spacing)} m, n_sleepers = {n}, E I = {rail.bending_stiffness:.6g} N m^2, "
            f"m_r = {rail.mass_per_length:.6g} kg/m): one of them is far outside the range of a real track")
        check_finite_result(name, out, f1, reason)
    result = out
    if xs.ndim == 0:
        result = result[:, 0]
    if f.ndim == 0:
        result = result[0]
    return result


def smeared(track: DiscreteTrack) -> Track:
    """The continuous :class:`Track` with the same properties per metre (Fig. 1 of the paper).

    k_p / L, M / L and k_b / L (and the viscous damping / L); loss factors are kept.
    """
    _check_discrete(track)
    L = track.spacing

    def per_metre(layer: Layer) -> Layer:
        if layer.stiffness_function is not None:
            g = layer.stiffness_function
            return Layer.from_function(lambda f, g=g: np.asarray(g(f)) / L, label=layer.label)
        return Layer(layer.stiffness / L, layer.loss_factor, layer.viscous_damping / L, label=layer.label)

    return Track(track.rail, per_metre(track.pad), track.sleeper_mass / L, per_metre(track.bearing),
                 name=f"smeared ({L:g} m spacing)")


def pinned_pinned_frequency(rail: Rail, spacing: float, beam: str = "euler") -> float:
    """Pinned-pinned frequency of one span: the rail's first mode with nodes at two sleepers, Hz.

    Euler: (pi/L)^2 sqrt(E I / m) / 2pi. Timoshenko: the lower root in omega^2 of
    the dispersion relation with k^2 = -(pi/L)^2 (the mode sin(pi x / L) satisfies
    simple supports exactly). Undamped values (the rail's loss factor is ignored).

    Raises
    ------
    ValueError
        For bad input, or if the frequency overflows (an absurd spacing or rail).
    """
    _check_rail(rail)
    check_beam(beam)
    L = check_positive("spacing", spacing, "m")
    wave = math.pi / L
    kk = wave * wave  # (a product, not **2: no OverflowError)
    ei, m = rail.bending_stiffness, rail.mass_per_length
    if beam == "euler":
        f = kk * math.sqrt(ei / m) / (2 * math.pi)
    else:
        gak = rail.shear_coefficient * rail.shear_modulus * rail.area
        ri = rail.density * rail.second_moment
        # omega^4 - (r + g1 + g2) omega^2 + e g2 = 0 (the dispersion relation divided by rho A rho I), with
        # e = (E I / rho A) kk^2 (Euler), r = (E I / rho I) kk, g1 = (kGA / rho A) kk, g2 = kGA / rho I;
        # the lower root as 2 e g2 / (B (1 + sqrt(1 - 4 e g2 / B^2))): no cancellation, no overflow of B^2.
        e = (ei / m) * kk * kk
        big = (ei / ri) * kk + (gak / m) * kk + gak / ri
        if not (math.isfinite(e) and math.isfinite(big) and big > 0):
            f = math.inf
        else:
            x = 4.0 * (e / big) * (gak / ri / big)
            w2 = 2.0 * (e / big) * (gak / ri) / (1.0 + math.sqrt(max(1.0 - x, 0.0)))
            f = math.sqrt(w2) / (2 * math.pi)
    if not math.isfinite(f):
        raise ValueError(f"the pinned-pinned frequency overflows for spacing = {show(spacing)} m and this rail "
                         f"(E = {show(rail.youngs_modulus)} Pa, rho = {show(rail.density)} kg/m^3): the spacing is "
                         "too small, or the rail far outside the range of a real rail.")
    return f


# --------------------------------------------------------------------------- the force into the structure
def discrete_transmitted_force(track: DiscreteTrack, f, load_at=0.0, beam: str = "euler",
                               chunk: int = 32) -> np.ndarray:
    """Total force into the structure per unit load on the rail, F_b / F, of a discrete track.

    The sum over the N sleepers of their bearing forces, the discrete form of Eqs. (11)-(12):

        F_b = sum_n K_b X_s(z_n),   X_s(z_n) = K_p X_r(z_n) / (K_p + K_b - M omega^2),

    with K_p, M and K_b per support and X_r(z_n) the rail's displacement at sleeper n
    (Green's-function superposition, as in :func:`discrete_rail_receptance`). The continuous
    counterpart is ``force_ratios(smeared(track), f)[1]``; |F_b / F| is the paper's force
    transmissibility T_F of Eq. (13).

    Parameters
    ----------
    track : DiscreteTrack
        The track (stiffnesses per support in N/m, sleeper mass per rail in kg).
    f : float or array_like
        Frequencies, Hz, >= 0; scalar or 1-D. At 0 Hz the whole static load reaches the
        ground: F_b / F = 1 (up to the load carried beyond the last sleeper, nil for a
        long row).
    load_at : float, optional
        Position of the harmonic point load, m: 0 is above the middle sleeper,
        ``spacing / 2`` mid-span. A single finite number.
    beam : {"euler", "timoshenko"}
        The rail's beam theory.
    chunk : int, optional
        Frequencies solved together (memory: chunk x N^2 complex numbers).

    Returns
    -------
    numpy.ndarray of complex
        F_b / F, dimensionless (downward positive, as F), shape of ``f``.

    Raises
    ------
    ValueError
        For bad input, as :func:`discrete_rail_receptance`; where the result is not finite.

    Notes
    -----
    Above s L_max = 10 the N x N system (alpha I + beta G_ss) y = G_sa of
    :func:`discrete_rail_receptance` is solved here for blocks of ``chunk`` frequencies
    (batched LAPACK, no loop over single frequencies), and with X_r(z_n) = alpha y_n the
    bearing forces are K_b K_p y_n / nu (alpha = (K_p + K_b - M omega^2) / nu): finite also
    at the blocked frequency of an undamped support, where the rail is held at the
    sleepers. Below it, where that system loses accuracy, the rail's displacements at the
    sleepers come from :func:`discrete_rail_receptance`, which is exact down to 0 Hz (except
    exactly at a blocked frequency, where the ordinary system is solved).
    """
    _check_discrete(track)
    check_beam(beam)
    chunk = check_count("chunk", chunk, minimum=1, what="frequencies solved together")
    f = as_frequencies(f)
    a = _load_position(load_at)
    f1 = np.atleast_1d(f)
    name = "the discrete transmitted force"
    rail, xn = track.rail, track.positions
    n = len(xn)
    chunk = _fit_chunk(chunk, n)
    w2, kp, kb, alpha, beta = _support_terms(track, f1, name)
    out = np.empty(len(f1), dtype=complex)
    with np.errstate(all="ignore"):
        d = kb - track.sleeper_mass * w2
        scale = np.maximum(np.abs(kp), np.abs(d))                   # nu of _support_terms
        per_y = kb * kp / np.where(scale > 0, scale, 1.0)           # bearing force per unit y_n
        span = max(float(n - 1) * track.spacing, float(np.max(np.abs(xn - a))), track.spacing)
        k1, k2 = _free_wavenumbers(rail, w2, beam)
        # the low-frequency route gives X_r at the sleepers, which vanishes at an undamped support's
        # blocked frequency (alpha = 0): there the ordinary route's y is used instead
        low = ~(np.maximum(np.abs(k1), np.abs(k2)) * span > _LOW_FREQUENCY_SL) & (alpha != 0)
        if np.any(low):
            at_sleepers = discrete_rail_receptance(track, f1[low], x=xn, load_at=a, beam=beam, chunk=chunk)
            factor = kb[low] * kp[low] / (kp[low] + d[low])          # K_b X_s / X_r at a sleeper
            out[low] = (factor[:, None] * at_sleepers).sum(axis=1)
        lags = np.arange(n) * track.spacing
        idx = np.abs(np.arange(n)[:, None] - np.arange(n)[None, :])
        where = np.flatnonzero(~low)
        for start in range(0, len(where), chunk):
            j = where[start:start + chunk]
            gss = _free_green(rail, w2[j], lags, beam)[:, idx]                  # (nc, N, N)
            gsa = _free_green(rail, w2[j], np.abs(xn - a), beam)                # (nc, N)
            system = alpha[j, None, None] * np.eye(n) + beta[j, None, None] * gss
            try:
                y = np.linalg.solve(system, gsa[..., None])[..., 0]
                out[j] = per_y[j] * y.sum(axis=1)
            except np.linalg.LinAlgError:
                out[j] = np.nan
    if not np.all(np.isfinite(out)):
        i = int(np.argmax(~np.isfinite(out)))
        reason = _too_far(rail, w2[i], span, beam) or (
            f"the numbers overflow or the linear system is singular at these inputs (f = {show(f1[i])} Hz, "
            f"spacing = {show(track.spacing)} m, n_sleepers = {n}): one of them is far outside the range of a "
            "real track")
        check_finite_result(name, out, f1, reason)
    return out[0] if f.ndim == 0 else out


def _lattice_sum(k, spacing, a):
    """sum over all integers m of e^{k |m L - a|} for 0 <= a <= L (Re k < 0): two geometric series."""
    q = np.exp(k * spacing)
    return (np.exp(-k * a) * q + np.exp(k * a)) / (1.0 - q)


def periodic_transmitted_force(track: DiscreteTrack, f, load_at=0.0, beam: str = "euler") -> np.ndarray:
    """F_b / F of the infinite periodic track (N -> infinity), in closed form, complex.

    On an infinite row of equal supports, summing the superposition
    X_r(z_m) = g(z_m - a) F - sum_n g(z_m - z_n) K_s X_r(z_n) over all m gives, for the sum
    S = sum_m X_r(z_m) of the rail's displacements at the sleepers,

        S = F G_a / (1 + K_s G_0),   G_a = sum_m g(mL - a),   G_0 = sum_m g(mL),

    because sum_m g(z_m - z_n) = G_0 for every sleeper n. With g = c_1 e^{k_1|z|} + c_2 e^{k_2|z|}
    (the free rail) the lattice sums are geometric series. The force into the structure is
    F_b = K_b K_p / (K_p + K_b - M omega^2) S. No linear system, no truncation of the row:
    the limit of :func:`discrete_transmitted_force` as ``n_sleepers`` grows.

    Parameters
    ----------
    track : DiscreteTrack
        The track; its ``n_sleepers`` is not used (the row is infinite).
    f : float or array_like
        Frequencies, Hz, >= 0; scalar or 1-D. At 0 Hz F_b / F = 1 (all the load reaches the
        ground).
    load_at : float, optional
        Load position, m (0: above a sleeper; ``spacing / 2``: mid-span); any real number
        (the track is periodic).
    beam : {"euler", "timoshenko"}
        The rail's beam theory.

    Returns
    -------
    numpy.ndarray of complex
        F_b / F, dimensionless, shape of ``f``.

    Raises
    ------
    ValueError
        For bad input, or where the result is not finite (an undamped rail exactly where the
        free rail's wave fits a whole number of times into a span, e^{kL} = 1).

    Notes
    -----
    The amplitudes c_1, c_2 are obtained from the free-beam receptance at 0 and L
    (:func:`free_beam_green`) and the wavenumbers, so the closed form uses the same free rail
    as the Green's-function superposition. The lattice sums converge for a damped rail
    (Re k < 0); for an undamped one they are taken as the limit of a vanishing rail loss
    factor.
    """
    _check_discrete(track)
    check_beam(beam)
    f = as_frequencies(f)
    a = abs(math.remainder(_load_position(load_at), track.spacing))   # 0 <= a <= L/2
    f1 = np.atleast_1d(f)
    out = np.ones(len(f1), dtype=complex)                             # 0 Hz: F_b = F
    name = "the periodic transmitted force"
    moving = f1 > 0
    if np.any(moving):
        fm = f1[moving]
        w2, kp, kb, alpha, beta = _support_terms(track, fm, name)
        spacing = track.spacing
        with np.errstate(all="ignore"):
            k1, k2 = _free_wavenumbers(track.rail, w2, beam)
            g0, gl = np.moveaxis(free_beam_green(track.rail, fm, np.array([0.0, spacing]), beam), -1, 0)
            q1, q2 = np.exp(k1 * spacing), np.exp(k2 * spacing)
            c1 = (gl - g0 * q2) / (q1 - q2)                           # g = c1 e^{k1|z|} + c2 e^{k2|z|}
            c2 = g0 - c1
            g_a = c1 * _lattice_sum(k1, spacing, a) + c2 * _lattice_sum(k2, spacing, a)
            g_0 = c1 * _lattice_sum(k1, spacing, 0.0) + c2 * _lattice_sum(k2, spacing, 0.0)
            d = kb - track.sleeper_mass * w2
            scale = np.maximum(np.abs(kp), np.abs(d))
            out[moving] = kb * kp / np.where(scale > 0, scale, 1.0) * g_a / (alpha + beta * g_0)
        check_finite_result(name, out[moving], fm,
                            "the free rail's wave fits a whole number of times into a span of an undamped rail, "
                            "or the numbers overflow: give the rail a loss factor (e.g. 0.02)")
    return out[0] if f.ndim == 0 else out
