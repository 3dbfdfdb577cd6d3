"""Generic answer checkers: numeric arrays and SymPy expressions.

A checker never raises for a wrong answer; it returns a :class:`CheckResult` whose text tells
the student what is wrong. It raises ``TypeError`` only when the answer is not even the right
kind of object (say, a string where a matrix is expected), with a message saying what is expected.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class CheckResult:
    """The verdict of a checker: truthy when correct, with a message either way.

    Displays as one line in a notebook (``✔ ...`` or ``✘ ...``); ``bool(result)`` is the verdict,
    so a notebook can ``assert check(...)`` on its own solution.
    """

    correct: bool
    message: str

    def __bool__(self) -> bool:
        return self.correct

    def __repr__(self) -> str:
        return ("✔ " if self.correct else "✘ ") + self.message

    def _repr_markdown_(self) -> str:
        return ("✔ " if self.correct else "✘ ") + self.message


NO_ANSWER = CheckResult(
    False, "No answer yet: replace the None above with your answer and run the cell again."
)


def as_numbers(
    x: object, what: str, expected: str = "numbers (a number, a list or an array)"
) -> np.ndarray:
    """`x` as a float array, or TypeError saying what `what` must be (no shape check here).

    SymPy numbers and matrices are evaluated; a SymPy expression that still has symbols is a
    TypeError too (the checker wants numbers).
    """
    if isinstance(x, (str, bytes, dict, set)):
        raise TypeError(f"{what} must be {expected}, got {type(x).__name__}")
    x = _numeric(x, what)
    try:
        return np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(f"{what} must be {expected}, got {type(x).__name__}") from None


def check_value(
    answer: object, expected: object, what: str = "your answer", atol: float = 1e-9
) -> CheckResult:
    """Compare a number or array with the expected one, entry by entry, within `atol`."""
    if answer is None:
        return NO_ANSWER
    a = as_numbers(answer, what)
    e = as_numbers(expected, "the expected value")
    if a.shape != e.shape:
        return CheckResult(False, f"{what} has shape {a.shape}, expected shape {e.shape}.")
    if not np.all(np.isfinite(a)):
        return CheckResult(False, f"{what} contains NaN or infinite entries.")
    diff = np.abs(a - e)
    if diff.size == 0 or diff.max() <= atol:
        return CheckResult(True, f"Correct: {what} matches (to within {atol:g}).")
    idx = np.unravel_index(int(np.argmax(diff)), diff.shape)
    where = f" at entry {tuple(int(i) for i in idx)}" if a.ndim else ""
    return CheckResult(
        False,
        f"Not yet: {what} differs from the expected value by up to {diff.max():.3g}{where} "
        f"(you have {a[idx]:.6g}, expected {e[idx]:.6g}).",
    )


def check_matrix(
    answer: object, expected: object, what: str = "your matrix", atol: float = 1e-9
) -> CheckResult:
    """Compare a 3x3 (or any) matrix with the expected one; SymPy matrices are evaluated first."""
    if answer is None:
        return NO_ANSWER
    return check_value(answer, expected, what, atol)


def _numeric(x: object, what: str) -> object:
    if hasattr(x, "free_symbols") and getattr(x, "free_symbols", None):
        raise TypeError(
            f"{what} still contains symbols {sorted(map(str, x.free_symbols))}; give numbers"
        )
    if hasattr(x, "evalf") and not isinstance(x, np.ndarray):
        import sympy as sp

        return np.array(sp.Matrix(x).evalf(), dtype=float) if hasattr(x, "shape") else float(x)
    return x


def check_expression(
    answer: object,
    expected: object,
    symbols,
    what: str = "your expression",
    samples: int = 5,
    seed: int = 0,
) -> CheckResult:
    """Whether two SymPy expressions (or matrices) are equal as functions of `symbols`.

    Compares the two at `samples` seeded random points in [-2, 2]: a numeric identity test,
    quick and reliable for the smooth (trigonometric, polynomial) expressions of this course,
    and it can say *where* two expressions differ. The points are the same on every run.
    """
    import sympy as sp

    if answer is None:
        return NO_ANSWER

    try:
        a = sp.sympify(answer)
    except (sp.SympifyError, TypeError):
        raise TypeError(
            f"{what} must be a SymPy expression or matrix, got {type(answer).__name__}"
        ) from None
    e = sp.sympify(expected)
    # a typed answer ("sin(x)**2") has plain symbols: match them to `symbols` by name
    by_name = {str(x): x for x in symbols}
    renamed = {
        x: by_name[str(x)]
        for x in getattr(a, "free_symbols", set())
        if str(x) in by_name and x != by_name[str(x)]
    }
    if renamed:
        a = a.subs(renamed)
    if getattr(a, "shape", ()) != getattr(e, "shape", ()):
        return CheckResult(
            False,
            f"{what} has shape {getattr(a, 'shape', ())}, expected {getattr(e, 'shape', ())}.",
        )
    syms = list(symbols)
    extra = sorted(
        map(str, getattr(a, "free_symbols", set()) - set(syms) - getattr(e, "free_symbols", set()))
    )
    if extra:
        return CheckResult(
            False, f"{what} uses symbols the answer does not depend on: {', '.join(extra)}."
        )
    fa, fe = sp.lambdify(syms, a, "numpy"), sp.lambdify(syms, e, "numpy")
    rng = np.random.default_rng(seed)
    for _ in range(samples):
        point = rng.uniform(-2.0, 2.0, size=len(syms))
        va = np.asarray(fa(*point), dtype=float)
        ve = np.asarray(fe(*point), dtype=float)
        if not np.allclose(va, ve, atol=1e-9, rtol=1e-9):
            at = ", ".join(f"{s} = {p:.3f}" for s, p in zip(syms, point, strict=True))
            return CheckResult(False, f"Not yet: {what} differs from the expected one at {at}.")
    return CheckResult(True, f"Correct: {what} equals the expected expression.")
