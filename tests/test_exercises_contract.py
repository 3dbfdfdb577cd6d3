"""The contract of every checker in rotlib.exercises: whatever the student types, one ✘ line.

A checker is called in a notebook as ``ex.check_xxx(answer, ...)``; the answer is the student's,
the other arguments the notebook author's. For any answer that is not a right one (None, a string,
NaN, a wrong shape, a dict, a bool, symbols, ...) the checker returns a falsy CheckResult that
displays as one line starting with ✘, never a traceback. The table below gives each checker the
arguments its notebook passes; a new checker without an entry fails
:func:`test_every_checker_has_an_entry`.
"""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

import rotlib as rl
from rotlib import exercises as ex

C = np.sqrt(0.5)
x = sp.Symbol("x")
Q_08 = [np.cos(np.pi / 4), np.sin(np.pi / 4), 0, 0]

# name: (the other arguments, as the notebook passes them; an answer of the wrong shape)
CHECKERS = {
    # 01 rotation matrix
    "check_x_to_y_y_to_z": ({}, np.eye(2)),
    "check_ry_quarter_turn_of_z": ({}, [1, 0]),
    "check_which_are_rotations": ({}, [True, False]),
    "check_world_x_then_world_z": ({}, [[0, 0, 1], [1, 0, 0]]),
    # 02 Euler angles
    "check_euler_matrix": ({"angles": [0.4, 1.0, -0.3], "seq": "ZXZ"}, np.eye(4)),
    "check_euler_angles": ({"R": rl.rot_y(0.9) @ rl.rot_x(-0.5), "seq": "ZXZ"}, [0.1, 0.2]),
    "check_gimbal_lock_betas": ({"seq": "ZYX"}, [[np.pi / 2], [-np.pi / 2, 0]]),
    # 03 Tait-Bryan
    "check_pitch_nose_direction": ({"pitch": 0.3}, ["down"]),
    "check_yaw_pitch_roll": ({"R": rl.rot_y(0.7) @ rl.rot_x(-0.4) @ rl.rot_z(1.1)}, [0.3, 0.2]),
    "check_yaw_pitch_roll_matrix": ({}, sp.eye(2)),
    "check_lock_combination": ({"seq": "XYZ", "beta": sp.pi / 2}, [sp.Symbol("alpha")] * 2),
    # 04 axis-angle
    "check_rodrigues_by_hand": ({"v": [1, 0, 0], "a": [1, 1, 0], "theta": np.pi / 2}, [1, 0]),
    "check_cross_product_matrix": ({"u": [2, -1, 3]}, [2, -1, 3]),
    "check_axis_angle_of_matrix": (
        {"R": np.array([[0, 0, 1], [1, 0, 0], [0, 1, 0]])},
        ([1, 1], 2.0),
    ),
    "check_slerp_vectors": ({"u": [1, 0, 0], "v": [-0.5, np.sqrt(3) / 2, 0], "t": 0.25}, [1, 0]),
    "check_composed_axis_prediction": (
        {"first": [1, 0, 0], "second": [0, 1, 0], "angle": np.pi / 2},
        [1, 1, -1, 0],
    ),
    # 05 quaternion algebra
    "check_product_by_hand": ({"q": [1, 2, -1, 0], "p": [3, 0, 1, 2]}, [4, 4, -6]),
    "check_inverse_by_hand": ({"q": [1, 2, -2, 4]}, [0.04, -0.08, 0.08, -0.16, 0]),
    "check_commutator_direction": ({"q": [1, 1, 0, 0], "p": [1, 0, 1, 0]}, [0, 0]),
    # 06 rotation by quaternions
    "check_quaternion_turns_x": ({}, [0, 1]),
    "check_composed_quaternion": ({"first": [C, C, 0, 0], "then": [C, 0, C, 0]}, [0.5] * 3),
    "check_quaternion_from_axis_angle": ({"axis": [1, 1, 1], "angle": 2 * np.pi / 3}, [0.5] * 5),
    # 07 interpolation
    "check_slerp_halfway": ({}, [np.cos(np.pi / 8), 0, np.sin(np.pi / 8)]),
    "check_slerp_quarter_angle": ({}, [np.pi / 6, np.pi / 6]),
    "check_long_way_turn": ({}, [-240, 120]),
    # 08 the quaternion derivative
    "check_q_dot_at_start": ({"q0": Q_08, "omega": [0, 0, 2]}, [0, 0, 1]),
    "check_spin_prediction": ({"q0": Q_08, "omega_body": [0, 0, 2], "t": np.pi / 4}, [0, 1]),
    "check_unit_keeping_integrators": ({}, [["B", "D"]]),
    # 09 which representation
    "check_quaternion_batch_bytes": ({"n": 10**6}, [32 * 10**6]),
    "check_hinge_trig_calls": ({}, (2,)),
    "check_composition_prediction": ({}, ["matrix"]),
    # the generic checkers (no notebook calls them yet)
    "check_value": ({"expected": [1.0, 2.0, 3.0]}, [1.0, 2.0]),
    "check_matrix": ({"expected": np.eye(3)}, np.eye(2)),
    "check_expression": ({"expected": x**2, "symbols": [x]}, sp.Matrix([x, x])),
}

