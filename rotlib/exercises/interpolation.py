r"""Exercises of notebook 07 (quaternion interpolation): a checker per exercise.

* :func:`check_long_way_turn`: *predict* the signed angle slerp turns through when
  :math:`q_0\cdot q_1 < 0` and nobody flips :math:`q_1`;
* :func:`check_slerp_halfway`: the quaternion halfway between the identity and 90° about z;
* :func:`check_slerp_quarter_angle`: the rotation angle between :math:`q_0` and
  :math:`\operatorname{slerp}(q_0, q_1, \frac14)`.

Each returns a :class:`~rotlib.exercises._check.CheckResult` that says what is wrong, also when
the answer is not a number (or not four numbers) at all.
"""

from __future__ import annotations

import numpy as np

from .._tolerances import UNIT_ATOL
from ..quaternion import Quaternion
from ._check import (
    CLOSE,
    NO_ANSWER,
    TYPED,
    Answer,
    CheckResult,
    Mistake,
    checker,
    diagnose,
    near,
    near_pm,
    parse_numbers,
)

__all__ = [
    "LONG_WAY_Q1",
    "QUARTER_Q0",
    "QUARTER_Q1",
    "check_long_way_turn",
    "check_slerp_halfway",
    "check_slerp_quarter_angle",
]

LONG_WAY_Q1 = Quaternion(-0.5, 0.0, 0.0, -np.sqrt(3.0) / 2.0)
r"""The end of :func:`check_long_way_turn`: :math:`q_1 = -(\cos 60°, \sin 60°\,z)`, 120° about z."""

QUARTER_Q0 = Quaternion.from_axis_angle([1.0, 0.0, 0.0], np.pi / 2)
"""The start of :func:`check_slerp_quarter_angle`: 90° about x."""

QUARTER_Q1 = Quaternion.from_axis_angle([0.0, 1.0, 0.0], np.pi / 2)
"""The end of :func:`check_slerp_quarter_angle`: 90° about y."""


def _one_number(answer: Answer, what: str, unit: str) -> float | CheckResult:
    """`answer` as one float, or a CheckResult for a wrong shape (AnswerError for non-numbers)."""
    a = parse_numbers(answer, what, f"a number (an angle in {unit})")
    if a.size != 1:
        return CheckResult(False, f"{what} is one number; yours has shape {a.shape}.")
    return float(a.reshape(()))


@checker
def check_long_way_turn(answer: Answer) -> CheckResult:
    r"""Check the predicted signed angle (degrees, about +z) of slerp without the flip.

    The exercise: :math:`q_0 = (1, 0)` and :math:`q_1 = -(\cos 60°, \sin 60°\,z)` (the rotation
    by 120° about z, written with a negative scalar part); ``rl.slerp(q0, q1, t,
    shortest=False)`` is the slide's :math:`\Delta q(t)\,q_0` without the flip. Through what
    signed angle does the body turn from t = 0 to t = 1 (positive = counter-clockwise seen from
    +z)?

    Parameters
    ----------
    answer : float or None
        The angle in degrees.

    Returns
    -------
    CheckResult
        Right: -240. Recognised: +120 (the short way, with the flip), +240 (the right amount the
        wrong way round), -120, ±60 (α, half the angle), 480 (the quaternion read as
        :math:`(\cos\frac\theta2, \sin\frac\theta2 z)` with θ = 480°), the answer in radians.

    Examples
    --------
    >>> from rotlib import exercises as ex
    >>> ex.check_long_way_turn(-240).correct
    True
    >>> ex.check_long_way_turn(120).correct
    False
    """
    if answer is None:
        return NO_ANSWER
    x = _one_number(answer, "your angle", "degrees")
    if isinstance(x, CheckResult):
        return x
    right = -240.0

    if near(x, right, TYPED):
        return CheckResult(
            True,
            "Correct: Δq = q₁q₀* = (−1/2, −(√3/2) z) = (cos α, sin α a) with "
            "α = cos⁻¹(−1/2) = 120° and a = −z: the body turns by 2α = 240° "
            "clockwise (seen from +z), the long way round to where +120° "
            "would have taken it.",
        )
    if near(x, right, 0.5):  # degrees: -240 typed as -240.3, say
        return CheckResult(False, f"Close: {x:g} is −240° rounded; give it to more digits.")
    for y in (right, 120.0, -120.0, 240.0, 60.0, -60.0, 480.0, -480.0):
        if near(x, np.radians(y), CLOSE):
            return CheckResult(
                False,
                f"That looks like radians ({x:g} rad = {np.degrees(x):.6g}°);"
                " the exercise asks for degrees.",
            )
    if near(x, 120.0, TYPED):
        return CheckResult(
            False,
            "Not yet: +120° is the short way, what slerp does WITH the flip "
            "(shortest=True: q₀·q₁ < 0, so it uses −q₁). Without the flip it "
            "follows Δq(t) = (cos tα, sin tα a) with Δq = q₁q₀* = (−1/2, −(√3/2) z).",
        )
    if near(x, 240.0, TYPED):
        return CheckResult(
            False,
            "Not yet: the amount is right (2α = 240°), but which way? "
            "a = (sv − hu + u×v)/sin α = (0, 0, −√3/2)/sin 120° = −z: clockwise "
            "seen from +z, so the sign is negative.",
        )
    if near(x, -120.0, TYPED):
        return CheckResult(
            False,
            "Not yet: q₀·q₁ = −1/2 < 0, so α = cos⁻¹(−1/2) = 120° > 90° and "
            "the rotation angle 2α is more than 180°. −120° would end 120° "
            "clockwise, which is not the end rotation.",
        )
    if near(x, 60.0, TYPED) or near(x, -60.0, TYPED):
        return CheckResult(
            False,
            "Not yet: α = 60° (or 120°) is the angle of the quaternions on "
            "the sphere; the body turns by 2α (notebook 06: (cos α, sin α a) "
            "turns by 2α). Here α = cos⁻¹(q₀·q₁) = cos⁻¹(−1/2).",
        )
    if near(x, 480.0, TYPED) or near(x, -480.0, TYPED):
        return CheckResult(
            False,
            "Not yet: −q₁ = (cos 240°, sin 240° z) would read as 480° about "
            "z, but the slide takes α = cos⁻¹(q₀·q₁) in [0°, 180°] = 120°, and "
            "the axis a = −z: the turn is 2α = 240° about −z.",
        )
    if near(x, 0.0, TYPED):
        return CheckResult(False, "Not yet: q₁ is not q₀ (nor −q₀), so the body does turn.")
    return CheckResult(
        False,
        f"Not yet: {x:g}°. Compute Δq = q₁q₀* = (cos α, sin α a) with "
        "α = cos⁻¹(q₀·q₁) in [0°, 180°]; slerp turns the body by 2α about a.",
    )


