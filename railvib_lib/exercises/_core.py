"""The exercise registry and the checks a notebook calls.

Each notebook's exercises live in their own module (``_nb01.py``, ...), which registers them
here with :func:`register`. A notebook's check cell is just ``check("03.2", answer_2)``.

No answer is stored here or in the ``_nbNN`` modules, which the student edition ships:

* a **numeric** answer is compared with the library, computed when the check runs (the
  ``reference`` given to :func:`register` lives only inside the exercise's judge);
* a **symbolic** or **derivation** answer is evaluated at random points and compared with the
  reference's values there. In the lecturer's copy those values come from the answer key
  (``railvib_lib.exercises.answer_key``, which holds the model solutions and the reference
  expressions). The student edition has no answer key: its values were computed with a salt of
  its own when the edition was written (``fingerprints.json``);
* a **design** is tested by its property (any valid design passes).

A wrong answer that matches a registered typical mistake gets a message that names the mistake;
any other wrong answer gets the exercise's hint, a direction, never the formula.
"""

from __future__ import annotations

import importlib.util
import inspect
import json
import math
import random
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Optional

import numpy as np
import sympy as sp

LEVELS = ("warm-up", "core", "stretch")
KINDS = ("numeric", "symbolic", "derivation", "design")
#: The smallest relative tolerance of a numeric answer: 4 significant figures pass.
RTOL_FLOOR = 5e-4
#: The file of reference values the student edition ships instead of the answer key.
FINGERPRINTS = Path(__file__).with_name("fingerprints.json")
SAMPLES = 6

__all__ = ["Exercise", "register", "check", "exercise", "EXERCISES", "LEVELS", "KINDS"]


@dataclass(frozen=True)
class Exercise:
    """One exercise of the course (what a check needs, and no answer).

    Parameters
    ----------
    key : str
        ``"NN.K"``: notebook NN, exercise K.
    level : {"warm-up", "core", "stretch"}
    kind : {"numeric", "symbolic", "derivation", "design"}
    title : str
        A few words on what is asked.
    judge : callable
        ``judge(answer) -> (ok, message)``, built by :func:`register`.
    symbols : tuple of str
        symbolic/derivation: the names the answer may use.
    quantity : tuple of str
        symbolic/derivation: the left sides an ``Eq`` answer may have.
    rtol, atol : float
        numeric: an answer passes within ``atol + rtol * |reference|`` (atol in the answer's unit,
        e.g. dB). ``rtol`` is at least :data:`RTOL_FLOOR` unless ``precision`` is set.
    unit : str
        numeric: the answer's unit, for the messages and the typical unit mistakes.
    hint : str
        Shown for a wrong answer that no typical mistake explains: a direction, not the formula.
    written : bool
        The prompt also asks for a written answer (a tagged Markdown cell in the notebook).
    precision : bool
        The exercise is about precision, so ``rtol`` may be below :data:`RTOL_FLOOR`.
    """

    key: str
    level: str
    kind: str
    title: str
    judge: Callable[[Any], tuple]
    symbols: tuple = ()
    quantity: tuple = ()
    rtol: float = 1e-3
    atol: float = 0.0
    unit: str = ""
    hint: str = ""
    written: bool = False
    precision: bool = False

    def __post_init__(self):
        nn, _, kk = self.key.partition(".")
        if not (len(nn) == 2 and nn.isdigit() and kk.isdigit()):
            raise ValueError(f"an exercise key looks like '03.2' (notebook.exercise); got key = {self.key!r}.")
        if self.level not in LEVELS:
            raise ValueError(f"level must be one of {LEVELS}; got level = {self.level!r} for {self.key}.")
        if self.kind not in KINDS:
            raise ValueError(f"kind must be one of {KINDS}; got kind = {self.kind!r} for {self.key}.")
        if self.rtol < 0 or self.atol < 0 or self.rtol == self.atol == 0:
            raise ValueError(f"the tolerances must be >= 0 and not both 0; got rtol = {self.rtol!r}, "
                             f"atol = {self.atol!r} for {self.key}.")
        if self.kind == "numeric" and 0 < self.rtol < RTOL_FLOOR and not self.precision:
            raise ValueError(f"exercise {self.key}: rtol = {self.rtol:g} would reject an answer to 4 "
                             f"significant figures; use rtol >= {RTOL_FLOOR:g}, or precision=True if "
                             f"the exercise is about precision.")
        if self.kind in ("symbolic", "derivation") and not (self.symbols and self.quantity):
            raise ValueError(f"exercise {self.key}: a {self.kind} exercise names its symbols and the "
                             f"quantity asked for (the left side an Eq answer must have).")


