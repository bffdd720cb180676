"""Exercises of notebook 02 (waves in the rail, Eqs. 5-11): the checks, and no answer.

A numeric reference is computed from the library (``railvib_lib.track``) when the check runs; a
formula is compared with reference values at sample points. The model solutions and the
reference expressions are in ``answer_key/nb02.py`` (not in the student edition). Nothing heavy
runs at import time.
"""

import numpy as np

import railvib_lib as rv

from ..symbols import E_r, I_r, k1, k2
from ._core import register

_WHEEL_LOAD = 100e3  # N, the static wheel load of exercise 02.3


def undamped(pad=100e6, mass=300.0, bearing=25e6):
    """A booted-sleeper track without damping (by default the paper's, with the rail pad)."""
    return rv.Track(rv.CHN60, rv.Layer(pad), mass, rv.Layer(bearing))


def beta(track):
    """beta = (k_f(0) / 4 E_r I_r)^(1/4) of ``track`` (1/m), from the library's k_f."""
    kf0 = float(rv.foundation_stiffness(track, 0.0).real)
    return (kf0 / (4.0 * track.rail.bending_stiffness)) ** 0.25


def _static_first_zero(track):
    """First z > 0 where the library's static deflection of ``track`` is zero (m)."""
    from scipy.optimize import brentq

    def shape(zz):
        return float(np.real(rv.rail_receptance(track, 0.0, zz)))

    return float(brentq(shape, 1.0, 4.0, xtol=1e-12))


def _static_moment_knm(track, load):
    """|M(0)| = E_r I_r |X_r''(0)| under a static wheel ``load`` (N) on ``track`` (kN m).

    X_r''(0) by finite differences of the library's static deflection: X_r is even, so
    2 (X_r(h) - X_r(0)) / h^2 = X_r''(0) + O(h) (the O(h) term comes from the jump of the
    shear force under the load); one Richardson step removes it.
    """
    def second(h):
        x = rv.rail_receptance(track, 0.0, np.array([0.0, h])).real
        return 2.0 * (x[1] - x[0]) / h**2

    h = 2e-3
    curvature = 2.0 * second(h / 2.0) - second(h)  # per newton
    return float(abs(track.rail.bending_stiffness * curvature) * load / 1e3)


def _wavelength(track, f):
    """Wavelength of the propagating wave (the library's k2) on ``track`` at ``f`` Hz (m)."""
    _, kk2 = rv.wavenumbers(track, f)
    return float(2.0 * np.pi / abs(kk2.imag))


def _sign_changes(track, f_max=600.0):
    """Frequencies (Hz) where m_r omega^2 - Re k_f changes sign, by bisection on a fine grid."""
    from scipy.optimize import brentq

    m_r = track.rail.mass_per_length

    def gap(f):
        return m_r * (2.0 * np.pi * f) ** 2 - float(np.real(rv.foundation_stiffness(track, f)))

    grid = np.linspace(0.05, f_max, 6000)
    g = m_r * (2.0 * np.pi * grid) ** 2 - rv.foundation_stiffness(track, grid).real
    change = np.nonzero(np.sign(g[:-1]) != np.sign(g[1:]))[0]
    return np.array([brentq(gap, grid[i], grid[i + 1], xtol=1e-9) for i in change])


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


# ---------------------------------------------------------------- 02.1: the static deflection, zero
register("02.1", "warm-up", "numeric", "where the static deflection first crosses zero",
         reference=lambda: _static_first_zero(undamped()),
         mistakes=((lambda: 1.0 / beta(undamped()),
                    "this is 1/beta, where the envelope e^(-beta z) has fallen to 1/e: the "
                    "deflection crosses zero further out"),
                   (lambda: np.pi / (2.0 * beta(undamped())),
                    "this is where cos(beta z) alone vanishes: the deflection has cos + sin"),
                   (lambda ref: ref / 4.0 ** 0.25,
                    "beta is too large by 4^(1/4): the 4 of 4 E_r I_r is missing")),
         unit="m", rtol=1e-3,
         hint="find the first distance from the load at which the bracket (cos + sin) of the "
              "Winkler deflection vanishes, on the undamped track; give it in m")

