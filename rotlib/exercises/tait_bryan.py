r"""Exercises of the Tait-Bryan notebook (03): yaw, pitch, roll and where gimbal lock moves to.

Four checkers, one per exercise. Each returns a :class:`~rotlib.exercises.CheckResult` that
says whether the answer is right and, when it is not, what went wrong (the order of the
factors, extrinsic instead of intrinsic, degrees instead of radians, an angle out of range,
which entry of the matrix differs, at which sample point):

* :func:`check_yaw_pitch_roll`: the yaw ψ, pitch θ, roll φ of a given matrix, intrinsic ZYX,
  :math:`R = R_z(\psi) R_y(\theta) R_x(\varphi)`;
* :func:`check_yaw_pitch_roll_matrix`: that product built symbolically, in the right order;
* :func:`check_lock_combination`: the one combination of α and γ a locked matrix depends on;
* :func:`check_pitch_nose_direction`: a prediction, does a positive pitch lift the nose or lower it?

The symbolic answers are compared numerically at a few seeded sample points in [-2, 2]
(the same points on every run), as :func:`rotlib.exercises.check_expression` does. An answer of
the wrong kind (a string where a SymPy matrix is expected, NaN, a number where the word 'up' or
'down' is asked for, ...) gets a ✘ line that says what is expected.
"""

from __future__ import annotations

from itertools import permutations, product

import numpy as np
from numpy.typing import ArrayLike

from .. import _validate as v
from .._conventions import AXES, parse_sequence
from ..euler import euler_to_matrix
from ..matrices import rot_axis
from ._check import (
    ATOL,
    CLOSE,
    NO_ANSWER,
    ROUNDING,
    TYPED,
    Answer,
    CheckResult,
    Mistake,
    checker,
    diagnose,
    finite_expression,
    not_an_answer,
    parse_numbers,
    real_values,
)

__all__ = [
    "check_lock_combination",
    "check_pitch_nose_direction",
    "check_yaw_pitch_roll",
    "check_yaw_pitch_roll_matrix",
]

_YPR_NAMES = ("psi", "theta", "phi")
_LETTERS = {"psi": "ψ", "theta": "θ", "phi": "φ", "alpha": "α", "gamma": "γ"}


def _sample_points(n: int, samples: int, seed: int) -> np.ndarray:
    return np.random.default_rng(seed).uniform(-2.0, 2.0, size=(samples, n))


def _worst_entry(A: np.ndarray, B: np.ndarray) -> tuple[float, tuple[int, int]]:
    d = np.abs(A - B)
    idx = np.unravel_index(int(np.argmax(d)), d.shape)
    return float(d.max()), (int(idx[0]), int(idx[1]))


# --- exercise 1: yaw, pitch, roll of a matrix ----------------------------------------------------


def _as_three_numbers(answer: Answer) -> np.ndarray:
    expected = "three angles (psi, theta, phi) in radians, e.g. a list or an array (no symbols)"
    return parse_numbers(answer, "your angles", expected, shape=(3,))


