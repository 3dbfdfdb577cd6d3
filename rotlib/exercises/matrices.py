r"""Exercises of the rotation-matrix notebook (01): a checker per exercise.

* :func:`check_x_to_y_y_to_z`: the rotation matrix that turns x into y and y into z. Says which
  column is wrong and notices the transpose (axes written as rows, the slide's erratum) and a
  left-handed third column (a reflection).
* :func:`check_world_x_then_world_z`: "first about world x by 90°, then about world z by 90°".
  Notices the swapped order, a missing factor and angles given in degrees.
* :func:`check_which_are_rotations`: which of three matrices are rotations; explains each
  wrong verdict (det = -1 is a reflection, columns not of unit length, ...).
* :func:`check_ry_quarter_turn_of_z`: a prediction, where a quarter turn about y sends z; notices
  the sign error of R_y (the classic one), a turn that keeps z, a half turn, a vector that left
  the zx plane or changed its length, and a hand-rounded answer.

Answers may be numpy arrays, nested lists or SymPy matrices of numbers; any other answer (a
string, a wrong shape, NaN, ...) gets a ✘ line that says what is expected.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ..matrices import is_rotation_matrix, rot_x, rot_y, rot_z
from ._check import (
    CLOSE,
    NO_ANSWER,
    TYPED,
    Answer,
    CheckResult,
    Mistake,
    checker,
    describe,
    diagnose,
    near,
    not_an_answer,
    parse_numbers,
)

__all__ = [
    "MATRICES_TO_CLASSIFY",
    "check_ry_quarter_turn_of_z",
    "check_which_are_rotations",
    "check_world_x_then_world_z",
    "check_x_to_y_y_to_z",
]

_AXIS_NAMES = ("x", "y", "z")


def _vec(a: np.ndarray) -> str:
    return "(" + ", ".join(f"{x:.3g}" for x in (a + 0.0)) + ")"  # + 0.0 turns -0 into 0


def _as_matrix(answer: Answer, what: str) -> np.ndarray:
    """`answer` as a 3x3 float array (AnswerError for anything else)."""
    expected = "a 3x3 matrix of numbers (numpy array, nested list or SymPy Matrix)"
    return parse_numbers(answer, what, expected, shape=(3, 3))


# --- exercise 1 -----------------------------------------------------------------------------------

_CYCLIC = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
"""R e1 = e2, R e2 = e3, hence R e3 = e2 x e3 = e1."""


@checker
def check_x_to_y_y_to_z(answer: Answer) -> CheckResult:
    r"""Exercise 1: the rotation matrix R with :math:`R e_1 = e_2` and :math:`R e_2 = e_3`.

    The columns of R are the images of x, y, z, so the first two columns are e2 and e3; the
    third is forced by right-handedness: :math:`R e_3 = R e_1 \times R e_2 = e_2 \times e_3 =
    e_1`.

    Parameters
    ----------
    answer : array_like, shape (3, 3), SymPy Matrix, or None

    Returns
    -------
    CheckResult
        Which columns are wrong and what they should be; whether the answer is the transpose
        (the axes written as rows) or has a left-handed third column.

    Examples
    --------
    >>> from rotlib import exercises as ex
    >>> bool(ex.check_x_to_y_y_to_z([[0, 0, 1], [1, 0, 0], [0, 1, 0]]))
    True
    """
    if answer is None:
        return NO_ANSWER
    a = _as_matrix(answer, "your matrix")
    R = _CYCLIC
    if near(a, R):
        return CheckResult(
            True,
            "Correct: the columns are R e1 = y, R e2 = z and R e3 = x "
            "(= y × z, so the frame is right-handed).",
        )
    if near(a, R.T):
        return CheckResult(
            False,
            "Not yet: this is the transpose R^T: you wrote the images of "
            "x, y, z as rows. With v_world = R v_body they are the columns; "
            "R^T turns y back into x.",
        )
    wrong = [c for c in range(3) if not near(a[:, c], R[:, c])]
    if wrong == [2] and near(a[:, 2], -R[:, 2]):
        return CheckResult(
            False,
            "Not yet: columns 1 and 2 are right, but column 3 is -x: the "
            "frame (y, z, -x) is left-handed, det = -1, a reflection. The "
            "third column must be (column 1) × (column 2) = y × z = x.",
        )
    parts = []
    for c in wrong:
        role = f"the image of {_AXIS_NAMES[c]}"
        hint = {
            0: " (x must go to y)",
            1: " (y must go to z)",
            2: " (right-handed: column 1 × column 2)",
        }[c]
        parts.append(
            f"column {c + 1} ({role}) should be {_vec(R[:, c])}{hint}, you have {_vec(a[:, c])}"
        )
    return CheckResult(False, "Not yet: " + "; ".join(parts) + ".")


# --- exercise 2 -----------------------------------------------------------------------------------


@checker
def check_world_x_then_world_z(answer: Answer) -> CheckResult:
    r"""Exercise 2: first 90° about the world x axis, then 90° about the world z axis.

    The rotation applied first stands on the right (it meets the vector first):
    :math:`R = R_z(90°)\,R_x(90°)`.

    Parameters
    ----------
    answer : array_like, shape (3, 3), SymPy Matrix, or None

    Returns
    -------
    CheckResult
        Explains a swapped order, a single factor, the inverse, or angles given in degrees.

    Examples
    --------
    >>> import numpy as np, rotlib as rl
    >>> from rotlib import exercises as ex
    >>> bool(ex.check_world_x_then_world_z(rl.rot_z(np.pi / 2) @ rl.rot_x(np.pi / 2)))
    True
    """
    if answer is None:
        return NO_ANSWER
    a = _as_matrix(answer, "your matrix")
    q = np.pi / 2
    right = rot_z(q) @ rot_x(q)
    if near(a, right):
        return CheckResult(
            True,
            "Correct: R = R_z(90°) R_x(90°); the first rotation, R_x, stands "
            "on the right, next to the vector.",
        )
    if near(a, rot_x(q) @ rot_z(q)):
        return CheckResult(
            False,
            "Not yet: this is R_x(90°) R_z(90°), the other order. In "
            "R_x R_z v the vector meets R_z first, so it turns about z "
            "first. (Read with body axes, R_x R_z is 'first x, then z about "
            "the turned frame's z', not the world's.) Swap the factors.",
        )
    if near(a, right.T):
        return CheckResult(
            False,
            "Not yet: this is the inverse (transpose) of the rotation asked "
            "for: it undoes 'x then z'. Use +90° and the right order.",
        )
    for name, M in (("R_x(90°) alone", rot_x(q)), ("R_z(90°) alone", rot_z(q))):
        if near(a, M):
            return CheckResult(
                False, f"Not yet: this is {name}; the answer is a product of two rotations."
            )
    if near(a, rot_z(90.0) @ rot_x(90.0)) or near(a, rot_x(90.0) @ rot_z(90.0)):
        return CheckResult(
            False,
            "Not yet: the angles look like 90 radians, not 90 degrees: "
            "rotlib takes radians, use np.pi / 2.",
        )
    if not is_rotation_matrix(a):  # the library's one rotation test
        return CheckResult(
            False,
            "Not yet: this is not even a rotation matrix (R^T R ≠ I or "
            "det R ≠ 1); build it as a product of rl.rot_x / rl.rot_z.",
        )
    diff = np.abs(a - right)
    r, c = np.unravel_index(int(np.argmax(diff)), diff.shape)
    return CheckResult(
        False,
        f"Not yet: a rotation, but not this one: entry ({r}, {c}) is "
        f"{a[r, c] + 0.0:.3g}, expected {right[r, c] + 0.0:.3g}. Where "
        "should x, y, z end up? Those are the columns.",
    )


# --- exercise 3 -----------------------------------------------------------------------------------

MATRICES_TO_CLASSIFY = (
    np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]]),
    rot_y(np.pi / 3) @ rot_x(np.pi / 4),
    np.array([[0.8, -0.6, 0.0], [0.6, 0.8, 0.0], [0.0, 0.0, 2.0]]),
)
"""The three matrices of exercise 3: a reflection (det = -1), a rotation, a stretch along z."""

_WHY = (
    "its columns are orthonormal, but det = -1: the frame (y, -x, -z) is left-handed, so this is "
    "a reflection (rotation by 90° about z, then a mirror z -> -z), not a rotation",
    "it is R_y(60°) R_x(45°), a product of rotations: R^T R = I and det = +1",
    "its third column (0, 0, 2) has length 2: R^T R ≠ I, it stretches z (det = 2)",
)
_TRUTH = (False, True, False)


@checker
def check_which_are_rotations(answer: Answer) -> CheckResult:
    r"""Exercise 3: which of :data:`MATRICES_TO_CLASSIFY` are rotation matrices?

    A rotation matrix has :math:`R^T R = I` *and* :math:`\det R = +1`.

    Parameters
    ----------
    answer : sequence of three bool, or None
        ``answer[n]`` is True when ``MATRICES_TO_CLASSIFY[n]`` is a rotation.

    Returns
    -------
    CheckResult
        For each wrong verdict, the reason.

    Examples
    --------
    >>> from rotlib import exercises as ex
    >>> bool(ex.check_which_are_rotations([False, True, False]))
    True
    """
    if answer is None:
        return NO_ANSWER
    expected = "a list of three truth values, one per matrix, e.g. [True, False, True]"
    if isinstance(answer, (str, bytes, dict, set)) or not isinstance(answer, Sequence | np.ndarray):
        raise not_an_answer(expected, answer)
    items = list(answer)
    for n, x in enumerate(items):
        if not isinstance(x, (bool, np.bool_)):
            raise not_an_answer(
                expected, answer, f"{describe(answer)} whose entry [{n}] is {describe(x)}"
            )
    if len(items) != 3:
        return CheckResult(
            False, f"Not yet: give one verdict per matrix, three in all (you gave {len(items)})."
        )
    wrong = [n for n in range(3) if bool(items[n]) != _TRUTH[n]]
    if not wrong:
        return CheckResult(
            True,
            "Correct: only M[1] is a rotation. M[0] is a reflection "
            "(det = -1), M[2] a stretch (R^T R ≠ I).",
        )
    parts = []
    for n in wrong:
        verdict = "is" if _TRUTH[n] else "is not"
        parts.append(f"M[{n}] {verdict} a rotation: {_WHY[n]}")
    return CheckResult(False, "Not yet: " + "; ".join(parts) + ".")


# --- exercise 4 (a prediction) --------------------------------------------------------------------


@checker
def check_ry_quarter_turn_of_z(answer: Answer) -> CheckResult:
    r"""Prediction: where does :math:`R_y(+90°)` send :math:`z = e_3`?

    By the right-hand rule about y (the cycle x → y → z → x), a positive turn about y carries
    z towards x: :math:`R_y(90°)\,e_3 = e_1`. The sign of the sine entries of :math:`R_y` looks
    "reversed" next to :math:`R_x` and :math:`R_z`; that is where the usual mistake comes from.

    Parameters
    ----------
    answer : array_like, shape (3,), SymPy Matrix of numbers, or None
        The image of z, in world coordinates.

    Returns
    -------
    CheckResult
        Diagnoses -x (the sign error, i.e. R_y(-90°)), z itself (no turn), -z (a half turn),
        an answer with a y component (a turn about y keeps it), a vector of another length
        (a rotation keeps lengths) and an answer close to x but rounded.

    Examples
    --------
    >>> from rotlib import exercises as ex
    >>> bool(ex.check_ry_quarter_turn_of_z([1, 0, 0]))
    True
    >>> print(ex.check_ry_quarter_turn_of_z([-1, 0, 0]))  # doctest: +ELLIPSIS
    ✘ Not yet: -x is where R_y(-90°) sends z...
    """
    if answer is None:
        return NO_ANSWER
    a = parse_numbers(answer, "your vector", "three numbers (the image of z), e.g. [0, 1, 0]")
    a = a.reshape(-1) if a.shape in ((3, 1), (1, 3)) else a
    if a.shape != (3,):
        return CheckResult(
            False,
            f"Not yet: your vector has shape {a.shape}; give the three "
            "world coordinates of the image of z.",
        )
    right = np.array([1.0, 0.0, 0.0])
    if near(a, right):
        return CheckResult(
            True,
            "Correct: R_y(90°) z = x. About y the right-hand cycle is "
            "z → x (z × x = y), so a positive turn carries z towards +x.",
        )
    length = float(np.linalg.norm(a))
    mistakes = [
        Mistake(
            lambda a: near(a, -right),
            "Not yet: -x is where R_y(-90°) sends z: a sign error, the "
            "usual one with R_y. Point the right thumb along +y: the "
            "fingers curl from z towards x (z × x = +y).",
        ),
        Mistake(
            lambda a: near(a, [0.0, 0.0, 1.0]),
            "Not yet: z does not stay. Only vectors along the axis, y, are kept by a turn about y.",
        ),
        Mistake(
            lambda a: near(a, [0.0, 0.0, -1.0]),
            "Not yet: -z is where a half turn (180°) about y sends z; a "
            "quarter turn goes half as far.",
        ),
        Mistake(
            lambda a: abs(a[1]) > TYPED,
            "Not yet: your vector has a y component. A turn about y keeps "
            "the y component, which is 0 for z: the image lies in the "
            "zx plane.",
        ),
        Mistake(
            lambda a: near(a, right, CLOSE),
            "Close: your vector is x up to rounding. The image is exact "
            "here (cos 90° = 0, sin 90° = 1): give [1, 0, 0], or keep more "
            "digits.",
        ),
        Mistake(
            lambda a: abs(length - 1.0) > CLOSE,
            f"Not yet: your vector has length {length:.3g}; a rotation "
            "keeps lengths, so the image of z is a unit vector.",
        ),
    ]
    return diagnose(
        a,
        mistakes,
        f"Not yet: {_vec(a)} is in the zx plane but at the wrong angle "
        "from z: a quarter turn moves z by 90°, onto an axis.",
    )