# ---------------------------------------------------------------- 02.2: the point receptance
register("02.2", "core", "derivation", "X_r(0)/F from Eqs. (9) and (6)",
         symbols=("E_r", "I_r", "k1", "k2"), quantity=("X_r(0)/F", "alpha"),
         mistakes=((lambda: 1 / (2 * E_r * I_r * k1 * k2 * (k1 + k2)),
                    "the sign is that of the printed Eq. (6), right at z = 0-, not at 0+"),
                   (lambda: -1 / (E_r * I_r * k1 * k2 * (k1 + k2)),
                    "this carries the whole load F: each half of the rail carries F/2"),
                   (lambda: -1 / (2 * E_r * I_r * k1 * k2 * (k1 - k2)),
                    "k1 + k2 became k1 - k2: recheck the factorisation of the determinant")),
         hint="write the two conditions of Eq. (6) at z = 0+ on Eq. (9), solve them for C1 and "
              "C2, evaluate Eq. (9) at z = 0 and divide by F; the library's k1, k2 or any "
              "symbols with those names work",
         written=True)

# ---------------------------------------------------------------- 02.3: the static bending moment
register("02.3", "warm-up", "numeric", "bending moment under a static 100 kN wheel",
         reference=lambda: _static_moment_knm(undamped(), _WHEEL_LOAD),
         mistakes=((lambda ref: 2.0 * ref,
                    "this carries the whole wheel load in the shear condition: each half of the "
                    "rail carries F/2"),
                   (lambda ref: ref / 1e3,
                    "this is in MN m; the answer is in kN m")),
         unit="kN m", rtol=2e-3,  # three significant figures
         hint="differentiate the static deflection twice at the load (Eqs. (9)-(10) with the "
              "0 Hz wavenumbers, or the Winkler curve), multiply by E_r I_r and by the load in N, "
              "and give |M| in kN m",
         written=True)

# ---------------------------------------------------------------- 02.4: the wavelength at 400 Hz
register("02.4", "core", "numeric", "wavelength of the bending wave at 400 Hz",
         reference=lambda: _wavelength(rv.paper_track("booted_sleeper", "rail_pad"), 400.0),
         mistakes=((lambda: 1.0 / abs(rv.wavenumbers(rv.paper_track(), 400.0)[1].imag),
                    "this is 1/|Im k|, a turn of the phase by one radian: a wavelength is a full "
                    "turn"),
                   (lambda: 2.0 * np.pi / abs(rv.wavenumbers(rv.paper_track(), 400.0)[1].real),
                    "this uses Re k, the decay rate: the phase advances with Im k")),
         unit="m", rtol=2e-3,  # three significant figures (damping moves it by 0.13 %)
         hint="find the four roots of Eq. (8) at 400 Hz with np.roots, keep the two that decay "
              "away from the load, and ask which of them is mostly a phase; give its wavelength "
              "in m",
         written=True)

# ---------------------------------------------------------------- 02.5: another track's band edges
register("02.5", "stretch", "numeric",
         "propagation bands of a heavier booted sleeper on a 50 MN/m² pad",
         reference=lambda: _sign_changes(heavy_sleeper()),
         mistakes=((lambda: _sign_changes(rv.paper_track("booted_sleeper", "rail_pad")),
                    "these are the paper's booted sleeper with the rail pad: use this "
                    "exercise's track"),
                   (lambda: _sign_changes(rv.paper_track("booted_sleeper", "super_elastic")),
                    "these are the paper's booted sleeper with the super-elastic fastener: use "
                    "this exercise's track"),
                   (lambda: _sign_changes(heavy_sleeper(mass=300.0)),
                    "this is the paper's 300 kg/m sleeper: this one has 400 kg/m"),
                   (lambda: single_mass_guesses(heavy_sleeper()),
                    "these are the single-mass estimates: the edges are where m_r omega^2 = "
                    "Re k_f, with both masses"),
                   (lambda: _sign_changes(heavy_sleeper(loss_factor=0.0)),
                    "these are the undamped edges: give both layers the loss factor 0.25")),
         unit="Hz", rtol=5e-4, atol=0.05,  # to 0.1 Hz, as the statement asks
         hint="three frequencies in Hz, ascending, where m_r omega^2 - Re k_f changes sign on the "
              "damped track of the statement below 600 Hz: band_edges of Sect. 6, or a fine grid "
              "and scipy.optimize.brentq",
         written=True)
