"""The lecturer's answer key: model solutions and references. Not in the student edition.

``solution(key)`` is a model answer, ``expected(key)`` the reference a check compares with
(None for a design), ``wrong(key)`` answers that must fail: the registered ones and the typical
mistakes the check names. The tests use them; a student edition has no such module.
"""

from importlib import import_module

import numpy as np

from .. import _core
from ._provide import ANSWERS, Answer, provide

for _nn in ("01", "02", "03", "04", "05", "06", "07", "08", "09"):
    try:
        import_module(f"{__name__}.nb{_nn}")
    except ModuleNotFoundError as _err:  # a notebook without exercises yet
        if _err.name != f"{__name__}.nb{_nn}":
            raise

__all__ = ["ANSWERS", "Answer", "provide", "solution", "expected", "wrong"]


def _answer(key):
    _core.exercise(key)
    if key not in ANSWERS:
        raise ValueError(f"the answer key has no answer to exercise {key}.")
    return ANSWERS[key]


def solution(key):
    """The model answer to exercise ``key``."""
    return _answer(key).solution()


def expected(key):
    """The reference an answer to ``key`` is checked against; None for a design."""
    ex = _core.exercise(key)
    if ex.kind == "numeric":
        return _core._REFERENCES[key]()
    if ex.kind == "design":
        return None
    return _answer(key).expected()


def wrong(key) -> list:
    """Answers to ``key`` that must fail: the answer key's, then the check's typical mistakes."""
    answers = [w() for w in _answer(key).wrong]
    ex = _core.exercise(key)
    for wrong_, _message in getattr(ex.judge, "mistakes", ()):
        answers.append(_core._calls(wrong_, np.asarray(expected(key), dtype=complex))
                       if ex.kind == "numeric" else wrong_())
    return answers
