"""Exercises of the course, checked out of the student's view.

>>> from railvib_lib.exercises import check
>>> check("01.1", None)
Exercise 01.1: not answered yet. Replace None with your answer and run the cell again.
False

Each notebook NN registers its exercises in ``_nbNN.py``: what a check needs, and no answer.
``check(key, answer)`` prints a verdict and returns whether the answer passes. The lecturer's
copy also has :mod:`railvib_lib.exercises.answer_key` (model solutions, references) and
``expected(key)``; the student edition has neither.
"""

from importlib import import_module

from ._core import EXERCISES, KINDS, LEVELS, Exercise, check, exercise, register

for _nn in ("01", "02", "03", "04", "05", "06", "07", "08", "09"):
    try:
        import_module(f"{__name__}._nb{_nn}")
    except ModuleNotFoundError as _err:  # a notebook without exercises yet
        if _err.name != f"{__name__}._nb{_nn}":
            raise

__all__ = ["check", "exercise", "register", "Exercise", "EXERCISES", "LEVELS", "KINDS"]

try:  # the lecturer's copy: the answer key
    from .answer_key import expected, solution  # noqa: F401
except ModuleNotFoundError as _err:  # the student edition
    if _err.name != f"{__name__}.answer_key":
        raise
else:
    __all__ += ["expected", "solution"]
