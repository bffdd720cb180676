"""Exercises of notebook 02 (waves in the rail, Eqs. 5-11).

Expected values are computed here from the library (``railvib_lib.track`` and the
derivation chain), never from the notebook's own cells. Nothing heavy runs at
import time: every value is computed lazily, inside the lambdas.
"""

import numpy as np

import railvib_lib as rv

from ..symbols import E_r, I_r, k1, k2
from ._core import register

_WHEEL_LOAD = 100e3  # N, the static wheel load of exercise 02.3


def _undamped():
    """The booted-sleeper track with the rail pad, without damping (as in the notebook)."""
    return rv.Track(rv.CHN60, rv.Layer(100e6), 300.0, rv.Layer(25e6))


def _static_decay_length():
    """1/|Re k1| at 0 Hz on the undamped track, from the library's wavenumbers (m)."""
    kk1, _ = rv.wavenumbers(_undamped(), 0.0)
    return float(1.0 / abs(kk1.real))


def _static_deflection_mm():
    """Deflection under a 100 kN static wheel load, from the library's receptance (mm)."""
    return float(_WHEEL_LOAD * rv.rail_receptance(_undamped(), 0.0).real * 1e3)


def _point_receptance():
    """X_r(0)/F of Eqs. (9)-(10), from the derivation chain."""
    from .. import derivation

    return derivation.chain().point_receptance


def _wavelength_400():
    """Wavelength of the propagating wave (k2) at 400 Hz, damped booted sleeper + rail pad (m)."""
    _, kk2 = rv.wavenumbers(rv.paper_track("booted_sleeper", "rail_pad"), 400.0)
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


def _super_elastic_crossings():
    return _sign_changes(rv.paper_track("booted_sleeper", "super_elastic"))


def _single_mass_guesses():
    """A plausible wrong answer: sqrt(k_b/rho_l), sqrt((k_p+k_b)/rho_l), sqrt(k_p/m_r) over 2 pi."""
    tr = rv.paper_track("booted_sleeper", "super_elastic")
    kp, kb, rho = tr.pad.stiffness, tr.bearing.stiffness, tr.mass
    m_r = tr.rail.mass_per_length
    return np.sqrt([kb / rho, (kp + kb) / rho, kp / m_r]) / (2.0 * np.pi)


register("02.1", "warm-up", "numeric", "decay length of the static deflection",
         expected=_static_decay_length,
         solution=lambda: 1.0 / (20e6 / (4.0 * rv.CHN60.bending_stiffness)) ** 0.25,
         wrong=(lambda: (20e6 / (4.0 * rv.CHN60.bending_stiffness)) ** 0.25,        # beta, not 1/beta
                lambda: 1.0 / (20e6 / rv.CHN60.bending_stiffness) ** 0.25),         # the 4 forgotten
         unit="m", rtol=1e-2,
         hint="the envelope is exp(-beta z) with beta = |Re k1| = (k_f(0)/(4 E_r I_r))^(1/4); "
              "it falls by e over 1/beta")

register("02.2", "core", "derivation", "X_r(0)/F from Eqs. (9) and (6)",
         expected=_point_receptance,
         solution=lambda: -1 / (2 * E_r * I_r * k1 * k2 * (k1 + k2)),
         wrong=(lambda: 1 / (2 * E_r * I_r * k1 * k2 * (k1 + k2)),                 # printed Eq. (6)
                lambda: -1 / (E_r * I_r * k1 * k2 * (k1 + k2)),                    # F instead of F/2
                lambda: -1 / (2 * E_r * I_r * k1 * k2 * (k1 - k2))),
         hint="solve X_r'(0+) = 0 and E_r I_r X_r'''(0+) = F/2 for C1, C2 (sympy.solve), put them "
              "into Eq. (9) at z = 0, divide by F and simplify")

register("02.3", "warm-up", "numeric", "static deflection under a 100 kN wheel",
         expected=_static_deflection_mm,
         solution=lambda: _WHEEL_LOAD * (20e6 / (4.0 * rv.CHN60.bending_stiffness)) ** 0.25
         / (2.0 * 20e6) * 1e3,
         wrong=(lambda: _static_deflection_mm() * 1e-3,                            # in m, not mm
                lambda: -_static_deflection_mm(),                                   # printed Eq. (6)
                lambda: 2.0 * _static_deflection_mm()),                             # F beta / k_f(0)
         unit="mm", rtol=1e-2,
         hint="X(0) = F beta / (2 k_f(0)) with F = 100e3 N; give the answer in millimetres")

register("02.4", "core", "numeric", "wavelength of the bending wave at 400 Hz",
         expected=_wavelength_400,
         solution=lambda: 2.0 * np.pi / 2.5369,
         wrong=(lambda: 1.0 / abs(rv.wavenumbers(rv.paper_track(), 400.0)[1].imag),   # no 2 pi
                lambda: 2.0 * np.pi / abs(rv.wavenumbers(rv.paper_track(), 400.0)[1].real)),
         unit="m", rtol=1e-2,
         hint="keep the root with the smaller decay rate |Re k|; its wavelength is 2 pi / |Im k|")

register("02.5", "stretch", "numeric", "propagation bands of the super-elastic booted-sleeper track",
         expected=_super_elastic_crossings,
         solution=lambda: np.array([41.75, 63.22, 100.95]),
         wrong=(lambda: _sign_changes(rv.paper_track("booted_sleeper", "rail_pad")),
                _single_mass_guesses,
                lambda: _super_elastic_crossings()[::-1]),
         unit="Hz", rtol=5e-3,
         hint="three frequencies in Hz, ascending, where m_r omega^2 - Re k_f changes sign on the "
              "damped track (eta = 0.25); find them with a fine grid and scipy.optimize.brentq")
