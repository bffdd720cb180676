"""Input checks shared by the whole library.

Every check raises a :class:`ValueError` whose message names the parameter,
shows the offending value in plain numbers and says in plain words what a
valid value is.

What counts as a number: any real number type (``int``, ``float``,
``numpy.integer``, ``numpy.floating``, ``fractions.Fraction``, ...). Refused, with
a ValueError: ``bool``, strings, ``None``, complex numbers, dates and times, and
masked arrays (their mask would be ignored).
"""

from __future__ import annotations

import math
from decimal import Decimal
from numbers import Integral, Rational, Real

import numpy as np

__all__ = [
    "show",
    "is_real_number",
    "check_positive",
    "check_non_negative",
    "check_count",
    "real_array",
    "as_frequencies",
    "as_positions",
    "check_finite_result",
]


def show(value) -> str:
    """A value as a student would write it: ``-1.0``, ``nan``, ``[1.0, 2.0]``, ``'abc'``, ``None``."""
    if isinstance(value, np.ma.MaskedArray):  # (np.ma.masked is one too: its [()] is itself)
        return "a masked value" if value.ndim == 0 else f"a masked array of shape {value.shape}"
    if isinstance(value, (Integral, np.integer)) and not isinstance(value, (bool, np.bool_)):
        digits = str(abs(int(value)))
        if len(digits) > 17:  # beyond floating point: 10**400 as 1.000e+400, not 401 digits
            sign = "-" if int(value) < 0 else ""
            return f"{sign}{digits[0]}.{digits[1:4]}e+{len(digits) - 1}"
    if isinstance(value, (bool, np.bool_)):
        return str(bool(value))
    if isinstance(value, (complex, np.complexfloating)):
        return repr(complex(value))
    if isinstance(value, (np.datetime64, np.timedelta64)):
        return str(value)
    if isinstance(value, (Integral, np.integer)):
        return str(int(value))
    if isinstance(value, (Real, np.floating)):
        try:
            return repr(float(value))
        except OverflowError:  # Fraction(10**400, 3): beyond floating point, as 3.333e+399
            if isinstance(value, Rational):
                return f"{Decimal(value.numerator) / Decimal(value.denominator):.3e}"
            return repr(value)
    if isinstance(value, np.ndarray):
        if value.ndim == 0:
            return show(value[()])
        if value.size <= 6:
            return "[" + ", ".join(show(v) for v in value.ravel()) + "]"
        return f"an array of shape {value.shape}"
    if isinstance(value, (list, tuple)) and len(value) <= 6:
        return "[" + ", ".join(show(v) for v in value) + "]"
    return repr(value)


def is_real_number(value) -> bool:
    """True for a real number of any type (Python, numpy, fractions), False for bool, str, complex..."""
    return isinstance(value, (Real, np.floating, np.integer)) and not isinstance(value, (bool, np.bool_))


def _unit_text(unit: str) -> str:
    return f" (in {unit})" if unit else ""


def _as_float(value) -> float:
    """float(value), or inf for a number too large for floating point (10**400)."""
    try:
        return float(value)
    except OverflowError:
        return math.inf if value > 0 else -math.inf


def check_positive(name: str, value, unit: str = "") -> float:
    """Return ``value`` as a float, or raise if it is not a finite number > 0."""
    if not is_real_number(value) or not math.isfinite(_as_float(value)) or _as_float(value) <= 0.0:
        raise ValueError(
            f"{name} must be a finite number greater than zero{_unit_text(unit)}; got {name} = {show(value)}."
        )
    return float(value)


def check_non_negative(name: str, value, unit: str = "") -> float:
    """Return ``value`` as a float, or raise if it is not a finite number >= 0."""
    if not is_real_number(value) or not math.isfinite(_as_float(value)) or _as_float(value) < 0.0:
        raise ValueError(
            f"{name} must be a finite number that is zero or positive{_unit_text(unit)}; "
            f"got {name} = {show(value)}."
        )
    return float(value)


def check_count(name: str, value, minimum: int = 1, maximum: int | None = None, what: str = "") -> int:
    """Return ``value`` as an int, or raise if it is not a whole number in [minimum, maximum].

    Accepts any integer type (``int``, ``numpy.int64``, ...) and a float with no fractional part
    is refused (``48.0`` is most likely a mistake for a count). ``what`` says what is counted.
    """
    ok = isinstance(value, (Integral, np.integer)) and not isinstance(value, (bool, np.bool_))
    if ok:
        value = int(value)
        ok = value >= minimum and (maximum is None or value <= maximum)
    if not ok:
        upper = f" and at most {maximum}" if maximum is not None else ""
        counted = f" ({what})" if what else ""
        raise ValueError(
            f"{name} must be a whole number of at least {minimum}{upper}{counted}; got {name} = {show(value)}."
        )
    return value


