"""The answer key's registry: model solutions, reference expressions, answers that must fail."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Optional

__all__ = ["Answer", "ANSWERS", "provide"]


@dataclass(frozen=True)
class Answer:
    """The lecturer's side of one exercise.

    Parameters
    ----------
    key : str
        ``"NN.K"``.
    solution : callable
        ``solution()``: a model answer (the tests check that it passes).
    expected : callable or None
        symbolic/derivation: ``expected()`` returns the sympy reference (an expression or an Eq).
    wrong : tuple of callables
        Answers that must fail (the tests check that they do).
    """

    key: str
    solution: Callable[[], Any]
    expected: Optional[Callable[[], Any]] = None
    wrong: tuple = ()


ANSWERS: dict = {}


def provide(key, *, solution, expected=None, wrong=()):
    """Add the lecturer's answers to exercise ``key`` (used by the ``nbNN`` modules)."""
    if key in ANSWERS:
        raise ValueError(f"the answers to exercise {key} are given twice.")
    ANSWERS[key] = Answer(key, solution, expected, tuple(wrong))
    return ANSWERS[key]