EXERCISES: dict = {}
# The references of numeric exercises, kept only in the lecturer's copy (it has the answer key).
_REFERENCES: dict = {}


def _lecturer() -> bool:
    return importlib.util.find_spec(__package__ + ".answer_key") is not None


def register(key, level, kind, title, *, reference=None, property=None, symbols=(), quantity=(),
             aliases=None, mistakes=(), slips=(), rtol=1e-3, atol=0.0, unit="", hint="",
             written=False, precision=False):
    """Add an exercise to the course's registry (used by the ``_nbNN`` modules).

    Parameters
    ----------
    reference : callable, numeric only
        ``reference()``: the value (or list of values) from the library, computed when a check
        runs. It is kept inside the exercise's judge, not on the exercise.
    property : callable, design only
        ``property(answer) -> (ok, message)``; the message never states a passing value.
    symbols, quantity : tuple of str, symbolic and derivation only
        The names the answer may use, and the left side(s) an ``Eq`` answer may have.
    aliases : dict, symbolic and derivation only
        Other names a student may write for a symbol, ``{"L_sym": "L"}`` (a notebook's variable
        name for the symbol ``L``).
    mistakes : sequence of (callable, str)
        Typical wrong answers and the message that names each: ``wrong()`` or ``wrong(reference)``
        (numeric), ``wrong()`` a sympy expression (symbolic).
    slips : sequence of (callable, str), symbolic and derivation only
        Slips that a transform of the student's own expression undoes: when ``transform(answer)``
        passes, the check says the message ("this is omega^2: the question asks for omega"). A
        slip that is a trivial transform of the answer (its sign, its square) is named this way
        without shipping the wrong expression, from which the answer would follow.
    """
    if key in EXERCISES:
        raise ValueError(f"exercise {key} is registered twice.")
    if (kind == "numeric") != (reference is not None):
        raise ValueError(f"exercise {key}: a numeric exercise, and only one, has a reference.")
    if (kind == "design") != (property is not None):
        raise ValueError(f"exercise {key}: a design exercise, and only one, has a property.")
    mistakes = tuple((wrong, str(message)) for wrong, message in mistakes)
    symbols, quantity = tuple(symbols), tuple(quantity)
    if kind == "numeric":
        judge = _numeric_judge(reference, mistakes, rtol, atol, unit)
        if _lecturer():
            _REFERENCES[key] = reference
    elif kind == "design":
        judge = _design_judge(property)
    else:
        judge = _symbolic_judge(key, symbols, quantity, mistakes, aliases, tuple(slips))
    ex = Exercise(key, level, kind, title, judge, symbols, quantity, rtol, atol, unit, hint,
                  bool(written), bool(precision))
    EXERCISES[key] = ex
    return ex


def exercise(key) -> Exercise:
    """The registered exercise ``key`` ("NN.K"), or a ValueError that lists what exists."""
    if key not in EXERCISES:
        known = ", ".join(sorted(EXERCISES))
        raise ValueError(f"there is no exercise {key!r}; the exercises are {known}.")
    return EXERCISES[key]


