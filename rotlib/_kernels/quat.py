"""Quaternion kernels on plain float arrays of shape ``(..., 4)``, scalar first.

No input checking here (that happens once, in ``rotlib._validate``, at the public functions).

The Hamilton product as two complex products
--------------------------------------------
The float64 array ``(s, x, y, z)`` viewed as complex128 is the pair of complex numbers
``z1 = s + x i``, ``z2 = y + z i`` (no copy), and ``q = z1 + z2 j`` (Cayley-Dickson). Since
``j w = conj(w) j`` for complex w,

    (a1 + a2 j)(b1 + b2 j) = (a1 b1 - a2 conj(b2)) + (a1 b2 + a2 conj(b1)) j,

four complex multiplications, each one numpy call doing four real multiplications and two
additions: 8 passes over a block instead of 28 real ones. :func:`cd_product` is the one
implementation; the batch product :func:`mul` and the prefix scan of ``rotlib._kernels.scan``
both call it.

Matrices
--------
The nine entries of R are fixed linear combinations of the ten products ``s^2, x^2, ..., y z``
(and the ten entries of Markley's matrix K are linear combinations of the nine entries of R), so
one ``np.matmul`` (BLAS) per block computes them all and writes the output rows in order.

Kernels that divide by ``|q|^2`` check it on the way (:class:`~.blocks.ZeroNormError`), so the
public methods need no separate pass over the batch for that check.
"""

from __future__ import annotations

import numpy as np

from .blocks import blockwise, check_norm2, linear_map
from .tuning import MATRIX_BLOCK, ROTATE_BLOCK, SMALL_NORM

_mul, _add, _sub = np.multiply, np.add, np.subtract


# --- the Hamilton product ----------------------------------------------------------------------


def cd_product(o1, o2, a1, a2, b1, b2, tmp):
    """``o1 + o2 j = (a1 + a2 j)(b1 + b2 j) = (a1 b1 - a2 conj(b2)) + (a1 b2 + a2 conj(b1)) j``.

    On complex arrays that broadcast against each other. Each output is written only after the
    last read of the inputs it may share memory with, so `o` may be `a` or `b`, or overlap them
    (a scan's shifted views). `tmp`: three complex scratch arrays of the result's shape.
    """
    t, u, w = tmp
    _times_conj(a2, b1, u)  # a2 conj(b1)
    _mul(a1, b2, out=t)
    _times_conj(a2, b2, w)  # a2 conj(b2): a2 and b2 are not read again
    _add(t, u, out=o2)
    _mul(a1, b1, out=t)
    _sub(t, w, out=o1)


def _times_conj(a, b, out):
    """``out = a conj(b)``; conj is taken on b's own shape when b is broadcast (smaller)."""
    if b.shape == out.shape:
        np.conjugate(b, out=out)
        _mul(a, out, out=out)
    else:
        _mul(a, np.conjugate(b), out=out)


def complex_pairs(a: np.ndarray) -> np.ndarray:
    """Quaternions ``(..., 4)`` as complex ``(..., 2)``: ``(s + x i, y + z i)``, a view when the
    components are adjacent (else a copy)."""
    if a.strides[-1] != a.itemsize:
        a = np.ascontiguousarray(a)
    return a.view(np.complex128)


def _mul_block(out, a, b, tmp):
    za, zb, zo = complex_pairs(a), complex_pairs(b), out.view(np.complex128)
    cd_product(zo[:, 0], zo[:, 1], za[:, 0], za[:, 1], zb[:, 0], zb[:, 1], tmp)


