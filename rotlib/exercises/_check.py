"""Generic answer checkers (numeric arrays, SymPy expressions) and the reading of an answer.

A checker never raises for the student's answer, whatever was typed: a wrong answer, and an
answer that is not even of the asked kind (a string where numbers are expected, four numbers
where three are, NaN, a SymPy expression that still has symbols, ...), both come back as a
:class:`CheckResult` whose one line says what is wrong and what is expected. The checker's other
arguments are the notebook author's; a wrong one there is a programming error and raises.

The mechanism, used by every topic module:

* :func:`parse_numbers` reads the student's answer as a float array (optionally of one shape,
  always finite), :func:`finite_expression` refuses a SymPy answer with NaN or infinity in it,
  and :func:`not_an_answer` builds the error for the other answers of the wrong kind (a number
  where a word, a set of letters or a pair is asked for); all raise :class:`AnswerError`, whose
  message is the line the student sees ("Not an answer yet: give four numbers (s, x, y, z) as
  a list or a rotlib.Quaternion; you gave the string '4,4,-6,4'.");
* the decorator :func:`checker` on every public checker turns an :class:`AnswerError` into that
  ✘ result, and lets every other exception through.

The shape of a checker, the same in every topic module: None → :data:`NO_ANSWER`; read the
answer (:func:`parse_numbers`, with ``shape=`` and ``hints=`` for the one-line errors of a wrong
shape); the right answer (within :data:`ATOL`, :func:`near`); the table of the exercise's known
mistakes, each a :class:`Mistake` (a predicate and its message), of which :func:`diagnose`
returns the first that fits, or the fallback line. The tolerances (:data:`ATOL` for right,
:data:`TYPED` for digits copied from a printout, :data:`CLOSE` for rounded by hand,
:data:`ROUNDING`) are defined, with their reasons, in :mod:`rotlib._tolerances`; the few other
literal tolerances of the topic modules (a relative one for counts of bytes, 0.5° for an angle
in degrees) have their reason beside them.

:data:`Answer` is the type of a student's answer: anything numpy reads as numbers (a list, an
array, a rotlib.Quaternion), a string, SymPy objects, or None; whatever else is typed is answered
with a ✘ line too, never an exception.
"""

from __future__ import annotations

import functools
import sys
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from numbers import Real
from typing import TYPE_CHECKING, Any, TypeAlias

import numpy as np
from numpy.typing import ArrayLike

from .._tolerances import ATOL, CLOSE, ROUNDING, TYPED

if TYPE_CHECKING:
    from sympy import Basic

__all__ = [
    "ATOL",
    "CLOSE",
    "NO_ANSWER",
    "ROUNDING",
    "TYPED",
    "Answer",
    "AnswerError",
    "CheckResult",
    "Mistake",
    "as_numbers",
    "check_expression",
    "check_matrix",
    "check_value",
    "checker",
    "describe",
    "diagnose",
    "finite_expression",
    "near",
    "near_pm",
    "not_an_answer",
    "parse_numbers",
    "real_values",
]

Answer: TypeAlias = ArrayLike | str | None
"""A student's answer, as typed: numbers (a number, a list, an array, a SymPy matrix), a string
(a word, or numbers typed as text by mistake), or None (no answer yet). The checkers read more
than the type says, on purpose: a rotlib.Quaternion, a SymPy expression, and whatever else was
typed (a dict, a set, any object) is answered with a ✘ line, never an exception."""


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


# --- reading the student's answer ----------------------------------------------------------------


class AnswerError(Exception):
    """The student's answer is not an answer of the kind the exercise asks for.

    Raised only while the *answer* is read (by :func:`parse_numbers`, or ``raise
    not_an_answer(...)``); :func:`checker` turns it into ``CheckResult(False, message)``.
    """

    def __init__(self, message: str) -> None:
        super().__init__(message)
        self.result = CheckResult(False, message)


def checker(f: Callable[..., CheckResult]) -> Callable[..., CheckResult]:
    """Decorate a checker ``f(answer, ...)``: an :class:`AnswerError` becomes its ✘ result.

    Any other exception passes through: it comes from the exercise's own arguments (the
    author's), never from the student's answer.
    """

    @functools.wraps(f)
    def check(*args: Any, **kwargs: Any) -> CheckResult:
        try:
            return f(*args, **kwargs)
        except AnswerError as exc:
            return exc.result

    return check


