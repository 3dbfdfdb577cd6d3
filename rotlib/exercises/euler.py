r"""Exercises of the Euler-angles notebook (02): a checker per exercise.

* :func:`check_euler_matrix`: build the matrix of given Euler angles from ``rot_x`` / ``rot_z``;
  recognises the reversed (extrinsic) order, the transpose and a wrong axis.
* :func:`check_euler_angles`: find angles of a given matrix; accepts *any* angles that reproduce
  it, and says how they relate to rotlib's ranges (α, γ in [-π, π], β in [0, π]).
* :func:`check_gimbal_lock_betas`: the values of the middle angle β at which a sequence locks.

Every checker returns a :class:`~rotlib.exercises.CheckResult` (truthy when right), also for an
answer of the wrong kind (a string, NaN, symbols: a ✘ line saying what is expected); it raises
only for wrong arguments of the exercise itself (``seq``, ``angles``, ``R``).
"""

from __future__ import annotations

import warnings

import numpy as np
from numpy.typing import ArrayLike

from .._conventions import (
    AXES,
    PROPER_EULER_SEQUENCES,
    TAIT_BRYAN_SEQUENCES,
    Sequence,
    parse_sequence,
)
from .._tolerances import GIMBAL_LOCK_TOL
from ..euler import GimbalLockWarning, euler_to_matrix, matrix_to_euler
from ..matrices import is_rotation_matrix
from ._check import (
    ATOL,
    NO_ANSWER,
    ROUNDING,
    TYPED,
    Answer,
    CheckResult,
    check_value,
    checker,
    near,
    parse_numbers,
)

__all__ = ["check_euler_angles", "check_euler_matrix", "check_gimbal_lock_betas"]

_NAMES = ("α", "β", "γ")


def _numbers(x: ArrayLike, what: str, expected: str) -> np.ndarray:
    """`x` as a float array; TypeError saying what is expected for anything else."""
    if isinstance(x, (str, bytes, dict, set)):
        raise TypeError(f"{what} must be {expected}, got {type(x).__name__} {x!r}"[:200])
    if hasattr(x, "free_symbols"):  # a SymPy object
        if x.free_symbols:
            raise TypeError(
                f"{what} still contains the symbols {sorted(map(str, x.free_symbols))}; "
                f"give numbers ({expected})"
            )
        import sympy as sp

        x = sp.Matrix(x).evalf() if hasattr(x, "shape") else x.evalf()
    try:
        a = np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(f"{what} must be {expected}, got {type(x).__name__}") from None
    return a


def _sequence(seq: str) -> Sequence:
    if not isinstance(seq, str):
        raise TypeError(f"seq must be a sequence string such as 'ZXZ', got {type(seq).__name__}")
    return parse_sequence(seq)


def product_formula(seq: str) -> str:
    r"""The matrix product a sequence string stands for, e.g. ``'R_z(α) R_x(β) R_z(γ)'``.

    Intrinsic (upper case) multiplies left to right in the order of the angles, extrinsic (lower
    case) right to left.

    Examples
    --------
    >>> from rotlib.exercises.euler import product_formula
    >>> product_formula("ZXZ"), product_formula("zxz")
    ('R_z(α) R_x(β) R_z(γ)', 'R_z(γ) R_x(β) R_z(α)')
    """
    sq = _sequence(seq)
    return " ".join(f"R_{AXES[sq.axes[n]]}({_NAMES[n]})" for n in sq.matrix_order)


