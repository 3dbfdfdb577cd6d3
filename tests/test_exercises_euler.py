"""The checkers of the Euler-angles notebook: right answers pass, wrong ones are explained."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
import sympy as sp

import rotlib as rl
from rotlib import exercises as ex
from rotlib.exercises.euler import product_formula

ANGLES = [0.7, 1.1, -0.4]


def test_checkers_are_exported():
    for name in ("check_euler_matrix", "check_euler_angles", "check_gimbal_lock_betas"):
        assert name in ex.euler.__all__
        assert callable(getattr(ex, name))


@pytest.mark.parametrize(
    ("seq", "formula"),
    [
        ("ZXZ", "R_z(α) R_x(β) R_z(γ)"),
        ("zxz", "R_z(γ) R_x(β) R_z(α)"),
        ("ZYX", "R_z(α) R_y(β) R_x(γ)"),
        ("xyz", "R_z(γ) R_y(β) R_x(α)"),
    ],
)
def test_product_formula(seq, formula):
    assert product_formula(seq) == formula


# --- check_euler_matrix ----------------------------------------------------------------------


def test_matrix_right_answer():
    a, b, c = ANGLES
    res = ex.check_euler_matrix(rl.rot_z(a) @ rl.rot_x(b) @ rl.rot_z(c), ANGLES, "ZXZ")
    assert res and "R_z(α) R_x(β) R_z(γ)" in res.message


def test_matrix_sympy_answer_accepted():
    a, b, c = ANGLES
    M = sp.Matrix(rl.rot_z(a) @ rl.rot_x(b) @ rl.rot_z(c))
    assert ex.check_euler_matrix(M, ANGLES, "ZXZ")


@pytest.mark.parametrize("seq", ["ZXZ", "XYX", "ZYX", "zxz", "xyz"])
def test_matrix_right_for_every_sequence(seq):
    assert ex.check_euler_matrix(rl.euler_to_matrix(ANGLES, seq), ANGLES, seq)


def test_matrix_none_is_no_answer():
    res = ex.check_euler_matrix(None, ANGLES, "ZXZ")
    assert not res and res is ex.NO_ANSWER


def test_matrix_reversed_order_is_explained_as_extrinsic():
    a, b, c = ANGLES
    res = ex.check_euler_matrix(rl.rot_z(c) @ rl.rot_x(b) @ rl.rot_z(a), ANGLES, "ZXZ")
    assert not res
    assert "reversed order" in res.message and "extrinsic 'zxz'" in res.message
    assert "R_z(α) R_x(β) R_z(γ)" in res.message


def test_matrix_reversed_order_for_extrinsic_target():
    res = ex.check_euler_matrix(rl.euler_to_matrix(ANGLES, "ZYX"), ANGLES, "zyx")
    assert not res and "intrinsic 'ZYX'" in res.message


def test_matrix_transpose_is_explained():
    res = ex.check_euler_matrix(rl.euler_to_matrix(ANGLES, "ZXZ").T, ANGLES, "ZXZ")
    assert not res and "transpose" in res.message


def test_matrix_wrong_axis_is_named():
    a, b, c = ANGLES
    res = ex.check_euler_matrix(rl.rot_z(a) @ rl.rot_y(b) @ rl.rot_z(c), ANGLES, "ZXZ")
    assert not res and "'ZYZ'" in res.message and "wrong axis" in res.message


def test_matrix_wrong_entry_is_located():
    M = rl.euler_to_matrix(ANGLES, "ZXZ").copy()
    M[1, 2] += 0.5
    res = ex.check_euler_matrix(M, ANGLES, "ZXZ")
    assert not res and "(1, 2)" in res.message and "not even a rotation" in res.message


def test_matrix_missing_factor_is_a_rotation_but_wrong():
    a, b, _ = ANGLES
    res = ex.check_euler_matrix(rl.rot_z(a) @ rl.rot_x(b), ANGLES, "ZXZ")
    assert not res and "differs" in res.message and "not even" not in res.message


def test_matrix_wrong_shape():
    res = ex.check_euler_matrix(np.eye(2), ANGLES, "ZXZ")
    assert not res and "shape (2, 2)" in res.message


SYMBOLIC = sp.Matrix(sp.symbols("a:9")).reshape(3, 3)


@pytest.mark.parametrize(
    ("bad", "gave"),
    [
        ("R", "the string 'R'"),
        ({"a": 1}, "the dict {'a': 1}"),
        ([[1, 2], [3]], "a nested list whose entries have different lengths"),
        (
            SYMBOLIC,
            "a SymPy matrix of shape (3, 3) that still contains symbols (a0, a1, a2, a3, …)",
        ),
    ],
)
def test_matrix_wrong_kind_is_explained(bad, gave):
    res = ex.check_euler_matrix(bad, ANGLES, "ZXZ")
    assert not res
    assert res.message == (
        "Not an answer yet: give a 3x3 matrix of numbers (numpy array or nested list); "
        f"you gave {gave}."
    )
    res = ex.check_euler_matrix(np.full((3, 3), np.nan), ANGLES, "ZXZ")
    assert not res and "NaN or infinity in your matrix" in res.message


def test_matrix_bad_sequence_and_angles():
    with pytest.raises(TypeError):
        ex.check_euler_matrix(np.eye(3), ANGLES, 3)
    with pytest.raises(ValueError):
        ex.check_euler_matrix(np.eye(3), ANGLES, "ZZX")
    with pytest.raises(TypeError):
        ex.check_euler_matrix(np.eye(3), [1.0, 2.0], "ZXZ")


# --- check_euler_angles ----------------------------------------------------------------------

R_GIVEN = rl.rot_y(0.9) @ rl.rot_x(-0.5)


def _zxz_by_hand(R):
    return [
        np.arctan2(R[0, 2], -R[1, 2]),
        np.arctan2(np.hypot(R[2, 0], R[2, 1]), R[2, 2]),
        np.arctan2(R[2, 0], R[2, 1]),
    ]


def test_angles_right_answer_in_ranges():
    res = ex.check_euler_angles(_zxz_by_hand(R_GIVEN), R_GIVEN, "ZXZ")
    assert res and "in rotlib's ranges" in res.message


def test_angles_equivalent_answer_accepted_with_range_note():
    a, b, c = _zxz_by_hand(R_GIVEN)
    for other in ([a + np.pi, -b, c + np.pi], [a + 2 * np.pi, b, c - 2 * np.pi]):
        res = ex.check_euler_angles(other, R_GIVEN, "ZXZ")
        assert res and "outside rotlib's ranges" in res.message


def test_angles_locked_matrix_accepts_any_split():
    R = rl.rot_z(0.5)
    for split in ([0.5, 0.0, 0.0], [0.2, 0.0, 0.3], [-1.0, 0.0, 1.5]):
        res = ex.check_euler_angles(split, R, "ZXZ")
        assert res and "gimbal-locked" in res.message and "α + γ" in res.message
    R_pi = rl.euler_to_matrix([0.4, np.pi, 0.1], "ZXZ")
    res = ex.check_euler_angles([0.5, np.pi, 0.2], R_pi, "ZXZ")
    assert res and "α - γ" in res.message


def test_angles_checker_emits_no_warning():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        ex.check_euler_angles([0.5, 0.0, 0.0], rl.rot_z(0.5), "ZXZ")


def test_angles_swapped_alpha_gamma():
    res = ex.check_euler_angles(_zxz_by_hand(R_GIVEN)[::-1], R_GIVEN, "ZXZ")
    assert not res and "swapped" in res.message


def test_angles_degrees():
    res = ex.check_euler_angles(np.degrees(_zxz_by_hand(R_GIVEN)), R_GIVEN, "ZXZ")
    assert not res and "degrees" in res.message


def test_angles_transpose():
    a, b, c = _zxz_by_hand(R_GIVEN)
    res = ex.check_euler_angles([-c, -b, -a], R_GIVEN, "ZXZ")
    assert not res and "transpose" in res.message


def test_angles_wrong_names_an_entry():
    res = ex.check_euler_angles([1.0, 2.0, 3.0], R_GIVEN, "ZXZ")
    assert not res and "at entry" in res.message


def test_angles_wrong_count_and_none():
    assert ex.check_euler_angles(None, R_GIVEN) is ex.NO_ANSWER
    res = ex.check_euler_angles([1.0, 2.0], R_GIVEN)
    assert not res and "three numbers" in res.message


def test_angles_other_sequences():
    for seq in ("YZY", "zyz", "ZYX"):
        found = rl.matrix_to_euler(R_GIVEN, seq)
        assert ex.check_euler_angles(found, R_GIVEN, seq)


@pytest.mark.parametrize(
    ("bad", "gave"),
    [
        ("0.1 0.2 0.3", "the string '0.1 0.2 0.3'"),
        (object(), "an object of type object"),
        (sp.symbols("a b c"), "a tuple of 3 items whose entry [0] is the symbol a"),
    ],
)
def test_angles_wrong_kind_is_explained(bad, gave):
    res = ex.check_euler_angles(bad, R_GIVEN, "ZXZ")
    assert not res
    assert res.message == (
        f"Not an answer yet: give three angles (alpha, beta, gamma) in radians; you gave {gave}."
    )


def test_angles_target_must_be_rotation():
    with pytest.raises(ValueError):
        ex.check_euler_angles([0.0, 0.0, 0.0], np.diag([1.0, 1.0, -1.0]), "ZXZ")


# --- check_gimbal_lock_betas -----------------------------------------------------------------


@pytest.mark.parametrize("seq", rl.PROPER_EULER_SEQUENCES)
def test_lock_proper(seq):
    assert ex.check_gimbal_lock_betas([0.0, np.pi], seq)
    assert ex.check_gimbal_lock_betas([np.pi, 0, np.pi], seq)  # repeated values count once


@pytest.mark.parametrize("seq", rl.TAIT_BRYAN_SEQUENCES)
def test_lock_tait_bryan(seq):
    assert ex.check_gimbal_lock_betas([np.pi / 2, -np.pi / 2], seq)
    assert ex.check_gimbal_lock_betas([sp.pi / 2, -sp.pi / 2], seq)  # SymPy numbers


def test_lock_sympy_set_from_solveset():
    be = sp.Symbol("beta", real=True)
    sol = sp.solveset(sp.cos(be), be, sp.Interval.Lopen(-sp.pi, sp.pi))
    assert ex.check_gimbal_lock_betas(list(sol), "ZYX")
    assert ex.check_gimbal_lock_betas(set(sol), "ZYX")


def test_lock_missing_and_extra_are_named():
    res = ex.check_gimbal_lock_betas([0.0], "ZXZ")
    assert not res and "missing β = π" in res.message
    res = ex.check_gimbal_lock_betas([0.0, np.pi / 2], "ZYX")
    assert not res and "missing β = -π/2" in res.message and "not a lock: β = 0" in res.message
    res = ex.check_gimbal_lock_betas(np.pi / 2, "ZYX")  # a bare number is one value
    assert not res and "missing β = -π/2" in res.message


def test_lock_degrees_and_none():
    res = ex.check_gimbal_lock_betas([90, -90], "ZYX")
    assert not res and "degrees" in res.message
    assert ex.check_gimbal_lock_betas(None, "ZYX") is ex.NO_ANSWER


@pytest.mark.parametrize(
    ("bad", "gave"),
    [
        ("0, pi", "the string '0, pi'"),
        ([sp.Symbol("b")], "a list of 1 item whose entry [0] is the symbol b"),
        ({"beta": 0}, "the dict {'beta': 0}"),
        (True, "the truth value True"),
    ],
)
def test_lock_wrong_kind_is_explained(bad, gave):
    res = ex.check_gimbal_lock_betas(bad, "ZXZ")
    assert not res
    assert res.message == (
        f"Not an answer yet: give a list of angles in radians, e.g. [0.1, 0.2]; you gave {gave}."
    )
    assert (
        "NaN or infinity in your β values" in ex.check_gimbal_lock_betas([0, np.nan], "ZXZ").message
    )
    assert ex.check_gimbal_lock_betas(sp.pi / 2, "ZYX").message.startswith("Not yet: missing")


@pytest.mark.parametrize(
    ("answer", "seq", "same_as"),
    [
        ([np.pi / 2, 3 * np.pi / 2], "ZYX", "-π/2"),
        ([0.0, -np.pi], "ZXZ", "π"),
        ([sp.pi / 2, 3 * sp.pi / 2], "ZYX", "-π/2"),
    ],
)
def test_lock_outside_requested_interval_is_not_accepted(answer, seq, same_as):
    res = ex.check_gimbal_lock_betas(answer, seq)
    assert not res and "(-π, π]" in res.message and f"same angle as {same_as}" in res.message


def test_lock_nan():
    res = ex.check_gimbal_lock_betas([0.0, np.nan], "ZXZ")
    assert not res and "NaN" in res.message


def test_angles_negative_beta_is_outside_proper_ranges():
    # alpha and gamma in [-pi, pi]; only beta < 0 is out of range
    a, b, c = 0.5, 1.0, -2.0
    R = rl.euler_to_matrix([a, b, c], "ZXZ")
    twin = [a - np.pi, -b, c + np.pi]
    assert abs(twin[0]) <= np.pi and abs(twin[2]) <= np.pi
    res = ex.check_euler_angles(twin, R, "ZXZ")
    assert res and "outside rotlib's ranges" in res.message


def test_angles_tait_bryan_lock_is_at_cos_beta_zero():
    R = rl.euler_to_matrix([0.3, np.pi / 2, 0.2], "ZYX")
    res = ex.check_euler_angles([0.3, np.pi / 2, 0.2], R, "ZYX")
    assert res and "gimbal-locked" in res.message
    R0 = rl.euler_to_matrix([0.3, 0.0, 0.2], "ZYX")  # beta = 0 is no lock for Tait-Bryan
    res = ex.check_euler_angles([0.3, 0.0, 0.2], R0, "ZYX")
    assert res and "gimbal-locked" not in res.message and "in rotlib's ranges" in res.message


def test_angles_and_matrix_nan():
    res = ex.check_euler_angles([np.nan, 1.0, 0.0], R_GIVEN, "ZXZ")
    assert not res and "NaN" in res.message
    M = rl.euler_to_matrix(ANGLES, "ZXZ").copy()
    M[0, 0] = np.nan
    res = ex.check_euler_matrix(M, ANGLES, "ZXZ")
    assert not res and "NaN" in res.message