def mul(a: np.ndarray, b: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
    """Hamilton product ``(s, u)(t, v) = (st - u.v, sv + tu + u x v)`` of quaternion arrays."""
    scratch = (np.complex128,) * 3
    return blockwise(_mul_block, (4,), (a, 1), (b, 1), scratch=scratch, out=out)


# --- conjugate, norm ---------------------------------------------------------------------------


def conj(a: np.ndarray) -> np.ndarray:
    """``q* = (s, -u)``."""
    out = -a
    out[..., 0] = a[..., 0]
    return out


def norm2(a: np.ndarray) -> np.ndarray:
    """``|a|^2`` along the last axis (quaternions or vectors)."""
    if a.size <= SMALL_NORM:
        return np.einsum("...i,...i->...", a, a)
    return blockwise(_norm2_block, (), (a, 1), scratch=((np.float64, a.shape[-1]),))


def _norm2_block(out, a, tmp):
    (sq,) = tmp
    np.square(a.T, out=sq)  # components as contiguous rows, then summed row by row
    np.add.reduce(sq, axis=0, out=out)


def dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The dot product along the last axis (4-D for quaternions, 3-D for vectors)."""
    return np.einsum("...i,...i->...", a, b)


def norm(a: np.ndarray) -> np.ndarray:
    """``|a|`` along the last axis (no rescaling: for values whose squares neither under- nor
    overflow, such as unit quaternions and rotation axes)."""
    return np.sqrt(norm2(a))


def unit(a: np.ndarray) -> np.ndarray:
    """``a / |a|`` along the last axis (same caveat as :func:`norm`)."""
    return a / norm(a)[..., None]


def scaled_norm(a: np.ndarray) -> np.ndarray:
    """``|a| = m |a / m|`` with m the largest |component|: no under- or overflow in squaring, for
    any finite a (0 for a zero a)."""
    m = max_abs(a)
    with np.errstate(invalid="ignore", divide="ignore"):
        b = np.divide(a, m[..., None], out=np.zeros(a.shape), where=m[..., None] > 0)
    return m * norm(b)


def max_abs(a: np.ndarray, keepdims: bool = False) -> np.ndarray:
    """The largest |component| along the last axis: the scale that makes squaring safe."""
    return np.abs(a).max(axis=-1, keepdims=keepdims)


def _norm2_into(n2, s, x, y, z, t):
    """``n2 = s^2 + x^2 + y^2 + z^2`` (t scratch)."""
    _mul(s, s, out=n2)
    for c in (x, y, z):
        _mul(c, c, out=t)
        _add(n2, t, out=n2)


# --- half angles: cos(a/2) and sin(a/2) through tan(a/4) --------------------------------------


def cos_sin_half(t, c, s):
    """Given ``t = a/4`` (overwritten with tan(a/4)), write ``c = cos(a/2)``, ``s = sin(a/2)``.

    With ``t = tan(a/4)``: ``cos(a/2) = (1 - t^2) / (1 + t^2)``, ``sin(a/2) = 2 t / (1 + t^2)``,
    exact identities; numpy's tan is vectorised and several times faster than cos and sin.
    """
    np.tan(t, out=t)
    np.square(t, out=s)
    _sub(1.0, s, out=c)
    _add(1.0, s, out=s)
    np.divide(1.0, s, out=s)
    _mul(c, s, out=c)
    _mul(t, s, out=s)
    _mul(s, 2.0, out=s)


# --- rotating vectors --------------------------------------------------------------------------


def _rotate_block(out, q, vec, tmp):
    C, V, T, k, p, r = tmp  # (4, m), (3, m), (3, m) and three columns
    # the components as contiguous rows (two transposing copies): every pass below then runs
    # on contiguous memory, which numpy's SIMD loops handle several times faster than strides
    np.copyto(C, q.T)
    np.copyto(V, vec.T)
    s, x, y, z = C
    vx, vy, vz = V
    tx, ty, tz = T
    # k = 2 / |q|^2 ;  t = k (u x v) ;  v' = v + s t + u x t   (the vector part of q (0, v) q^-1)
    _norm2_into(k, s, x, y, z, p)
    check_norm2(k)
    np.divide(2.0, k, out=k)
    for t, (a, b, c, d) in ((tx, (y, vz, z, vy)), (ty, (z, vx, x, vz)), (tz, (x, vy, y, vx))):
        _mul(a, b, out=t)
        _mul(c, d, out=p)
        _sub(t, p, out=t)
    _mul(T, k, out=T)  # the three rows in one call
    for o, vc, tc, (a, b, c, d) in (
        (out[:, 0], vx, tx, (y, tz, z, ty)),
        (out[:, 1], vy, ty, (z, tx, x, tz)),
        (out[:, 2], vz, tz, (x, ty, y, tx)),
    ):
        _mul(s, tc, out=p)
        _mul(a, b, out=r)
        _add(p, r, out=p)
        _mul(c, d, out=r)
        _sub(p, r, out=p)
        _add(vc, p, out=o)


def rotate(q: np.ndarray, vec: np.ndarray) -> np.ndarray:
    """Vector part of ``q (0, v) q^-1`` for quaternions (..., 4) and vectors (..., 3).

    Raises ZeroNormError for a zero quaternion."""
    scratch = ((np.float64, 4), (np.float64, 3), (np.float64, 3)) + (np.float64,) * 3
    return blockwise(_rotate_block, (3,), (q, 1), (vec, 1), scratch=scratch, block=ROTATE_BLOCK)


# --- quaternion -> matrix ----------------------------------------------------------------------
# Every entry of R is a quadratic form in q / |q|. With the ten products
#   P = (ss, xx, yy, zz, sx, sy, sz, xy, xz, yz) / |q|^2      (rows of a (10, m) block)
# the nine entries, row by row, are R (m, 9) = P.T @ _R_OF_P (10, 9): one matrix product (BLAS)
# per block, written straight into the contiguous output rows. (Nine sums written column by
# column into the output instead, 20 flops per quaternion against the product's 180, measured
# slower: a strided column write costs three times a contiguous pass, and BLAS writes rows.)
# The components are copied to contiguous rows first, and 1/|q|^2 scales the four squares and
# three of the components (x, y, z)/|q|^2 rather than all ten products.
_SS, _XX, _YY, _ZZ, _SX, _SY, _SZ, _XY, _XZ, _YZ = range(10)
_R_OF_P = linear_map(
    {
        0: {_SS: 1, _XX: 1, _YY: -1, _ZZ: -1},  # R00 = s^2 + x^2 - y^2 - z^2 = 1 - 2 (y^2 + z^2)
        1: {_XY: 2, _SZ: -2},  # R01 = 2 (x y - s z)
        2: {_XZ: 2, _SY: 2},  # R02 = 2 (x z + s y)
        3: {_XY: 2, _SZ: 2},  # R10
        4: {_SS: 1, _XX: -1, _YY: 1, _ZZ: -1},  # R11
        5: {_YZ: 2, _SX: -2},  # R12
        6: {_XZ: 2, _SY: -2},  # R20
        7: {_YZ: 2, _SX: 2},  # R21
        8: {_SS: 1, _XX: -1, _YY: -1, _ZZ: 1},  # R22
    },
    10,
    9,
)


def _to_matrix_block(out, q, tmp):
    C, P, U, r = tmp  # (4, m), (10, m), (3, m), (m,)
    np.copyto(C, q.T)  # the components as contiguous rows
    s, x, y = C[:3]
    np.square(C, out=P[:4])  # ss xx yy zz
    np.add.reduce(P[:4], axis=0, out=r)
    check_norm2(r)
    np.divide(1.0, r, out=r)
    _mul(P[:4], r, out=P[:4])  # the squares over |q|^2
    _mul(C[1:], r, out=U)  # (x, y, z) / |q|^2
    _mul(s, U, out=P[4:7])  # sx sy sz
    _mul(x, U[1:], out=P[7:9])  # xy xz
    _mul(y, U[2], out=P[9])  # yz
    np.matmul(P.T, _R_OF_P, out=out.reshape(-1, 9))


def to_matrix(q: np.ndarray) -> np.ndarray:
    """``I + 2/|q|^2 (s [u]x + [u]x^2)``: the rotation matrix of q (any non-zero norm).

    Raises ZeroNormError for a zero quaternion."""
    scratch = ((np.float64, 4), (np.float64, 10), (np.float64, 3), np.float64)
    return blockwise(_to_matrix_block, (3, 3), (q, 1), scratch=scratch, block=MATRIX_BLOCK)


# --- matrix -> quaternion ----------------------------------------------------------------------
# Markley's matrix: the symmetric 4x4
#   K = [[d0, k01, k02, k03], [k01, d1, k12, k13], [k02, k12, d2, k23], [k03, k13, k23, d3]]
# with d = 1 + (r00 + r11 + r22, r00 - r11 - r22, -r00 + r11 - r22, -r00 - r11 + r22) and
# k01 = r21 - r12, k02 = r02 - r20, k03 = r10 - r01, k12 = r01 + r10, k13 = r02 + r20,
# k23 = r12 + r21. For a rotation, K = 4 q q^T. Its ten distinct entries are 1 (for the d's) plus
# a linear map of the nine entries of R, one matrix product: K (10, m) = _K_OF_R (10, 9) @ R.T.
# For any matrix M, q^T K q = 1 + tr(R(q)^T M) on unit q, so the eigenvector of K's largest
# eigenvalue is the quaternion of the rotation nearest M (Frobenius norm); K is 3 times
# Bar-Itzhack's matrix plus I, which has the same eigenvectors.
_D0, _D1, _D2, _D3, _K01, _K02, _K03, _K12, _K13, _K23 = range(10)
_R00, _R01, _R02, _R10, _R11, _R12, _R20, _R21, _R22 = range(9)
_K_OF_R = linear_map(
    {
        _D0: {_R00: 1, _R11: 1, _R22: 1},
        _D1: {_R00: 1, _R11: -1, _R22: -1},
        _D2: {_R00: -1, _R11: 1, _R22: -1},
        _D3: {_R00: -1, _R11: -1, _R22: 1},
        _K01: {_R21: 1, _R12: -1},
        _K02: {_R02: 1, _R20: -1},
        _K03: {_R10: 1, _R01: -1},
        _K12: {_R01: 1, _R10: 1},
        _K13: {_R02: 1, _R20: 1},
        _K23: {_R12: 1, _R21: 1},
    },
    9,
    10,
).T.copy()
# Row r of K, as indices into those ten entries
_K_ROWS = np.array(
    [
        [_D0, _K01, _K02, _K03],
        [_K01, _D1, _K12, _K13],
        [_K02, _K12, _D2, _K23],
        [_K03, _K13, _K23, _D3],
    ],
    dtype=np.intp,
)


def _from_matrix_block(out, R, tmp):
    K, E, g, a, b = tmp  # (10, m), (4, m), (4, m), (m,), (m,)
    m = out.shape[0]
    np.matmul(_K_OF_R, R.reshape(m, 9).T, out=K)
    K[:4] += 1.0
    # Markley: row r of K is 4 q_r q. Take the row with the largest diagonal entry d_r: it is
    # never small (>= 1 for a rotation), so the normalisation below is always well conditioned.
    # Without branches: E[r] = 1.0 where row r is the first largest (like argmax), else 0.0,
    #   E0 = d0 >= max(d1, d2, d3)              E1 = (d1 > d0) & (d1 >= max(d2, d3))
    #   E2 = (d2 > max(d0, d1)) & (d2 >= d3)    E3 = d3 > max(d0, d1, d2)
    # and the row is the sum of E[r] * row r (exact: the weights are 0 and 1). Selecting with
    # masks (np.copyto(..., where=)) is slower: the CPU cannot predict a random mask.
    d0, d1, d2, d3 = K[_D0], K[_D1], K[_D2], K[_D3]
    np.maximum(d2, d3, out=a)  # max(d2, d3)
    np.greater_equal(d1, a, out=E[1])
    np.maximum(d1, a, out=a)  # max(d1, d2, d3)
    np.greater_equal(d0, a, out=E[0])
    np.greater(d1, d0, out=b)
    _mul(E[1], b, out=E[1])
    np.maximum(d0, d1, out=a)  # max(d0, d1)
    np.greater(d2, a, out=E[2])
    np.greater_equal(d2, d3, out=b)
    _mul(E[2], b, out=E[2])
    np.maximum(a, d2, out=a)  # max(d0, d1, d2)
    np.greater(d3, a, out=E[3])
    for c in range(4):
        _mul(E[0], K[_K_ROWS[0, c]], out=g[c])
        for r in (1, 2, 3):
            _mul(E[r], K[_K_ROWS[r, c]], out=a)
            _add(g[c], a, out=g[c])
    # normalise and choose the sign with s >= 0 (a canonical representative of q ~ -q)
    n2 = b
    np.square(g, out=E)
    np.add.reduce(E, axis=0, out=n2)
    np.sqrt(n2, out=n2)
    np.divide(1.0, n2, out=n2)
    np.copysign(n2, g[0], out=n2)
    _mul(g, n2, out=out.T)


def nearest_quaternion(R: np.ndarray) -> np.ndarray:
    """Unit quaternions (s >= 0) of the rotations nearest the matrices R (n, 3, 3): for each, the
    eigenvector of the largest eigenvalue of Markley's (Bar-Itzhack's) symmetric K."""
    K10 = R.reshape(-1, 9) @ _K_OF_R.T  # (n, 10)
    K10[:, :4] += 1.0
    _, vectors = np.linalg.eigh(K10[:, _K_ROWS])  # eigenvalues ascending: the last is largest
    q = vectors[..., -1]
    return q * np.copysign(1.0, q[..., :1])


def from_matrix(R: np.ndarray, inexact: np.ndarray | None = None) -> np.ndarray:
    """Unit quaternion (s >= 0) of rotation matrices (..., 3, 3).

    Markley's branch method (one row of K) for matrices orthogonal to rounding; where the mask
    `inexact` is set (rotations only within the tolerance: ``|R^T R - I| > EXACT_ROTATION``, as
    the validation found), the quaternion of the nearest rotation (:func:`nearest_quaternion`).
    """
    scratch = ((np.float64, 10), (np.float64, 4), (np.float64, 4), np.float64, np.float64)
    q = blockwise(_from_matrix_block, (4,), (R, 2), scratch=scratch)
    if inexact is not None and np.any(inexact):
        q[inexact] = nearest_quaternion(R[inexact])
    return q


def nearest_rotation(R: np.ndarray, inexact: np.ndarray) -> np.ndarray:
    """`R` with every matrix of the mask `inexact` replaced by the rotation nearest it (the
    matrix of :func:`nearest_quaternion`); `R` itself if the mask is empty."""
    if not np.any(inexact):
        return R
    out = np.array(R, copy=True)
    out[inexact] = to_matrix(nearest_quaternion(R[inexact]))
    return out


# --- axis-angle, exp, log ----------------------------------------------------------------------


def from_axis_angle(axis: np.ndarray, angle: np.ndarray) -> np.ndarray:
    """``(cos(angle/2), sin(angle/2) axis)`` for unit axes (..., 3) and angles (...)."""
    half = 0.5 * angle
    shape = np.broadcast_shapes(axis.shape[:-1], half.shape)
    out = np.empty(shape + (4,))
    out[..., 0] = np.cos(half)
    out[..., 1:] = np.sin(half)[..., None] * axis
    return out


def to_axis_angle(q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unit axis and angle in [0, 2 pi] of quaternions (any non-zero norm), such that
    ``from_axis_angle(axis, angle) == q / |q|``; the angle is in [0, pi] exactly when s >= 0.

    The angle comes from ``2 atan2(|u|, s)``, accurate at 0, near 0 and at pi.
    """
    s, u = q[..., 0], q[..., 1:]
    un = scaled_norm(u)  # |u| of any size (u ~ 1e-170 or 1e200 too): the axis u / |u| is exact
    angle = 2.0 * np.arctan2(un, s)
    axis = u / np.where(un > 0, un, 1.0)[..., None]
    zero = un == 0
    if np.any(zero):  # identity: any unit axis is right; we return x
        axis[zero] = (1.0, 0.0, 0.0)
    return axis, angle


