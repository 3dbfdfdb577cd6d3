"""Figures for the rotation-matrix notebook (01).

Each function makes one whole figure of the notebook in one call and returns ``(fig, axes)``.
They are built from :mod:`rotlib.plot.core`: the world frame thin and grey, a rotated frame bold,
x / i red, y / j green, z / k blue.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .. import _validate as v
from .core import AXIS_COLORS, draw_frame, draw_vector, new_axes

__all__ = [
    "plot_body_coordinates",
    "plot_columns_vs_rows",
    "plot_frame_in_world",
    "plot_two_orders",
]

_WORLD = {"labels": ("x", "y", "z"), "colors": ("0.55",) * 3, "lw": 1.0, "alpha": 0.8}
_IJK = ("$i$", "$j$", "$k$")


def _one_matrix(R: ArrayLike, name: str) -> NDArray[np.float64]:
    M = v.as_matrices(R, name)
    if M.shape != (3, 3):
        raise ValueError(f"{name} must be one matrix of shape (3, 3), got shape {M.shape}")
    return M


def plot_frame_in_world(R, labels=_IJK, title=None, elev=22, azim=-55):
    """A rotated frame (the columns of `R`, bold) inside the world frame (thin, grey).

    Parameters
    ----------
    R : array_like, shape (3, 3)
        A rotation matrix; its columns i, j, k are drawn from the origin.
    labels : three strings
        Labels of the frame's axes (math text allowed).
    title : str, optional

    Returns
    -------
    fig, ax
    """
    M = _one_matrix(R, "R")
    fig, ax = new_axes(1, elev=elev, azim=azim, size=4.2)
    draw_frame(ax, None, **_WORLD)
    draw_frame(ax, M, labels=labels)
    if title:
        ax.set_title(title, fontsize=10)
    return fig, ax


def plot_body_coordinates(R, v_body, title=None, elev=22, azim=-55):
    r"""How ``R @ v_body`` is built: the body coordinates weight the columns i, j, k.

    Draws the world frame (grey), the frame i, j, k of `R` (bold), the chain of arrows
    :math:`v_x i`, then :math:`v_y j` from its tip, then :math:`v_z k` (dashed, in the axis
    colours), and the sum :math:`R v = v_x i + v_y j + v_z k` (black).

    Returns
    -------
    fig, ax
    """
    M = _one_matrix(R, "R")
    b = v.as_vectors(v_body, "v_body")
    if b.shape != (3,):
        raise ValueError(f"v_body must be one vector of shape (3,), got shape {b.shape}")
    tips = np.cumsum(b[:, None] * M.T, axis=0)  # the chain's corners: v_x i, + v_y j, + v_z k
    lim = max(1.2, 1.15 * float(np.abs(tips).max()))
    fig, ax = new_axes(1, lim=lim, elev=elev, azim=azim, size=4.6)
    draw_frame(ax, None, **_WORLD)
    draw_frame(ax, M, labels=_IJK)
    tip = np.zeros(3)
    for c, name in enumerate("xyz"):
        step = b[c] * M[:, c]
        ax.quiver(
            *tip,
            *step,
            color=AXIS_COLORS[c],
            lw=1.6,
            linestyle="--",
            arrow_length_ratio=0.08,
            alpha=0.9,
        )
        mid = tip + 0.5 * step
        ax.text(*mid, f"$v_{name}\\,{'ijk'[c]}$", color=AXIS_COLORS[c], fontsize=10)
        tip = tip + step
    draw_vector(ax, tip, color="k", label="$Rv$", lw=2.2)
    if title:
        ax.set_title(title, fontsize=10)
    return fig, ax


def plot_columns_vs_rows(R, elev=22, azim=-55):
    """The erratum of the slide in a picture: i, j, k as columns vs. as rows.

    Left: the matrix with *columns* i, j, k turns the world axes x, y, z into i, j, k (bold): the
    intended frame. Right: the matrix with *rows* i, j, k is ``R.T``; the frame it turns x, y, z
    into (bold, its columns) is the inverse rotation, not i, j, k (dashed, for comparison).

    Returns
    -------
    fig, axes
        `axes` is a list of two 3-D Axes.
    """
    M = _one_matrix(R, "R")
    titles = (
        r"columns $i, j, k$: $R\,e_1 = i$, ...",
        r"rows $i, j, k$: the matrix $R^T$, another frame",
    )
    fig, axes = new_axes(2, titles=titles, elev=elev, azim=azim, size=4.0)
    for ax in axes:
        draw_frame(ax, None, **_WORLD)
    draw_frame(axes[0], M, labels=_IJK)
    draw_frame(axes[1], M, labels=_IJK, lw=1.5, alpha=0.45, linestyle="--")
    draw_frame(axes[1], M.T, labels=("$R^Te_1$", "$R^Te_2$", "$R^Te_3$"))
    return fig, axes


def plot_two_orders(A, B, names=("A", "B"), elev=22, azim=-55):
    r"""The two products ``A @ B`` and ``B @ A``, side by side, to show that order matters.

    Each panel draws the world frame (grey, shorter), the frame after the first rotation (the
    right-most factor; dashed, faint) and the frame of the product (bold). `names` are the two
    factors' names for the titles (math text allowed, without the dollar signs).

    Returns
    -------
    fig, axes
        `axes` is a list of two 3-D Axes.
    """
    MA, MB = _one_matrix(A, "A"), _one_matrix(B, "B")
    if len(names) != 2 or not all(isinstance(n, str) for n in names):
        raise TypeError(f"names must be two strings, got {names!r}")
    a, b = names
    titles = (f"${a}\\,{b}$: first ${b}$, then ${a}$", f"${b}\\,{a}$: first ${a}$, then ${b}$")
    fig, axes = new_axes(2, titles=titles, elev=elev, azim=azim, size=4.0)
    for ax, first, product in ((axes[0], MB, MA @ MB), (axes[1], MA, MB @ MA)):
        # the world frame shorter, so that its labels stay readable where the frames coincide
        draw_frame(ax, None, scale=0.6, **_WORLD)
        draw_frame(ax, first, labels=None, lw=1.5, alpha=0.45, linestyle="--")
        draw_frame(ax, product, labels=_IJK)
    return fig, axes