# ------------------------------------------------------------------------------- numbers
def _as_numbers(answer, unit=""):
    """(array, "") for an answer that is a number or numbers, else (None, what is wrong)."""
    what = f"a number{' in ' + unit if unit else ''}"
    if isinstance(answer, (bool, np.bool_)):
        return None, f"expected {what}, got {answer!r}"
    if isinstance(answer, str):
        try:
            answer = float(answer.replace(",", ""))
        except ValueError:
            return None, f"expected {what}, got the text {answer!r}"
    if isinstance(answer, sp.Basic):
        if not answer.is_number:
            return None, "expected a number, not a formula with symbols"
    try:
        if isinstance(answer, (list, tuple)):
            answer = [complex(a) if isinstance(a, sp.Basic) else a for a in answer]
        value = np.asarray(complex(answer) if np.ndim(answer) == 0 else answer, dtype=complex)
    except OverflowError:
        return None, f"expected {what}; this one is too large to be one"
    except (TypeError, ValueError):
        return None, f"expected {what}, got {type(answer).__name__}"
    if not np.all(np.isfinite(value)):
        return None, f"expected {what}; this is not finite"
    return value, ""


def _calls(wrong, reference_value):
    try:
        n = len(inspect.signature(wrong).parameters)
    except (TypeError, ValueError):
        n = 0
    return wrong(reference_value) if n else wrong()


def _unit_mistakes(unit):
    """Mistakes of unit and sign any numeric answer can make: (factor, message)."""
    u = unit.replace(" ", "")
    found = []
    if u == "Hz":
        found += [(2 * np.pi, "this is the angular frequency omega in rad/s, not f in Hz: divide "
                              "by 2 pi"),
                  (1 / (2 * np.pi), "this is f divided by 2 pi once too often: f = omega/(2 pi)")]
    if u in ("N/m²", "N/m^2", "N/m"):
        found += [(1e-6, "this is in MN/m²; the answer is in N/m² (multiply by 10^6)")]
    if u == "N":
        found += [(1e-3, "this is in kN; the answer is in N")]
    if u == "kNm":
        found += [(1e3, "this is in N m; the answer is in kN m")]
    if u == "m":
        found += [(1e3, "this is in mm; the answer is in m"), (1e2, "this is in cm; the answer is in m")]
    if u == "km/h":
        found += [(1 / 3.6, "this is in m/s; the answer is in km/h (multiply by 3.6)")]
    if u in ("m/N", "m", "N"):  # a displacement, a force or a receptance: the convention decides
        found += [(-1.0, "the sign is wrong: check the sign convention (downward positive, "
                         "e^{i omega t})")]
    else:
        found += [(-1.0, "the sign is wrong: this quantity is positive")]
    return found


def _numeric_judge(reference, mistakes, rtol, atol, unit):
    def close(a, b):
        b = np.asarray(b, dtype=complex)
        return a.shape == b.shape and bool(np.allclose(a, b, rtol=rtol, atol=atol))

    def judge(answer):
        value, problem = _as_numbers(answer, unit)
        if value is None:
            return False, problem
        ref = np.asarray(reference(), dtype=complex)
        if value.shape != ref.shape:
            n = ref.size
            return False, ("expected one number" if ref.ndim == 0
                           else f"expected {n} numbers, as a list [..., ...]")
        if close(value, ref):
            return True, ""
        for wrong, message in mistakes:
            try:
                if close(value, np.asarray(_calls(wrong, ref), dtype=complex)):
                    return False, message
            except Exception:  # noqa: BLE001 - a mistake that cannot be evaluated does not apply
                continue
        if np.any(ref != 0):
            for factor, message in _unit_mistakes(unit):
                if close(value, ref * factor):
                    return False, message
            if ref.ndim == 1 and ref.size > 1 and close(value, ref[::-1]):
                return False, "the right numbers in the wrong order"
        return False, ""
    judge.mistakes = mistakes
    return judge


