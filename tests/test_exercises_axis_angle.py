"""The checkers of notebook 04 (axis-angle): right answers pass, wrong ones are explained."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

import rotlib as rl
from rotlib import exercises as ex
from rotlib.exercises import NO_ANSWER

U = np.array([2.0, -1.0, 3.0])


# --- check_cross_product_matrix ------------------------------------------------------------------


def test_skew_accepts_the_right_matrix_numpy_list_and_sympy():
    K = rl.skew(U)
    assert ex.check_cross_product_matrix(K, U)
    assert ex.check_cross_product_matrix(K.tolist(), U)
    assert ex.check_cross_product_matrix(sp.Matrix([[0, -3, -1], [3, 0, -2], [1, 2, 0]]), U)


def test_skew_no_answer():
    assert ex.check_cross_product_matrix(None, U) is NO_ANSWER
    assert not ex.check_cross_product_matrix(None, U)


def test_skew_recognises_the_slides_matrix():
    res = ex.check_cross_product_matrix(ex.slide_cross_product_matrix(U), U)
    assert not res
    assert "printed on the slide" in res.message
    assert "antisymmetric" in res.message


def test_slide_matrix_is_really_wrong():
    S = ex.slide_cross_product_matrix(U)
    v = np.array([0.3, -0.7, 1.1])
    assert not np.allclose(S @ v, np.cross(U, v))
    assert not np.allclose(S.T, -S)


def test_skew_recognises_the_transpose():
    res = ex.check_cross_product_matrix(rl.skew(U).T, U)
    assert not res
    assert "transpose" in res.message


def test_skew_names_the_wrong_entry():
    K = rl.skew(U)
    K[2, 0] = 5.0
    res = ex.check_cross_product_matrix(K, U)
    assert not res
    assert "entry (2, 0)" in res.message
    assert "-u_y" in res.message
    assert "antisymmetric" in res.message


def test_skew_wrong_entry_formulas_match_the_true_matrix():
    # every off-diagonal entry: the formula the checker prints is the entry of skew(u)
    for i in range(3):
        for j in range(3):
            K = rl.skew(U)
            K[i, j] += 1.0
            msg = ex.check_cross_product_matrix(K, U).message
            formula = msg.split("it should be ")[1].split(" =")[0]
            values = {"0": 0.0}
            for n, name in enumerate("xyz"):
                values[f"u_{name}"], values[f"-u_{name}"] = U[n], -U[n]
            assert values[formula] == rl.skew(U)[i, j], (i, j, formula)


def test_skew_wrong_shape_and_nan():
    assert "shape" in ex.check_cross_product_matrix(np.eye(2), U).message
    assert "NaN" in ex.check_cross_product_matrix(np.full((3, 3), np.nan), U).message


def test_skew_type_errors():
    for bad, gave in (
        ("[[0, -3, -1]]", "the string '[[0, -3, -1]]'"),
        ([[0, "a", 1], [1, 2, 3], [1, 2, 3]], "a list of 3 items whose entry [0][1] is the string"),
        (sp.Matrix(3, 3, sp.symbols("a:9")), "that still contains symbols (a0, a1, a2, a3, …)"),
    ):
        res = ex.check_cross_product_matrix(bad, U)
        assert not res and res.message.startswith("Not an answer yet: give a 3x3 matrix of numbers")
        assert gave in res.message


# --- check_axis_angle_of_matrix ------------------------------------------------------------------

A = np.array([2.0, -1.0, 2.0]) / 3.0
TH = 2.0
R = rl.axis_angle_to_matrix(A, TH)


@pytest.mark.parametrize(
    "axis, angle",
    [(A, TH), (-A, -TH), (-A, 2 * np.pi - TH), (A, TH + 2 * np.pi), (A, TH - 4 * np.pi)],
)
def test_axis_angle_accepts_every_equivalent(axis, angle):
    res = ex.check_axis_angle_of_matrix((axis, angle), R)
    assert res, res.message
    assert "(−a, −θ)" in res.message


def test_axis_angle_accepts_lists_and_the_library_answer():
    assert ex.check_axis_angle_of_matrix(rl.matrix_to_axis_angle(R), R)
    assert ex.check_axis_angle_of_matrix([list(A), TH], R)


def test_axis_angle_no_answer():
    assert ex.check_axis_angle_of_matrix(None, R) is NO_ANSWER


def test_axis_angle_wrong_way():
    res = ex.check_axis_angle_of_matrix((A, -TH), R)
    assert not res
    assert "wrong way" in res.message
    res = ex.check_axis_angle_of_matrix((-A, TH), R)
    assert "wrong way" in res.message


def test_axis_angle_right_axis_wrong_angle():
    res = ex.check_axis_angle_of_matrix((A, 1.0), R)
    assert not res
    assert "the axis is right" in res.message
    assert "2 rad" in res.message


def test_axis_angle_wrong_axis():
    res = ex.check_axis_angle_of_matrix(([1.0, 0.0, 0.0], TH), R)
    assert not res
    assert "moves your axis" in res.message


def test_axis_angle_non_unit_axis():
    res = ex.check_axis_angle_of_matrix((3 * A, TH), R)
    assert not res
    assert "unit vector" in res.message
    assert "length 3" in res.message


def test_axis_angle_bad_shapes():
    assert "3-vector" in ex.check_axis_angle_of_matrix(([1.0, 0.0], TH), R).message
    assert "one number" in ex.check_axis_angle_of_matrix((A, [1.0, 2.0]), R).message


def test_axis_angle_type_errors():
    for bad, gave in (
        (A, "an array of shape (3,)"),
        ("x, 2", "the string 'x, 2'"),
        (("x", TH), "the string 'x'"),
        ((A, np.nan), "the angle is NaN or infinite"),
    ):
        res = ex.check_axis_angle_of_matrix(bad, R)
        assert not res and res.message.startswith("Not an answer yet:")
        assert "a pair (axis, angle): a unit 3-vector and an angle in radians" in res.message
        assert gave in res.message


# --- check_rodrigues_by_hand ---------------------------------------------------------------------

V = np.array([1.0, 2.0, 3.0])
AX = np.array([1.0, 1.0, 1.0])
T = 2 * np.pi / 3


def test_rodrigues_accepts_the_cyclic_permutation():
    # a 120 degree turn about (1, 1, 1) takes x -> y -> z -> x
    assert ex.check_rodrigues_by_hand([3.0, 1.0, 2.0], V, AX, T)
    assert ex.check_rodrigues_by_hand(rl.rodrigues(V, AX, T), V, AX, T)


def test_rodrigues_no_answer():
    assert ex.check_rodrigues_by_hand(None, V, AX, T) is NO_ANSWER


def test_rodrigues_minus_theta():
    res = ex.check_rodrigues_by_hand([2.0, 3.0, 1.0], V, AX, T)
    assert not res
    assert "−θ" in res.message


def test_rodrigues_wrong_axial_part():
    # forgetting the (1 - cos) (a.v) a term
    a = AX / np.linalg.norm(AX)
    wrong = np.cos(T) * V + np.sin(T) * np.cross(a, V)
    res = ex.check_rodrigues_by_hand(wrong, V, AX, T)
    assert not res
    assert "along the axis" in res.message


def test_rodrigues_wrong_length():
    a = AX / np.linalg.norm(AX)
    wrong = rl.rodrigues(V, a, T) + 0.5 * (np.cross(a, V) / np.linalg.norm(np.cross(a, V)))
    res = ex.check_rodrigues_by_hand(wrong, V, AX, T)
    assert not res
    assert "keeps lengths" in res.message


def test_rodrigues_wrong_angle():
    res = ex.check_rodrigues_by_hand(rl.rodrigues(V, AX, 1.0), V, AX, T)
    assert not res
    assert "wrong angle" in res.message


def test_rodrigues_shape_and_type():
    assert "shape" in ex.check_rodrigues_by_hand([1.0, 2.0], V, AX, T).message
    for bad, gave in (("3, 1, 2", "the string '3, 1, 2'"), ({"x": 3}, "the dict {'x': 3}")):
        res = ex.check_rodrigues_by_hand(bad, V, AX, T)
        assert not res
        assert (
            res.message
            == f"Not an answer yet: give three numbers, e.g. as a list; you gave {gave}."
        )


# --- diagnoses asked for in issue 9 --------------------------------------------------------------

V_EX, A_EX, T_EX = [1, 0, 0], [1, 1, 0], np.pi / 2  # the notebook's Rodrigues exercise


def test_rodrigues_hand_rounded_answer_is_close():
    res = ex.check_rodrigues_by_hand([0.5, 0.5, -0.707], V_EX, A_EX, T_EX)
    assert not res
    assert "Close" in res.message and "round to more digits" in res.message.lower()
    assert "keeps lengths" not in res.message


def test_rodrigues_far_answer_is_not_close():
    res = ex.check_rodrigues_by_hand([0.5, 0.5, -0.6], V_EX, A_EX, T_EX)
    assert not res and "Close" not in res.message


def test_rodrigues_unnormalised_axis():
    # the formula with a = (1, 1, 0) as given: (a.v) a = (1, 1, 0), a x v = (0, 0, -1)
    res = ex.check_rodrigues_by_hand([1.0, 1.0, -1.0], V_EX, A_EX, T_EX)
    assert not res
    assert "Normalise a" in res.message
    assert "(1 − cos θ)" not in res.message


def test_rodrigues_unit_axis_given_is_not_blamed_on_normalising():
    # with a unit axis given, the same kind of wrong answer must not hear "normalise"
    a = np.array([1.0, 1.0, 0.0]) / np.sqrt(2)
    res = ex.check_rodrigues_by_hand([1.0, 1.0, -1.0], V_EX, a, T_EX)
    assert not res and "Normalise" not in res.message


R_EX = np.array([[0, 0, 1], [1, 0, 0], [0, 1, 0]])  # the notebook's exercise: 120° about (1,1,1)
AXIS_EX = np.ones(3) / np.sqrt(3)


def test_axis_angle_degrees_recognised():
    res = ex.check_axis_angle_of_matrix((AXIS_EX, 120), R_EX)
    assert not res
    assert "degrees" in res.message and "2.0944 rad" in res.message


def test_axis_angle_large_wrong_number_is_not_called_degrees():
    res = ex.check_axis_angle_of_matrix((AXIS_EX, 100.0), R_EX)
    assert not res and "degrees" not in res.message


def test_axis_angle_swapped_pair():
    res = ex.check_axis_angle_of_matrix((2 * np.pi / 3, AXIS_EX), R_EX)
    assert not res
    assert "swapped" in res.message and "(axis, angle)" in res.message
    assert "in the right order it is correct" in res.message.lower()
    wrong = ex.check_axis_angle_of_matrix((1.0, AXIS_EX), R_EX)
    assert "swapped" in wrong.message and "the axis is right" in wrong.message.lower()


# --- check_slerp_vectors -------------------------------------------------------------------------

U_S, V_S, T_S = [1, 0, 0], [-0.5, np.sqrt(3) / 2, 0], 0.25  # 120° apart: w at 30°


def test_slerp_right_answer_and_no_answer():
    assert ex.check_slerp_vectors([np.sqrt(3) / 2, 0.5, 0], U_S, V_S, T_S)
    assert ex.check_slerp_vectors(rl.slerp_vectors(U_S, V_S, T_S), U_S, V_S, T_S)
    assert ex.check_slerp_vectors(None, U_S, V_S, T_S) is NO_ANSWER


def test_slerp_lerp_and_nlerp():
    lerp = 0.75 * np.array(U_S) + 0.25 * np.array(V_S)
    res = ex.check_slerp_vectors(lerp, U_S, V_S, T_S)
    assert not res and "that is lerp" in res.message
    res = ex.check_slerp_vectors(lerp / np.linalg.norm(lerp), U_S, V_S, T_S)
    assert not res and "normalised lerp" in res.message and "19.11°" in res.message


def test_slerp_swapped_weights():
    res = ex.check_slerp_vectors(rl.slerp_vectors(U_S, V_S, 1 - T_S), U_S, V_S, T_S)
    assert not res and "swapped" in res.message


def test_slerp_rounded_off_plane_not_unit_wrong_angle():
    res = ex.check_slerp_vectors([0.866, 0.5, 0], U_S, V_S, T_S)
    assert not res and "Close" in res.message
    res = ex.check_slerp_vectors([np.sqrt(3) / 2, 0.3, 0.4], U_S, V_S, T_S)
    assert not res and "plane of u and v" in res.message
    res = ex.check_slerp_vectors([2.0, 1.0, 0], U_S, V_S, T_S)
    assert not res and "unit vector" in res.message
    res = ex.check_slerp_vectors([np.cos(0.2), np.sin(0.2), 0], U_S, V_S, T_S)
    assert not res and "11.46° from u" in res.message and "30°" in res.message


def test_slerp_bad_input():
    assert "shape" in ex.check_slerp_vectors([1, 0], U_S, V_S, T_S).message
    assert "NaN" in ex.check_slerp_vectors([np.nan, 0, 0], U_S, V_S, T_S).message
    res = ex.check_slerp_vectors("0.87, 0.5, 0", U_S, V_S, T_S)
    assert not res and res.message.startswith("Not an answer yet: give three numbers")
    assert res.message.endswith("you gave the string '0.87, 0.5, 0'.")
    with pytest.raises(ValueError, match="parallel"):
        ex.check_slerp_vectors([1, 0, 0], U_S, [-2, 0, 0], T_S)


# --- check_composed_axis_prediction --------------------------------------------------------------

X, Y, QUARTER = [1, 0, 0], [0, 1, 0], np.pi / 2


@pytest.mark.parametrize("guess", [[1, 1, -1], [-2, -2, 2], np.array([1, 1, -1]) / np.sqrt(3)])
def test_composed_axis_any_length_and_sign(guess):
    res = ex.check_composed_axis_prediction(guess, X, Y, QUARTER)
    assert res, res.message
    assert "120°" in res.message


def test_composed_axis_is_really_fixed():
    R = rl.axis_angle_to_matrix(Y, QUARTER) @ rl.axis_angle_to_matrix(X, QUARTER)
    c = np.array([1.0, 1.0, -1.0])
    assert np.allclose(R @ c, c)


def test_composed_axis_diagnoses():
    res = ex.check_composed_axis_prediction([1, 1, 0], X, Y, QUARTER)
    assert not res and "rotation vectors" in res.message
    res = ex.check_composed_axis_prediction([1, 1, 1], X, Y, QUARTER)
    assert not res and "other order" in res.message
    res = ex.check_composed_axis_prediction([0, 0, 1], X, Y, QUARTER)
    assert not res and "moves your direction by 90°" in res.message
    res = ex.check_composed_axis_prediction([0, 0, 0], X, Y, QUARTER)
    assert not res and "zero vector" in res.message
    assert ex.check_composed_axis_prediction(None, X, Y, QUARTER) is NO_ANSWER
    res = ex.check_composed_axis_prediction("x + y", X, Y, QUARTER)
    assert not res and res.message.startswith("Not an answer yet: give three numbers")
    assert res.message.endswith("you gave the string 'x + y'.")
