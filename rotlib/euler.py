r"""Euler angles and Tait-Bryan angles, all 12 sequences, intrinsic and extrinsic.

Conventions
-----------
A sequence is a three-letter string (all 24 are in :data:`rotlib.EULER_SEQUENCES`):

* **upper case = intrinsic**, about the axes of the rotating frame: ``'ZXZ'`` with angles
  :math:`(\alpha, \beta, \gamma)` is the lecture's "rotate about :math:`Z_0` by α, then about the
  new :math:`X_1` by β, then about the new :math:`Z_2` by γ", i.e.
  :math:`R(\gamma, Z_2)\,R(\beta, X_1)\,R(\alpha, Z_0) = R_z(\alpha)\,R_x(\beta)\,R_z(\gamma)`;
* **lower case = extrinsic**, about the fixed world axes: ``'zxz'`` is
  :math:`R_z(\gamma)\,R_x(\beta)\,R_z(\alpha)`: α about z first, then β about x, then γ about z.

So an intrinsic sequence equals the extrinsic one with the axes *and* the angles reversed:
``euler_to_matrix([a, b, c], 'ZYX') == euler_to_matrix([c, b, a], 'xyz')``. This is the rule of
``scipy.spatial.transform.Rotation``.

*Proper Euler* sequences repeat the first axis (``ZXZ``, ``XYX``, ...); *Tait-Bryan* sequences use
three different axes (``ZYX`` is yaw, pitch, roll). Recovered angles lie in:

* α, γ in [-π, π];
* β in [0, π] for proper Euler angles, in [-π/2, π/2] for Tait-Bryan angles.

Gimbal lock
-----------
When β = 0 or π (proper Euler) or β = ±π/2 (Tait-Bryan), the first and third rotations turn about
the same line, so only the sum or the difference of α and γ is determined. Then
:func:`matrix_to_euler` issues a :class:`GimbalLockWarning`, **sets γ (the third angle) to 0**,
and puts the whole turn about that line into α: the returned angles still reproduce the matrix.

Notebooks 02_euler_angles (proper Euler angles, gimbal lock) and 03_tait_bryan derive the
matrices and the formulas that read the angles back.
"""

from __future__ import annotations

import warnings

import numpy as np
from numpy.typing import ArrayLike, NDArray

from . import _kernels as kernels
from . import _validate as v
from ._conventions import EULER_SEQUENCES, Sequence, parse_sequence
from ._tolerances import GIMBAL_LOCK_TOL  # noqa: F401  (the lock threshold, documented there)

__all__ = ["EULER_SEQUENCES", "GimbalLockWarning", "euler_to_matrix", "matrix_to_euler"]


class GimbalLockWarning(UserWarning):
    """Issued by :func:`matrix_to_euler` when the middle angle locks the outer two together.

    Examples
    --------
    >>> import warnings, rotlib as rl
    >>> R = rl.euler_to_matrix([0.3, 0.0, 0.2], "ZXZ")  # beta = 0: z and Z coincide
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always")
    ...     angles = rl.matrix_to_euler(R, "ZXZ")
    >>> caught[0].category is rl.GimbalLockWarning
    True
    """


def _euler_to_quaternion_array(angles: ArrayLike, seq: str) -> NDArray[np.float64]:
    """Check the angles and multiply the three elementary quaternions (one kernel pass)."""
    sq = parse_sequence(seq)
    return kernels.euler_to_quaternion(v.as_euler_angles(angles), sq)


