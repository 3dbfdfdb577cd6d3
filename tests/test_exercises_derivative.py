"""The checkers of notebook 08 (the quaternion derivative): right answers pass, wrong ones are
explained. The expected values are computed here with the reference product of
tests/_reference.py (the lecture's formula, hamilton(p, q) = pq, in plain numpy), not by the
checkers' own code."""

from __future__ import annotations

import numpy as np
import pytest
from _reference import hamilton

import rotlib as rl
from rotlib import exercises as ex
from rotlib.exercises import NO_ANSWER

R2 = 1 / np.sqrt(2)
Q0 = [R2, R2, 0.0, 0.0]  # a quarter turn about x
OMEGA = [0.0, 0.0, 2.0]


W = np.array([0.0, *OMEGA])
RIGHT = 0.5 * hamilton(W, Q0)  # = (0, 0, 1/sqrt 2, 1/sqrt 2)
BODY = 0.5 * hamilton(Q0, W)  # = (0, 0, -1/sqrt 2, 1/sqrt 2)


# --- check_q_dot_at_start --------------------------------------------------------------------


def test_q_dot_the_hand_computed_values():
    assert np.allclose(RIGHT, [0, 0, R2, R2]) and np.allclose(BODY, [0, 0, -R2, R2])


def test_q_dot_accepts_the_right_answer_as_list_array_and_quaternion():
    assert ex.check_q_dot_at_start(list(RIGHT), Q0, OMEGA)
    assert ex.check_q_dot_at_start(RIGHT, Q0, OMEGA)
    assert ex.check_q_dot_at_start(rl.Quaternion(*RIGHT), Q0, OMEGA)
    assert ex.check_q_dot_at_start(rl.quaternion_derivative(rl.Quaternion(*Q0), OMEGA), Q0, OMEGA)


def test_q_dot_no_answer():
    assert ex.check_q_dot_at_start(None, Q0, OMEGA) is NO_ANSWER


@pytest.mark.parametrize(
    ("wrong", "phrase"),
    [
        (2 * RIGHT, "Twice the right value"),
        (BODY, "other order"),
        (2 * BODY, "Two slips"),
        (-RIGHT, "sign is flipped"),
        (0.5 * np.array([0.0, *OMEGA]), "at the identity"),
    ],
)
def test_q_dot_diagnoses(wrong, phrase):
    res = ex.check_q_dot_at_start(wrong, Q0, OMEGA)
    assert not res
    assert phrase in res.message


def test_q_dot_other_wrong_answer_reports_the_tangency():
    res = ex.check_q_dot_at_start([0.3, 0.0, 0.0, 0.0], Q0, OMEGA)
    assert not res
    assert "q0·q̇" in res.message and "Not yet" in res.message


def test_q_dot_wrong_shape_and_bad_input():
    assert "four numbers" in ex.check_q_dot_at_start([0, 0, 1], Q0, OMEGA).message
    res = ex.check_q_dot_at_start("0, 0, 0.7, 0.7", Q0, OMEGA)
    assert not res
    assert res.message == (
        "Not an answer yet: give a rotlib.Quaternion or four numbers (s, x, y, z); "
        "you gave the string '0, 0, 0.7, 0.7'."
    )
    assert "NaN" in ex.check_q_dot_at_start([0, 0, np.nan, 0], Q0, OMEGA).message


# --- check_spin_prediction -------------------------------------------------------------------

T = np.pi / 4  # |omega| t = pi/2: a quarter turn about the body z axis, which is world -y


def spin(**kw):
    return ex.check_spin_prediction(kw.pop("answer"), q0=Q0, omega_body=OMEGA, t=T, **kw)


def test_spin_right_answer_is_plus_z_also_scaled():
    # body z = R_x(90°) z = -y; x turned by +90° about -y is +z (right-hand rule)
    assert spin(answer=[0, 0, 1])
    assert spin(answer=[0, 0, 3.5])