def not_an_answer(expected: str, answer: Answer, gave: str | None = None) -> AnswerError:
    """The error for an answer of the wrong kind: ``raise not_an_answer("a word", answer)``.

    Its message reads "Not an answer yet: give `expected`; you gave `gave`." (by default
    :func:`describe` of the answer).
    """
    return AnswerError(f"Not an answer yet: give {expected}; you gave {gave or describe(answer)}.")


def _short(text: str, limit: int = 40) -> str:
    text = " ".join(text.split())  # one line, whatever was typed
    return text if len(text) <= limit else text[: limit - 1] + "…"


def _symbols(x: Basic) -> str:
    names = sorted(map(str, x.free_symbols))
    return ", ".join(names[:4]) + (", …" if len(names) > 4 else "")


def describe(x: Answer) -> str:
    """A short neutral description of a student's answer, e.g. ``the string '4,4,-6,4'``.

    It names the kind of object and, for small ones, shows it; never more than about 40
    characters of it, always on one line.
    """
    if x is None:
        return "None"
    if isinstance(x, bool | np.bool_) or type(x).__name__ in ("BooleanTrue", "BooleanFalse"):
        return f"the truth value {bool(x)}"
    if isinstance(x, str | bytes):
        return f"the {'string' if isinstance(x, str) else 'bytes'} {_short(repr(x))}"
    if isinstance(x, complex | np.complexfloating):
        return f"the complex number {_short(str(complex(x)))}"
    if hasattr(x, "free_symbols"):  # a SymPy object
        if hasattr(x, "shape"):
            kind = f"a SymPy matrix of shape {x.shape}"
            return kind + (
                f" that still contains symbols ({_symbols(x)})" if x.free_symbols else ""
            )
        if getattr(x, "is_Symbol", False):
            return f"the symbol {x}"
        if getattr(x, "is_number", False):  # 3/2, pi, nan, zoo, I
            return f"the number {f'{float(x):.6g}' if x.is_real else _short(str(x))}"
        shown = f"the expression {_short(str(x))}"
        return shown + (f", which still contains symbols ({_symbols(x)})" if x.free_symbols else "")
    if isinstance(x, Real | np.number):
        return f"the number {_short(str(x)) if isinstance(x, int) else f'{float(x):.6g}'}"
    if isinstance(x, dict | set | frozenset):
        return f"the {type(x).__name__} {_short(repr(x))}"
    if isinstance(x, list | tuple):
        n = len(x)
        return f"a {type(x).__name__} of {n} item{'' if n == 1 else 's'}"
    if isinstance(x, np.ndarray):
        return f"an array of shape {x.shape}"
    if _is_quaternion(x):
        return "a Quaternion"
    return f"an object of type {type(x).__name__}"


def _is_quaternion(x: Answer) -> bool:
    from ..quaternion import Quaternion

    sym = sys.modules.get("rotlib.sym")  # loaded if the student can have made one
    return isinstance(x, Quaternion) or (sym is not None and isinstance(x, sym.Quaternion))


def _leaf_problem(x: Answer) -> str | None:
    """Why `x`, not a list, is not a real number (or an array of them), described; or None."""
    if x is None or isinstance(x, bool | np.bool_ | str | bytes | dict | set | frozenset):
        return describe(x)
    if isinstance(x, complex | np.complexfloating):
        return describe(x)
    if isinstance(x, np.ndarray):
        kinds = {"b": "truth values", "U": "strings", "S": "bytes", "c": "complex numbers"}
        if x.dtype.kind in kinds:
            return f"an array of {kinds[x.dtype.kind]}"
        return None
    if hasattr(x, "free_symbols"):  # SymPy: real numbers are fine, symbols and truth values not
        if x.free_symbols or type(x).__name__ in ("BooleanTrue", "BooleanFalse"):
            return describe(x)
        if not hasattr(x, "shape"):
            try:
                float(x)
            except TypeError:
                return f"{describe(x)}, which is not real"
        return None
    if isinstance(x, Real | np.number):
        return None
    try:
        np.asarray(x, dtype=float)
    except (TypeError, ValueError, OverflowError):
        return describe(x)
    return None


