r"""Exercises of notebook 05 (quaternion algebra): a checker per exercise.

* :func:`check_commutator_direction`: *predict* which way the vector part of qp − pq points;
* :func:`check_product_by_hand`: multiply two quaternions with
  :math:`qp = (st - u\cdot v,\; sv + tu + u\times v)`;
* :func:`check_inverse_by_hand`: the inverse :math:`q^{-1} = q^*/|q|^2` of a given quaternion.

Each returns a :class:`~rotlib.exercises._check.CheckResult` that says what is wrong: the typical
slips (the factors in the wrong order, a lost cross product, the sign of u·v, the conjugate
without the division, a rounded answer) are recognised by name, and an answer that is not four
numbers (a string such as ``"4,4,-6,4"``, three numbers, NaN) is told what is expected.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ._check import (
    ATOL,
    CLOSE,
    NO_ANSWER,
    ROUNDING,
    Answer,
    CheckResult,
    Mistake,
    as_numbers,
    checker,
    diagnose,
    near,
    parse_numbers,
)

__all__ = [
    "check_commutator_direction",
    "check_inverse_by_hand",
    "check_product_by_hand",
]

_QUATERNION = "four numbers (s, x, y, z) as a list or a rotlib.Quaternion"


def _given(x: ArrayLike, name: str) -> np.ndarray:
    """A quaternion of the exercise (rotlib.Quaternion, rotlib.sym.Quaternion or 4 numbers)."""
    q = as_numbers(x, name, _QUATERNION)
    if q.shape != (4,):
        raise ValueError(f"{name} must be one quaternion (4 components), got shape {q.shape}")
    return q


def _mul(q: np.ndarray, p: np.ndarray, cross_sign: float = 1.0, dot_sign: float = -1.0):
    """(st + dot_sign u·v, sv + tu + cross_sign u×v): the product and its usual misspellings."""
    s, u, t, v = q[0], q[1:], p[0], p[1:]
    return np.concatenate(
        [[s * t + dot_sign * (u @ v)], s * v + t * u + cross_sign * np.cross(u, v)]
    )


def _fmt(q: np.ndarray) -> str:
    return "(" + ", ".join(f"{c:.6g}" for c in q) + ")"


_THREE = (
    "A quaternion has four components (s, x, y, z); you gave three. Did you forget the scalar part?"
)


def _answer_quaternion(answer: Answer) -> np.ndarray:
    return parse_numbers(answer, "your answer", _QUATERNION, (4,), hints={(3,): _THREE})


def _rounded(a: np.ndarray, b: np.ndarray) -> bool:
    """Rounded by hand: within CLOSE relative to the size of the answer (|q|² = 25 here)."""
    return near(a, b, CLOSE * max(1.0, float(np.abs(b).max())))


@checker
def check_product_by_hand(answer: Answer, q: ArrayLike, p: ArrayLike) -> CheckResult:
    r"""Check the product qp of two given quaternions, computed by hand.

    Parameters
    ----------
    answer : rotlib.Quaternion, rotlib.sym.Quaternion or four numbers (s, x, y, z), or None
    q, p : rotlib.Quaternion or four numbers
        The two factors of the exercise, in this order: the answer should be q p.

    Returns
    -------
    CheckResult
        Recognises p q (the reversed order), the product without :math:`u\times v`, the sign of
        :math:`u\cdot v` (+ instead of −) and a rounded answer.

    Raises
    ------
    TypeError, ValueError
        If q or p is not one quaternion (the answer never raises: a string such as
        ``"4,4,-6,4"`` gets a ✘ line saying what is expected).

    Examples
    --------
    >>> from rotlib import exercises as ex
    >>> ex.check_product_by_hand([4, 4, -6, 4], q=[1, 2, -1, 0], p=[3, 0, 1, 2])
    ✔ Correct: q p = (4, 4, -6, 4).
    >>> ex.check_product_by_hand([4, 8, 2, 0], q=[1, 2, -1, 0], p=[3, 0, 1, 2]).correct
    False
    """
    qq, pp = _given(q, "q"), _given(p, "p")
    if answer is None:
        return NO_ANSWER
    a = _answer_quaternion(answer)
    right = _mul(qq, pp)
    if near(a, right):
        return CheckResult(True, f"Correct: q p = {_fmt(right)}.")
    mistakes = [
        Mistake(
            lambda a: near(a, _mul(pp, qq)) and not near(right, _mul(pp, qq)),
            "This is p q, the product in the other order: in q p the "
            "cross product is u × v (the left factor's vector first), and "
            "v × u = −u × v.",
        ),
        Mistake(
            lambda a: near(a, _mul(qq, pp, cross_sign=0.0)),
            "The cross product is missing: the vector part is "
            "s v + t u + u × v; the term u × v comes from ij = k, jk = i, ki = j.",
        ),
        Mistake(
            lambda a: near(a, _mul(qq, pp, dot_sign=1.0)) or near(a, _mul(pp, qq, dot_sign=1.0)),
            "Check the sign of u·v: the scalar part is s t − u·v, with a "
            "minus from i² = j² = k² = −1.",
        ),
        Mistake(
            lambda a: near(a, _mul(qq, pp, dot_sign=0.0)),
            "The scalar part is missing −u·v: it is s t − u·v.",
        ),
        Mistake(lambda a: near(a, -right), "Every sign is flipped: you have −q p."),
        Mistake(
            lambda a: _rounded(a, right), "Close: round to more digits (or compute with fractions)."
        ),
    ]
    wrong = [n for n in range(4) if abs(a[n] - right[n]) > ATOL]
    names = ", ".join(("s", "x", "y", "z")[n] for n in wrong)
    part = "the scalar part s t − u·v" if wrong == [0] else "the components " + names
    return diagnose(
        a,
        mistakes,
        f"Not yet: {part} differ(s) from q p. Write q = (s, u), "
        "p = (t, v) and use q p = (s t − u·v, s v + t u + u × v).",
    )


@checker
def check_inverse_by_hand(answer: Answer, q: ArrayLike) -> CheckResult:
    r"""Check the inverse :math:`q^{-1}` of a given quaternion, computed by hand.

    Parameters
    ----------
    answer : rotlib.Quaternion, rotlib.sym.Quaternion or four numbers, or None
    q : rotlib.Quaternion or four numbers
        The quaternion of the exercise (not a unit one, so that the division matters).

    Returns
    -------
    CheckResult
        Recognises the conjugate alone (no division by :math:`|q|^2`), a division by
        :math:`|q|` instead of :math:`|q|^2`, a forgotten conjugation, a wrong sign of the
        scalar part, the component-wise reciprocals and a rounded answer.

    Raises
    ------
    TypeError, ValueError
        If q is not one quaternion, or is 0 (the answer never raises).

    Examples
    --------
    >>> from rotlib import exercises as ex
    >>> ex.check_inverse_by_hand([0.04, -0.08, 0.08, -0.16], q=[1, 2, -2, 4])
    ✔ Correct: q⁻¹ = (0.04, -0.08, 0.08, -0.16), and q q⁻¹ = q⁻¹ q = (1, 0).
    >>> print(ex.check_inverse_by_hand([1, -2, 2, -4], q=[1, 2, -2, 4]).message.split(":")[0])
    This is the conjugate q*
    """
    qq = _given(q, "q")
    n2 = float(qq @ qq)
    if n2 == 0:
        raise ValueError("q = 0 has no inverse")
    if answer is None:
        return NO_ANSWER
    a = _answer_quaternion(answer)
    conj = qq * np.array([1.0, -1.0, -1.0, -1.0])
    right = conj / n2
    if near(a, right):
        return CheckResult(True, f"Correct: q⁻¹ = {_fmt(right)}, and q q⁻¹ = q⁻¹ q = (1, 0).")
    with np.errstate(divide="ignore"):
        recip = np.where(qq != 0, 1.0 / np.where(qq != 0, qq, 1.0), np.inf)
    mistakes = [
        Mistake(
            lambda a: near(a, conj) and abs(n2 - 1.0) > ROUNDING,
            f"This is the conjugate q*: q q* = (|q|², 0) = ({n2:.6g}, 0), "
            "not (1, 0). Divide by |q|² (q⁻¹ = q* only when |q| = 1).",
        ),
        Mistake(
            lambda a: near(a, conj / np.sqrt(n2)),
            "You divided by |q|; divide by |q|² = s² + u·u (then q q⁻¹ = (|q|², 0)/|q|² = (1, 0)).",
        ),
        Mistake(
            lambda a: near(a, qq / n2),
            "The vector part must change sign: q⁻¹ = q*/|q|² with the conjugate q* = (s, −u).",
        ),
        Mistake(
            lambda a: near(a, -right),
            "You negated the scalar part instead of the vector part (you "
            "have −q⁻¹): the conjugate keeps the scalar part, q* = (s, −u).",
        ),
        Mistake(
            lambda a: bool(np.all(np.isfinite(recip))) and near(a, recip),
            "A quaternion is not inverted component by component: "
            "q⁻¹ = q*/|q|², so that q q⁻¹ = (1, 0).",
        ),
        Mistake(lambda a: _rounded(a, right), "Close: round to more digits (or use fractions)."),
    ]
    return diagnose(
        a,
        mistakes,
        f"Not yet: q times your answer is {_fmt(_mul(qq, a))}, not (1, 0). Use q⁻¹ = q*/|q|².",
    )


@checker
def check_commutator_direction(answer: Answer, q: ArrayLike, p: ArrayLike) -> CheckResult:
    r"""Check a *prediction*: which way does the vector part of :math:`qp - pq` point?

    Parameters
    ----------
    answer : three numbers (a direction; any positive multiple counts), or None
        ``[0, 0, 0]`` if you predict that qp = pq.
    q, p : rotlib.Quaternion or four numbers
        The two quaternions of the exercise.

    Returns
    -------
    CheckResult
        The answer is right if it points the same way as the vector part of qp − pq
        (:math:`2\,u\times v`). Recognises the opposite direction (pq − qp, or v × u),
        "zero" (the belief that qp = pq), and an answer along u, v or u + v (the parts
        s v + t u, which are the same in both orders and cancel).

    Raises
    ------
    TypeError, ValueError
        If q or p is not one quaternion (the answer never raises: the string ``"k"`` gets a ✘
        line asking for three numbers).

    Examples
    --------
    >>> from rotlib import exercises as ex
    >>> ex.check_commutator_direction([0, 0, 5], q=[1, 1, 0, 0], p=[1, 0, 1, 0])
    ✔ Correct: qp − pq = (0, 2 u × v) points along (0, 0, 1).
    >>> ex.check_commutator_direction([0, 0, -1], q=[1, 1, 0, 0], p=[1, 0, 1, 0]).correct
    False
    """
    qq, pp = _given(q, "q"), _given(p, "p")
    if answer is None:
        return NO_ANSWER
    a = parse_numbers(answer, "your answer", "three numbers: a direction (x, y, z)")
    if a.shape == (4,):
        return CheckResult(
            False,
            "Give only the vector part (three numbers): the scalar part "
            "of qp − pq is st − u·v − (ts − v·u) = 0 anyway.",
        )
    if a.shape != (3,):
        return CheckResult(False, f"Give a direction of three numbers; yours has shape {a.shape}.")
    u, v = qq[1:], pp[1:]
    w = 2.0 * np.cross(u, v)
    nw, na = float(np.linalg.norm(w)), float(np.linalg.norm(a))
    if nw <= ATOL:
        if na <= ATOL:
            return CheckResult(
                True,
                "Correct: here u × v = 0 (parallel vector parts), so these "
                "two quaternions commute.",
            )
        return CheckResult(
            False,
            "Here the vector parts are parallel, u × v = 0, so qp = pq "
            "and the difference is 0: answer [0, 0, 0].",
        )
    if na <= ATOL:
        return CheckResult(
            False,
            "qp − pq is not 0 here: only addition is commutative. The "
            "products differ by the cross product term, u × v against v × u.",
        )
    cos = float(a @ w) / (na * nw)
    direction = "(" + ", ".join(f"{c:.6g}" for c in w / nw) + ")"
    if cos > 1 - ATOL:
        return CheckResult(True, f"Correct: qp − pq = (0, 2 u × v) points along {direction}.")
    if cos < -1 + ATOL:
        return CheckResult(
            False,
            "Opposite: that is pq − qp, or v × u in place of u × v. In "
            "qp the cross product is u × v, the left factor's vector first.",
        )
    for vec, name in ((u, "u"), (v, "v"), (u + v, "u + v")):
        nv = float(np.linalg.norm(vec))
        if nv > ATOL and abs(float(a @ vec)) / (na * nv) > 1 - ATOL:
            return CheckResult(
                False,
                f"That is along {name}. The terms s v and t u are the same "
                "in qp and in pq and cancel; what is left is u × v − v × u, "
                "perpendicular to both u and v.",
            )
    angle = float(np.degrees(np.arccos(np.clip(cos, -1.0, 1.0))))
    return CheckResult(
        False,
        f"Not that way: your direction is {angle:.0f}° away. Which terms "
        "of qp = (st − u·v, sv + tu + u × v) change when q and p swap?",
    )