def test_spin_right_answer_from_the_integrator():
    t = np.linspace(0.0, T, 51)
    q = rl.integrate_angular_velocity(rl.Quaternion(*Q0), lambda s: OMEGA, t, frame="body")
    assert spin(answer=q[-1].rotate([1, 0, 0]))


@pytest.mark.parametrize(
    ("wrong", "phrase"),
    [
        ([0, 1, 0], "world axis"),  # x turned about world z by 90°
        ([0, 0, -1], "sense of the turn is reversed"),
        ([R2, 0, R2], "half the angle"),
        ([-1, 0, 0], "twice the angle"),
        ([0, -1, 0], "Two slips"),
        ([1, 0, 0], "where the x axis starts"),
    ],
)
def test_spin_diagnoses(wrong, phrase):
    res = spin(answer=wrong)
    assert not res
    assert phrase in res.message


def test_spin_close_answer_asks_for_more_digits():
    res = spin(answer=[0.01, 0, 1])
    assert not res and "more digits" in res.message


def test_spin_other_axis_and_bad_input():
    # the body y axis: R_x(90°) y = z, turned about -y by 90°: z -> -x... computed by hand:
    # rotation by -90° about y takes z to (-1, 0, 0)
    assert spin(answer=[-1, 0, 0], axis=1)
    assert not spin(answer=[0, 0, 0])
    assert "zero vector" in spin(answer=[0, 0, 0]).message
    res = spin(answer="up")
    assert not res and res.message.startswith("Not an answer yet: give three numbers")
    assert res.message.endswith("you gave the string 'up'.")
    with pytest.raises(TypeError, match="number of seconds"):
        ex.check_spin_prediction([0, 0, 1], Q0, OMEGA, t="pi/4")
    with pytest.raises(ValueError, match="axis must be"):
        spin(answer=[0, 0, 1], axis=3)


# --- check_unit_keeping_integrators -------------------------------------------------------------


def test_integrators_right_answer_any_container_and_case():
    assert ex.check_unit_keeping_integrators({"B", "D"})
    assert ex.check_unit_keeping_integrators(["d", " b"])
    assert ex.check_unit_keeping_integrators(None) is NO_ANSWER


def test_integrators_explains_each_wrong_letter():
    res = ex.check_unit_keeping_integrators({"B", "C", "D"})
    assert not res and "C does not: RK4 drifts" in res.message
    res = ex.check_unit_keeping_integrators({"A", "D"})
    assert "A does not" in res.message and "B is missing" in res.message
    res = ex.check_unit_keeping_integrators({"E"})
    assert "not a choice" in res.message


def test_integrators_the_claims_are_true():
    # the facts the checker states, measured: A and C drift, B and D keep |q| = 1
    t = np.linspace(0.0, 10.0, 401)

    def om(s):
        return [3 * np.cos(s), 3 * np.sin(s), 1.0]

    q0 = rl.Quaternion.identity()
    drift = {
        k: np.abs(rl.integrate_angular_velocity(q0, om, t, method=m, normalize=n).norm() - 1).max()
        for k, (m, n) in {
            "A": ("euler", False),
            "B": ("euler", True),
            "C": ("rk4", False),
            "D": ("exp", False),
        }.items()
    }
    assert drift["A"] > 0.1 and drift["C"] > 1e-10
    assert drift["B"] < 1e-14 and drift["D"] < 1e-13
    assert set(ex.INTEGRATOR_CHOICES) == {"A", "B", "C", "D"}


def test_integrators_bad_input():
    expected = "Not an answer yet: give a set of letters 'A'-'D', e.g. {'A', 'C'}; you gave "
    res = ex.check_unit_keeping_integrators("BD")
    assert not res and res.message == expected + "the string 'BD'."
    res = ex.check_unit_keeping_integrators({1, 2})
    assert not res and res.message == expected + "the set {1, 2}, one of them the number 1."
