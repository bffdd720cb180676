"""Every exercise: its model solution passes, a blank says "not answered", wrong answers fail,
equivalent forms pass, typical mistakes are named, and every input gets a verdict."""

import re

import numpy as np
import pytest
import sympy as sp

from railvib_lib import exercises
from railvib_lib.exercises import EXERCISES, answer_key, check
from railvib_lib.exercises._core import RTOL_FLOOR

KEYS = sorted(EXERCISES)
NUMERIC = [k for k in KEYS if EXERCISES[k].kind == "numeric"]
SYMBOLIC = [k for k in KEYS if EXERCISES[k].kind in ("symbolic", "derivation")]


def verdict(capsys, key, answer):
    ok = check(key, answer)
    return ok, capsys.readouterr().out


def test_every_teaching_notebook_has_four_graded_exercises():
    for nn in ("01", "02", "03", "04", "05", "06", "07", "08", "09"):
        mine = [e for k, e in EXERCISES.items() if k.startswith(nn + ".")]
        assert len(mine) >= 4, f"notebook {nn} has {len(mine)} exercises"
        levels = {e.level for e in mine}
        assert levels == {"warm-up", "core", "stretch"}, f"notebook {nn}: levels {levels}"
        kinds = {e.kind for e in mine}
        if nn in ("01", "02", "03", "04"):
            assert "derivation" in kinds, f"notebook {nn} has no derivation exercise"
        if nn in ("03", "04", "05", "06", "07", "08", "09"):
            assert "design" in kinds, f"notebook {nn} has no design exercise"


@pytest.mark.parametrize("key", KEYS)
def test_the_solution_passes(key, capsys):
    ok, out = verdict(capsys, key, answer_key.solution(key))
    assert ok and out.startswith(f"Exercise {key}: correct"), out


@pytest.mark.parametrize("key", KEYS)
def test_blank_is_not_answered(key, capsys):
    ok, out = verdict(capsys, key, None)
    assert not ok and "not answered" in out


@pytest.mark.parametrize("key", KEYS)
def test_wrong_answers_fail(key, capsys):
    wrong = answer_key.wrong(key)
    assert len(wrong) >= 2, f"{key} needs at least two wrong answers that must fail"
    for answer in wrong:
        ok, out = verdict(capsys, key, answer)
        assert not ok and "not yet" in out, f"{key}: a wrong answer passed: {answer!r}"


@pytest.mark.parametrize("key", KEYS)
def test_a_typical_mistake_is_named_not_answered_with_the_hint(key, capsys):
    """A registered mistake gets its own message, which is not the general hint."""
    ex = EXERCISES[key]
    for wrong, message in ex.judge.mistakes if hasattr(ex.judge, "mistakes") else ():
        if ex.kind == "numeric":
            value = exercises._core._calls(wrong, np.asarray(answer_key.expected(key), dtype=complex))
        else:
            value = wrong()
        ok, out = verdict(capsys, key, value)
        assert not ok and message in out, (key, message, out)


@pytest.mark.parametrize("key", NUMERIC)
def test_four_significant_figures_pass(key, capsys):
    ex = EXERCISES[key]
    if ex.precision:
        pytest.skip(f"{key} is about precision")  # none is, today: the next assert says so
    ref = np.asarray(answer_key.expected(key), dtype=float)
    rounded = np.vectorize(lambda v: float(f"{v:.4g}"))(ref)
    ok, out = verdict(capsys, key, rounded.tolist() if rounded.ndim else float(rounded))
    assert ok, (key, rounded, out)
    assert ex.rtol >= RTOL_FLOOR or ex.atol > 0


def test_no_exercise_claims_to_be_about_precision():
    assert not [k for k in KEYS if EXERCISES[k].precision]


def test_the_answer_to_0_8409_for_03_2_passes(capsys):
    assert verdict(capsys, "03.2", 0.8409)[0]


@pytest.mark.parametrize("key", NUMERIC)
def test_a_unit_or_sign_slip_is_named(key, capsys):
    """The sign, and omega for f: named by the check's own messages or the exercise's."""
    ref = np.asarray(answer_key.expected(key), dtype=float)
    if not np.all(ref):
        pytest.skip("a zero in the reference has no sign")
    hint = EXERCISES[key].hint
    slips = [-ref] + ([2 * np.pi * ref] if EXERCISES[key].unit == "Hz" else [])
    for slip in slips:
        ok, out = verdict(capsys, key, slip.tolist())
        assert not ok and (not hint or hint not in out), out   # a message of its own, not the hint


