"""Exercises of notebook 02 (waves in the rail, Eqs. 5-11): the checks, and no answer.

A numeric reference is computed from the library (``railvib_lib.track``) when the check runs; a
formula is compared with reference values at sample points. The model solutions and the
reference expressions are in ``answer_key/nb02.py`` (not in the student edition). Nothing heavy
runs at import time.
"""

import numpy as np

import railvib_lib as rv

from ._core import register

_WHEEL_LOAD = 100e3  # N, the static wheel load of exercise 02.3


def undamped(pad=100e6, mass=300.0, bearing=25e6):
    """A booted-sleeper track without damping (by default the paper's, with the rail pad)."""
    return rv.Track(rv.CHN60, rv.Layer(pad), mass, rv.Layer(bearing))


def beta(track):
    """beta = (k_f(0) / 4 E_r I_r)^(1/4) of ``track`` (1/m), from the library's k_f."""
    kf0 = float(rv.foundation_stiffness(track, 0.0).real)
    return (kf0 / (4.0 * track.rail.bending_stiffness)) ** 0.25


def _bisect(fn, lo, hi):
    """The root of ``fn`` between ``lo`` and ``hi`` (scipy's brentq, imported when first used)."""
    from scipy.optimize import brentq

    return float(brentq(fn, lo, hi, xtol=1e-12))


def _curvature(track, h):
    """2 (X_r(h) - X_r(0)) / h^2 (1/(N m)): the finite-difference curvature per newton of the
    library's static deflection of ``track``, with the step ``h`` (m)."""
    x = rv.rail_receptance(track, 0.0, np.array([0.0, h])).real
    return 2.0 * (x[1] - x[0]) / h**2


def _gap(track, f):
    """m_r omega^2 - Re k_f (N/m²) of ``track`` at the frequencies ``f`` (Hz): a curve."""
    m_r = track.rail.mass_per_length
    return m_r * (2.0 * np.pi * np.asarray(f)) ** 2 - np.real(rv.foundation_stiffness(track, f))


def _crossings(x, y):
    """The x at which the samples y change sign, by linear interpolation between samples."""
    i = np.nonzero(np.sign(y[:-1]) != np.sign(y[1:]))[0]
    return x[i] - y[i] * (x[i + 1] - x[i]) / (y[i + 1] - y[i])


#: The frequencies (Hz) on which 02.5's sign changes are looked for: 0.01 Hz steps to 600 Hz.
_GRID = np.linspace(0.05, 600.0, 60000)


def heavy_sleeper(pad=50e6, mass=400.0, loss_factor=0.25):
    """Exercise 02.5's track: a 400 kg/m booted sleeper on a 50 MN/m² pad, eta = 0.25.

    Not one of the paper's four tracks, whose band edges the lecture prints.
    """
    return rv.Track(rv.CHN60, rv.Layer(pad, loss_factor), mass, rv.Layer(25e6, loss_factor))


def single_mass_guesses(tr):
    """A wrong answer: sqrt(k_b/rho_l), sqrt((k_p+k_b)/rho_l), sqrt(k_p/m_r), over 2 pi (Hz)."""
    kp, kb, rho = tr.pad.stiffness, tr.bearing.stiffness, tr.mass
    m_r = tr.rail.mass_per_length
    return np.sqrt([kb / rho, (kp + kb) / rho, kp / m_r]) / (2.0 * np.pi)


# ---------------------------------------------------------------- 02.1: the point receptance
# (The printed sign of Eq. (6), the whole load F in the shear condition and k1 - k2 for k1 + k2
# are typical mistakes too: must-fail answers kept in the answer key; the hint names them.)
register("02.1", "core", "derivation", "X_r(0)/F from Eqs. (9) and (6)",
         symbols=("E_r", "I_r", "k1", "k2"), quantity=("X_r(0)/F", "alpha"),
         hint="write the two conditions of Eq. (6) at z = 0+ on Eq. (9), with the sign derived "
              "in Sect. 2 (not the printed one) and half the load on each half of the rail; "
              "solve them for C1 and C2 and factorise the determinant; evaluate Eq. (9) at z = 0 "
              "and divide by F; the library's k1, k2 or any symbols with those names work",
         written=True)

