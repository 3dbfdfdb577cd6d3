"""Input checking at the boundary of the library.

Every public function turns its inputs into float arrays here, once, and gets a clear
``TypeError`` / ``ValueError`` if they are not what it expects. Code behind this boundary trusts
its arrays. Nothing here modifies an input: arrays are converted with ``np.asarray`` (which
copies only when the dtype changes) and the library never writes into them.
"""

from __future__ import annotations

from numbers import Real

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _kernels as kernels
from ._kernels.tuning import EXACT_ROTATION
from ._tolerances import ORTHOGONALITY_ATOL, UNIT_ATOL  # the policy; the reasons are there


def _describe(x: object) -> str:
    """Name what `x` is, for an error message: its type and value, or an array's shape/dtype."""
    if isinstance(x, np.ndarray):
        return f"an array of shape {x.shape} and dtype {x.dtype}"
    return f"{type(x).__name__} {x!r}"[:120]


def as_float_array(x: ArrayLike, name: str) -> NDArray[np.float64]:
    """Convert `x` to a float64 array; TypeError for non-numeric input, ValueError for NaN/inf.

    `x` is what a public function was given, typed ``ArrayLike`` there; this is where anything
    else that an untyped caller passes (a string, None, a ragged list) is turned away.
    """
    if isinstance(x, (str, bytes)) or x is None:
        raise TypeError(
            f"{name} must be numeric (a number or an array of numbers), got {_describe(x)}"
        )
    try:
        a = np.asarray(x)
    except (TypeError, ValueError) as exc:  # ragged lists and the like
        raise TypeError(f"{name} must be a numeric array, got {_describe(x)}: {exc}") from None
    if a.dtype == object or not (
        np.issubdtype(a.dtype, np.number) or np.issubdtype(a.dtype, np.bool_)
    ):
        raise TypeError(f"{name} must be a numeric array, got {_describe(x)}")
    if np.iscomplexobj(a):
        raise TypeError(f"{name} must be real, got complex values")
    if a.dtype.kind in "biu":  # integers and booleans are always finite
        return a.astype(np.float64)
    a = a.astype(np.float64, copy=False)
    if not kernels.all_finite(a):
        raise ValueError(f"{name} contains NaN or infinite values; expected finite numbers")
    return a


def as_vectors(x: ArrayLike, name: str, size: int = 3) -> NDArray[np.float64]:
    """Convert `x` to a float array of shape ``(..., size)``."""
    a = as_float_array(x, name)
    if a.ndim == 0 or a.shape[-1] != size:
        raise ValueError(
            f"{name} must have shape (..., {size}) (trailing dimension {size}), got shape {a.shape}"
        )
    return a


def as_matrices(x: ArrayLike, name: str) -> NDArray[np.float64]:
    """Convert `x` to a float array of shape ``(..., 3, 3)``."""
    a = as_float_array(x, name)
    if a.ndim < 2 or a.shape[-2:] != (3, 3):
        raise ValueError(f"{name} must have shape (..., 3, 3), got shape {a.shape}")
    return a


def as_angles(x: ArrayLike, name: str) -> NDArray[np.float64]:
    """Convert `x` to a float array of angles in radians, any shape."""
    return as_float_array(x, name)


def as_euler_angles(x: ArrayLike, name: str = "angles") -> NDArray[np.float64]:
    """Convert `x` to a float array of shape ``(..., 3)``: the three angles of a sequence."""
    a = as_float_array(x, name)
    if a.ndim == 0 or a.shape[-1] != 3:
        raise ValueError(
            f"{name} must have shape (..., 3): three angles (alpha, beta, gamma) in radians, "
            f"got shape {a.shape}"
        )
    return a


def unit_axes(axis: ArrayLike, name: str = "axis") -> NDArray[np.float64]:
    """Normalise `axis` of shape ``(..., 3)`` to unit length; ValueError for a zero axis."""
    a = as_vectors(axis, name)
    # divide by the largest |component| first, so that squaring neither under- nor overflows
    m = kernels.max_abs(a, keepdims=True)
    if not m.all():
        raise ValueError(f"{name} has zero length; a rotation axis must be a non-zero vector")
    return kernels.unit(a / m)


def batch_shape(**batches: tuple[int, ...]) -> tuple[int, ...]:
    """Broadcast the named batch shapes; ValueError naming the arguments if they clash.

    >>> batch_shape(axis=(3,), angle=(5, 1))
    (5, 3)
    """
    try:
        return np.broadcast_shapes(*batches.values())
    except ValueError:
        listed = ", ".join(f"{name} {shape}" for name, shape in batches.items())
        raise ValueError(
            f"the batch shapes of the arguments do not broadcast: {listed} "
            "(leading dimensions must be equal or 1)"
        ) from None


def check_unit(norm: NDArray[np.float64], name: str, what: str = "quaternion") -> None:
    """ValueError unless every entry of `norm` is within UNIT_ATOL of 1."""
    bad = np.abs(norm - 1.0) > UNIT_ATOL
    if np.any(bad):
        worst = float(np.max(np.abs(norm - 1.0)))
        raise ValueError(
            f"{name} must be a unit {what} (norm 1 within {UNIT_ATOL:g}); "
            f"its norm is off by up to {worst:.3g}. Normalise it first."
        )