def real_array(name: str, value, unit: str = "", what: str = "a number or a 1-D array of numbers",
               any_shape: bool = False) -> np.ndarray:
    """``value`` as a float array (0-d or 1-D; any shape with ``any_shape``), refusing
    types that are not real numbers.

    Refused with a ValueError naming ``name``: None, bool, strings, complex, dates and times,
    objects, masked arrays and arrays of more than one dimension (unless ``any_shape``, which
    accepts arrays of any number of dimensions). NaN and inf pass (the caller decides about them).
    """
    if isinstance(value, np.ma.MaskedArray):
        raise ValueError(f"{name} must be plain numbers, not a masked array (its mask would be ignored); "
                         f"pass value.filled(...) or value.compressed().")
    if value is None or isinstance(value, (str, bytes, bool, np.bool_)):
        raise ValueError(f"{name} must be {what}{_unit_text(unit)}; got {name} = {show(value)}.")
    try:
        arr = np.asarray(value)
    except Exception as exc:  # ragged lists and the like
        raise ValueError(f"{name} must be {what}{_unit_text(unit)}; got {name} = {show(value)}.") from exc
    if arr.dtype.kind == "O" and arr.size and all(is_real_number(v) for v in arr.flat):
        # e.g. fractions.Fraction, or 10**400: real numbers numpy keeps as objects
        arr = np.array([_as_float(v) for v in arr.flat], dtype=float).reshape(arr.shape)
        huge = [v for v, x in zip(np.asarray(value, dtype=object).flat, arr.flat)
                if not math.isfinite(x) and not isinstance(v, (float, np.floating))]
        if huge:  # 10**400: say what was given, not the inf it would become
            raise ValueError(f"{name} must be {what}{_unit_text(unit)} within the range of floating-point "
                             f"numbers (about 1.8e308); got {name} = {show(huge[0])}.")
    if arr.dtype.kind not in "iuf":
        kind = {"b": "true/false values", "c": "complex numbers", "M": "dates", "m": "time spans",
                "U": "text", "S": "text", "O": "objects"}.get(arr.dtype.kind, f"values of type {arr.dtype}")
        raise ValueError(f"{name} must be {what}{_unit_text(unit)}, real numbers; got {kind}: "
                         f"{name} = {show(value)}.")
    if arr.ndim > 1 and not any_shape:
        raise ValueError(f"{name} must be {what}{_unit_text(unit)}; got an array of shape {arr.shape}.")
    return arr.astype(float, copy=False)


def as_frequencies(f, name: str = "frequency f") -> np.ndarray:
    """Frequencies in Hz as a float array (scalar or 1-D), checked to be finite and >= 0."""
    arr = real_array(name, f, "Hz", "a number or a 1-D array of frequencies")
    bad = ~np.isfinite(arr) | (arr < 0.0)
    if np.any(bad):
        first = arr[bad].flat[0] if arr.ndim else float(arr)
        raise ValueError(
            f"{name} must be zero or positive and finite (in Hz); got {show(first)} Hz. "
            "0 Hz is allowed and gives the static answer."
        )
    return arr


def as_positions(z, name: str = "position z", any_shape: bool = False) -> np.ndarray:
    """Positions along the rail in m, as a float array (scalar or 1-D; any shape with
    ``any_shape``), checked to be finite."""
    what = ("a number or an array of positions along the rail" if any_shape
            else "a number or a 1-D array of positions along the rail")
    arr = real_array(name, z, "m", what, any_shape=any_shape)
    if not np.all(np.isfinite(arr)):
        first = arr[~np.isfinite(arr)].flat[0] if arr.ndim else float(arr)
        raise ValueError(f"{name} must be a finite distance along the rail (in m); got {show(first)} m.")
    return arr


def check_finite_result(name: str, values: np.ndarray, f: np.ndarray, reason: str | None = None) -> np.ndarray:
    """Raise instead of silently returning inf or NaN.

    ``reason`` says, in plain words, why the result is not finite at that frequency. Without it
    the message says only that it is not finite there and suggests the usual causes; callers that
    know the cause (an undamped resonance, a layer without stiffness at 0 Hz, an overflow at an
    absurd input) should say it.
    """
    finite = np.isfinite(values)
    if not np.all(finite):
        idx = np.argwhere(~finite)[0]
        f_flat = np.broadcast_to(f, values.shape[: f.ndim]) if f.ndim else f
        f_bad = float(f_flat[tuple(idx[: f.ndim])]) if f.ndim else float(f)
        if reason is None:
            reason = ("either the track has no damping and this is exactly one of its resonances (give the pad "
                      "or the bearing a loss factor, e.g. loss_factor=0.25, or move the frequency slightly), or "
                      "an input is so large or small that the numbers overflow")
        raise ValueError(f"{name} is not finite at f = {show(f_bad)} Hz: {reason}.")
    return values
