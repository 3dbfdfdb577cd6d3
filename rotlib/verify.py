r"""One-line numeric checks for the notebooks: that an identity holds, that a formula fails.

A derivation in a notebook ends with a SymPy ``assert``; the numeric check that follows is one
call here. It computes the largest error between the two sides on the (seeded) data it is given,
asserts it against a tolerance, and prints one line::

    >>> import numpy as np, rotlib as rl
    >>> from rotlib.verify import holds, fails
    >>> q = rl.Quaternion.random(1000, rng=0)
    >>> holds("q q* = (1, 0) for |q| = 1", (q * q.conj()).array, [1, 0, 0, 0], tol=1e-15,
    ...       over="10³ random q")
    ✔ q q* = (1, 0) for |q| = 1 on 10³ random q: largest error ≤ 5e-16 (tolerance 1e-15)
    >>> p = rl.Quaternion.random(1000, rng=1)
    >>> fails("qp = pq", (q * p).array, (p * q).array, by=0.1, over="10³ random pairs")
    ✘ qp = pq is false on 10³ random pairs: off by up to 1.9 (at least 0.1 asserted)

:func:`holds` prints the largest error rounded *up* to a step of 1, 2 or 5 times a power of ten
(``≤ 5e-16``), never above the tolerance, so the line stays the same from run to run unless the
error moves across such a step; that is the change a reader should see. :func:`fails` is the
counterexample cell of an *Erratum*: it asserts that the two sides differ by at least ``by``
somewhere, far beyond rounding.

Quaternions are compared component by component; with ``up_to_sign=True`` each (..., 4)
quaternion may match ``expected`` or ``-expected`` (the same rotation, the double cover).
"""

from __future__ import annotations

import math
from numbers import Real

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .quaternion import Quaternion

__all__ = ["fails", "holds", "largest_error"]


