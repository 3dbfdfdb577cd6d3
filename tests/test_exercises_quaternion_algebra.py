"""The checkers of notebook 05 (quaternion algebra): right answers pass, wrong ones explained."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

import rotlib as rl
from rotlib import exercises as ex
from rotlib import sym
from rotlib.exercises import NO_ANSWER

Q, P = [1, 2, -1, 0], [3, 0, 1, 2]
QP = [4, 4, -6, 4]  # by hand: u·v = -1, u×v = (-2, -4, 2)
PQ = [4, 8, 2, 0]  # u×v replaced by v×u


# --- check_product_by_hand ---------------------------------------------------------------------


def test_product_accepts_list_rotlib_and_sympy_quaternions():
    assert ex.check_product_by_hand(QP, Q, P)
    assert ex.check_product_by_hand(rl.Quaternion(*QP), rl.Quaternion(*Q), P)
    assert ex.check_product_by_hand(sym.Quaternion(*QP), Q, P)
    assert "(4, 4, -6, 4)" in ex.check_product_by_hand(QP, Q, P).message


def test_product_no_answer():
    assert ex.check_product_by_hand(None, Q, P) is NO_ANSWER


def test_product_diagnoses_the_reversed_order():
    res = ex.check_product_by_hand(PQ, Q, P)
    assert not res and "other order" in res.message


def test_product_diagnoses_the_dropped_cross_product():
    res = ex.check_product_by_hand([4, 6, -2, 2], Q, P)
    assert not res and "cross product is missing" in res.message


def test_product_diagnoses_the_sign_of_u_dot_v():
    res = ex.check_product_by_hand([2, 4, -6, 4], Q, P)
    assert not res and "sign of u·v" in res.message


def test_product_diagnoses_a_missing_u_dot_v_and_a_flipped_sign_and_rounding():
    assert "missing −u·v" in ex.check_product_by_hand([3, 4, -6, 4], Q, P).message
    assert "flipped" in ex.check_product_by_hand([-4, -4, 6, -4], Q, P).message
    q, p = [0.31, 0.17, -0.73, 0.23], [0.97, -0.41, 0.53, 0.61]
    exact = (rl.Quaternion(*q) * rl.Quaternion(*p)).array
    assert ex.check_product_by_hand(exact, q, p)
    assert "round to more digits" in ex.check_product_by_hand(np.round(exact, 3), q, p).message


def test_product_names_the_wrong_component():
    res = ex.check_product_by_hand([4, 4, -6, 5], Q, P)
    assert not res and "components z" in res.message
    assert "scalar part" in ex.check_product_by_hand([7, 4, -6, 4], Q, P).message


def test_product_shapes_nan_and_types():
    assert "four components" in ex.check_product_by_hand([4, -6, 4], Q, P).message
    # a wrong shape is read by the shared parser: "give four numbers ...; you gave a 4x4 array."
    assert ex.check_product_by_hand(np.eye(4), Q, P).message.endswith("you gave a 4x4 array.")
    assert "NaN" in ex.check_product_by_hand([np.nan, 0, 0, 0], Q, P).message
    for bad, gave in (
        ("4 + 4i - 6j + 4k", "the string '4 + 4i - 6j + 4k'"),
        ("4,4,-6,4", "the string '4,4,-6,4'"),  # the answer of the issue, typed as a string
        ({"s": 4}, "the dict {'s': 4}"),
        (True, "the truth value True"),
        ([4, 4, -6, sp.Symbol("k")], "a list of 4 items whose entry [3] is the symbol k"),
    ):
        res = ex.check_product_by_hand(bad, Q, P)
        assert not res
        assert res.message == (
            "Not an answer yet: give four numbers (s, x, y, z) as a list or a rotlib.Quaternion; "
            f"you gave {gave}."
        )
    with pytest.raises(ValueError, match="one quaternion"):
        ex.check_product_by_hand(QP, [1, 2, 3], P)


# --- check_inverse_by_hand ---------------------------------------------------------------------

QI = [1, 2, -2, 4]  # |q|² = 25
INV = [0.04, -0.08, 0.08, -0.16]


def test_inverse_accepts_the_right_answer():
    assert ex.check_inverse_by_hand(INV, QI)
    assert ex.check_inverse_by_hand(rl.Quaternion(*QI).inverse(), QI)
    assert ex.check_inverse_by_hand(None, QI) is NO_ANSWER


def test_inverse_is_checked_against_q_times_answer_equals_one():
    rng = np.random.default_rng(3)
    for _ in range(10):
        q = rng.standard_normal(4)
        a = (rl.Quaternion(*q).conj() / float(q @ q)).array
        assert np.allclose((rl.Quaternion(*q) * rl.Quaternion(*a)).array, [1, 0, 0, 0])
        assert ex.check_inverse_by_hand(a, q)


def test_inverse_diagnoses_the_conjugate_alone():
    res = ex.check_inverse_by_hand([1, -2, 2, -4], QI)
    assert not res and "conjugate" in res.message and "|q|²" in res.message


def test_inverse_of_a_unit_quaternion_is_its_conjugate():
    q = [0.6, 0.0, 0.8, 0.0]
    assert ex.check_inverse_by_hand([0.6, 0.0, -0.8, 0.0], q)


def test_inverse_diagnoses_typical_slips():
    assert "divided by |q|" in ex.check_inverse_by_hand([0.2, -0.4, 0.4, -0.8], QI).message
    assert "must change sign" in ex.check_inverse_by_hand([0.04, 0.08, -0.08, 0.16], QI).message
    assert "negated the scalar" in ex.check_inverse_by_hand([-0.04, 0.08, -0.08, 0.16], QI).message
    recip = ex.check_inverse_by_hand([1, 0.5, -0.5, 0.25], QI)
    assert "component by component" in recip.message
    rounded = ex.check_inverse_by_hand([0.04, -0.08, 0.08, -0.161], QI)
    assert "round to more digits" in rounded.message
    other = ex.check_inverse_by_hand([1, 1, 1, 1], QI)
    assert not other and "q times your answer" in other.message


def test_inverse_types_and_zero():
    res = ex.check_inverse_by_hand("q*/25", QI)
    assert not res and res.message.startswith("Not an answer yet: give four numbers (s, x, y, z)")
    assert res.message.endswith("you gave the string 'q*/25'.")
    res = ex.check_inverse_by_hand([np.inf, 0, 0, 0], QI)
    assert (
        not res
        and "NaN or infinity in your answer" in res.message
        and "four numbers" in res.message
    )
    with pytest.raises(ValueError, match="no inverse"):
        ex.check_inverse_by_hand(INV, [0, 0, 0, 0])


# --- check_commutator_direction ----------------------------------------------------------------

QC, PC = [1, 1, 0, 0], [1, 0, 1, 0]  # u = i, v = j: qp − pq = (0, 2k)


def test_direction_accepts_any_positive_multiple():
    for a in ([0, 0, 1], [0, 0, 2], np.array([0.0, 0.0, 0.3])):
        assert ex.check_commutator_direction(a, QC, PC)
    assert ex.check_commutator_direction(None, QC, PC) is NO_ANSWER


def test_direction_is_twice_u_cross_v_for_random_quaternions():
    rng = np.random.default_rng(11)
    for _ in range(10):
        q, p = rl.Quaternion(*rng.standard_normal(4)), rl.Quaternion(*rng.standard_normal(4))
        diff = (q * p - p * q).array
        assert abs(diff[0]) < 1e-12
        assert ex.check_commutator_direction(diff[1:], q, p)
        assert not ex.check_commutator_direction(-diff[1:], q, p)


def test_direction_diagnoses_the_opposite_and_zero():
    opp = ex.check_commutator_direction([0, 0, -1], QC, PC)
    assert not opp and "Opposite" in opp.message
    zero = ex.check_commutator_direction([0, 0, 0], QC, PC)
    assert not zero and "not 0" in zero.message


def test_direction_diagnoses_an_answer_along_u_or_v():
    for a, name in (([1, 0, 0], "along u"), ([0, 1, 0], "along v"), ([1, 1, 0], "along u + v")):
        res = ex.check_commutator_direction(a, QC, PC)
        assert not res and name in res.message and "cancel" in res.message


def test_direction_parallel_vector_parts_commute():
    q, p = [1, 0, 0, 2], [3, 0, 0, -1]
    assert ex.check_commutator_direction([0, 0, 0], q, p)
    assert "parallel" in ex.check_commutator_direction([0, 0, 1], q, p).message


def test_direction_other_answers_shapes_and_types():
    res = ex.check_commutator_direction([1, 0, 1], QC, PC)
    assert not res and "45° away" in res.message
    assert "only the vector part" in ex.check_commutator_direction([0, 0, 0, 1], QC, PC).message
    assert "shape" in ex.check_commutator_direction([[0, 0, 1]], QC, PC).message
    assert "NaN" in ex.check_commutator_direction([0, np.nan, 1], QC, PC).message
    res = ex.check_commutator_direction("k", QC, PC)
    assert not res and res.message.startswith("Not an answer yet: give three numbers")
    assert res.message.endswith("you gave the string 'k'.")
