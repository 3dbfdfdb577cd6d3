"""The slerp kernel, for unit quaternions (d = 4) and unit vectors (d = 3) alike.

    slerp(a0, a1, t) = sin((1 - t) Ω) / sin Ω  a0 + sin(t Ω) / sin Ω  a1,    cos Ω = a0 . a1

with no sine at all: numpy's float64 ``sin`` is about five times slower than ``tan`` and
``arctan`` here, and this kernel needs one of each per point.

* The arc of each pair, through the half angle h = Ω/2: σ = tan h = |a1 - a0| / |a1 + a0|
  (accurate at 0 and at π, where arccos of the dot product is not), h = arctan σ.
* The weights, through τ = tan(t h) and the exact identities sin 2x = 2 tan x / (1 + tan² x),
  cos 2x = (1 - tan² x) / (1 + tan² x):

      w1 = sin(tΩ) / sin Ω = (τ / σ) (1 + σ²) / (1 + τ²) = τ k / (1 + τ²),  k = 1/σ + σ
      w0 = sin((1-t)Ω) / sin Ω = cos(tΩ) - cos Ω w1,  cos Ω = (1/σ - σ) / k

  Equal endpoints need no special case: σ is clamped to at least :data:`~.tuning.TINY_TAN`,
  where tan(t σ) = t σ exactly, so the weights come out as 1 - t and t.

One pair at many t computes its arc once (:func:`_arc_block`, on the pairs' own batch shape);
many pairs (one t each, or t broadcast) compute arc and points in one pass over the block
(:func:`_pairs_block`), so no per-pair array is written to memory and read back.
"""

from __future__ import annotations

import functools
import math

import numpy as np

from .blocks import blockwise
from .quat import norm, perpendicular
from .tuning import ANTIPODAL_SIN, TINY_TAN

_mul, _add, _sub, _div = np.multiply, np.add, np.subtract, np.divide

_ANTIPODAL = 4  # column of the per-pair arc array (h, k, cos Omega, sign, antipodal)
_ARC_SCRATCH = (np.float64,) * 3
_POINT_SCRATCH = (np.float64,) * 4


def slerp(a0: np.ndarray, a1: np.ndarray, t: np.ndarray, shortest: bool = False) -> np.ndarray:
    """Slerp of unit vectors (..., d), d = 3 or 4, with t (...) broadcasting.

    With ``shortest=True``, a1 is replaced by -a1 wherever ``a0 . a1 < 0`` (quaternions).
    """
    d = a0.shape[-1]
    pairs = np.broadcast_shapes(a0.shape[:-1], a1.shape[:-1])
    batch = np.broadcast_shapes(pairs, t.shape)
    if math.prod(pairs) * 2 > math.prod(batch):  # about one t per pair: one pass
        out, antipodal = blockwise(
            functools.partial(_pairs_block, shortest=shortest),
            (d,),
            (a0, 1),
            (a1, 1),
            (t, 0),
            scratch=((np.float64, 4),) + _ARC_SCRATCH + _POINT_SCRATCH,
            out=(np.empty(batch + (d,)), np.empty(batch, bool)),
        )
    else:  # few pairs, many t: each pair's arc once
        arc_kernel = functools.partial(_arc_block, shortest=shortest)
        arc = blockwise(arc_kernel, (5,), (a0, 1), (a1, 1), scratch=_ARC_SCRATCH)
        operands = (a0, 1), (a1, 1), (arc, 1), (t, 0)
        out = blockwise(_points_block, (d,), *operands, scratch=_POINT_SCRATCH)
        antipodal = arc[..., _ANTIPODAL] != 0
    if np.any(antipodal):
        # a1 = -a0: go round the circle through a fixed perpendicular p,
        # a(t) = cos(pi t) a0 + sin(pi t) p
        shape = out.shape
        rows = np.broadcast_to(antipodal, shape[:-1])  # only these rows are computed again
        a0r = np.broadcast_to(a0, shape)[rows]
        p = perpendicular(a0r) if d == 4 else perpendicular3(a0r)
        tr = np.broadcast_to(t, shape[:-1])[rows]
        out[rows] = np.cos(np.pi * tr)[..., None] * a0r + np.sin(np.pi * tr)[..., None] * p
    return out


