"""The generic checkers of rotlib.exercises._check: each branch can fail, and does when it must."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

import rotlib as rl
from rotlib import sym
from rotlib.exercises._check import (
    NO_ANSWER,
    AnswerError,
    CheckResult,
    as_numbers,
    check_expression,
    check_matrix,
    check_value,
    checker,
    describe,
    not_an_answer,
    parse_numbers,
)

x, y = sp.symbols("x y", real=True)


# --- CheckResult ---------------------------------------------------------------------------------


def test_check_result_is_truthy_and_displays_one_line():
    ok, bad = CheckResult(True, "fine"), CheckResult(False, "wrong")
    assert ok and not bad
    assert repr(ok) == "✔ fine" and repr(bad) == "✘ wrong"
    assert bad._repr_markdown_() == "✘ wrong"
    assert not NO_ANSWER and "No answer yet" in NO_ANSWER.message


# --- as_numbers ----------------------------------------------------------------------------------


def test_as_numbers_evaluates_sympy_and_rejects_what_is_not_numbers():
    assert np.allclose(as_numbers(sp.sqrt(2), "a"), np.sqrt(2))
    assert np.allclose(as_numbers(sp.Matrix([[1, sp.pi]]), "a"), [[1, np.pi]])
    with pytest.raises(TypeError, match=r"a must be numbers .*, got the string '1, 2'"):
        as_numbers("1, 2", "a")
    with pytest.raises(TypeError, match="still contains symbols"):
        as_numbers(x + 1, "a")
    with pytest.raises(TypeError, match="a must be numbers"):
        as_numbers([1, "b"], "a")
    with pytest.raises(TypeError, match="a 3-vector"):
        as_numbers({"x": 1}, "a", "a 3-vector")


# --- parse_numbers and the checker decorator: the student's answer never raises ------------------

THREE = "three numbers, e.g. as a list"


def refusal(answer, shape=(3,)) -> str:
    """The message parse_numbers gives for `answer` (it must refuse it)."""
    with pytest.raises(AnswerError) as info:
        parse_numbers(answer, "your vector", THREE, shape)
    message = str(info.value)
    assert info.value.result == CheckResult(False, message) and "\n" not in message
    return message


def test_parse_numbers_accepts_numbers_in_every_form():
    for good in ([1, 2, 3], (1, 2, 3), np.array([1, 2, 3]), sp.Matrix([1, 2, 3]).T, [1, sp.pi, 3]):
        a = parse_numbers(good, "v", THREE)
        assert a.dtype == float and a.size == 3
    assert parse_numbers(sp.sqrt(2), "v", "a number").shape == ()
    # quaternions are read as their four components (s, x, y, z)
    assert parse_numbers(rl.Quaternion(1, 2, 3, 4), "q", "4", (4,)).tolist() == [1, 2, 3, 4]
    assert parse_numbers(sym.Quaternion(1, 2, 3, 4), "q", "4", (4,)).tolist() == [1, 2, 3, 4]


@pytest.mark.parametrize(
    ("answer", "gave"),
    [
        ("4,4,-6,4", "the string '4,4,-6,4'"),
        ("x" * 100, "the string 'xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx…"),
        ("1\n2", "the string '1\\n2'"),
        (b"1 2 3", "the bytes b'1 2 3'"),
        ({"x": 1}, "the dict {'x': 1}"),
        ({1, 2, 3}, "the set {1, 2, 3}"),
        (True, "the truth value True"),
        (np.True_, "the truth value True"),
        (1j, "the complex number 1j"),
        ([1, None, 3], "a list of 3 items whose entry [1] is None"),
        ([1, True, 3], "a list of 3 items whose entry [1] is the truth value True"),
        ([[1, 2], [3, "4"]], "a list of 2 items whose entry [1][1] is the string '4'"),
        ([[1, 2], [3]], "a nested list whose entries have different lengths"),
        ([1, 2j, 3], "a list of 3 items whose entry [1] is the complex number 2j"),
        (np.array(["1", "2", "3"]), "an array of strings"),
        (np.array([True, False, True]), "an array of truth values"),
        (np.array([1j, 0, 0]), "an array of complex numbers"),
        (x + 1, "the expression x + 1, which still contains symbols (x)"),
        (x, "the symbol x"),
        ([x, 0, 0], "a list of 3 items whose entry [0] is the symbol x"),
        (sp.Matrix([x, y, 0]), "a SymPy matrix of shape (3, 1) that still contains symbols (x, y)"),
        (sp.I, "the number I, which is not real"),
        (object(), "an object of type object"),
        (10**400, f"the number 1{'0' * 38}…, too large to compute with"),
    ],
)
def test_parse_numbers_says_what_it_was_given(answer, gave):
    assert refusal(answer) == f"Not an answer yet: give {THREE}; you gave {gave}."


def test_parse_numbers_shape_and_nan():
    assert refusal([1, 2]).endswith("give three numbers, e.g. as a list; you gave 2 numbers.")
    assert refusal(5).endswith("you gave the number 5.")
    assert refusal(np.nan).endswith("you gave the number nan.")
    assert refusal(np.eye(3)).endswith("you gave a 3x3 array.")
    assert refusal(np.zeros((2, 2, 2))).endswith("you gave an array of shape (2, 2, 2).")
    assert refusal([1, np.nan, 3]) == (
        f"Not an answer yet: NaN or infinity in your vector; give {THREE}."
    )
    assert refusal(np.inf, shape=None) == (
        f"Not an answer yet: your vector is NaN or infinite; give {THREE}."
    )
    assert refusal(sp.oo, shape=None).startswith("Not an answer yet: your vector is NaN")
    assert refusal([1, None, 3], shape=None).endswith("whose entry [1] is None.")  # not NaN
    # without a shape, any shape passes (the checker says more about it)
    assert parse_numbers([[1, 2]], "v", THREE).shape == (1, 2)


def test_describe_is_short_and_one_line():
    assert describe(None) == "None"
    assert describe([1, 2]) == "a list of 2 items" and describe((1,)) == "a tuple of 1 item"
    assert describe(2.50) == "the number 2.5" and describe(-1) == "the number -1"
    assert describe(sp.Rational(1, 2)) == "the number 0.5" and describe(sp.nan) == "the number nan"
    assert describe(rl.Quaternion(1, 0, 0, 0)) == "a Quaternion"
    assert describe(sp.Matrix([[1, 2]])) == "a SymPy matrix of shape (1, 2)"
    long = describe(sum(sp.symbols("a:30")))
    assert len(long) < 120 and "…" in long and "\n" not in long


def test_checker_turns_only_answer_errors_into_a_result():
    @checker
    def check_demo(answer, n=3):
        """Demo."""
        if n < 0:
            raise ValueError("n must not be negative")  # the author's mistake
        if answer == "word":
            raise not_an_answer("a number", answer)
        return CheckResult(True, "fine")

    assert check_demo.__doc__ == "Demo." and check_demo.__name__ == "check_demo"
    res = check_demo("word")
    assert isinstance(res, CheckResult) and not res
    assert res.message == "Not an answer yet: give a number; you gave the string 'word'."
    assert check_demo(answer=1)
    with pytest.raises(ValueError, match="negative"):
        check_demo(1, n=-1)


# --- check_value / check_matrix ------------------------------------------------------------------


def test_check_value_tolerance_is_tight():
    assert check_value(1.0 + 1e-10, 1.0)
    res = check_value(1.0 + 1e-6, 1.0)  # a 1e-3 tolerance would let this pass
    assert not res and "differs" in res.message


def test_check_value_names_the_worst_entry():
    res = check_value([[1.0, 2.0], [3.0, 4.5]], [[1.0, 2.0], [3.0, 4.0]], what="M")
    assert not res
    assert "at entry (1, 1)" in res.message and "you have 4.5, expected 4" in res.message


def test_check_value_shape_nan_and_none():
    assert "shape (2,), expected shape (3,)" in check_value([1, 2], [1, 2, 3]).message
    res = check_value([np.nan, 0, 0], [0, 0, 0])
    assert not res and "NaN" in res.message
    assert not check_value([np.inf, 0, 0], [np.inf, 0, 0])  # infinite never matches
    assert check_value(None, 1.0) is NO_ANSWER
    assert check_matrix(None, np.eye(3)) is NO_ANSWER


def test_check_matrix_compares_sympy_and_numpy():
    assert check_matrix(sp.eye(3), np.eye(3))
    res = check_matrix(np.eye(3) * 2, np.eye(3), what="R")
    assert not res and res.message.startswith("Not yet: R differs")


# --- check_expression ----------------------------------------------------------------------------


def test_check_expression_accepts_equal_forms():
    assert check_expression(sp.sin(x) ** 2, 1 - sp.cos(x) ** 2, [x])
    assert check_expression(sp.Matrix([x * y, 0]), sp.Matrix([y * x, 0]), [x, y])
    # a typed string has plain symbols; they are matched to the real x by name
    assert check_expression("sin(x)**2", 1 - sp.cos(x) ** 2, [x])
    assert not check_expression("sin(x)**3", 1 - sp.cos(x) ** 2, [x])


def test_check_expression_tolerance_is_tight():
    # off by 1e-6 everywhere: a tolerance widened to 1e-3 would accept it
    res = check_expression(x + sp.Rational(1, 10**6), x, [x])
    assert not res and "differs from the expected one at x = " in res.message
    # a relative error of 1e-6 on values of size ~1 is caught too
    assert not check_expression(x * (1 + sp.Rational(1, 10**6)) + 1, x + 1, [x])


def test_check_expression_shape_extra_symbols_none_and_type():
    res = check_expression(sp.Matrix([x, y]), sp.Matrix([x, y, 0]), [x, y])
    assert not res and "shape" in res.message
    res = check_expression(x + sp.Symbol("z"), x, [x])
    assert not res and "uses symbols the answer does not depend on: z" in res.message
    assert check_expression(None, x, [x]) is NO_ANSWER
    for bad, gave in (
        (object(), "an object of type object"),
        ("4,4,-6,4", "the string '4,4,-6,4'"),  # SymPy reads it, as a tuple
        ("x +", "the string 'x +'"),  # SymPy cannot read it
        ({"x": 1}, "the dict {'x': 1}"),
        (True, "the truth value True"),
        ([x, x], "a list of 2 items"),
    ):
        res = check_expression(bad, x, [x])
        assert not res and res.message == (
            f"Not an answer yet: give a SymPy expression in x; you gave {gave}."
        )
    res = check_expression(float("nan"), x, [x])
    assert not res and "NaN or infinity in your expression" in res.message
    res = check_expression([[x, 0], [0, 1]], sp.Matrix([[x, 0], [0, 1]]), [x])  # read as a matrix
    assert res
    res = check_expression([[x, 0], [0]], sp.Matrix([[x, 0], [0, 1]]), [x])
    assert not res and res.message.startswith("Not an answer yet: give a SymPy matrix in x")


def test_check_expression_values_that_are_not_real():
    res = check_expression(sp.sqrt(x - 3), x, [x])  # imaginary on all of [-2, 2]
    assert not res and "has no finite real value at x = " in res.message
    res = check_expression(sp.Function("f")(x), x, [x])  # numpy cannot evaluate f
    assert not res and "has no finite real value" in res.message


def test_check_expression_is_deterministic():
    a = check_expression(x**2, x**3, [x]).message
    b = check_expression(x**2, x**3, [x]).message
    assert a == b