@pytest.mark.parametrize("key", SYMBOLIC)
def test_equivalent_forms_of_a_formula_pass(key, capsys):
    """The library's symbols, plain ones of the same names, the formula typed as text, an Eq."""
    ex = EXERCISES[key]
    ref = answer_key.expected(key)
    expr = ref.rhs if isinstance(ref, sp.Equality) else sp.sympify(ref)
    text = str(expr)
    plain = sp.sympify(text, locals={s.name: sp.Symbol(s.name) for s in expr.free_symbols})
    assert all(not s.assumptions0.get("positive") for s in plain.free_symbols)
    for answer in (expr, plain, text, sp.Eq(sp.Symbol(ex.quantity[0]), plain)):
        ok, out = verdict(capsys, key, answer)
        assert ok, (key, answer, out)


@pytest.mark.parametrize("key", SYMBOLIC)
def test_an_eq_for_another_quantity_is_refused(key, capsys):
    ref = answer_key.expected(key)
    expr = ref.rhs if isinstance(ref, sp.Equality) else sp.sympify(ref)
    ok, out = verdict(capsys, key, sp.Eq(sp.Symbol("banana"), expr))
    assert not ok and "banana" in out and EXERCISES[key].quantity[0] in out, out


@pytest.mark.parametrize("key", SYMBOLIC)
def test_the_references_use_only_the_symbols_the_exercise_names(key):
    ref = answer_key.expected(key)
    expr = ref.rhs if isinstance(ref, sp.Equality) else sp.sympify(ref)
    names = {exercises._core.normalised(s) for s in EXERCISES[key].symbols}
    assert {exercises._core.normalised(s.name) for s in expr.free_symbols} <= names


ODD = [(1, 2), True, np.ones(3), 10**400, float("nan"), "nonsense(", "1/0", object(), [[1, 2], [3]],
       sp.Symbol("x"), {"a": 1}, -1e308, 1j]


@pytest.mark.parametrize("key", KEYS)
def test_every_input_gets_a_verdict_not_a_traceback(key, capsys):
    for answer in ODD:
        ok, out = verdict(capsys, key, answer)
        assert out.startswith(f"Exercise {key}: "), (key, answer, out)
        assert "Traceback" not in out


@pytest.mark.parametrize("key", ["02.2", "02.3", "04.2"])
def test_a_hint_gives_a_direction_not_the_formula(key, capsys):
    """Issue 21: these hints used to print the answer's formula after any wrong attempt (02.2, the static
    zero, was 02.1 then)."""
    ok, out = verdict(capsys, key, 12345.0)
    hint = out.split("not yet:", 1)[1]
    assert not re.search(r"3\s*\*?\s*(pi|π)|beta|/\s*\(?4|E_r I_r X|v\s*/\s*f|speed\s*/", hint), hint


@pytest.mark.parametrize("key", KEYS)
def test_no_hint_or_message_states_the_answer(key):
    ex = EXERCISES[key]
    texts = [ex.hint] + [m for _w, m in getattr(ex.judge, "mistakes", ())]
    if ex.kind == "numeric":
        for v in np.ravel(np.asarray(answer_key.expected(key), dtype=float)):
            for t in texts:
                assert f"{v:.3g}" not in t, (key, t)
    elif ex.kind != "design":
        ref = answer_key.expected(key)
        expr = ref.rhs if isinstance(ref, sp.Equality) else sp.sympify(ref)
        for t in texts:
            assert str(expr).replace(" ", "") not in t.replace(" ", ""), (key, t)


@pytest.mark.parametrize("key", KEYS)
def test_expected_is_none_only_for_a_design(key):
    value = answer_key.expected(key)
    assert (value is None) == (EXERCISES[key].kind == "design")


def test_unknown_key_is_a_clear_error():
    with pytest.raises(ValueError, match="there is no exercise '99.9'"):
        check("99.9", 1.0)


def test_keys_look_like_notebook_dot_number():
    assert all(re.fullmatch(r"\d\d\.\d+", k) for k in KEYS)


def test_the_check_modules_hold_no_answer():
    """The modules the student edition ships define no solution and no expected value."""
    import inspect

    for nn in ("01", "02", "03", "04", "05", "06", "07", "08", "09"):
        source = inspect.getsource(__import__(f"railvib_lib.exercises._nb{nn}", fromlist=["x"]))
        assert not re.search(r"\b(solution|expected|wrong)\s*=", source), nn
        assert "provide(" not in source
