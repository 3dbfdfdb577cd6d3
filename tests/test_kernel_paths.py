"""The kernels' fast paths at their seams: each path against another path or an oracle, and each
tuning threshold from both sides.

A kernel that picks a path by the shape of its batch (slerp: one pass over many pairs, or each
pair's arc once for many t), walks a batch in blocks (the unit check), or clamps a value (slerp's
``TINY_TAN``) can be right on the sample sizes of the other tests and wrong just past a seam. So
these tests sit on the seams: a bad row in the last block, a batch one past the switch, endpoints
exactly equal.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation, Slerp

import rotlib as rl
from rotlib import _kernels as kernels
from rotlib import _validate as v
from rotlib._kernels.tuning import BLOCK, TINY_TAN

RNG = np.random.default_rng(20261221)


def unit_rows(n: int, d: int = 4) -> np.ndarray:
    a = RNG.standard_normal((n, d))
    return a / np.linalg.norm(a, axis=-1, keepdims=True)


def slerp_longdouble(a0, a1, t):
    """sin((1-t)Ω)/sin Ω a0 + sin(tΩ)/sin Ω a1 in extended precision (a0 != ±a1), renormalised."""
    t = np.asarray(t, np.longdouble)[..., None]
    a0, a1, t = np.broadcast_arrays(a0.astype(np.longdouble), a1.astype(np.longdouble), t)
    t = t[..., 0]
    omega = 2 * np.arctan2(np.sqrt(((a1 - a0) ** 2).sum(-1)), np.sqrt(((a1 + a0) ** 2).sum(-1)))
    w0 = np.sin((1 - t) * omega) / np.sin(omega)
    w1 = np.sin(t * omega) / np.sin(omega)
    r = w0[..., None] * a0 + w1[..., None] * a1
    return (r / np.sqrt((r**2).sum(-1))[..., None]).astype(np.float64)


# --- slerp: the two paths, and the clamp ---------------------------------------------------------


@pytest.mark.parametrize("shortest", [False, True])
def test_slerp_one_pass_and_arc_once_agree(shortest):
    """The same pair at many t: as one pair (arc once) and as many copies (one pass)."""
    a0, a1 = unit_rows(2)
    t = np.linspace(-0.25, 1.25, 3 * BLOCK + 7)
    once = kernels.slerp(a0, a1, t, shortest)
    copies = np.broadcast_to(a0, (t.size, 4)).copy(), np.broadcast_to(a1, (t.size, 4)).copy()
    one_pass = kernels.slerp(*copies, t, shortest)
    np.testing.assert_allclose(once, one_pass, rtol=0, atol=4e-16)
    if shortest and a0 @ a1 < 0:
        a1 = -a1
    np.testing.assert_allclose(once, slerp_longdouble(a0, a1, t), rtol=0, atol=5e-16)


@pytest.mark.parametrize("pairs, ts", [(4, 8), (5, 8), (8, 8), (1, 2), (2, 2)])
def test_slerp_either_side_of_the_path_switch(pairs, ts):
    """Batches at, below and above 'pairs * 2 > points', the switch between the two paths."""
    a0, a1 = unit_rows(pairs)[:, None], unit_rows(pairs)[:, None]
    t = np.linspace(0.0, 1.0, ts)[None] if ts > 1 else np.array(0.4)
    got = kernels.slerp(a0, a1, t, shortest=False)
    np.testing.assert_allclose(got, slerp_longdouble(a0, a1, t), rtol=0, atol=5e-16)


def test_slerp_many_pairs_against_scipy():
    a0, a1 = unit_rows(2 * BLOCK + 3), unit_rows(2 * BLOCK + 3)
    t = RNG.uniform(0, 1, a0.shape[0])
    got = rl.slerp(rl.Quaternion.from_array(a0), rl.Quaternion.from_array(a1), t).array
    for i in range(0, a0.shape[0], 997):  # scipy's Slerp interpolates one sequence at a time
        keys = Rotation.from_quat(np.stack([a0[i], a1[i]]), scalar_first=True)
        want = Slerp([0.0, 1.0], keys)(t[i]).as_quat(scalar_first=True)
        assert min(np.abs(got[i] - want).max(), np.abs(got[i] + want).max()) < 1e-15


@pytest.mark.parametrize("gap", [0.0, 1e-300, 1e-160, 1e-140, 1e-15, 1e-8])
def test_slerp_equal_and_nearly_equal_endpoints(gap):
    """tan(Ω/2) is clamped to TINY_TAN: at the clamp and either side, the weights are 1 - t, t."""
    assert TINY_TAN == 1e-150
    a0 = unit_rows(1)[0]
    a1 = a0.copy()
    a1[1] += gap
    a1 /= np.linalg.norm(a1)
    t = np.array([0.0, 1e-200, 0.25, 0.5, 1.0, 2.0])
    got = kernels.slerp(a0, a1, t)
    assert np.isfinite(got).all()
    lerp = (1 - t)[:, None] * a0 + t[:, None] * a1
    want = lerp / np.linalg.norm(lerp, axis=-1, keepdims=True)
    # for Ω this small, slerp and normalised lerp differ by O(Ω²): below rounding
    np.testing.assert_allclose(got, want, rtol=0, atol=4e-16)
    np.testing.assert_allclose(got[0], a0, rtol=0, atol=2.3e-16)  # t = 0: a0, to one rounding


@pytest.mark.parametrize("shortest", [False, True])
def test_slerp_near_and_at_antipodes(shortest):
    a0 = unit_rows(1)[0]
    t = np.linspace(0.0, 1.0, 9)
    exact = kernels.slerp(a0, -a0, t, shortest)
    np.testing.assert_allclose(np.linalg.norm(exact, axis=-1), 1.0, atol=1e-15)
    if shortest:  # -a0 is a0's rotation: the path stays at a0 (up to sign)
        np.testing.assert_allclose(exact, np.broadcast_to(a0, exact.shape), atol=1e-15)
    else:  # half way round a great circle, at constant speed: a0 . a(t) = cos(pi t)
        np.testing.assert_allclose(exact @ a0, np.cos(np.pi * t), atol=1e-15)
    near = -a0 + 1e-6 * unit_rows(1)[0]
    near /= np.linalg.norm(near)
    got = kernels.slerp(a0, near, t, shortest)
    want = slerp_longdouble(a0, -near if shortest else near, t)
    # the problem's own condition: about 1e-16 / sin Ω
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-16 / 1e-6 * 4)


# --- the unit check: block by block, and its boundary -------------------------------------------


@pytest.mark.parametrize("where", [0, BLOCK, 2 * BLOCK - 1, 2 * BLOCK, 5 * BLOCK + 2])
@pytest.mark.parametrize("bad", [1 + 2e-6, 1 - 2e-6, 0.0])
def test_one_bad_row_anywhere_is_refused(where, bad):
    """A partly bad batch: one row off the unit sphere, in the first, a middle or the last block."""
    a = unit_rows(5 * BLOCK + 3)
    a[where] *= bad
    with pytest.raises(ValueError, match="must be a unit quaternion"):
        v.check_unit_rows(a, "q0")
    with pytest.raises(ValueError, match="q1 must be a unit quaternion"):
        rl.slerp(rl.Quaternion.identity(), rl.Quaternion.from_array(a), 0.5)


def test_the_unit_check_keeps_check_unit_boundary():
    """Rows just inside the tolerance pass and just outside fail, as ``check_unit`` decides: the
    fast pass only ever accepts rows well inside."""
    a = unit_rows(3 * BLOCK)
    inside, outside = 1 + v.UNIT_ATOL * (1 - 1e-6), 1 + v.UNIT_ATOL * (1 + 1e-6)
    a[-1] *= inside
    a[0] /= inside
    v.check_unit_rows(a, "q")  # accepted
    v.check_unit(np.linalg.norm(a, axis=-1), "q")  # and so by check_unit itself
    a[BLOCK] *= outside
    with pytest.raises(ValueError, match="off by up to 1e-06"):
        v.check_unit_rows(a, "q")
    lo, hi = v._UNIT_NORM2_INSIDE
    assert (1 - v.UNIT_ATOL) ** 2 < lo < 1 < hi < (1 + v.UNIT_ATOL) ** 2


def test_norm2_within_reads_every_block():
    a = unit_rows(7 * BLOCK + 1)
    assert kernels.norm2_within(a, 0.999, 1.001)
    a[-1] *= 2
    assert not kernels.norm2_within(a, 0.999, 1.001)
    assert kernels.norm2_within(a, 0.999, 4.001)
    assert kernels.norm2_within(np.empty((0, 4)), 0.999, 1.001)