@checker
def check_yaw_pitch_roll(answer: Answer, R: ArrayLike, atol: float = TYPED) -> CheckResult:
    r"""Check yaw, pitch, roll :math:`(\psi, \theta, \varphi)` of the rotation matrix `R`.

    The answer is right when :math:`R_z(\psi) R_y(\theta) R_x(\varphi)` reproduces `R` within
    `atol` and the angles lie in the ranges :math:`\psi, \varphi \in [-\pi, \pi]`,
    :math:`\theta \in [-\pi/2, \pi/2]`. Any such triple is accepted (at the gimbal lock there
    are infinitely many).

    Parameters
    ----------
    answer : three numbers or None
        ``(psi, theta, phi)`` in radians.
    R : array_like, shape (3, 3)
        The rotation matrix of the exercise.

    Returns
    -------
    CheckResult
        When wrong, it says whether the angles are in the reversed order, belong to the
        extrinsic order :math:`R_x(\varphi) R_y(\theta) R_z(\psi)`, are in degrees, belong to
        :math:`R^T`, are right but rounded by hand ("Close: ... round to more digits"), or
        which entry of the matrix differs.

    Raises
    ------
    ValueError
        If `R` is not one rotation matrix (the answer never raises: a string, symbols, two
        numbers, ... get a ✘ line saying what is expected).

    Examples
    --------
    >>> import rotlib as rl
    >>> from rotlib import exercises as ex
    >>> R = rl.euler_to_matrix([0.3, -0.2, 1.0], "ZYX")
    >>> ex.check_yaw_pitch_roll([0.3, -0.2, 1.0], R).correct
    True
    >>> ex.check_yaw_pitch_roll([1.0, -0.2, 0.3], R).message.startswith("Not yet: these are")
    True
    """
    if answer is None:
        return NO_ANSWER
    M = v.as_matrices(R, "R")
    if M.shape != (3, 3):
        raise ValueError(f"R must be one 3x3 rotation matrix, got shape {M.shape}")
    v.check_rotation_matrices(M, "R")
    a = _as_three_numbers(answer)

    def error(angles: np.ndarray, seq: str, transpose: bool = False) -> float:
        E = euler_to_matrix(angles, seq)
        return float(np.abs((E.T if transpose else E) - M).max())

    psi, theta, phi = a
    if error(a, "ZYX") <= atol:
        tol = ATOL
        problems = []
        if not -np.pi / 2 - tol <= theta <= np.pi / 2 + tol:
            problems.append(
                f"the pitch θ = {theta:.4f} is outside [-π/2, π/2]: the same matrix also has "
                "the angles (ψ ± π, π - θ, φ ± π) (sign of π chosen so that ψ and φ stay in "
                "[-π, π]); give that triple, whose pitch is in range"
            )
        for name, val in (("yaw ψ", psi), ("roll φ", phi)):
            if not -np.pi - tol <= val <= np.pi + tol:
                problems.append(f"the {name} = {val:.4f} is outside [-π, π]: add or subtract 2π")
        if problems:
            return CheckResult(
                False, "Almost: your angles reproduce R, but " + "; ".join(problems) + "."
            )
        return CheckResult(
            True,
            "Correct: R_z(ψ) R_y(θ) R_x(φ) with your angles is R, and the "
            "angles are in range (ψ, φ in [-π, π], θ in [-π/2, π/2]).",
        )
    E = euler_to_matrix(a, "ZYX")
    worst, (r, c) = _worst_entry(E, M)
    mistakes = [
        Mistake(
            lambda a: error(a[::-1], "ZYX") <= atol,
            "Not yet: these are the right angles in the reversed order "
            "(roll φ, pitch θ, yaw ψ), i.e. the angles of the extrinsic "
            "sequence 'xyz'. Give them as (ψ, θ, φ) = (yaw, pitch, roll).",
        ),
        Mistake(
            lambda a: error(a, "zyx") <= atol,
            "Not yet: with your angles R = R_x(φ) R_y(θ) R_z(ψ), the "
            "extrinsic order 'zyx' (yaw about the fixed z first, then "
            "pitch about the fixed y, roll about the fixed x). Yaw, pitch, "
            "roll turn about the rotating axes: R = R_z(ψ) R_y(θ) R_x(φ), "
            "so ψ = atan2(R10, R00), θ = -asin(R20), φ = atan2(R21, R22).",
        ),
        Mistake(
            lambda a: error(a * np.array([1.0, -1.0, 1.0]), "ZYX") <= atol,
            "Not yet: the pitch has the wrong sign: R20 = -sin θ, so "
            "θ = -asin(R20) (or atan2(-R20, sqrt(R00² + R10²))).",
        ),
        Mistake(
            lambda a: error(np.deg2rad(a), "ZYX") <= atol,
            "Not yet: your angles look like degrees; rotlib and the "
            "course use radians (np.deg2rad converts).",
        ),
        Mistake(
            lambda a: error(a, "ZYX", transpose=True) <= atol,
            "Not yet: your angles are those of R^T = R^-1 (the inverse "
            "rotation): you read R_ij where the formula uses R_ji. "
            "ψ = atan2(R10, R00) is row 1, column 0.",
        ),
        Mistake(
            lambda a: worst <= CLOSE,
            f"Close: your angles reproduce R to within {worst:.1g}, but the checker wants "
            f"{atol:g}: round to more digits (or keep the unrounded values of the formulas).",
        ),
    ]
    return diagnose(
        a,
        mistakes,
        f"Not yet: R_z(ψ) R_y(θ) R_x(φ) with your angles differs from R by "
        f"up to {worst:.3g}, at entry ({r}, {c}) (you get {E[r, c]:.4f}, R "
        f"has {M[r, c]:.4f}). Read the angles off the matrix: "
        "ψ = atan2(R10, R00), θ = -asin(R20), φ = atan2(R21, R22).",
    )