def _as_quaternion4(answer: Answer, what: str) -> np.ndarray:
    expected = "a rotlib.Quaternion or four numbers (s, x, y, z)"
    return parse_numbers(answer, what, expected, shape=(4,))


@checker
def check_slerp_halfway(answer: Answer) -> CheckResult:
    r"""Check :math:`\operatorname{slerp}(q_0, q_1, \frac12)` for :math:`q_0 = 1`, q1 = 90° about z.

    Parameters
    ----------
    answer : Quaternion, or four numbers (s, x, y, z), or None

    Returns
    -------
    CheckResult
        Right: :math:`\pm(\cos 22.5°, 0, 0, \sin 22.5°)` (q and −q are the same rotation).
        Recognised: q1 itself (cos 45°, sin 45° z) (the half angle forgotten), the chord
        :math:`(q_0 + q_1)/2` (not normalised), the scalar written last, degrees given to
        ``np.cos``, the wrong sense of rotation, a rounded answer.

    Examples
    --------
    >>> import numpy as np
    >>> from rotlib import exercises as ex
    >>> ex.check_slerp_halfway([np.cos(np.pi / 8), 0, 0, np.sin(np.pi / 8)]).correct
    True
    >>> ex.check_slerp_halfway([np.cos(np.pi / 4), 0, 0, np.sin(np.pi / 4)]).correct
    False
    """
    if answer is None:
        return NO_ANSWER
    a = _as_quaternion4(answer, "your quaternion")
    c8, s8 = np.cos(np.pi / 8), np.sin(np.pi / 8)
    right = np.array([c8, 0.0, 0.0, s8])
    if near_pm(a, right):
        sign = "" if near(a, right) else " (you gave −q, the same rotation)"
        return CheckResult(
            True,
            "Correct: (cos 22.5°, sin 22.5° z), the rotation by 45° about z, "
            f"halfway to 90°{sign}.",
        )
    q1 = np.array([np.cos(np.pi / 4), 0.0, 0.0, np.sin(np.pi / 4)])
    chord = (np.array([1.0, 0.0, 0.0, 0.0]) + q1) / 2
    deg = np.array([np.cos(22.5), 0.0, 0.0, np.sin(22.5)])
    n = float(np.linalg.norm(a))
    mistakes = [
        Mistake(
            lambda a: near_pm(a, q1, TYPED),
            "Not yet: (cos 45°, sin 45° z) is the rotation by 90°, q₁ "
            "itself: a unit quaternion (cos α, sin α a) turns by 2α. Halfway, "
            "the body has turned 45°, so α = 22.5°.",
        ),
        Mistake(
            lambda a: near_pm(a, chord, TYPED),
            "Not yet: that is the chord (q₀ + q₁)/2, the un-normalised lerp; "
            f"its length is {np.linalg.norm(chord):.6g}, not 1. Divide by it "
            "(nlerp; at t = 1/2 it is slerp, by symmetry).",
        ),
        Mistake(
            lambda a: near_pm(a, np.array([0.0, 0.0, s8, c8]), TYPED),
            "Not yet: you wrote the scalar last. rotlib and the lecture put "
            "it first: q = (s, x, y, z).",
        ),
        Mistake(
            lambda a: near_pm(a, deg, TYPED),
            "Not yet: np.cos(22.5) takes 22.5 as radians. Use np.pi / 8 (or np.radians(22.5)).",
        ),
        Mistake(
            lambda a: near_pm(a, np.array([c8, 0.0, 0.0, -s8]), TYPED),
            "Not yet: that turns by 45° about −z, the wrong way: the path "
            "goes from the identity towards +90° about +z.",
        ),
        Mistake(
            lambda a: near_pm(a, right, CLOSE),
            "Close: your numbers are rounded; give more digits (e.g. np.cos(np.pi / 8)).",
        ),
        Mistake(
            lambda a: abs(n - 1.0) > UNIT_ATOL,
            f"Not yet: a rotation is a unit quaternion; yours has length {n:.6g}.",
        ),
    ]
    theta = float(
        np.degrees(
            4
            * np.arctan2(
                min(np.linalg.norm(a - right), np.linalg.norm(a + right)),
                max(np.linalg.norm(a - right), np.linalg.norm(a + right)),
            )
        )
    )
    return diagnose(
        a,
        mistakes,
        f"Not yet: your rotation is {theta:.3g}° away from the halfway "
        "rotation. Use slerp = (cos tα, sin tα a) q₀ with q₀ = 1, a = z, α = 45°.",
    )


