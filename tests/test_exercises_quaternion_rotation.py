"""The checkers of notebook 06 accept the right answers and diagnose the typical wrong ones."""

from __future__ import annotations

import numpy as np
import pytest

import rotlib as rl
from rotlib import exercises as ex

C = np.sqrt(0.5)


# --- check_quaternion_turns_x (the prediction) ----------------------------------------------


def test_turns_x_right_answer_and_no_answer():
    r = ex.check_quaternion_turns_x([0, 1, 0])
    assert r and "90°" in r.message
    # the rotation itself, computed independently with Rodrigues' formula
    assert ex.check_quaternion_turns_x(rl.rodrigues([1, 0, 0], [0, 0, 1], np.pi / 2))
    r = ex.check_quaternion_turns_x(None)
    assert not r and "No answer yet" in r.message


@pytest.mark.parametrize(
    ("answer", "words"),
    [
        ([C, C, 0], "turned by α = 45°"),  # forgot the factor 2
        ([0, -1, 0], "wrong way"),  # about -z
        ([C, -C, 0], "Two slips"),
        ([0.7071, 0.7071, 0], "turned by α = 45°"),  # rounded, still the half angle
        ([0, 1.0004, 0], "round to more digits"),
        ([0, 2, 0], "length 2"),
        ([0, 0.8, 0.6], "keeps the z coordinate"),
        ([-1, 0, 0], "turned by 180° about z"),
    ],
)
def test_turns_x_diagnoses(answer, words):
    r = ex.check_quaternion_turns_x(answer)
    assert not r
    assert words in r.message


def test_turns_x_other_alpha_and_bad_input():
    assert ex.check_quaternion_turns_x([0.5, np.sqrt(3) / 2, 0], alpha=np.pi / 6)
    assert ex.check_quaternion_turns_x([1, 0]).message == (
        "Not an answer yet: give three numbers (x, y, z), e.g. as a list; you gave 2 numbers."
    )
    res = ex.check_quaternion_turns_x("y")
    assert not res and res.message.startswith("Not an answer yet: give three numbers (x, y, z)")
    assert res.message.endswith("you gave the string 'y'.")
    res = ex.check_quaternion_turns_x([0, np.nan, 0])
    assert (
        not res
        and "NaN or infinity in your vector" in res.message
        and "three numbers" in res.message
    )


# --- check_quaternion_from_axis_angle ---------------------------------------------------------

AXIS, ANGLE = [1, 1, 1], 2 * np.pi / 3
Q = np.array([0.5, 0.5, 0.5, 0.5])


def test_from_axis_angle_accepts_q_and_minus_q():
    assert ex.check_quaternion_from_axis_angle(Q, AXIS, ANGLE)
    r = ex.check_quaternion_from_axis_angle(-Q, AXIS, ANGLE)
    assert r and "double cover" in r.message
    assert ex.check_quaternion_from_axis_angle(
        rl.Quaternion.from_axis_angle(AXIS, ANGLE).array, AXIS, ANGLE
    )
    assert "No answer yet" in ex.check_quaternion_from_axis_angle(None, AXIS, ANGLE).message


def _quat(half, axis):
    return np.r_[np.cos(half), np.sin(half) * np.asarray(axis, dtype=float)]


@pytest.mark.parametrize(
    ("answer", "words"),
    [
        (_quat(ANGLE, np.ones(3) / np.sqrt(3)), "full angle"),
        (_quat(ANGLE / 2, [1, 1, 1]), "unit vector"),
        (_quat(60.0, np.ones(3) / np.sqrt(3)), "as radians"),
        (np.r_[0.5, 0.5, 0.5, 0.5004], "round to more digits"),
        (np.r_[1.0, 1.0, 1.0, 1.0], "|q| = 2"),
        (np.r_[0.0, 1.0, 0.0, 0.0], "rotation by 180° about (1, 0, 0)"),
    ],
)
def test_from_axis_angle_diagnoses(answer, words):
    r = ex.check_quaternion_from_axis_angle(answer, AXIS, ANGLE)
    assert not r
    assert words in r.message


