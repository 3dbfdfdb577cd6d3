r"""Quaternions :math:`q = s + u_x i + u_y j + u_z k = (s, u)`, scalar first.

The algebra is the lecture's (Hamilton's rule :math:`ij = k`):

* :math:`q + p = (s + t, u + v)`, :math:`cq = (cs, cu)`
* :math:`qp = (st - u\cdot v,\; sv + tu + u\times v)`
* :math:`q^* = (s, -u)`, :math:`|q| = \sqrt{qq^*}`, :math:`q^{-1} = q^*/|q|^2`
* a unit quaternion :math:`q = (\cos\frac\theta2, \sin\frac\theta2\, a)` rotates a vector
  :math:`v` about the unit axis :math:`a` by :math:`\theta`: :math:`R_q(v) = q\,(0, v)\,q^{-1}`;
  :math:`q` and :math:`-q` are the same rotation.

A :class:`Quaternion` holds a whole batch: its :attr:`~Quaternion.array` has shape ``(..., 4)``
and every operation broadcasts over the leading axes; one quaternion is the shape-``()`` case.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator, Sequence
from types import EllipsisType
from typing import NoReturn, SupportsIndex, TypeAlias

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _kernels as kernels
from . import _validate as v

__all__ = ["Quaternion"]

_IndexItem: TypeAlias = (
    SupportsIndex
    | slice
    | EllipsisType
    | Sequence[int]
    | NDArray[np.integer]
    | NDArray[np.bool_]
    | None
)
_Index: TypeAlias = _IndexItem | tuple[_IndexItem, ...]
"""What ``q[index]`` takes: numpy's basic and advanced indices, applied to the batch axes."""