def euler_to_matrix(angles: ArrayLike, seq: str) -> NDArray[np.float64]:
    r"""Rotation matrix of Euler or Tait-Bryan angles.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        :math:`(\alpha, \beta, \gamma)` in radians, in the order the rotations are applied.
    seq : str
        One of the 24 sequences in :data:`rotlib.EULER_SEQUENCES`: upper case intrinsic,
        lower case extrinsic (see the module docstring).

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Raises
    ------
    ValueError
        For an invalid sequence (the message lists the valid ones) or angles of the wrong shape.

    See Also
    --------
    matrix_to_euler : The way back.
    rotlib.Quaternion.from_euler : The quaternion of the same rotation.
    rotlib.sym.euler_to_matrix : The same product in SymPy.

    Notes
    -----
    The lecture's ZXZ example: :math:`R(\gamma, Z_2) R(\beta, X_1) R(\alpha, Z_0) =
    R_z(\alpha) R_x(\beta) R_z(\gamma)`, which is ``euler_to_matrix([alpha, beta, gamma], 'ZXZ')``.
    Computed through the product of the three elementary quaternions, then
    :math:`R = I + 2s[u]_\times + 2[u]_\times^2`. Derived in notebooks 02_euler_angles and
    03_tait_bryan.

    Examples
    --------
    >>> import numpy as np, rotlib as rl
    >>> a, b, c = 0.3, 0.2, 0.1
    >>> R = rl.euler_to_matrix([a, b, c], "ZXZ")
    >>> np.allclose(R, rl.rot_z(a) @ rl.rot_x(b) @ rl.rot_z(c))
    True
    >>> np.allclose(R, rl.euler_to_matrix([a, b, c], "zxz"))  # extrinsic: another rotation
    False
    >>> np.allclose(rl.euler_to_matrix([a, b, c], "ZYX"), rl.euler_to_matrix([c, b, a], "xyz"))
    True
    """
    return kernels.to_matrix(_euler_to_quaternion_array(angles, seq))


def _matrix_to_euler_array(
    M: NDArray[np.float64], seq: str, warn: bool = True
) -> NDArray[np.float64]:
    sq = parse_sequence(seq)
    angles, locked = kernels.matrix_to_euler(M, sq)
    if warn and np.any(locked):
        _warn_lock(sq, angles[..., 1][locked], int(np.count_nonzero(locked)), locked.size)
    return angles


def _warn_lock(sq: Sequence, betas: NDArray[np.float64], n_locked: int, n_total: int) -> None:
    if sq.proper:
        values = sorted({"0" if abs(b) < 1 else "pi" for b in np.atleast_1d(betas)})
    else:
        values = sorted({"pi/2" if b > 0 else "-pi/2" for b in np.atleast_1d(betas)})
    where = "" if n_total == 1 else f" ({n_locked} of {n_total} rotations)"
    warnings.warn(
        f"gimbal lock in sequence {sq.name!r}: the middle angle beta = {' or '.join(values)}"
        f"{where}, so the first and third rotations turn about the same line and only the sum "
        "or difference of alpha and gamma is determined; gamma was set to 0 and alpha carries "
        "the whole turn (the angles still reproduce the matrix)",
        GimbalLockWarning,
        stacklevel=4,  # _warn_lock <- _matrix_to_euler_array <- the public function <- caller
    )


def matrix_to_euler(R: ArrayLike, seq: str) -> NDArray[np.float64]:
    r"""Euler or Tait-Bryan angles of rotation matrices.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        Rotation matrices (orthogonal within 1e-6, determinant +1).
    seq : str
        One of :data:`rotlib.EULER_SEQUENCES` (upper case intrinsic, lower case extrinsic).

    Returns
    -------
    ndarray, shape (..., 3)
        :math:`(\alpha, \beta, \gamma)` with α, γ in [-π, π] and β in [0, π] (proper Euler) or
        [-π/2, π/2] (Tait-Bryan), such that ``euler_to_matrix(angles, seq)`` is `R`.

    Warns
    -----
    GimbalLockWarning
        If β is (within :data:`GIMBAL_LOCK_TOL`) 0 or π for proper Euler angles, ±π/2 for
        Tait-Bryan angles. Then γ is set to 0 and α carries the whole turn about the locked line.

    Raises
    ------
    ValueError
        For an invalid sequence, a wrong shape, or a matrix that is not a rotation.

    See Also
    --------
    euler_to_matrix : The way back.
    rotlib.Quaternion.to_euler : The same from a quaternion.

    Notes
    -----
    For the lecture's ZXZ: :math:`\beta = \operatorname{atan2}(\sqrt{R_{20}^2 + R_{21}^2}, R_{22})`,
    :math:`\alpha = \operatorname{atan2}(R_{02}, -R_{12})`,
    :math:`\gamma = \operatorname{atan2}(R_{20}, R_{21})`;
    the other sequences permute the indices and signs. β uses atan2 rather than arccos, which is
    accurate also near 0 and π. A matrix that is a rotation only within the tolerance (printed to
    7 decimals, float32) is first replaced by the nearest rotation (see
    ``Quaternion.from_matrix``). Derived in notebooks 02_euler_angles and 03_tait_bryan.

    Examples
    --------
    >>> import numpy as np, rotlib as rl
    >>> R = rl.euler_to_matrix([0.5, 1.0, -2.0], "ZXZ")
    >>> np.round(rl.matrix_to_euler(R, "ZXZ"), 12)
    array([ 0.5,  1. , -2. ])
    >>> import warnings
    >>> with warnings.catch_warnings(record=True) as caught:
    ...     warnings.simplefilter("always")
    ...     locked = rl.matrix_to_euler(rl.euler_to_matrix([0.5, 0.0, 0.25], "ZXZ"), "ZXZ")
    >>> np.round(locked, 12), caught[0].category.__name__
    (array([0.75, 0.  , 0.  ]), 'GimbalLockWarning')
    """
    M = v.as_matrices(R, "R")
    parse_sequence(seq)
    inexact = v.check_rotation_matrices(M, "R")  # rotations only within the tolerance
    return _matrix_to_euler_array(kernels.nearest_rotation(M, inexact), seq)


