"""Tests of the Tait-Bryan notebook's checkers (rotlib.exercises.tait_bryan)."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

import rotlib as rl
from rotlib import exercises as ex
from rotlib import sym

YPR = np.array([0.3, -0.2, 1.0])
R = rl.rot_z(YPR[0]) @ rl.rot_y(YPR[1]) @ rl.rot_x(YPR[2])  # independent of euler_to_matrix

psi, theta, phi = sp.symbols("psi theta phi")
Z, Y, X = sym.rot_z(psi), sym.rot_y(theta), sym.rot_x(phi)
alpha, gamma = sp.symbols("alpha gamma")


# --- check_yaw_pitch_roll ---------------------------------------------------------------------


def test_ypr_no_answer():
    assert ex.check_yaw_pitch_roll(None, R) is ex.NO_ANSWER


def test_ypr_accepts_right_angles_and_the_matrix_to_euler_result():
    assert ex.check_yaw_pitch_roll(YPR, R)
    assert ex.check_yaw_pitch_roll(list(YPR), R).correct
    assert ex.check_yaw_pitch_roll(rl.matrix_to_euler(R, "ZYX"), R)


def test_ypr_accepts_any_triple_at_the_lock():
    locked = rl.rot_z(0.7) @ rl.rot_y(np.pi / 2) @ rl.rot_x(0.3)
    assert ex.check_yaw_pitch_roll([0.4, np.pi / 2, 0.0], locked)
    assert ex.check_yaw_pitch_roll([0.9, np.pi / 2, 0.5], locked)
    assert not ex.check_yaw_pitch_roll([0.9, np.pi / 2, -0.5], locked)


@pytest.mark.parametrize(
    ("answer", "phrase"),
    [
        (YPR[::-1], "reversed order"),
        (rl.matrix_to_euler(R, "zyx"), "extrinsic order 'zyx'"),
        (np.rad2deg(YPR), "degrees"),
        (YPR * [1, -1, 1], "pitch has the wrong sign"),
        (rl.matrix_to_euler(R.T, "ZYX"), "R^T"),
        ([0.3, -0.2, 1.1], "at entry"),
        ([1.0, 2.0], "three angles"),
        ([0.3, -0.2, np.nan], "NaN"),
    ],
)
def test_ypr_rejects_with_reason(answer, phrase):
    r = ex.check_yaw_pitch_roll(answer, R)
    assert not r
    assert phrase in r.message


def test_ypr_out_of_range_is_almost():
    other = [YPR[0] + np.pi, np.pi - YPR[1], YPR[2] - np.pi]  # same matrix, pitch > pi/2
    assert np.allclose(rl.euler_to_matrix(other, "ZYX"), R)
    r = ex.check_yaw_pitch_roll(other, R)
    assert not r and "pitch" in r.message and "outside [-π/2, π/2]" in r.message
    r = ex.check_yaw_pitch_roll([YPR[0], YPR[1], YPR[2] + 2 * np.pi], R)
    assert not r and "roll φ" in r.message and "2π" in r.message


@pytest.mark.parametrize(
    ("bad", "gave"),
    [
        ("0.3, -0.2, 1.0", "the string '0.3, -0.2, 1.0'"),
        ([psi, 0.0, 1.0], "a list of 3 items whose entry [0] is the symbol psi"),
        ({"psi": 0.3}, "the dict {'psi': 0.3}"),
    ],
)
def test_ypr_type_errors(bad, gave):
    res = ex.check_yaw_pitch_roll(bad, R)
    assert not res
    assert res.message.startswith("Not an answer yet: give three angles (psi, theta, phi)")
    assert res.message.endswith(f"you gave {gave}.")


def test_ypr_nan():
    res = ex.check_yaw_pitch_roll([0.3, np.nan, 1.0], R)
    assert not res and "NaN or infinity in your angles" in res.message


def test_ypr_rejects_a_non_rotation_as_R():
    with pytest.raises(ValueError):
        ex.check_yaw_pitch_roll(YPR, 2 * np.eye(3))


# --- check_yaw_pitch_roll_matrix --------------------------------------------------------------


def test_matrix_no_answer():
    assert ex.check_yaw_pitch_roll_matrix(None) is ex.NO_ANSWER


def test_matrix_accepts_right_product_with_any_symbol_assumptions():
    assert ex.check_yaw_pitch_roll_matrix(Z * Y * X)
    p2, t2, f2 = sp.symbols("psi theta phi", real=True)
    assert ex.check_yaw_pitch_roll_matrix(sym.euler_to_matrix([p2, t2, f2], "ZYX"))
    assert ex.check_yaw_pitch_roll_matrix(sp.ImmutableMatrix(Z * Y * X))


@pytest.mark.parametrize(
    ("answer", "phrase"),
    [
        (X * Y * Z, "extrinsic order 'zyx'"),
        (Y * Z * X, "R_y(θ) R_z(ψ) R_x(φ): the factors are in the wrong order"),
        (Z * Y.T * X, "R_z(ψ) R_y(-θ) R_x(φ): the order is right but R_y(θ)"),
        ((Z * Y * X).T, "R^T = R^-1"),
        (Z * Y, "differs from R_z(ψ) R_y(θ) R_x(φ)"),
        (sp.eye(2), "shape (2, 2)"),
        (Z * Y * sym.rot_x(sp.Symbol("q")), "symbol(s) q"),
    ],
)
def test_matrix_rejects_with_reason(answer, phrase):
    r = ex.check_yaw_pitch_roll_matrix(answer)
    assert not r
    assert phrase in r.message


@pytest.mark.parametrize(
    ("bad", "gave"),
    [
        (np.eye(3), "an array of shape (3, 3)"),
        ([[1, 0, 0], [0, 1, 0], [0, 0, 1]], "a list of 3 items"),
        ("Rz*Ry*Rx", "the string 'Rz*Ry*Rx'"),
    ],
)
def test_matrix_type_errors(bad, gave):
    res = ex.check_yaw_pitch_roll_matrix(bad)
    assert not res
    assert res.message.startswith("Not an answer yet: give a SymPy 3x3 Matrix in the symbols")
    assert res.message.endswith(f"you gave {gave}.")


def test_matrix_nan():
    res = ex.check_yaw_pitch_roll_matrix(sp.Matrix(3, 3, [sp.nan] * 9))
    assert not res and "NaN or infinity" in res.message and "SymPy 3x3 Matrix" in res.message


# --- check_lock_combination -------------------------------------------------------------------


def test_lock_no_answer():
    assert ex.check_lock_combination(None) is ex.NO_ANSWER


@pytest.mark.parametrize(
    ("seq", "beta", "c"),
    [
        ("XYZ", np.pi / 2, alpha + gamma),
        ("XYZ", -sp.pi / 2, alpha - gamma),
        ("ZYX", sp.pi / 2, alpha - gamma),
        ("ZYX", -np.pi / 2, alpha + gamma),
        ("XYZ", np.pi / 2, alpha + gamma + 2 * sp.pi),  # up to 2 pi
    ],
)
def test_lock_accepts(seq, beta, c):
    assert ex.check_lock_combination(c, seq=seq, beta=beta)


def test_lock_matches_sympy():
    # the accepted answer for XYZ at pi/2 is an identity SymPy can confirm
    a, g = sp.symbols("alpha gamma", real=True)
    lhs = sym.euler_to_matrix([a, sp.pi / 2, g], "XYZ")
    rhs = sym.rot_x(a + g) * sym.rot_y(sp.pi / 2)
    assert (lhs - rhs).applyfunc(lambda e: sp.expand_trig(e).expand()) == sp.zeros(3, 3)


@pytest.mark.parametrize(
    ("c", "phrase"),
    [
        (alpha - gamma, "other lock, β = -π/2"),
        (-alpha - gamma, "wrong sign overall"),
        (alpha, "is not the locked matrix"),
        (sp.Integer(1), "is not the locked matrix"),
        (alpha + sp.Symbol("beta"), "symbol(s) beta"),
    ],
)
def test_lock_rejects_with_reason(c, phrase):
    r = ex.check_lock_combination(c)
    assert not r
    assert phrase in r.message


@pytest.mark.parametrize(
    ("bad", "gave"),
    [
        ("alpha + gamma", "the string 'alpha + gamma'"),
        (sp.Matrix([alpha]), "a SymPy matrix of shape (1, 1) that still contains symbols (alpha)"),
        ([alpha, gamma], "a list of 2 items"),
        (True, "the truth value True"),
    ],
)
def test_lock_type_errors(bad, gave):
    res = ex.check_lock_combination(bad)
    assert not res
    assert res.message.startswith("Not an answer yet: give one SymPy expression in the symbols")
    assert res.message.endswith(f"you gave {gave}.")


def test_symbolic_answers_without_a_real_value():
    res = ex.check_lock_combination(sp.sqrt(alpha - 10))  # numpy gives nan: no real value
    assert not res and "could not be evaluated to a real number" in res.message
    res = ex.check_yaw_pitch_roll_matrix(sp.Matrix(3, 3, [sp.sqrt(psi - 10)] * 9))
    assert not res and "could not be evaluated to numbers" in res.message


def test_lock_nan():
    res = ex.check_lock_combination(float("nan"))
    assert not res and "NaN or infinity" in res.message and "alpha and gamma" in res.message


def test_lock_value_errors():
    with pytest.raises(ValueError, match="pi/2"):
        ex.check_lock_combination(alpha + gamma, beta=0.3)
    with pytest.raises(ValueError, match="intrinsic Tait-Bryan"):
        ex.check_lock_combination(alpha + gamma, seq="ZXZ")
    with pytest.raises(ValueError, match="intrinsic Tait-Bryan"):
        ex.check_lock_combination(alpha + gamma, seq="xyz")


# --- check_pitch_nose_direction (the prediction) --------------------------------------------


def test_nose_no_answer():
    assert ex.check_pitch_nose_direction(None) is ex.NO_ANSWER


@pytest.mark.parametrize(("pitch", "right"), [(0.3, "down"), (1.2, "down"), (-0.3, "up")])
def test_nose_right_answer_follows_the_rotation(pitch, right):
    # independently of the checker: the nose R_y(pitch) e_x, built from cos and sin
    nose = np.array([np.cos(pitch), 0.0, -np.sin(pitch)])
    assert (nose[2] < 0) == (right == "down")
    assert ex.check_pitch_nose_direction(right, pitch=pitch)
    assert ex.check_pitch_nose_direction(f"  {right.upper()} ", pitch=pitch)
    wrong = {"up": "down", "down": "up"}[right]
    r = ex.check_pitch_nose_direction(wrong, pitch=pitch)
    assert not r and "Right-hand rule" in r.message and f"goes {right}, not {wrong}" in r.message


@pytest.mark.parametrize(
    ("answer", "phrase"),
    [("left", "vertical plane"), ("right", "the yaw"), ("forward", "one word")],
)
def test_nose_rejects_with_reason(answer, phrase):
    r = ex.check_pitch_nose_direction(answer)
    assert not r
    assert phrase in r.message


@pytest.mark.parametrize(
    ("bad", "gave"),
    [
        (-1, "the number -1"),
        (1.0, "the number 1"),
        (["down"], "a list of 1 item"),
        (sp.Symbol("down"), "the symbol down"),
        (float("nan"), "the number nan"),
    ],
)
def test_nose_type_errors(bad, gave):
    res = ex.check_pitch_nose_direction(bad)
    assert not res
    assert res.message == (
        f"Not an answer yet: give the word 'up' or 'down', in quotes (a string); you gave {gave}."
    )


@pytest.mark.parametrize("pitch", [0.0, np.pi / 2, 2.0])
def test_nose_value_errors(pitch):
    with pytest.raises(ValueError, match="pitch"):
        ex.check_pitch_nose_direction("down", pitch=pitch)


# --- the lock checker of notebook 02 (rotlib.exercises.euler) on Tait-Bryan sequences ----------
# Notebook 03 relies on it: a Tait-Bryan sequence locks where cos β = 0, not where sin β = 0.

TAIT_BRYAN = list(rl.TAIT_BRYAN_SEQUENCES)


@pytest.mark.parametrize("seq", TAIT_BRYAN)
def test_tait_bryan_locks_where_cos_vanishes(seq):
    # independently: the gimbal map's determinant, numerically, is 0 exactly at ±π/2
    intrinsic = seq.upper() if seq.islower() else seq
    dets = [abs(np.linalg.det(_gimbal_map(intrinsic, b))) for b in (np.pi / 2, -np.pi / 2)]
    assert max(dets) < 1e-15 and abs(np.linalg.det(_gimbal_map(intrinsic, 0.0))) > 0.5
    assert ex.check_gimbal_lock_betas([np.pi / 2, -np.pi / 2], seq)
    assert ex.check_gimbal_lock_betas([sp.pi / 2, -sp.pi / 2], seq)


@pytest.mark.parametrize("seq", ["ZYX", "XYZ", "yxz"])
def test_tait_bryan_lock_rejects_the_proper_euler_values(seq):
    r = ex.check_gimbal_lock_betas([0.0, np.pi], seq)
    assert not r
    assert "missing" in r.message and "π/2" in r.message and "cos β = 0" in r.message
    assert "cos β = 1.000" in r.message  # the extra β = 0: cos 0 = 1, a sin would give 0


def _gimbal_map(seq, b, a=0.4):
    i, j, k = ("XYZ".index(c) for c in seq)
    R1 = rl.rot_axis(i, a)
    return np.column_stack([np.eye(3)[:, i], R1[:, j], (R1 @ rl.rot_axis(j, b))[:, k]])


def test_ypr_hand_rounded_answer_is_close():
    angles = np.array([0.3137, -0.2219, 1.0441])
    R_odd = rl.rot_z(angles[0]) @ rl.rot_y(angles[1]) @ rl.rot_x(angles[2])
    r = ex.check_yaw_pitch_roll(np.round(angles, 2), R_odd)
    assert not r and r.message.startswith("Close:") and "more digits" in r.message
    r = ex.check_yaw_pitch_roll(np.round(angles, 1) + [0.2, 0, 0], R_odd)  # far off: not "close"
    assert not r and r.message.startswith("Not yet:") and "at entry" in r.message