def _as_array(x: ArrayLike | Quaternion, name: str) -> NDArray[np.float64]:
    arr = getattr(x, "array", x)  # a rotlib.Quaternion compares by its (..., 4) components
    if isinstance(arr, (str, bytes)) or arr is None:
        raise TypeError(f"{name} must be numbers (an array or a rotlib.Quaternion), got {arr!r}")
    try:
        a = np.asarray(arr, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(
            f"{name} must be numbers (an array or a rotlib.Quaternion), got {type(x).__name__}"
        ) from None
    return a


def _positive(x: float, name: str) -> float:
    if isinstance(x, bool) or not isinstance(x, Real):
        raise TypeError(f"{name} must be a positive number, got {type(x).__name__} {x!r}")
    if not (math.isfinite(x) and x > 0):
        raise ValueError(f"{name} must be a positive finite number, got {x!r}")
    return float(x)


def largest_error(
    actual: ArrayLike | Quaternion, expected: ArrayLike | Quaternion, up_to_sign: bool = False
) -> float:
    """Largest absolute difference between `actual` and `expected` (broadcast).

    Parameters
    ----------
    actual, expected : array_like or rotlib.Quaternion
        Broadcast against each other.
    up_to_sign : bool, default False
        Compare the last axis (a quaternion's four components) with ``expected`` and with
        ``-expected`` and take the better match, entry by entry.

    Returns
    -------
    float
        ``nan`` if either side has a NaN where the other has a number (it never passes a check).

    Raises
    ------
    ValueError
        If the shapes do not broadcast, naming both.

    See Also
    --------
    holds, fails : The checks built on it.

    Examples
    --------
    >>> from rotlib.verify import largest_error
    >>> largest_error([1.0, 2.0], [1.0, 2.5])
    0.5
    >>> largest_error([[0, 1, 0, 0]], [[0, -1, 0, 0]], up_to_sign=True)
    0.0
    """
    if not isinstance(up_to_sign, (bool, np.bool_)):
        raise TypeError(f"up_to_sign must be True or False, got {up_to_sign!r}")
    a, e = _as_array(actual, "actual"), _as_array(expected, "expected")
    try:
        shape = np.broadcast_shapes(a.shape, e.shape)
    except ValueError:
        raise ValueError(
            f"actual and expected must broadcast to one shape, got shapes {a.shape} and {e.shape}"
        ) from None
    if a.size == 0 or e.size == 0 or math.prod(shape) == 0:
        raise ValueError("nothing to compare: actual or expected is empty")
    with np.errstate(invalid="ignore"):
        if up_to_sign:
            if not shape:
                raise ValueError("up_to_sign=True needs arrays with a last axis (quaternions)")
            plus = np.abs(a - e).max(axis=-1)
            minus = np.abs(a + e).max(axis=-1)
            err = np.minimum(plus, minus)
        else:
            err = np.abs(a - e)
    if np.isnan(err).any():
        return math.nan
    return float(err.max())


def _rounded_up(err: float, tol: float) -> str:
    """``≤ bound``: the least 1, 2 or 5 times a power of ten that is >= `err`, capped at `tol`."""
    if err == 0:
        return "0 (exact)"
    exponent = math.floor(math.log10(err))
    for step in (1, 2, 5, 10):
        bound = step * 10.0**exponent
        if bound >= err * (1 - 1e-12):
            break
    if bound >= tol:
        return f"≤ {tol:g}"
    return f"≤ {bound:.0e}".replace("e-0", "e-").replace("e+0", "e+")


def _on(over: str | None) -> str:
    if over is None:
        return ""
    if not isinstance(over, str):
        raise TypeError(f"over must be a string such as '10⁴ random pairs', got {over!r}")
    return f" on {over}"


def holds(
    claim: str,
    actual: ArrayLike | Quaternion,
    expected: ArrayLike | Quaternion,
    tol: float,
    *,
    over: str | None = None,
    up_to_sign: bool = False,
) -> None:
    """Assert that `actual` equals `expected` within `tol` and print one line saying so.

    Parameters
    ----------
    claim : str
        The identity, as the reader should read it (``"q p = (st - u·v, sv + tu + u×v)"``).
    actual, expected : array_like or rotlib.Quaternion
        The two sides, evaluated on the same data.
    tol : float
        The largest error allowed. Choose it near the error actually seen (rounding of double
        precision is about 1e-16 per operation), not 1e-6 "to be safe".
    over : str, optional
        What the data is, printed after the claim (``"10⁴ random rotations"``).
    up_to_sign : bool, default False
        Quaternions: ``expected`` and ``-expected`` both count (the same rotation).

    Raises
    ------
    AssertionError
        If the largest error exceeds `tol` or is NaN: the identity does not hold.

    See Also
    --------
    fails : The opposite check, for an erratum's counterexample.
    largest_error : The number both compare.

    Examples
    --------
    >>> import numpy as np
    >>> from rotlib.verify import holds
    >>> x = np.linspace(0, 1, 101)
    >>> holds("sin² + cos² = 1", np.sin(x)**2 + np.cos(x)**2, 1.0, tol=1e-15)
    ✔ sin² + cos² = 1: largest error ≤ 5e-16 (tolerance 1e-15)
    """
    if not isinstance(claim, str) or not claim:
        raise TypeError(f"claim must be a non-empty string, got {claim!r}")
    tol = _positive(tol, "tol")
    on = _on(over)
    err = largest_error(actual, expected, up_to_sign=up_to_sign)
    if not err <= tol:  # also catches NaN
        found = "NaN" if math.isnan(err) else f"{err:.2g}"
        raise AssertionError(f"✘ {claim}{on}: largest error {found}, above the tolerance {tol:g}")
    print(f"✔ {claim}{on}: largest error {_rounded_up(err, tol)} (tolerance {tol:g})")


def fails(
    claim: str,
    actual: ArrayLike | Quaternion,
    expected: ArrayLike | Quaternion,
    by: float,
    *,
    over: str | None = None,
    up_to_sign: bool = False,
) -> None:
    """Assert that `actual` and `expected` differ by at least `by` somewhere, and print one line.

    The counterexample of an *Erratum*: ``claim`` is the slide's statement, the two sides are
    evaluated on the same data, and the largest difference must be far beyond rounding.

    Parameters
    ----------
    claim : str
        The false statement, as the slide has it.
    actual, expected : array_like or rotlib.Quaternion
        The two sides, evaluated on the same data.
    by : float
        The smallest largest-difference that counts as "false" (say 0.1 for O(1) quantities).
    over : str, optional
        What the data is.
    up_to_sign : bool, default False
        Quaternions: a match with ``-expected`` counts as a match.

    Raises
    ------
    AssertionError
        If the two sides agree to within `by` everywhere (the statement might be true) or if an
        error is NaN.

    See Also
    --------
    holds : The check that an identity holds.

    Examples
    --------
    >>> import numpy as np
    >>> from rotlib.verify import fails
    >>> x = np.linspace(0, 1, 101)
    >>> fails("sin 2x = 2 sin x", np.sin(2 * x), 2 * np.sin(x), by=0.1)
    ✘ sin 2x = 2 sin x is false: off by up to 0.77 (at least 0.1 asserted)
    """
    if not isinstance(claim, str) or not claim:
        raise TypeError(f"claim must be a non-empty string, got {claim!r}")
    by = _positive(by, "by")
    on = _on(over)
    err = largest_error(actual, expected, up_to_sign=up_to_sign)
    if math.isnan(err):
        raise AssertionError(f"{claim}{on}: the comparison produced NaN; fix the data")
    if err < by:
        raise AssertionError(
            f"{claim}{on}: the two sides agree to {err:.2g}, less than {by:g}: "
            "this is no counterexample"
        )
    print(f"✘ {claim} is false{on}: off by up to {err:.2g} (at least {by:g} asserted)")