def _arc(h, k, cos, sign, antipodal, a0, a1, tmp, shortest):
    """Per pair: h = Ω/2, k = 1/σ + σ, cos Ω, the sign of a1 and the antipodal flag."""
    dd, ss, c = tmp
    # |a1 - a0|^2 and |a1 + a0|^2 (sign-flipping a1 swaps them)
    for n in range(a0.shape[1]):
        _sub(a1[:, n], a0[:, n], out=c)
        _add_square(dd, c, c, first=n == 0)
        _add(a1[:, n], a0[:, n], out=c)
        _add_square(ss, c, c, first=n == 0)
    if shortest:  # a0 . a1 < 0 exactly when |a1 + a0| < |a1 - a0|
        np.less(ss, dd, out=sign)
        np.minimum(dd, ss, out=c)
        np.maximum(dd, ss, out=ss)
        dd, c = c, dd
        _mul(sign, -2.0, out=sign)
        _add(sign, 1.0, out=sign)  # -1 where flipped, else 1
    else:
        sign.fill(1.0)
    # sigma = tan h = |a1 - a0| / |a1 + a0|, the squares' ratio rooted once
    np.maximum(ss, TINY_TAN, out=ss)  # |a1 + a0| = 0 only for exact antipodes
    _div(dd, ss, out=c)
    np.sqrt(c, out=c)
    np.maximum(c, TINY_TAN, out=c)
    np.arctan(c, out=h)
    _div(1.0, c, out=dd)  # 1/sigma
    _add(dd, c, out=k)
    _sub(dd, c, out=cos)
    _div(cos, k, out=cos)
    # sin Omega = 2 / k < ANTIPODAL_SIN on the far side only (Omega within ~1e-12 of pi): the
    # great circle through a0 and a1 is not unique there. (Near Omega = 0, k is large too, but
    # the weights are exact there.)
    np.greater(k, 2.0 / ANTIPODAL_SIN, out=antipodal)
    np.logical_and(antipodal, c > 1.0, out=antipodal)
    np.copyto(k, 1.0, where=antipodal != 0)  # finite weights; these rows are replaced


def _points(out, a0, a1, h, k, cos, sign, t, tmp):
    """``out = w0 a0 + w1 sign a1``, renormalised, from the arc of each pair and t."""
    tau, p, w0, w1 = tmp
    _mul(t, h, out=tau)
    np.tan(tau, out=tau)
    _mul(tau, tau, out=p)
    _sub(1.0, p, out=w0)
    _add(1.0, p, out=p)
    _div(1.0, p, out=p)  # 1 / (1 + tau^2)
    _mul(w0, p, out=w0)  # cos(t Omega)
    _mul(tau, p, out=w1)
    _mul(w1, k, out=w1)  # sin(t Omega) / sin Omega
    _mul(cos, w1, out=p)
    _sub(w0, p, out=w0)  # sin((1 - t) Omega) / sin Omega
    _mul(w1, sign, out=w1)
    for n in range(out.shape[1]):
        _mul(w0, a0[:, n], out=p)
        _mul(w1, a1[:, n], out=tau)
        _add(p, tau, out=out[:, n])
    # Renormalise: near-antipodal endpoints (sin Omega ~ 1e-10) make w0 a0 + w1 a1 a difference
    # of two large, nearly opposite vectors, whose length is off by ~1e-16 / sin(Omega).
    for n in range(out.shape[1]):
        _add_square(p, out[:, n], tau, first=n == 0)
    np.sqrt(p, out=p)
    np.copyto(p, 1.0, where=p == 0)  # exactly antipodal at t = 1/2: replaced by the caller
    _div(1.0, p, out=p)
    for n in range(out.shape[1]):
        _mul(out[:, n], p, out=out[:, n])


def _add_square(total, x, scratch, first):
    """``total = x^2`` for the first component, else ``total += x^2`` (through `scratch`,
    which may be `x` itself when x is not needed again)."""
    if first:
        _mul(x, x, out=total)
    else:
        _mul(x, x, out=scratch)
        _add(total, scratch, out=total)


def _arc_block(arc, a0, a1, tmp, shortest):
    _arc(*arc.T, a0, a1, tmp, shortest)


def _points_block(out, a0, a1, arc, t, tmp):
    _points(out, a0, a1, *arc.T[:4], t, tmp)


def _pairs_block(outs, a0, a1, t, tmp, shortest):
    """Arc and points of a block of pairs; the arc stays in the scratch rows."""
    out, antipodal = outs
    arc = tmp[0]
    _arc(*arc[:4], antipodal, a0, a1, tmp[1:4], shortest)
    _points(out, a0, a1, *arc[:4], t, tmp[4:])


def perpendicular3(a: np.ndarray) -> np.ndarray:
    """A unit vector perpendicular to each unit vector of `a` (..., 3)."""
    # cross with the coordinate axis least aligned with a
    helper = np.zeros(a.shape)
    idx = np.argmin(np.abs(a), axis=-1)
    np.put_along_axis(helper, idx[..., None], 1.0, axis=-1)
    p = np.cross(a, helper)
    return p / norm(p)[..., None]
