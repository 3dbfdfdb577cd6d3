r"""Figures for the Tait-Bryan notebook (03): yaw, pitch, roll; the line of nodes; gimbal lock.

The gimbal lock is drawn as a gimbal whose rings become coplanar (:func:`plot_gimbal_lock`,
notebook 03). How close a pose is to it, the smallest singular value of notebook 02's gimbal
map against the middle angle, is 02's material: the map is mathematics, not a figure, and lives
in :func:`rotlib.euler.gimbal_map` (exported here as ``rotlib.plot.gimbal_map`` too); it feeds
the Euler explorer's readout (:mod:`rotlib.plot.euler`), and
:func:`plot_gimbal_singular_values` draws that curve (no notebook shows it at present).

Conventions as everywhere in rotlib: active rotations, column vectors, x / i red, y / j green,
z / k blue. A Tait-Bryan sequence is an intrinsic string such as ``'ZYX'`` with angles
:math:`(\alpha, \beta, \gamma)`, i.e. :math:`R = R_i(\alpha) R_j(\beta) R_k(\gamma)`.

The little aircraft is drawn in the body frame with **x forward (nose), y to the left wing,
z up** (the convention of ROS, REP 103). Aerospace texts use x forward, y right wing, z down;
the yaw-pitch-roll formulas (intrinsic ZYX) are the same in both.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from mpl_toolkits.mplot3d.art3d import Poly3DCollection
from numpy.typing import ArrayLike, NDArray

from .. import _validate as v
from .._conventions import AXES, parse_sequence
from ..euler import gimbal_map
from ..matrices import rot_axis
from .core import AXIS_COLORS, PALETTE, _frame_labels, draw_arc, draw_frame, set_equal_3d

__all__ = [
    "aircraft_polygons",
    "draw_aircraft",
    "draw_gimbal",
    "draw_line_of_nodes",
    "gimbal_map",
    "gimbal_rings",
    "plot_gimbal_lock",
    "plot_gimbal_singular_values",
    "plot_line_of_nodes",
    "plot_tait_bryan_conventions",
    "plot_yaw_pitch_roll",
]

_E = np.eye(3)
_RING_STYLES = ("-", (0, (4, 1.5)), (0, (1, 1.2)))
"""Line styles of rings 1, 2, 3 (solid, dashed, dotted): told apart without their colours."""


def _tait_bryan(seq: str) -> tuple[int, int, int]:
    """The axis indices of an intrinsic Tait-Bryan sequence; ValueError for anything else."""
    sq = parse_sequence(seq)
    if sq.proper or not sq.intrinsic:
        raise ValueError(
            f"expected an intrinsic Tait-Bryan sequence (three different upper-case letters, "
            f"one of XYZ XZY YXZ YZX ZXY ZYX), got {seq!r}"
        )
    return sq.axes


def _partial_matrices(angles: ArrayLike, axes: tuple[int, int, int]) -> list[NDArray[np.float64]]:
    """[I, R_i(a), R_i(a) R_j(b), R_i(a) R_j(b) R_k(c)]: the frame after 0, 1, 2, 3 rotations."""
    ang = v.as_euler_angles(angles)
    if ang.shape != (3,):
        raise ValueError(
            f"angles must be three numbers (alpha, beta, gamma), got shape {ang.shape}"
        )
    out = [np.eye(3)]
    for n in range(3):
        out.append(out[-1] @ rot_axis(axes[n], ang[n]))
    return out


# --- the aircraft --------------------------------------------------------------------------------


def aircraft_polygons(scale: float = 1.0) -> list[np.ndarray]:
    """The outline of a small aircraft in body coordinates (x nose, y left wing, z up).

    Returns
    -------
    list of arrays of shape (n, 3)
        Fuselage, wings, horizontal tail and vertical fin, each a closed flat polygon.
    """
    fuselage = np.array(
        [[0.95, 0, 0], [0.55, 0.07, 0], [-0.8, 0.04, 0], [-0.8, -0.04, 0], [0.55, -0.07, 0]]
    )
    wings = np.array(
        [
            [0.25, 0, 0],
            [-0.2, 0.8, 0],
            [-0.38, 0.8, 0],
            [-0.2, 0, 0],
            [-0.38, -0.8, 0],
            [-0.2, -0.8, 0],
        ]
    )
    tail = np.array(
        [
            [-0.55, 0, 0],
            [-0.78, 0.3, 0],
            [-0.88, 0.3, 0],
            [-0.8, 0, 0],
            [-0.88, -0.3, 0],
            [-0.78, -0.3, 0],
        ]
    )
    fin = np.array([[-0.5, 0, 0], [-0.8, 0, 0.32], [-0.9, 0, 0.32], [-0.82, 0, 0]])
    return [scale * p for p in (fuselage, wings, tail, fin)]


def draw_aircraft(
    ax, R=None, scale: float = 0.6, color="0.45", alpha: float = 0.55, nose_color="k"
):
    """Draw the aircraft of :func:`aircraft_polygons` turned by `R` (body to world).

    The fin is drawn in the colour of z (it points up the body's z axis) and the nose is marked,
    so that yaw, pitch and roll can be read off the picture.

    Returns
    -------
    Poly3DCollection
        Its attribute ``rotlib_vertices`` holds the polygons drawn, in world coordinates
        (``aircraft_polygons(scale)`` turned by `R`).
    """
    M = np.eye(3) if R is None else v.as_matrices(R, "R")
    if M.shape != (3, 3):
        raise ValueError(
            f"draw_aircraft draws one aircraft: R must have shape (3, 3), got {M.shape}"
        )
    polys = [p @ M.T for p in aircraft_polygons(scale)]
    colors = [color, color, color, AXIS_COLORS[2]]
    coll = Poly3DCollection(polys, facecolors=colors, edgecolors="0.2", linewidths=0.6, alpha=alpha)
    ax.add_collection3d(coll)
    nose = polys[0][0]
    ax.scatter(*nose, color=nose_color, s=12, depthshade=False)
    coll.rotlib_vertices = polys
    return coll


# --- yaw, pitch, roll step by step ---------------------------------------------------------------


def plot_yaw_pitch_roll(yaw: float, pitch: float, roll: float, size: float = 3.5):
    r"""Intrinsic ZYX in three panels: yaw ψ about z, pitch θ about Y₁, roll φ about X₂.

    Each panel shows the frame before the step (thin, dashed), the rotation axis (black), the
    swept arc and the frame after it (bold), with the aircraft in its new attitude. The last
    frame is :math:`R = R_z(\psi) R_y(\theta) R_x(\varphi)`.

    Returns
    -------
    fig, axes
    """
    axes_idx = _tait_bryan("ZYX")
    Rs = _partial_matrices([yaw, pitch, roll], axes_idx)
    names = [("yaw", r"\psi"), ("pitch", r"\theta"), ("roll", r"\varphi")]
    axis_names = ["$z$", "$Y_1$", "$X_2$"]
    values = (yaw, pitch, roll)
    fig = plt.figure(figsize=(3 * size, size + 0.3), layout="constrained")
    axs = []
    for n in range(3):
        ax = fig.add_subplot(1, 3, n + 1, projection="3d")
        set_equal_3d(ax, 1.15)
        ax.view_init(elev=20, azim=-35)  # keeps the frame labels apart
        word, letter = names[n]
        ax.set_title(
            f"{n + 1}. {word} ${letter} = {values[n]:.2f}$ about {axis_names[n]}", fontsize=10
        )
        before, after = Rs[n], Rs[n + 1]
        k = axes_idx[n]
        axis = before[:, k]
        draw_frame(ax, before, labels=None, lw=1.2, alpha=0.45, linestyle="--")
        ax.plot(*np.stack([-1.1 * axis, 1.1 * axis]).T, color="k", lw=2.0)
        moved = (k + 1) % 3
        draw_arc(ax, axis, 0.75 * before[:, moved], values[n], color=AXIS_COLORS[k], lw=2.0)
        draw_frame(ax, after, labels=_frame_labels(n + 1), lw=2.5)
        draw_aircraft(ax, after, scale=0.55)
        axs.append(ax)
    return fig, axs


# --- the line of nodes ---------------------------------------------------------------------------


def _disc(ax, normal, radius, color, alpha, n=72):
    normal = np.asarray(normal, float) / np.linalg.norm(normal)
    u = np.cross(normal, _E[np.argmin(np.abs(normal))])
    u /= np.linalg.norm(u)
    w = np.cross(normal, u)
    t = np.linspace(0.0, 2.0 * np.pi, n, endpoint=False)
    pts = radius * (np.outer(np.cos(t), u) + np.outer(np.sin(t), w))
    coll = Poly3DCollection([pts], facecolors=color, edgecolors=color, linewidths=0.8, alpha=alpha)
    ax.add_collection3d(coll)
    return coll


def draw_line_of_nodes(ax, angles, seq: str = "ZYX", radius: float = 1.0):
    r"""Draw the two planes whose intersection is the line of nodes, and the line itself.

    For an intrinsic sequence :math:`R = R_i(\alpha) R_j(\beta) R_k(\gamma)` the planes are the
    world plane orthogonal to the first axis :math:`e_i` and the body plane orthogonal to the
    third axis in its final position :math:`R e_k`; their intersection is the axis of the middle
    rotation, :math:`N = R_i(\alpha) e_j` (undefined at the gimbal lock, where the planes coincide).

    Returns
    -------
    dict
        ``"N"`` the unit direction of the line of nodes, ``"first_normal"`` and
        ``"third_normal"`` the normals of the two planes, ``"line"`` the Line3D of N.
    """
    i, j, k = _tait_bryan(seq)
    Rs = _partial_matrices(angles, (i, j, k))
    R = Rs[3]
    n_first, n_third = _E[:, i], R[:, k]
    N = Rs[1][:, j]
    _disc(ax, n_first, radius, AXIS_COLORS[i], 0.12)
    _disc(ax, n_third, radius, AXIS_COLORS[k], 0.18)
    draw_frame(ax, None, labels=tuple(AXES), colors=("0.55",) * 3, lw=1.0, alpha=0.8)
    draw_frame(ax, R, labels=_frame_labels(3), lw=2.5)
    (line,) = ax.plot(*np.stack([-1.3 * N, 1.3 * N]).T, color="k", lw=2.5)
    ax.text(*(1.38 * N), f"N = ${seq[1]}_1$", color="k", fontsize=11)
    return {"N": N, "first_normal": n_first, "third_normal": n_third, "line": line}


def plot_line_of_nodes(angles, seq: str = "ZYX", size: float = 4.6):
    r"""One figure: the line of nodes of an intrinsic Tait-Bryan sequence (see
    :func:`draw_line_of_nodes`), with a title naming the two planes.

    Returns
    -------
    fig, ax, info
        `info` is the dict of :func:`draw_line_of_nodes`.
    """
    i = _tait_bryan(seq)[0]
    fig = plt.figure(figsize=(size, size), layout="constrained")
    ax = fig.add_subplot(projection="3d")
    set_equal_3d(ax, 1.2)
    ax.view_init(elev=20, azim=-30)  # keeps the labels z, Y_3, Z_3 apart
    ax.set_box_aspect((1, 1, 1), zoom=0.9)  # room for the axis names at the edge
    info = draw_line_of_nodes(ax, angles, seq)
    first, third = AXES[i], seq[2]
    ax.set_title(
        f"{seq}: plane $\\perp$ ${first}$ (world) $\\cap$ plane $\\perp$ ${third}_3$ "
        f"(body)\n= axis of the middle rotation ${seq[1]}_1$",
        fontsize=10,
    )
    return fig, ax, info


# --- gimbal and gimbal lock ----------------------------------------------------------------------


def gimbal_rings(angles, seq: str = "ZYX", radii=(1.0, 0.8, 0.6), n: int = 121):
    r"""The three rings of a gimbal for an intrinsic Tait-Bryan sequence, as point arrays.

    Ring 1 turns by α about the world axis :math:`e_i` and carries the axle of ring 2 along
    :math:`R_1 e_j`; ring 2 turns by β about it and carries the axle of ring 3 along
    :math:`R_{12} e_k`; ring 3 turns by γ about that axle (here :math:`R_1 = R_i(\alpha)`,
    :math:`R_{12} = R_1 R_j(\beta)`). Each ring lies in the plane of its own axle and the next
    one, so at zero angles the three rings are mutually orthogonal, and at β = ±π/2 rings 1 and 2
    are coplanar: that is the gimbal lock.

    Returns
    -------
    list of three dicts
        ``"points"`` (n, 3), ``"normal"`` (3,), ``"axis"`` (the unit axle it turns about),
        ``"radius"``.
    """
    i, j, k = _tait_bryan(seq)
    if len(radii) != 3:
        raise ValueError(f"radii must be three numbers (outer, middle, inner), got {radii!r}")
    I3, R1, R12, R = _partial_matrices(angles, (i, j, k))
    planes = [(I3[:, i], R1[:, j]), (R12[:, j], R12[:, k]), (R[:, k], R[:, i])]
    axles = [I3[:, i], R1[:, j], R12[:, k]]
    t = np.linspace(0.0, 2.0 * np.pi, n)
    rings = []
    for (u, w), axle, r in zip(planes, axles, radii, strict=True):
        pts = float(r) * (np.outer(np.cos(t), u) + np.outer(np.sin(t), w))
        rings.append({"points": pts, "normal": np.cross(u, w), "axis": axle, "radius": float(r)})
    return rings


def draw_gimbal(
    ax, angles, seq: str = "ZYX", radii=(1.0, 0.8, 0.6), names=None, aircraft: bool = True
):
    """Draw the gimbal of :func:`gimbal_rings`: three rings in the colours of their axes.

    Ring 1 turns about the first axis of `seq` and is drawn in that axis' colour (z blue for
    ZYX), ring 2 in the colour of the second axis, ring 3 of the third; ring 1 solid, ring 2
    dashed, ring 3 dotted (so the legend tells them apart without colour). Black segments are the
    axles; `names` (three strings) label the rings in a legend; the aircraft sits inside ring 3.

    Returns
    -------
    dict
        ``"rings"`` the dicts of :func:`gimbal_rings`, ``"lines"`` the three ring Line3D.
    """
    i, j, k = _tait_bryan(seq)
    rings = gimbal_rings(angles, seq, radii)
    lines = []
    outer = [1.25 * radii[0], radii[0], radii[1]]
    for n, (ring, letter) in enumerate(zip(rings, (i, j, k), strict=True)):
        label = None if names is None else names[n]
        (line,) = ax.plot(
            *ring["points"].T,
            color=AXIS_COLORS[letter],
            lw=4.0,
            alpha=0.9,
            ls=_RING_STYLES[n],
            label=label,
        )
        lines.append(line)
        a, r_in, r_out = ring["axis"], ring["radius"], outer[n]
        for sgn in (1.0, -1.0):
            ax.plot(*np.stack([sgn * r_in * a, sgn * r_out * a]).T, color="k", lw=2.0)
    if names is not None:
        ax.legend(handles=lines, loc="upper left", fontsize=8, frameon=False)
    if aircraft:
        R = _partial_matrices(angles, (i, j, k))[3]
        draw_aircraft(ax, R, scale=0.75 * radii[2])
    return {"rings": rings, "lines": lines}


def plot_gimbal_lock(
    yaw: float = 0.6, roll: float = 0.4, pitch: float = 0.45, seq: str = "ZYX", size: float = 4.2
):
    r"""Two gimbals side by side: at the given pitch (three independent axes) and at pitch π/2.

    At β = π/2 the outer ring (about z) and the middle ring lie in one plane and the axle of the
    inner ring points along z: yaw and roll turn about the same line.

    Returns
    -------
    fig, axes, infos
        `infos` are the two dicts of :func:`draw_gimbal`.
    """
    first = _tait_bryan(seq)[0]
    about = (f"${AXES[first]}$", f"${seq[1]}_1$", f"${seq[2]}_2$")
    words = ("yaw", "pitch", "roll") if seq == "ZYX" else ("", "", "")
    letters = (r"\psi", r"\theta", r"\varphi") if seq == "ZYX" else (r"\alpha", r"\beta", r"\gamma")
    names = tuple(
        f"{w} ${g}$ about {a}".strip() for w, g, a in zip(words, letters, about, strict=True)
    )
    short = f"{words[1]} ${letters[1]}$".strip()
    fig = plt.figure(figsize=(2 * size, size), layout="constrained")
    axs, infos = [], []
    cases = [
        (pitch, f"{short} $= {pitch:.2f}$: three independent axes"),
        (np.pi / 2, f"{short} $= \\pi/2$: gimbal lock,\nouter and middle rings coplanar"),
    ]
    for n, (b, title) in enumerate(cases):
        ax = fig.add_subplot(1, 2, n + 1, projection="3d")
        set_equal_3d(ax, 1.1)
        ax.view_init(elev=18, azim=-35)
        ax.set_title(title, fontsize=10)
        infos.append(draw_gimbal(ax, [yaw, b, roll], seq, names=names))
        axs.append(ax)
    return fig, axs, infos


# --- the six conventions -------------------------------------------------------------------------


def plot_tait_bryan_conventions(angles, size: float = 3.0):
    r"""The same three angles in the six intrinsic Tait-Bryan conventions: six different frames.

    Each panel shows the world frame (thin, grey, in the order x, y, z of the colours) and the
    body frame :math:`R = R_i(\alpha) R_j(\beta) R_k(\gamma)` of one sequence (bold, labelled X, Y,
    Z). The panels carry no tick labels and the world axes no letters: only the directions matter,
    and numbers on the axes of six small panels run into each other, letters into the body's.

    Parameters
    ----------
    angles : three numbers
        :math:`(\alpha, \beta, \gamma)` in radians.
    size : float
        Width of one panel in inches (the figure is 3 panels wide, 2 high).

    Returns
    -------
    fig, axes, matrices
        `matrices` maps each sequence string to its rotation matrix.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import rotlib.plot as rp
    >>> fig, axes, mats = rp.plot_tait_bryan_conventions([0.9, 0.6, 0.7])
    >>> sorted(mats) == ["XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"]
    True
    """
    ang = v.as_euler_angles(angles)
    seqs = ("XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX")
    fig = plt.figure(figsize=(3 * size, 2 * size + 0.3), layout="constrained")
    axs, mats = [], {}
    for n, s in enumerate(seqs):
        ax = fig.add_subplot(2, 3, n + 1, projection="3d")
        set_equal_3d(ax, 1.0)
        _bare(ax)
        ax.view_init(elev=20, azim=-60)
        R = _partial_matrices(ang, _tait_bryan(s))[3]
        mats[s] = R
        draw_frame(ax, None, labels=None, colors=("0.55",) * 3, lw=1.0, alpha=0.8)
        draw_frame(ax, R, labels=("$X$", "$Y$", "$Z$"), lw=2.5)
        ax.set_title(
            f"{s}: $R_{s[0].lower()}(\\alpha) R_{s[1].lower()}(\\beta) R_{s[2].lower()}(\\gamma)$",
            fontsize=11,
            pad=0,
        )
        axs.append(ax)
    return fig, axs, mats


def _bare(ax) -> None:
    """No tick labels and no axis names on a small 3-D panel (the frames carry the labels)."""
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        axis.set_ticklabels([])
        axis.set_label_text("")
    ax.tick_params(length=0)


# --- the smallest singular value of the gimbal map ------------------------------------------------


def plot_gimbal_singular_values(
    seq: str = "ZYX", compare: str = "ZXZ", n: int = 721, alpha: float = 0.6, size: float = 4.1
):
    r"""The singular values of the gimbal map against the middle angle β, and where they vanish.

    Left: the three singular values of :func:`gimbal_map` of `seq` for β in [-π, π] (α = `alpha`,
    γ = 0; they do not depend on α and γ). Right: the smallest one for `seq` and for `compare`
    (a proper Euler sequence, notebook 02), with the locks marked: the zero moves from β = 0, ±π
    to β = ±π/2.

    Returns
    -------
    fig, axes, data
        `data` has ``"beta"`` (n,), ``"sigma"`` (n, 3), the singular values of `seq` in
        decreasing order, and ``"sigma_min_compare"`` (n,).

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import rotlib.plot as rp
    >>> fig, axes, data = rp.plot_gimbal_singular_values(n=5)
    >>> data["sigma"].shape
    (5, 3)
    """
    if not isinstance(n, (int, np.integer)) or n < 3:
        raise ValueError(f"n must be an integer of at least 3, got {n!r}")
    beta = np.linspace(-np.pi, np.pi, int(n))
    zeros = np.zeros_like(beta)

    def sigmas(s):
        J = gimbal_map(np.column_stack([zeros + alpha, beta, zeros]), s)
        return np.linalg.svd(J, compute_uv=False)

    sig, sig_cmp = sigmas(seq), sigmas(compare)[:, -1]
    fig, axs = plt.subplots(1, 2, figsize=(2.4 * size, size), layout="constrained")
    ticks = np.arange(-1.0, 1.01, 0.5) * np.pi
    ticklabels = ["$-\\pi$", "$-\\pi/2$", "$0$", "$\\pi/2$", "$\\pi$"]
    for ax in axs:
        ax.set_xticks(ticks, ticklabels)
        ax.set_xlim(-np.pi, np.pi)
        ax.set_ylim(0.0, 1.7)
        ax.set_xlabel("middle angle $\\beta$")
        ax.grid(alpha=0.3)
    for m, style in zip(range(3), (":", "--", "-"), strict=True):
        lw = 2.5 if m == 2 else 1.5
        axs[0].plot(
            beta,
            sig[:, m],
            style,
            lw=lw,
            color=("0.5", "0.5", PALETTE["vermillion"])[m],
            label=("largest", "middle", "smallest")[m],
        )
    axs[0].set_ylabel("singular value of $J$")
    axs[0].set_title(f"{seq}: the three singular values", fontsize=11)
    axs[0].legend(loc="upper center", fontsize=9, frameon=False, ncol=3)
    axs[1].plot(beta, sig[:, 2], lw=2.5, color=PALETTE["vermillion"], label=f"{seq} (Tait-Bryan)")
    axs[1].plot(
        beta, sig_cmp, "--", lw=2.0, color=PALETTE["blue"], label=f"{compare} (notebook 02)"
    )
    for b in (-np.pi / 2, np.pi / 2):
        axs[1].axvline(b, color=PALETTE["vermillion"], lw=0.8, alpha=0.6)
    for b in (-np.pi, 0.0, np.pi):
        axs[1].axvline(b, color=PALETTE["blue"], lw=0.8, alpha=0.6, linestyle="--")
    axs[1].set_ylabel("smallest singular value")
    axs[1].set_title("the lock: smallest singular value 0", fontsize=11)
    axs[1].legend(loc="upper center", fontsize=9, frameon=False, ncol=2)
    return fig, list(axs), {"beta": beta, "sigma": sig, "sigma_min_compare": sig_cmp}
