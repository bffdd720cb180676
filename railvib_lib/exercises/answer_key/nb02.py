"""The lecturer's answers to notebook 02's exercises (not in the student edition)."""

import numpy as np
import sympy as sp

import railvib_lib as rv
from railvib_lib.symbols import E_r, I_r, k1, k2

from .._nb02 import _GRID, _WHEEL_LOAD, _crossings, _gap, beta, heavy_sleeper, undamped
from ._provide import provide


def _point_receptance():
    """X_r(0)/F of Eqs. (9)-(10), from the derivation chain."""
    from railvib_lib import derivation

    return derivation.chain().point_receptance




def _edges(track):
    return _crossings(_GRID, _gap(track, _GRID))


provide("02.1", expected=_point_receptance,
        solution=lambda: -1 / (2 * E_r * I_r * k1 * k2 * (k1 + k2)),
        wrong=(lambda: sp.Eq(sp.Symbol("C1"), -1 / (2 * E_r * I_r * k1 * k2 * (k1 + k2))),
               lambda: -1 / (2 * E_r * I_r * k1 * k2),
               lambda: 1 / (2 * E_r * I_r * k1 * k2 * (k1 + k2)),      # the printed Eq. (6)'s sign
               lambda: -1 / (E_r * I_r * k1 * k2 * (k1 + k2)),         # the whole load F
               lambda: -1 / (2 * E_r * I_r * k1 * k2 * (k1 - k2))))    # k1 - k2

provide("02.2", solution=lambda: 3.0 * np.pi / (4.0 * beta(undamped())),
        wrong=(lambda: 2.5, lambda: np.pi / beta(undamped())))

provide("02.3", solution=lambda: _WHEEL_LOAD / (4.0 * beta(undamped())) / 1e3,
        wrong=(lambda: _WHEEL_LOAD / (4.0 * beta(undamped())),          # in N m, not kN m
               lambda: -_WHEEL_LOAD / (4.0 * beta(undamped())) / 1e3,   # a sign: not |M|
               lambda: 26.0))

provide("02.4", solution=lambda: 2.0 * np.pi / 2.5369,
        wrong=(lambda: 2.4, lambda: 2.0 * np.pi / 2.5369 / (2.0 * np.pi)))

provide("02.5", solution=lambda: np.array([37.271, 70.747, 154.713]),
        wrong=(lambda: np.array([37.3, 70.7, 154.7])[::-1],
               lambda: _edges(rv.Track(rv.CHN60, rv.Layer(50e6, 0.25), 400.0,
                                       rv.Layer(30e6, 0.25))),
               lambda: _edges(heavy_sleeper(pad=100e6))))