@checker
def check_euler_matrix(answer: Answer, angles: ArrayLike, seq: str = "ZXZ") -> CheckResult:
    r"""Check a rotation matrix built for the Euler / Tait-Bryan angles `angles` of `seq`.

    Parameters
    ----------
    answer : array_like (3, 3) or SymPy Matrix without symbols, or None
        The student's matrix.
    angles : three numbers
        (α, β, γ) in radians, as given in the exercise.
    seq : str, default 'ZXZ'
        The sequence the matrix should realise.

    Returns
    -------
    CheckResult
        Correct if `answer` equals ``euler_to_matrix(angles, seq)`` within ``ATOL``. If not, it says
        whether the answer is the product in reversed order (the other-case sequence: the
        extrinsic instead of the intrinsic one, or vice versa), the transpose, the matrix of
        another sequence (a wrong axis), or which entry differs.

    Raises
    ------
    TypeError
        If `seq` is not a string (the answer never raises).

    Examples
    --------
    >>> import rotlib as rl
    >>> from rotlib.exercises import check_euler_matrix
    >>> a, b, c = 0.4, 1.0, -0.3
    >>> bool(check_euler_matrix(rl.rot_z(a) @ rl.rot_x(b) @ rl.rot_z(c), [a, b, c], "ZXZ"))
    True
    >>> reversed_order = rl.rot_z(c) @ rl.rot_x(b) @ rl.rot_z(a)
    >>> print(check_euler_matrix(reversed_order, [a, b, c], "ZXZ"))  # doctest: +ELLIPSIS
    ✘ Not yet: your matrix is R_z(γ) R_x(β) R_z(α), the extrinsic 'zxz'...
    """
    sq = _sequence(seq)
    ang = _numbers(angles, "angles", "three angles (alpha, beta, gamma) in radians")
    if ang.shape != (3,):
        raise TypeError(f"angles must be three numbers (alpha, beta, gamma), got shape {ang.shape}")
    if answer is None:
        return NO_ANSWER
    M = parse_numbers(answer, "your matrix", "a 3x3 matrix of numbers (numpy array or nested list)")
    expected = euler_to_matrix(ang, seq)
    what = f"your matrix for '{seq}'"
    if M.shape != (3, 3):
        return CheckResult(False, f"{what} has shape {M.shape}, expected a 3x3 matrix.")
    tol = ATOL

    def close(other: np.ndarray) -> bool:
        return near(M, other, tol)

    if close(expected):
        return CheckResult(True, f"Correct: {what} is {product_formula(seq)}.")
    other_case = seq.swapcase()
    if close(euler_to_matrix(ang, other_case)):
        kind, other_kind = (
            ("intrinsic", "extrinsic") if sq.intrinsic else ("extrinsic", "intrinsic")
        )
        rule = (
            "about the moving axes, so the factors multiply left to right in the order of the "
            "angles"
            if sq.intrinsic
            else "about the fixed axes, so each new factor multiplies from the left"
        )
        return CheckResult(
            False,
            f"Not yet: your matrix is {product_formula(other_case)}, the {other_kind} "
            f"'{other_case}': the factors are in reversed order. The {kind} '{seq}' turns "
            f"{rule}: {product_formula(seq)}.",
        )
    if close(expected.T):
        return CheckResult(
            False,
            f"Not yet: your matrix is the transpose of {product_formula(seq)}, i.e. the inverse "
            "rotation (check the signs of the sin entries of each elementary matrix, or a "
            "stray .T).",
        )
    for other in PROPER_EULER_SEQUENCES if sq.proper else TAIT_BRYAN_SEQUENCES:
        if other != seq and other != other_case and close(euler_to_matrix(ang, other)):
            return CheckResult(
                False,
                f"Not yet: your matrix is {product_formula(other)} (the sequence '{other}'): "
                f"a wrong axis. '{seq}' is {product_formula(seq)}.",
            )
    res = check_value(M, expected, what, tol)
    if not is_rotation_matrix(M):  # the library's one rotation test
        return CheckResult(
            False,
            res.message + " It is not even a rotation matrix (R^T R != I or det R != 1): "
            "a product of rot_x / rot_z matrices always is one.",
        )
    return res


def _in_ranges(sq: Sequence, ang: np.ndarray, tol: float = ROUNDING) -> bool:
    a, b, c = ang
    outer = abs(a) <= np.pi + tol and abs(c) <= np.pi + tol
    middle = (-tol <= b <= np.pi + tol) if sq.proper else (abs(b) <= np.pi / 2 + tol)
    return bool(outer and middle)


def _fmt(ang: np.ndarray) -> str:
    return "(" + ", ".join(f"{x:.4f}" for x in np.round(ang, 4) + 0.0) + ")"


