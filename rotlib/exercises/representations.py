"""Exercises of notebook 09 (which representation to use): a checker per exercise.

* :func:`check_composition_prediction`: predict which needs more multiplications to compose two
  rotations, 3x3 matrices or quaternions;
* :func:`check_quaternion_batch_bytes`: how many bytes a batch of unit quaternions takes;
* :func:`check_hinge_trig_calls`: how many trigonometric calls a hinge stored as (θ, a) needs per
  frame to become a matrix, directly and through a quaternion.

Each returns a :class:`~rotlib.exercises._check.CheckResult` that says what is wrong.
"""

from __future__ import annotations

from numbers import Integral, Real

import numpy as np

from ._check import NO_ANSWER, Answer, CheckResult, checker, describe, not_an_answer

__all__ = [
    "COMPOSITION_CHOICES",
    "check_composition_prediction",
    "check_hinge_trig_calls",
    "check_quaternion_batch_bytes",
]

COMPOSITION_CHOICES = ("matrix", "quaternion", "same")
"""The accepted answers of :func:`check_composition_prediction`."""

_ALIASES = {
    "matrix": "matrix",
    "matrices": "matrix",
    "r": "matrix",
    "3x3": "matrix",
    "quaternion": "quaternion",
    "quaternions": "quaternion",
    "q": "quaternion",
    "same": "same",
    "equal": "same",
    "both": "same",
}

_COUNTS = (
    "A 3x3 product has 9 entries, each a sum of 3 products: 27 multiplications and "
    "18 additions. A quaternion product has 4 components, each a sum of 4 products "
    "(16 terms from the basis table): 16 multiplications and 12 additions."
)


@checker
def check_composition_prediction(answer: Answer) -> CheckResult:
    """Check the prediction: which needs more multiplications to compose two rotations?

    Parameters
    ----------
    answer : str or None
        One of ``"matrix"``, ``"quaternion"``, ``"same"`` (case-insensitive; plurals accepted).

    Returns
    -------
    CheckResult
        Explains the counts (27 multiplications for 3x3 matrices, 16 for quaternions).

    Examples
    --------
    >>> from rotlib import exercises as ex
    >>> ex.check_composition_prediction("matrix").correct
    True
    >>> ex.check_composition_prediction("quaternion").correct
    False
    """
    if answer is None:
        return NO_ANSWER
    expected = "one of the words 'matrix', 'quaternion' or 'same', in quotes"
    if not isinstance(answer, str):
        raise not_an_answer(expected, answer)
    key = _ALIASES.get(answer.strip().lower())
    if key is None:
        raise not_an_answer(expected, answer)
    if key == "matrix":
        return CheckResult(
            True,
            "Correct: the matrices need more. "
            + _COUNTS
            + " The ratio 27/16 is about 1.7, and R keeps 9 numbers, q only 4.",
        )
    if key == "quaternion":
        return CheckResult(
            False,
            "Not so: the quaternion product looks longer on paper "
            "(st − u·v, sv + tu + u×v), but count the products. " + _COUNTS,
        )
    return CheckResult(False, "Not the same: " + _COUNTS)


def _int_answer(answer: Answer) -> int:
    expected = "a number of bytes (an int such as 123_456)"
    if isinstance(answer, bool) or isinstance(answer, str) or not isinstance(answer, Real):
        raise not_an_answer(expected, answer)
    if abs(answer) > 1e300:  # no float holds it
        raise not_an_answer(expected, answer, f"{describe(answer)}, too large to compute with")
    return answer


