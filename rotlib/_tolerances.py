"""Every acceptance tolerance of rotlib, named, in one place, each with its reason.

An *acceptance* tolerance decides a verdict: whether an input is taken as a rotation or a unit
quaternion, whether a matrix counts as gimbal-locked, whether a student's answer is right, or
right but rounded. Change one here and every check that means the same thing follows.

What is *not* here: the speed settings and the points where a kernel switches to a safer formula
(block sizes, ``NEAR_LOCK``, ``EXACT_ROTATION``, ...); they change no verdict beyond rounding and
live in :mod:`rotlib._kernels.tuning`.

As a rule a deviation equal to the tolerance is still accepted (``error <= TOL`` passes,
``error > TOL`` is refused), and the tests "is this (nearly) zero" are strict (``length <
ZERO_CHORD``, ``|sin β| < GIMBAL_LOCK_TOL``, ``length < ROUNDING`` mean zero).
tests/test_tolerances.py tests each constant just below, at and just above its value, and pins the
values (the notebooks' stored outputs were made with them).

=====================  =======  ===========================================================
constant               value    what it decides
=====================  =======  ===========================================================
``UNIT_ATOL``          1e-6     a quaternion or axis given as unit is unit (|n - 1| <= it)
``ORTHOGONALITY_ATOL`` 1e-6     a matrix is a rotation (every entry of R^T R - I <= it)
``GIMBAL_LOCK_TOL``    1e-9     the middle Euler angle is at its lock (|sin β| or |cos β| < it)
``ZERO_CHORD``         1e-12    a lerp chord is the zero vector (its length < it)
``ATOL``               1e-9     an exercise's answer is right (every entry within it)
``TYPED``              1e-6     an answer typed from printed digits matches (right or a slip)
``CLOSE``              1e-2     a wrong answer is the right one rounded by hand
``ROUNDING``           1e-12    two numbers of size about 1 differ only by float rounding
=====================  =======  ===========================================================
"""

from __future__ import annotations

__all__ = [
    "ATOL",
    "CLOSE",
    "GIMBAL_LOCK_TOL",
    "ORTHOGONALITY_ATOL",
    "ROUNDING",
    "TYPED",
    "UNIT_ATOL",
    "ZERO_CHORD",
]

# --- the library's input checks -----------------------------------------------------------------

UNIT_ATOL = 1e-6
"""How far from 1 the norm of a 'unit' quaternion or vector may be before it is rejected.

Loose enough for a quaternion printed to 7 decimals or stored in float32 (whose rounding leaves
|q| - 1 near 1e-7), tight enough that a forgotten normalisation (|q| = 1.01) is caught."""

ORTHOGONALITY_ATOL = 1e-6
"""How far ``R.T @ R`` may be from the identity before a matrix is rejected as no rotation.

The one tolerance of every rotation-matrix test in rotlib (``is_rotation_matrix``,
``frame_to_matrix``, every conversion from a matrix, and the exercises' checks that a matrix is
a rotation): loose enough for float32 matrices and for matrices printed to 7 decimals, tight
enough to catch a wrong entry."""

GIMBAL_LOCK_TOL = 1e-9
r"""A matrix counts as gimbal-locked when the middle angle is within about this distance (in
radians) of its locking value (:math:`|\sin\beta|` resp. :math:`|\cos\beta|` below it). Closer
than this, the angles are still computed, but α and γ separately carry no information: the
entries they are read from are rounding noise of size 1e-16 / 1e-9 relative to the signal.
The exercises of notebook 02 use the same threshold to say "R is gimbal-locked"."""

ZERO_CHORD = 1e-12
"""A lerp chord (nlerp, axis-angle lerp) shorter than this is the zero vector: no direction.

The chord of two unit vectors has length 2 cos(Ω/2) at the middle; below 1e-12 the direction of
the chord is rounding noise (each entry carries an error near 1e-16), so normalising it would
return a random axis. Such inputs are refused with a ValueError."""

# --- the exercises' verdicts (rotlib.exercises) -------------------------------------------------

ATOL = 1e-9
"""An exercise's answer is right when every entry is within this of the expected value.

The expected values are computed in float64 with a few operations (errors near 1e-15); a student
who types exact expressions (``np.cos(np.pi / 8)``) or computes with numpy lands there too. 1e-9
leaves a margin of a million, and a hand-rounded answer (off by at least 1e-6 or so) is not
taken as right: it gets the "round to more digits" line of :data:`CLOSE`."""

TYPED = 1e-6
"""An answer typed from printed numbers (numpy prints 8 significant digits) matches.

Used where the exercise shows numbers the student may copy, and to recognise a *named slip* (a
forgotten half angle, the scalar written last, degrees for radians, ...): each slip's value is
computed exactly, but the student's may be copied from a printout. The slips of one exercise are
much farther apart than this (at least 1e-2), so none is mistaken for another."""

CLOSE = 1e-2
"""A wrong answer this near the right one (every entry) is the right one rounded by hand.

Two decimals (0.71 for √½, off by 3e-3) is the coarsest rounding a student types; the answer then
gets "Close: round to more digits" instead of a diagnosis of a slip. The slips the checkers name
differ from the right answer by much more (a sign, a factor 2, a swapped component: at least
0.1 in the exercises), so none of them is called "close"; notebook 06's checkers recognise a slip
within CLOSE too (a slip, rounded by hand). One value for every exercise: notebook 06 used 1e-3
before, which called 0.71 for √½ a wrong length instead of a rounding."""

ROUNDING = 1e-12
"""Two numbers of size about 1 that differ by less than this differ only by float rounding.

For the exercises' tests "is this zero" (the length of a direction, an imaginary part left by
numpy) and "is this angle on the boundary of its range" (β = π/2 computed as 1.5707963267948968):
a few hundred units in the last place of 1.0, and far below any difference a student means."""
