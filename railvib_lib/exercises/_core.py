"""The exercise registry and the checks a notebook calls.

Each notebook's exercises live in their own module (``_nb01.py``, ...), which
registers them here with :func:`register`. A notebook's check cell is just
``check("03.2", answer_2)``: the expected value is computed here, out of the
student's view, from the library (never from the notebook's own code).
"""

from __future__ import annotations

import random
from dataclasses import dataclass, field
from typing import Any, Callable, Optional

import numpy as np
import sympy as sp

LEVELS = ("warm-up", "core", "stretch")
KINDS = ("numeric", "symbolic", "derivation", "design")

__all__ = ["Exercise", "register", "check", "expected", "exercise", "EXERCISES", "LEVELS", "KINDS"]


@dataclass(frozen=True)
class Exercise:
    """One exercise of the course.

    Parameters
    ----------
    key : str
        ``"NN.K"``: notebook NN, exercise K.
    level : {"warm-up", "core", "stretch"}
    kind : {"numeric", "symbolic", "derivation", "design"}
        ``numeric``: a number (or array) compared with ``expected`` within
        ``rtol``. ``symbolic`` and ``derivation``: a sympy expression, accepted
        in any equivalent form. ``design``: a choice of the student's, tested by
        ``property`` (any valid design passes; ``expected`` is None).
    title : str
        A few words on what is asked.
    expected : callable or None
        ``expected()`` returns the reference value or sympy expression.
    solution : callable
        ``solution()`` returns a model answer (the tests check that it passes).
    wrong : tuple of callables
        Answers that must fail: a factor off, a sign off, a wrong expression, a
        design that misses the target (the tests check that they fail).
    property : callable, optional
        For a design: ``property(answer) -> (ok, message)``.
    rtol : float
        Relative tolerance of a numeric answer.
    atol : float
        Absolute tolerance of a numeric answer, in its unit (e.g. 0.1 for a level in
        dB, where a relative tolerance would depend on the size of the level). An
        answer passes if it is within ``atol + rtol * |expected|``.
    unit : str
        Unit of a numeric answer, for the messages.
    hint : str
        Shown when an answer is not yet right.
    """

    key: str
    level: str
    kind: str
    title: str
    expected: Optional[Callable[[], Any]]
    solution: Callable[[], Any]
    wrong: tuple = ()
    property: Optional[Callable[[Any], tuple]] = None
    rtol: float = 1e-2
    atol: float = 0.0
    unit: str = ""
    hint: str = ""
    extra: dict = field(default_factory=dict, compare=False)

    def __post_init__(self):
        nn, _, kk = self.key.partition(".")
        if not (len(nn) == 2 and nn.isdigit() and kk.isdigit()):
            raise ValueError(f"an exercise key looks like '03.2' (notebook.exercise); got key = {self.key!r}.")
        if self.level not in LEVELS:
            raise ValueError(f"level must be one of {LEVELS}; got level = {self.level!r} for {self.key}.")
        if self.kind not in KINDS:
            raise ValueError(f"kind must be one of {KINDS}; got kind = {self.kind!r} for {self.key}.")
        if (self.kind == "design") != (self.property is not None):
            raise ValueError(f"exercise {self.key}: a design exercise needs a property, and only a design has one.")
        if self.kind != "design" and self.expected is None:
            raise ValueError(f"exercise {self.key}: a {self.kind} exercise needs an expected value.")
        if self.rtol < 0 or self.atol < 0 or self.rtol == self.atol == 0:
            raise ValueError(f"the tolerances must be >= 0 and not both 0; got rtol = {self.rtol!r}, "
                             f"atol = {self.atol!r} for {self.key}.")


EXERCISES: dict = {}


def register(key, level, kind, title, *, expected=None, solution, wrong=(), property=None,
             rtol=1e-2, atol=0.0, unit="", hint="", **extra):
    """Add an exercise to the course's registry (used by the ``_nbNN`` modules)."""
    if key in EXERCISES:
        raise ValueError(f"exercise {key} is registered twice.")
    ex = Exercise(key, level, kind, title, expected, solution, tuple(wrong), property, rtol, atol, unit,
                  hint, dict(extra))
    EXERCISES[key] = ex
    return ex