@checker
def check_euler_angles(answer: Answer, R: ArrayLike, seq: str = "ZXZ") -> CheckResult:
    r"""Check Euler / Tait-Bryan angles found for the rotation matrix `R`.

    Parameters
    ----------
    answer : three numbers, or None
        (α, β, γ) in radians.
    R : array_like, shape (3, 3)
        The rotation matrix of the exercise.
    seq : str, default 'ZXZ'

    Returns
    -------
    CheckResult
        Correct for *any* angles with ``euler_to_matrix(answer, seq) == R`` (within ``ATOL``):
        angles differ by multiples of 2π, and (α + π, -β, γ + π) is the same rotation for
        proper Euler angles. The message says whether they are in rotlib's ranges (α, γ in
        [-π, π], β in [0, π] for proper Euler, [-π/2, π/2] for Tait-Bryan angles) and, if not,
        which angles :func:`rotlib.matrix_to_euler` returns. At gimbal lock it explains that only
        α ± γ is determined. A wrong answer is diagnosed: α and γ swapped, the transpose,
        degrees, or which entry of R the angles get wrong.

    Raises
    ------
    TypeError
        If `seq` is not a string (the answer never raises).
    ValueError
        If `R` is not a rotation matrix.

    Examples
    --------
    >>> import rotlib as rl
    >>> from rotlib.exercises import check_euler_angles
    >>> R = rl.euler_to_matrix([0.5, 1.0, -2.0], "ZXZ")
    >>> bool(check_euler_angles([0.5, 1.0, -2.0], R, "ZXZ"))
    True
    >>> bool(check_euler_angles([0.5 - 3.14159265358979, -1.0, -2.0 + 3.14159265358979], R))
    True
    """
    sq = _sequence(seq)
    target = _numbers(R, "R", "a 3x3 rotation matrix")
    if target.shape != (3, 3):
        raise ValueError(f"R must be a 3x3 rotation matrix, got shape {target.shape}")
    if not is_rotation_matrix(target):
        raise ValueError("R must be a rotation matrix (R^T R = I and det R = +1)")
    if answer is None:
        return NO_ANSWER
    ang = parse_numbers(answer, "your angles", "three angles (alpha, beta, gamma) in radians")
    if ang.shape != (3,):
        return CheckResult(
            False, f"your angles have shape {ang.shape}: give three numbers (alpha, beta, gamma)."
        )
    tol = ATOL
    M = euler_to_matrix(ang, seq)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", GimbalLockWarning)
        standard = matrix_to_euler(target, seq)
    beta = standard[1]
    lock = abs(np.sin(beta)) if sq.proper else abs(np.cos(beta))
    locked = lock < GIMBAL_LOCK_TOL  # as matrix_to_euler decides it
    if near(M, target, tol):
        msg = f"Correct: these angles reproduce R in the sequence '{seq}'."
        if locked:
            if sq.proper:
                comb = "α + γ" if np.cos(beta) > 0 else "α - γ"
            else:
                comb = "α + γ or α - γ (depending on the sign of β)"
            msg += (
                f" R is gimbal-locked (β = {beta:.4f}): only {comb} is determined, so many "
                f"angle triples are right; rotlib sets γ = 0 and returns {_fmt(standard)}."
            )
        elif _in_ranges(sq, ang):
            msg += " They are in rotlib's ranges, so they are the unique answer there."
        else:
            middle = "[0, π]" if sq.proper else "[-π/2, π/2]"
            msg += (
                f" They lie outside rotlib's ranges (α, γ in [-π, π], β in {middle}); "
                f"rotlib.matrix_to_euler gives the equivalent {_fmt(standard)}."
            )
        return CheckResult(True, msg)

    def close(other: np.ndarray) -> bool:
        return near(other, target, tol)

    if close(euler_to_matrix(ang[::-1], seq)):
        return CheckResult(
            False,
            "Not yet: your α and γ are swapped (with them exchanged the angles reproduce R). "
            f"In '{seq}' α is the first rotation, {product_formula(seq)}.",
        )
    if close(M.T):
        return CheckResult(
            False,
            "Not yet: your angles give the transpose R^T (the inverse rotation); check the "
            "signs in your atan2 arguments.",
        )
    if close(euler_to_matrix(np.radians(ang), seq)):
        return CheckResult(False, "Not yet: your angles look like degrees; give them in radians.")
    diff = np.abs(M - target)
    i, j = np.unravel_index(int(np.argmax(diff)), diff.shape)
    return CheckResult(
        False,
        f"Not yet: your angles give a matrix that differs from R by up to {diff.max():.3g}, "
        f"at entry ({i}, {j}) (yours {M[i, j]:.4f}, R has {target[i, j]:.4f}).",
    )


