r"""rotlib.sym: the symbolic twin of rotlib, in SymPy.

Same names and the same conventions as the numeric library (active rotations, column vectors,
scalar-first quaternions, upper case = intrinsic), and the same tables: the axis letters, the
24 sequences and the order of the factors come from :mod:`rotlib._conventions`, which the numeric
code uses too, so the two cannot drift. The notebooks derive every identity with these functions
and then check the numeric ones against them (``sympy.lambdify``).

Examples
--------
>>> import sympy as sp
>>> from rotlib import sym
>>> a, b = sp.symbols("alpha beta", real=True)
>>> sp.simplify(sym.rot_z(a) @ sym.rot_z(b) - sym.rot_z(a + b))
Matrix([
[0, 0, 0],
[0, 0, 0],
[0, 0, 0]])
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from typing import TypeAlias

import numpy as np
import sympy as sp
from numpy.typing import ArrayLike, NDArray
from sympy.printing.printer import Printer

from ._conventions import AXES, SKEW_ENTRIES, elementary_rotation_entries, parse_sequence

__all__ = [
    "Quaternion",
    "axis_angle_to_matrix",
    "cross",
    "dot",
    "euler_to_matrix",
    "lambdify_matrix",
    "remainder",
    "rodrigues",
    "rot_axis",
    "rot_x",
    "rot_y",
    "rot_z",
    "show",
    "skew",
    "trig_zero",
    "vector",
]

_Scalar: TypeAlias = sp.Expr | float
"""A SymPy expression or a plain number (an int is accepted as a float)."""

_Vector: TypeAlias = sp.MatrixBase | Sequence[_Scalar]
"""A 3-vector: a SymPy Matrix of shape (3, 1) or (1, 3), or a list or tuple of three."""

_Expression: TypeAlias = sp.Expr | sp.MatrixBase
"""A SymPy expression or a matrix of them."""


def _col(v: _Vector) -> sp.Matrix:
    m = sp.Matrix(v)
    if m.shape != (3, 1):
        m = m.reshape(3, 1) if len(m) == 3 else m
    if m.shape != (3, 1):
        raise ValueError(f"expected a 3-vector, got shape {m.shape}")
    return m


def vector(name: str, real: bool = True) -> sp.Matrix:
    """Make a column of three symbols ``name_x, name_y, name_z``.

    Examples
    --------
    >>> from rotlib import sym
    >>> sym.vector("v").T
    Matrix([[v_x, v_y, v_z]])
    """
    return sp.Matrix(sp.symbols(f"{name}_x {name}_y {name}_z", real=real))


def dot(u: _Vector, v: _Vector) -> sp.Expr:
    """Dot product of two 3-vectors."""
    return (_col(u).T * _col(v))[0, 0]


def cross(u: _Vector, v: _Vector) -> sp.Matrix:
    """Cross product of two 3-vectors, as a column."""
    return _col(u).cross(_col(v))


def rot_axis(axis: int, angle: _Scalar) -> sp.Matrix:
    """Rotation by `angle` about the coordinate axis with index `axis` (0 = x, 1 = y, 2 = z)."""
    if axis not in (0, 1, 2):
        raise ValueError(f"axis must be 0 (x), 1 (y) or 2 (z), got {axis!r}")
    c, s = sp.cos(angle), sp.sin(angle)
    one, cos1, cos2, sin, minus_sin = elementary_rotation_entries(axis)  # rotlib's own table
    R = sp.zeros(3, 3)
    R[one], R[cos1], R[cos2], R[sin], R[minus_sin] = 1, c, c, s, -s
    return R


def rot_x(angle: _Scalar) -> sp.Matrix:
    r"""Symbolic rotation about x: the same matrix as :func:`rotlib.rot_x`.

    Examples
    --------
    >>> import sympy as sp
    >>> from rotlib import sym
    >>> sym.rot_x(sp.Symbol("phi"))
    Matrix([
    [1,        0,         0],
    [0, cos(phi), -sin(phi)],
    [0, sin(phi),  cos(phi)]])
    """
    return rot_axis(0, angle)


def rot_y(angle: _Scalar) -> sp.Matrix:
    """Symbolic rotation about y: the same matrix as :func:`rotlib.rot_y`."""
    return rot_axis(1, angle)


def rot_z(angle: _Scalar) -> sp.Matrix:
    """Symbolic rotation about z: the same matrix as :func:`rotlib.rot_z`."""
    return rot_axis(2, angle)


def skew(v: _Vector) -> sp.Matrix:
    r"""Cross-product matrix :math:`[v]_\times` with ``skew(v) * w == v.cross(w)``.

    Examples
    --------
    >>> from rotlib import sym
    >>> u, w = sym.vector("u"), sym.vector("w")
    >>> (sym.skew(u) * w - u.cross(w)).expand()
    Matrix([
    [0],
    [0],
    [0]])
    """
    u = _col(v)
    K = sp.zeros(3, 3)
    for row, col, n, sign in SKEW_ENTRIES:  # rotlib's own table of the entries
        K[row, col] = sign * u[n]
    return K


def rodrigues(v: _Vector, axis: _Vector, angle: _Scalar) -> sp.Matrix:
    r"""Rodrigues' formula: v rotated about `axis` by `angle`.

    .. math:: v' = \cos\theta\,v + (1-\cos\theta)(a\cdot v)\,a + \sin\theta\,a\times v

    `axis` is used as given: pass a unit axis (symbolic normalisation would bury the formula
    under square roots).

    See Also
    --------
    axis_angle_to_matrix : The matrix of the same rotation.
    rotlib.rodrigues : The numeric twin.
    """
    v, a = _col(v), _col(axis)
    c, s = sp.cos(angle), sp.sin(angle)
    return c * v + (1 - c) * dot(a, v) * a + s * a.cross(v)


def axis_angle_to_matrix(axis: _Vector, angle: _Scalar) -> sp.Matrix:
    r"""Rotation matrix :math:`R(\theta, a)` of an axis and an angle.

    .. math:: R(\theta, a) = I + \sin\theta\,[a]_\times + (1-\cos\theta)[a]_\times^2

    `axis` is used as given (a unit axis is assumed, as in the lecture).

    See Also
    --------
    rodrigues : The same rotation applied to a vector.
    rotlib.axis_angle_to_matrix : The numeric twin.

    Examples
    --------
    >>> import sympy as sp
    >>> from rotlib import sym
    >>> th = sp.Symbol("theta")
    >>> sym.axis_angle_to_matrix([0, 0, 1], th) == sym.rot_z(th)
    True
    """
    K = skew(axis)
    return sp.eye(3) + sp.sin(angle) * K + (1 - sp.cos(angle)) * K * K


def euler_to_matrix(angles: Iterable[_Scalar], seq: str) -> sp.Matrix:
    r"""Multiply three elementary rotations, in the order the sequence string says.

    The same rule as :func:`rotlib.euler_to_matrix`, from the same table: intrinsic
    ``'ZXZ'`` gives :math:`R_z(\alpha) R_x(\beta) R_z(\gamma)`, extrinsic ``'zxz'`` gives
    :math:`R_z(\gamma) R_x(\beta) R_z(\alpha)`.

    See Also
    --------
    rotlib.euler_to_matrix : The numeric twin.

    Examples
    --------
    >>> import sympy as sp
    >>> from rotlib import sym
    >>> al, be, ga = sp.symbols("alpha beta gamma")
    >>> sym.euler_to_matrix([al, be, ga], "ZXZ") == sym.rot_z(al) * sym.rot_x(be) * sym.rot_z(ga)
    True
    """
    sq = parse_sequence(seq)
    angles = list(angles)
    if len(angles) != 3:
        raise ValueError(f"angles must be three (alpha, beta, gamma), got {len(angles)}")
    R = sp.eye(3)
    for n in sq.matrix_order:
        R = R * rot_axis(sq.axes[n], angles[n])
    return R


class Quaternion:
    r"""A symbolic quaternion :math:`(s, u) = s + u_x i + u_y j + u_z k`.

    Parameters
    ----------
    s, x, y, z : sympy expressions (or numbers)

    Examples
    --------
    >>> import sympy as sp
    >>> from rotlib import sym
    >>> i, j = sym.Quaternion(0, 1, 0, 0), sym.Quaternion(0, 0, 1, 0)
    >>> i * j
    Quaternion(0, 0, 0, 1)
    >>> q = sym.Quaternion(*sp.symbols("s x y z", real=True))
    >>> sp.expand((q * q.conj()).s)
    s**2 + x**2 + y**2 + z**2
    """

    __slots__ = ("s", "u")

    def __init__(self, s: _Scalar, x: _Scalar = 0, y: _Scalar = 0, z: _Scalar = 0) -> None:
        self.s = sp.sympify(s)
        self.u = sp.Matrix([sp.sympify(x), sp.sympify(y), sp.sympify(z)])

    @classmethod
    def from_parts(cls, s: _Scalar, u: _Vector) -> Quaternion:
        """From a scalar part and a 3-vector part (the lecture's pair (s, u))."""
        x, y, z = _col(u)
        return cls(s, x, y, z)

    @classmethod
    def symbols(cls, name: str = "q", real: bool = True) -> Quaternion:
        """Make a quaternion of four fresh symbols ``name_s, name_x, name_y, name_z``."""
        return cls(*sp.symbols(f"{name}_s {name}_x {name}_y {name}_z", real=real))

    @classmethod
    def pure(cls, v: _Vector) -> Quaternion:
        """Pure quaternion (0, v) of a 3-vector."""
        return cls.from_parts(0, v)

    @classmethod
    def from_axis_angle(cls, axis: _Vector, angle: _Scalar) -> Quaternion:
        r""":math:`(\cos\frac\theta2, \sin\frac\theta2\,a)`; `axis` is used as given (unit)."""
        return cls.from_parts(sp.cos(angle / 2), sp.sin(angle / 2) * _col(axis))

    @property
    def components(self) -> tuple[sp.Expr, sp.Expr, sp.Expr, sp.Expr]:
        """``(s, x, y, z)``."""
        return (self.s, *self.u)

    def as_matrix(self) -> sp.Matrix:
        """Return the column ``(s, x, y, z)``."""
        return sp.Matrix(self.components)

    def __mul__(self, other: Quaternion | _Scalar) -> Quaternion:
        """Hamilton product ``q * p``, or ``q * c`` for a scalar c."""
        if isinstance(other, Quaternion):
            # (s, u)(t, v) = (s t - u.v, s v + t u + u x v)
            s, u, t, v = self.s, self.u, other.s, other.u
            return Quaternion.from_parts(s * t - dot(u, v), s * v + t * u + u.cross(v))
        c = sp.sympify(other)
        return Quaternion.from_parts(c * self.s, c * self.u)

    def __rmul__(self, other: _Scalar) -> Quaternion:
        """``c * q`` for a scalar c."""
        c = sp.sympify(other)
        return Quaternion.from_parts(c * self.s, c * self.u)

    def __add__(self, other: Quaternion) -> Quaternion:
        """Componentwise sum."""
        return Quaternion.from_parts(self.s + other.s, self.u + other.u)

    def __sub__(self, other: Quaternion) -> Quaternion:
        """Componentwise difference."""
        return Quaternion.from_parts(self.s - other.s, self.u - other.u)

    def __neg__(self) -> Quaternion:
        """``-q = (-s, -u)``."""
        return Quaternion.from_parts(-self.s, -self.u)

    def __eq__(self, other: object) -> bool:
        """Structural equality of the components (use :meth:`equals` for mathematical equality)."""
        return isinstance(other, Quaternion) and self.components == other.components

    __hash__ = None  # type: ignore[assignment]

    def equals(self, other: Quaternion) -> bool:
        """Whether every component of ``self - other`` simplifies to 0 (trig-aware)."""
        return all(sp.simplify(sp.expand_trig(c)) == 0 for c in (self - other).components)

    def conj(self) -> Quaternion:
        """:math:`q^* = (s, -u)`."""
        return Quaternion.from_parts(self.s, -self.u)

    def norm2(self) -> sp.Expr:
        r""":math:`|q|^2 = s^2 + u\cdot u`."""
        return self.s**2 + dot(self.u, self.u)

    def norm(self) -> sp.Expr:
        r""":math:`|q| = \sqrt{s^2 + u\cdot u}`."""
        return sp.sqrt(self.norm2())

    def dot(self, other: Quaternion) -> sp.Expr:
        r""":math:`q\cdot p = st + u\cdot v`."""
        return self.s * other.s + dot(self.u, other.u)

    def inverse(self) -> Quaternion:
        r""":math:`q^{-1} = q^*/|q|^2`."""
        n2 = self.norm2()
        return Quaternion.from_parts(self.s / n2, -self.u / n2)

    def rotate(self, v: _Vector, unit: bool = True) -> sp.Matrix:
        r"""Rotate v: the vector part of :math:`q\,(0, v)\,q^*` or :math:`q\,(0,v)\,q^{-1}`.

        With ``unit=True`` the conjugate is used, as the lecture does for :math:`|q| = 1`; the
        result then is :math:`(s^2 - u\cdot u)v + 2(u\cdot v)u + 2s\,u\times v` once expanded.
        """
        other = self.conj() if unit else self.inverse()
        return (self * Quaternion.pure(v) * other).u

    def to_matrix(self, unit: bool = True) -> sp.Matrix:
        r"""Rotation matrix :math:`I + 2s[u]_\times + 2[u]_\times^2` (``unit=True``: |q| = 1).

        With ``unit=False`` the general :math:`I + \frac{2}{|q|^2}(s[u]_\times + [u]_\times^2)`.
        """
        K = skew(self.u)
        k = 2 if unit else 2 / self.norm2()
        return sp.eye(3) + k * (self.s * K + K * K)

    def applyfunc(self, f: Callable[[sp.Expr], sp.Expr]) -> Quaternion:
        """Apply `f` to each component (e.g. ``sympy.simplify``)."""
        return Quaternion(*(f(c) for c in self.components))

    def __repr__(self) -> str:
        """``Quaternion(s, x, y, z)``."""
        return "Quaternion({}, {}, {}, {})".format(*self.components)

    def _sympystr(self, printer: Printer) -> str:
        # SymPy's text printer would take this for sympy.algebras.Quaternion (same class name)
        # and look for its .args; print it the way repr does, components through the printer
        return "Quaternion({})".format(", ".join(printer._print(c) for c in self.components))

    def _latex(self, printer: Printer) -> str:
        vector = zip(self.u, "ijk", strict=True)
        parts = [printer._print(self.s)]
        parts += [f"\\left({printer._print(c)}\\right) {unit}" for c, unit in vector]
        return " + ".join(parts)

    def _repr_latex_(self) -> str:
        return f"$\\displaystyle {sp.latex(self)}$"


# --- helpers for the notebooks' derivations --------------------------------------------------


def trig_zero(expr: _Expression, angles: Iterable[sp.Symbol]) -> bool:
    r"""Whether `expr` (an expression or a matrix) is identically 0 in the given angles.

    Each :math:`\cos\theta`, :math:`\sin\theta` is replaced by a symbol :math:`c, s` and the
    polynomial is reduced modulo :math:`c^2 + s^2 - 1` (``sympy.reduced``): an exact test that
    stays fast where ``simplify`` on a whole rotation matrix takes seconds.

    See Also
    --------
    remainder : The same reduction modulo any polynomial relations (a unit norm, a unit axis).

    Examples
    --------
    >>> import sympy as sp
    >>> from rotlib import sym
    >>> a, b = sp.symbols("alpha beta", real=True)
    >>> sym.trig_zero(sym.rot_z(a) * sym.rot_z(b) - sym.rot_z(a + b), [a, b])
    True
    >>> sym.trig_zero(sym.rot_z(a) * sym.rot_x(b) - sym.rot_x(b) * sym.rot_z(a), [a, b])
    False
    """
    subs, relations, gens = {}, [], []
    for th in angles:
        c, s = sp.symbols(f"c_{th} s_{th}", real=True)
        subs[sp.cos(th)], subs[sp.sin(th)] = c, s
        relations.append(c**2 + s**2 - 1)
        gens += [c, s]
    entries = expr if isinstance(expr, sp.MatrixBase) else [expr]
    for e in entries:
        p = sp.expand(sp.expand_trig(sp.sympify(e)).subs(subs))
        if p != 0 and (not gens or sp.reduced(p, relations, *gens)[1] != 0):
            return False
    return True


def remainder(
    expr: _Expression, relations: Iterable[sp.Expr], gens: Iterable[sp.Symbol]
) -> _Expression:
    r"""Remainder of `expr` (an expression or a matrix) modulo polynomial `relations`.

    The relations are reduced to a Gröbner basis in the variables `gens` (lexicographic order,
    first variable eliminated first), so the remainder is 0 **exactly when** `expr` vanishes
    wherever all the relations do (for polynomial expressions over the reals whose relations
    generate a real radical ideal, such as :math:`|q|^2 - 1` or :math:`a\cdot a - 1`). It is how
    a derivation says "for unit quaternions" or "for a unit axis" without dividing by a norm.

    Parameters
    ----------
    expr : sympy expression or Matrix
    relations : list of sympy expressions
        Each is taken as "= 0", e.g. ``[s**2 + x**2 + y**2 + z**2 - 1]``.
    gens : sequence of sympy symbols
        The polynomial variables, the one to eliminate first first. Everything else in `expr`
        (other symbols, ``sin(theta)``, rational numbers) is a coefficient.

    Returns
    -------
    sympy expression or Matrix
        The remainder, of the same kind as `expr`.

    See Also
    --------
    trig_zero : The test modulo :math:`\cos^2\theta + \sin^2\theta = 1`.

    Examples
    --------
    >>> import sympy as sp
    >>> from rotlib import sym
    >>> s, x, y, z = sp.symbols("s x y z", real=True)
    >>> unit = [s**2 + x**2 + y**2 + z**2 - 1]
    >>> sym.remainder(s**2 - x**2 - y**2 - z**2, unit, [s, x, y, z])
    -2*x**2 - 2*y**2 - 2*z**2 + 1
    >>> sym.remainder((s**2 + x**2 + y**2 + z**2)**2 - 1, unit, [s, x, y, z])
    0
    >>> w = sp.Symbol("w")  # other symbols, rational and trigonometric coefficients are fine
    >>> sym.remainder(sp.sin(w) * (s**2 + x**2 + y**2 + z**2) / 2, unit, [s, x, y, z])
    sin(w)/2
    """
    gens = list(gens)
    rels = [sp.expand(r) for r in relations]
    basis = list(sp.groebner(rels, *gens, order="lex").exprs)

    def one(e: _Scalar) -> sp.Expr:
        # sympy.reduced finds a domain for the coefficients itself (rationals, sin(...), ...)
        return sp.reduced(sp.expand(sp.sympify(e)), basis, *gens, order="lex")[1]

    return expr.applyfunc(one) if isinstance(expr, sp.MatrixBase) else one(expr)


def lambdify_matrix(
    M: sp.MatrixBase, symbols: Iterable[sp.Symbol]
) -> Callable[..., NDArray[np.float64]]:
    """Make a numpy function of `symbols` returning ``(..., rows, cols)`` arrays.

    For array arguments, ``sympy.lambdify`` of a matrix with constant entries (a 0 or a 1)
    returns those as scalars; here every entry is broadcast to the arguments' shape, so a batch
    of 10^4 angles gives a ``(10^4, 3, 3)`` array that compares directly with rotlib's output.

    Examples
    --------
    >>> import numpy as np, sympy as sp, rotlib as rl
    >>> from rotlib import sym
    >>> th = sp.Symbol("theta")
    >>> f = sym.lambdify_matrix(sym.rot_x(th), [th])
    >>> angles = np.linspace(0, 1, 5)
    >>> f(angles).shape, bool(np.allclose(f(angles), rl.rot_x(angles)))
    ((5, 3, 3), True)
    """
    f = sp.lambdify(list(symbols), sp.Matrix(M).tolist(), "numpy")

    def batch(*args: ArrayLike) -> NDArray[np.float64]:
        shape = np.broadcast(*args).shape if args else ()
        rows = f(*args)
        return np.stack(
            [
                np.stack([np.broadcast_to(np.asarray(e, dtype=float), shape) for e in row], -1)
                for row in rows
            ],
            axis=-2,
        )

    return batch


def show(lhs: str, rhs: sp.Basic) -> None:
    """Display ``lhs = rhs`` in a notebook: `lhs` is LaTeX, `rhs` a SymPy object, typeset.

    Outside IPython it prints the plain-text form.

    Examples
    --------
    >>> import sympy as sp
    >>> from rotlib import sym
    >>> th = sp.Symbol("theta")
    >>> sym.show("R_{00}", sp.cos(th))  # in a notebook: typeset; here: plain text
    R_{00} = cos(theta)
    """
    latex = f"$\\displaystyle {lhs} = {sp.latex(rhs)}$"
    plain = f"{lhs} = {sp.sstr(rhs)}"
    try:
        from IPython import get_ipython
        from IPython.display import display
    except ImportError:  # pragma: no cover  (IPython is part of the course set-up)
        print(plain)
        return
    if get_ipython() is None:
        print(plain)
        return
    display({"text/latex": latex, "text/plain": plain}, raw=True)


# The axis letters are shared with the numeric code; exported for the notebooks' tables.
AXIS_LETTERS = AXES