# --- symbolic answers: shared helpers -------------------------------------------------------------


def _sympy():
    import sympy as sp

    return sp


def _lambdify_by_name(answer, names: tuple[str, ...], what: str):
    """A numpy function of the symbols called `names` (matched by name, any assumptions), or a
    CheckResult if the answer uses other symbols."""
    sp = _sympy()
    canonical = sp.symbols(" ".join(names), real=True)
    by_name = dict(zip(names, canonical, strict=True))
    extra = sorted(s.name for s in answer.free_symbols if getattr(s, "name", None) not in by_name)
    if extra:
        allowed = ", ".join(names)
        return CheckResult(
            False,
            f"{what} uses the symbol(s) {', '.join(extra)}; use only "
            f"{allowed} (made with sympy.symbols('{' '.join(names)}')).",
        )
    expr = answer.xreplace({s: by_name[s.name] for s in answer.free_symbols})
    payload = expr.tolist() if isinstance(expr, sp.MatrixBase) else expr
    return sp.lambdify(canonical, payload, "numpy")


# --- exercise 2: the yaw-pitch-roll matrix, symbolically -----------------------------------------


def _product_name(order: tuple[int, ...], signs: tuple[int, ...]) -> str:
    letters = ("z", "y", "x")
    angles = ("ψ", "θ", "φ")
    parts = []
    for n in order:
        sign = "" if signs[n] > 0 else "-"
        parts.append(f"R_{letters[n]}({sign}{angles[n]})")
    return " ".join(parts)


