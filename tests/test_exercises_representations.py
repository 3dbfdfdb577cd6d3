"""The checkers of notebook 09 (which representation): right answers pass, wrong ones explained."""

from __future__ import annotations

import pytest
import sympy as sp

import rotlib as rl
from rotlib import exercises as ex
from rotlib.exercises import NO_ANSWER

# --- check_composition_prediction ----------------------------------------------------------------


@pytest.mark.parametrize("answer", ["matrix", "Matrices", " R ", "3x3"])
def test_prediction_accepts_matrix(answer):
    res = ex.check_composition_prediction(answer)
    assert res and "27" in res.message and "16" in res.message


def test_prediction_explains_the_wrong_ones():
    res = ex.check_composition_prediction("quaternion")
    assert not res and "looks longer" in res.message and "27 multiplications" in res.message
    res = ex.check_composition_prediction("same")
    assert not res and "Not the same" in res.message


def test_prediction_counts_in_the_message_are_true():
    # the 27 and 16 of the message, counted independently with SymPy
    from rotlib import sym

    A = sp.Matrix(3, 3, sp.symbols("a:9"))
    B = sp.Matrix(3, 3, sp.symbols("b:9"))
    ops = sum((sp.count_ops(e, visual=True) for e in A * B), sp.S.Zero)
    assert ops.coeff(sp.Symbol("MUL")) == 27 and ops.coeff(sp.Symbol("ADD")) == 18
    q, p = sym.Quaternion.symbols("q"), sym.Quaternion.symbols("p")
    ops = sum((sp.count_ops(e, visual=True) for e in (q * p).components), sp.S.Zero)
    assert ops.coeff(sp.Symbol("MUL")) == 16
    assert ops.coeff(sp.Symbol("ADD")) + ops.coeff(sp.Symbol("SUB")) == 12
    msg = ex.check_composition_prediction("matrix").message
    assert "27 multiplications and 18 additions" in msg
    assert "16 multiplications and 12 additions" in msg


def test_prediction_no_answer_and_bad_input():
    assert ex.check_composition_prediction(None) is NO_ANSWER
    expected = (
        "Not an answer yet: give one of the words 'matrix', 'quaternion' or 'same', in quotes"
    )
    res = ex.check_composition_prediction(27)
    assert not res and res.message == expected + "; you gave the number 27."
    res = ex.check_composition_prediction("euler")
    assert not res and res.message == expected + "; you gave the string 'euler'."


# --- check_quaternion_batch_bytes ----------------------------------------------------------------


def test_bytes_right_answer_is_nbytes():
    n = 10**6
    assert ex.check_quaternion_batch_bytes(rl.Quaternion.identity(n).array.nbytes, n=n)
    assert ex.check_quaternion_batch_bytes(3.2e7, n=n)
    assert ex.check_quaternion_batch_bytes(1000 * 32, n=1000)


@pytest.mark.parametrize(
    ("answer", "words"),
    [
        (16 * 10**6, "float32"),
        (72 * 10**6, "3x3 matrices"),
        (24 * 10**6, "3 floats per rotation"),
        (4 * 10**6, "counts floats"),
        (32, "one quaternion"),
        (32, "n of them"),
        (32.0, "one quaternion"),
        (30.517578125, "mebibytes"),
        (32, "megabytes"),  # for n = 10**6, 32 is also the batch in MB: both are said
        (64, "count the components"),
        (31_900_000, "Close"),
        (12345, "count the components"),
    ],
)
def test_bytes_diagnoses(answer, words):
    res = ex.check_quaternion_batch_bytes(answer, n=10**6)
    assert not res and words in res.message


def test_bytes_no_answer_and_bad_input():
    assert ex.check_quaternion_batch_bytes(None) is NO_ANSWER
    expected = "Not an answer yet: give a number of bytes (an int such as 123_456); you gave "
    res = ex.check_quaternion_batch_bytes("32 MB")
    assert not res and res.message == expected + "the string '32 MB'."
    res = ex.check_quaternion_batch_bytes(True)
    assert not res and res.message == expected + "the truth value True."
    with pytest.raises(ValueError, match="positive integer"):
        ex.check_quaternion_batch_bytes(32, n=0)
    assert not ex.check_quaternion_batch_bytes(float("inf"))


# --- check_hinge_trig_calls ----------------------------------------------------------------------


def test_hinge_right_answer():
    res = ex.check_hinge_trig_calls((2, 2))
    assert res and "cos θ/2" in res.message
    assert ex.check_hinge_trig_calls([2, 2])


@pytest.mark.parametrize(
    ("answer", "words"),
    [
        ((2, 0), "made from θ"),
        ((6, 0), "Euler angles"),
        ((1, 1), "two calls"),
        ((3, 2), "Direct"),
        ((2, 4), "Via q"),
    ],
)
def test_hinge_diagnoses(answer, words):
    res = ex.check_hinge_trig_calls(answer)
    assert not res and words in res.message


def test_hinge_no_answer_and_bad_input():
    assert ex.check_hinge_trig_calls(None) is NO_ANSWER
    expected = "Not an answer yet: give a pair of counts (direct, via quaternion), e.g. (3, 1)"
    for bad, gave in (
        ("2, 2", "the string '2, 2'"),
        ((2, 2, 2), "a tuple of 3 items"),
        (("2", 2), "a count that is the string '2'"),
    ):
        res = ex.check_hinge_trig_calls(bad)
        assert not res and res.message == f"{expected}; you gave {gave}."