_UNIT_NORM2_INSIDE = ((1.0 - UNIT_ATOL) ** 2 * (1.0 + 1e-9), (1.0 + UNIT_ATOL) ** 2 * (1.0 - 1e-9))
"""A range of |a|^2 safely inside the accepted norms (a margin of 1e-9 relative on each side).

Rows in it pass without their norms being computed; a batch with any row outside it, NaN
included, is judged by :func:`check_unit` itself, so the boundary is exactly that function's.
"""


def check_unit_rows(a: NDArray[np.float64], name: str, what: str = "quaternion") -> None:
    """Apply :func:`check_unit` to the norms of the rows of `a` (along the last axis), fast.

    One blocked pass over `a` when every row is safely unit; the norms themselves are computed
    only when one is not.
    """
    if not kernels.norm2_within(a, *_UNIT_NORM2_INSIDE):
        check_unit(kernels.norm(a), name, what)


def rotation_errors(R: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Compute, per matrix, the largest entry of ``|R.T @ R - I|`` and the determinant."""
    return kernels.rotation_errors(R)


def is_rotation(R: NDArray[np.float64], atol: float = ORTHOGONALITY_ATOL) -> NDArray[np.bool_]:
    """Test for rotations, the one test of the library: orthogonal within `atol`, det > 0.

    Orthogonal within `atol` means every entry of ``R.T @ R - I`` is at most `atol` in size. Then
    det R is +-1 to within about 3 `atol`, so its *sign* tells a rotation from a reflection, for
    every tolerance (a reflection never passes, however loose `atol` is).
    """
    err, det = rotation_errors(R)
    return (err <= atol) & (det > 0)


def check_rotation_matrices(
    R: NDArray[np.float64], name: str = "R", atol: float = ORTHOGONALITY_ATOL
) -> NDArray[np.bool_]:
    """ValueError unless every matrix in `R` passes :func:`is_rotation` (orthogonal, det > 0).

    Returns the mask of the matrices that are rotations only within `atol`, not to rounding
    (``|R.T @ R - I|`` above ``EXACT_ROTATION``): the conversions replace those by the nearest
    rotation. (A mask, one byte per matrix, rather than the errors themselves, so that the
    conversion that follows does not carry the check's arrays.)
    """
    err, det = rotation_errors(R)
    if np.any(err > atol):
        raise ValueError(
            f"{name} is not a rotation matrix: R.T @ R differs from the identity by up to "
            f"{float(np.max(err)):.3g} (tolerance {atol:g}); expected an orthogonal matrix "
            "with determinant +1"
        )
    if np.any(det <= 0):
        raise ValueError(
            f"{name} is not a rotation matrix: its determinant is -1 (a reflection); "
            "expected determinant +1"
        )
    return err > EXACT_ROTATION


def is_real_number(x: object) -> bool:
    """Whether `x` is a real number (int, float, numpy's too), not a bool."""
    return isinstance(x, Real) and not isinstance(x, bool)


# The checks of options below take the type that the public function declares (a bool, an int,
# a str, a float) and check it again at run time, for the notebooks' untyped callers.


def check_flag(value: bool, name: str) -> bool:
    """Check a yes/no option: True or False (numpy's bool too), nothing else ("no" is not False)."""
    if not isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{name} must be True or False, got {type(value).__name__} {value!r}")
    return bool(value)


def check_index(value: int, name: str, choices: tuple[int, ...], described: str) -> int:
    """Check an integer option such as an axis index; a bool or a float is a TypeError.

    `described` says what the choices mean, e.g. ``"0 (x), 1 (y) or 2 (z)"``.
    """
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        raise TypeError(
            f"{name} must be an integer, {described}; got {type(value).__name__} {value!r}"
        )
    if int(value) not in choices:
        raise ValueError(f"{name} must be {described}, got {int(value)}")
    return int(value)


def batch_shape_arg(n: int | tuple[int, ...], name: str) -> tuple[int, ...]:
    """Check a batch shape given as an int or a tuple of ints (not negative, no float or bool)."""
    items = tuple(n) if isinstance(n, (tuple, list)) else (n,)
    for d in items:
        if isinstance(d, (bool, np.bool_)) or not isinstance(d, (int, np.integer)):
            raise TypeError(f"{name} must be an int or a tuple of ints (a batch shape), got {n!r}")
        if d < 0:
            raise ValueError(f"{name} must be non-negative, got {n!r}")
    return tuple(int(d) for d in items)


def check_choice(value: str, name: str, choices: tuple[str, ...]) -> str:
    """Check a string option against its `choices`; ValueError listing them."""
    if not isinstance(value, str) or value not in choices:
        raise ValueError(
            f"unknown {name} {value!r}; expected one of: " + ", ".join(repr(c) for c in choices)
        )
    return value


def check_tolerance(atol: float) -> float:
    """Check a tolerance: a finite non-negative real number (not a bool); ValueError else."""
    if not is_real_number(atol) or not np.isfinite(atol) or atol < 0:
        raise ValueError(f"atol must be a finite non-negative number, got {atol!r}")
    return float(atol)
