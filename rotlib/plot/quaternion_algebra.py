r"""Figures for notebook 05 (quaternion algebra).

* :func:`plot_unit_products`: the multiplication table of 1, i, j, k (left) beside the cycle
  i → j → k → i that says its signs (right);
* :func:`plot_left_right_matrices`: the 4x4 matrices :math:`L(q)` and :math:`R(q)` with
  :math:`qp = L(q)\,p` and :math:`pq = R(q)\,p`, entry by entry, the entries where they differ
  (the cross product :math:`u\times v`) framed.

Both compute what they draw from :class:`rotlib.Quaternion` products of the basis 1, i, j, k;
:func:`unit_product_table` and :func:`product_matrix_pattern` return those numbers.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import FancyArrowPatch, Rectangle

from ..quaternion import Quaternion
from .core import AXIS_COLORS, PALETTE_LIGHT

__all__ = [
    "plot_left_right_matrices",
    "plot_unit_products",
    "product_matrix_pattern",
    "unit_product_table",
]

UNIT_NAMES = ("1", "i", "j", "k")
_COMPONENT_NAMES = ("s", "u_x", "u_y", "u_z")
# light orange for +, light sky blue for - (the cells' text carries the sign as well)
_SIGN_COLORS = {1: PALETTE_LIGHT["light orange"], -1: PALETTE_LIGHT["light sky blue"]}


def _basis() -> np.ndarray:
    return np.eye(4)


def unit_product_table() -> tuple[np.ndarray, np.ndarray]:
    """The products of the basis units 1, i, j, k with each other, as rotlib computes them.

    Returns
    -------
    unit : ndarray of int, shape (4, 4)
        ``unit[r, c]`` is the index (0 = 1, 1 = i, 2 = j, 3 = k) of the unit that
        ``(row r) * (column c)`` is, up to sign.
    sign : ndarray of int, shape (4, 4)
        +1 or -1.

    Examples
    --------
    >>> from rotlib.plot import unit_product_table
    >>> unit, sign = unit_product_table()
    >>> int(unit[1, 2]), int(sign[1, 2])  # i j = +k
    (3, 1)
    >>> int(unit[2, 1]), int(sign[2, 1])  # j i = -k
    (3, -1)
    """
    prod = _pairwise(Quaternion.from_array(_basis()))  # prod[r, c] = e_r e_c
    unit = np.argmax(np.abs(prod), axis=-1)
    sign = np.take_along_axis(prod, unit[..., None], axis=-1)[..., 0]
    return unit.astype(int), np.rint(sign).astype(int)


def _pairwise(e: Quaternion) -> np.ndarray:
    """All products ``e[r] * e[c]`` of a batch of four quaternions, shape (4, 4, 4)."""
    a = e.array
    left = Quaternion.from_array(np.broadcast_to(a[:, None, :], (4, 4, 4)))
    right = Quaternion.from_array(np.broadcast_to(a[None, :, :], (4, 4, 4)))
    return (left * right).array


def _label(unit: int, sign: int) -> str:
    return ("−" if sign < 0 else "") + UNIT_NAMES[unit]


def plot_unit_products(figsize=(10.0, 4.3)):
    """The multiplication table of 1, i, j, k and the cycle that remembers it.

    Left: the cell in row a, column b is the product a b (row on the left), its sign written in
    it (and the cell shaded orange for +, blue for −). Right: i, j, k on a circle; following an
    arrow multiplies to the next unit (ij = k, jk = i, ki = j), going against the arrows gives
    the minus sign (ji = −k, ...).

    Returns
    -------
    (ax_table, ax_cycle), table
        ``table`` is the 4x4 array of the cell texts (``"−k"``, ...).

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import rotlib.plot as rp
    >>> _, table = rp.plot_unit_products()
    >>> str(table[3, 2])  # k j
    '−i'
    """
    unit, sign = unit_product_table()
    _, (ax, ac) = plt.subplots(
        1, 2, figsize=figsize, layout="constrained", gridspec_kw={"width_ratios": [1.1, 1]}
    )
    text = np.empty((4, 4), dtype=object)
    colors = ("0.35", *AXIS_COLORS)
    for r in range(4):
        for c in range(4):
            text[r, c] = _label(unit[r, c], sign[r, c])
            ax.add_patch(
                Rectangle((c, r), 1, 1, facecolor=_SIGN_COLORS[sign[r, c]], edgecolor="white", lw=2)
            )
            ax.text(
                c + 0.5,
                r + 0.5,
                text[r, c],
                ha="center",
                va="center",
                fontsize=17,
                color=colors[unit[r, c]],
                fontweight="bold",
            )
    ax.set_xlim(0, 4)
    ax.set_ylim(4, 0)
    ax.set_aspect("equal")
    ax.set_xticks(np.arange(4) + 0.5, UNIT_NAMES, fontsize=14)
    ax.set_yticks(np.arange(4) + 0.5, UNIT_NAMES, fontsize=14)
    ax.xaxis.tick_top()
    ax.tick_params(length=0)
    for side in ax.spines.values():
        side.set_visible(False)
    ax.set_xlabel("right factor b", fontsize=11)
    ax.set_ylabel("left factor a", fontsize=11)
    ax.set_title("a b  (each cell shows its sign)", fontsize=12, pad=28)

    angles = np.pi / 2 - 2 * np.pi / 3 * np.arange(3)  # i at the top, then clockwise j, k
    pts = np.stack([np.cos(angles), np.sin(angles)], axis=-1)
    for n in range(3):
        a, b = pts[n], pts[(n + 1) % 3]
        arrow = FancyArrowPatch(
            a * 0.82 + b * 0.18,
            a * 0.18 + b * 0.82,
            connectionstyle="arc3,rad=-0.35",
            arrowstyle="-|>",
            mutation_scale=22,
            lw=2,
            color="0.3",
        )
        ac.add_patch(arrow)
        ac.text(
            *(1.18 * pts[n]),
            "ijk"[n],
            ha="center",
            va="center",
            fontsize=22,
            color=AXIS_COLORS[n],
            fontweight="bold",
        )
    ac.text(
        0, 0.08, "with the arrows:\nij = k, jk = i, ki = j", ha="center", va="center", fontsize=11
    )
    ac.text(
        0, -0.32, "against them:\nji = −k, kj = −i, ik = −j", ha="center", va="center", fontsize=11
    )
    ac.text(0, -1.45, "and i² = j² = k² = −1", ha="center", va="center", fontsize=11)
    ac.set_xlim(-1.5, 1.5)
    ac.set_ylim(-1.6, 1.45)
    ac.set_aspect("equal")
    ac.axis("off")
    ac.set_title("the cycle i → j → k → i", fontsize=12)
    return (ax, ac), text


def product_matrix_pattern(side: str) -> np.ndarray:
    r"""The signed pattern of :math:`L(q)` (``side="left"``) or :math:`R(q)` (``"right"``).

    :math:`L(q)` is the 4x4 matrix with :math:`qp = L(q)\,p` and :math:`R(q)` the one with
    :math:`pq = R(q)\,p` (quaternions as columns (s, x, y, z)). Both are linear in q:
    :math:`L(q) = \sum_m q_m\,L(e_m)`, and each :math:`L(e_m)` is a signed permutation matrix.

    Returns
    -------
    ndarray of int, shape (4, 4, 4)
        ``pattern[m]`` is :math:`L(e_m)` (or :math:`R(e_m)`), computed with rotlib's product.

    Examples
    --------
    >>> import numpy as np
    >>> from rotlib.plot import product_matrix_pattern
    >>> L = product_matrix_pattern("left")
    >>> q = np.array([1.0, 2.0, 3.0, 4.0])
    >>> (np.tensordot(q, L, axes=1) @ [0, 1, 0, 0]).tolist()  # q i = (-2, 1, 4, -3)
    [-2.0, 1.0, 4.0, -3.0]
    """
    if side not in ("left", "right"):
        raise ValueError(f"side must be 'left' or 'right', got {side!r}")
    prod = _pairwise(Quaternion.from_array(_basis()))  # prod[m, n] = e_m e_n
    if side == "left":
        out = np.swapaxes(prod, 1, 2)  # out[m, r, n] = (e_m e_n)_r
    else:
        out = np.transpose(prod, (1, 2, 0))  # out[m, r, n] = (e_n e_m)_r
    return np.rint(out).astype(int)


def _entry_texts(pattern: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    comp = np.argmax(np.abs(pattern), axis=0)
    sign = np.take_along_axis(pattern, comp[None], axis=0)[0]
    text = np.empty((4, 4), dtype=object)
    for r in range(4):
        for c in range(4):
            text[r, c] = "$" + ("-" if sign[r, c] < 0 else "") + _COMPONENT_NAMES[comp[r, c]] + "$"
    return text, comp, sign


def plot_left_right_matrices(figsize=(10.0, 4.3)):
    r"""The matrices :math:`L(q)` (qp = L(q) p) and :math:`R(q)` (pq = R(q) p) side by side.

    Each cell shows which component of q = (s, u) stands there and with which sign
    (orange +, blue −). The cells where the two matrices differ are framed in black: exactly the
    lower-right 3x3 block off the diagonal, the cross-product matrix :math:`\pm[u]_\times`.

    Returns
    -------
    (ax_left, ax_right), texts, differ
        ``texts`` is a pair of 4x4 arrays of the cell texts, ``differ`` the 4x4 boolean mask
        of the framed cells.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import rotlib.plot as rp
    >>> _, (tl, tr), differ = rp.plot_left_right_matrices()
    >>> str(tl[1, 2]), str(tr[1, 2]), int(differ.sum())
    ('$-u_z$', '$u_z$', 6)
    """
    fig, axes = plt.subplots(1, 2, figsize=figsize, layout="constrained")
    pats = [product_matrix_pattern("left"), product_matrix_pattern("right")]
    texts = [_entry_texts(p) for p in pats]
    differ = (texts[0][1] != texts[1][1]) | (texts[0][2] != texts[1][2])
    colors = ("0.25", *AXIS_COLORS)
    titles = (r"$L(q)$:   $q\,p = L(q)\,p$", r"$R(q)$:   $p\,q = R(q)\,p$")
    for ax, (text, comp, sign), title in zip(axes, texts, titles, strict=True):
        for r in range(4):
            for c in range(4):
                ax.add_patch(
                    Rectangle(
                        (c, r),
                        1,
                        1,
                        facecolor=_SIGN_COLORS[int(sign[r, c])],
                        edgecolor="white",
                        lw=2,
                    )
                )
                if differ[r, c]:
                    ax.add_patch(
                        Rectangle(
                            (c + 0.06, r + 0.06), 0.88, 0.88, fill=False, edgecolor="black", lw=2
                        )
                    )
                ax.text(
                    c + 0.5,
                    r + 0.5,
                    text[r, c],
                    ha="center",
                    va="center",
                    fontsize=17,
                    color=colors[comp[r, c]],
                    fontweight="bold",
                )
        ax.set_xlim(0, 4)
        ax.set_ylim(4, 0)
        ax.set_aspect("equal")
        ax.set_xticks(
            np.arange(4) + 0.5, [f"${n}$" for n in ("t", "v_x", "v_y", "v_z")], fontsize=13
        )
        ax.set_yticks(np.arange(4) + 0.5, ["scalar", "i", "j", "k"], fontsize=12)
        ax.xaxis.tick_top()
        ax.tick_params(length=0)
        for side in ax.spines.values():
            side.set_visible(False)
        ax.set_title(title, fontsize=13, pad=26)
    fig.supxlabel(
        "framed: the entries that change sign, ±[u]×, so qp − pq = (0, 2 u × v)", fontsize=11
    )
    return tuple(axes), (texts[0][0], texts[1][0]), differ