@checker
def check_yaw_pitch_roll_matrix(answer: Answer, samples: int = 5, seed: int = 0) -> CheckResult:
    r"""Check a SymPy matrix for yaw ψ, pitch θ, roll φ: :math:`R_z(\psi) R_y(\theta) R_x(\varphi)`.

    The answer must be a 3x3 SymPy matrix in the symbols named ``psi``, ``theta``, ``phi``
    (matched by name, whatever their assumptions). It is compared with the right product at
    `samples` seeded points; when it differs, the checker tries the other five orders of the
    three factors and the sign of each angle, and says which product the student built.

    An answer that is not a SymPy matrix (a numpy array, a list, a string, ...) gets a ✘ line
    saying what is expected.

    Examples
    --------
    >>> import sympy as sp
    >>> from rotlib import sym, exercises as ex
    >>> psi, theta, phi = sp.symbols("psi theta phi")
    >>> ex.check_yaw_pitch_roll_matrix(sym.rot_z(psi) * sym.rot_y(theta) * sym.rot_x(phi)).correct
    True
    >>> r = ex.check_yaw_pitch_roll_matrix(sym.rot_x(phi) * sym.rot_y(theta) * sym.rot_z(psi))
    >>> "extrinsic" in r.message
    True
    """
    if answer is None:
        return NO_ANSWER
    sp = _sympy()
    expected = (
        "a SymPy 3x3 Matrix in the symbols psi, theta, phi (e.g. a product of sym.rot_z(psi), "
        "sym.rot_y(theta), sym.rot_x(phi))"
    )
    if not isinstance(answer, sp.MatrixBase):
        raise not_an_answer(expected, answer)
    if answer.shape != (3, 3):
        return CheckResult(
            False, f"Your matrix has shape {answer.shape}; a rotation matrix is 3x3."
        )
    finite_expression(answer, "your matrix", expected)
    f = _lambdify_by_name(answer, _YPR_NAMES, "Your matrix")
    if isinstance(f, CheckResult):
        return f
    points = _sample_points(3, samples, seed)
    try:
        with np.errstate(all="ignore"):
            values = [real_values(f(*p)) for p in points]
    except (TypeError, ValueError, ZeroDivisionError, OverflowError):
        return CheckResult(
            False,
            "Your matrix could not be evaluated to numbers; build it from "
            "sym.rot_z, sym.rot_y, sym.rot_x and the three symbols.",
        )
    axis_of = (2, 1, 0)  # psi about z, theta about y, phi about x

    def candidate(order, signs, p):
        M = np.eye(3)
        for n in order:
            M = M @ rot_axis(axis_of[n], signs[n] * p[n])
        return M

    def matches(order, signs) -> bool:
        return all(
            np.allclose(val, candidate(order, signs, p), atol=ATOL, rtol=0)
            for val, p in zip(values, points, strict=True)
        )

    right = ((0, 1, 2), (1, 1, 1))
    if matches(*right):
        return CheckResult(
            True,
            "Correct: your matrix is R_z(ψ) R_y(θ) R_x(φ): yaw about z, "
            "then pitch about the new y, then roll about the newest x.",
        )
    for order, signs in product(permutations(range(3)), product((1, -1), repeat=3)):
        if (order, signs) == right or not matches(order, signs):
            continue
        built = _product_name(order, signs)
        if order == (2, 1, 0) and signs == (1, 1, 1):
            why = (
                "that is the extrinsic order 'zyx': ψ about the fixed z first, then θ about "
                "the fixed y, then φ about the fixed x, another rotation. Yaw, pitch, roll "
                "turn about the rotating axes, so the first rotation stands leftmost: "
                "R = R_z(ψ) R_y(θ) R_x(φ)."
            )
        elif order == (2, 1, 0) and signs == (-1, -1, -1):
            why = (
                "that is R^T = R^-1, the inverse rotation (the passive, world-to-body "
                "matrix); the course uses active rotations, R = R_z(ψ) R_y(θ) R_x(φ)."
            )
        elif signs == (1, 1, 1):
            why = (
                "the factors are in the wrong order. For rotations about the rotating axes "
                "the first rotation stands leftmost: R = R_z(ψ) R_y(θ) R_x(φ)."
            )
        elif order == (0, 1, 2):
            bad = [("R_z(ψ)", "R_y(θ)", "R_x(φ)")[n] for n in range(3) if signs[n] < 0]
            why = (
                f"the order is right but {', '.join(bad)} turn(s) the wrong way: the minus "
                "sign belongs above the diagonal for R_x and R_z, below it for R_y "
                "(R_y(θ) has +sin θ in row 0, column 2)."
            )
        else:
            why = "both the order and some signs differ from R = R_z(ψ) R_y(θ) R_x(φ)."
        return CheckResult(False, f"Not yet: your matrix equals {built}: {why}")
    p, val = points[0], values[0]
    expected = candidate(*right, p)
    worst, (r, c) = _worst_entry(val, expected)
    at = ", ".join(f"{_LETTERS[n]} = {x:.3f}" for n, x in zip(_YPR_NAMES, p, strict=True))
    return CheckResult(
        False,
        f"Not yet: at {at} your matrix differs from R_z(ψ) R_y(θ) R_x(φ) "
        f"by up to {worst:.3g}, at entry ({r}, {c}).",
    )


# --- exercise 3: what a locked matrix depends on -------------------------------------------------


