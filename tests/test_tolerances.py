"""Every acceptance tolerance of rotlib._tolerances, tested just below, at and just above its value.

A tolerance is a boundary, and the bugs that get through the other tests sit exactly there: ``<``
written for ``<=``, a tolerance ten times too loose, a check that reads the first row of a batch
only. So each tolerance is tested three ways:

* from both sides with the default value (a little inside is accepted, a little outside is
  refused: a tolerance ×10 or ÷10 fails here);
* at the value itself, where the comparison's direction shows: the deviation is made exactly
  representable (an entry whose right value is 0, a matrix whose error is measured first and
  then taken as the tolerance), and the constant is patched to that deviation where the code
  offers no argument for it;
* for the checks of a batch, with one bad entry among good ones, not in the first place.

The last section checks that the checkers that evaluate a student's expression at random points
probe negative arguments too (an answer right only for positive ones is refused).
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
import sympy as sp

import rotlib as rl
from rotlib import _kernels, _tolerances
from rotlib import _validate as v
from rotlib import exercises as ex
from rotlib._kernels import euler as kernel_euler
from rotlib.exercises import _check


def above(x: float) -> float:
    return float(np.nextafter(x, np.inf))


def below(x: float) -> float:
    return float(np.nextafter(x, -np.inf))


VALUES = {
    "UNIT_ATOL": 1e-6,
    "ORTHOGONALITY_ATOL": 1e-6,
    "GIMBAL_LOCK_TOL": 1e-9,
    "ZERO_CHORD": 1e-12,
    "ATOL": 1e-9,
    "TYPED": 1e-6,
    "CLOSE": 1e-2,
    "ROUNDING": 1e-12,
}
"""The values, written out: the tests below probe around these numbers, not around whatever the
module says, so that a tolerance changed by a factor of 10 (in _tolerances or as a literal in the
code that should use it) fails a test."""


def test_the_values_are_the_documented_ones():
    """The notebooks' stored outputs and the docstrings' tables were made with these values."""
    assert {name: getattr(_tolerances, name) for name in _tolerances.__all__} == VALUES


# --- one home -------------------------------------------------------------------------------------


def test_each_policy_constant_has_one_home():
    """The kernels, the checks and the exercises use the constants of _tolerances, not copies."""
    assert v.UNIT_ATOL is _tolerances.UNIT_ATOL
    assert v.ORTHOGONALITY_ATOL is _tolerances.ORTHOGONALITY_ATOL
    assert _kernels.ZERO_CHORD is _tolerances.ZERO_CHORD
    assert kernel_euler.GIMBAL_LOCK_TOL is _tolerances.GIMBAL_LOCK_TOL
    assert rl.euler.GIMBAL_LOCK_TOL is _tolerances.GIMBAL_LOCK_TOL
    for name in ("ATOL", "CLOSE", "TYPED", "ROUNDING"):
        assert getattr(_check, name) is getattr(_tolerances, name)
    from rotlib._kernels import tuning

    for name in _tolerances.__all__:
        assert not hasattr(tuning, name), f"{name} is policy: it lives in rotlib._tolerances"


def test_the_exercise_tolerances_are_ordered():
    """ROUNDING < right (ATOL) < typed from a printout (TYPED) < rounded by hand (CLOSE)."""
    t = _tolerances
    assert t.ROUNDING < t.ATOL < t.TYPED < t.CLOSE < 0.1


# --- UNIT_ATOL: |norm - 1| <= UNIT_ATOL is unit ---------------------------------------------------


def _q(norm: float) -> rl.Quaternion:
    return rl.Quaternion(norm, 0.0, 0.0, 0.0)


def test_unit_atol_from_both_sides():
    tol = VALUES["UNIT_ATOL"]
    q1 = rl.Quaternion.from_axis_angle([0, 0, 1], 1.0)
    rl.slerp(_q(1 + 0.9 * tol), q1, 0.5)
    rl.slerp(_q(1 - 0.9 * tol), q1, 0.5)
    for off in (1.1 * tol, -1.1 * tol):
        with pytest.raises(ValueError, match="unit quaternion"):
            rl.slerp(_q(1 + off), q1, 0.5)


def test_unit_atol_at_the_value_itself(monkeypatch):
    norm = np.array([1.0 + 2.0**-21])  # |norm - 1| = 2**-21 exactly (about 4.8e-7)
    monkeypatch.setattr(v, "UNIT_ATOL", 2.0**-21)
    v.check_unit(norm, "q")  # at the tolerance: still unit
    monkeypatch.setattr(v, "UNIT_ATOL", below(2.0**-21))
    with pytest.raises(ValueError, match="norm 1 within"):
        v.check_unit(norm, "q")


@pytest.mark.parametrize("where", [1, 5, -1])
def test_unit_check_of_a_batch_with_one_bad_row(where):
    norms = np.ones(8)
    norms[where] = 1.01
    with pytest.raises(ValueError, match=r"off by up to 0\.01"):
        v.check_unit(norms, "q0")
    q = np.tile([1.0, 0.0, 0.0, 0.0], (8, 1))
    q[where] *= 1.01
    with pytest.raises(ValueError, match="q0 must be a unit quaternion"):
        rl.slerp(rl.Quaternion.from_array(q), rl.Quaternion(1, 0, 0, 0), 0.5)


def test_unit_check_of_vectors_with_one_bad_row():
    u = np.tile([1.0, 0.0, 0.0], (6, 1))
    u[4] = [0.0, 1.001, 0.0]
    with pytest.raises(ValueError, match="u must be a unit vector"):
        rl.slerp_vectors(u, [0.0, 1.0, 0.0], 0.5)


# --- ORTHOGONALITY_ATOL: every entry of |R^T R - I| <= it, and det > 0 --------------------------


def _stretched(eps: float) -> np.ndarray:
    """A rotation with its first column stretched: R^T R - I has the entry (1 + eps)^2 - 1."""
    R = rl.rot_z(0.3) @ rl.rot_x(1.1)
    return R @ np.diag([1.0 + eps, 1.0, 1.0])


def test_orthogonality_atol_from_both_sides():
    tol = VALUES["ORTHOGONALITY_ATOL"]
    inside, outside = _stretched(0.45 * tol), _stretched(0.55 * tol)  # error about 2 eps
    assert rl.is_rotation_matrix(inside)
    assert not rl.is_rotation_matrix(outside)
    rl.Quaternion.from_matrix(inside)
    with pytest.raises(ValueError, match="not a rotation matrix"):
        rl.Quaternion.from_matrix(outside)


def test_orthogonality_atol_at_the_value_itself():
    R = _stretched(3e-7)
    err, _ = v.rotation_errors(R)
    err = float(err)
    assert rl.is_rotation_matrix(R, atol=err)  # at the tolerance: a rotation
    assert not rl.is_rotation_matrix(R, atol=below(err))
    v.check_rotation_matrices(R, atol=err)
    with pytest.raises(ValueError, match="not a rotation matrix"):
        v.check_rotation_matrices(R, atol=below(err))


@pytest.mark.parametrize("where", [3, 9])
def test_rotation_check_of_a_batch_with_one_bad_matrix(where):
    R = np.stack([rl.rot_x(0.1 * n) for n in range(10)])
    R[where] = _stretched(1e-3)
    mask = rl.is_rotation_matrix(R)
    assert mask.shape == (10,) and not mask[where] and mask.sum() == 9
    with pytest.raises(ValueError, match="differs from the identity by up to"):
        rl.Quaternion.from_matrix(R)
    R[where] = np.diag([1.0, 1.0, -1.0])  # one reflection among rotations
    assert not rl.is_rotation_matrix(R)[where]
    with pytest.raises(ValueError, match="reflection"):
        rl.Quaternion.from_matrix(R)


# --- NaN, a zero axis: one bad entry of a batch ---------------------------------------------------


@pytest.mark.parametrize("n", [10, 5000])  # below and above FINITE_BY_SUM (entry-wise vs by sum)
@pytest.mark.parametrize("where", [1, -1])
@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_one_non_finite_entry_in_a_batch_is_refused(n, where, bad):
    x = np.ones((n, 3))
    x[where, 2] = bad
    with pytest.raises(ValueError, match="NaN or infinite"):
        v.as_float_array(x, "axis")
    with pytest.raises(ValueError, match="NaN or infinite"):
        rl.axis_angle_to_matrix(x, 0.5)


def test_an_infinity_and_its_negative_do_not_cancel():
    x = np.ones(6000)
    x[10], x[-10] = np.inf, -np.inf
    with pytest.raises(ValueError, match="NaN or infinite"):
        v.as_float_array(x, "x")


@pytest.mark.parametrize("where", [2, -1])
def test_one_zero_axis_in_a_batch_is_refused(where):
    axes = np.tile([0.0, 0.0, 1.0], (5, 1))
    axes[where] = 0.0
    with pytest.raises(ValueError, match="zero length"):
        rl.axis_angle_to_matrix(axes, 0.5)


# --- GIMBAL_LOCK_TOL: |sin β| (resp. |cos β|) < it is locked --------------------------------------


def _warns_lock(R: np.ndarray, seq: str = "ZXZ") -> bool:
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        rl.matrix_to_euler(R, seq)
    return any(issubclass(w.category, rl.GimbalLockWarning) for w in caught)


def test_gimbal_lock_tol_from_both_sides():
    tol = VALUES["GIMBAL_LOCK_TOL"]
    for seq, lock in (("ZXZ", 0.0), ("ZYX", np.pi / 2)):
        assert _warns_lock(rl.euler_to_matrix([0.3, lock + 0.5 * tol, 0.2], seq), seq)
        assert not _warns_lock(rl.euler_to_matrix([0.3, lock - 2 * tol, 0.2], seq), seq)


def test_gimbal_lock_tol_at_the_value_itself(monkeypatch):
    R = rl.rot_x(3e-10)  # ZXZ with β = 3e-10: sin β is read from R[2, 0], R[2, 1]
    sin_b = float(kernel_euler._hypot(R[2:, 0], R[2:, 1])[0])
    monkeypatch.setattr(kernel_euler, "GIMBAL_LOCK_TOL", sin_b)
    assert not _warns_lock(R)  # at the threshold itself: not locked (< is strict)
    monkeypatch.setattr(kernel_euler, "GIMBAL_LOCK_TOL", above(sin_b))
    assert _warns_lock(R)


def test_the_exercise_says_locked_exactly_when_the_library_does():
    tol = VALUES["GIMBAL_LOCK_TOL"]
    for beta in (0.0, 0.5 * tol, 0.9 * tol, 1.5 * tol, 3 * tol, 1e-6):
        R = rl.euler_to_matrix([0.4, beta, -0.1], "ZXZ")
        res = ex.check_euler_angles([0.4, beta, -0.1], R, "ZXZ")
        assert res, res
        assert ("gimbal-locked" in res.message) == _warns_lock(R), (beta, res)
    R = rl.euler_to_matrix([0.4, 0.5 * tol, -0.1], "ZXZ")
    assert "gimbal-locked" in ex.check_euler_angles([0.4, 0.5 * tol, -0.1], R).message
    R = rl.euler_to_matrix([0.4, 3 * tol, -0.1], "ZXZ")
    assert "gimbal-locked" not in ex.check_euler_angles([0.4, 3 * tol, -0.1], R).message


# --- ZERO_CHORD: a chord shorter than it has no direction -----------------------------------------


def test_zero_chord_from_both_sides():
    tol = VALUES["ZERO_CHORD"]
    q0 = rl.Quaternion(1.0, 0.0, 0.0, 0.0)
    for eps, refused in ((0.3 * tol, True), (30 * tol, False)):
        q1 = rl.Quaternion(-1.0, eps, 0.0, 0.0).normalized()  # nearly -q0: the chord nearly 0
        if refused:
            with pytest.raises(ValueError):
                rl.nlerp(q0, q1, 0.5, shortest=False)
        else:
            rl.nlerp(q0, q1, 0.5, shortest=False)


def test_zero_chord_at_the_value_itself(monkeypatch):
    a = np.array([1.0, 0.0, 0.0])
    b = np.array([-1.0, 2.0**-30, 0.0])
    b /= np.linalg.norm(b)
    n = float(_kernels.norm(0.5 * a + 0.5 * b))  # the chord's length at t = 1/2, as computed
    monkeypatch.setattr(_kernels, "ZERO_CHORD", n)
    rl.axis_angle_lerp(a, 0.0, b, 0.0, 0.5)  # at the threshold: still a direction
    monkeypatch.setattr(_kernels, "ZERO_CHORD", above(n))
    with pytest.raises(ValueError):
        rl.axis_angle_lerp(a, 0.0, b, 0.0, 0.5)


# --- the exercises: ATOL (right), TYPED, CLOSE (rounded), ROUNDING --------------------------------
#
# check_ry_quarter_turn_of_z: the right answer is exactly (1, 0, 0), so an answer (1, 0, d) is off
# by exactly d, and d can be the tolerance itself.


def test_atol_of_the_checkers_at_the_value_itself():
    tol = VALUES["ATOL"]
    assert ex.check_ry_quarter_turn_of_z([1.0, 0.0, tol])
    assert ex.check_ry_quarter_turn_of_z([1.0, 0.0, -tol])
    assert not ex.check_ry_quarter_turn_of_z([1.0, 0.0, above(tol)])
    assert ex.check_value([0.0, tol], [0.0, 0.0])
    assert not ex.check_value([0.0, above(tol)], [0.0, 0.0])
    assert ex.check_matrix(tol * np.eye(3), np.zeros((3, 3)))
    assert not ex.check_matrix(above(tol) * np.eye(3), np.zeros((3, 3)))


def test_atol_of_the_checkers_from_both_sides():
    tol = VALUES["ATOL"]
    right = np.array([4.0, 4.0, -6.0, 4.0])
    kw = {"q": [1, 2, -1, 0], "p": [3, 0, 1, 2]}
    assert ex.check_product_by_hand(right + 0.5 * tol, **kw)
    assert not ex.check_product_by_hand(right + 5 * tol, **kw)
    c8, s8 = np.cos(np.pi / 8), np.sin(np.pi / 8)
    assert ex.check_slerp_halfway([c8, 0, 0, s8 + 0.5 * tol])
    assert not ex.check_slerp_halfway([c8, 0, 0, s8 + 5 * tol])
    assert ex.check_slerp_quarter_angle(np.pi / 6 + 0.5 * tol)
    assert not ex.check_slerp_quarter_angle(np.pi / 6 + 5 * tol)
    R = rl.euler_to_matrix([0.4, 1.0, -0.3], "ZXZ")
    assert ex.check_euler_matrix(R + 0.5 * tol, [0.4, 1.0, -0.3], "ZXZ")
    assert not ex.check_euler_matrix(R + 5 * tol, [0.4, 1.0, -0.3], "ZXZ")


def test_close_at_the_value_itself():
    tol = VALUES["CLOSE"]
    # x turned by 90° is (cos 90°, 1, 0): a z component d is off by exactly d
    close = ex.check_quaternion_turns_x([0.0, 1.0, tol])
    assert not close and close.message.startswith("Close"), close
    far = ex.check_quaternion_turns_x([0.0, 1.0, above(tol)])
    assert not far.message.startswith("Close"), far
    assert "z coordinate" in far.message  # the next line of the table: |z| > CLOSE
    at = ex.check_quaternion_turns_x([1.0, 0.0, tol])  # x itself, with z = CLOSE exactly
    assert "z coordinate" not in at.message and "turned by 0°" in at.message, at
    assert "z coordinate" in ex.check_quaternion_turns_x([1.0, 0.0, above(tol)]).message
    # and the vector answer of notebook 01, whose right answer is exactly (1, 0, 0)
    assert ex.check_ry_quarter_turn_of_z([1.0, 0.0, tol]).message.startswith("Close")
    r = ex.check_ry_quarter_turn_of_z([1.0, 0.0, above(tol)])
    assert not r.message.startswith("Close"), r


@pytest.mark.parametrize(
    "check, right, kwargs",
    [
        (ex.check_quaternion_turns_x, [0.0, 1.0, 0.0], {}),
        (
            ex.check_quaternion_from_axis_angle,
            [0.5, 0.5, 0.5, 0.5],
            {"axis": [1, 1, 1], "angle": 2 * np.pi / 3},
        ),
        (
            ex.check_composed_quaternion,
            [0.5, 0.5, 0.5, -0.5],
            {
                "first": [np.sqrt(0.5), np.sqrt(0.5), 0, 0],
                "then": [np.sqrt(0.5), 0, np.sqrt(0.5), 0],
            },
        ),
        (ex.check_slerp_halfway, [np.cos(np.pi / 8), 0, 0, np.sin(np.pi / 8)], {}),
        (ex.check_ry_quarter_turn_of_z, [1.0, 0.0, 0.0], {}),
        (ex.check_slerp_quarter_angle, np.pi / 6, {}),
    ],
)
def test_close_from_both_sides(check, right, kwargs):
    """Two decimals (off by 3e-3, below CLOSE) is "Close"; off by 3 CLOSE is not."""
    tol = VALUES["CLOSE"]
    right = np.asarray(right, dtype=float)
    bump = np.zeros_like(right)
    bump.flat[0] = 1.0
    rounded = check(right + 0.3 * tol * bump, **kwargs)
    assert not rounded and rounded.message.startswith("Close"), rounded
    wrong = check(right + 3 * tol * bump, **kwargs)
    assert not wrong and not wrong.message.startswith("Close"), wrong


def test_close_of_the_product_is_relative():
    """|q|² = 25 in the inverse exercise: rounded is within CLOSE times the largest entry."""
    kw = {"q": [1, 2, -1, 0], "p": [3, 0, 1, 2]}
    right = np.array([4.0, 4.0, -6.0, 4.0])
    assert ex.check_product_by_hand(
        right + [0, 0, 0, 0.9 * 6 * VALUES["CLOSE"]], **kw
    ).message.startswith("Close")
    assert not ex.check_product_by_hand(
        right + [0, 0, 0, 1.1 * 6 * VALUES["CLOSE"]], **kw
    ).message.startswith("Close")


def test_typed_at_the_value_itself_and_both_sides():
    tol = VALUES["TYPED"]
    # a y component is told from |y| > TYPED: at TYPED itself it is no y component yet
    at = ex.check_ry_quarter_turn_of_z([0.6, tol, 0.8])
    assert "y component" not in at.message, at
    assert "y component" in ex.check_ry_quarter_turn_of_z([0.6, above(tol), 0.8]).message
    # a slip copied from a printout (8 digits) is still named; one off by 10 TYPED is not
    q1 = np.array([np.cos(np.pi / 4), 0.0, 0.0, np.sin(np.pi / 4)])
    assert "q₁" in ex.check_slerp_halfway(q1 + 0.5 * tol).message
    assert "q₁" not in ex.check_slerp_halfway(q1 + 10 * tol).message
    # the default tolerance of the yaw-pitch-roll check
    R = rl.euler_to_matrix([0.3, -0.2, 1.0], "ZYX")
    assert ex.check_yaw_pitch_roll([0.3, -0.2, 1.0 + 0.5 * tol], R)
    assert not ex.check_yaw_pitch_roll([0.3, -0.2, 1.0 + 3 * tol], R)


def test_rounding_at_the_value_itself():
    """A direction of length ROUNDING is a direction; one just shorter is the zero vector."""
    tol = VALUES["ROUNDING"]
    kw = {"first": [1, 0, 0], "second": [0, 1, 0], "angle": np.pi / 2}
    assert "zero vector" not in ex.check_composed_axis_prediction([tol, 0, 0], **kw).message
    assert "zero vector" in ex.check_composed_axis_prediction([below(tol), 0, 0], **kw).message
    # and the same for the spin direction of notebook 08
    q0 = [np.cos(np.pi / 4), np.sin(np.pi / 4), 0, 0]
    kw = {"q0": q0, "omega_body": [0, 0, 2], "t": np.pi / 4}
    assert "zero vector" not in ex.check_spin_prediction([0, 0, tol], **kw).message
    assert "zero vector" in ex.check_spin_prediction([0, 0, below(tol)], **kw).message


def test_the_lock_range_of_the_beta_exercise_from_both_sides():
    """(-π, π] with ATOL of slack at the top: π + ATOL/2 is π; -π and -π + ATOL/2 are outside."""
    tol = VALUES["ATOL"]
    assert ex.check_gimbal_lock_betas([0.0, np.pi + 0.5 * tol], "ZXZ")
    assert ex.check_gimbal_lock_betas([0.0, np.pi - 0.5 * tol], "ZXZ")
    low = ex.check_gimbal_lock_betas([0.0, -np.pi + 0.5 * tol], "ZXZ")
    assert "requested interval" in low.message and "same angle as π" in low.message
    assert "requested interval" in ex.check_gimbal_lock_betas([0.0, np.pi + 2 * tol], "ZXZ").message
    assert "requested interval" in ex.check_gimbal_lock_betas([0.0, -np.pi], "ZXZ").message


# --- the shared pieces ----------------------------------------------------------------------------


def test_near_is_inclusive_and_near_pm_takes_both_signs():
    assert _check.near([0.0, 0.5], [0.0, 0.0], 0.5)
    assert not _check.near([0.0, 0.5], [0.0, 0.0], below(0.5))
    assert _check.near_pm([-1.0, 0.0], [1.0, 0.0])
    assert not _check.near_pm([0.0, 1.0], [1.0, 0.0])


def test_diagnose_takes_the_first_mistake_that_fits():
    calls = []

    def fits(name, result):
        def when(a):
            calls.append(name)
            return result

        return _check.Mistake(when, name)

    res = _check.diagnose(np.zeros(3), [fits("a", False), fits("b", True), fits("c", True)], "no")
    assert not res and res.message == "b" and calls == ["a", "b"]
    res = _check.diagnose(np.zeros(3), [fits("a", False)], "no")
    assert not res and res.message == "no"
    fallback = ex.CheckResult(False, "kept")
    assert _check.diagnose(np.zeros(3), [], fallback) is fallback


def test_parse_numbers_hints_name_a_wrong_shape():
    hint = {(3,): "Four, not three."}
    with pytest.raises(_check.AnswerError, match="Four, not three"):
        _check.parse_numbers([1, 2, 3], "q", "four numbers", (4,), hints=hint)
    with pytest.raises(_check.AnswerError, match="you gave 5 numbers"):
        _check.parse_numbers([1, 2, 3, 4, 5], "q", "four numbers", (4,), hints=hint)
    assert ex.check_product_by_hand([4, -6, 4], q=[1, 2, -1, 0], p=[3, 0, 1, 2]).message == (
        "A quaternion has four components (s, x, y, z); you gave three. "
        "Did you forget the scalar part?"
    )


# --- the probe points of the symbolic checkers leave the positive half-line ----------------------

x = sp.Symbol("x")
psi, theta, phi = sp.symbols("psi theta phi")
alpha, gamma = sp.symbols("alpha gamma")


@pytest.mark.parametrize(
    "answer, expected",
    [(x * sp.Abs(x), x**2), (sp.sin(sp.Abs(x)), sp.sin(x)), (sp.sqrt(x**2), x)],
)
def test_check_expression_probes_negative_points(answer, expected):
    assert ex.check_expression(expected, expected, [x])
    res = ex.check_expression(answer, expected, [x])
    assert not res, res


@pytest.mark.parametrize("which", ["psi", "theta", "phi"])
def test_the_ypr_matrix_is_probed_at_negative_angles(which):
    from rotlib import sym

    ang = {"psi": psi, "theta": theta, "phi": phi}
    ang[which] = sp.Abs(ang[which])  # right for positive angles only
    M = sym.rot_z(ang["psi"]) * sym.rot_y(ang["theta"]) * sym.rot_x(ang["phi"])
    assert ex.check_yaw_pitch_roll_matrix(sym.rot_z(psi) * sym.rot_y(theta) * sym.rot_x(phi))
    res = ex.check_yaw_pitch_roll_matrix(M)
    assert not res, res


@pytest.mark.parametrize("answer", [sp.Abs(alpha) - gamma, alpha - sp.Abs(gamma)])
def test_the_lock_combination_is_probed_at_negative_angles(answer):
    assert ex.check_lock_combination(alpha - gamma, seq="ZYX")
    res = ex.check_lock_combination(answer, seq="ZYX")
    assert not res, res
