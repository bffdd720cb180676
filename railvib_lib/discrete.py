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

Per rail, as in the paper: pad and bearing stiffnesses are per support (N/m),
the sleeper mass is the mass per rail (half a sleeper), kg.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ._validation import as_frequencies, as_positions, check_finite_result, check_positive
from .parameters import Layer, Rail, Track
from .beams import beam_green, check_beam, timoshenko_pair

__all__ = [
    "DiscreteTrack",
    "discrete_rail_receptance",
    "free_beam_green",
    "support_stiffness",
    "smeared",
    "pinned_pinned_frequency",
    "timoshenko_wavenumbers",
]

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
        Sleeper mass per rail (half a sleeper), kg. >= 0.
    bearing : Layer
        Bearing (boot or ballast) under one support, N/m.
    spacing : float
        Sleeper spacing L, m. > 0.
    n_sleepers : int, optional
        Number of sleepers N, odd (default 241). They stand at
        x_n = (n - (N-1)/2) L, n = 0..N-1, so the middle one is at x = 0.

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
        if not isinstance(self.rail, Rail):
            raise ValueError(f"rail must be a Rail (e.g. railvib_lib.CHN60); got rail = {self.rail!r}.")
        for attr in ("pad", "bearing"):
            if not isinstance(getattr(self, attr), Layer):
                raise ValueError(f"{attr} must be a Layer (stiffness per support, N/m); got {attr} = {getattr(self, attr)!r}.")
        if not isinstance(self.sleeper_mass, (int, float)) or not math.isfinite(self.sleeper_mass) or self.sleeper_mass < 0:
            raise ValueError(
                f"sleeper_mass must be a finite mass >= 0 (kg per rail); got sleeper_mass = {self.sleeper_mass!r}.")
        object.__setattr__(self, "sleeper_mass", float(self.sleeper_mass))
        object.__setattr__(self, "spacing", check_positive("spacing", self.spacing, "m"))
        n = self.n_sleepers
        if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1 or n % 2 == 0:
            raise ValueError(
                "n_sleepers must be an odd whole number >= 1, so that a sleeper stands under x = 0; "
                f"got n_sleepers = {n!r}.")

    @property
    def positions(self) -> np.ndarray:
        """Sleeper positions x_n, m."""
        n = np.arange(self.n_sleepers)
        return (n - (self.n_sleepers - 1) / 2) * self.spacing


def support_stiffness(track: DiscreteTrack, f) -> np.ndarray:
    """Dynamic stiffness of one support seen by the rail, N/m.

    K_s = k_p (k_b - M omega^2) / (k_p + k_b - M omega^2): the pad in series
    with the sleeper mass M on its bearing (the discrete form of Eq. 4).
    """
    f = as_frequencies(f)
    w2 = (2 * np.pi * f) ** 2
    kp, kb = track.pad.dynamic_stiffness(f), track.bearing.dynamic_stiffness(f)
    with np.errstate(divide="ignore", invalid="ignore"):
        return kp * (kb - track.sleeper_mass * w2) / (kp + kb - track.sleeper_mass * w2)


def timoshenko_wavenumbers(rail: Rail, f):
    """The two decaying (or outgoing) wavenumbers of a free Timoshenko beam, 1/m.

    With w = W e^{kx}, phi = Phi e^{kx} in
    -rho A omega^2 w = kappa G A (w'' - phi') + q and
    -rho I omega^2 phi = E I phi'' + kappa G A (w' - phi),
    the dispersion relation is a quadratic in s = k^2:
    E I kappa G A s^2 + omega^2 (E I rho A + rho I kappa G A) s + rho A omega^2 (rho I omega^2 - kappa G A) = 0.

    Returns
    -------
    k1, k2 : numpy.ndarray of complex
        k_j = -sqrt(s_j), Re k_j <= 0; a purely imaginary one is taken as
        -i|k| (outgoing). Shape of ``f``.
    """
    f = as_frequencies(f)
    w2 = (2 * np.pi * f) ** 2
    return timoshenko_pair(rail, w2, rail.mass_per_length * w2)


def free_beam_green(rail: Rail, f, x, beam: str = "euler") -> np.ndarray:
    """Receptance of a free infinite beam: displacement at x for a unit force at 0, m/N.

    Euler: G(x) = -(e^{-s|x|} + i e^{-i s|x|}) / (4 E I s^3), s = (rho A omega^2 / E I)^{1/4}
    (Cremer & Heckl; Eqs. 9-10 with k_f = 0). Timoshenko: G = A1 e^{k1|x|} + A2 e^{k2|x|}
    with phi(0+) = 0 and the shear force -F/2 at 0+.

    Parameters
    ----------
    rail : Rail
        The beam.
    f : array_like
        Frequencies, Hz, > 0 (a free beam has no static receptance). Shape (nf,).
    x : array_like
        Distances, m; any shape. The result has shape ``f.shape + x.shape``.
    beam : {"euler", "timoshenko"}

    Returns
    -------
    numpy.ndarray of complex
    """
    check_beam(beam)
    f = as_frequencies(f)
    if np.any(f <= 0):
        raise ValueError("the free-beam Green's function needs frequencies f > 0 Hz: a free rail has no static "
                         "receptance (it would move as a rigid body).")
    w2 = (2 * np.pi * f) ** 2
    return beam_green(rail, w2, rail.mass_per_length * w2, np.abs(np.asarray(x, dtype=float)), beam)