def _half_pi_sign(beta: float) -> int:
    b = float(beta)
    for sgn in (1, -1):
        if abs(b - sgn * np.pi / 2) < ROUNDING:
            return sgn
    raise ValueError(f"beta must be pi/2 or -pi/2 (a Tait-Bryan lock), got {beta!r}")


@checker
def check_lock_combination(
    answer: Answer, seq: str = "XYZ", beta: float = np.pi / 2, samples: int = 5, seed: int = 0
) -> CheckResult:
    r"""Check c(α, γ) with :math:`R_i(\alpha) R_j(\beta) R_k(\gamma) = R_i(c) R_j(\beta)` at a lock.

    At the Tait-Bryan gimbal lock β = ±π/2 of an intrinsic sequence ``seq`` = *ijk*, the
    matrix depends on α and γ only through one combination c, α + γ or α - γ depending on the
    sequence and on the sign of β. The answer is a SymPy expression in the symbols named
    ``alpha`` and ``gamma``; it is right when :math:`R_i(c) R_j(\beta)` equals the locked
    matrix at `samples` seeded points (so c is right up to multiples of 2π).

    Raises
    ------
    ValueError
        If `seq` is not an intrinsic Tait-Bryan sequence or `beta` is not ±π/2 (the answer never
        raises: a string, a matrix, a list get a ✘ line asking for an expression).

    Examples
    --------
    >>> import sympy as sp
    >>> from rotlib import exercises as ex
    >>> alpha, gamma = sp.symbols("alpha gamma")
    >>> ex.check_lock_combination(alpha - gamma, seq="ZYX").correct
    True
    >>> ex.check_lock_combination(alpha + gamma, seq="ZYX").correct
    False
    """
    if answer is None:
        return NO_ANSWER
    sq = parse_sequence(seq)
    if sq.proper or not sq.intrinsic:
        raise ValueError(f"seq must be an intrinsic Tait-Bryan sequence such as 'XYZ', got {seq!r}")
    sgn = _half_pi_sign(beta)
    sp = _sympy()
    expected = (
        "one SymPy expression in the symbols alpha and gamma (made with "
        "sympy.symbols('alpha gamma'))"
    )
    if isinstance(answer, (str, bytes, bool)) or isinstance(answer, sp.MatrixBase):
        raise not_an_answer(expected, answer)
    try:
        expr = sp.sympify(answer, strict=True)
    except (sp.SympifyError, TypeError):
        raise not_an_answer(expected, answer) from None
    if not isinstance(expr, sp.Expr):
        raise not_an_answer(expected, answer)
    finite_expression(expr, "your combination", expected)
    f = _lambdify_by_name(expr, ("alpha", "gamma"), "Your combination")
    if isinstance(f, CheckResult):
        return f
    i, j, _ = sq.axes
    b = sgn * np.pi / 2
    points = _sample_points(2, samples, seed)
    try:
        with np.errstate(all="ignore"):
            cs = [float(real_values(f(*p))) for p in points]
    except (TypeError, ValueError, ZeroDivisionError, OverflowError):
        return CheckResult(False, "Your combination could not be evaluated to a real number.")
    li, lj = AXES[i], AXES[j]
    beta_txt = "π/2" if sgn > 0 else "-π/2"

    def fits(c_values, beta_value) -> bool:
        return all(
            np.allclose(
                rot_axis(i, c) @ rot_axis(j, beta_value),
                euler_to_matrix([p[0], beta_value, p[1]], seq),
                atol=ATOL,
                rtol=0,
            )
            for c, p in zip(c_values, points, strict=True)
        )

    if fits(cs, b):
        return CheckResult(
            True,
            f"Correct: at β = {beta_txt}, R_{li}(α) R_{lj}(β) "
            f"R_{AXES[sq.axes[2]]}(γ) = R_{li}(c) R_{lj}(β) with your c: "
            "only this combination of α and γ is determined.",
        )
    if fits(cs, -b):
        other = "-π/2" if sgn > 0 else "π/2"
        lk = AXES[sq.axes[2]]
        return CheckResult(
            False,
            f"Not yet: your c is the combination of the other lock, "
            f"β = {other}, where γ enters with the other sign. Where does "
            f"R_{lj}({beta_txt}) put the third axis e_{lk}: along "
            f"+{li} or -{li}?",
        )
    if fits([-c for c in cs], b):
        return CheckResult(
            False,
            f"Not yet: your c has the wrong sign overall: R_{li}(-c) "
            f"R_{lj}({beta_txt}) is the locked matrix. Mind the sense of "
            "each rotation (right-hand rule).",
        )
    p = points[0]
    return CheckResult(
        False,
        f"Not yet: at α = {p[0]:.3f}, γ = {p[1]:.3f}, R_{li}(c) "
        f"R_{lj}({beta_txt}) with your c is not the locked matrix. Move "
        f"the last factor past R_{lj}({beta_txt}): about which world axis "
        "does the third rotation turn?",
    )


