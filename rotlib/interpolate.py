r"""Interpolating rotations: lerp, nlerp, slerp, and the lecture's two axis-angle schemes.

For unit quaternions :math:`q_0, q_1` at angle :math:`\Omega` apart on the unit sphere in
:math:`\mathbb R^4` (:math:`\cos\Omega = q_0\cdot q_1`):

* **lerp** :math:`(1-t)q_0 + tq_1` is a chord, not a rotation (its norm dips below 1);
* **nlerp** normalises the chord: the right path, but not at constant speed;
* **slerp** :math:`\frac{\sin(1-t)\Omega}{\sin\Omega}q_0 + \frac{\sin t\Omega}{\sin\Omega}q_1`
  follows the great arc at constant angular speed. It equals the lecture's
  :math:`\Delta q(t)\,q_0` with :math:`\Delta q = q_1 q_0^*`.

Because q and -q are the same rotation, ``shortest=True`` first flips :math:`q_1` when
:math:`q_0\cdot q_1 < 0`, so the rotation goes the short way (at most 180 degrees).
Notebook 07_interpolation derives these (the lecture's axis-angle schemes: 04_axis_angle).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _kernels as kernels
from . import _validate as v
from .quaternion import Quaternion

__all__ = ["axis_angle_lerp", "axis_angle_slerp", "lerp", "nlerp", "slerp", "slerp_vectors"]


def _as_quaternion_array(q: Quaternion, name: str) -> NDArray[np.float64]:
    """Return ``q.array``; TypeError naming `name` if `q` is no Quaternion (an untyped caller)."""
    if isinstance(q, Quaternion):
        return q.array
    raise TypeError(f"{name} must be a rotlib.Quaternion, got {type(q).__name__}")


def _unit_quaternions(q: Quaternion, name: str) -> NDArray[np.float64]:
    a = _as_quaternion_array(q, name)
    v.check_unit_rows(a, name)
    return a


def _t_array(t: ArrayLike) -> NDArray[np.float64]:
    return v.as_float_array(t, "t")


def lerp(q0: Quaternion, q1: Quaternion, t: ArrayLike) -> Quaternion:
    r"""Linear interpolation :math:`(1-t)\,q_0 + t\,q_1`, not normalised.

    Shows what goes wrong without normalisation: the result leaves the unit sphere.

    Parameters
    ----------
    q0, q1 : Quaternion
        The endpoints, at t = 0 and t = 1.
    t : float or array_like
        Broadcasts against the quaternions' batch shape.

    Returns
    -------
    Quaternion
        Not unit quaternions: inside the unit sphere between the endpoints.

    See Also
    --------
    nlerp : The chord normalised.
    slerp : The great arc at constant speed.

    Notes
    -----
    .. math:: \operatorname{lerp}(q_0, q_1, t) = (1-t)\,q_0 + t\,q_1,
              \qquad |\operatorname{lerp}| \le 1

    Notebook 07_interpolation derives it.

    Examples
    --------
    >>> import numpy as np, rotlib as rl
    >>> q0, q1 = rl.Quaternion.identity(), rl.Quaternion.from_axis_angle([0, 0, 1], np.pi)
    >>> round(rl.lerp(q0, q1, 0.5).norm(), 6)
    0.707107
    """
    a0 = _as_quaternion_array(q0, "q0")
    a1 = _as_quaternion_array(q1, "q1")
    tt = _t_array(t)
    v.batch_shape(q0=a0.shape[:-1], q1=a1.shape[:-1], t=tt.shape)
    tt = tt[..., None]
    return Quaternion._wrap((1.0 - tt) * a0 + tt * a1)


def nlerp(q0: Quaternion, q1: Quaternion, t: ArrayLike, shortest: bool = True) -> Quaternion:
    r"""Normalised linear interpolation :math:`\frac{(1-t)q_0 + tq_1}{|(1-t)q_0 + tq_1|}`.

    The lecture's quaternion "lerp": on the right great arc, but faster in the middle than at
    the ends.

    Parameters
    ----------
    q0, q1 : Quaternion
        Unit quaternions.
    t : float or array_like
        Broadcasts against the quaternions' batch shape.
    shortest : bool, default True
        Flip q1 to -q1 (the same rotation) when :math:`q_0\cdot q_1 < 0`.

    Returns
    -------
    Quaternion
        Unit quaternions.

    Raises
    ------
    ValueError
        If the chord passes through 0 (q1 = -q0 at t = 1/2 with ``shortest=False``): the lecture's
        "the result is not defined when = 0".

    See Also
    --------
    lerp : The chord, not normalised.
    slerp : The same path at constant speed.

    Notes
    -----
    .. math:: \operatorname{nlerp}(q_0, q_1, t) = \frac{(1-t)q_0 + tq_1}{|(1-t)q_0 + tq_1|}

    Notebook 07_interpolation derives it.

    Examples
    --------
    >>> import numpy as np, rotlib as rl
    >>> q0, q1 = rl.Quaternion.identity(), rl.Quaternion.from_axis_angle([0, 0, 1], np.pi / 2)
    >>> np.allclose(rl.nlerp(q0, q1, 0.5).array, rl.slerp(q0, q1, 0.5).array)  # by symmetry
    True
    """
    a0 = _unit_quaternions(q0, "q0")
    a1 = _unit_quaternions(q1, "q1")
    tt = _t_array(t)
    v.batch_shape(q0=a0.shape[:-1], q1=a1.shape[:-1], t=tt.shape)
    if v.check_flag(shortest, "shortest"):
        a1 = a1 * np.where(kernels.dot(a0, a1) < 0, -1.0, 1.0)[..., None]  # q1 -> -q1
    tt = tt[..., None]
    chord = (1.0 - tt) * a0 + tt * a1
    n = kernels.norm(chord)
    if np.any(n < kernels.ZERO_CHORD):
        raise ValueError(
            "nlerp is undefined here: (1-t) q0 + t q1 = 0 (q1 = -q0 at t = 1/2); "
            "use shortest=True or slerp"
        )
    return Quaternion._wrap(chord / n[..., None])


def slerp(q0: Quaternion, q1: Quaternion, t: ArrayLike, shortest: bool = True) -> Quaternion:
    r"""Spherical linear interpolation of unit quaternions, at constant angular speed.

    Parameters
    ----------
    q0, q1 : Quaternion
        Unit quaternions (norm 1 within 1e-6), broadcasting against each other.
    t : float or array_like
        Broadcasts against the batch shape: one pair at many t, many pairs at one t, or both.
        Values outside [0, 1] extrapolate along the same great circle.
    shortest : bool, default True
        Flip q1 when :math:`q_0\cdot q_1 < 0`, so the rotation takes the short way.

    Returns
    -------
    Quaternion
        Unit quaternions, ``q0`` at t = 0 and ``q1`` (or ``-q1``) at t = 1.

    See Also
    --------
    nlerp, lerp : The chord, normalised or not.
    slerp_vectors : The same formula for unit 3-vectors.
    axis_angle_slerp : The lecture's axis-angle scheme.
    rotlib.Quaternion.__pow__ : :math:`(q_1 q_0^*)^t q_0`, the same curve.

    Notes
    -----
    .. math:: \operatorname{slerp}(q_0, q_1, t) = \frac{\sin(1-t)\Omega}{\sin\Omega}q_0
              + \frac{\sin t\Omega}{\sin\Omega}q_1, \qquad \cos\Omega = q_0\cdot q_1

    Ω/2 is computed as :math:`\arctan(|q_1 - q_0| / |q_1 + q_0|)` and the weights from
    :math:`\tan(t\,\Omega/2)` by the half-angle identities (no sine is evaluated), so equal and
    nearly equal endpoints are exact (the weights tend to 1 - t, t), and antipodal ones (only
    with ``shortest=False``) follow a fixed perpendicular great circle.
    Notebook 07_interpolation derives it, and that it equals :math:`(q_1 q_0^*)^t q_0`.

    Examples
    --------
    >>> import numpy as np, rotlib as rl
    >>> q0 = rl.Quaternion.identity()
    >>> q1 = rl.Quaternion.from_axis_angle([0, 0, 1], np.pi / 2)
    >>> axis, angle = rl.slerp(q0, q1, 0.5).to_axis_angle()
    >>> np.round(axis, 12), round(float(angle), 12)  # half of 90 degrees
    (array([0., 0., 1.]), 0.785398163397)
    >>> rl.slerp(q0, q1, np.linspace(0, 1, 5)).shape
    (5,)
    """
    a0 = _unit_quaternions(q0, "q0")
    a1 = _unit_quaternions(q1, "q1")
    shortest = v.check_flag(shortest, "shortest")
    tt = _t_array(t)
    v.batch_shape(q0=a0.shape[:-1], q1=a1.shape[:-1], t=tt.shape)
    # sin((1-t)Ω)/sin Ω q0 + sin(tΩ)/sin Ω q1 with cos Ω = q0·q1 (and q1 -> -q1 if q0·q1 < 0)
    return Quaternion._wrap(kernels.slerp(a0, a1, tt, shortest=shortest))


def slerp_vectors(u: ArrayLike, w: ArrayLike, t: ArrayLike) -> NDArray[np.float64]:
    r"""Spherical linear interpolation of unit 3-vectors (the lecture's first slerp slide).

    .. math:: w(t) = \frac{\sin(1-t)\theta}{\sin\theta}u + \frac{\sin t\theta}{\sin\theta}w

    Parameters
    ----------
    u, w : array_like, shape (..., 3)
        Unit vectors (norm 1 within 1e-6).
    t : float or array_like
        Broadcasts against the vectors' batch shape.

    Returns
    -------
    ndarray, shape (..., 3)
        Unit vectors at angle tθ from u, in the plane of u and w. For w = -u the plane is not
        unique; a fixed perpendicular is used.

    See Also
    --------
    slerp : The same formula for unit quaternions.
    axis_angle_slerp : Uses it for the axis.

    Notes
    -----
    Notebook 07_interpolation derives it.

    Examples
    --------
    >>> import numpy as np, rotlib as rl
    >>> np.round(rl.slerp_vectors([1, 0, 0], [0, 1, 0], 0.5), 6)
    array([0.707107, 0.707107, 0.      ])
    """
    a0 = v.as_vectors(u, "u")
    a1 = v.as_vectors(w, "w")
    v.check_unit_rows(a0, "u", "vector")
    v.check_unit_rows(a1, "w", "vector")
    tt = _t_array(t)
    v.batch_shape(u=a0.shape[:-1], w=a1.shape[:-1], t=tt.shape)
    return kernels.slerp(a0, a1, tt)  # sin((1-t)θ)/sin θ u + sin(tθ)/sin θ w, cos θ = u·w


def _axis_angle_endpoints(
    axis0: ArrayLike, angle0: ArrayLike, axis1: ArrayLike, angle1: ArrayLike, t: ArrayLike
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Check the inputs: unit axes a, b, the blended angle (1 - t) phi + t psi, t as an array."""
    a = v.unit_axes(axis0, "axis0")
    b = v.unit_axes(axis1, "axis1")
    phi = v.as_angles(angle0, "angle0")
    psi = v.as_angles(angle1, "angle1")
    tt = _t_array(t)
    v.batch_shape(
        axis0=a.shape[:-1], angle0=phi.shape, axis1=b.shape[:-1], angle1=psi.shape, t=tt.shape
    )
    return a, b, (1.0 - tt) * phi + tt * psi, tt


def axis_angle_lerp(
    axis0: ArrayLike, angle0: ArrayLike, axis1: ArrayLike, angle1: ArrayLike, t: ArrayLike
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    r"""Axis-angle lerp of the lecture: blend the angles and the axes linearly.

    .. math:: R\Big((1-t)\varphi + t\psi,\; \frac{(1-t)a + tb}{|(1-t)a + tb|}\Big)


    Kept to show its flaws: the axis sweeps at non-constant speed, and for b = -a the blend
    passes through the zero vector ("the result is not defined when = 0").

    Parameters
    ----------
    axis0, axis1 : array_like, shape (..., 3)
        Axes a, b (normalised here).
    angle0, angle1 : float or array_like
        Angles φ, ψ in radians.
    t : float or array_like
        Broadcasts against the batch shape of the axes and angles.

    Returns
    -------
    axis : ndarray, shape (..., 3)
        The normalised blend of the axes.
    angle : ndarray, shape (...)
        :math:`(1-t)\varphi + t\psi`.

    Raises
    ------
    ValueError
        Where :math:`(1-t)a + tb = 0`.

    See Also
    --------
    axis_angle_slerp : The axis slerped instead.
    slerp : Quaternion slerp, which fixes both schemes.

    Notes
    -----
    Notebook 04_axis_angle derives it.

    Examples
    --------
    >>> import numpy as np, rotlib as rl
    >>> axis, angle = rl.axis_angle_lerp([1, 0, 0], 0.0, [0, 1, 0], 1.0, 0.5)
    >>> np.round(axis, 6), float(angle)
    (array([0.707107, 0.707107, 0.      ]), 0.5)
    """
    a, b, angle, tt = _axis_angle_endpoints(axis0, angle0, axis1, angle1, t)
    blend = (1.0 - tt)[..., None] * a + tt[..., None] * b
    n = kernels.norm(blend)
    if np.any(n < kernels.ZERO_CHORD):
        raise ValueError("axis_angle_lerp is undefined here: (1-t) a + t b = 0 (opposite axes)")
    return blend / n[..., None], angle


def axis_angle_slerp(
    axis0: ArrayLike, angle0: ArrayLike, axis1: ArrayLike, angle1: ArrayLike, t: ArrayLike
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    r"""Axis-angle slerp of the lecture: angle :math:`(1-t)\varphi + t\psi`, axis slerped.

    .. math:: R\Big((1-t)\varphi + t\psi,\; \frac{\sin(1-t)\theta}{\sin\theta}a
              + \frac{\sin t\theta}{\sin\theta}b\Big), \qquad \cos\theta = a\cdot b

    The axis now moves at constant speed, but the rotation as a whole still does not (the
    angle and the axis are blended separately); quaternion slerp fixes that.

    Parameters and returns as in :func:`axis_angle_lerp`.

    See Also
    --------
    axis_angle_lerp : The axis blended linearly.
    slerp_vectors : The slerp of the axis.
    slerp : Quaternion slerp, at constant speed as a whole.

    Notes
    -----
    Notebook 04_axis_angle derives it.

    Examples
    --------
    >>> import numpy as np, rotlib as rl
    >>> axis, angle = rl.axis_angle_slerp([1, 0, 0], 0.0, [0, 1, 0], 1.0, 0.5)
    >>> np.round(axis, 6), float(angle)
    (array([0.707107, 0.707107, 0.      ]), 0.5)
    """
    a, b, angle, tt = _axis_angle_endpoints(axis0, angle0, axis1, angle1, t)
    return kernels.slerp(a, b, tt), angle  # the axis slerped as a unit vector