def _first_problem(x: Answer, path: str = "") -> tuple[str, str] | None:
    """The first entry of `x` (nested lists, tuples, object arrays) that is not a real number:
    its position, e.g. ``'[1][0]'`` (``''`` for `x` itself), and what it is."""
    if isinstance(x, np.ndarray) and x.dtype.kind == "O":
        x = x.tolist()
    if isinstance(x, list | tuple):
        for n, item in enumerate(x):
            found = _first_problem(item, f"{path}[{n}]")
            if found is not None:
                return found
        return None
    problem = _leaf_problem(x)
    return None if problem is None else (path, problem)


def _float_array(x: Answer) -> np.ndarray | str:
    """`x` as a float array, or a description (for the student) of why it is not numbers.

    Accepts numbers, nested lists and tuples of numbers, numpy arrays, SymPy numbers and
    matrices without symbols (evaluated) and quaternions (their four components (s, x, y, z)).
    """
    if _is_quaternion(x):
        x = getattr(x, "components", None) or x.array
    found = _first_problem(x)
    if found is not None:
        path, problem = found
        return f"{describe(x)} whose entry {path} is {problem}" if path else problem
    try:
        if hasattr(x, "evalf") and not isinstance(x, np.ndarray):  # SymPy, without symbols
            import sympy as sp

            if hasattr(x, "shape"):
                return np.array(sp.Matrix(x).evalf(), dtype=float)
            return np.asarray(float(x))
        return np.asarray(x, dtype=float)
    except OverflowError:
        return f"{describe(x)}, too large to compute with"
    except ValueError:
        if isinstance(x, list | tuple):
            return f"a nested {type(x).__name__} whose entries have different lengths"
        return describe(x)
    except TypeError:  # a SymPy number that is not real, say
        return f"{describe(x)}, which is not made of real numbers"


def _count(shape: tuple[int, ...]) -> str:
    """What an array of this shape is, in words: 'one number', '3 numbers', 'a 2x3 array'."""
    if shape == ():
        return "one number"
    if len(shape) == 1:
        return {0: "no numbers", 1: "one number in a list"}.get(shape[0], f"{shape[0]} numbers")
    if len(shape) == 2:
        return f"a {shape[0]}x{shape[1]} array"
    return f"an array of shape {shape}"


def parse_numbers(
    answer: Answer,
    what: str,
    expected: str,
    shape: tuple[int, ...] | None = None,
    hints: Mapping[tuple[int, ...], str] | None = None,
) -> np.ndarray:
    """The student's `answer` as a finite float array, or :class:`AnswerError` saying why not.

    Parameters
    ----------
    answer : Answer
        What the student typed (not None: the checker answers None with :data:`NO_ANSWER`).
    what : str
        How the message names the answer, e.g. ``"your quaternion"``.
    expected : str
        What the exercise wants, in words, e.g. ``"four numbers (s, x, y, z), e.g. as a list"``.
    shape : tuple of int, optional
        The shape the array must have; without it the checker checks the shape itself.
    hints : mapping of shape to str, optional
        The line for an answer of one of these (wrong) shapes, in place of the generic "give
        `expected`; you gave 3 numbers", e.g. ``{(3,): "... Did you forget the scalar part?"}``.

    Raises
    ------
    AnswerError
        If the answer is not numbers (a string, a dict, a bool, None inside a list, symbols, a
        ragged nested list, ...), has a shape of `hints` or another shape than `shape`, or has
        NaN or infinite entries. Its message is the one line the student sees.

    Examples
    --------
    >>> from rotlib.exercises._check import parse_numbers, AnswerError
    >>> parse_numbers([1, 2, 3], "your vector", "three numbers", (3,))
    array([1., 2., 3.])
    >>> try:
    ...     parse_numbers("4,4,-6,4", "your answer", "four numbers (s, x, y, z)")
    ... except AnswerError as e:
    ...     print(e)
    Not an answer yet: give four numbers (s, x, y, z); you gave the string '4,4,-6,4'.
    """
    a = _float_array(answer)
    if isinstance(a, str):
        raise not_an_answer(expected, answer, a)
    if hints and a.shape in hints:
        raise AnswerError(hints[a.shape])
    if shape is not None and a.shape != tuple(shape):
        raise not_an_answer(expected, answer, describe(answer) if a.ndim == 0 else _count(a.shape))
    if not np.all(np.isfinite(a)):
        wrong = f"{what} is NaN or infinite" if a.ndim == 0 else f"NaN or infinity in {what}"
        raise AnswerError(f"Not an answer yet: {wrong}; give {expected}.")
    return a