@checker
def check_slerp_quarter_angle(answer: Answer) -> CheckResult:
    r"""Check the rotation angle (radians) between q0 and slerp(q0, q1, 1/4).

    q0 = 90° about x, q1 = 90° about y (:data:`QUARTER_Q0`, :data:`QUARTER_Q1`). Then
    :math:`q_0\cdot q_1 = \cos^2 45° = \frac12`, α = 60°, and the rotation from :math:`q_0` to
    :math:`\operatorname{slerp}(\frac14)` is :math:`\Delta q(\frac14) = (\cos 15°, \sin 15°\,a)`:
    the angle is :math:`2\cdot\frac14\alpha = 30° = \pi/6`.

    Parameters
    ----------
    answer : float or None
        The angle in radians.

    Returns
    -------
    CheckResult
        Recognised: π/12 (tα, the half angle), 30 (degrees), π/8 (a quarter of the 90° of each
        rotation), π/2 (measured from q1), 2π/3 (the whole way, 2α), rounded answers.

    Examples
    --------
    >>> import numpy as np
    >>> from rotlib import exercises as ex
    >>> ex.check_slerp_quarter_angle(np.pi / 6).correct
    True
    >>> ex.check_slerp_quarter_angle(np.pi / 12).message.startswith("Not yet")
    True
    """
    if answer is None:
        return NO_ANSWER
    x = _one_number(answer, "your angle", "radians")
    if isinstance(x, CheckResult):
        return x
    right = np.pi / 6
    if near(x, right):
        return CheckResult(
            True,
            "Correct: cos α = q₀·q₁ = 1/2, α = π/3, and the rotation from q₀ "
            "to slerp(1/4) is Δq(1/4) = (cos(π/12), sin(π/12) a): the angle is "
            "2·(1/4)·α = π/6.",
        )
    mistakes = [
        Mistake(
            lambda x: near(x, 30.0, TYPED),
            "That is the right angle in degrees; the exercise asks for radians (np.radians(30)).",
        ),
        Mistake(
            lambda x: near(x, right, CLOSE),
            f"Close: {x:g} is π/6 rounded; give more digits (np.pi / 6).",
        ),
        Mistake(
            lambda x: near(x, np.pi / 12, TYPED),
            "Not yet: π/12 = tα is the angle of the quaternions on the sphere; "
            "the rotation angle is twice that, 2tα.",
        ),
        Mistake(
            lambda x: near(x, np.pi / 8, TYPED),
            "Not yet: π/8 is a quarter of the 90° of q₀'s own rotation. The "
            "angle FROM q₀ is a quarter of the rotation from q₀ to q₁, 2α with "
            "cos α = q₀·q₁.",
        ),
        Mistake(
            lambda x: near(x, np.pi / 2, TYPED),
            "Not yet: π/2 = 2·(3/4)·α is the angle to q₁; the exercise asks for the angle from q₀.",
        ),
        Mistake(
            lambda x: near(x, 2 * np.pi / 3, TYPED),
            "Not yet: 2π/3 = 2α is the whole way from q₀ to q₁; at t = 1/4 "
            "slerp has done a quarter of it.",
        ),
    ]
    return diagnose(
        np.asarray(x),
        mistakes,
        f"Not yet: {x:.6g} rad. Find α from cos α = q₀·q₁; the rotation "
        "from q₀ to slerp(t) is (cos tα, sin tα a), an angle of 2tα.",
    )