def _design_judge(property):
    def judge(answer):
        if isinstance(answer, (str, bool, np.bool_)) or isinstance(answer, sp.Basic) and not answer.is_number:
            return False, f"expected a design (a number or numbers), got {answer!r}"
        try:
            ok, message = property(answer)
        except Exception as err:  # noqa: BLE001 - any bad design gets a verdict, not a traceback
            return False, f"that design cannot be evaluated ({type(err).__name__}: {err})"
        return bool(ok), message
    return judge


# ------------------------------------------------------------------------------- formulas
def normalised(name) -> str:
    """A symbol's name as the check compares it: no backslash, brace, underscore, ^ or space."""
    return re.sub(r"[\\{}_^\s]", "", str(name))


def _points(key, symbols, salt):
    rng = random.Random(f"{salt}:{key}")
    return [{normalised(s): rng.uniform(0.5, 3.0) for s in symbols} for _ in range(SAMPLES)]


def _evaluate(expr, point):
    values = {}
    for s in expr.free_symbols:
        name = normalised(s.name)
        if name not in point:
            raise KeyError(name)
        values[s] = point[name]
    return complex(sp.N(expr.subs(values)))


def _reference_expression(key):
    from .answer_key import ANSWERS  # the lecturer's copy only

    ref = ANSWERS[key].expected()
    return ref.rhs if isinstance(ref, sp.Equality) else sp.sympify(ref)


def fingerprints(salt="railvib") -> dict:
    """The reference values of every symbolic exercise at its sample points (lecturer's copy).

    The student edition ships these, drawn with a salt of its own, instead of the answer key.
    """
    out = {}
    for key, ex in EXERCISES.items():
        if ex.kind in ("symbolic", "derivation"):
            ref = _reference_expression(key)
            points = _points(key, ex.symbols, salt)
            values = [_evaluate(ref, p) for p in points]
            out[key] = {"points": points, "values": [[v.real, v.imag] for v in values]}
    return out


_SAMPLED: dict = {}


def _reference_values(key, symbols):
    if key not in _SAMPLED:
        if FINGERPRINTS.exists():  # the student edition
            data = json.loads(FINGERPRINTS.read_text())[key]
            _SAMPLED[key] = (data["points"], [complex(*v) for v in data["values"]])
        else:
            ref = _reference_expression(key)
            points = _points(key, symbols, "railvib")
            _SAMPLED[key] = (points, [_evaluate(ref, p) for p in points])
    return _SAMPLED[key]


def _parse(text, symbols, aliases=None):
    from sympy.parsing.sympy_parser import convert_xor, parse_expr, standard_transformations

    names = {s: sp.Symbol(s) for s in symbols}
    names.update({normalised(s): sp.Symbol(s) for s in symbols})
    names.update({alias: sp.Symbol(name) for alias, name in (aliases or {}).items()})
    return parse_expr(text, local_dict=names, transformations=standard_transformations + (convert_xor,))


def _as_expression(answer, symbols, quantity, aliases=None):
    """(expression, "") or (None, what is wrong) for a symbolic answer."""
    if isinstance(answer, str):
        try:
            answer = _parse(answer, symbols, aliases)
        except Exception:  # noqa: BLE001 - any text sympy cannot read gets a verdict
            return None, "sympy cannot read this text as a formula"
    if isinstance(answer, sp.Equality):
        wanted = {normalised(q) for q in quantity}
        if normalised(answer.lhs) in wanted:
            answer = answer.rhs
        elif normalised(answer.rhs) in wanted:
            answer = answer.lhs
        else:
            return None, (f"the left side of this Eq is {answer.lhs}, but the question asks for "
                          f"{quantity[0]}")
    if isinstance(answer, (bool, np.bool_)) or not isinstance(answer, (sp.Basic, int, float, complex)):
        return None, f"expected a sympy expression (or a formula as text), got {type(answer).__name__}"
    expr = sp.sympify(answer)
    if not isinstance(expr, sp.Expr):
        return None, f"expected a sympy expression, got {type(expr).__name__}"
    return expr, ""