def gimbal_map(angles: ArrayLike, seq: str) -> NDArray[np.float64]:
    r"""Gimbal map of notebook 02: the matrix whose columns are the three rotation axes.

    For an intrinsic sequence *ijk* (proper Euler or Tait-Bryan) with angles
    :math:`(\alpha, \beta, \gamma)` the columns are, in world coordinates, the first axis
    :math:`e_i`, the second axis after the first turn :math:`R_i(\alpha) e_j`, and the third axis
    after the first two turns :math:`R_i(\alpha) R_j(\beta) e_k`. Ring rates
    :math:`(\dot\alpha, \dot\beta, \dot\gamma)` of a gimbal turn the body about
    :math:`J (\dot\alpha, \dot\beta, \dot\gamma)^T`.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        :math:`(\alpha, \beta, \gamma)` in radians.
    seq : str
        An intrinsic (upper-case) sequence such as ``'ZYX'`` or ``'ZXZ'``.

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Raises
    ------
    ValueError
        For an extrinsic (lower-case) or invalid sequence, or angles of the wrong shape.

    See Also
    --------
    euler_to_matrix : the rotation of the same angles.
    matrix_to_euler : reads the angles back; it warns where this map is singular.

    Notes
    -----
    J is singular exactly at the gimbal lock: its smallest singular value is
    :math:`\sqrt{1 - |\cos\beta|}` for proper Euler angles and :math:`\sqrt{1 - |\sin\beta|}` for
    Tait-Bryan angles (notebooks 02, 03). ``rotlib.plot``'s Euler explorer reads it out, and
    ``rotlib.plot.gimbal_map`` is this function.

    Examples
    --------
    >>> import numpy as np
    >>> from rotlib.euler import gimbal_map
    >>> bool(np.allclose(gimbal_map([0.0, 0.0, 0.0], "ZYX"), [[0, 0, 1], [0, 1, 0], [1, 0, 0]]))
    True
    >>> round(float(np.linalg.det(gimbal_map([0.3, np.pi / 2, 0.1], "ZYX"))), 12)  # locked
    0.0
    """
    sq = parse_sequence(seq)
    if not sq.intrinsic:
        raise ValueError(f"gimbal_map needs an intrinsic (upper-case) sequence, got {seq!r}")
    i, j, k = sq.axes
    ang = np.asarray(v.as_euler_angles(angles), dtype=float)
    R1 = kernels.elementary_rotation(i, ang[..., 0])
    R12 = R1 @ kernels.elementary_rotation(j, ang[..., 1])
    first = np.broadcast_to(np.eye(3)[:, i], R1.shape[:-1])
    return np.stack([first, R1[..., :, j], R12[..., :, k]], axis=-1)