# ---------------------------------------------------------------- 02.2: the static deflection, zero
register("02.2", "warm-up", "numeric", "where the static deflection first crosses zero",
         reference=lambda: _bisect(  # the library's static deflection changes sign
             lambda zz: float(np.real(rv.rail_receptance(undamped(), 0.0, zz))), 1.0, 4.0),
         mistakes=((lambda: 1.0 / beta(undamped()),
                    "this is 1/beta, where the envelope e^(-beta z) has fallen to 1/e: the "
                    "deflection crosses zero further out"),
                   (lambda: np.pi / (2.0 * beta(undamped())),
                    "this is where cos(beta z) alone vanishes: the deflection has cos + sin"),
                   (lambda ref: ref / 4.0 ** 0.25,
                    "beta is too large by 4^(1/4): the 4 of 4 E_r I_r is missing")),
         unit="m", rtol=1e-3,
         hint="find the first distance from the load at which the bracket (cos + sin) of the "
              "Winkler deflection vanishes, on the undamped track of the statement")

# ---------------------------------------------------------------- 02.3: the static bending moment
register("02.3", "warm-up", "numeric", "bending moment under a static 100 kN wheel",
         # E_r I_r |X_r''(0)| F by finite differences of the library's static deflection (X_r is
         # even: the O(h) error, from the jump of the shear force, goes with one Richardson step)
         reference=lambda: float(abs(undamped().rail.bending_stiffness
                                     * (2.0 * _curvature(undamped(), 1e-3)
                                        - _curvature(undamped(), 2e-3))) * _WHEEL_LOAD / 1e3),
         mistakes=((lambda ref: 2.0 * ref,
                    "this carries the whole wheel load in the shear condition: each half of the "
                    "rail carries F/2"),
                   (lambda ref: ref / 1e3,
                    "this is in MN m; the answer is in kN m")),
         unit="kN m", rtol=2e-3,  # three significant figures
         hint="differentiate the static deflection twice at the load (Eqs. (9)-(10) with the "
              "0 Hz wavenumbers, or the Winkler curve), and multiply by E_r I_r and by the load",
         written=True)

# ---------------------------------------------------------------- 02.4: the wavelength at 400 Hz
register("02.4", "core", "numeric", "wavelength of the bending wave at 400 Hz",
         reference=lambda: float(2.0 * np.pi / abs(rv.wavenumbers(
             rv.paper_track("booted_sleeper", "rail_pad"), 400.0)[1].imag)),
         mistakes=((lambda ref: ref / (2.0 * np.pi),
                    "this is 1/|Im k|, a turn of the phase by one radian: a wavelength is a full "
                    "turn"),
                   (lambda: 2.0 * np.pi / abs(rv.wavenumbers(rv.paper_track(), 400.0)[1].real),
                    "this uses Re k, the decay rate: the phase advances with Im k"),
                   (lambda: 2.0 * np.pi * (rv.CHN60.bending_stiffness / rv.CHN60.mass_per_length
                                           / (2.0 * np.pi * 400.0) ** 2) ** 0.25,
                    "this is the free rail's wavelength: Eq. (8) has k_f too")),
         unit="m", rtol=2e-3,  # three significant figures (damping moves it by 0.13 %)
         hint="find the four roots of Eq. (8) at 400 Hz with np.roots, keep the two that decay "
              "away from the load, and ask which of them is mostly a phase",
         written=True)

# ---------------------------------------------------------------- 02.5: another track's band edges
register("02.5", "stretch", "numeric",
         "propagation bands of a heavier booted sleeper on a 50 MN/m² pad",
         reference=lambda: _crossings(_GRID, _gap(heavy_sleeper(), _GRID)),
         mistakes=((lambda: _crossings(_GRID, _gap(rv.paper_track("booted_sleeper", "rail_pad"),
                                                    _GRID)),
                    "these are the paper's booted sleeper with the rail pad: use this "
                    "exercise's track"),
                   (lambda: _crossings(_GRID, _gap(rv.paper_track("booted_sleeper",
                                                                  "super_elastic"), _GRID)),
                    "these are the paper's booted sleeper with the super-elastic fastener: use "
                    "this exercise's track"),
                   (lambda: _crossings(_GRID, _gap(heavy_sleeper(mass=300.0), _GRID)),
                    "this is the paper's 300 kg/m sleeper: this one has 400 kg/m"),
                   (lambda: single_mass_guesses(heavy_sleeper()),
                    "these are the single-mass estimates: the edges are where m_r omega^2 = "
                    "Re k_f, with both masses"),
                   (lambda: _crossings(_GRID, _gap(heavy_sleeper(loss_factor=0.0), _GRID)),
                    "these are the undamped edges: give both layers the loss factor 0.25")),
         unit="Hz", rtol=5e-4, atol=0.05,  # to 0.1 Hz, as the statement asks
         hint="where m_r omega^2 - Re k_f changes sign on the damped track of the statement, "
              "below 600 Hz, in ascending order: band_edges of Sect. 6, or a fine grid and "
              "scipy.optimize.brentq",
         written=True)
