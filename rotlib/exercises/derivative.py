r"""Exercises of notebook 08 (the quaternion derivative): a checker per exercise.

* :func:`check_q_dot_at_start`: compute :math:`\dot q = \frac12\,\omega\,q` for a given
  orientation and a world-frame angular velocity;
* :func:`check_spin_prediction`: predict where a body axis points after spinning for a while
  (ω given in body coordinates);
* :func:`check_unit_keeping_integrators`: which integrators keep :math:`|q| = 1`?

Each returns a :class:`~rotlib.exercises._check.CheckResult` that says what is wrong.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from ..quaternion import Quaternion
from ._check import (
    CLOSE,
    NO_ANSWER,
    ROUNDING,
    TYPED,
    Answer,
    CheckResult,
    Mistake,
    as_numbers,
    checker,
    describe,
    diagnose,
    near,
    not_an_answer,
    parse_numbers,
)

__all__ = [
    "INTEGRATOR_CHOICES",
    "check_q_dot_at_start",
    "check_spin_prediction",
    "check_unit_keeping_integrators",
]


def _quaternion_answer(answer: Answer) -> np.ndarray:
    """A quaternion answer (a rotlib.Quaternion or four numbers) as an array (4,)."""
    return parse_numbers(answer, "your q̇", "a rotlib.Quaternion or four numbers (s, x, y, z)")


def _product(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    return (Quaternion.from_array(p) * Quaternion.from_array(q)).array


@checker
def check_q_dot_at_start(answer: Answer, q0: ArrayLike, omega: ArrayLike) -> CheckResult:
    r"""Check :math:`\dot q(0) = \frac12\,(0, \omega)\,q_0` (ω in world coordinates).

    Parameters
    ----------
    answer : rotlib.Quaternion, four numbers (s, x, y, z), or None
    q0 : array_like, shape (4,)
        The orientation at t = 0 (a unit quaternion, scalar first).
    omega : array_like, shape (3,)
        The angular velocity in world coordinates, rad/s.

    Returns
    -------
    CheckResult
        Recognises a missing ½, the body-frame order :math:`\frac12 q_0\omega`, the sign of
        :math:`-q_0`, and a derivative that is not tangent to the unit sphere.

    Examples
    --------
    >>> from rotlib import exercises as ex
    >>> ex.check_q_dot_at_start([0, 0, 0, 1], q0=[1, 0, 0, 0], omega=[0, 0, 2])
    ✔ Correct: q̇(0) = ½ (0, ω) q0.
    >>> ex.check_q_dot_at_start([0, 0, 0, 2], q0=[1, 0, 0, 0], omega=[0, 0, 2])
    ✘ Twice the right value: the derivative is ½ ω q, with the ½ of the half angle θ/2 = |ω|t/2.
    """
    q = as_numbers(q0, "q0").reshape(-1)
    w = as_numbers(omega, "omega").reshape(-1)
    if q.shape != (4,) or w.shape != (3,):
        raise ValueError("q0 must be four numbers and omega three")
    if answer is None:
        return NO_ANSWER
    a = _quaternion_answer(answer)
    if a.shape != (4,):
        return CheckResult(
            False, f"q̇ is a quaternion, four numbers (s, x, y, z); yours has shape {a.shape}."
        )
    wq = np.concatenate([[0.0], w])
    right = 0.5 * _product(wq, q)
    body = 0.5 * _product(q, wq)
    if near(a, right):
        return CheckResult(True, "Correct: q̇(0) = ½ (0, ω) q0.")
    mistakes = [
        Mistake(
            lambda a: near(a, 2 * right),
            "Twice the right value: the derivative is ½ ω q, with the ½ "
            "of the half angle θ/2 = |ω|t/2.",
        ),
        Mistake(
            lambda a: near(a, body),
            "This is ½ q0 ω, the product in the other order: that is the "
            "derivative when ω is given in body coordinates. Here ω is in world "
            "coordinates, so ω multiplies from the left: ½ ω q0.",
        ),
        Mistake(
            lambda a: near(a, 2 * body),
            "Two slips: the order (q0 ω is the body-frame form; here ω q0) and the factor ½.",
        ),
        Mistake(
            lambda a: near(a, -right),
            "The sign is flipped: this is the derivative for −q0 (or for "
            "−ω). q0 and −q0 are one rotation, but the exercise fixes q0.",
        ),
        Mistake(
            lambda a: near(a, 0.5 * wq),
            "This is ½ (0, ω) alone, the derivative at the identity. Multiply by q0: ½ ω q0.",
        ),
    ]
    msg = f"Not yet: your q̇ differs from the expected one by up to {np.abs(a - right).max():.3g}."
    if abs(float(a @ q)) > TYPED:
        msg += (
            f" Also q0·q̇ = {float(a @ q):.3g} should be 0: for a unit quaternion "
            "d|q|²/dt = 2 q·q̇ = 0."
        )
    msg += " Hint: (0, ω)(s, u) = (−ω·u, sω + ω × u)."
    return diagnose(a, mistakes, msg)


def _unit_vector_answer(answer: Answer) -> np.ndarray | CheckResult:
    a = parse_numbers(answer, "your direction", "three numbers (a direction, e.g. [0, 1, 0])")
    if a.shape != (3,):
        return CheckResult(False, f"A direction is three numbers; yours has shape {a.shape}.")
    n = float(np.linalg.norm(a))
    if n < ROUNDING:
        return CheckResult(False, "The zero vector points nowhere: give a direction.")
    return a / n


def _angle(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.arccos(np.clip(a @ b, -1.0, 1.0)))


@checker
def check_spin_prediction(
    answer: Answer, q0: ArrayLike, omega_body: ArrayLike, t: float, axis: int = 0
) -> CheckResult:
    r"""Check a predicted direction of a body axis after spinning at ω (body coordinates).

    The body starts at orientation `q0` and turns at the constant angular velocity
    `omega_body`, given in its own coordinates: :math:`q(t) = q_0\,\exp(\frac t2(0,\omega))`.
    The answer is the direction of body axis number `axis` (0 = x) in world coordinates at
    time `t`; any positive multiple of it counts.

    Parameters
    ----------
    answer : three numbers or None
    q0 : array_like, shape (4,)
    omega_body : array_like, shape (3,)
        rad/s, in body coordinates.
    t : float
        Seconds.
    axis : {0, 1, 2}

    Returns
    -------
    CheckResult
        Recognises: ω read in world coordinates, the half angle |ω|t/2 used as the angle of the
        turn, the wrong sense (−θ), the doubled angle, and the unmoved axis.

    Examples
    --------
    >>> from rotlib import exercises as ex
    >>> ex.check_spin_prediction([0, 1, 0], q0=[1, 0, 0, 0], omega_body=[0, 0, 1], t=1.5707963)
    ✔ Correct: the x axis of the body points along (0, 1, 0).
    """
    q = Quaternion.from_array(as_numbers(q0, "q0").reshape(4))
    w = as_numbers(omega_body, "omega_body").reshape(3)
    if isinstance(t, bool) or not isinstance(t, (int, float, np.floating, np.integer)):
        raise TypeError(f"t must be a number of seconds, got {type(t).__name__}")
    if axis not in (0, 1, 2):
        raise ValueError(f"axis must be 0, 1 or 2, got {axis!r}")
    if answer is None:
        return NO_ANSWER
    a = _unit_vector_answer(answer)
    if isinstance(a, CheckResult):
        return a
    e = np.eye(3)[axis]
    name = "xyz"[axis]
    rate = float(np.linalg.norm(w))
    w_hat = w / rate

    def body_turn(angle):  # q0 then a turn about the body axis w_hat: q0 exp(angle/2 w_hat)
        return (q * Quaternion.from_axis_angle(w_hat, angle)).rotate(e)

    def world_turn(angle):  # the turn about the world axis w_hat, after q0
        return (Quaternion.from_axis_angle(w_hat, angle) * q).rotate(e)

    theta = rate * float(t)
    right = body_turn(theta)
    if _angle(a, right) <= TYPED:
        d = ", ".join(f"{c:.4g}" for c in np.round(right, 4) + 0.0)
        return CheckResult(True, f"Correct: the {name} axis of the body points along ({d}).")
    if _angle(a, right) <= CLOSE:
        return CheckResult(
            False,
            "Close, but not exact: compute with more digits (the angle "
            f"between yours and the right direction is {_angle(a, right):.2g} rad).",
        )
    slips = [
        (
            world_turn(theta),
            "You turned about the world axis along ω. Here ω is given in body "
            "coordinates: the body turns about its own axis, which is q0 ω q0* in the world.",
        ),
        (
            body_turn(-theta),
            "The sense of the turn is reversed: a positive rate turns by the "
            "right-hand rule about ω (thumb along ω).",
        ),
        (
            body_turn(theta / 2),
            "You turned by half the angle: q = (cos θ/2, sin θ/2 a) turns by "
            "θ, so the angle is |ω|t, not |ω|t/2.",
        ),
        (
            body_turn(2 * theta),
            "You turned by twice the angle: after t seconds the body has turned by |ω|t.",
        ),
        (
            world_turn(-theta),
            "Two slips: ω is in body coordinates, and the turn goes by the "
            "right-hand rule about it.",
        ),
        (
            q.rotate(e),
            f"This is where the {name} axis starts, at t = 0: it moves, because ω is not along it.",
        ),
    ]
    mistakes = [
        Mistake(lambda a, w=wrong: _angle(a, w) <= TYPED and _angle(w, right) > TYPED, msg)
        for wrong, msg in slips
    ]
    return diagnose(
        a,
        mistakes,
        f"Not yet: your direction is {_angle(a, right):.3g} rad away from "
        f"the right one. Find first the body's spin axis in the world, "
        f"q0 ω̂ q0*, then turn the {name} axis about it by |ω|t.",
    )


INTEGRATOR_CHOICES = {
    "A": "explicit Euler, q ← q + h ½ ω q",
    "B": "explicit Euler, renormalised after every step",
    "C": "classical Runge-Kutta (RK4), not renormalised",
    "D": "the exponential map, q ← exp(h/2 (0, ω)) q",
}
"""The choices of :func:`check_unit_keeping_integrators`."""

_WHY = {
    "A": "plain Euler grows |q| every step, by the factor √(1 + h²|ω|²/4)",
    "B": "renormalising sets |q| = 1 after every step, by construction",
    "C": "RK4 drifts too, much more slowly (its |q| error is of order h⁴ per unit time), "
    "but it does not keep |q| = 1",
    "D": "each step multiplies by a unit quaternion, and |pq| = |p||q|",
}


@checker
def check_unit_keeping_integrators(answer: Answer) -> CheckResult:
    r"""Which integrators keep :math:`|q| = 1` exactly (up to rounding)? Letters A-D.

    Parameters
    ----------
    answer : set, list or tuple of letters from :data:`INTEGRATOR_CHOICES`, or None

    Returns
    -------
    CheckResult
        Says, for each wrongly chosen or wrongly left-out letter, why.

    Examples
    --------
    >>> from rotlib import exercises as ex
    >>> ex.check_unit_keeping_integrators({"B", "D"})
    ✔ Correct: B (renormalised by construction) and D (every step is a unit quaternion, and
    |pq| = |p||q|).
    """
    if answer is None:
        return NO_ANSWER
    expected = "a set of letters 'A'-'D', e.g. {'A', 'C'}"
    if isinstance(answer, (str, bytes)) or not isinstance(answer, (set, frozenset, list, tuple)):
        raise not_an_answer(expected, answer)
    letters = set()
    for x in answer:
        if not isinstance(x, str):
            raise not_an_answer(expected, answer, f"{describe(answer)}, one of them {describe(x)}")
        letters.add(x.strip().upper())
    unknown = sorted(letters - set(INTEGRATOR_CHOICES))
    if unknown:
        return CheckResult(False, f"Choose among A, B, C, D; {', '.join(unknown)} is not a choice.")
    right = {"B", "D"}
    if letters == right:
        return CheckResult(
            True,
            "Correct: B (renormalised by construction) and D (every step "
            "is a unit quaternion, and |pq| = |p||q|).",
        )
    parts = [f"{x} does not: {_WHY[x]}" for x in sorted(letters - right)]
    parts += [f"{x} is missing: {_WHY[x]}" for x in sorted(right - letters)]
    return CheckResult(False, "Not yet. " + "; ".join(parts) + ".")
