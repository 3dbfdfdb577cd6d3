r"""rotlib: 3-D rotations and quaternions for the course "Rotations and quaternions" (PA199).

Every notebook of the course computes with this library; ``rotlib.sym`` is its symbolic twin
(SymPy) and ``rotlib.plot`` draws the figures (matplotlib). ``import rotlib`` loads numpy only.

Conventions
-----------
These hold everywhere in rotlib, rotlib.sym and the notebooks:

* **Right-handed frames, active rotations, column vectors.** A rotation matrix R turns a vector
  in place: ``v_world = R @ v_body``. The columns of R are the body frame's axes i, j, k written
  in world coordinates: R transforms vectors "to world space", ``R.T == inv(R)`` "from world
  space". Composition ``R2 @ R1`` applies R1 first.
* **Angles in radians**, positive by the right-hand rule about the axis.
* **Quaternions scalar first**, ``(s, x, y, z)``, as the lecture writes :math:`q = (s, u)`;
  Hamilton's rule :math:`i^2 = j^2 = k^2 = ijk = -1`, so :math:`ij = k`. The unit quaternion
  :math:`(\cos\frac\theta2, \sin\frac\theta2\,a)` is the rotation by θ about the unit axis a,
  :math:`v \mapsto q\,(0, v)\,q^*`; q and -q are the same rotation.
* **Euler and Tait-Bryan sequences** are three-letter strings, upper case = intrinsic (about the
  rotating axes), lower case = extrinsic (about the fixed axes), the rule of
  ``scipy.spatial.transform``. The lecture's :math:`R(\gamma, Z_2) R(\beta, X_1) R(\alpha, Z_0)`
  is ``euler_to_matrix([alpha, beta, gamma], 'ZXZ')``. All 24 strings are in
  :data:`EULER_SEQUENCES`.
* **A rotation matrix** is a real 3x3 matrix with :math:`R^T R = I` (every entry within 1e-6)
  and :math:`\det R > 0`: one test, the same in ``is_rotation_matrix``, ``frame_to_matrix`` and
  every conversion from a matrix (float32 matrices and matrices printed to 7 decimals pass; a
  reflection never does).
  Such a matrix that is a rotation only within the tolerance is converted (to a quaternion,
  axis-angle or Euler angles) as the *nearest* rotation, as scipy does.
* **Axis and angle.** ``Quaternion.to_axis_angle`` returns θ in [0, 2π] (q gives (a, θ), -q
  gives (-a, 2π - θ), the same rotation: the double cover); ``matrix_to_axis_angle`` returns θ
  in [0, π].
* **Batches.** Every function broadcasts over leading axes: vectors ``(..., 3)``, quaternions
  ``(..., 4)``, matrices ``(..., 3, 3)``. One rotation is the shape-``()`` case of the same code.
* **Bad input** raises ``TypeError`` (wrong kind of object) or ``ValueError`` (wrong shape,
  NaN/inf, zero axis, zero quaternion, no rotation matrix, unknown option), saying what is
  expected. Inputs are never modified.
* **Types.** The signatures say the same: inputs are ``numpy.typing.ArrayLike`` (a number, a
  list, a tuple, an array), results ``NDArray[np.float64]`` (or a plain ``float`` where the
  docstring says so); the package ships ``py.typed``, so type checkers and editors read them.

Where each part is derived
--------------------------
``matrices`` in notebook 01_rotation_matrix; ``euler`` in 02_euler_angles and 03_tait_bryan;
``axis_angle`` (and the axis-angle interpolations) in 04_axis_angle; ``Quaternion``'s algebra in
05_quaternion_algebra and its rotations and conversions in 06_rotation_by_quaternions;
``interpolate`` in 07_interpolation; ``calculus`` in 08_quaternion_derivative; the comparison
of all representations (and ``Quaternion.angle_to``) in 09_which_representation. Every public
function's docstring states its formula and names its notebook. The fast numerics behind them
live in the private package ``rotlib._kernels``.

Examples
--------
>>> import numpy as np, rotlib as rl
>>> q = rl.Quaternion.from_axis_angle([0, 0, 1], np.pi / 2)
>>> np.allclose(q.to_matrix(), rl.rot_z(np.pi / 2))
True
"""

import types as _types

from ._conventions import EULER_SEQUENCES, PROPER_EULER_SEQUENCES, TAIT_BRYAN_SEQUENCES
from .axis_angle import axis_angle_to_matrix, matrix_to_axis_angle, rodrigues
from .calculus import angular_velocity, integrate_angular_velocity, quaternion_derivative
from .euler import GimbalLockWarning, euler_to_matrix, matrix_to_euler
from .interpolate import axis_angle_lerp, axis_angle_slerp, lerp, nlerp, slerp, slerp_vectors
from .matrices import frame_to_matrix, is_rotation_matrix, rot_axis, rot_x, rot_y, rot_z, skew
from .quaternion import Quaternion

__version__ = "0.1.0"

__all__ = [
    "EULER_SEQUENCES",
    "PROPER_EULER_SEQUENCES",
    "TAIT_BRYAN_SEQUENCES",
    "GimbalLockWarning",
    "Quaternion",
    "angular_velocity",
    "axis_angle_lerp",
    "axis_angle_slerp",
    "axis_angle_to_matrix",
    "euler_to_matrix",
    "frame_to_matrix",
    "integrate_angular_velocity",
    "is_rotation_matrix",
    "lerp",
    "matrix_to_axis_angle",
    "matrix_to_euler",
    "nlerp",
    "quaternion_derivative",
    "rodrigues",
    "rot_axis",
    "rot_x",
    "rot_y",
    "rot_z",
    "skew",
    "slerp",
    "slerp_vectors",
]


def __getattr__(name: str) -> _types.ModuleType:
    # rotlib.sym / rotlib.plot / rotlib.exercises load SymPy or matplotlib: only on first use
    # (rotlib.verify, the notebooks' one-line checks, needs numpy only but is not API of the maths)
    if name in ("sym", "plot", "exercises", "verify"):
        import importlib

        return importlib.import_module(f"{__name__}.{name}")
    raise AttributeError(f"module 'rotlib' has no attribute {name!r}")
