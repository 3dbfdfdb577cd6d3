"""Euler / Tait-Bryan kernels: three elementary quaternions multiplied in one pass, and the
angles read back from a matrix (with the care needed near gimbal lock)."""

from __future__ import annotations

import functools

import numpy as np

from .._conventions import Sequence, parity, third_axis
from .._tolerances import GIMBAL_LOCK_TOL
from .blocks import blockwise
from .matrix import elementary_rotation
from .quat import cos_sin_half
from .tuning import NEAR_LOCK

_mul, _add, _sub = np.multiply, np.add, np.subtract


# --- angles -> quaternion ----------------------------------------------------------------------


def euler_to_quaternion(ang: np.ndarray, sq: Sequence) -> np.ndarray:
    """The unit quaternion of angles (..., 3) in the parsed sequence `sq`."""
    # the three elementary rotations in the order they are multiplied: (axis, angle index)
    factors = tuple((sq.axes[n], n) for n in sq.matrix_order)
    kernel = functools.partial(_euler_block, factors=factors)
    return blockwise(kernel, (4,), (ang, 1), scratch=((np.float64, 3),) * 3 + ((np.float64, 4),))


def _euler_block(out, ang, tmp, factors):
    """The product of the three elementary quaternions (cos(a/2), sin(a/2) e_axis), one block."""
    t, c, s, p = tmp  # (3, m): one row per angle; p (4, m): the product of the first two factors
    _mul(ang.T, 0.25, out=t)
    cos_sin_half(t, c, s)
    (i, n1), (j, n2), (k, n3) = factors
    # p = (ca, sa e_i)(cb, sb e_j) = (ca cb, sa cb e_i + ca sb e_j + sa sb e_i x e_j), i != j
    m = third_axis(i, j)
    _mul(c[n1], c[n2], out=p[0])
    _mul(s[n1], c[n2], out=p[1 + i])
    _mul(c[n1], s[n2], out=p[1 + j])
    _mul(s[n1], s[n2], out=p[1 + m])
    if parity(i, j, m) < 0:  # e_i x e_j = -e_m
        np.negative(p[1 + m], out=p[1 + m])
    # q = p (cc, sc e_k) = (cc p0 - sc p_k,  cc p_u + sc (p0 e_k + p_u x e_k)),  p_u = vector part
    cc, sc = c[n3], s[n3]
    tt = t[n3]  # free again
    _mul(cc, p[0], out=out[:, 0])
    _mul(sc, p[1 + k], out=tt)
    _sub(out[:, 0], tt, out=out[:, 0])
    for n in range(3):
        col = out[:, 1 + n]
        _mul(cc, p[1 + n], out=col)
        if n == k:  # + sc p0
            _mul(sc, p[0], out=tt)
            _add(col, tt, out=col)
        else:  # (p_u x e_k)_n = parity(n, a, k) p_a, a the third axis
            a = third_axis(n, k)
            _mul(sc, p[1 + a], out=tt)
            (_add if parity(n, a, k) > 0 else _sub)(col, tt, out=col)


# --- matrix -> angles --------------------------------------------------------------------------


def matrix_to_euler(M: np.ndarray, sq: Sequence) -> tuple[np.ndarray, np.ndarray]:
    """Angles (..., 3) of rotation matrices (..., 3, 3) and the mask (...) of locked ones."""
    batch = M.shape[:-2]
    angles, locked = np.empty(batch + (3,)), np.empty(batch, dtype=bool)
    kernel = functools.partial(_euler_angles_block, sq=sq)
    blockwise(kernel, (), (M, 2), out=(angles, locked))
    return angles, locked


def _euler_angles_block(outs, R, tmp, sq):
    angles, locked = outs
    if sq.intrinsic:
        a, b, c, lk = _solve_intrinsic(R, sq.axes, sq.proper, zero_first=False)
    else:
        # R = R_c(gamma) R_b(beta) R_a(alpha): the intrinsic sequence with reversed axes,
        # whose *first* angle is our gamma, the one to set to 0 at a lock.
        c, b, a, lk = _solve_intrinsic(R, sq.axes[::-1], sq.proper, zero_first=True)
    angles[:, 0], angles[:, 1], angles[:, 2] = a, b, c
    locked[...] = lk


def _solve_intrinsic(R: np.ndarray, axes: tuple[int, int, int], proper: bool, zero_first: bool):
    """Angles (a, b, c) with R = R_i(a) R_j(b) R_k(c), and the mask of locked matrices.

    At a lock, the angle named by `zero_first` (the first if True, else the third) is set to 0.
    The formulas come from writing out R_i(a) R_j(b) R_k(c) with the sign
    eps = parity(i, j, m), m the axis other than i and j; the notebook on Euler angles derives
    them with SymPy.
    """
    i, j, k = axes
    m = third_axis(i, j)
    eps = parity(i, j, m)
    if proper:
        sin_b = _hypot(R[..., i, j], R[..., i, m])
        b = np.arctan2(sin_b, R[..., i, i])
        a = np.arctan2(R[..., j, i], -eps * R[..., m, i])
        c = np.arctan2(R[..., i, j], eps * R[..., i, m])
        locked = sin_b < GIMBAL_LOCK_TOL
    else:
        cos_b = _hypot(R[..., i, i], R[..., i, j])
        b = np.arctan2(eps * R[..., i, k], cos_b)
        a = np.arctan2(-eps * R[..., j, k], R[..., k, k])
        c = np.arctan2(-eps * R[..., i, j], R[..., i, i])
        locked = cos_b < GIMBAL_LOCK_TOL
    # Near the lock (but not at it) a and c are each read from two small entries of R, so each
    # carries an error ~1e-16 / |sin b| (resp. |cos b|) and R rebuilt from them is off by as
    # much. There, keep a and read c from what is left of R once R_i(a) R_j(b) is taken out,
    # R_k(c) = (R_i(a) R_j(b))^T R, whose entries are of order 1: R is rebuilt to ~1e-16.
    near = ((sin_b if proper else cos_b) < NEAR_LOCK) & ~locked
    if np.any(near):
        A = elementary_rotation(i, a[near]) @ elementary_rotation(j, b[near])
        rest = np.swapaxes(A, -1, -2) @ R[near]
        k1, k2 = (k + 1) % 3, (k + 2) % 3
        c = np.array(c, copy=True)
        c[near] = np.arctan2(rest[..., k2, k1], rest[..., k1, k1])
    if np.any(locked):
        a = np.array(a, copy=True)
        c = np.array(c, copy=True)
        if zero_first:
            # R = R_j(b) R_k(c): row j of R is row j of R_k(c)
            m2 = third_axis(k, j)
            eps2 = parity(k, j, m2)
            c_locked = np.arctan2(-eps2 * R[..., j, m2], R[..., j, j])
            c[locked] = c_locked[locked]
            a[locked] = 0.0
        else:
            # R = R_i(a) R_j(b): column j of R is column j of R_i(a)
            a_locked = np.arctan2(eps * R[..., m, j], R[..., j, j])
            a[locked] = a_locked[locked]
            c[locked] = 0.0
    return a, b, c, locked


def _hypot(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """``sqrt(x^2 + y^2)`` for entries of a rotation matrix (|x|, |y| <= 1, so nothing overflows,
    and an underflow only makes a locked value 0 instead of < 1e-300). np.hypot guards against
    overflow too and is several times slower."""
    out = np.square(x)
    out += np.square(y)
    return np.sqrt(out, out=out)
