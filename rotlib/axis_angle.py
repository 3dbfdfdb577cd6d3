r"""Axis-angle: Rodrigues' formula, its matrix form, and the way back.

A rotation by the angle θ about the unit axis a (right-hand rule) moves a vector v to

.. math:: v' = \cos\theta\, v + (1 - \cos\theta)(a\cdot v)\,a + \sin\theta\, a\times v

(Rodrigues' formula), whose matrix is

.. math:: R(\theta, a) = I + \sin\theta\,[a]_\times + (1 - \cos\theta)\,[a]_\times^2 .

Notebook 04_axis_angle derives both, step by step.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _kernels as kernels
from . import _validate as v

__all__ = ["axis_angle_to_matrix", "matrix_to_axis_angle", "rodrigues"]


def rodrigues(vec: ArrayLike, axis: ArrayLike, angle: ArrayLike) -> NDArray[np.float64]:
    r"""Rotate vectors about an axis by an angle, with Rodrigues' formula.

    Parameters
    ----------
    vec : array_like, shape (..., 3)
        The vectors v to rotate.
    axis : array_like, shape (..., 3)
        The axis a; normalised here (a zero axis raises ValueError).
    angle : float or array_like, shape (...)
        θ in radians. All three broadcast together.

    Returns
    -------
    ndarray, shape (..., 3)

    See Also
    --------
    axis_angle_to_matrix : The matrix of the same rotation.
    rotlib.Quaternion.rotate : The same rotation through a quaternion.
    rotlib.sym.rodrigues : The same formula in SymPy.

    Notes
    -----
    .. math:: v' = \cos\theta\, v + (1 - \cos\theta)(a\cdot v)\,a + \sin\theta\, a\times v

    The lecture proves it by splitting v into :math:`v_a = (a\cdot v)a` along the axis and
    :math:`v_\perp = v - v_a`, rotating only :math:`v_\perp` in its plane (notebook 04).

    Notebook 04_axis_angle derives it.

    Examples
    --------
    >>> import numpy as np, rotlib as rl
    >>> np.round(rl.rodrigues([1, 0, 0], [0, 0, 1], np.pi / 2), 12)
    array([0., 1., 0.])
    """
    vv = v.as_vectors(vec, "vec")
    a = v.unit_axes(axis, "axis")
    th = v.as_angles(angle, "angle")
    v.batch_shape(vec=vv.shape[:-1], axis=a.shape[:-1], angle=th.shape)
    c, s, a_dot_v = np.cos(th)[..., None], np.sin(th)[..., None], kernels.dot(a, vv)[..., None]
    return c * vv + (1.0 - c) * a_dot_v * a + s * np.cross(a, vv)


def axis_angle_to_matrix(axis: ArrayLike, angle: ArrayLike) -> NDArray[np.float64]:
    r"""Rotation matrix of an axis and an angle.

    .. math:: R(\theta, a) = I + \sin\theta\,[a]_\times + (1-\cos\theta)\,[a]_\times^2

    Parameters
    ----------
    axis : array_like, shape (..., 3)
        Rotation axis a; a non-unit axis is normalised, a zero axis raises ValueError.
    angle : float or array_like, shape (...)
        θ in radians (right-hand rule about a).

    Returns
    -------
    ndarray, shape (..., 3, 3)

    See Also
    --------
    matrix_to_axis_angle : The way back, with θ in [0, π].
    rodrigues : The same rotation applied to vectors.
    rotlib.Quaternion.from_axis_angle : The quaternion of the same rotation.

    Notes
    -----
    Written out, with :math:`c = \cos\theta`, :math:`s = \sin\theta`:
    :math:`R = cI + (1 - c)\,aa^T + s[a]_\times`, which is what is computed.

    Notebook 04_axis_angle derives it.

    Examples
    --------
    >>> import numpy as np, rotlib as rl
    >>> np.allclose(rl.axis_angle_to_matrix([0, 0, 5], 0.4), rl.rot_z(0.4))
    True
    """
    a = v.unit_axes(axis, "axis")
    th = v.as_angles(angle, "angle")
    v.batch_shape(axis=a.shape[:-1], angle=th.shape)
    return kernels.axis_angle_matrix(a, th)  # cos θ I + (1 - cos θ) a a^T + sin θ [a]x


def matrix_to_axis_angle(R: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    r"""Axis and angle of rotation matrices, with the angle in [0, π].

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Rotation matrices (orthogonal within 1e-6, determinant +1).

    Returns
    -------
    axis : ndarray, shape (..., 3)
        Always a unit vector. For the identity any axis is right; ``(1, 0, 0)`` is returned.
        At exactly π, a and -a are the same rotation; the one returned is the one
        ``Quaternion.from_matrix`` picks.
    angle : ndarray, shape (...)
        θ in [0, π]: a matrix is a rotation, not one of its two quaternions, so it has one
        angle, the shorter way round. (``Quaternion.to_axis_angle`` gives θ in [0, 2π] instead:
        q and -q are different quaternions, with (a, θ) and (-a, 2π - θ); notebook
        06_rotation_by_quaternions shows that double cover with it.)

    See Also
    --------
    axis_angle_to_matrix : The way back.
    rotlib.Quaternion.to_axis_angle : The same from a quaternion, with θ in [0, 2π].

    Notes
    -----
    The textbook way, :math:`\cos\theta = (\operatorname{tr}R - 1)/2` and
    :math:`[a]_\times = (R - R^T)/(2\sin\theta)`, fails at θ = π (0/0) and loses precision near 0
    and π. Here R goes to its unit quaternion first (``Quaternion.from_matrix``: accurate
    everywhere, the nearest rotation for a matrix that is one only within the tolerance), whose
    :math:`s \ge 0` makes :math:`\theta = 2\operatorname{atan2}(|u|, s) \le \pi`.
    Notebook 04_axis_angle.

    Examples
    --------
    >>> import numpy as np, rotlib as rl
    >>> axis, angle = rl.matrix_to_axis_angle(rl.rot_y(np.pi))
    >>> axis, round(float(angle), 12)
    (array([0., 1., 0.]), 3.141592653590)
    """
    M = v.as_matrices(R, "R")
    inexact = v.check_rotation_matrices(M, "R")  # rotations only within the tolerance
    return kernels.to_axis_angle(kernels.from_matrix(M, inexact))  # s >= 0, so θ <= π
