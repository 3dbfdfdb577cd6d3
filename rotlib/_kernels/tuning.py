"""Every tuning constant of the kernels, named, in one place.

None of these changes a result beyond rounding; they decide how a batch is cut into pieces
(block sizes) and where a formula switches to a safer form (thresholds). The tolerances that
decide a *verdict* (``UNIT_ATOL``, ``ORTHOGONALITY_ATOL``, ``GIMBAL_LOCK_TOL``, ``ZERO_CHORD``,
the exercises' ``ATOL`` and ``CLOSE``) are policy, not tuning, and live in
``rotlib._tolerances``.
"""

from __future__ import annotations

# --- block sizes -------------------------------------------------------------------------------

BLOCK = 4096
"""Rows per block in :func:`rotlib._kernels.blocks.blockwise`: 4096 quaternions are 128 KiB per
operand, so a block's operands, output and a dozen one-column scratch buffers (32 KiB each) fit in
a 2 MiB L2 cache."""

MATRIX_BLOCK = 2 * BLOCK
"""Rows per block of quaternion -> matrix, whose linear part is one matrix product (BLAS): the
product is more efficient on more rows; past about 10^4 rows OpenBLAS starts threads, which
cost more than they bring on two cores (benchmarks/findings.md)."""

ROTATE_BLOCK = 4 * BLOCK
"""Rows per block of rotating vectors: 40 short passes per block, so numpy's fixed cost per
call (about a microsecond) decides, and longer blocks win although a block with its scratch
(about 3 MiB) no longer fits in L2 (benchmarks/findings.md)."""

SMALL_NORM = 4 * BLOCK
"""Arrays of at most this many numbers get |a|^2 from one ``einsum`` call; larger ones block by
block (one einsum over a large strided array is slow)."""

FINITE_BY_SUM = 4096
"""Arrays of more than this many numbers are first tested for NaN/inf through their sum (one fast
pass; see ``rotlib._kernels.checks.all_finite``); smaller ones entry by entry at once."""

SCAN_ROWS = 32
"""Steps per block (L) of the blocked prefix scan of ``rotlib._kernels.scan``."""

SHORT_SCAN = 4096
"""Scans of at most this many quaternions use Hillis-Steele rounds instead of blocks."""

CHUNK = 8192
"""About this many quaternions per temporary array while the scan computes steps or finishes
blocks."""

# --- where a formula switches to a safer form --------------------------------------------------

NORM2_MIN, NORM2_MAX = 1e-290, 1e290
"""A kernel that divides by |q|^2 stops (ZeroNormError) outside this range, where squaring the
components has under- or overflowed; the caller retries on rescaled rows."""

NEAR_LOCK = 1e-2
"""Below this |sin β| (proper Euler) or |cos β| (Tait-Bryan), ``matrix_to_euler`` reads the third
angle from the residual rotation instead of from two small matrix entries."""

ANTIPODAL_SIN = 1e-12
"""Slerp endpoints with sin Ω below this, on the far side (Ω near π), count as antipodal: the great
circle through them is not unique, and a fixed perpendicular one is taken."""

EXACT_ROTATION = 1e-12
"""A matrix whose ``R^T R`` is within this of I (every entry) is a rotation to rounding: its
quaternion is read off by Markley's branch method. An accepted matrix farther from orthogonal
(printed to 7 decimals, float32) gets the quaternion of the nearest rotation (an eigenvector)."""

MIN_RATE = 1e-150
"""|ω| is clamped to at least this in the exponential step, so that ω = 0 needs no special case."""

TINY_TAN = 1e-150
"""Slerp clamps tan(Ω/2) to at least this (and |a1 + a0|^2 too): for equal endpoints the weights
then come out as exactly 1 - t and t (tan(t x) = t x at x = 1e-150), with no 0/0; squared it is
still a normal float."""
