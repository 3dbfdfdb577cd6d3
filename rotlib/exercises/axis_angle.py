r"""Exercises of the axis-angle notebook (04): a checker per exercise.

* :func:`check_cross_product_matrix`: write :math:`[u]_\times` for a given u;
* :func:`check_axis_angle_of_matrix`: read the axis and the angle off a rotation matrix;
* :func:`check_rodrigues_by_hand`: rotate a vector with Rodrigues' formula;
* :func:`check_slerp_vectors`: the slerp of two unit vectors at one t;
* :func:`check_composed_axis_prediction`: predict the axis of two turns in a row.

Each returns a :class:`~rotlib.exercises._check.CheckResult` that says what is wrong, also when
the answer is not of the asked kind (a string, NaN, a wrong shape).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from .._tolerances import UNIT_ATOL
from ..axis_angle import axis_angle_to_matrix, matrix_to_axis_angle, rodrigues
from ..matrices import skew
from ._check import (
    ATOL,
    CLOSE,
    NO_ANSWER,
    ROUNDING,
    TYPED,
    Answer,
    CheckResult,
    as_numbers,
    checker,
    near,
    not_an_answer,
    parse_numbers,
)

__all__ = [
    "check_axis_angle_of_matrix",
    "check_composed_axis_prediction",
    "check_cross_product_matrix",
    "check_rodrigues_by_hand",
    "check_slerp_vectors",
    "slide_cross_product_matrix",
]

_NAMES = ("x", "y", "z")


_VECTOR = "three numbers, e.g. as a list"
_PAIR = "a pair (axis, angle): a unit 3-vector and an angle in radians"


def _array(x: ArrayLike, what: str, shape: tuple[int, ...]) -> np.ndarray:
    """`x` as a float array; TypeError when it is not numbers at all."""
    return as_numbers(x, what, f"numbers (a list or array of shape {shape})")


def slide_cross_product_matrix(u: ArrayLike) -> np.ndarray:
    r"""The matrix the slide "Axis-Angle to rotation Matrix" prints for :math:`[u]_\times`.

    .. math:: \begin{pmatrix}0&-u_x&-u_y\\u_y&0&-u_z\\-u_y&u_x&0\end{pmatrix}

    It is wrong (it is not even antisymmetric); kept to show the erratum and to recognise it.
    """
    x, y, z = _array(u, "u", (3,)).reshape(3)
    return np.array([[0.0, -x, -y], [y, 0.0, -z], [-y, x, 0.0]])


def _entry_formula(i: int, j: int) -> str:
    if i == j:
        return "0"
    k = 3 - i - j  # the remaining index
    sign = "" if (j - i) % 3 == 2 else "-"
    return f"{sign}u_{_NAMES[k]}"


@checker
def check_cross_product_matrix(answer: Answer, u: ArrayLike) -> CheckResult:
    r"""Check a cross-product matrix :math:`[u]_\times`: :math:`[u]_\times v = u\times v`.

    Parameters
    ----------
    answer : 3x3 array_like or SymPy Matrix (numbers), or None
    u : array_like, shape (3,)
        The vector of the exercise.

    Returns
    -------
    CheckResult
        Names the first wrong entry and what it should be in terms of :math:`u_x, u_y, u_z`;
        recognises the transpose :math:`-[u]_\times` and the slide's misprinted matrix.
    """
    uu = _array(u, "u", (3,))
    if uu.shape != (3,):
        raise ValueError(f"u must be one 3-vector, got shape {uu.shape}")
    if answer is None:
        return NO_ANSWER
    A = parse_numbers(answer, "your matrix", "a 3x3 matrix of numbers, e.g. a nested list")
    if A.shape != (3, 3):
        return CheckResult(False, f"[u]× is a 3x3 matrix; yours has shape {A.shape}.")
    K = skew(uu)
    if np.allclose(A, K, atol=ATOL, rtol=0):
        return CheckResult(True, "Correct: [u]× v = u × v for every v, and [u]×ᵀ = −[u]×.")
    if np.allclose(A, slide_cross_product_matrix(uu), atol=ATOL, rtol=0):
        return CheckResult(
            False,
            "This is the matrix printed on the slide, which is wrong: "
            "it is not even antisymmetric, and its first row gives "
            "−u_x v_y − u_y v_z instead of (u × v)_x = u_y v_z − u_z v_y.",
        )
    if np.allclose(A, K.T, atol=ATOL, rtol=0):
        return CheckResult(
            False,
            "This is the transpose −[u]×: it computes v × u = −(u × v). "
            "Swap the signs (row x is (0, −u_z, u_y)).",
        )
    diff = np.abs(A - K)
    i, j = (int(n) for n in np.argwhere(diff > ATOL)[0])
    msg = (
        f"Not yet: entry ({i}, {j}) (row {_NAMES[i]}, column {_NAMES[j]}) is {A[i, j]:.6g}, "
        f"it should be {_entry_formula(i, j)} = {K[i, j]:.6g}."
    )
    if not np.allclose(A, -A.T, atol=ATOL, rtol=0):
        msg += " Note also that [u]× must be antisymmetric (Kᵀ = −K); yours is not."
    msg += f" Hint: row {_NAMES[i]} of [u]× v is the {_NAMES[i]} component of u × v."
    return CheckResult(False, msg)


def _rotation_angle_between(A: np.ndarray, B: np.ndarray) -> float:
    """The angle of the rotation A Bᵀ (how far apart two rotation matrices are), in [0, π]."""
    c = (np.trace(A @ B.T) - 1.0) / 2.0
    return float(np.arccos(np.clip(c, -1.0, 1.0)))


@checker
def check_axis_angle_of_matrix(answer: Answer, R: ArrayLike) -> CheckResult:
    r"""Check an axis and an angle read off the rotation matrix R: is :math:`R(\theta, a) = R`?

    Parameters
    ----------
    answer : tuple (axis, angle) or None
        A unit axis (3,) and an angle θ in radians.
    R : array_like, shape (3, 3)
        The rotation matrix of the exercise.

    Returns
    -------
    CheckResult
        Every (a, θ) with :math:`R(\theta, a) = R` is right: (a, θ), (−a, −θ), (−a, 2π − θ) and
        θ + 2πk are the same rotation. A wrong answer is told whether its axis is fixed by R
        (:math:`R a = a`) and, if it is, what angle goes with it.
    """
    M = _array(R, "R", (3, 3))
    if M.shape != (3, 3):
        raise ValueError(f"R must be one 3x3 matrix, got shape {M.shape}")
    if answer is None:
        return NO_ANSWER
    if not isinstance(answer, (tuple, list)) or len(answer) != 2:
        raise not_an_answer(_PAIR, answer)
    axis = parse_numbers(answer[0], "the axis", _PAIR)
    angle = parse_numbers(answer[1], "the angle", _PAIR)
    if axis.shape == () and angle.shape == (3,):
        swapped = check_axis_angle_of_matrix((angle, axis), M)
        verdict = (
            "in the right order it is correct"
            if swapped
            else "in the right order the checker says: " + swapped.message
        )
        return CheckResult(
            False,
            "Not yet: you gave (angle, axis), swapped: enter the pair as "
            f"(axis, angle), axis first. ({verdict[0].upper() + verdict[1:].rstrip('.')}.)",
        )
    if axis.shape != (3,):
        return CheckResult(False, f"The axis must be a 3-vector; yours has shape {axis.shape}.")
    if angle.shape != ():
        return CheckResult(False, f"The angle must be one number; yours has shape {angle.shape}.")
    n = float(np.linalg.norm(axis))
    if abs(n - 1.0) > UNIT_ATOL:
        return CheckResult(
            False,
            f"The axis must be a unit vector; yours has length {n:.6g}. Divide it by its length.",
        )
    th = float(angle)
    mine = axis_angle_to_matrix(axis, th)
    if near(mine, M, TYPED):
        return CheckResult(
            True,
            "Correct: R(θ, a) = R. (The same rotation is also (−a, −θ), "
            "(−a, 2π − θ), and θ + 2πk for any whole k.)",
        )
    if abs(th) > 2 * np.pi and near(axis_angle_to_matrix(axis, np.radians(th)), M, TYPED):
        return CheckResult(
            False,
            f"Not yet: {th:g} looks like degrees. The angle must be in "
            f"radians: {th:g}° = {np.radians(th):.6g} rad (use np.radians, or "
            "write it with np.pi).",
        )
    moved = float(np.linalg.norm(M @ axis - axis))
    if moved > TYPED:
        return CheckResult(
            False,
            f"Not yet: R moves your axis (|R a − a| = {moved:.3g}), so it "
            "is not the rotation axis. The axis is the vector R keeps: R a = a "
            "(an eigenvector for the eigenvalue 1).",
        )
    # the axis is right (up to sign): find the angle that goes with it
    cos_t = (np.trace(M) - 1.0) / 2.0
    sin_t = float(axis @ np.array([M[2, 1] - M[1, 2], M[0, 2] - M[2, 0], M[1, 0] - M[0, 1]])) / 2
    right = float(np.arctan2(sin_t, cos_t))
    off = _rotation_angle_between(mine, M)
    if np.cos(th + right) > 1 - ATOL:
        return CheckResult(
            False,
            f"Not yet: the axis is right, but you rotate the wrong way: "
            f"with this axis the angle is {right:.6g} rad (mod 2π), not {th:.6g}. "
            "Flip the sign of the angle, or of the axis.",
        )
    return CheckResult(
        False,
        f"Not yet: the axis is right (R a = a), but the angle is not: "
        f"R(θ, a) is {off:.3g} rad away from R. With this axis the angle is "
        f"{right:.6g} rad (mod 2π); cos θ = (tr R − 1)/2 gives |θ|.",
    )


@checker
def check_rodrigues_by_hand(
    answer: Answer, v: ArrayLike, a: ArrayLike, theta: float
) -> CheckResult:
    r"""Check a vector rotated by hand with Rodrigues' formula.

    Parameters
    ----------
    answer : array_like, shape (3,), or None
        Your :math:`v' = \cos\theta\,v + (1-\cos\theta)(a\cdot v)a + \sin\theta\,a\times v`.
    v, a : array_like, shape (3,)
        The vector and the axis of the exercise (a is normalised here).
    theta : float
        The angle of the exercise, in radians.

    Returns
    -------
    CheckResult
        A wrong answer is told which property of a rotation it breaks (the length |v'| = |v|,
        the component along the axis a·v' = a·v) or whether it is the rotation by −θ
        (the sign of the cross-product term).
    """
    vv = _array(v, "v", (3,))
    a_given = _array(a, "a", (3,))
    if vv.shape != (3,) or a_given.shape != (3,):
        raise ValueError("v and a must be 3-vectors")
    aa = a_given / np.linalg.norm(a_given)
    expected = rodrigues(vv, aa, float(theta))
    if answer is None:
        return NO_ANSWER
    w = parse_numbers(answer, "your vector", _VECTOR)
    if w.shape != (3,):
        return CheckResult(False, f"v' is a 3-vector; yours has shape {w.shape}.")
    tol = TYPED
    if near(w, expected, tol):
        return CheckResult(True, "Correct: that is R(θ, a) v.")
    if near(w, rodrigues(vv, aa, -float(theta)), tol):
        return CheckResult(
            False,
            "Not yet: this is the rotation by −θ. Check the sign of the last "
            "term: it is sin θ (a × v), not v × a.",
        )
    c, s = np.cos(float(theta)), np.sin(float(theta))
    raw = c * vv + (1 - c) * float(a_given @ vv) * a_given + s * np.cross(a_given, vv)
    if abs(np.linalg.norm(a_given) - 1) > tol and np.abs(w - raw).max() <= CLOSE:
        return CheckResult(
            False,
            f"Not yet: you used a = {np.round(a_given, 6).tolist()} as it "
            f"is, of length {np.linalg.norm(a_given):.6g}. Normalise a first "
            "(divide it by its length): the formula needs a unit axis.",
        )
    off = float(np.abs(w - expected).max())
    if off <= CLOSE:
        return CheckResult(
            False,
            f"Close: your vector is within {off:.1g} of R(θ, a) v, which is "
            "rounding. Round to more digits (or keep np.sqrt(2) exact).",
        )
    if abs(float(aa @ w) - float(aa @ vv)) > tol:
        return CheckResult(
            False,
            f"Not yet: the part along the axis must not change, but "
            f"a·v' = {float(aa @ w):.6g} while a·v = {float(aa @ vv):.6g}. "
            "Check the (1 − cos θ)(a·v) a term.",
        )
    if abs(np.linalg.norm(w) - np.linalg.norm(vv)) > tol:
        return CheckResult(
            False,
            f"Not yet: a rotation keeps lengths, but |v'| = "
            f"{np.linalg.norm(w):.6g} while |v| = {np.linalg.norm(vv):.6g}.",
        )
    k = int(np.argmax(np.abs(w - expected)))
    return CheckResult(
        False,
        f"Not yet: your vector has the right length and the right part "
        f"along a, but it is turned by the wrong angle (component {_NAMES[k]} is "
        f"{w[k]:.6g}, expected {expected[k]:.6g}).",
    )


def _unit_answer(answer: Answer, what: str) -> np.ndarray | CheckResult:
    w = parse_numbers(answer, what, _VECTOR)
    if w.shape != (3,):
        return CheckResult(False, f"{what} is a 3-vector; yours has shape {w.shape}.")
    return w


def _degrees_between(x: np.ndarray, y: np.ndarray) -> float:
    """The angle between two nonzero vectors, in degrees (atan2: accurate at every angle)."""
    return float(np.degrees(np.arctan2(np.linalg.norm(np.cross(x, y)), x @ y)))


@checker
def check_slerp_vectors(answer: Answer, u: ArrayLike, v: ArrayLike, t: float) -> CheckResult:
    r"""Check the slerp of two unit vectors, :math:`w = \frac{\sin(1-t)\theta}{\sin\theta}u +
    \frac{\sin t\theta}{\sin\theta}v` with :math:`\cos\theta = u\cdot v`.

    Parameters
    ----------
    answer : array_like, shape (3,), or None
        Your w.
    u, v : array_like, shape (3,)
        The two unit vectors of the exercise (normalised here), not parallel.
    t : float
        The parameter, in [0, 1].

    Returns
    -------
    CheckResult
        Recognises lerp :math:`(1-t)u + tv` (the chord, not a unit vector), normalised lerp
        (a unit vector, but not at angle tθ), the weights swapped (angle tθ from v instead of
        u), a hand-rounded answer, a vector off the plane of u and v, and a wrong angle.

    Examples
    --------
    >>> import numpy as np
    >>> from rotlib import exercises as ex
    >>> ex.check_slerp_vectors([np.sqrt(0.5), np.sqrt(0.5), 0], [1, 0, 0], [0, 1, 0], 0.5)
    ✔ Correct: w is the unit vector at angle tθ = 45° from u, in the plane of u and v.
    >>> res = ex.check_slerp_vectors([0.5, 0.5, 0], [1, 0, 0], [0, 1, 0], 0.5)
    >>> bool(res), res.message[:21]
    (False, 'Not yet: that is lerp')
    """
    uu, vv = _array(u, "u", (3,)), _array(v, "v", (3,))
    if uu.shape != (3,) or vv.shape != (3,):
        raise ValueError("u and v must be 3-vectors")
    uu, vv = uu / np.linalg.norm(uu), vv / np.linalg.norm(vv)
    tt = float(t)
    th = np.arccos(np.clip(uu @ vv, -1.0, 1.0))
    if not TYPED < th < np.pi - TYPED:
        raise ValueError("u and v must not be parallel (the slide asks for linearly independent)")
    if answer is None:
        return NO_ANSWER
    w = _unit_answer(answer, "your w")
    if isinstance(w, CheckResult):
        return w

    def slerp_w(s: float) -> np.ndarray:
        return (np.sin((1 - s) * th) * uu + np.sin(s * th) * vv) / np.sin(th)

    expected = slerp_w(tt)
    want = np.degrees(tt * th)
    off = float(np.abs(w - expected).max())
    if off <= TYPED:
        return CheckResult(
            True,
            f"Correct: w is the unit vector at angle tθ = {want:.4g}° from u, "
            "in the plane of u and v.",
        )
    lerp = (1 - tt) * uu + tt * vv
    if near(w, lerp, TYPED):
        return CheckResult(
            False,
            "Not yet: that is lerp, (1 − t) u + t v, a point on the chord "
            f"from u to v: its length is {np.linalg.norm(lerp):.6g}, not 1. "
            "Slerp stays on the sphere.",
        )
    if near(w, lerp / np.linalg.norm(lerp), TYPED):
        return CheckResult(
            False,
            "Not yet: that is normalised lerp, a unit vector in the right "
            f"plane, but at {_degrees_between(uu, w):.4g}° from u instead of "
            f"tθ = {want:.4g}°: equal steps of t are not equal angles on the chord.",
        )
    if near(w, slerp_w(1 - tt), TYPED):
        return CheckResult(
            False,
            "Not yet: α and β are swapped. Your w is at angle tθ from v, "
            "not from u; the weight of u is sin((1 − t)θ)/sin θ.",
        )
    if off <= CLOSE:
        return CheckResult(
            False,
            f"Close: your w is within {off:.1g} of the slerp, which is "
            "rounding. Round to more digits (or keep np.sqrt(3) exact).",
        )
    n = float(np.linalg.norm(w))
    if abs(n - 1) > UNIT_ATOL:
        return CheckResult(False, f"Not yet: w must be a unit vector; yours has length {n:.6g}.")
    normal = np.cross(uu, vv) / np.sin(th)
    if abs(float(w @ normal)) > TYPED:
        return CheckResult(
            False,
            "Not yet: w must lie in the plane of u and v (w = α u + β v), "
            f"but w·(u × v)/|u × v| = {float(w @ normal):.3g}.",
        )
    return CheckResult(
        False,
        f"Not yet: w is a unit vector in the plane of u and v, but at "
        f"{_degrees_between(uu, w):.4g}° from u; it should be tθ = {want:.4g}°.",
    )


@checker
def check_composed_axis_prediction(
    answer: Answer, first: ArrayLike, second: ArrayLike, angle: float
) -> CheckResult:
    r"""Check a predicted axis of :math:`R(\theta, b)\,R(\theta, a)` (θ about a, then about b).

    Parameters
    ----------
    answer : array_like, shape (3,), or None
        A direction along the predicted axis; its length and its sign do not matter (the axis
        is a line: :math:`R(\varphi, c) = R(-\varphi, -c)`).
    first, second : array_like, shape (3,)
        The axes a and b of the two turns, in the order they happen.
    angle : float
        The angle θ of each turn, in radians.

    Returns
    -------
    CheckResult
        Recognises the sum of the rotation vectors :math:`\theta a + \theta b` (rotations do not
        add) and the axis of the other order :math:`R(\theta, a)\,R(\theta, b)` (rotations do
        not commute); otherwise says how far the composed rotation moves the predicted axis.

    Examples
    --------
    >>> import numpy as np
    >>> from rotlib import exercises as ex
    >>> res = ex.check_composed_axis_prediction([1, 1, -1], [1, 0, 0], [0, 1, 0], np.pi / 2)
    >>> bool(res), "120°" in res.message
    (True, True)
    """
    a, b = _array(first, "first", (3,)), _array(second, "second", (3,))
    if a.shape != (3,) or b.shape != (3,):
        raise ValueError("first and second must be 3-vectors")
    a, b = a / np.linalg.norm(a), b / np.linalg.norm(b)
    th = float(angle)
    R = axis_angle_to_matrix(b, th) @ axis_angle_to_matrix(a, th)
    if answer is None:
        return NO_ANSWER
    c = _unit_answer(answer, "your axis")
    if isinstance(c, CheckResult):
        return c
    n = float(np.linalg.norm(c))
    if n < ROUNDING:
        return CheckResult(
            False, "Not yet: the zero vector has no direction; give a vector along the axis."
        )
    c = c / n

    def same_line(x: np.ndarray) -> bool:
        return abs(abs(float(c @ x)) - 1) <= TYPED

    truth, phi = (np.asarray(x) for x in _axis_of(R))
    if same_line(truth):
        comps = np.round(truth * np.sqrt(3), 6)
        pretty = (
            "±(" + ", ".join(f"{x:g}" for x in comps).replace("-", "−") + ")/√3"
            if np.allclose(np.abs(comps), 1)
            else str(np.round(truth, 6).tolist())
        )
        return CheckResult(
            True,
            f"Correct: the axis is {pretty} up to length: it is the line the "
            "composed rotation keeps, R c = c, and the angle about it is "
            f"{np.degrees(float(phi)):.4g}°.",
        )
    other = _axis_of(axis_angle_to_matrix(a, th) @ axis_angle_to_matrix(b, th))[0]
    if same_line((a + b) / max(float(np.linalg.norm(a + b)), np.finfo(float).tiny)):
        return CheckResult(
            False,
            "Not yet: that is the direction of θ a + θ b, the sum of the "
            "rotation vectors. Rotations do not add: the composed rotation moves "
            f"that direction by {_degrees_between(c, R @ c):.3g}°.",
        )
    if same_line(other):
        return CheckResult(
            False,
            "Not yet: that is the axis of the other order, first about b "
            "and then about a. Rotations do not commute; apply the first turn "
            "first: R = R(θ, b) R(θ, a).",
        )
    return CheckResult(
        False,
        "Not yet: the composed rotation moves your direction by "
        f"{_degrees_between(c, R @ c):.3g}°, so it is not the axis. Follow where "
        "the two turns take each basis vector and look for the vector they keep.",
    )


def _axis_of(R: np.ndarray) -> tuple[np.ndarray, float]:
    axis, angle = matrix_to_axis_angle(R)
    return np.asarray(axis, dtype=float), float(angle)