NAMES = sorted(n for n in ex.__all__ if n.startswith("check_") and callable(getattr(ex, n)))

# answers a student could type that are right for no exercise
ANYTHING = {
    "string": "4,4,-6,4",
    "empty string": "",
    "number": 3,
    "bool": True,
    "nan": float("nan"),
    "inf": float("inf"),
    "complex": 1j,
    "dict": {"x": 1},
    "set": {1, 2},
    "empty list": [],
    "ragged list": [[1, 2], [3]],
    "None inside": [None, 1, 2],
    "strings inside": ["a", "b", "c"],
    "symbols": sp.Symbol("a") + 1,
    "symbolic vector": sp.Matrix(sp.symbols("a:3")),
    "sympy nan": sp.nan,
    "array of strings": np.array(["1", "2", "3"]),
    "huge number": 10**400,
    "object": object(),
}


def answer(name: str, value: object) -> ex.CheckResult:
    """The checker `name` on the student's `value`, with its notebook's other arguments."""
    kwargs, _ = CHECKERS[name]
    return getattr(ex, name)(value, **kwargs)


def assert_one_cross_line(res: object) -> None:
    assert isinstance(res, ex.CheckResult), res
    assert not res, res
    line = repr(res)
    assert line.startswith("✘ ") and len(line) > 10, line
    assert "\n" not in line and "\r" not in line, line
    assert res._repr_markdown_() == line


def test_every_checker_has_an_entry():
    assert len(NAMES) >= 30
    missing = sorted(set(NAMES) - set(CHECKERS))
    assert not missing, (
        f"add these checkers to CHECKERS, with their notebook's arguments: {missing}"
    )
    assert not sorted(set(CHECKERS) - set(NAMES)), "CHECKERS lists names ex.__all__ does not"


@pytest.mark.parametrize("name", NAMES)
def test_none_is_no_answer(name):
    res = answer(name, None)
    assert_one_cross_line(res)
    assert res.message == ex.NO_ANSWER.message


@pytest.mark.parametrize("name", NAMES)
def test_a_string_is_told_what_is_expected(name):
    res = answer(name, "4,4,-6,4")
    assert_one_cross_line(res)
    assert "'4,4,-6,4'" in res.message  # what the student gave
    assert any(w in res.message for w in ("give", "Answer with")), res.message  # and what to give


@pytest.mark.parametrize("name", NAMES)
def test_nan_is_not_an_answer(name):
    res = answer(name, float("nan"))
    assert_one_cross_line(res)
    assert any(w in res.message for w in ("NaN", "nan", "finite")), res.message


@pytest.mark.parametrize("name", NAMES)
def test_a_wrong_shape_is_not_an_answer(name):
    res = answer(name, CHECKERS[name][1])
    assert_one_cross_line(res)


