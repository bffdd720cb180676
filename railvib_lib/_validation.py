"""Input checks shared by the whole library.

Every check raises a :class:`ValueError` whose message names the parameter,
shows the offending value and says in plain words what a valid value is.
"""

from __future__ import annotations

import math
from numbers import Real

import numpy as np

__all__ = [
    "check_positive",
    "check_non_negative",
    "as_frequencies",
    "as_positions",
    "check_finite_result",
]


def _is_real_number(value) -> bool:
    return isinstance(value, (Real, np.floating, np.integer)) and not isinstance(value, bool)


def check_positive(name: str, value, unit: str = "") -> float:
    """Return ``value`` as a float, or raise if it is not a finite number > 0."""
    unit_txt = f" {unit}" if unit else ""
    if not _is_real_number(value) or not math.isfinite(float(value)) or float(value) <= 0.0:
        raise ValueError(
            f"{name} must be a finite number greater than zero{unit_txt and ' (in' + unit_txt + ')'}; "
            f"got {name} = {value!r}."
        )
    return float(value)


def check_non_negative(name: str, value, unit: str = "") -> float:
    """Return ``value`` as a float, or raise if it is not a finite number >= 0."""
    unit_txt = f" {unit}" if unit else ""
    if not _is_real_number(value) or not math.isfinite(float(value)) or float(value) < 0.0:
        raise ValueError(
            f"{name} must be a finite number that is zero or positive"
            f"{unit_txt and ' (in' + unit_txt + ')'}; got {name} = {value!r}."
        )
    return float(value)


def as_frequencies(f) -> np.ndarray:
    """Frequencies in Hz as a float array (scalar or 1-D), checked to be finite and >= 0."""
    arr = np.asarray(f, dtype=float)
    if arr.ndim > 1:
        raise ValueError(
            f"frequency f must be a number or a 1-D array of frequencies in Hz; "
            f"got an array of shape {arr.shape}."
        )
    bad = ~np.isfinite(arr) | (arr < 0.0)
    if np.any(bad):
        first = arr[bad].flat[0] if arr.ndim else float(arr)
        raise ValueError(
            f"frequency f must be zero or positive and finite (in Hz); got f = {first!r} Hz. "
            "0 Hz is allowed and gives the static answer."
        )
    return arr


def as_positions(z) -> np.ndarray:
    """Positions along the rail in m, as a float array, checked to be finite."""
    arr = np.asarray(z, dtype=float)
    if arr.ndim > 1:
        raise ValueError(
            f"position z must be a number or a 1-D array of positions in m; got shape {arr.shape}."
        )
    if not np.all(np.isfinite(arr)):
        first = arr[~np.isfinite(arr)].flat[0] if arr.ndim else float(arr)
        raise ValueError(f"position z must be a finite distance along the rail (in m); got z = {first!r}.")
    return arr


def check_finite_result(name: str, values: np.ndarray, f: np.ndarray) -> np.ndarray:
    """Raise instead of silently returning inf or NaN.

    Only an undamped track can produce a non-finite response: exactly at one of its
    resonances the amplitude of an undamped system is unbounded.
    """
    finite = np.isfinite(values)
    if not np.all(finite):
        idx = np.argwhere(~finite)[0]
        f_flat = np.broadcast_to(f, values.shape[: f.ndim]) if f.ndim else f
        f_bad = float(f_flat[tuple(idx[: f.ndim])]) if f.ndim else float(f)
        raise ValueError(
            f"{name} is unbounded at f = {f_bad!r} Hz: the track has no damping there and this "
            "frequency is exactly one of its resonances. Give the pad or the bearing a loss "
            "factor (e.g. loss_factor=0.25) or move the frequency slightly."
        )
    return values
