"""The numeric half of the input checks: finiteness and the orthogonality of matrices, fast.

``rotlib._validate`` decides what is accepted and words the errors; these kernels only measure.
"""

from __future__ import annotations

import numpy as np

from .blocks import blockwise
from .tuning import BLOCK, FINITE_BY_SUM

_mul, _add, _sub = np.multiply, np.add, np.subtract


def all_finite(a: np.ndarray) -> bool:
    """``np.isfinite(a).all()``, for large arrays in one fast pass: a NaN or an infinity anywhere
    makes the sum NaN or infinite, so a finite sum proves every entry finite. Only when the sum
    is not finite (also when finite numbers overflow it) is every entry checked."""
    if a.size > FINITE_BY_SUM:
        with np.errstate(over="ignore", invalid="ignore"):
            if np.isfinite(np.add.reduce(a, axis=None)):
                return True
    return bool(np.isfinite(a).all())


def norm2_within(a: np.ndarray, lo: float, hi: float) -> bool:
    """Whether every ``|a|^2`` along the last axis lies in ``[lo, hi]``: one pass over `a` in
    blocks, no array of norms (False for NaN, which compares false)."""
    rows = a.reshape(-1, a.shape[-1])
    step = 2 * BLOCK
    for start in range(0, rows.shape[0], step):
        block = rows[start : start + step]
        n2 = np.einsum("ij,ij->i", block, block)
        if not (n2.min() >= lo and n2.max() <= hi):
            return False
    return True


def rotation_errors(R: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per matrix: the largest entry of ``|R.T @ R - I|`` and the determinant (block by block)."""
    checks = blockwise(_rotation_check_block, (2,), (R, 2), scratch=(np.float64,) * 4)
    return checks[..., 0], checks[..., 1]


def _rotation_check_block(out, R, tmp):
    """out[:, 0] = max |(R.T @ R - I)_ij|, out[:, 1] = det R, for a block of matrices (m, 3, 3).

    ``(R.T @ R)_ij`` is the dot product of columns i and j (summed over the rows k in order 0,
    1, 2, as matmul does); the determinant is the triple product col0 . (col1 x col2).
    """
    g, t, err, c = tmp
    col = [[R[:, k, i] for k in range(3)] for i in range(3)]  # col[i][k] = R_ki (strided views)
    for n, (i, j) in enumerate(((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2))):
        _mul(col[i][0], col[j][0], out=g)
        for k in (1, 2):
            _mul(col[i][k], col[j][k], out=t)
            _add(g, t, out=g)
        if i == j:
            _sub(g, 1.0, out=g)
        np.abs(g, out=g)
        if n:
            np.maximum(err, g, out=err)
        else:
            np.copyto(err, g)
    np.copyto(out[:, 0], err)
    # det = col0 . (col1 x col2), one component of the cross product at a time
    a, b, e = col
    cross_terms = ((b[1], e[2], b[2], e[1]), (b[2], e[0], b[0], e[2]), (b[0], e[1], b[1], e[0]))
    for n, (p, q, r, s) in enumerate(cross_terms):
        _mul(p, q, out=c)
        _mul(r, s, out=t)
        _sub(c, t, out=c)  # (col1 x col2)_n
        _mul(a[n], c, out=c)
        if n:
            _add(g, c, out=g)
        else:
            np.copyto(g, c)
    np.copyto(out[:, 1], g)
