"""The checkers of notebook 07 (interpolation): right answers pass, wrong ones are explained."""

from __future__ import annotations

import numpy as np
import pytest

import rotlib as rl
from rotlib import exercises as ex
from rotlib.exercises import NO_ANSWER

C8, S8 = np.cos(np.pi / 8), np.sin(np.pi / 8)

# --- check_long_way_turn ---------------------------------------------------------------------


def test_long_way_right_answer_is_what_rotlib_does():
    # independent: integrate the signed turn about z along rl.slerp without the flip
    q = rl.slerp(rl.Quaternion.identity(), ex.LONG_WAY_Q1, np.linspace(0, 1, 721), shortest=False)
    heading = np.unwrap(np.arctan2(q.rotate([1, 0, 0])[:, 1], q.rotate([1, 0, 0])[:, 0]))
    signed = np.degrees(heading[-1] - heading[0])
    assert np.isclose(signed, -240.0)
    assert ex.check_long_way_turn(signed)
    assert ex.check_long_way_turn(-240)
    assert ex.check_long_way_turn(np.float64(-240.0))


def test_long_way_no_answer():
    assert ex.check_long_way_turn(None) is NO_ANSWER


@pytest.mark.parametrize(
    ("wrong", "phrase"),
    [
        (120, "short way"),
        (240, "which way?"),
        (-120, "more than 180°"),
        (60, "2α"),
        (-60, "2α"),
        (480, "[0°, 180°]"),
        (np.radians(-240), "radians"),
        (np.radians(120), "radians"),
        (-240.2, "rounded"),
        (0, "does turn"),
        (17, "Compute Δq"),
    ],
)
def test_long_way_diagnoses(wrong, phrase):
    res = ex.check_long_way_turn(wrong)
    assert not res
    assert phrase in res.message


def test_long_way_bad_input():
    for bad, gave in (("-240", "the string '-240'"), (True, "the truth value True")):
        res = ex.check_long_way_turn(bad)
        assert not res
        assert res.message == (
            f"Not an answer yet: give a number (an angle in degrees); you gave {gave}."
        )
    assert "one number" in ex.check_long_way_turn([1, 2]).message
    assert "NaN" in ex.check_long_way_turn(np.nan).message


# --- check_slerp_halfway ---------------------------------------------------------------------


def test_halfway_right_answer_is_rotlibs_slerp_and_minus_q_counts():
    q1 = rl.Quaternion.from_axis_angle([0, 0, 1], np.pi / 2)
    mid = rl.slerp(rl.Quaternion.identity(), q1, 0.5)
    assert ex.check_slerp_halfway(mid)
    assert ex.check_slerp_halfway(mid.array.tolist())
    res = ex.check_slerp_halfway(-mid)
    assert res
    assert "−q" in res.message


def test_halfway_no_answer():
    assert ex.check_slerp_halfway(None) is NO_ANSWER


@pytest.mark.parametrize(
    ("wrong", "phrase"),
    [
        ([np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)], "q₁ itself"),
        ([(1 + np.cos(np.pi / 4)) / 2, 0, 0, np.sin(np.pi / 4) / 2], "chord"),
        ([0, 0, S8, C8], "scalar last"),
        ([np.cos(22.5), 0, 0, np.sin(22.5)], "radians"),
        ([C8, 0, 0, -S8], "wrong way"),
        ([0.9239, 0, 0, 0.3827], "Close"),
        ([1, 1, 0, 0], "length"),
        ([C8, S8, 0, 0], "away from"),
    ],
)
def test_halfway_diagnoses(wrong, phrase):
    res = ex.check_slerp_halfway(wrong)
    assert not res
    assert phrase in res.message


def test_halfway_bad_input():
    res = ex.check_slerp_halfway("0.92, 0, 0, 0.38")
    assert not res
    assert res.message.startswith("Not an answer yet: give a rotlib.Quaternion or four numbers")
    assert res.message.endswith("you gave the string '0.92, 0, 0, 0.38'.")
    assert ex.check_slerp_halfway([1, 0, 0]).message.endswith(
        "four numbers (s, x, y, z); you gave 3 numbers."
    )
    assert "NaN" in ex.check_slerp_halfway([np.nan, 0, 0, 1]).message


# --- check_slerp_quarter_angle ---------------------------------------------------------------


def test_quarter_right_answer_is_what_rotlib_measures():
    measured = rl.slerp(ex.QUARTER_Q0, ex.QUARTER_Q1, 0.25).angle_to(ex.QUARTER_Q0)
    assert np.isclose(measured, np.pi / 6)
    assert ex.check_slerp_quarter_angle(measured)


def test_quarter_no_answer():
    assert ex.check_slerp_quarter_angle(None) is NO_ANSWER


@pytest.mark.parametrize(
    ("wrong", "phrase"),
    [
        (np.pi / 12, "2tα"),
        (30, "degrees"),
        (0.5236, "Close"),
        (np.pi / 8, "q₀'s own rotation"),
        (np.pi / 2, "to q₁"),
        (2 * np.pi / 3, "whole way"),
        (1.0, "Find α"),
    ],
)
def test_quarter_diagnoses(wrong, phrase):
    res = ex.check_slerp_quarter_angle(wrong)
    assert not res
    assert phrase in res.message


def test_quarter_bad_input():
    res = ex.check_slerp_quarter_angle("pi/6")
    assert not res
    assert res.message == (
        "Not an answer yet: give a number (an angle in radians); you gave the string 'pi/6'."
    )
    assert "NaN" in ex.check_slerp_quarter_angle(float("inf")).message
    assert "one number" in ex.check_slerp_quarter_angle(np.zeros(2)).message