def exercise(key) -> Exercise:
    """The registered exercise ``key`` ("NN.K"), or a ValueError that lists what exists."""
    if key not in EXERCISES:
        known = ", ".join(sorted(EXERCISES))
        raise ValueError(f"there is no exercise {key!r}; the exercises are {known}.")
    return EXERCISES[key]


def expected(key):
    """The value or sympy expression an answer to ``key`` is checked against; None for a design."""
    ex = exercise(key)
    return None if ex.expected is None else ex.expected()


def _is_blank(answer) -> bool:
    return answer is None or answer is Ellipsis


def _symbolic_equal(answer, reference, samples: int = 6) -> tuple:
    if isinstance(answer, sp.Equality):
        answer = answer.rhs
    if isinstance(reference, sp.Equality):
        reference = reference.rhs
    try:
        a = sp.sympify(answer)
        e = sp.sympify(reference)
    except (sp.SympifyError, TypeError):
        return False, "expected a sympy expression"
    if not isinstance(a, sp.Basic):
        return False, "expected a sympy expression"
    try:
        if sp.simplify(a - e) == 0:
            return True, ""
    except Exception:  # noqa: BLE001 - simplify can fail on odd input; fall back to numbers
        pass
    # equality at random points (positive values for every free symbol)
    free = sorted((a.free_symbols | e.free_symbols), key=str)
    extra = a.free_symbols - e.free_symbols
    if extra:
        return False, "it contains symbols the answer should not have: " + ", ".join(sorted(map(str, extra)))
    rng = random.Random(12345)
    for _ in range(samples):
        point = {s: sp.Float(rng.uniform(0.5, 3.0)) for s in free}
        try:
            va, ve = complex(sp.N(a.subs(point))), complex(sp.N(e.subs(point)))
        except (TypeError, ValueError):
            return False, "it cannot be evaluated at numbers"
        if not np.isclose(va, ve, rtol=1e-9, atol=1e-12 * max(1.0, abs(ve))):
            return False, ""
    return True, ""


def _judge(ex: Exercise, answer) -> tuple:
    """(ok, message) for an answer that is not blank."""
    if ex.kind == "design":
        try:
            return ex.property(answer)
        except (TypeError, ValueError) as err:
            return False, f"that design cannot be evaluated ({err})"
    ref = ex.expected()
    if ex.kind in ("symbolic", "derivation"):
        return _symbolic_equal(answer, ref)
    if isinstance(answer, sp.Basic) and not answer.is_number:
        return False, "expected a number, not a formula with symbols"
    try:
        a = np.asarray(complex(answer) if np.ndim(answer) == 0 else answer, dtype=complex)
        e = np.asarray(ref, dtype=complex)
    except (TypeError, ValueError):
        return False, f"expected a number{' in ' + ex.unit if ex.unit else ''}, got {answer!r}"
    if a.shape != e.shape:
        return False, f"expected {'one number' if e.ndim == 0 else f'an array of shape {e.shape}'}"
    return bool(np.allclose(a, e, rtol=ex.rtol, atol=ex.atol)), ""


def check(key, answer) -> bool:
    """Check a student's answer to exercise ``key`` ("NN.K") and print a short verdict.

    Parameters
    ----------
    key : str
        The exercise, e.g. ``"03.2"``.
    answer : number, array, sympy expression, design, or None
        ``None`` (or ``...``) means not answered yet.

    Returns
    -------
    bool
        True when the answer passes.
    """
    ex = exercise(key)
    name = f"Exercise {key}"
    if _is_blank(answer):
        print(f"{name}: not answered yet. Replace None with your answer and run the cell again.")
        return False
    ok, message = _judge(ex, answer)
    if ok:
        print(f"{name}: correct." + (f" {message}" if message else ""))
        return True
    reason = "; ".join(s for s in (message, ex.hint) if s)
    print(f"{name}: not yet: {reason or 'check your formula and your units'}.")
    return False