def finite_expression(expr, what: str, expected: str):
    """`expr`, a SymPy expression or matrix of the student's, if it has no NaN or infinity in it.

    Raises
    ------
    AnswerError
        If `expr` contains ``nan``, ``zoo`` or ``oo`` (a float NaN or inf becomes one of these).
    """
    import sympy as sp

    if expr.has(sp.nan, sp.zoo, sp.oo, -sp.oo):
        raise AnswerError(f"Not an answer yet: NaN or infinity in {what}; give {expected}.")
    return expr


def real_values(value: ArrayLike) -> np.ndarray:
    """A value of the student's lambdified expression as a finite float array.

    Raises
    ------
    ValueError
        If the value is not real (an imaginary part above :data:`ROUNDING`) or not finite (say,
        sqrt of a negative number evaluated by numpy).
    """
    with np.errstate(all="ignore"):
        a = np.asarray(value)
    if np.iscomplexobj(a):
        if np.abs(a.imag).max(initial=0.0) > ROUNDING:
            raise ValueError("not real")
        a = a.real
    a = a.astype(float)
    if not np.all(np.isfinite(a)):
        raise ValueError("not finite")
    return a


def as_numbers(
    x: ArrayLike, what: str, expected: str = "numbers (a number, a list or an array)"
) -> np.ndarray:
    """`x` as a float array, or TypeError saying what `what` must be (no shape check here).

    For the exercise's own arguments (the author's); the student's answer is read with
    :func:`parse_numbers`. SymPy numbers and matrices are evaluated; a SymPy expression that still
    has symbols is a TypeError too (the checker wants numbers).
    """
    a = _float_array(x)
    if isinstance(a, str):
        raise TypeError(f"{what} must be {expected}, got {a}")
    return a


# --- comparing, and the table of known mistakes --------------------------------------------------


def near(a: ArrayLike, b: ArrayLike, tol: float = ATOL) -> bool:
    """Whether every entry of `a` is within `tol` of `b` (``<=``: at `tol` itself, still near)."""
    d = np.abs(np.asarray(a, dtype=float) - np.asarray(b, dtype=float))
    return bool(d.size == 0 or d.max() <= tol)


def near_pm(a: ArrayLike, b: ArrayLike, tol: float = ATOL) -> bool:
    """Whether `a` is :func:`near` `b` or `-b`: the same rotation, for quaternions (q and -q)."""
    return near(a, b, tol) or near(a, -np.asarray(b, dtype=float), tol)


@dataclass(frozen=True)
class Mistake:
    """A known mistake of an exercise: `when` it fits the student's answer, the line `message`.

    A topic module lists its exercise's mistakes in the order they are tried (the most specific
    first) and lets :func:`diagnose` pick; `when` is a predicate of the parsed answer, usually
    ``lambda a: near(a, slip_value, TYPED)``.
    """

    when: Callable[[np.ndarray], bool]
    message: str


def diagnose(
    answer: np.ndarray, mistakes: Iterable[Mistake], otherwise: str | CheckResult
) -> CheckResult:
    """The ✘ result of the first mistake in `mistakes` that fits `answer`, else of `otherwise`.

    Examples
    --------
    >>> import numpy as np
    >>> from rotlib.exercises._check import Mistake, diagnose, near
    >>> slips = [Mistake(lambda a: near(a, [1, 0]), "Not yet: that is x, not y.")]
    >>> diagnose(np.array([1.0, 0.0]), slips, "Not yet.")
    ✘ Not yet: that is x, not y.
    >>> diagnose(np.array([0.0, 0.0]), slips, "Not yet.")
    ✘ Not yet.
    """
    for mistake in mistakes:
        if mistake.when(answer):
            return CheckResult(False, mistake.message)
    return otherwise if isinstance(otherwise, CheckResult) else CheckResult(False, otherwise)