def _lock_values(sq: Sequence) -> tuple[float, ...]:
    return (0.0, np.pi) if sq.proper else (-np.pi / 2, np.pi / 2)


def _wrap(x: float) -> float:
    """x wrapped to (-π, π]; within ATOL above -π is π (the check accepts up to π + ATOL)."""
    w = float(np.angle(np.exp(1j * x)))
    return np.pi if abs(w + np.pi) <= ATOL else w


def _name(x: float) -> str:
    names = {0.0: "0", np.pi: "π", np.pi / 2: "π/2", -np.pi / 2: "-π/2"}
    for val, n in names.items():
        if abs(x - val) < ATOL:
            return n
    return f"{x:.4f}"


@checker
def check_gimbal_lock_betas(answer: Answer, seq: str) -> CheckResult:
    r"""Check the values of the middle angle β at which the sequence `seq` is gimbal-locked.

    Parameters
    ----------
    answer : list of numbers (radians), or a single number, or None
        All β in (-π, π] at which the first and third rotation axes line up. A value outside
        (-π, π], such as 3π/2 or -π, is not accepted: the message names its equivalent in the
        interval. Exact SymPy numbers (``sympy.pi``, ``sympy.Rational(1, 3)``) are accepted.
    seq : str
        One of :data:`rotlib.EULER_SEQUENCES`.

    Returns
    -------
    CheckResult
        Correct if the set equals {0, π} (proper Euler: det J = ±sin β) or {-π/2, π/2}
        (Tait-Bryan: det J = ±cos β); otherwise it names the missing and the extra values, or
        says that a value lies outside (-π, π] or looks like degrees. An answer that is not
        numbers (a string, symbols, ...) gets a ✘ line saying what is expected.

    Examples
    --------
    >>> import numpy as np
    >>> from rotlib.exercises import check_gimbal_lock_betas
    >>> bool(check_gimbal_lock_betas([0, np.pi], "ZXZ"))
    True
    >>> print(check_gimbal_lock_betas([0], "ZXZ"))
    ✘ Not yet: missing β = π (there sin β = 0, det J = 0).
    """
    sq = _sequence(seq)
    if answer is None:
        return NO_ANSWER
    if isinstance(answer, (set, frozenset)):
        answer = list(answer)
    expected = "a list of angles in radians, e.g. [0.1, 0.2]"
    values = parse_numbers(answer, "your β values", expected).ravel()  # one number is a list too
    if np.any(np.abs(values) > 2 * np.pi + ATOL):
        return CheckResult(
            False,
            "Not yet: some of your values are larger than 2π; give β in radians, not degrees.",
        )
    outside = [float(x) for x in values if not (-np.pi + ATOL < x <= np.pi + ATOL)]
    if outside:
        return CheckResult(
            False,
            "Not yet: give β in the requested interval (-π, π]; "
            + ", ".join(f"{x:.4f} is the same angle as {_name(_wrap(x))}" for x in outside)
            + ", which is in it.",
        )
    given: list[float] = []
    for x in values:
        w = _wrap(float(x))
        if not any(abs(w - g) < TYPED for g in given):
            given.append(w)
    expected = _lock_values(sq)
    trig = "sin β = 0" if sq.proper else "cos β = 0"
    missing = [e for e in expected if not any(abs(_wrap(e) - g) < TYPED for g in given)]
    extra = [g for g in given if not any(abs(_wrap(e) - g) < TYPED for e in expected)]
    if not missing and not extra:
        kind = "proper Euler" if sq.proper else "Tait-Bryan"
        return CheckResult(
            True,
            f"Correct: '{seq}' ({kind}) locks exactly where {trig}, at β = "
            f"{' and '.join(_name(e) for e in expected)}: there det J = 0 and the first and "
            "third axes are parallel.",
        )
    parts = []
    if missing:
        parts.append(
            f"missing β = {', '.join(_name(e) for e in missing)} (there {trig}, det J = 0)"
        )
    if extra:
        f = np.sin if sq.proper else np.cos
        parts.append(
            "not a lock: β = "
            + ", ".join(
                f"{_name(g)} ({'sin' if sq.proper else 'cos'} β = {f(g):.3f} ≠ 0)" for g in extra
            )
        )
    return CheckResult(False, "Not yet: " + "; ".join(parts) + ".")
