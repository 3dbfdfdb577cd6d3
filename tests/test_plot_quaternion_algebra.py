"""The figures of notebook 05 (quaternion algebra) draw what they say."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest
from _reference import hamilton  # (st − u·v, sv + tu + u×v) = qp for hamilton(q, p)
from matplotlib.patches import Rectangle

import rotlib.plot as rp

# Hamilton's table, typed from i² = j² = k² = ijk = −1 (row = left factor), independent of rotlib
HAMILTON = [
    ["1", "i", "j", "k"],
    ["i", "−1", "k", "−j"],
    ["j", "−k", "−1", "i"],
    ["k", "j", "−i", "−1"],
]
FLAT = [cell for row in HAMILTON for cell in row]


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


def test_unit_product_table_is_hamiltons():
    unit, sign = rp.unit_product_table()
    names = ("1", "i", "j", "k")
    got = [
        [("−" if sign[r, c] < 0 else "") + names[unit[r, c]] for c in range(4)] for r in range(4)
    ]
    assert got == HAMILTON


def test_plot_unit_products_cells_and_colours():
    (ax, ac), text = rp.plot_unit_products()
    assert text.tolist() == HAMILTON
    cells = [t.get_text() for t in ax.texts]
    assert sorted(cells) == sorted(FLAT)
    # the cell colour says the sign: 6 negative off-diagonal cells + 3 diagonal −1 are blue
    faces = [p.get_facecolor() for p in ax.patches if isinstance(p, Rectangle)]
    assert len(faces) == 16
    blue = matplotlib.colors.to_rgba(rp.PALETTE_LIGHT["light sky blue"])
    n_blue = sum(np.allclose(f, blue) for f in faces)
    assert n_blue == sum(cell.startswith("−") for cell in FLAT) == 6
    # the cycle: three arrows i -> j -> k -> i
    assert len(ac.patches) == 3
    assert {"i", "j", "k"} <= {t.get_text() for t in ac.texts}
    w, h = ax.figure.get_size_inches()
    assert w <= 10.5 and h <= 4.6


def test_product_matrix_pattern_multiplies_like_hamilton():
    rng = np.random.default_rng(5)
    L, R = rp.product_matrix_pattern("left"), rp.product_matrix_pattern("right")
    for _ in range(20):
        q, p = rng.standard_normal(4), rng.standard_normal(4)
        assert np.allclose(np.tensordot(q, L, axes=1) @ p, hamilton(q, p))
        assert np.allclose(np.tensordot(q, R, axes=1) @ p, hamilton(p, q))


def test_product_matrix_pattern_rejects_a_bad_side():
    with pytest.raises(ValueError, match="'left' or 'right'"):
        rp.product_matrix_pattern("middle")


def test_plot_left_right_matrices_texts_and_frames():
    (axl, axr), (tl, tr), differ = rp.plot_left_right_matrices()
    expected_left = [
        ["s", "-u_x", "-u_y", "-u_z"],
        ["u_x", "s", "-u_z", "u_y"],
        ["u_y", "u_z", "s", "-u_x"],
        ["u_z", "-u_y", "u_x", "s"],
    ]
    assert [[c.strip("$") for c in row] for row in tl.tolist()] == expected_left
    # R(q) differs from L(q) exactly by the sign of the cross-product block
    right = [row[:] for row in expected_left]
    for r in range(1, 4):
        for c in range(1, 4):
            if r != c:
                e = right[r][c]
                right[r][c] = e[1:] if e.startswith("-") else "-" + e
    assert [[c.strip("$") for c in row] for row in tr.tolist()] == right
    block = np.zeros((4, 4), bool)
    block[1:, 1:] = ~np.eye(3, dtype=bool)
    assert np.array_equal(differ, block)
    for ax in (axl, axr):
        frames = [p for p in ax.patches if isinstance(p, Rectangle) and not p.get_fill()]
        assert len(frames) == 6