def exp(q: np.ndarray) -> np.ndarray:
    """``exp(s, u) = e^s (cos|u|, sin|u| u/|u|)``."""
    s, u = q[..., 0], q[..., 1:]
    th = norm(u)  # |u| > 1e154 overflows to inf: the caller reports it (cos, sin of it are noise)
    es = np.exp(s)
    out = np.empty(q.shape)
    out[..., 0] = es * np.cos(th)
    # sin(th)/th written with np.sinc so that th = 0 needs no special case
    out[..., 1:] = (es * np.sinc(th / np.pi))[..., None] * u
    return out


def log(q: np.ndarray) -> np.ndarray:
    """``log q = (ln|q|, atan2(|u|, s) u/|u|)`` for non-zero q (principal branch)."""
    s, u = q[..., 0], q[..., 1:]
    un = scaled_norm(u)  # q is rescaled by the caller, but u may still be tiny next to s
    n = np.sqrt(s * s + un * un)
    th = np.arctan2(un, s)
    out = np.empty(q.shape)
    out[..., 0] = np.log(n)
    # vector part th u / |u|; where u = 0 it is 0 (for s < 0 and u = 0 the log is not unique:
    # we take pi along x, below). The division is masked, so no 0/0 is ever evaluated.
    ratio = np.divide(th, un, out=np.zeros(un.shape), where=un > 0)
    out[..., 1:] = ratio[..., None] * u
    neg_real = (un == 0) & (s < 0)
    if np.any(neg_real):
        out[neg_real, 1:] = (np.pi, 0.0, 0.0)
    return out


def perpendicular(q: np.ndarray) -> np.ndarray:
    """A unit quaternion orthogonal (in R^4) to each unit quaternion of `q`."""
    out = np.empty(q.shape)
    out[..., 0] = -q[..., 1]
    out[..., 1] = q[..., 0]
    out[..., 2] = -q[..., 3]
    out[..., 3] = q[..., 2]
    return out