# --- exercise 0: a prediction, which way does the nose go? ---------------------------------------

_DIRECTIONS = ("up", "down")


@checker
def check_pitch_nose_direction(answer: Answer, pitch: float = 0.3) -> CheckResult:
    r"""Check a prediction: does the pitch θ = `pitch` lift the nose of the aircraft or lower it?

    The aircraft has the body axes of notebook 03 (x the nose, y the left wing, z up) and starts
    level; the pitch turns it by θ about its wing axis y (no yaw, no roll). The nose goes to
    :math:`R_y(\theta) e_x = (\cos\theta, 0, -\sin\theta)`, so it goes **down** for θ > 0.

    Parameters
    ----------
    answer : str or None
        ``"up"`` or ``"down"`` (case and surrounding spaces do not matter).
    pitch : float
        θ in radians, not 0 and with :math:`|\theta| < \pi/2`.

    Returns
    -------
    CheckResult
        When wrong, it explains with the right-hand rule and the nose's height
        :math:`-\sin\theta`; "left" or "right" is told that a pitch moves the nose in the
        vertical plane.

    Raises
    ------
    ValueError
        If `pitch` is 0 or not in (-π/2, π/2). (An answer that is not a string, a number such as
        -1 included, gets a ✘ line: the answer is a word.)

    Examples
    --------
    >>> from rotlib import exercises as ex
    >>> ex.check_pitch_nose_direction("down").correct
    True
    >>> ex.check_pitch_nose_direction("up", pitch=-0.3).correct
    True
    """
    if answer is None:
        return NO_ANSWER
    theta = float(pitch)
    if not (0.0 < abs(theta) < np.pi / 2):
        raise ValueError(f"pitch must be a non-zero angle in (-π/2, π/2) radians, got {pitch!r}")
    if not isinstance(answer, str):
        raise not_an_answer("the word 'up' or 'down', in quotes (a string)", answer)
    word = answer.strip().lower()
    height = float(rot_axis(1, theta)[2, 0])  # z component of R_y(θ) e_x
    right = "up" if height > 0 else "down"
    how = (
        f"R_y(θ) e_x = (cos θ, 0, -sin θ), so the nose's height is -sin θ = {height:+.3f} "
        f"for θ = {theta:+.2f}"
    )
    if word == right:
        return CheckResult(
            True,
            f"Correct: the nose goes {right}: {how}. (With the aerospace "
            "axes, y to the right wing and z down, the same formula makes a "
            "positive pitch lift the nose.)",
        )
    if word in _DIRECTIONS:
        return CheckResult(
            False,
            f"Not yet: the nose goes {right}, not {word}. Right-hand rule "
            "about y: with the thumb along y (the left wing) the fingers "
            "curl from z to x and on from x to -z; " + how + ".",
        )
    if word in ("left", "right"):
        return CheckResult(
            False,
            "Not yet: a pitch turns about the wing axis y, so the nose "
            "moves in the vertical plane through x and z: answer 'up' or "
            "'down' (turning left or right is the yaw).",
        )
    return CheckResult(False, f"Answer with one word, 'up' or 'down'; got {answer!r}.")
