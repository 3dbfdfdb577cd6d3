"""Building blocks: 3-D axes, frames, vectors, arcs, speed plots; the palette; ``show``.

The public blocks are listed in ``__all__``. At the end, the private helpers that more than one
notebook's module draws with (the unit sphere, a frame's labels X_k Y_k Z_k, the bare panel of
a demonstration and the dots at a frame's tips) are defined once, here.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from .. import _validate as v
from ..axis_angle import axis_angle_to_matrix

PALETTE = {
    "black": "#000000",
    "orange": "#E69F00",
    "sky blue": "#56B4E9",
    "bluish green": "#009E73",
    "yellow": "#F0E442",
    "blue": "#0072B2",
    "vermillion": "#D55E00",
    "reddish purple": "#CC79A7",
}
"""Okabe and Ito's eight colours, told apart with every common colour-vision deficiency.

Every figure of rotlib.plot draws in these and in greys only (a test checks it); yellow is
kept for fills, not for lines or text on white (too little contrast). Colour never carries the
information alone: curves of one figure differ in line style or marker as well, frames carry
their axis labels at the arrow tips."""

PALETTE_LIGHT = {
    "light orange": "#F9E7BF",
    "light sky blue": "#D5ECFA",
}
"""Tints of two palette colours (three quarters white) for table cells under coloured text
(the palette colours on them keep a contrast of 3:1, enough for large bold text)."""

AXIS_COLORS = (PALETTE["vermillion"], PALETTE["bluish green"], PALETTE["blue"])
"""Colours of the x, y, z (i, j, k) axes in every figure: vermillion, bluish green, blue."""

CURVE_STYLES = (
    {"color": PALETTE["blue"], "ls": "-", "marker": "o"},
    {"color": PALETTE["vermillion"], "ls": "--", "marker": "s"},
    {"color": PALETTE["bluish green"], "ls": "-.", "marker": "^"},
    {"color": PALETTE["reddish purple"], "ls": ":", "marker": "D"},
    {"color": PALETTE["orange"], "ls": (0, (5, 1.5, 1, 1.5, 1, 1.5)), "marker": "v"},
    {"color": PALETTE["sky blue"], "ls": (0, (8, 2)), "marker": "P"},
    {"color": PALETTE["black"], "ls": (0, (1, 3)), "marker": "X"},
)
"""Colour, line style and marker of the n-th curve of a figure whose curves have no style of
their own (:func:`plot_speed`): each differs from the others in all three."""

__all__ = [
    "AXIS_COLORS",
    "CURVE_STYLES",
    "PALETTE",
    "PALETTE_LIGHT",
    "alt_text_problem",
    "draw_arc",
    "draw_frame",
    "draw_frames",
    "draw_vector",
    "new_axes",
    "plot_speed",
    "set_equal_3d",
    "show",
]

ALT_MIN_WORDS = 6
"""The shortest alternative text :func:`show` accepts, in words: a sentence, not a label."""


def set_equal_3d(ax, lim: float = 1.2) -> None:
    """Equal scale on the three axes of a 3-D Axes, from -lim to lim."""
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_zlim(-lim, lim)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")


def new_axes(n: int = 1, lim: float = 1.2, titles=None, size: float = 3.6, elev=22, azim=-55):
    """A figure with `n` 3-D Axes side by side, equal scale, a fixed view.

    Returns
    -------
    fig, axes
        `axes` is a single Axes for ``n == 1``, else a list.
    """
    if not isinstance(n, (int, np.integer)) or n < 1:
        raise ValueError(f"n must be a positive integer, got {n!r}")
    fig = plt.figure(figsize=(size * n, size), layout="constrained")
    axes = []
    for i in range(n):
        ax = fig.add_subplot(1, n, i + 1, projection="3d")
        set_equal_3d(ax, lim)
        ax.view_init(elev=elev, azim=azim)
        if titles is not None:
            ax.set_title(titles[i], fontsize=10)
        axes.append(ax)
    return fig, (axes[0] if n == 1 else axes)


def draw_vector(ax, vec, origin=(0.0, 0.0, 0.0), color="k", label=None, lw=2.0, **kw):
    """An arrow from `origin` to ``origin + vec``; `label` is written at its tip."""
    p = v.as_vectors(origin, "origin")
    d = v.as_vectors(vec, "vec")
    art = ax.quiver(*p, *d, color=color, lw=lw, arrow_length_ratio=0.12, **kw)
    if label:
        tip = p + 1.08 * d
        ax.text(*tip, label, color=color, fontsize=11)
    return art


def draw_frame(
    ax,
    R=None,
    origin=(0.0, 0.0, 0.0),
    scale: float = 1.0,
    labels=("x", "y", "z"),
    colors=AXIS_COLORS,
    lw: float = 2.5,
    alpha: float = 1.0,
    linestyle="-",
):
    """Draw the frame whose axes are the columns of `R` (the identity: the world frame).

    Parameters
    ----------
    ax : a 3-D matplotlib Axes
    R : array_like, shape (3, 3), optional
        A rotation matrix; its columns i, j, k are drawn as arrows from `origin`.
    labels : three strings or None
        Written at the arrow tips (e.g. ``("X_1", "Y_1", "Z_1")``; math text is allowed).

    Returns
    -------
    list of the three quiver artists
    """
    M = np.eye(3) if R is None else v.as_matrices(R, "R")
    if M.shape != (3, 3):
        raise ValueError(f"draw_frame draws one frame: R must have shape (3, 3), got {M.shape}")
    o = v.as_vectors(origin, "origin")
    arts = []
    for c in range(3):
        d = scale * M[:, c]
        arts.append(
            ax.quiver(
                *o,
                *d,
                color=colors[c],
                lw=lw,
                alpha=alpha,
                linestyle=linestyle,
                arrow_length_ratio=0.1,
            )
        )
        if labels:
            ax.text(*(o + 1.12 * d), labels[c], color=colors[c], fontsize=11, alpha=alpha)
    return arts


def draw_frames(ax, Rs, origins=None, labels=None, world: bool = True, **kw):
    """Draw several frames; the world frame thin and grey underneath when `world` is True."""
    Ms = v.as_matrices(Rs, "Rs").reshape(-1, 3, 3)
    if world:
        draw_frame(ax, None, labels=("x", "y", "z"), colors=("0.6",) * 3, lw=1.0, alpha=0.8)
    out = []
    for n, M in enumerate(Ms):
        o = (0.0, 0.0, 0.0) if origins is None else origins[n]
        lab = None if labels is None else labels[n]
        out.append(draw_frame(ax, M, origin=o, labels=lab, **kw))
    return out


def draw_arc(
    ax, axis, start, angle, center=(0.0, 0.0, 0.0), color="k", n: int = 60, arrow=True, **kw
):
    """The arc swept by the vector `start` turning about `axis` by `angle` (right-hand rule)."""
    ts = np.linspace(0.0, float(angle), n)
    p0 = v.as_vectors(start, "start")
    c = v.as_vectors(center, "center")
    pts = c + axis_angle_to_matrix(np.broadcast_to(axis, (n, 3)), ts) @ p0
    (line,) = ax.plot(*pts.T, color=color, **kw)
    if arrow and n >= 2:
        d = pts[-1] - pts[-2]
        ax.quiver(*pts[-2], *d, color=color, arrow_length_ratio=3.0, lw=1.0)
    return line


def plot_speed(t, speeds: dict, ax=None, ylabel="angular speed (rad per unit t)", title=None):
    """Line plot of one or more speed curves over t, e.g. ``{"slerp": w1, "lerp": w2}``.

    The n-th curve takes the colour and line style of ``CURVE_STYLES[n]`` (the legend shows
    both), so that the curves are told apart without their colours.
    """
    if ax is None:
        _, ax = plt.subplots(figsize=(6.0, 3.2), layout="constrained")
    tt = v.as_float_array(t, "t")
    for n, (name, s) in enumerate(speeds.items()):
        st = CURVE_STYLES[n % len(CURVE_STYLES)]
        ax.plot(tt, v.as_float_array(s, name), label=name, lw=2, color=st["color"], ls=st["ls"])
    ax.set_xlabel("t")
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    ax.legend()
    if title:
        ax.set_title(title)
    return ax


def alt_text_problem(alt: object) -> str | None:
    """Why `alt` is not a usable text alternative for a figure, or None if it is.

    A text alternative says in a sentence what the figure shows (for a reader who cannot see it):
    a string of at least ALT_MIN_WORDS words, not a file name, not matplotlib's
    ``<Figure size ...>`` and not nbconvert's "No description has been provided".
    """
    if not isinstance(alt, str):
        kind = type(alt).__name__
        return f"alt must be a string (a sentence on what the figure shows), got {kind}"
    text = " ".join(alt.split())
    low = text.lower()
    if low.startswith("<figure") or "no description has been provided" in low:
        return f"alt must describe the figure, not be a placeholder: {text!r}"
    if len(text.split()) < ALT_MIN_WORDS:
        return (
            f"alt must be a sentence of at least {ALT_MIN_WORDS} words on what the figure shows "
            f"(not its title), got {text!r}"
        )
    return None


def show(alt: str, fig=None) -> None:
    """Show a figure with its text alternative, in place of ``plt.show()``.

    The figure is displayed as a PNG whose output metadata carries ``alt`` (``image/png`` ->
    ``alt``), which nbconvert's pages and decks and the course website write into the image's
    ``alt`` attribute; then it is closed, so that the inline backend does not show it again.

    Parameters
    ----------
    alt : str
        A sentence (at least ALT_MIN_WORDS words) on what the figure shows, for a reader who
        cannot see it: what is drawn and what it shows, not the title again.
    fig : matplotlib.figure.Figure, optional
        The figure; by default pyplot's current one.

    Raises
    ------
    TypeError, ValueError
        If `alt` is not such a sentence, or `fig` is not a figure.
    """
    from IPython.display import display
    from matplotlib.figure import Figure

    problem = alt_text_problem(alt)
    if problem is not None:
        raise (TypeError if not isinstance(alt, str) else ValueError)(problem)
    if fig is None:
        fig = plt.gcf()
    elif not isinstance(fig, Figure):
        raise TypeError(f"fig must be a matplotlib Figure, got {type(fig).__name__}")
    display(fig, metadata={"image/png": {"alt": " ".join(alt.split())}})
    plt.close(fig)


# --- private helpers shared by the notebooks' modules ---------------------------------------------


def _sphere(ax, lim: float | None = None) -> None:
    """The unit sphere as a light grey wireframe; with `lim`, equal axes from -lim to lim."""
    u, w = np.meshgrid(np.linspace(0, 2 * np.pi, 25), np.linspace(0, np.pi, 13))
    ax.plot_wireframe(np.cos(u) * np.sin(w), np.sin(u) * np.sin(w), np.cos(w), color="0.85", lw=0.5)
    if lim is not None:
        set_equal_3d(ax, lim)


def _frame_labels(k: int, intrinsic: bool = True) -> tuple[str, str, str]:
    """X_k, Y_k, Z_k; the intermediate frames of an extrinsic sequence are primed (X'_1, X'_2),
    since they are not the lecture's intrinsic X_1Y_1Z_1, X_2Y_2Z_2 (start and end are shared)."""
    prime = "'" if not intrinsic and k in (1, 2) else ""
    return tuple(f"${c}{prime}_{k}$" for c in "XYZ")  # type: ignore[return-value]


def _bare_panel(ax, lim=1.05, elev=18, azim=-60, zoom=1.3, lift=0.0) -> None:
    """Equal scale, a fixed view, no panes or ticks: the world frame drawn grey is the reference
    (and a bare 3-D panel draws in about a third of the time); `zoom` fills the panel, `lift`
    moves the box up (frames mostly point up). The panels of the demonstrations."""
    set_equal_3d(ax, lim)
    ax.set_zlim(-lim + lift, lim + lift)
    ax.set_box_aspect((1, 1, 1), zoom=zoom)
    ax.view_init(elev=elev, azim=azim)
    ax.set_axis_off()


def _tips(ax, R: np.ndarray, gid: str) -> list:
    """A dot at the tip of each axis of the frame R (gids ``<gid>-x``, ``-y``, ``-z``): the data of
    a drawn frame, readable with ``get_data_3d``."""
    out = []
    for c in range(3):
        (dot,) = ax.plot(*R[:, c : c + 1], "o", ms=3.5, color=AXIS_COLORS[c])
        dot.set_gid(f"{gid}-{'xyz'[c]}")
        out.append(dot)
    return out