def test_from_axis_angle_conjugate_is_the_wrong_way_round():
    # for 120 deg about (1, 1, 1), q* = -(cos 120, sin 120 a): the full-angle message comes first;
    # about z by 90 deg the two slips differ
    r = ex.check_quaternion_from_axis_angle([C, 0, 0, -C], [0, 0, 1], np.pi / 2)
    assert not r and "wrong way round" in r.message
    r = ex.check_quaternion_from_axis_angle([0, 0, 0, 1], [0, 0, 1], np.pi / 2)
    assert not r and "full angle" in r.message


def test_from_axis_angle_scalar_last():
    # 90 deg about z: (c, 0, 0, c); scalar last would be (0, 0, c, c)
    assert ex.check_quaternion_from_axis_angle([C, 0, 0, C], [0, 0, 1], np.pi / 2)
    scalar_last = [0, 0, np.sin(np.pi / 6), np.cos(np.pi / 6)]
    r = ex.check_quaternion_from_axis_angle(scalar_last, [0, 0, 1], np.pi / 3)
    assert not r and "scalar part last" in r.message


def test_from_axis_angle_bad_input():
    res = ex.check_quaternion_from_axis_angle("1/2, 1/2, 1/2, 1/2", AXIS, ANGLE)
    assert not res and res.message.startswith("Not an answer yet: give four numbers (s, x, y, z)")
    assert res.message.endswith("you gave the string '1/2, 1/2, 1/2, 1/2'.")
    res = ex.check_quaternion_from_axis_angle([1, 0, 0], AXIS, ANGLE)
    assert not res and res.message.startswith("Not an answer yet: give four numbers (s, x, y, z)")
    assert res.message.endswith("; you gave 3 numbers.")
    assert "zero quaternion" in ex.check_quaternion_from_axis_angle([0] * 4, AXIS, ANGLE).message
    with pytest.raises(ValueError, match="axis"):
        ex.check_quaternion_from_axis_angle(Q, [0, 0, 0], ANGLE)


# --- check_composed_quaternion ---------------------------------------------------------------

FIRST, THEN = [C, C, 0, 0], [C, 0, C, 0]  # 90 deg about x, then 90 deg about y


def test_composed_right_answer_is_q_prime_q():
    # independent: the quaternion of the matrix product R_y(90) R_x(90)
    q = rl.Quaternion.from_matrix(rl.rot_y(np.pi / 2) @ rl.rot_x(np.pi / 2)).array
    r = ex.check_composed_quaternion(q, FIRST, THEN)
    assert r and "right" in r.message
    assert np.allclose(q, [0.5, 0.5, 0.5, -0.5])
    r = ex.check_composed_quaternion(-q, FIRST, THEN)
    assert r and "double" in r.message


@pytest.mark.parametrize(
    ("answer", "words"),
    [
        ([0.5, 0.5, 0.5, 0.5], "reversed order"),  # q q'
        ([2 * C, C, C, 0], "not the sum"),
        ([np.sqrt(2 / 3), np.sqrt(1 / 6), np.sqrt(1 / 6), 0], "not the sum"),
        ([0.5, 0.5, 0.5, -0.5004], "round to more digits"),
        ([1, 1, 1, -1], "|q| = 2"),
        ([1, 0, 0, 0], "the identity"),
    ],
)
def test_composed_diagnoses(answer, words):
    r = ex.check_composed_quaternion(answer, FIRST, THEN)
    assert not r
    assert words in r.message


def test_composed_bad_input():
    assert "No answer yet" in ex.check_composed_quaternion(None, FIRST, THEN).message
    res = ex.check_composed_quaternion({"s": 0.5}, FIRST, THEN)
    assert not res and res.message.startswith("Not an answer yet: give four numbers (s, x, y, z)")
    assert res.message.endswith("you gave the dict {'s': 0.5}.")
    with pytest.raises(ValueError, match="quaternions"):
        ex.check_composed_quaternion([1, 0, 0, 0], [1, 0, 0], THEN)
