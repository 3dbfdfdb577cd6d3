"""Rotation matrices: elementary rotations, the cross-product matrix, frames.

Conventions (see :mod:`rotlib`): active rotations of column vectors, ``v_world = R @ v_body``.
The columns of ``R`` are the body frame's basis vectors i, j, k written in world coordinates,
which is what the lecture means by "R transforms vectors to world space"; ``R.T`` (= ``R^-1``)
transforms them back. Derived in notebook 01_rotation_matrix (the cross-product matrix in
04_axis_angle).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _kernels as kernels
from . import _validate as v

__all__ = ["frame_to_matrix", "is_rotation_matrix", "rot_axis", "rot_x", "rot_y", "rot_z", "skew"]


def rot_axis(axis: int, angle: ArrayLike) -> NDArray[np.float64]:
    r"""Rotation by `angle` about the coordinate axis with index `axis` (0 = x, 1 = y, 2 = z).

    The one function behind :func:`rot_x`, :func:`rot_y` and :func:`rot_z` (and, through the
    same table of entries, behind ``rotlib.sym.rot_axis``): with j, k the next two axes in
    cyclic order, :math:`R_{jj} = R_{kk} = \cos\varphi`, :math:`R_{kj} = \sin\varphi = -R_{jk}`,
    :math:`R_{ii} = 1`. Notebook 01_rotation_matrix.

    Parameters
    ----------
    axis : {0, 1, 2}
        The coordinate axis: 0 (x), 1 (y) or 2 (z); a bool or a float is a TypeError.
    angle : float or array_like, shape (...)
        Angle in radians (right-hand rule about the axis).

    Returns
    -------
    ndarray, shape (..., 3, 3)

    See Also
    --------
    rot_x, rot_y, rot_z : The three cases, with their matrices written out.
    rotlib.axis_angle_to_matrix : Rotation about any axis.

    Examples
    --------
    >>> import numpy as np, rotlib as rl
    >>> np.allclose(rl.rot_axis(2, 0.3), rl.rot_z(0.3))
    True
    """
    axis = v.check_index(axis, "axis", (0, 1, 2), "0 (x), 1 (y) or 2 (z)")
    return kernels.elementary_rotation(axis, v.as_angles(angle, "angle"))


def rot_x(angle: ArrayLike) -> NDArray[np.float64]:
    r"""Rotation matrix about the x axis.

    Parameters
    ----------
    angle : float or array_like, shape (...)
        Angle in radians; positive turns y towards z (right-hand rule).

    Returns
    -------
    ndarray, shape (..., 3, 3)

    See Also
    --------
    rot_y, rot_z, rot_axis : The other coordinate axes.

    Notes
    -----
    .. math:: R(\varphi, x) = \begin{pmatrix}1&0&0\\0&\cos\varphi&-\sin\varphi\\
              0&\sin\varphi&\cos\varphi\end{pmatrix}

    Notebook 01_rotation_matrix derives it.

    Examples
    --------
    >>> import numpy as np, rotlib as rl
    >>> np.round(rl.rot_x(np.pi / 2) @ [0, 1, 0], 12)
    array([0., 0., 1.])
    """
    return rot_axis(0, angle)


def rot_y(angle: ArrayLike) -> NDArray[np.float64]:
    r"""Rotation matrix about the y axis.

    Parameters
    ----------
    angle : float or array_like, shape (...)
        Angle in radians; positive turns z towards x.

    Returns
    -------
    ndarray, shape (..., 3, 3)

    See Also
    --------
    rot_x, rot_z, rot_axis : The other coordinate axes.

    Notes
    -----
    .. math:: R(\varphi, y) = \begin{pmatrix}\cos\varphi&0&\sin\varphi\\0&1&0\\
              -\sin\varphi&0&\cos\varphi\end{pmatrix}

    Notebook 01_rotation_matrix derives it.

    Examples
    --------
    >>> import numpy as np, rotlib as rl
    >>> np.round(rl.rot_y(np.pi / 2) @ [0, 0, 1], 12)
    array([1., 0., 0.])
    """
    return rot_axis(1, angle)


def rot_z(angle: ArrayLike) -> NDArray[np.float64]:
    r"""Rotation matrix about the z axis.

    Parameters
    ----------
    angle : float or array_like, shape (...)
        Angle in radians; positive turns x towards y.

    Returns
    -------
    ndarray, shape (..., 3, 3)

    See Also
    --------
    rot_x, rot_y, rot_axis : The other coordinate axes.

    Notes
    -----
    .. math:: R(\varphi, z) = \begin{pmatrix}\cos\varphi&-\sin\varphi&0\\
              \sin\varphi&\cos\varphi&0\\0&0&1\end{pmatrix}

    Notebook 01_rotation_matrix derives it.

    Examples
    --------
    >>> import numpy as np, rotlib as rl
    >>> rl.rot_z([0.0, np.pi]).shape
    (2, 3, 3)
    >>> np.round(rl.rot_z(np.pi / 2) @ [1, 0, 0], 12)
    array([0., 1., 0.])
    """
    return rot_axis(2, angle)


def skew(vec: ArrayLike) -> NDArray[np.float64]:
    r"""Cross-product matrix :math:`[u]_\times`, so that ``skew(u) @ w == cross(u, w)``.

    Parameters
    ----------
    vec : array_like, shape (..., 3)
        The vector u.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        Antisymmetric: ``skew(u).T == -skew(u)``.

    See Also
    --------
    rotlib.axis_angle_to_matrix : :math:`I + \sin\theta\,[a]_\times + (1-\cos\theta)[a]_\times^2`.
    rotlib.sym.skew : The same matrix in SymPy.

    Notes
    -----
    .. math:: [u]_\times = \begin{pmatrix}0&-u_z&u_y\\u_z&0&-u_x\\-u_y&u_x&0\end{pmatrix}

    (The lecture's slide prints this matrix with wrong entries; notebook 04_axis_angle shows the
    erratum.)

    Examples
    --------
    >>> import numpy as np, rotlib as rl
    >>> u, w = np.array([1.0, 2.0, 3.0]), np.array([-1.0, 0.5, 2.0])
    >>> np.allclose(rl.skew(u) @ w, np.cross(u, w))
    True
    """
    return kernels.skew(v.as_vectors(vec, "vec"))


def is_rotation_matrix(
    R: ArrayLike, atol: float = v.ORTHOGONALITY_ATOL
) -> NDArray[np.bool_] | bool:
    r"""Whether `R` is a rotation matrix: :math:`R^T R = I` within `atol` and :math:`\det R > 0`.

    The same test as every conversion from a matrix applies (see ``rotlib``'s conventions), so a
    matrix this accepts, the conversions accept.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
    atol : float, default 1e-6
        Largest allowed entry of :math:`|R^T R - I|`. The determinant of such a matrix is
        :math:`\pm 1` to within about ``3 * atol``; its sign decides (a reflection, det = -1, is
        never accepted, whatever `atol`).

    Returns
    -------
    bool or ndarray of bool, shape (...)
        A plain ``bool`` for a single matrix.

    Raises
    ------
    ValueError
        If `R` does not have shape (..., 3, 3), has NaN/inf entries, or `atol` is negative.

    See Also
    --------
    frame_to_matrix : The same test on a frame's basis vectors.
    rotlib.Quaternion.from_matrix : A conversion that applies the test.

    Notes
    -----
    Notebook 01_rotation_matrix derives it.

    Examples
    --------
    >>> import numpy as np, rotlib as rl
    >>> rl.is_rotation_matrix(rl.rot_z(0.4) @ rl.rot_x(1.0))
    True
    >>> rl.is_rotation_matrix(np.diag([1.0, 1.0, -1.0]))  # a reflection
    False
    >>> rl.is_rotation_matrix(rl.rot_z(0.4).astype(np.float32))  # float32 rounding is fine
    True
    """
    result = v.is_rotation(v.as_matrices(R, "R"), v.check_tolerance(atol))
    return bool(result) if result.ndim == 0 else result


def frame_to_matrix(
    i: ArrayLike, j: ArrayLike, k: ArrayLike, atol: float = v.ORTHOGONALITY_ATOL
) -> NDArray[np.float64]:
    r"""Rotation matrix whose columns are the frame's basis vectors `i`, `j`, `k`.

    This is the lecture's first slide: a frame with orthonormal basis vectors i, j, k (written
    in world coordinates) *is* the rotation ``R = [i j k]`` that takes body coordinates to world
    coordinates.

    Parameters
    ----------
    i, j, k : array_like, shape (..., 3)
        The frame's basis vectors in world coordinates.
    atol : float, default 1e-6
        Tolerance of the orthonormality check, the same as :func:`is_rotation_matrix`'s.

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Raises
    ------
    ValueError
        If the vectors are not orthonormal or form a left-handed frame (``i x j = -k``).

    See Also
    --------
    is_rotation_matrix : The same test on a matrix.

    Notes
    -----
    .. math:: R = \begin{pmatrix} i & j & k \end{pmatrix}, \qquad v_{world} = R\,v_{body}

    Notebook 01_rotation_matrix derives it.

    Examples
    --------
    >>> import numpy as np, rotlib as rl
    >>> R = rl.frame_to_matrix([0, 1, 0], [-1, 0, 0], [0, 0, 1])
    >>> np.allclose(R, rl.rot_z(np.pi / 2))
    True
    """
    cols = [v.as_vectors(x, name) for x, name in ((i, "i"), (j, "j"), (k, "k"))]
    R = np.stack(np.broadcast_arrays(*cols), axis=-1)
    tol = v.check_tolerance(atol)
    err, det = v.rotation_errors(R)
    if np.any(err > tol):
        raise ValueError(
            f"i, j, k must be orthonormal (unit length, pairwise perpendicular) within {tol:g}"
        )
    if np.any(det <= 0):
        raise ValueError("i, j, k form a left-handed frame (i x j = -k); expected i x j = k")
    return R
