"""Small helpers for the teaching notebooks: set-up, equation display, answer checks.

The checks never raise: a notebook with unanswered exercises still runs top to
bottom (and passes nbval); the message tells the student what is wrong.
"""

from __future__ import annotations

import numpy as np
import sympy as sp

__all__ = ["setup_notebook", "show_equation", "check_answer", "verify"]


def setup_notebook() -> None:
    """Course-wide notebook set-up: plotting style, number printing, sympy printing."""
    from .plotting import apply_style

    apply_style()
    np.set_printoptions(precision=4, suppress=False, linewidth=100)
    sp.init_printing(use_latex="mathjax")


def show_equation(number, equation, note: str = ""):
    """Display a sympy equation with the paper's equation number, e.g. ``Eq. (4)``.

    Parameters
    ----------
    number : int or str
        The paper's number, or a label such as ``"6, corrected"``.
    equation : sympy.Eq or sympy.Expr
        What to show.
    note : str, optional
        A short text after the equation.
    """
    from IPython.display import Math, display

    tail = rf"\qquad\text{{{note}}}" if note else ""
    display(Math(rf"\text{{Eq. ({number})}}:\quad " + sp.latex(equation) + tail))


def verify(statement: str, condition) -> None:
    """Assert a derivation step and print it, so that the notebook shows what was proved."""
    ok = bool(condition)
    if not ok:
        raise AssertionError(f"not verified: {statement}")
    print(f"verified: {statement}")


def _fmt(value) -> str:
    value = np.real_if_close(np.asarray(value))
    if value.ndim == 0:
        v = value.item()
        return f"{v:.4g}" if isinstance(v, (int, float)) else f"{v:.4g}"
    return np.array2string(value, precision=4)


def check_answer(answer, expected, *, rtol: float = 1e-2, unit: str = "", name: str = "your answer") -> bool:
    """Compare a student's answer with the expected value and print a verdict.

    Parameters
    ----------
    answer : number, array, sympy expression or None
        The student's answer. ``None`` (or ``...``) means not answered yet.
    expected : number, array or sympy expression
        The reference, computed independently in the checking cell.
    rtol : float, optional
        Relative tolerance for numbers.
    unit : str, optional
        Unit for the message.
    name : str, optional
        What is being checked.

    Returns
    -------
    bool
        True if correct.
    """
    if answer is None or answer is Ellipsis:
        print(f"{name}: not answered yet. Replace None with your answer and run the cell again.")
        return False
    if isinstance(expected, sp.Basic) or isinstance(answer, sp.Basic):
        try:
            diff = sp.simplify(sp.sympify(answer) - sp.sympify(expected))
        except (sp.SympifyError, TypeError):
            diff = None
        if diff == 0:
            print(f"{name}: correct.")
            return True
        print(f"{name}: not yet. It differs from the expected expression by {diff}.")
        return False
    try:
        a = np.asarray(answer, dtype=complex)
        e = np.asarray(expected, dtype=complex)
        ok = a.shape == e.shape and bool(np.allclose(a, e, rtol=rtol, atol=0.0))
    except (TypeError, ValueError):
        print(f"{name}: expected a number{' in ' + unit if unit else ''}, got {answer!r}.")
        return False
    u = f" {unit}" if unit else ""
    if ok:
        print(f"{name}: correct ({_fmt(e)}{u}, within {rtol * 100:g} %).")
        return True
    print(f"{name}: not yet. Check your units and your formula.")
    return False
