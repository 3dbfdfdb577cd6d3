"""rotlib's engine room: every blockwise kernel, scratch buffer and tuning constant.

The public modules (``rotlib.quaternion``, ``rotlib.euler``, ...) read like the lecture: each
function checks its input at the boundary (``rotlib._validate``), states the formula, and calls
one function of this package, which computes it fast on plain float arrays and checks nothing.

=====================  ========================================================================
module                 what it holds
=====================  ========================================================================
``tuning``             every block size and threshold, named (BLOCK, MATRIX_BLOCK, SCAN_ROWS, ..)
``blocks``             :func:`blockwise`, the one loop that walks a batch in cache-sized blocks
``quat``               the Hamilton product (one Cayley-Dickson product), norms, rotate, q <-> R
                       (Markley's branch method and the nearest rotation), axis-angle, exp, log,
                       and cos/sin of a half angle through tan(a/4)
``matrix``             elementary rotations, the cross-product matrix, the axis-angle matrix
``euler``              Euler / Tait-Bryan angles -> quaternion, matrix -> angles (gimbal lock)
``slerp``              slerp of unit quaternions and unit vectors (tan half angles, antipodes)
``scan``               the exponential integrator: step rotations and their prefix scan
``checks``             finiteness, unit norms and orthogonality/determinant, measured fast
=====================  ========================================================================

Students: nothing here is needed to understand the mathematics; it is what makes a million
rotations take milliseconds in pure numpy. Start with ``blocks`` (the layout idea), then
``quat.cd_product`` (why a quaternion product is four complex products).
"""

from .._tolerances import ZERO_CHORD
from .blocks import ZeroNormError, blockwise
from .checks import all_finite, norm2_within, rotation_errors
from .euler import euler_to_quaternion, matrix_to_euler
from .matrix import add_skew, axis_angle_matrix, elementary_rotation, skew
from .quat import (
    conj,
    dot,
    exp,
    from_axis_angle,
    from_matrix,
    log,
    max_abs,
    mul,
    nearest_quaternion,
    nearest_rotation,
    norm,
    norm2,
    rotate,
    scaled_norm,
    to_axis_angle,
    to_matrix,
    unit,
)
from .scan import integrate_exp
from .slerp import slerp

__all__ = [
    "ZERO_CHORD",
    "ZeroNormError",
    "add_skew",
    "all_finite",
    "axis_angle_matrix",
    "blockwise",
    "conj",
    "dot",
    "elementary_rotation",
    "euler_to_quaternion",
    "exp",
    "from_axis_angle",
    "from_matrix",
    "integrate_exp",
    "log",
    "matrix_to_euler",
    "max_abs",
    "mul",
    "nearest_quaternion",
    "nearest_rotation",
    "norm",
    "norm2",
    "norm2_within",
    "rotate",
    "rotation_errors",
    "scaled_norm",
    "skew",
    "slerp",
    "to_axis_angle",
    "to_matrix",
    "unit",
]