# --- the generic checkers ------------------------------------------------------------------------


@checker
def check_value(
    answer: Answer, expected: ArrayLike, what: str = "your answer", atol: float = ATOL
) -> CheckResult:
    """Compare a number or array with the expected one, entry by entry, within `atol`."""
    if answer is None:
        return NO_ANSWER
    e = as_numbers(expected, "the expected value")
    kind = _count(e.shape) + ("" if e.ndim == 0 else ", e.g. as a list")
    a = parse_numbers(answer, what, kind)
    if a.shape != e.shape:
        return CheckResult(False, f"{what} has shape {a.shape}, expected shape {e.shape}.")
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


@checker
def check_matrix(
    answer: Answer, expected: ArrayLike, what: str = "your matrix", atol: float = ATOL
) -> CheckResult:
    """Compare a 3x3 (or any) matrix with the expected one; SymPy matrices are evaluated first."""
    if answer is None:
        return NO_ANSWER
    return check_value(answer, expected, what, atol)


@checker
def check_expression(
    answer: Answer,
    expected: ArrayLike,
    symbols,
    what: str = "your expression",
    samples: int = 5,
    seed: int = 0,
) -> CheckResult:
    """Whether two SymPy expressions (or matrices) are equal as functions of `symbols`.

    Compares the two at `samples` seeded random points in [-2, 2]: a numeric identity test,
    quick and reliable for the smooth (trigonometric, polynomial) expressions of this course,
    and it can say *where* two expressions differ. The points are the same on every run. A
    string is read by SymPy ("sin(x)**2"); its symbols are matched to `symbols` by name.
    """
    import sympy as sp

    e = sp.sympify(expected)
    syms = list(symbols)
    matrix = isinstance(e, sp.MatrixBase)
    kind = (
        f"a SymPy {'matrix' if matrix else 'expression'} in {', '.join(map(str, syms))}"
        if syms
        else f"a SymPy {'matrix' if matrix else 'number'}"
    )
    if answer is None:
        return NO_ANSWER
    try:
        a = sp.sympify(answer)
        if matrix and not isinstance(a, sp.MatrixBase) and isinstance(a, list | tuple | sp.Tuple):
            a = sp.Matrix(a)
    except (sp.SympifyError, TypeError, ValueError, SyntaxError):
        raise not_an_answer(kind, answer) from None
    if not isinstance(a, sp.Expr | sp.MatrixBase):
        raise not_an_answer(kind, answer)
    a = finite_expression(a, what, kind)
    # a typed answer ("sin(x)**2") has plain symbols: match them to `symbols` by name
    by_name = {str(x): x for x in syms}
    renamed = {
        x: by_name[str(x)] for x in a.free_symbols if str(x) in by_name and x != by_name[str(x)]
    }
    if renamed:
        a = a.subs(renamed)
    if getattr(a, "shape", ()) != getattr(e, "shape", ()):
        return CheckResult(
            False,
            f"{what} has shape {getattr(a, 'shape', ())}, expected {getattr(e, 'shape', ())}.",
        )
    extra = sorted(map(str, a.free_symbols - set(syms) - getattr(e, "free_symbols", set())))
    if extra:
        return CheckResult(
            False, f"{what} uses symbols the answer does not depend on: {', '.join(extra)}."
        )
    fa, fe = sp.lambdify(syms, a, "numpy"), sp.lambdify(syms, e, "numpy")
    rng = np.random.default_rng(seed)
    for _ in range(samples):
        point = rng.uniform(-2.0, 2.0, size=len(syms))
        at = ", ".join(f"{s} = {p:.3f}" for s, p in zip(syms, point, strict=True))
        ve = np.asarray(fe(*point), dtype=float)
        try:  # the student's expression: whatever goes wrong in evaluating it is theirs
            with np.errstate(all="ignore"):
                va = real_values(fa(*point))
        except Exception:
            return CheckResult(False, f"Not yet: {what} has no finite real value at {at}.")
        if not np.allclose(va, ve, atol=ATOL, rtol=ATOL):
            return CheckResult(False, f"Not yet: {what} differs from the expected one at {at}.")
    return CheckResult(True, f"Correct: {what} equals the expected expression.")