def _symbolic_judge(key, symbols, quantity, mistakes, aliases=None, slips=()):
    allowed = {normalised(s) for s in symbols}
    renames = {normalised(a): sp.Symbol(n) for a, n in (aliases or {}).items()}

    def same(got, values):
        return all(math.isfinite(g.real) and math.isfinite(g.imag)
                   and abs(g - v) <= 1e-8 * abs(v) + 1e-300 for g, v in zip(got, values))

    typical_cache = {}  # a mistake's values at the reference points, computed once

    def typical_values(index, points):
        """The values of mistake ``index`` at the points; None if it cannot be evaluated. The
        mistakes are fixed expressions (04.3's wheel receptance takes a second to derive), so
        each is evaluated once: a list built first, then stored, so a thread sees all or none."""
        if index not in typical_cache:
            try:
                values = [_evaluate(sp.sympify(mistakes[index][0]()), p) for p in points]
            except Exception:  # noqa: BLE001 - a mistake that cannot be evaluated does not apply
                values = None
            typical_cache[index] = values
        return typical_cache[index]

    def judge(answer):
        expr, problem = _as_expression(answer, symbols, quantity, aliases)
        if expr is None:
            return False, problem
        expr = expr.xreplace({s: renames[normalised(s.name)] for s in expr.free_symbols
                              if normalised(s.name) in renames})
        if any(normalised(s.name) not in allowed for s in expr.free_symbols):
            try:  # an unsimplified right answer, X_B/f_w with f_w still in it, cancels
                expr = sp.cancel(sp.together(expr))
            except Exception:  # noqa: BLE001 - then the symbols are reported as they are
                pass
        extra = sorted({s.name for s in expr.free_symbols if normalised(s.name) not in allowed})
        if extra:
            return False, ("it contains symbols this answer does not use: " + ", ".join(extra)
                           + " (it may use " + ", ".join(symbols) + ")")
        points, values = _reference_values(key, symbols)
        try:
            got = [_evaluate(expr, p) for p in points]
        except (TypeError, ValueError, ZeroDivisionError, KeyError, OverflowError):
            return False, "it cannot be evaluated at numbers"
        if same(got, values):
            return True, ""
        for index, (_wrong, message) in enumerate(mistakes):
            typical = typical_values(index, points)
            if typical is not None and same(got, typical):
                return False, message
        for transform, message in slips:
            try:
                undone = [_evaluate(sp.sympify(transform(expr)), p) for p in points]
            except Exception:  # noqa: BLE001 - a transform that cannot apply names nothing
                continue
            if same(undone, values):
                return False, message
        return False, ""
    judge.mistakes = mistakes
    return judge


# ------------------------------------------------------------------------------- the check
def _is_blank(answer) -> bool:
    return answer is None or answer is Ellipsis


def check(key, answer) -> bool:
    """Check a student's answer to exercise ``key`` ("NN.K") and print a short verdict.

    Parameters
    ----------
    key : str
        The exercise, e.g. ``"03.2"``.
    answer : number, list of numbers, sympy expression or Eq, formula as text, design, or None
        ``None`` (or ``...``) means not answered yet.

    Returns
    -------
    bool
        True when the answer passes. Any answer gets a verdict, never a traceback.
    """
    ex = exercise(key)
    name = f"Exercise {key}"
    if _is_blank(answer):
        print(f"{name}: not answered yet. Replace None with your answer and run the cell again.")
        return False
    try:
        ok, message = ex.judge(answer)
    except Exception as err:  # noqa: BLE001 - every input gets a verdict
        ok, message = False, f"this answer cannot be checked ({type(err).__name__})"
    if ok:
        print(f"{name}: correct." + (f" {message}" if message else ""))
        return True
    reason = message or ex.hint
    print(f"{name}: not yet: {reason or 'check your method and your units'}.")
    return False
