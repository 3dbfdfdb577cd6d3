"""The convention tables shared by the numeric code and its symbolic twin.

Everything that fixes *which* rotation a name or a sequence string means lives here once, so
that :mod:`rotlib` (numpy) and :mod:`rotlib.sym` (SymPy) cannot drift apart:

* the axis letters and their indices,
* the 24 Euler / Tait-Bryan sequence strings and their parsing,
* the order in which the three elementary rotations of a sequence are multiplied,
* where the entries of an elementary rotation and of the cross-product matrix go.

A sequence such as ``'ZXZ'`` (intrinsic, upper case) with angles ``(a, b, c)`` means the matrix
product ``R_Z(a) @ R_X(b) @ R_Z(c)``; the extrinsic ``'zxz'`` with the same angles means
``R_z(c) @ R_x(b) @ R_z(a)``. Both describe "first ``a`` about the first axis, then ``b``, then
``c``": about the rotating axes (intrinsic) or about the fixed axes (extrinsic).
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import permutations

AXES = "xyz"
"""The axis letters, in index order: ``'x' -> 0``, ``'y' -> 1``, ``'z' -> 2``."""


def _build_sequences() -> tuple[str, ...]:
    proper = [a + b + a for a in AXES for b in AXES if a != b]  # xyx xzx yxy yzy zxz zyz
    tait_bryan = ["".join(p) for p in permutations(AXES)]  # xyz xzy yxz yzx zxy zyx
    lower = proper + tait_bryan
    return tuple(s.upper() for s in lower) + tuple(lower)


EULER_SEQUENCES: tuple[str, ...] = _build_sequences()
"""All 24 sequence strings: 6 proper Euler and 6 Tait-Bryan, upper case (intrinsic) first."""

PROPER_EULER_SEQUENCES = tuple(s for s in EULER_SEQUENCES if s[0] == s[2])
TAIT_BRYAN_SEQUENCES = tuple(s for s in EULER_SEQUENCES if s[0] != s[2])


@dataclass(frozen=True)
class Sequence:
    """A parsed Euler / Tait-Bryan sequence string.

    Attributes
    ----------
    name : str
        The string as given, e.g. ``'ZXZ'``.
    axes : tuple of int
        Axis indices in the order the rotations are applied, e.g. ``(2, 0, 2)``.
    intrinsic : bool
        True for upper case (rotations about the rotating axes).
    proper : bool
        True for proper Euler angles (first axis == third axis), False for Tait-Bryan.
    """

    name: str
    axes: tuple[int, int, int]
    intrinsic: bool
    proper: bool

    @property
    def matrix_order(self) -> tuple[int, int, int]:
        """Which angle (0, 1, 2) multiplies in first, second, third position, left to right.

        Intrinsic sequences post-multiply (``R_1 R_2 R_3``), extrinsic ones pre-multiply
        (``R_3 R_2 R_1``): this table is the single place where that rule is written.
        """
        return (0, 1, 2) if self.intrinsic else (2, 1, 0)


def parse_sequence(seq: str) -> Sequence:
    """Check a sequence string and return its parsed form.

    `seq` is typed ``str``, as the public functions declare it; the check is for untyped
    callers (a notebook passing ``None`` or ``3``).

    Raises
    ------
    TypeError
        If `seq` is not a string.
    ValueError
        If `seq` is not one of the 24 valid sequences; the message says why (length, unknown
        letter, mixed case, repeated consecutive axes) and lists the valid strings.
    """
    if not isinstance(seq, str):
        raise TypeError(
            f"seq must be a string such as 'ZXZ' or 'zyx', got {type(seq).__name__} {seq!r}"
        )
    valid = ", ".join(EULER_SEQUENCES)
    if len(seq) != 3:
        reason = f"it has {len(seq)} letters, a sequence has exactly 3"
    elif any(c.lower() not in AXES for c in seq):
        reason = "it uses letters other than x, y, z"
    elif not (seq.isupper() or seq.islower()):
        reason = "it mixes upper case (intrinsic) and lower case (extrinsic) letters"
    elif seq[0].lower() == seq[1].lower() or seq[1].lower() == seq[2].lower():
        reason = (
            "two consecutive axes are the same, so the sequence has only two degrees of freedom"
        )
    else:
        low = seq.lower()
        return Sequence(
            name=seq,
            axes=tuple(AXES.index(c) for c in low),  # type: ignore[arg-type]
            intrinsic=seq.isupper(),
            proper=low[0] == low[2],
        )
    raise ValueError(
        f"invalid rotation sequence {seq!r}: {reason}. Expected one of the 24 sequences "
        f"(upper case = intrinsic, lower case = extrinsic): {valid}"
    )


def third_axis(i: int, j: int) -> int:
    """Return the axis index that is neither `i` nor `j` (``i != j``)."""
    return 3 - i - j


def parity(i: int, j: int, k: int) -> int:
    """+1 if ``(i, j, k)`` is a cyclic permutation of ``(0, 1, 2)``, -1 otherwise."""
    return 1 if (i, j, k) in ((0, 1, 2), (1, 2, 0), (2, 0, 1)) else -1


def elementary_rotation_entries(axis: int) -> tuple[tuple[int, int], ...]:
    r"""Where ``R(φ, e_axis)`` has its entries: ``(one, cos, cos, sin, minus_sin)`` positions.

    With ``j, k`` the next two axes in cyclic order, ``R[axis, axis] = 1``, ``R[j, j] = R[k, k] =
    cos φ``, ``R[k, j] = sin φ``, ``R[j, k] = -sin φ``, every other entry 0: the lecture's
    :math:`R(\varphi, x)`, :math:`R(\varphi, y)`, :math:`R(\varphi, z)` in one rule.
    """
    j, k = (axis + 1) % 3, (axis + 2) % 3
    return (axis, axis), (j, j), (k, k), (k, j), (j, k)


SKEW_ENTRIES: tuple[tuple[int, int, int, int], ...] = (
    (0, 1, 2, -1),
    (0, 2, 1, 1),
    (1, 0, 2, 1),
    (1, 2, 0, -1),
    (2, 0, 1, -1),
    (2, 1, 0, 1),
)
r"""The cross-product matrix :math:`[u]_\times`: ``(row, column, component, sign)`` of each
non-zero entry, ``[u]x[row, column] = sign * u[component]``, i.e.
:math:`\begin{pmatrix}0&-u_z&u_y\\u_z&0&-u_x\\-u_y&u_x&0\end{pmatrix}`."""
