r"""Exercises of notebook 06 (rotation by quaternions): a checker per exercise.

* :func:`check_quaternion_turns_x`: predict where :math:`q = (\cos\alpha, \sin\alpha\,z)` takes
  the x axis (the angle of the rotation is 2α, not α);
* :func:`check_quaternion_from_axis_angle`: write the quaternion of a rotation R(θ, a);
* :func:`check_composed_quaternion`: one quaternion for "first q, then q'" (it is q'q).

Each returns a :class:`~rotlib.exercises._check.CheckResult` that says what is wrong, also when
the answer is not numbers of the asked shape (a string, NaN, three numbers for a quaternion).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ..quaternion import Quaternion
from ._check import (
    CLOSE,
    NO_ANSWER,
    Answer,
    CheckResult,
    Mistake,
    as_numbers,
    checker,
    diagnose,
    near,
    near_pm,
    parse_numbers,
)

__all__ = [
    "check_composed_quaternion",
    "check_quaternion_from_axis_angle",
    "check_quaternion_turns_x",
]


def _array(x: ArrayLike, what: str, shape: tuple[int, ...]) -> np.ndarray:
    """An argument of the exercise as a float array; TypeError when it is not numbers at all."""
    return as_numbers(x, what, f"numbers (a list or array of shape {shape})")


def _describe(q: np.ndarray) -> str:
    """'the rotation by 120.0° about (0.577, 0.577, 0.577)' for a non-zero quaternion."""
    axis, angle = Quaternion(*q).normalized().to_axis_angle()
    ang = float(np.degrees(angle))
    if ang > 180.0:  # the same rotation, the short way round
        ang, axis = 360.0 - ang, -axis
    if ang < 1e-6:  # degrees: what the message would print as 0°
        return "the identity (no rotation)"
    ax = ", ".join(f"{c:.3g}" for c in axis)
    return f"the rotation by {ang:.4g}° about ({ax})"


def _quaternion_answer(answer: Answer) -> np.ndarray | CheckResult:
    q = parse_numbers(answer, "your quaternion", "four numbers (s, x, y, z), e.g. as a list", (4,))
    if not q.any():
        return CheckResult(
            False, "The zero quaternion is no rotation: a unit quaternion has |q| = 1."
        )
    return q


@checker
def check_quaternion_turns_x(answer: Answer, alpha: float = np.pi / 4) -> CheckResult:
    r"""Check a prediction: the image of x under :math:`q = (\cos\alpha, \sin\alpha\,z)`.

    Parameters
    ----------
    answer : array_like, shape (3,), or None
        The vector part of :math:`R_q((0, x)) = q\,(0, x)\,q^*`.
    alpha : float, default π/4
        The quaternion's angle α in radians (the exercise uses 45°).

    Returns
    -------
    CheckResult
        Recognises x turned by α instead of 2α (the half angle forgotten), the turn in the
        wrong direction (about −z), both at once, a change of length and a z component.

    Examples
    --------
    >>> from rotlib import exercises as ex
    >>> ex.check_quaternion_turns_x([0, 1, 0])
    ✔ Correct: q = (cos 45°, sin 45° z) turns x by 2α = 90° about z, to y.
    >>> bool(ex.check_quaternion_turns_x([2**-0.5, 2**-0.5, 0]))
    False
    """
    if answer is None:
        return NO_ANSWER
    w = parse_numbers(answer, "your vector", "three numbers (x, y, z), e.g. as a list", (3,))
    al = float(alpha)
    deg_a, deg_2a = np.degrees(al), np.degrees(2 * al)

    def turned(phi: float) -> np.ndarray:
        return np.array([np.cos(phi), np.sin(phi), 0.0])

    if near(w, turned(2 * al)):
        return CheckResult(
            True,
            f"Correct: q = (cos {deg_a:.4g}°, sin {deg_a:.4g}° z) turns x by "
            f"2α = {deg_2a:.4g}° about z"
            + (", to y." if near(turned(2 * al), np.array([0.0, 1.0, 0.0])) else "."),
        )
    n = float(np.linalg.norm(w))
    phi = float(np.degrees(np.arctan2(w[1], w[0])))
    mistakes = [
        Mistake(
            lambda w: near(w, turned(2 * al), CLOSE),
            "Close, but not exact: round to more digits (or type the "
            "exact values, e.g. np.cos(np.pi / 2)).",
        ),
        Mistake(
            lambda w: near(w, turned(al), CLOSE),
            f"Not yet: that is x turned by α = {deg_a:.4g}°. The "
            "quaternion (cos α, sin α a) turns by 2α: qpq* multiplies by q "
            "twice, once on each side (the slide's θ = 2α).",
        ),
        Mistake(
            lambda w: near(w, turned(-2 * al), CLOSE),
            f"Not yet: the angle is right ({deg_2a:.4g}°) but the turn "
            "goes the wrong way (about −z). Right-hand rule: thumb along +z, "
            "fingers turn x towards y (z × x = y).",
        ),
        Mistake(
            lambda w: near(w, turned(-al), CLOSE),
            f"Not yet: that is x turned by α = {deg_a:.4g}° the wrong "
            "way. Two slips: the angle of the rotation is 2α, and it turns x "
            "towards +y (right-hand rule about +z).",
        ),
        Mistake(
            lambda w: abs(n - 1.0) > CLOSE,
            f"Not yet: your vector has length {n:.4g}, but a rotation "
            "keeps lengths: |R_q(x)| = |x| = 1.",
        ),
        Mistake(
            lambda w: abs(w[2]) > CLOSE,
            "Not yet: a rotation about z keeps the z coordinate; x has "
            "none, so neither has its image.",
        ),
    ]
    return diagnose(
        w,
        mistakes,
        f"Not yet: your vector is x turned by {phi:.4g}° about z; "
        f"q = (cos α, sin α z) with α = {deg_a:.4g}° turns it by 2α.",
    )


@checker
def check_quaternion_from_axis_angle(answer: Answer, axis: ArrayLike, angle: float) -> CheckResult:
    r"""Check the quaternion of R(θ, a), which is :math:`(\cos\frac\theta2, \sin\frac\theta2\,a)`.

    Parameters
    ----------
    answer : array_like, shape (4,), or None
        ``(s, x, y, z)``, scalar first.
    axis : array_like, shape (3,)
        The axis of the exercise, as given (normalised here).
    angle : float
        θ in radians.

    Returns
    -------
    CheckResult
        −q is accepted (the same rotation) with a remark. Recognises θ used instead of θ/2, an
        axis that was not normalised, degrees taken as radians, the rotation by −θ (the
        conjugate), the scalar written last, a rounded answer and a quaternion that is not unit.

    Examples
    --------
    >>> import numpy as np
    >>> from rotlib import exercises as ex
    >>> bool(ex.check_quaternion_from_axis_angle([0.5, 0.5, 0.5, 0.5], [1, 1, 1], 2 * np.pi / 3))
    True
    >>> bool(ex.check_quaternion_from_axis_angle([-0.5, 0.5, 0.5, 0.5], [1, 1, 1], 2 * np.pi / 3))
    False
    """
    raw = _array(axis, "axis", (3,))
    if raw.shape != (3,) or not np.linalg.norm(raw) > 0:
        raise ValueError(f"axis must be one non-zero 3-vector, got {raw!r}")
    a = raw / np.linalg.norm(raw)
    th = float(angle)
    if answer is None:
        return NO_ANSWER
    q = _quaternion_answer(answer)
    if isinstance(q, CheckResult):
        return q

    def quat(half: float, vec: np.ndarray) -> np.ndarray:
        return np.concatenate([[np.cos(half)], np.sin(half) * vec])

    exact = quat(th / 2, a)
    if near(q, exact):
        return CheckResult(
            True,
            "Correct: q = (cos θ/2, sin θ/2 a) with the unit axis a. (−q is the same rotation.)",
        )
    if near(q, -exact):
        return CheckResult(
            True,
            "Correct: this is −(cos θ/2, sin θ/2 a), which is the same "
            "rotation as q (R_−q = R_q, the double cover). The usual choice is "
            "the one with s ≥ 0.",
        )
    deg = np.degrees(th)
    n = float(np.linalg.norm(q))
    mistakes = [
        Mistake(
            lambda q: near_pm(q, exact, CLOSE),
            "Close, but not exact: round to more digits (or type exact "
            "values such as np.cos(np.pi / 3), np.sqrt(3) / 2).",
        ),
        Mistake(
            lambda q: near_pm(q, quat(th, a), CLOSE),
            "Not yet: you used the full angle θ. The quaternion takes the "
            "half angle: q = (cos θ/2, sin θ/2 a), because qpq* turns by 2α.",
        ),
        Mistake(
            lambda q: (
                near_pm(q, quat(th / 2, raw), CLOSE) and not np.isclose(np.linalg.norm(raw), 1.0)
            ),
            f"Not yet: the axis must be a unit vector; yours has length "
            f"{np.linalg.norm(raw):.4g}, so |q| ≠ 1. Divide the axis by its "
            "length first.",
        ),
        Mistake(
            lambda q: near_pm(q, quat(deg / 2, a), CLOSE),
            f"Not yet: you took {deg:.4g} (degrees) as radians. numpy's "
            f"cos and sin want radians: θ/2 = {th / 2:.6g} rad.",
        ),
        Mistake(
            lambda q: near_pm(q, quat(-th / 2, a), CLOSE),
            "Not yet: this is (cos θ/2, −sin θ/2 a) = q*, the rotation by "
            "−θ: the right axis, the wrong way round.",
        ),
        Mistake(  # (x, y, z, s) read back as (s, x, y, z)
            lambda q: near_pm(q[[3, 0, 1, 2]], exact, CLOSE),
            "Not yet: you wrote the scalar part last. The course writes "
            "q = (s, x, y, z), scalar first, as the lecture's q = (s, u).",
        ),
        Mistake(
            lambda q: abs(n - 1.0) > CLOSE,
            f"Not yet: |q| = {n:.4g}; the quaternion of a rotation is a "
            "unit quaternion (cos² θ/2 + sin² θ/2 |a|² = 1).",
        ),
    ]
    return diagnose(
        q,
        mistakes,
        f"Not yet: your quaternion is {_describe(q)}; the exercise asks for {_describe(exact)}.",
    )


@checker
def check_composed_quaternion(answer: Answer, first: ArrayLike, then: ArrayLike) -> CheckResult:
    r"""Check one quaternion for "rotate by `first` (q), then by `then` (q')": it is q'q.

    Parameters
    ----------
    answer : array_like, shape (4,), or None
        ``(s, x, y, z)``.
    first, then : array_like, shape (4,)
        The unit quaternions q (applied first) and q' (applied second).

    Returns
    -------
    CheckResult
        ±q'q is right (−q'q with a remark). Recognises the reversed product qq', the sum
        q + q' (or its normalisation), a rounded answer and a quaternion that is not unit.

    Examples
    --------
    >>> import numpy as np
    >>> from rotlib import exercises as ex
    >>> c = np.sqrt(0.5)
    >>> bool(ex.check_composed_quaternion([0.5, 0.5, 0.5, -0.5], [c, c, 0, 0], [c, 0, c, 0]))
    True
    """
    q1 = _array(first, "first", (4,))
    q2 = _array(then, "then", (4,))
    if q1.shape != (4,) or q2.shape != (4,):
        raise ValueError("first and then must be quaternions (s, x, y, z)")
    if answer is None:
        return NO_ANSWER
    p = _quaternion_answer(answer)
    if isinstance(p, CheckResult):
        return p
    right = (Quaternion(*q2) * Quaternion(*q1)).array
    reversed_ = (Quaternion(*q1) * Quaternion(*q2)).array
    if near(p, right):
        return CheckResult(
            True,
            "Correct: R_q'(R_q(p)) = R_q'q(p): the quaternion applied "
            "first stands on the right, as with matrices.",
        )
    if near(p, -right):
        return CheckResult(
            True, "Correct: this is −q'q, the same rotation as q'q (the double cover)."
        )
    total = q1 + q2
    n = float(np.linalg.norm(p))
    mistakes = [
        Mistake(lambda p: near_pm(p, right, CLOSE), "Close, but not exact: round to more digits."),
        Mistake(
            lambda p: near_pm(p, reversed_, CLOSE),
            "Not yet: this is qq', the product in the reversed order: "
            "it applies q' first. R_q'(R_q(p)) = q'(qpq*)q'* = (q'q)p(q'q)*, "
            "so the one applied first stands on the right.",
        ),
        Mistake(
            lambda p: near_pm(p, total, CLOSE) or near_pm(p, total / np.linalg.norm(total), CLOSE),
            "Not yet: rotations compose by the product, not the sum of quaternions.",
        ),
        Mistake(
            lambda p: abs(n - 1.0) > CLOSE,
            f"Not yet: |q| = {n:.4g}; a product of unit quaternions is a "
            "unit quaternion (|q'q| = |q'| |q| = 1).",
        ),
    ]
    return diagnose(
        p,
        mistakes,
        f"Not yet: your quaternion is {_describe(p)}; first q, then q' is {_describe(right)}.",
    )