class Quaternion:
    r"""A quaternion, or a batch of them, :math:`q = (s, u) = s + u_x i + u_y j + u_z k`.

    Parameters
    ----------
    s, x, y, z : float or array_like
        Scalar part and vector part; arrays broadcast against each other to the batch shape.

    Attributes
    ----------
    array : ndarray, shape (..., 4)
        The components ``(s, x, y, z)``, read-only.
    s : ndarray, shape (...)
        The scalar part.
    u : ndarray, shape (..., 3)
        The vector part.
    shape : tuple
        The batch shape (``()`` for one quaternion).

    Notes
    -----
    The repr shows six significant digits and prints entries below 1e-12 in magnitude (such as
    ``cos(pi/2) = 6.1e-17``) as 0; ``q.array`` has the exact values.

    Quaternions compare by value only approximately (floating point), so ``==`` is not defined;
    use ``np.allclose(q.array, p.array)``, or :meth:`angle_to` to compare rotations (it treats
    ``q`` and ``-q`` as the same rotation).

    Examples
    --------
    >>> import numpy as np, rotlib as rl
    >>> i, j, k = rl.Quaternion(0, 1, 0, 0), rl.Quaternion(0, 0, 1, 0), rl.Quaternion(0, 0, 0, 1)
    >>> i * j
    Quaternion(s=0, u=(0, 0, 1))
    >>> j * i
    Quaternion(s=0, u=(0, 0, -1))
    >>> q = rl.Quaternion.from_axis_angle([0, 0, 1], np.pi / 2)
    >>> np.round(q.rotate([1, 0, 0]), 12)
    array([0., 1., 0.])
    """

    __slots__ = ("_a",)
    __array_ufunc__ = None  # numpy defers to our operators: ndarray * Quaternion -> __rmul__

    def __init__(
        self, s: ArrayLike, x: ArrayLike = 0.0, y: ArrayLike = 0.0, z: ArrayLike = 0.0
    ) -> None:
        parts = [v.as_float_array(c, name) for c, name in ((s, "s"), (x, "x"), (y, "y"), (z, "z"))]
        try:
            a = np.stack(np.broadcast_arrays(*parts), axis=-1)
        except ValueError:
            shapes = ", ".join(str(p.shape) for p in parts)
            raise ValueError(
                f"s, x, y, z must broadcast to one shape, got shapes {shapes}"
            ) from None
        self._a = a
        a.flags.writeable = False

    # --- construction -------------------------------------------------------------------------

    @classmethod
    def _wrap(cls, a: NDArray[np.float64]) -> Quaternion:
        """Wrap an array we own in a Quaternion (no copy, no checks)."""
        q = cls.__new__(cls)
        a.flags.writeable = False
        q._a = a
        return q

    @classmethod
    def from_array(cls, a: ArrayLike) -> Quaternion:
        """Quaternions from an array of shape ``(..., 4)``, scalar first ``(s, x, y, z)``.

        Parameters
        ----------
        a : array_like, shape (..., 4)
            The components; copied, so later changes to `a` do not affect the quaternion.

        Returns
        -------
        Quaternion
            Of batch shape ``a.shape[:-1]``.

        See Also
        --------
        Quaternion.array : The way back: the components as a read-only array.

        Notes
        -----
        Notebook 05_quaternion_algebra derives it.

        Examples
        --------
        >>> import rotlib as rl
        >>> rl.Quaternion.from_array([[1, 0, 0, 0], [0, 1, 0, 0]]).shape
        (2,)
        """
        arr = v.as_vectors(a, "a", size=4)
        return cls._wrap(np.array(arr, dtype=np.float64, copy=True))

    @classmethod
    def identity(cls, shape: int | tuple[int, ...] = ()) -> Quaternion:
        """Multiplicative unit ``(1, 0)``, or an array of them of the given batch shape.

        Parameters
        ----------
        shape : int or tuple of int, default ()
            The batch shape; ``()`` gives a single quaternion.

        Returns
        -------
        Quaternion

        See Also
        --------
        Quaternion.random : Uniformly random rotations of a batch shape.

        Notes
        -----
        Notebook 05_quaternion_algebra derives it.

        Examples
        --------
        >>> import rotlib as rl
        >>> rl.Quaternion.identity()
        Quaternion(s=1, u=(0, 0, 0))
        >>> rl.Quaternion.identity(3).shape
        (3,)
        """
        shape = v.batch_shape_arg(shape, "shape")
        a = np.zeros(shape + (4,))
        a[..., 0] = 1.0
        return cls._wrap(a)

    @classmethod
    def random(
        cls, n: int | tuple[int, ...] | None = None, rng: int | np.random.Generator | None = None
    ) -> Quaternion:
        """Draw unit quaternions uniformly from the rotation group SO(3).

        Parameters
        ----------
        n : int or tuple of int, optional
            Batch shape; ``None`` (default) gives a single quaternion.
        rng : int, numpy.random.Generator or None
            Seed or generator, for reproducible draws.

        Returns
        -------
        Quaternion
            With ``s >= 0``.

        See Also
        --------
        Quaternion.identity : A batch of identity rotations.

        Notes
        -----
        A 4-D standard normal vector divided by its length is uniform on the unit sphere
        :math:`S^3`, and the uniform measure on :math:`S^3` maps to the uniform (Haar) measure on
        SO(3).

        Notebook 06_rotation_by_quaternions derives it.

        Examples
        --------
        >>> import numpy as np, rotlib as rl
        >>> q = rl.Quaternion.random(1000, rng=0)
        >>> q.shape, bool(np.allclose(q.norm(), 1))
        ((1000,), True)
        """
        gen = np.random.default_rng(rng)
        shape = () if n is None else v.batch_shape_arg(n, "n")
        a = gen.standard_normal(shape + (4,))
        nrm = kernels.norm(a)
        while np.any(nrm < 1e-12):  # practically never; redraw rather than divide by ~0
            bad = nrm < 1e-12
            a[bad] = gen.standard_normal((int(bad.sum()), 4))
            nrm = kernels.norm(a)
        a /= nrm[..., None]
        a *= np.where(a[..., 0] < 0, -1.0, 1.0)[..., None]
        return cls._wrap(a)

    @classmethod
    def from_axis_angle(cls, axis: ArrayLike, angle: ArrayLike) -> Quaternion:
        r"""Quaternion :math:`(\cos\frac\theta2, \sin\frac\theta2\,a)` of an axis and an angle.

        Parameters
        ----------
        axis : array_like, shape (..., 3)
            Rotation axis; normalised here (a zero axis raises ValueError).
        angle : float or array_like, shape (...)
            Rotation angle :math:`\theta` in radians (right-hand rule).

        Returns
        -------
        Quaternion
            Unit quaternions of the broadcast batch shape of `axis` and `angle`.

        See Also
        --------
        Quaternion.to_axis_angle : The way back, with θ in [0, 2π].
        rotlib.axis_angle_to_matrix : The matrix of the same rotation.

        Notes
        -----
        .. math:: q = \Big(\cos\frac\theta2, \sin\frac\theta2\,a\Big)

        Notebook 06_rotation_by_quaternions derives it.

        Examples
        --------
        >>> import numpy as np, rotlib as rl
        >>> rl.Quaternion.from_axis_angle([0, 0, 2], np.pi)  # a non-unit axis is normalised
        Quaternion(s=0, u=(0, 0, 1))
        """
        a = v.unit_axes(axis, "axis")
        th = v.as_angles(angle, "angle")
        v.batch_shape(axis=a.shape[:-1], angle=th.shape)
        return cls._wrap(kernels.from_axis_angle(a, th))

    @classmethod
    def from_matrix(cls, R: ArrayLike) -> Quaternion:
        r"""Quaternion (unit, with ``s >= 0``) of rotation matrices.

        For a matrix that is a rotation only within the tolerance, the quaternion of the
        *nearest* rotation.

        Parameters
        ----------
        R : array_like, shape (..., 3, 3)
            Rotation matrices: :math:`R^T R = I` within 1e-6 and :math:`\det R > 0` (see
            ``rotlib``'s conventions). Matrices printed to 7 decimals and float32 matrices pass.

        Returns
        -------
        Quaternion
            Unit quaternions with ``s >= 0``, of batch shape ``R.shape[:-2]``.

        Raises
        ------
        ValueError
            If `R` is not a rotation matrix (not orthogonal within 1e-6, or determinant -1).

        See Also
        --------
        Quaternion.to_matrix : The way back.
        rotlib.matrix_to_axis_angle : Axis and angle of a matrix (through this quaternion).
        rotlib.is_rotation_matrix : The test a matrix must pass.

        Notes
        -----
        With :math:`R(q) = I + 2s[u]_\times + 2[u]_\times^2` for a unit q, the 4x4 matrix

        .. math:: K = \begin{pmatrix} 1 + \operatorname{tr}R & r_{21} - r_{12} &
                  r_{02} - r_{20} & r_{10} - r_{01}\\ \cdot & 1 + r_{00} - r_{11} - r_{22} &
                  r_{01} + r_{10} & r_{02} + r_{20}\\ \cdot & \cdot & \cdots \end{pmatrix}
                  = 4\,q\,q^T \quad\text{(symmetric)}

        holds every product of two components of q. A matrix orthogonal to rounding
        (:math:`|R^T R - I| \le 10^{-12}`) gives q by Markley's branch method: the row of K with
        the largest diagonal entry, divided by its length (accurate near 180 degrees too, where the
        trace formula :math:`s = \frac12\sqrt{1 + \operatorname{tr}R}` loses all precision). For
        any other accepted matrix M, :math:`q^T K q = 1 + \operatorname{tr}(R(q)^T M)`, so the unit
        eigenvector of K's largest eigenvalue (Bar-Itzhack's method) is the quaternion of the
        rotation nearest M in the Frobenius norm, the same rotation scipy's
        ``Rotation.from_matrix`` finds; for an exact rotation both methods agree.
        Notebook 06_rotation_by_quaternions derives it.

        Examples
        --------
        >>> import numpy as np, rotlib as rl
        >>> rl.Quaternion.from_matrix(rl.rot_x(np.pi))
        Quaternion(s=0, u=(1, 0, 0))
        """
        M = v.as_matrices(R, "R")
        inexact = v.check_rotation_matrices(M, "R")  # rotations only within the tolerance
        return cls._wrap(kernels.from_matrix(M, inexact))

    @classmethod
    def from_euler(cls, angles: ArrayLike, seq: str) -> Quaternion:
        r"""Quaternion (unit) of Euler / Tait-Bryan angles; see :func:`rotlib.euler_to_matrix`.

        Parameters
        ----------
        angles : array_like, shape (..., 3)
            :math:`(\alpha, \beta, \gamma)` in radians, in the order the rotations are applied.
        seq : str
            One of the 24 sequences in :data:`rotlib.EULER_SEQUENCES` (upper case intrinsic,
            lower case extrinsic).

        Returns
        -------
        Quaternion
            Of batch shape ``angles.shape[:-1]``.

        See Also
        --------
        Quaternion.to_euler : The way back.
        rotlib.euler_to_matrix : The matrix of the same rotation.

        Notes
        -----
        .. math:: q = q_1 q_2 q_3 \text{ (intrinsic)}, \quad q = q_3 q_2 q_1 \text{ (extrinsic)},
                  \quad q_n = \Big(\cos\frac{\alpha_n}2, \sin\frac{\alpha_n}2\,e_n\Big)

        with :math:`e_n` the n-th axis of the sequence and :math:`\alpha_n` its angle.

        Notebook 06_rotation_by_quaternions checks it (from the composition rule R(q'q) =
        R(q') R(q), derived there).

        Examples
        --------
        >>> import numpy as np, rotlib as rl
        >>> q = rl.Quaternion.from_euler([0.1, 0.2, 0.3], "ZXZ")
        >>> np.allclose(q.to_matrix(), rl.euler_to_matrix([0.1, 0.2, 0.3], "ZXZ"))
        True
        """
        from .euler import _euler_to_quaternion_array

        return cls._wrap(_euler_to_quaternion_array(angles, seq))

    # --- parts and shape ----------------------------------------------------------------------

    @property
    def array(self) -> NDArray[np.float64]:
        """The components ``(..., 4)`` as ``(s, x, y, z)`` (read-only; copy it to modify).

        Examples
        --------
        >>> import rotlib as rl
        >>> rl.Quaternion(1, 2, 3, 4).array
        array([1., 2., 3., 4.])
        """
        return self._a

    @property
    def s(self) -> NDArray[np.float64]:
        """The scalar part s of q = (s, u), shape ``(...)``.

        Examples
        --------
        >>> import rotlib as rl
        >>> float(rl.Quaternion(1, 2, 3, 4).s)
        1.0
        """
        return self._a[..., 0]

    @property
    def u(self) -> NDArray[np.float64]:
        """The vector part u of q = (s, u), shape ``(..., 3)``.

        Examples
        --------
        >>> import rotlib as rl
        >>> rl.Quaternion(1, 2, 3, 4).u
        array([2., 3., 4.])
        """
        return self._a[..., 1:]

    @property
    def shape(self) -> tuple[int, ...]:
        """The batch shape; ``()`` for a single quaternion."""
        return self._a.shape[:-1]

    @property
    def ndim(self) -> int:
        """The number of batch axes; 0 for a single quaternion."""
        return self._a.ndim - 1

    def __len__(self) -> int:
        """Length of the first batch axis (TypeError for a single quaternion)."""
        if not self.shape:
            raise TypeError("a single Quaternion has no len(); only a batch has")
        return self.shape[0]

    def __getitem__(self, index: _Index) -> Quaternion:
        """Select rotations of a batch, as numpy indexes an array of the batch shape.

        The index applies to the batch axes only: ``q[2]``, ``q[1:3]``, ``q[mask]``,
        ``q[:, 0]`` for a batch of shape (n, m). The four components are not an axis one can
        index (use ``q.array`` or ``q.s`` / ``q.u``); an index with more entries than the batch
        has axes is an IndexError.

        Examples
        --------
        >>> import rotlib as rl
        >>> q = rl.Quaternion.identity((2, 3))
        >>> q[1].shape, q[:, 1:].shape, q[0, 2].shape
        ((3,), (2, 2), ())
        """
        if not self.shape:
            raise TypeError("a single Quaternion cannot be indexed; only a batch can")
        # index an array of row numbers of the batch's shape: numpy's own rules, on batch axes only
        rows = np.arange(math.prod(self.shape)).reshape(self.shape)
        try:
            picked = rows[index]
        except IndexError as exc:
            raise IndexError(
                f"{exc}: a Quaternion batch of shape {self.shape} has {self.ndim} batch "
                f"ax{'is' if self.ndim == 1 else 'es'} to index; its four components are not "
                "one (use q.array, q.s or q.u)"
            ) from None
        return Quaternion._wrap(self._a.reshape(-1, 4)[picked])

    def __iter__(self) -> Iterator[Quaternion]:
        """Iterate over the first batch axis (TypeError for a single quaternion)."""
        for i in range(len(self)):
            yield self[i]

    # --- algebra ------------------------------------------------------------------------------

    def __mul__(self, other: Quaternion | ArrayLike) -> Quaternion:
        r"""Hamilton product ``q * p``, or ``q * c`` for a real number (array) c.

        .. math:: (s, u)(t, v) = (st - u\cdot v,\; sv + tu + u\times v)

        Not commutative: ``q * p`` and ``p * q`` differ by :math:`2\,u\times v`. Batches
        broadcast. Notebook 05_quaternion_algebra derives it from
        :math:`i^2 = j^2 = k^2 = -1` and :math:`k = ij` (so :math:`ijk = -1`).
        """
        if isinstance(other, Quaternion):
            p = other._a
            v.batch_shape(**{"left factor": self.shape, "right factor": p.shape[:-1]})
            return Quaternion._wrap(kernels.mul(self._a, p))
        c = self._scalar_operand(other, "*")
        v.batch_shape(quaternion=self.shape, factor=c.shape)
        return Quaternion._wrap(self._a * c[..., None])

    def __rmul__(self, other: ArrayLike) -> Quaternion:
        """``c * q`` for a real number (array) c: each component times c."""
        c = self._scalar_operand(other, "*")
        v.batch_shape(factor=c.shape, quaternion=self.shape)
        return Quaternion._wrap(c[..., None] * self._a)

    def __truediv__(self, other: ArrayLike) -> Quaternion:
        """``q / c`` for a real number (array) c; TypeError for ``q / p`` (say which side)."""
        if isinstance(other, Quaternion):
            raise TypeError(
                "q / p is ambiguous for quaternions (q p^-1 or p^-1 q?); write q * p.inverse() "
                "or p.inverse() * q"
            )
        c = self._scalar_operand(other, "/")
        v.batch_shape(quaternion=self.shape, divisor=c.shape)
        if np.any(c == 0):
            raise ValueError("division of a quaternion by zero")
        return Quaternion._wrap(self._a / c[..., None])

    def __add__(self, other: Quaternion) -> Quaternion:
        """Componentwise sum ``(s + t, u + v)``; batches broadcast."""
        if not isinstance(other, Quaternion):
            return NotImplemented
        v.batch_shape(**{"left term": self.shape, "right term": other.shape})
        return Quaternion._wrap(self._a + other._a)

    def __sub__(self, other: Quaternion) -> Quaternion:
        """Componentwise difference ``(s - t, u - v)``; batches broadcast."""
        if not isinstance(other, Quaternion):
            return NotImplemented
        v.batch_shape(**{"left term": self.shape, "right term": other.shape})
        return Quaternion._wrap(self._a - other._a)

    def __eq__(self, other: object) -> NoReturn:
        """Not defined: floating-point quaternions are compared within a tolerance (TypeError).

        ``q == p`` would have to choose between exact equality (rarely true after arithmetic),
        closeness (which tolerance?) and the same rotation (q and -q); say which you mean.
        """
        raise TypeError(
            "== is not defined for Quaternions; compare np.allclose(q.array, p.array) for the "
            "same components, or q.angle_to(p) < tol for the same rotation (q and -q alike)"
        )

    __ne__ = __eq__
    __hash__ = None  # type: ignore[assignment]  # like numpy arrays: no ==, so no hash

    def __neg__(self) -> Quaternion:
        """``-q = (-s, -u)``: the same rotation as q (the double cover)."""
        return Quaternion._wrap(-self._a)

    def __pos__(self) -> Quaternion:
        """``+q`` is q itself."""
        return self

    def __pow__(self, t: ArrayLike) -> Quaternion:
        r"""``q ** t = exp(t log q)``: for a unit q, the same axis and t times the angle.

        For :math:`q = |q|(\cos\alpha, \sin\alpha\,a)`,
        :math:`q^t = |q|^t(\cos t\alpha, \sin t\alpha\,a)`. It takes the angle of *this* q (in
        [0, 2 pi]); use ``slerp`` for the shortest arc between two rotations.

        Parameters
        ----------
        t : float or array_like
            The exponent; an array broadcasts against the batch.

        Returns
        -------
        Quaternion

        See Also
        --------
        Quaternion.exp, Quaternion.log : The two steps of the power.
        rotlib.slerp : The power of the relative rotation, the short way.

        Notes
        -----
        Notebook 05_quaternion_algebra derives it.

        Examples
        --------
        >>> import numpy as np, rotlib as rl
        >>> q = rl.Quaternion.from_axis_angle([0, 0, 1], np.pi / 2)
        >>> axis, angle = (q ** 0.5).to_axis_angle()  # half of 90 degrees about z
        >>> np.round(axis, 12), round(float(angle), 12)
        (array([0., 0., 1.]), 0.785398163397)
        """
        if isinstance(t, Quaternion):
            raise TypeError("a quaternion power takes a real exponent, not a Quaternion")
        c = v.as_float_array(t, "exponent")
        v.batch_shape(quaternion=self.shape, exponent=c.shape)
        with np.errstate(over="ignore", invalid="ignore"):
            out = kernels.exp(c[..., None] * self._log_array("raise to a power"))
        return Quaternion._wrap(_finite(out, "q ** t"))

    def _scalar_operand(self, other: ArrayLike, op: str) -> NDArray[np.float64]:
        if isinstance(other, (str, bytes)) or other is None or isinstance(other, bool):
            raise TypeError(
                f"unsupported operand for Quaternion {op}: {type(other).__name__}; expected a "
                "Quaternion or a real number / real array"
            )
        try:
            return v.as_float_array(other, "scalar factor")
        except TypeError:
            raise TypeError(
                f"unsupported operand for Quaternion {op}: {type(other).__name__}; expected a "
                "Quaternion or a real number / real array"
            ) from None

    def conj(self) -> Quaternion:
        r"""Conjugate :math:`q^* = (s, -u)`.

        Returns
        -------
        Quaternion

        See Also
        --------
        Quaternion.inverse : :math:`q^*/|q|^2`, the same as the conjugate for a unit q.

        Notes
        -----
        .. math:: q^* = (s, -u), \qquad (qp)^* = p^* q^*

        Notebook 05_quaternion_algebra derives it.

        Examples
        --------
        >>> import rotlib as rl
        >>> rl.Quaternion(1, 2, 3, 4).conj()
        Quaternion(s=1, u=(-2, -3, -4))
        """
        return Quaternion._wrap(kernels.conj(self._a))

    def norm(self) -> NDArray[np.float64] | float:
        r"""Length :math:`|q| = \sqrt{s^2 + u\cdot u}`: a float, or an array for a batch.

        Returns
        -------
        float or ndarray, shape (...)
            A plain ``float`` for a single quaternion.

        See Also
        --------
        Quaternion.normalized : ``q / |q|``.
        Quaternion.dot : The 4-D dot product, :math:`|q|^2 = q\cdot q`.

        Notes
        -----
        .. math:: |q| = \sqrt{q\,q^*} = \sqrt{s^2 + u\cdot u}

        Notebook 05_quaternion_algebra derives it.

        Examples
        --------
        >>> import rotlib as rl
        >>> rl.Quaternion(1, 2, 2, 4).norm()
        5.0
        """
        n = kernels.scaled_norm(self._a)  # m |q/m|, m = max |component|: squares stay finite
        return float(n) if n.ndim == 0 else n

    def dot(self, other: Quaternion) -> NDArray[np.float64] | float:
        r"""4-D dot product :math:`q\cdot p = st + u\cdot v`.

        For unit quaternions it is :math:`\cos(\Omega/2)`, where Omega is the angle of the rotation
        taking one to the other (up to the sign of q ~ -q).

        Parameters
        ----------
        other : Quaternion
            Broadcasts against this batch.

        Returns
        -------
        float or ndarray, shape (...)
            A plain ``float`` for a single pair.

        See Also
        --------
        Quaternion.angle_to : The rotation angle between two orientations.
        rotlib.slerp : Interpolation along the arc of angle Ω.

        Notes
        -----
        .. math:: q\cdot p = st + u\cdot v = \cos\Omega

        Notebook 07_interpolation derives it.

        Examples
        --------
        >>> import rotlib as rl
        >>> rl.Quaternion(1, 2, 3, 4).dot(rl.Quaternion(0, 1, 0, -1))
        -2.0
        """
        if not isinstance(other, Quaternion):
            raise TypeError(f"dot takes a Quaternion, got {type(other).__name__}")
        v.batch_shape(q=self.shape, other=other.shape)
        d = kernels.dot(self._a, other._a)
        return float(d) if d.ndim == 0 else d

    def _require_nonzero(self, what: str) -> NDArray[np.float64]:
        """|q|^2, after checking that no q is the zero quaternion."""
        n2 = kernels.norm2(self._a)
        if not n2.all() and not kernels.max_abs(self._a).all():  # a true zero, not underflow
            raise _zero_quaternion(what)
        return n2

    def _rescaled(self, what: str) -> NDArray[np.float64]:
        """Each q divided by its largest |component|, so 1 <= |q|^2 <= 4 (no under/overflow)."""
        m = kernels.max_abs(self._a, keepdims=True)
        if not m.all():
            raise _zero_quaternion(what)
        return self._a / m

    def _apply(
        self, kernel: Callable[..., NDArray[np.float64]], what: str, *args: NDArray[np.float64]
    ) -> NDArray[np.float64]:
        """``kernel(q, *args)`` for a kernel that divides by |q|^2 and checks it as it goes.

        The kernel raises ZeroNormError on |q|^2 = 0 or on a norm whose square under- or
        overflows (|q| ~ 1e-150 or 1e150); then it runs again on the rescaled rows, which give
        the same rotation. A true zero quaternion raises the ValueError.
        """
        try:
            # an under/overflow while squaring shows up in the |q|^2 check, which retries below
            with np.errstate(over="ignore", under="ignore"):
                return kernel(self._a, *args)
        except kernels.ZeroNormError:
            pass
        try:
            return kernel(self._rescaled(what), *args)
        except kernels.ZeroNormError:  # pragma: no cover  (rescaled rows have 1 <= |q|^2 <= 4)
            raise _zero_quaternion(what) from None

    def inverse(self) -> Quaternion:
        r"""Inverse :math:`q^{-1} = q^*/|q|^2` (equal to :math:`q^*` for a unit q).

        Returns
        -------
        Quaternion

        Raises
        ------
        ValueError
            For the zero quaternion.

        See Also
        --------
        Quaternion.conj : The conjugate :math:`q^*`.

        Notes
        -----
        .. math:: q^{-1} = \frac{q^*}{|q|^2}, \qquad q\,q^{-1} = q^{-1} q = (1, 0)

        Notebook 05_quaternion_algebra derives it.

        Examples
        --------
        >>> import rotlib as rl
        >>> q = rl.Quaternion(1, 2, 3, 4)
        >>> q * q.inverse()
        Quaternion(s=1, u=(0, 0, 0))
        """
        b = self._rescaled("invert")  # q = m b with 1 <= |b|^2 <= 4: q^-1 = b* / (m |b|^2)
        m = kernels.max_abs(self._a, keepdims=True)
        return Quaternion._wrap(kernels.conj(b) / (m * kernels.norm2(b)[..., None]))

    def normalized(self) -> Quaternion:
        r"""Return ``q / |q|``, the unit quaternion of the same rotation.

        Returns
        -------
        Quaternion

        Raises
        ------
        ValueError
            For the zero quaternion.

        See Also
        --------
        Quaternion.norm : :math:`|q|`.

        Notes
        -----
        .. math:: \hat q = \frac{q}{|q|}

        Notebook 05_quaternion_algebra derives it.

        Examples
        --------
        >>> import rotlib as rl
        >>> rl.Quaternion(0, 3, 0, 4).normalized()
        Quaternion(s=0, u=(0.6, 0, 0.8))
        """
        return Quaternion._wrap(self._unit_array("normalise"))

    def _unit_array(self, what: str) -> NDArray[np.float64]:
        """Compute q / |q| for any finite non-zero q (rescaled first: no under- or overflow)."""
        b = self._rescaled(what)
        return kernels.unit(b)

    def exp(self) -> Quaternion:
        r"""Quaternion exponential :math:`e^{(s,u)} = e^s(\cos|u|, \sin|u|\,u/|u|)`.

        ``Quaternion(0, *(theta / 2 * a)).exp()`` is the rotation about unit a by theta.

        Returns
        -------
        Quaternion

        See Also
        --------
        Quaternion.log : The inverse, for vector parts of length < π.
        Quaternion.__pow__ : ``q ** t = exp(t log q)``.

        Notes
        -----
        Notebook 05_quaternion_algebra derives it.

        Examples
        --------
        >>> import numpy as np, rotlib as rl
        >>> q = rl.Quaternion(0, 0, 0, np.pi / 4).exp()  # theta / 2 = pi / 4 about z
        >>> np.allclose(q.to_matrix(), rl.rot_z(np.pi / 2))
        True
        """
        with np.errstate(over="ignore", invalid="ignore"):
            out = kernels.exp(self._a)
        return Quaternion._wrap(_finite(out, "exp(q)"))

    def _log_array(self, what: str) -> NDArray[np.float64]:
        """Compute log q on q / m (m its largest |component|), plus ln m: exact for any size."""
        b = self._rescaled(what)
        out = kernels.log(b)
        out[..., 0] += np.log(kernels.max_abs(self._a))
        return out

    def log(self) -> Quaternion:
        r"""Principal logarithm :math:`\log q = (\ln|q|, \alpha\,u/|u|)`.

        Here :math:`\alpha = \operatorname{atan2}(|u|, s)`, the half angle of the rotation.

        Inverse of :meth:`exp` for vector parts of length < pi.

        Returns
        -------
        Quaternion

        Raises
        ------
        ValueError
            For the zero quaternion.

        See Also
        --------
        Quaternion.exp : The inverse.
        Quaternion.to_axis_angle : Axis and angle, the vector part of the log read off.

        Notes
        -----
        Notebook 05_quaternion_algebra derives it.

        Examples
        --------
        >>> import numpy as np, rotlib as rl
        >>> q = rl.Quaternion.from_axis_angle([1, 0, 0], 0.5)
        >>> np.round(q.log().array, 12)  # (0, theta / 2 * a)
        array([0.  , 0.25, 0.  , 0.  ])
        """
        return Quaternion._wrap(self._log_array("take the logarithm"))

    # --- rotations ----------------------------------------------------------------------------

    def rotate(self, vec: ArrayLike) -> NDArray[np.float64]:
        r"""Rotate vectors: the vector part of :math:`q\,(0, v)\,q^{-1}` (or :math:`q(0,v)q^*`).

        Parameters
        ----------
        vec : array_like, shape (..., 3)
            Broadcasts against the quaternion batch.

        Returns
        -------
        ndarray, shape (..., 3)

        See Also
        --------
        Quaternion.to_matrix : The matrix of the same rotation, for many vectors at once.
        rotlib.rodrigues : The same rotation from an axis and an angle.

        Notes
        -----
        The lecture expands the product to
        :math:`(s^2 - u\cdot u)v + 2(u\cdot v)u + 2s\,u\times v`, which is computed here as
        :math:`v + s\,t + u\times t` with :math:`t = 2u\times v` (fewer operations, same value for
        a unit q). A non-unit q rotates like ``q.normalized()``.

        Notebook 06_rotation_by_quaternions derives it.

        Examples
        --------
        >>> import numpy as np, rotlib as rl
        >>> q = rl.Quaternion.from_axis_angle([1, 1, 1], 2 * np.pi / 3)  # x -> y -> z -> x
        >>> np.allclose(q.rotate([[1, 0, 0], [0, 1, 0]]), [[0, 1, 0], [0, 0, 1]])
        True
        """
        vv = v.as_vectors(vec, "vec")
        try:
            np.broadcast_shapes(self.shape, vv.shape[:-1])
        except ValueError:
            self._require_nonzero("rotate")  # a zero quaternion is reported first
            v.batch_shape(quaternion=self.shape, vec=vv.shape[:-1])
        # the kernel checks |q|^2 as it goes (no separate pass over the batch)
        return self._apply(kernels.rotate, "rotate", vv)

    def to_matrix(self) -> NDArray[np.float64]:
        r"""Rotation matrix :math:`R = I + 2s[u]_\times + 2[u]_\times^2` (for a unit q).

        A non-unit q gives the matrix of ``q.normalized()``; the zero quaternion raises ValueError.

        Returns
        -------
        ndarray, shape (..., 3, 3)

        See Also
        --------
        Quaternion.from_matrix : The way back.
        Quaternion.rotate : Rotate vectors without forming the matrix.

        Notes
        -----
        Notebook 06_rotation_by_quaternions derives it.

        Examples
        --------
        >>> import numpy as np, rotlib as rl
        >>> q = rl.Quaternion.from_axis_angle([0, 1, 0], 0.7)
        >>> np.allclose(q.to_matrix(), rl.rot_y(0.7))
        True
        """
        # the kernel checks |q|^2 as it goes (no separate pass over the batch)
        return self._apply(kernels.to_matrix, "make a rotation matrix")

    def to_axis_angle(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        r"""Axis and angle of the rotation: :math:`q/|q| = (\cos\frac\theta2, \sin\frac\theta2\,a)`.

        Returns
        -------
        axis : ndarray, shape (..., 3)
            Always a unit vector (``(1, 0, 0)`` for the identity, whose axis is arbitrary).
        angle : ndarray, shape (...)
            θ in [0, 2π]: ``Quaternion.from_axis_angle(axis, angle)`` gives back ``q / |q|``
            itself, not only the same rotation. So q gives (a, θ) and -q, the same rotation,
            gives (-a, 2π - θ) (the double cover); θ > π exactly when s < 0.
            ``rotlib.matrix_to_axis_angle`` returns θ in [0, π] instead: a matrix has no sign
            to keep.

        See Also
        --------
        Quaternion.from_axis_angle : The way back.
        rotlib.matrix_to_axis_angle : The same for a matrix, with θ in [0, π].

        Notes
        -----
        .. math:: \theta = 2\operatorname{atan2}(|u|, s), \qquad a = \frac{u}{|u|}

        (atan2 is accurate at 0, near 0 and at π, where arccos(s) is not.)
        Notebook 06_rotation_by_quaternions derives it and shows the double cover with it.

        Examples
        --------
        >>> import numpy as np, rotlib as rl
        >>> axis, angle = rl.Quaternion(np.cos(0.3), 0, np.sin(0.3), 0).to_axis_angle()
        >>> axis, round(float(angle), 12)
        (array([0., 1., 0.]), 0.6)
        """
        self._require_nonzero("find an axis and angle")
        return kernels.to_axis_angle(self._a)

    def to_euler(self, seq: str) -> NDArray[np.float64]:
        """Euler / Tait-Bryan angles of this rotation; see :func:`rotlib.matrix_to_euler`.

        Parameters
        ----------
        seq : str
            One of :data:`rotlib.EULER_SEQUENCES` (upper case intrinsic, lower case extrinsic).

        Returns
        -------
        ndarray, shape (..., 3)
            The angles, in the ranges and with the gimbal-lock rule of
            :func:`rotlib.matrix_to_euler`.

        See Also
        --------
        Quaternion.from_euler : The way back.
        rotlib.matrix_to_euler : The same from a matrix.

        Notes
        -----
        Notebook 06_rotation_by_quaternions derives it.

        Examples
        --------
        >>> import numpy as np, rotlib as rl
        >>> q = rl.Quaternion.from_euler([0.1, 0.2, 0.3], "zyx")
        >>> np.round(q.to_euler("zyx"), 12)
        array([0.1, 0.2, 0.3])
        """
        from .euler import _matrix_to_euler_array

        self._require_nonzero("find Euler angles")
        return _matrix_to_euler_array(self._apply(kernels.to_matrix, "find Euler angles"), seq)

    def angle_to(self, other: Quaternion) -> NDArray[np.float64] | float:
        r"""Angle (in [0, pi]) of the rotation taking `other` to `self`: a rotation distance.

        For unit q, p at the angle φ on the sphere :math:`S^3` (:math:`\cos\varphi = q\cdot p`) the
        rotation :math:`q p^*` turns by 2φ; choosing the sign of p nearest q (q and -q are the same
        rotation) makes it the short way, so ``q.angle_to(-q) == 0``.

        Parameters
        ----------
        other : Quaternion
            Broadcasts against this batch.

        Returns
        -------
        float or ndarray, shape (...)
            A plain ``float`` for a single pair.

        See Also
        --------
        Quaternion.dot : The 4-D dot product, :math:`\cos\varphi` for unit quaternions.

        Notes
        -----
        With :math:`|q - p| = 2\sin\frac\varphi2` and :math:`|q + p| = 2\cos\frac\varphi2`:

        .. math:: \angle(q, p) = 4\operatorname{atan2}\big(\min(|q - p|, |q + p|),
                  \max(|q - p|, |q + p|)\big) \in [0, \pi]

        (atan2 rather than arccos of the dot product: accurate for near and far rotations.)
        Non-unit quaternions are normalised first. Notebook 09_which_representation uses it.
        """
        if not isinstance(other, Quaternion):
            raise TypeError(f"angle_to takes a Quaternion, got {type(other).__name__}")
        v.batch_shape(q=self.shape, other=other.shape)
        a = self._unit_array("measure an angle")
        b = other._unit_array("measure an angle")
        diff, summ = kernels.norm(a - b), kernels.norm(a + b)
        d, e = np.minimum(diff, summ), np.maximum(diff, summ)
        ang = 4.0 * np.arctan2(d, e)
        return float(ang) if ang.ndim == 0 else ang

    # --- display ------------------------------------------------------------------------------

    def __repr__(self) -> str:
        """``Quaternion(s=..., u=(...))``, or ``Quaternion.from_array(...)`` for a batch."""
        if self.shape == ():
            s, x, y, z = (_fmt(c) for c in self._a)
            return f"Quaternion(s={s}, u=({x}, {y}, {z}))"
        prefix = "Quaternion.from_array("
        body = np.array2string(
            self._a, precision=6, suppress_small=True, separator=", ", prefix=prefix
        )
        return f"Quaternion.from_array({body})"

    def __str__(self) -> str:
        """``s + xi + yj + zk`` for a single quaternion, the repr for a batch."""
        if self.shape == ():
            s, x, y, z = self._a
            return f"{_fmt(s)} {_signed(x)}i {_signed(y)}j {_signed(z)}k"
        return repr(self)

    def _repr_latex_(self) -> str | None:
        if self.shape != ():
            return None
        s, x, y, z = self._a
        return f"$q = {_fmt(s)} {_signed(x)}\\,i {_signed(y)}\\,j {_signed(z)}\\,k$"


def _finite(out: NDArray[np.float64], what: str) -> NDArray[np.float64]:
    """`out` if every entry is finite; else the ValueError of a result beyond float64's range."""
    if not np.isfinite(out).all():
        raise ValueError(
            f"{what} overflows: the result is larger than float64 can hold (about 1.8e308)"
        )
    return out


def _zero_quaternion(what: str) -> ValueError:
    return ValueError(
        f"cannot {what}: the zero quaternion (0, 0) has no inverse and is no rotation"
    )


def _fmt(c: float) -> str:
    """Six significant digits; |c| < 1e-12 (rounding noise such as cos(pi/2)) shows as 0."""
    c = float(c)
    if abs(c) < 1e-12:
        return "0"
    return f"{c:.6g}"


def _signed(c: float) -> str:
    c = float(c)
    return f"- {_fmt(-c)}" if c < 0 else f"+ {_fmt(c)}"