def discrete_rail_receptance(track: DiscreteTrack, f, x=None, load_at=0.0, beam: str = "euler",
                             chunk: int = 32) -> np.ndarray:
    """Rail receptance of a discretely supported track, m/N (Green's-function superposition).

    Parameters
    ----------
    track : DiscreteTrack
        The track.
    f : float or array_like
        Frequencies, Hz, > 0; scalar or 1-D.
    x : float or array_like, optional
        Where the displacement is wanted, m; default: at the load.
    load_at : float, optional
        Position of the harmonic point load, m. 0 is above the middle sleeper,
        ``spacing / 2`` mid-span.
    beam : {"euler", "timoshenko"}
        The rail's beam theory.
    chunk : int, optional
        Frequencies solved together (memory: chunk x N^2 complex numbers).

    Returns
    -------
    numpy.ndarray of complex
        Shape of ``f`` for a scalar (or default) x; ``f.shape + x.shape`` for an array x.

    Notes
    -----
    The N x N system is solved for blocks of ``chunk`` frequencies at once
    (batched LAPACK); there is no loop over single frequencies.
    """
    if not isinstance(track, DiscreteTrack):
        raise ValueError(f"track must be a DiscreteTrack; got track = {track!r}.")
    check_beam(beam)
    f = as_frequencies(f)
    if np.any(f <= 0):
        raise ValueError("discrete_rail_receptance needs frequencies f > 0 Hz (the free-beam Green's function "
                         "has no static limit); got f = 0.")
    load_at = float(as_positions(load_at))
    xs = as_positions(load_at if x is None else x)
    f1 = np.atleast_1d(f)
    x1 = np.atleast_1d(xs)
    xn = track.positions
    n = len(xn)
    lags = np.arange(n) * track.spacing
    idx = np.abs(np.arange(n)[:, None] - np.arange(n)[None, :])
    out = np.empty((len(f1), len(x1)), dtype=complex)
    ks_all = support_stiffness(track, f1)
    eye = np.eye(n)
    for start in range(0, len(f1), chunk):
        fc = f1[start:start + chunk]
        ks = ks_all[start:start + chunk]
        g = free_beam_green(track.rail, fc, lags, beam)
        gss = g[:, idx]  # (nc, N, N), symmetric Toeplitz
        gsa = free_beam_green(track.rail, fc, xn - load_at, beam)  # (nc, N)
        system = eye + gss * ks[:, None, None]
        ws = np.linalg.solve(system, gsa[..., None])[..., 0]  # support displacements per unit load
        gxa = free_beam_green(track.rail, fc, x1 - load_at, beam)  # (nc, nx)
        gxs = free_beam_green(track.rail, fc, x1[:, None] - xn[None, :], beam)  # (nc, nx, N)
        out[start:start + chunk] = gxa - np.einsum("fxn,fn->fx", gxs, ks[:, None] * ws)
    result = out
    if xs.ndim == 0:
        result = result[:, 0]
    if f.ndim == 0:
        result = result[0]
    return check_finite_result("the discrete rail receptance", result, f)


def smeared(track: DiscreteTrack) -> Track:
    """The continuous :class:`Track` with the same properties per metre (Fig. 1 of the paper).

    k_p / L, M / L and k_b / L (and the viscous damping / L); loss factors are kept.
    """
    if not isinstance(track, DiscreteTrack):
        raise ValueError(f"track must be a DiscreteTrack; got track = {track!r}.")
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
    """
    check_beam(beam)
    L = check_positive("spacing", spacing, "m")
    kk = (math.pi / L) ** 2
    ei, m = rail.bending_stiffness, rail.mass_per_length
    if beam == "euler":
        return kk * math.sqrt(ei / m) / (2 * math.pi)
    gak = rail.shear_coefficient * rail.shear_modulus * rail.area
    ra, ri = m, rail.density * rail.second_moment
    # omega^4 (ra ri) - omega^2 (kk (ei ra + ri gak) + ra gak) + ei gak kk^2 = 0
    a, b, c = ra * ri, -(kk * (ei * ra + ri * gak) + ra * gak), ei * gak * kk**2
    w2 = (-b - math.sqrt(b * b - 4 * a * c)) / (2 * a)
    return math.sqrt(w2) / (2 * math.pi)