@checker
def check_quaternion_batch_bytes(answer: Answer, n: int = 10**6) -> CheckResult:
    """Check the number of bytes a batch of `n` rotlib quaternions takes (float64, 4 per rotation).

    Parameters
    ----------
    answer : int or None
        Bytes.
    n : int, default 10**6
        Batch size.

    Returns
    -------
    CheckResult
        Recognises float32 (the slides' ``float``), 3x3 matrices, Euler angles, floats counted
        instead of bytes, bytes of one rotation, and MB / MiB instead of bytes.

    Raises
    ------
    ValueError
        If `n` is not a positive integer (an answer that is not a number gets a ✘ line).

    Examples
    --------
    >>> from rotlib import exercises as ex
    >>> ex.check_quaternion_batch_bytes(32 * 10**6).correct
    True
    >>> "float32" in ex.check_quaternion_batch_bytes(16 * 10**6).message
    True
    """
    if not isinstance(n, Integral) or n < 1:
        raise ValueError(f"n must be a positive integer, got {n!r}")
    if answer is None:
        return NO_ANSWER
    a = float(_int_answer(answer))
    if not np.isfinite(a):
        return CheckResult(False, "The answer must be a finite number of bytes.")
    right = 4 * 8 * n
    if a == right:
        return CheckResult(
            True,
            f"Correct: {n:,} quaternions × 4 components × 8 bytes (float64) "
            f"= {right:,} bytes; rotlib stores them in one (n, 4) array, so "
            "`q.array.nbytes` says the same.",
        )
    diagnoses = [
        (
            4 * 4 * n,
            "That is float32 (the slides' C# `float`, 4 bytes). rotlib, like numpy, "
            "uses float64: 8 bytes per component.",
        ),
        (9 * 8 * n, "That is the size of 3x3 matrices (9 floats each), not of quaternions."),
        (
            3 * 8 * n,
            "That is 3 floats per rotation (Euler angles or a rotation vector); a "
            "quaternion has 4 components.",
        ),
        (4 * n, "That counts floats, not bytes: each float64 takes 8 bytes."),
        (32, "That is one quaternion; the batch has n of them."),
        (right / 10**6, "That is megabytes (10⁶ bytes); the question asks for bytes."),
        (right / 2**20, "That is mebibytes (2²⁰ bytes); the question asks for bytes."),
    ]
    # relative tolerances, for counts of bytes: 30.5 for 30.52 MiB is still "mebibytes"; an
    # answer within 5 % is a right count with a slip in the arithmetic
    found = [msg for value, msg in diagnoses if np.isclose(a, value, rtol=1e-3, atol=0)]
    if found:  # 32 is both one quaternion's bytes and, for n = 10**6, the batch in megabytes
        return CheckResult(False, "Not yet. " + " Or: ".join(found))
    if np.isclose(a, right, rtol=0.05, atol=0):
        return CheckResult(False, f"Close, but bytes are exact: {n:,} × 4 × 8, no rounding.")
    return CheckResult(
        False,
        "Not yet: count the components of one quaternion, the bytes of "
        "one float64, and multiply by the batch size.",
    )


@checker
def check_hinge_trig_calls(answer: Answer) -> CheckResult:
    """Check the trig calls per frame for a hinge stored as (θ, a), a fixed: (direct, via q).

    Parameters
    ----------
    answer : pair of int, or None
        ``(calls for R(θ, a) by the axis-angle formula, calls for q = (cos θ/2, sin θ/2 a)
        followed by the quaternion-to-matrix formula)``.

    Returns
    -------
    CheckResult
        Right is ``(2, 2)``. Recognises ``(2, 0)`` (forgetting that q must first be made from
        θ), 6 (Euler angles' count) and ``(1, ...)`` (sin and cos counted as one call).

    Examples
    --------
    >>> from rotlib import exercises as ex
    >>> ex.check_hinge_trig_calls((2, 2)).correct
    True
    >>> "made from θ" in ex.check_hinge_trig_calls((2, 0)).message
    True
    """
    if answer is None:
        return NO_ANSWER
    expected = "a pair of counts (direct, via quaternion), e.g. (3, 1)"
    if not isinstance(answer, (tuple, list)) or len(answer) != 2:
        raise not_an_answer(expected, answer)
    for x in answer:
        finite = isinstance(x, Integral) or (isinstance(x, Real) and np.isfinite(x))
        if isinstance(x, bool) or not finite:
            raise not_an_answer(expected, answer, f"a count that is {describe(x)}")
    direct, via_q = answer
    if (direct, via_q) == (2, 2):
        return CheckResult(
            True,
            "Correct: R(θ, a) = I + sin θ [a]× + (1 − cos θ)[a]×² needs "
            "sin θ and cos θ; q = (cos θ/2, sin θ/2 a) needs cos θ/2 and sin θ/2, "
            "and the quaternion-to-matrix formula then needs none. A stored "
            "quaternion saves the trig calls; a stored angle does not.",
        )
    msgs = []
    if via_q == 0:
        msgs.append(
            "The quaternion-to-matrix formula needs no trig, true, but the quaternion "
            "must first be made from θ each frame: q = (cos θ/2, sin θ/2 a)."
        )
    if 6 in (direct, via_q):
        msgs.append(
            "6 is the count for Euler angles (sin and cos of three angles); the hinge "
            "has one angle."
        )
    if 1 in (direct, via_q):
        msgs.append(
            "sin and cos are two calls (unless a sincos routine gives both: count "
            "them as two here)."
        )
    if direct != 2 and not msgs:
        msgs.append(
            "Direct: R(θ, a) = I + sin θ [a]× + (1 − cos θ)[a]×²: which functions of θ appear?"
        )
    if via_q != 2 and not msgs:
        msgs.append("Via q: which functions of θ does q = (cos θ/2, sin θ/2 a) need?")
    return CheckResult(False, "Not yet. " + " ".join(msgs))
