"""The checkers of notebook 01 (rotation matrix): right answers pass, wrong ones are explained."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

import rotlib as rl
from rotlib import exercises as ex
from rotlib import sym

Q = np.pi / 2
CYCLIC = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])


def test_exported():
    for name in (
        "check_x_to_y_y_to_z",
        "check_world_x_then_world_z",
        "check_which_are_rotations",
        "MATRICES_TO_CLASSIFY",
    ):
        assert name in ex.matrices.__all__
        assert hasattr(ex, name)


# --- exercise 1 ----------------------------------------------------------------------------------


def test_cyclic_matrix_really_turns_x_to_y_and_y_to_z():
    # independent of the checker: the expected matrix does what the exercise asks
    assert np.allclose(CYCLIC @ [1, 0, 0], [0, 1, 0])
    assert np.allclose(CYCLIC @ [0, 1, 0], [0, 0, 1])
    assert rl.is_rotation_matrix(CYCLIC)


@pytest.mark.parametrize(
    "answer",
    [
        CYCLIC,
        CYCLIC.tolist(),
        sp.Matrix(CYCLIC.astype(int)),
        rl.frame_to_matrix([0, 1, 0], [0, 0, 1], [1, 0, 0]),
        sym.rot_x(sp.pi / 2) * sym.rot_y(sp.pi / 2),
    ],
)
def test_x_to_y_accepts(answer):
    r = ex.check_x_to_y_y_to_z(answer)
    assert r and r.correct
    assert "Correct" in r.message


def test_x_to_y_no_answer():
    r = ex.check_x_to_y_y_to_z(None)
    assert not r
    assert r is ex.NO_ANSWER


def test_x_to_y_transpose_is_named():
    r = ex.check_x_to_y_y_to_z(CYCLIC.T)
    assert not r
    assert "transpose" in r.message and "rows" in r.message


def test_x_to_y_left_handed_third_column():
    bad = CYCLIC.copy()
    bad[:, 2] *= -1
    r = ex.check_x_to_y_y_to_z(bad)
    assert not r
    assert "left-handed" in r.message and "column 3" in r.message


def test_x_to_y_names_the_wrong_column():
    bad = CYCLIC.copy()
    bad[:, 1] = [0.0, 1.0, 0.0]
    r = ex.check_x_to_y_y_to_z(bad)
    assert not r
    assert "column 2 (the image of y)" in r.message
    assert "column 1" not in r.message and "column 3" not in r.message


def test_x_to_y_identity_all_columns_wrong():
    r = ex.check_x_to_y_y_to_z(np.eye(3))
    assert not r
    for c in (1, 2, 3):
        assert f"column {c}" in r.message


def test_x_to_y_wrong_shape():
    r = ex.check_x_to_y_y_to_z(np.eye(2))
    assert not r
    assert r.message.startswith("Not an answer yet: give a 3x3 matrix of numbers")
    assert r.message.endswith("; you gave a 2x2 array.")


@pytest.mark.parametrize(
    ("bad", "gave"),
    [
        ("R", "the string 'R'"),
        ({"a": 1}, "the dict {'a': 1}"),
        (object(), "an object of type object"),
        (sp.Matrix(3, 3, sp.symbols("a:9")), "still contains symbols (a0, a1, a2, a3, …)"),
        ([[0, 0, 1], [1, 0], [0, 1, 0]], "entries have different lengths"),
        ([[0, 0, 1], [1, 0, None], [0, 1, 0]], "entry [1][2] is None"),
    ],
)
def test_x_to_y_wrong_kind(bad, gave):
    r = ex.check_x_to_y_y_to_z(bad)
    assert not r
    assert r.message.startswith("Not an answer yet: give a 3x3 matrix of numbers")
    assert "; you gave " in r.message and gave in r.message


def test_x_to_y_nan():
    r = ex.check_x_to_y_y_to_z([[0, 0, 1], [1, 0, 0], [0, np.nan, 0]])
    assert not r and "NaN or infinity in your matrix" in r.message and "3x3 matrix" in r.message


# --- exercise 2 ----------------------------------------------------------------------------------


def test_world_x_then_z_accepts_numeric_and_symbolic():
    assert ex.check_world_x_then_world_z(rl.rot_z(Q) @ rl.rot_x(Q))
    assert ex.check_world_x_then_world_z(sym.rot_z(sp.pi / 2) * sym.rot_x(sp.pi / 2))
    # the same rotation read with body axes (first z, then x about the turned frame's x),
    # built from the axis-angle form of that second step: R(90°, R_z x) R_z
    Rz = rl.rot_z(Q)
    assert ex.check_world_x_then_world_z(rl.axis_angle_to_matrix(Rz[:, 0], Q) @ Rz)


def test_world_x_then_z_expected_is_right():
    # independent of the checker: apply x first, then z, to the vectors one after the other
    R = rl.rot_z(Q) @ rl.rot_x(Q)
    for e in np.eye(3):
        assert np.allclose(R @ e, rl.rot_z(Q) @ (rl.rot_x(Q) @ e))


def test_world_x_then_z_swapped_order():
    r = ex.check_world_x_then_world_z(rl.rot_x(Q) @ rl.rot_z(Q))
    assert not r
    assert "other order" in r.message and "Swap" in r.message


def test_world_x_then_z_inverse():
    r = ex.check_world_x_then_world_z((rl.rot_z(Q) @ rl.rot_x(Q)).T)
    assert not r
    assert "inverse" in r.message


def test_world_x_then_z_single_factor_and_degrees():
    assert "R_z(90°) alone" in ex.check_world_x_then_world_z(rl.rot_z(Q)).message
    r = ex.check_world_x_then_world_z(rl.rot_z(90.0) @ rl.rot_x(90.0))
    assert not r and "radians" in r.message


def test_world_x_then_z_not_a_rotation_and_other_rotation():
    r = ex.check_world_x_then_world_z(2 * np.eye(3))
    assert not r and "not even a rotation" in r.message
    r = ex.check_world_x_then_world_z(rl.rot_y(Q))
    assert not r and "entry" in r.message


@pytest.mark.parametrize(
    ("bad", "gave"),
    [
        ("Rz Rx", "the string 'Rz Rx'"),
        ([["a", "b", "c"]] * 3, "a list of 3 items whose entry [0][0] is the string 'a'"),
        (object(), "an object of type object"),
    ],
)
def test_world_x_then_z_wrong_kind(bad, gave):
    r = ex.check_world_x_then_world_z(bad)
    assert not r
    assert r.message.startswith("Not an answer yet: give a 3x3 matrix of numbers")
    assert r.message.endswith(f"you gave {gave}.")


# --- exercise 3 ----------------------------------------------------------------------------------


def test_classify_truth_matches_is_rotation_matrix():
    # independent check of the expected verdicts
    Ms = ex.MATRICES_TO_CLASSIFY
    assert [rl.is_rotation_matrix(M) for M in Ms] == [False, True, False]
    assert np.isclose(np.linalg.det(Ms[0]), -1.0)
    assert np.allclose(Ms[0].T @ Ms[0], np.eye(3))


def test_classify_accepts():
    assert ex.check_which_are_rotations([False, True, False])
    assert ex.check_which_are_rotations((False, True, False))
    assert ex.check_which_are_rotations(np.array([False, True, False]))


def test_classify_explains_reflection():
    r = ex.check_which_are_rotations([True, True, False])
    assert not r
    assert "M[0]" in r.message and "det = -1" in r.message
    assert "M[1]" not in r.message and "M[2]" not in r.message


def test_classify_explains_stretch_and_rotation():
    r = ex.check_which_are_rotations([False, False, True])
    assert "M[1] is a rotation" in r.message and "M[2] is not a rotation" in r.message


def test_classify_wrong_length():
    r = ex.check_which_are_rotations([False, True])
    assert not r and "three" in r.message


@pytest.mark.parametrize(
    ("bad", "gave"),
    [
        ("FTF", "the string 'FTF'"),
        ([1, 0, 1], "a list of 3 items whose entry [0] is the number 1"),
        (3, "the number 3"),
        ({"a": True}, "the dict {'a': True}"),
    ],
)
def test_classify_wrong_kind(bad, gave):
    r = ex.check_which_are_rotations(bad)
    assert not r
    assert r.message.startswith("Not an answer yet: give a list of three truth values")
    assert r.message.endswith(f"you gave {gave}.")


def test_classify_none():
    assert ex.check_which_are_rotations(None) is ex.NO_ANSWER


def test_nan_matrix_is_named_not_accepted():
    bad = CYCLIC.copy()
    bad[0, 0] = np.nan
    for check in (ex.check_x_to_y_y_to_z, ex.check_world_x_then_world_z):
        r = check(bad)
        assert not r and "NaN" in r.message


# --- exercise 4: the prediction, R_y(90°) z -----------------------------------------------------


def test_ry_expected_image_is_right():
    # independent of the checker: the right-hand rule about y carries z to x (z x x = y)
    assert np.allclose(np.cross([0, 0, 1], [1, 0, 0]), [0, 1, 0])
    assert np.allclose(rl.rot_y(Q) @ [0, 0, 1], [1, 0, 0])


@pytest.mark.parametrize(
    "answer", [[1, 0, 0], (1.0, 0.0, 0.0), np.array([[1.0], [0.0], [0.0]]), sp.Matrix([1, 0, 0])]
)
def test_ry_accepts(answer):
    r = ex.check_ry_quarter_turn_of_z(answer)
    assert r and "Correct" in r.message


@pytest.mark.parametrize(
    ("answer", "words"),
    [
        ([-1, 0, 0], "sign error"),  # R_y(-90°): the classic mistake
        ([0, 0, 1], "does not stay"),
        ([0, 0, -1], "half turn"),
        ([0, 1, 0], "y component"),
        ([0, -1, 0], "y component"),
        ([0.999, 0, 0.01], "Close"),  # hand-rounded
        ([2, 0, 0], "length 2"),
        ([0.6, 0, 0.8], "wrong angle"),
        ([1, 0], "shape (2,)"),
        ([np.nan, 0, 0], "NaN"),
    ],
)
def test_ry_diagnoses(answer, words):
    r = ex.check_ry_quarter_turn_of_z(answer)
    assert not r and words in r.message


def test_ry_none_and_wrong_kind():
    assert ex.check_ry_quarter_turn_of_z(None) is ex.NO_ANSWER
    for bad, gave in (
        ("x", "the string 'x'"),
        ({"x": 1}, "the dict {'x': 1}"),
        (sp.Matrix(sp.symbols("a:3")), "still contains symbols (a0, a1, a2)"),
        (True, "the truth value True"),
    ):
        r = ex.check_ry_quarter_turn_of_z(bad)
        assert not r and r.message.startswith("Not an answer yet: give three numbers")
        assert gave in r.message
    r = ex.check_ry_quarter_turn_of_z([np.inf, 0, 0])
    assert not r and "NaN or infinity in your vector" in r.message and "three numbers" in r.message