@pytest.mark.parametrize("name", NAMES)
def test_anything_a_student_types_gives_one_cross_line(name):
    broken = {}
    for kind, value in ANYTHING.items():
        try:
            assert_one_cross_line(answer(name, value))
        except Exception as exc:  # collect them all: one run shows every gap of a checker
            broken[kind] = f"{type(exc).__name__}: {exc}"[:200]
    assert not broken, broken


N = float("nan")
Z = np.zeros((3, 3))
Z[2, 1] = N  # a matrix of the right shape, one entry (not the first) NaN

# name: an answer of the right shape with one NaN entry, not the first (the checkers that want
# words, letters or truth values have none)
NAN_INSIDE = {
    "check_x_to_y_y_to_z": Z,
    "check_ry_quarter_turn_of_z": [1, 0, N],
    "check_world_x_then_world_z": Z,
    "check_euler_matrix": Z,
    "check_euler_angles": [0.1, N, 0.2],
    "check_gimbal_lock_betas": [0.0, N],
    "check_yaw_pitch_roll": [0.3, 0.2, N],
    "check_yaw_pitch_roll_matrix": sp.Matrix(3, 3, [0] * 7 + [sp.nan, 1]),
    "check_lock_combination": sp.Symbol("alpha") + sp.nan * sp.Symbol("gamma"),
    "check_rodrigues_by_hand": [1, 0, N],
    "check_cross_product_matrix": Z,
    "check_axis_angle_of_matrix": ([1, 1, N], 2.0),
    "check_slerp_vectors": [1, N, 0],
    "check_composed_axis_prediction": [1, 1, N],
    "check_product_by_hand": [4, 4, N, 4],
    "check_inverse_by_hand": [0.04, -0.08, 0.08, N],
    "check_commutator_direction": [0, 0, N],
    "check_quaternion_turns_x": [0, N, 0],
    "check_composed_quaternion": [0.5, 0.5, N, -0.5],
    "check_quaternion_from_axis_angle": [0.5, 0.5, 0.5, N],
    "check_slerp_halfway": [1, 0, 0, N],
    "check_q_dot_at_start": [0, 0, N, 0],
    "check_spin_prediction": [0, N, 1],
    "check_hinge_trig_calls": (2, N),
    "check_value": [1.0, 2.0, N],
    "check_matrix": np.diag([1.0, 1.0, N]),
    "check_expression": x * sp.nan,
}


@pytest.mark.parametrize("name", sorted(NAN_INSIDE))
def test_one_nan_entry_in_an_answer_of_the_right_shape(name):
    res = answer(name, NAN_INSIDE[name])
    assert_one_cross_line(res)
    assert any(w in res.message for w in ("NaN", "nan", "finite")), res.message


def test_the_issue_case_of_notebook_05():
    """The issue: "4,4,-6,4" gave a TypeError traceback in notebook 05."""
    res = ex.check_product_by_hand("4,4,-6,4", q=[1, 2, -1, 0], p=[3, 0, 1, 2])
    assert repr(res) == (
        "✘ Not an answer yet: give four numbers (s, x, y, z) as a list or a rotlib.Quaternion; "
        "you gave the string '4,4,-6,4'."
    )
    assert ex.check_product_by_hand([4, 4, -6, 4], q=[1, 2, -1, 0], p=[3, 0, 1, 2])


def test_the_authors_mistakes_still_raise():
    """Only the answer is treated gently: a wrong argument of the exercise is a bug to see."""
    with pytest.raises(ValueError, match="one quaternion"):
        ex.check_product_by_hand("4,4,-6,4", q=[1, 2, 3], p=[3, 0, 1, 2])
    with pytest.raises(TypeError):
        ex.check_product_by_hand([4, 4, -6, 4], p=[3, 0, 1, 2])  # q= forgotten
    with pytest.raises(ValueError):
        ex.check_yaw_pitch_roll("4,4,-6,4", R=2 * np.eye(3))
    with pytest.raises(ValueError, match="pitch"):
        ex.check_pitch_nose_direction(-1, pitch=0.0)
