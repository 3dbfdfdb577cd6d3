r"""Figures for the Euler-angle and Tait-Bryan notebooks (02, 03).

Every function takes the angles :math:`(\alpha, \beta, \gamma)` and a sequence string, so it
draws any of the 24 sequences (upper case intrinsic, lower case extrinsic, see
:mod:`rotlib.euler`):

* :func:`euler_step_frames`: the frames :math:`X_kY_kZ_k` after each of the three steps and the
  rotation axis of each step, in world coordinates (the numbers behind the two figures);
* :func:`plot_euler_steps`: one panel per step, the previous frame faint, the new one bold, the
  step's rotation axis highlighted;
* :func:`plot_gimbal`: three nested rings, one per rotation axis, in one or several
  configurations side by side; at gimbal lock two rings are coplanar.

And the two demonstrations of these notebooks (the widget and animation machinery is in
:mod:`rotlib.plot._explorer`), each a state, a draw function, an explorer and an animation:

* :func:`euler_explorer` (02, 03): three sliders α, β, γ turn a gimbal and a frame, with the
  gimbal lock in view (rings 1 and 2 coplanar) and a readout of how close it is, the smallest
  singular value of :func:`rotlib.euler.gimbal_map`, the map from angle rates to angular
  velocity; :func:`euler_animation` is its kernel-free form, :func:`euler_frame_strip` its small
  multiples;
* :func:`intrinsic_extrinsic_stepper` (02): a step slider 0 … 3, the intrinsic construction
  (about the moving axes) beside the extrinsic one (about the fixed axes, in reverse order);
  :func:`intrinsic_extrinsic_animation` and :func:`intrinsic_extrinsic_frame_strip`.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure
from numpy.typing import ArrayLike, NDArray

from .. import _validate as v
from .._conventions import AXES, parse_sequence, third_axis
from .._tolerances import GIMBAL_LOCK_TOL
from ..axis_angle import axis_angle_to_matrix
from ..euler import euler_to_matrix, gimbal_map
from ..matrices import rot_axis
from ._explorer import ANIMATION_DPI, Explorer, _animation, _frame_count, _slider
from .core import (
    AXIS_COLORS,
    PALETTE,
    _bare_panel,
    _frame_labels,
    _tips,
    draw_arc,
    draw_frame,
    new_axes,
    set_equal_3d,
)

__all__ = [
    "draw_euler_explorer",
    "draw_intrinsic_extrinsic",
    "euler_animation",
    "euler_explorer",
    "euler_explorer_state",
    "euler_frame_strip",
    "euler_step_frames",
    "intrinsic_extrinsic_animation",
    "intrinsic_extrinsic_frame_strip",
    "intrinsic_extrinsic_state",
    "intrinsic_extrinsic_stepper",
    "plot_euler_steps",
    "plot_gimbal",
]

ANGLE_NAMES = ("α", "β", "γ")
"""The lecture's names of the first, second and third angle."""

_TEX_ANGLES = (r"\alpha", r"\beta", r"\gamma")

LOCK_TOL = GIMBAL_LOCK_TOL
"""A configuration counts as locked when |sin β| (proper Euler) or |cos β| (Tait-Bryan) is below
this: rotlib's one lock tolerance (``rotlib._tolerances.GIMBAL_LOCK_TOL``), the one of
:func:`rotlib.matrix_to_euler`."""


def _one_triple(angles: ArrayLike) -> NDArray[np.float64]:
    a = v.as_euler_angles(angles)
    if a.shape != (3,):
        raise ValueError(f"angles must be one triple (alpha, beta, gamma), got shape {a.shape}")
    return a


def euler_step_frames(
    angles: ArrayLike, seq: str
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    r"""The frames after each step of an Euler / Tait-Bryan sequence, and each step's axis.

    Parameters
    ----------
    angles : array_like, shape (3,)
        :math:`(\alpha, \beta, \gamma)` in radians, in the order the rotations are applied.
    seq : str
        One of :data:`rotlib.EULER_SEQUENCES`.

    Returns
    -------
    frames : ndarray, shape (4, 3, 3)
        ``frames[k]`` has the axes :math:`X_k, Y_k, Z_k` of the frame after step k as columns
        (``frames[0]`` is the identity, ``frames[3]`` is ``euler_to_matrix(angles, seq)``).
    axes : ndarray, shape (3, 3)
        ``axes[k]`` is the unit rotation axis of step k + 1 in world coordinates.

    Notes
    -----
    Intrinsic (upper case): step k turns about the *moving* axis :math:`F_{k-1} e_{a_k}`, and
    :math:`R(\theta_k, F_{k-1}e_{a_k})\,F_{k-1} = F_{k-1} R_{a_k}(\theta_k)`.
    Extrinsic (lower case): step k turns about the *fixed* axis :math:`e_{a_k}`, so
    :math:`F_k = R_{a_k}(\theta_k) F_{k-1}`.

    Examples
    --------
    >>> import numpy as np, rotlib as rl
    >>> from rotlib.plot import euler_step_frames
    >>> frames, axes = euler_step_frames([0.3, 0.5, 0.7], "ZXZ")
    >>> bool(np.allclose(frames[3], rl.euler_to_matrix([0.3, 0.5, 0.7], "ZXZ")))
    True
    >>> bool(np.allclose(axes[1], rl.rot_z(0.3)[:, 0]))  # beta turns about X_1
    True
    """
    sq = parse_sequence(seq)
    ang = _one_triple(angles)
    frames = [np.eye(3)]
    axes = []
    for k in range(3):
        e = np.zeros(3)
        e[sq.axes[k]] = 1.0
        step = rot_axis(sq.axes[k], ang[k])
        prev = frames[-1]
        if sq.intrinsic:
            axes.append(prev @ e)
            frames.append(prev @ step)
        else:
            axes.append(e)
            frames.append(step @ prev)
    return np.array(frames), np.array(axes)


def _is_locked(sq, beta: float) -> bool:
    return bool(abs(np.sin(beta)) < LOCK_TOL) if sq.proper else bool(abs(np.cos(beta)) < LOCK_TOL)


def _axis_name(sq, k: int) -> str:
    """The lecture's name of the axis of step k + 1: Z_0, X_1, Z_2 (intrinsic) or z, x, z."""
    letter = AXES[sq.axes[k]]
    return f"{letter.upper()}_{k}" if sq.intrinsic else letter


def plot_euler_steps(
    angles: ArrayLike, seq: str, start: bool = True, size: float = 3.3, names=_TEX_ANGLES
):
    r"""The frames of an Euler / Tait-Bryan sequence, step by step, one panel per step.

    Each panel shows the frame before the step faint and dashed, the frame after it bold (axes
    coloured x red, y green, z blue, labelled :math:`X_k, Y_k, Z_k`; an extrinsic
    sequence's intermediate frames are primed, :math:`X'_1, X'_2`), the step's rotation axis as
    a thick translucent line in the colour of its letter, and an arc showing the turn.

    Parameters
    ----------
    angles : array_like, shape (3,)
        :math:`(\alpha, \beta, \gamma)` in radians.
    seq : str
        One of :data:`rotlib.EULER_SEQUENCES`; upper case turns about the moving axes
        (:math:`Z_0, X_1, Z_2` for ``'ZXZ'``), lower case about the fixed axes x, y, z.
    start : bool, default True
        Add a first panel with the start frame :math:`X_0Y_0Z_0 = xyz`.
    size : float
        Width of one panel in inches.
    names : three strings, default ``(r"\alpha", r"\beta", r"\gamma")``
        LaTeX names of the angles in the order given, for the titles; e.g.
        ``(r"\gamma", r"\beta", r"\alpha")`` when drawing the lecture's ZXZ rotation as the
        extrinsic ``'zxz'`` with the angles reversed.

    Returns
    -------
    fig, axes
        The figure and the list of its 3-D Axes (4 with `start`, else 3). The highlighted axis
        of each step is the line with gid ``"rotation-axis"``.

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import rotlib.plot as rp
    >>> fig, axes = rp.plot_euler_steps([0.9, 0.6, 0.7], "ZXZ")
    >>> len(axes)
    4
    """
    sq = parse_sequence(seq)
    ang = _one_triple(angles)
    frames, step_axes = euler_step_frames(ang, seq)
    if len(names) != 3:
        raise ValueError(f"names must be three strings, one per angle, got {names!r}")
    kind = "intrinsic: moving axes" if sq.intrinsic else "extrinsic: fixed axes"
    titles = []
    if start:
        titles.append("start: $X_0Y_0Z_0 = xyz$")
    for k in range(3):
        titles.append(
            f"step {k + 1}: about ${_axis_name(sq, k)}$ by ${names[k]}$ = {np.degrees(ang[k]):.0f}°"
        )
    fig, axes = new_axes(len(titles), lim=1.1, titles=titles, size=size)
    axes = list(np.atleast_1d(axes))
    fig.suptitle(f"'{seq}' ({kind})", fontsize=11)
    for ax in axes:
        _quiet_ticks(ax)
    panels = axes
    if start:
        draw_frame(axes[0], frames[0], labels=_frame_labels(0))
        panels = axes[1:]
    for k, ax in enumerate(panels):
        prev, new, u = frames[k], frames[k + 1], step_axes[k]
        color = AXIS_COLORS[sq.axes[k]]
        (line,) = ax.plot(
            *np.array([-1.25 * u, 1.25 * u]).T, color=color, lw=7, alpha=0.3, solid_capstyle="round"
        )
        line.set_gid("rotation-axis")
        ax.text(*(-1.35 * u), f"axis ${_axis_name(sq, k)}$", color=color, fontsize=10)
        draw_frame(ax, prev, labels=None, lw=1.2, alpha=0.35, linestyle="--")
        draw_frame(ax, new, labels=_frame_labels(k + 1, sq.intrinsic))
        # the arc: an axis perpendicular to u (of the previous frame, or of the world for a
        # fixed axis) turning by the step's angle
        other = (sq.axes[k] + 1) % 3
        start_vec = prev[:, other] if sq.intrinsic else np.eye(3)[:, other]
        if abs(ang[k]) > 1e-6:
            line = draw_arc(ax, u, 0.55 * start_vec, ang[k], color="k", lw=1.5)
            line.set_gid("arc")
    return fig, axes


def _quiet_ticks(ax) -> None:
    """No tick labels: the frames, not the numbers, carry the message."""
    ax.set_xticklabels([])
    ax.set_yticklabels([])
    ax.set_zticklabels([])


def _ring_planes(sq, frames: np.ndarray) -> list[tuple[np.ndarray, np.ndarray]]:
    """For each ring, the unit vectors (p, q) spanning its plane; p is the ring's own axle.

    Ring k turns with step k about p = F_k e_{a_k}; it carries the pins of the next ring, so its
    plane also holds q = F_k e_{a_{k+1}}. The innermost ring's plane holds its axle and the
    body axis that is neither a_3 nor a_2.
    """
    a = sq.axes
    second = (a[1], a[2], third_axis(a[2], a[1]))
    out = []
    for k in range(3):
        F = frames[k + 1]
        out.append((F[:, a[k]], F[:, second[k]]))
    return out


_LABEL_AT = ((-0.71, 0.71), (0.71, 0.71), (-0.71, -0.71))
"""Where on each ring (cos, sin of the angle from its axle) its label is written."""


def _draw_gimbal(ax, sq, ang: np.ndarray, title=None):
    intrinsic = sq
    if not sq.intrinsic:
        # the extrinsic 'abc' with (a1, a2, a3) is the intrinsic 'CBA' with (a3, a2, a1)
        intrinsic = parse_sequence(sq.name[::-1].upper())
        ang = ang[::-1]
    frames, _ = euler_step_frames(ang, intrinsic.name)
    radii = (1.0, 0.78, 0.56)
    t = np.linspace(0.0, 2.0 * np.pi, 121)
    rings = []
    for k, ((p, q), r) in enumerate(zip(_ring_planes(intrinsic, frames), radii, strict=True)):
        color = AXIS_COLORS[intrinsic.axes[k]]
        pts = r * (np.cos(t)[:, None] * p + np.sin(t)[:, None] * q)
        (ring,) = ax.plot(*pts.T, color=color, lw=4.5, alpha=0.85, solid_capstyle="round")
        ring.set_gid(f"ring{k + 1}")
        rings.append(ring)
        # the axle: pins from this ring out to its parent (the base for ring 1)
        outer = 1.22 if k == 0 else radii[k - 1]
        for sign in (1.0, -1.0):
            (pin,) = ax.plot(*np.array([sign * r * p, sign * outer * p]).T, color="0.15", lw=2.2)
            pin.set_gid(f"axle{k + 1}")
        name = f"${_TEX_ANGLES[k]}$: {AXES[intrinsic.axes[k]].upper()}$_{k}$"
        cs, sn = _LABEL_AT[k]
        ax.text(*(1.1 * r * (cs * p + sn * q)), name, color=color, fontsize=11, weight="bold")
    draw_frame(ax, frames[3], scale=0.38, labels=None, lw=2.0)
    _quiet_ticks(ax)
    if title is None:
        pairs = zip(ANGLE_NAMES, ang, strict=True)
        degs = ", ".join(f"{n} = {np.degrees(x):.0f}°" for n, x in pairs)
        title = f"'{intrinsic.name}': {degs}"
        if _is_locked(intrinsic, ang[1]):
            title += "\ngimbal lock: rings 1 and 2 coplanar"
    ax.set_title(title, fontsize=10)
    return rings


def plot_gimbal(
    angles: ArrayLike,
    seq: str = "ZXZ",
    titles=None,
    ax=None,
    size: float = 4.0,
    elev: float = 18,
    azim: float = -60,
):
    r"""A gimbal (three nested rings, one per rotation axis) set to Euler / Tait-Bryan angles.

    Ring 1 (outer) turns by α about the first axis, fixed in the base; ring 2 is pinned to
    ring 1 and turns by β about the second axis; ring 3 (inner) is pinned to ring 2 and turns by
    γ about the third axis; the small frame in the middle is the body, ``euler_to_matrix``.
    Each ring has the colour of its axis letter (x red, y green, z blue), its axle is drawn
    dark. At gimbal lock (β = 0, π for proper Euler, β = ±π/2 for Tait-Bryan angles) the
    axles of rings 1 and 3 lie on one line and rings 1 and 2 are coplanar.

    Parameters
    ----------
    angles : array_like, shape (3,) or (n, 3)
        One configuration, or n configurations drawn side by side.
    seq : str, default 'ZXZ'
        One of :data:`rotlib.EULER_SEQUENCES`. A gimbal realises an *intrinsic* sequence; an
        extrinsic ``'zxz'`` with (α, β, γ) is drawn as the intrinsic ``'ZXZ'`` with (γ, β, α),
        the same rotation.
    titles : list of str, optional
        One per configuration; default: the angles in degrees, and a note when locked.
    ax : 3-D Axes, optional
        Draw one configuration into this Axes instead of a new figure.
    size : float
        Width of one panel in inches.
    elev, azim : float
        The viewing angles (degrees) of new Axes.

    Returns
    -------
    fig, axes
        `axes` is one Axes for a single configuration, else a list. The rings are the lines
        with gid ``"ring1"``, ``"ring2"``, ``"ring3"`` (outer to inner).

    Examples
    --------
    >>> import matplotlib
    >>> matplotlib.use("Agg")
    >>> import numpy as np, rotlib.plot as rp
    >>> fig, axes = rp.plot_gimbal([[0.6, 0.8, 0.5], [0.6, 0.0, 0.5]], "ZXZ")
    >>> len(axes)
    2
    """
    sq = parse_sequence(seq)
    a = v.as_euler_angles(angles)
    if a.ndim > 2:
        raise ValueError(f"angles must have shape (3,) or (n, 3), got shape {a.shape}")
    batch = a.reshape(-1, 3)
    n = len(batch)
    if titles is not None and len(titles) != n:
        raise ValueError(f"titles must have one entry per configuration ({n}), got {len(titles)}")
    if ax is not None:
        if n != 1:
            raise ValueError("ax draws one configuration: pass angles of shape (3,)")
        set_equal_3d(ax, 1.05)
        _draw_gimbal(ax, sq, batch[0], None if titles is None else titles[0])
        return ax.figure, ax
    fig, axs = new_axes(n, lim=1.05, size=size, elev=elev, azim=azim)
    axs_list = [axs] if n == 1 else axs
    for k, (axk, ang) in enumerate(zip(axs_list, batch, strict=True)):
        _draw_gimbal(axk, sq, ang, None if titles is None else titles[k])
    return fig, axs


NEAR_LOCK_SIGMA = 0.2
"""The explorer's readout says "near the lock" when the smallest singular value is below this."""

_DEFAULT_ANGLES = np.radians([40.0, 50.0, 30.0])
_GREY = ("0.6",) * 3
_STATE_COLORS = {"locked": PALETTE["vermillion"], "near": PALETTE["orange"], "free": "0.15"}
_STATE_MARKERS = {"locked": "X", "near": "D", "free": "o"}
"""The marker at the current β has its own shape per level, not only its own colour."""


# --- the Euler / Tait-Bryan explorer (02, 03) -----------------------------------------------------


def _rate_map(ang: np.ndarray, sq) -> np.ndarray:
    """J with ω = J (α̇, β̇, γ̇): columns the world axes the three angles currently turn about."""
    if sq.intrinsic:
        return gimbal_map(ang, sq.name)
    # 'abc' with (α, β, γ) is 'CBA' with (γ, β, α): the same map, its columns reversed
    return gimbal_map(ang[::-1], sq.name[::-1].upper())[:, ::-1]


def _beta_range(sq) -> tuple[float, float]:
    """The middle angle's range of rotlib.matrix_to_euler: [0, π] or [-π/2, π/2]."""
    return (0.0, np.pi) if sq.proper else (-np.pi / 2, np.pi / 2)


def euler_explorer_state(angles: ArrayLike, seq: str = "ZXZ") -> dict:
    r"""The numbers behind :func:`euler_explorer`: frames, the rate map and the lock readout.

    Parameters
    ----------
    angles : array_like, shape (3,)
        :math:`(\alpha, \beta, \gamma)` in radians.
    seq : str
        One of :data:`rotlib.EULER_SEQUENCES` (proper Euler or Tait-Bryan, either case).

    Returns
    -------
    dict
        ``"seq"``, ``"angles"``; ``"R"`` = ``euler_to_matrix(angles, seq)``; ``"frames"`` of
        :func:`euler_step_frames`; ``"J"`` (3, 3), the map :math:`\omega = J\,(\dot\alpha,
        \dot\beta, \dot\gamma)^T` (world coordinates); ``"sigma"``, its singular values in
        decreasing order, and ``"sigma_min"``; ``"closeness"``, :math:`|\sin\beta|` (proper
        Euler) or :math:`|\cos\beta|` (Tait-Bryan), named in ``"closeness_name"``;
        ``"lock_betas"`` and ``"lock_name"``, where the lock is; ``"level"``: ``"locked"``
        (closeness below :data:`rotlib.plot.euler.LOCK_TOL`), ``"near"`` (σ_min below
        :data:`NEAR_LOCK_SIGMA`) or ``"free"``; ``"locked"`` (bool); ``"combination"``, at the
        lock the one combination of α and γ that still counts (``"α + γ"`` or ``"α − γ"``),
        else None; ``"status"`` (what that means, in words), ``"measure"`` (the numbers) and
        ``"readout"``, both in one line.

    Notes
    -----
    The columns of J are the axes the angles turn about, in the world: for intrinsic ``'ZXZ'``
    :math:`Z_0, X_1, Z_2`. Its smallest singular value is
    :math:`\sqrt{1 - |\cos\beta|}` for proper Euler angles and :math:`\sqrt{1 - |\sin\beta|}`
    for Tait-Bryan angles (notebooks 02, 03): zero exactly at the lock, where the first and third
    axes coincide.

    Examples
    --------
    >>> import numpy as np, rotlib.plot as rp
    >>> s = rp.euler_explorer_state(np.radians([40, 0, 30]), "ZXZ")
    >>> s["level"], s["combination"], round(float(s["sigma_min"]), 12)
    ('locked', 'α + γ', 0.0)
    >>> rp.euler_explorer_state(np.radians([40, 30, 30]), "ZYX")["level"]
    'free'
    """
    sq = parse_sequence(seq)
    ang = _one_triple(angles)
    R = euler_to_matrix(ang, seq)
    frames, _ = euler_step_frames(ang, seq)
    J = _rate_map(ang, sq)
    sigma = np.linalg.svd(J, compute_uv=False)
    beta = ang[1]
    if sq.proper:
        closeness, cname = abs(np.sin(beta)), "|sin β|"
        lock_betas, lock_name = (0.0, np.pi), "β = 0° or 180°"
    else:
        closeness, cname = abs(np.cos(beta)), "|cos β|"
        lock_betas, lock_name = (-np.pi / 2, np.pi / 2), "β = ±90°"
    locked = bool(closeness < LOCK_TOL)
    level = "locked" if locked else ("near" if sigma[-1] < NEAR_LOCK_SIGMA else "free")
    combination = None
    if locked:
        # at the lock R depends on one combination only: which one keeps R fixed?
        d = 0.25
        same_sum = np.allclose(euler_to_matrix(ang + [d, 0.0, -d], seq), R, atol=1e-9)
        combination = "α + γ" if same_sum else "α − γ"
    measure = f"σ_min(J) = {sigma[-1]:.2f}, {cname} = {closeness:.2f}"
    if level == "locked":
        status = (
            f"GIMBAL LOCK at β = {np.degrees(beta):.0f}°: rings 1 and 2 coplanar, "
            f"only {combination} counts"
        )
    elif level == "near":
        status = f"near the gimbal lock ({lock_name})"
    else:
        status = f"three independent axes (the lock is at {lock_name})"
    readout = f"{status}; {measure}"
    return {
        "seq": seq,
        "angles": ang,
        "R": R,
        "frames": frames,
        "J": J,
        "sigma": sigma,
        "sigma_min": float(sigma[-1]),
        "closeness": float(closeness),
        "closeness_name": cname,
        "lock_betas": lock_betas,
        "lock_name": lock_name,
        "level": level,
        "locked": locked,
        "combination": combination,
        "status": status,
        "measure": measure,
        "readout": readout,
    }


def _sigma_min_curve(sq, n: int = 181) -> tuple[np.ndarray, np.ndarray]:
    lo, hi = _beta_range(sq)
    betas = np.linspace(lo, hi, n)
    ang = np.column_stack([np.zeros(n), betas, np.zeros(n)])
    # the singular values do not depend on α, γ, nor on the order of J's columns
    J = gimbal_map(ang, sq.name) if sq.intrinsic else gimbal_map(ang, sq.name[::-1].upper())
    return betas, np.linalg.svd(J, compute_uv=False)[:, -1]


def draw_euler_explorer(fig: Figure, state: dict) -> dict:
    """Draw :func:`euler_explorer_state` into an empty figure: gimbal, frame, lock readout.

    Left, the gimbal of :func:`plot_gimbal` (rings gid ``ring1`` … ``ring3``); middle, the body
    frame R bold over the world frame (tip dots gid ``body-x``, ``-y``, ``-z``); right, the
    smallest singular value of J against β, the locks marked and a marker (gid ``marker``) at
    the current β, the numbers (``state["measure"]``) above it; at the top, what they mean
    (``state["status"]``, gid ``readout``); red at the lock, orange near it.

    Returns
    -------
    dict
        ``"state"``, ``"rings"`` (three Line3D), ``"tips"`` (three Line3D), ``"marker"``
        (Line2D), ``"readout"`` (Text), ``"axes"`` (gimbal, frame, curve).

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import numpy as np, rotlib.plot as rp
    >>> from matplotlib.figure import Figure
    >>> drawn = rp.draw_euler_explorer(Figure(), rp.euler_explorer_state(np.radians([40, 0, 30])))
    >>> drawn["readout"].get_text()[:12]
    'GIMBAL LOCK '
    """
    sq = parse_sequence(state["seq"])
    ang, R = state["angles"], state["R"]
    # fixed margins, no layout engine: a constrained layout would double the drawing time
    gs = fig.add_gridspec(
        1,
        3,
        width_ratios=(1.0, 1.0, 0.95),
        left=0.0,
        right=0.985,
        bottom=0.15,
        top=0.84,
        wspace=0.12,
    )
    ax_g = fig.add_subplot(gs[0], projection="3d")
    ax_f = fig.add_subplot(gs[1], projection="3d")
    ax_s = fig.add_subplot(gs[2])
    degs = ", ".join(f"{n} = {np.degrees(x):.0f}°" for n, x in zip("αβγ", ang, strict=True))
    plot_gimbal(ang, state["seq"], ax=ax_g, titles=[f"'{state['seq']}': {degs}"])
    ax_g.title.set_fontsize(9)
    _bare_panel(ax_g, 1.0)
    rings = [ln for ln in ax_g.lines if (ln.get_gid() or "").startswith("ring")]
    _bare_panel(ax_f, 1.0)
    draw_frame(ax_f, None, labels=("x", "y", "z"), colors=_GREY, lw=1.0, alpha=0.8)
    draw_frame(ax_f, R, labels=("$X$", "$Y$", "$Z$"), lw=2.5)
    tips = _tips(ax_f, R, "body")
    ax_f.set_title("the body frame R", fontsize=9)
    betas, smin = _sigma_min_curve(sq)
    deg = np.degrees
    ax_s.plot(deg(betas), smin, color="0.3", lw=2.0, label="σ_min(J)")
    for b in state["lock_betas"]:
        ax_s.axvline(deg(b), color=PALETTE["vermillion"], lw=1.0, alpha=0.7, ls="--")
    color = _STATE_COLORS[state["level"]]
    (marker,) = ax_s.plot(
        [deg(ang[1])], [state["sigma_min"]], _STATE_MARKERS[state["level"]], ms=9, color=color
    )
    marker.set_gid("marker")
    lo, hi = deg(_beta_range(sq))
    ax_s.set_xlim(lo - 5, hi + 5)
    ax_s.set_ylim(0.0, 1.05)
    ax_s.set_xticks(np.linspace(lo, hi, 5))
    ax_s.set_xlabel("β (degrees)")
    ax_s.set_ylabel("smallest singular value of J")
    ax_s.grid(alpha=0.3)
    ax_s.set_title(state["measure"], fontsize=9, color=color)
    readout = fig.suptitle(state["status"], fontsize=10, color=color)
    readout.set_gid("readout")
    return {
        "state": state,
        "rings": rings,
        "tips": tips,
        "marker": marker,
        "readout": readout,
        "axes": (ax_g, ax_f, ax_s),
    }


def euler_explorer(seq: str = "ZXZ", angles: ArrayLike | None = None) -> Explorer:
    r"""Sliders α, β, γ turning a gimbal and a frame, with the gimbal lock and a readout.

    Parameters
    ----------
    seq : str, default 'ZXZ'
        Any of the 12 proper Euler and Tait-Bryan sequences (upper case intrinsic; lower case
        extrinsic, drawn as the intrinsic gimbal with the angles reversed).
    angles : array_like, shape (3,), optional
        The start, in radians; default (40°, 50°, 30°).

    Returns
    -------
    Explorer
        Controls ``alpha``, ``gamma`` in degrees on [-180, 180] and ``beta`` on the range of
        :func:`rotlib.matrix_to_euler`, [0, 180] (proper Euler) or [-90, 90] (Tait-Bryan), so
        the locks are the ends (0 and 180) or the ends (±90). ``update(alpha=…, beta=…,
        gamma=…)`` (degrees) redraws with :func:`draw_euler_explorer`.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import rotlib.plot as rp
    >>> demo = rp.euler_explorer("ZXZ")
    >>> demo.controls["beta"].min, demo.controls["beta"].max
    (0.0, 180.0)
    >>> demo.update(beta=0.0)["state"]["level"]
    'locked'
    """
    import ipywidgets as widgets

    sq = parse_sequence(seq)
    ang = _DEFAULT_ANGLES if angles is None else _one_triple(angles)
    lo, hi = np.degrees(_beta_range(sq))
    deg = np.degrees(ang)
    controls = {
        "alpha": _slider(widgets, "α (°)", deg[0], -180.0, 180.0, 1.0),
        "beta": _slider(widgets, "β (°)", deg[1], lo, hi, 1.0),
        "gamma": _slider(widgets, "γ (°)", deg[2], -180.0, 180.0, 1.0),
    }

    def state(alpha, beta, gamma):
        return euler_explorer_state(np.radians([alpha, beta, gamma]), seq)

    lock = "β = 0° or 180°" if sq.proper else "β = ±90°"
    alt = (
        f"Explorer of the '{seq}' angles at α, β, γ = {deg[0]:.0f}°, {deg[1]:.0f}°, "
        f"{deg[2]:.0f}° (sliders in a live notebook): left the gimbal of three rings, middle the "
        f"body frame over the grey world frame, right the smallest singular value of the map "
        f"from angle rates to angular velocity against β, zero at the gimbal lock ({lock}), "
        f"with a marker at the current β and a readout of how close the lock is."
    )
    return Explorer(
        f"euler-{seq}", controls, state, draw_euler_explorer, figsize=(10.0, 3.8), alt=alt
    )


def _euler_path(sq, n: int) -> np.ndarray:
    """n angle triples: β from 50° (30° off the lock for Tait-Bryan) to the lock and back, α and
    γ turning a little; the middle frame is at the lock."""
    s = np.linspace(0.0, 1.0, n)
    lock = 0.0 if sq.proper else np.pi / 2
    start = np.radians(50.0) if sq.proper else np.radians(30.0)
    beta = lock + (start - lock) * np.abs(1.0 - 2.0 * s)
    alpha = np.radians(40.0) + np.radians(30.0) * np.sin(2.0 * np.pi * s)
    gamma = np.radians(30.0) - np.radians(40.0) * s
    return np.column_stack([alpha, beta, gamma])


def euler_animation(seq: str = "ZXZ", n_frames: int = 13, fps: float = 3.0, *, alt=None):
    r"""The Euler explorer without a kernel: β runs to the gimbal lock and back.

    An animation (HTML with its own slider and buttons) of :func:`draw_euler_explorer` along a
    path whose middle frame is at the lock (β = 0 for proper Euler, β = 90° for Tait-Bryan).

    Parameters
    ----------
    seq : str, default 'ZXZ'
    n_frames : int, default 13
        Odd numbers put one frame exactly at the lock.
    fps : float
        Frames per second when playing.
    alt : str, optional, keyword-only
        The text alternative (a sentence on what the animation shows); default one written for
        this animation, naming `seq` and where its lock is.

    Returns
    -------
    IPython.display.HTML
        Offline and deterministic (see the module docstring).

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import rotlib.plot as rp
    >>> html = rp.euler_animation("ZYX", n_frames=3).data
    >>> 'data-frames="3"' in html, "://" in html
    (True, False)
    """
    sq = parse_sequence(seq)
    n = _frame_count(n_frames)
    states = [euler_explorer_state(a, seq) for a in _euler_path(sq, n)]
    if alt is None:
        start, lock = ("50°", "β = 0°") if sq.proper else ("30°", "β = 90°")
        alt = (
            f"The '{seq}' gimbal (left), the body frame (middle) and the smallest singular value "
            f"of the map from angle rates to angular velocity against β (right), in {n} frames "
            f"as β runs from {start} to the gimbal lock at {lock} and back, α and γ turning a "
            f"little: at the lock rings 1 and 2 are coplanar, the smallest singular value falls "
            f"to zero and the readout above says GIMBAL LOCK."
        )
    return _animation(f"euler_{seq}", states, draw_euler_explorer, (8.0, 3.2), fps, alt=alt)


def _degrees(ang: np.ndarray) -> str:
    return ", ".join(f"{np.degrees(x):.0f}°" for x in ang)


def _sides_in_words(seq: str) -> str:
    """Which panel turns about which axes (an extrinsic `seq` is drawn on the left)."""
    twin = seq[::-1].swapcase()
    if parse_sequence(seq).intrinsic:
        return (
            f"on the left intrinsic about the moving axes, on the right the extrinsic '{twin}' "
            f"about the fixed axes with the angles in reverse order"
        )
    return (
        f"on the left extrinsic about the fixed axes, on the right the intrinsic '{twin}' about "
        f"the moving axes with the angles in reverse order"
    )


def euler_frame_strip(
    seq: str = "ZXZ", betas: ArrayLike | None = None, alpha: float = 0.7, gamma=0.5
):
    r"""Small multiples: the gimbal at a few β on the way to the lock, σ_min in each title.

    Parameters
    ----------
    seq : str, default 'ZXZ'
    betas : array_like, optional
        Middle angles in radians; default four steps to the lock (60°, 30°, 10°, 0° for proper
        Euler; 30°, 60°, 80°, 90° for Tait-Bryan).
    alpha, gamma : float
        The other two angles, radians.

    Returns
    -------
    fig, axes, states
        `states` are the :func:`euler_explorer_state` of the panels.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import rotlib.plot as rp
    >>> fig, axes, states = rp.euler_frame_strip("ZXZ")
    >>> [s["level"] for s in states]
    ['free', 'free', 'near', 'locked']
    """
    sq = parse_sequence(seq)
    if betas is None:
        betas = np.radians([60.0, 30.0, 10.0, 0.0] if sq.proper else [30.0, 60.0, 80.0, 90.0])
    bs = np.atleast_1d(np.asarray(betas, dtype=float))
    if bs.ndim != 1 or bs.size == 0:
        raise ValueError(f"betas must be a list of angles, got {betas!r}")
    ang = np.column_stack([np.full(bs.size, alpha), bs, np.full(bs.size, gamma)])
    states = [euler_explorer_state(a, seq) for a in ang]
    titles = []
    for s in states:
        word = {"locked": "locked", "near": "near the lock", "free": "free"}[s["level"]]
        titles.append(
            f"β = {np.degrees(s['angles'][1]):.0f}°: σ_min = {s['sigma_min']:.2f}\n{word}"
        )
    fig, axes = plot_gimbal(ang, seq, titles=titles, size=2.4)
    axes = list(np.atleast_1d(axes))
    for ax, s in zip(axes, states, strict=True):
        ax.title.set_color(_STATE_COLORS[s["level"]])
        _bare_panel(ax, 1.0)
    return fig, axes, states


# --- intrinsic and extrinsic, step by step (02) ---------------------------------------------------


def intrinsic_extrinsic_state(angles: ArrayLike, seq: str = "ZXZ", step: float = 3) -> dict:
    r"""The frames of the intrinsic construction and of the extrinsic one, after `step` steps.

    The intrinsic ``'ZXZ'`` with :math:`(\alpha, \beta, \gamma)` turns about the moving axes
    :math:`Z_0, X_1, Z_2`; the extrinsic ``'zxz'`` with :math:`(\gamma, \beta, \alpha)` turns
    about the fixed axes z, x, z, in the reverse order of the angles. After three steps both give
    ``euler_to_matrix(angles, seq)``; in between their frames differ.

    Parameters
    ----------
    angles : array_like, shape (3,)
        :math:`(\alpha, \beta, \gamma)` of `seq`, radians.
    seq : str
        Any of the 24 sequences; the other side is ``seq[::-1].swapcase()`` with the angles
        reversed (an extrinsic `seq` is drawn on the left, its intrinsic twin on the right).
    step : float in [0, 3]
        Steps done; a fraction turns the next step part of the way (for the animation).

    Returns
    -------
    dict
        ``"step"``; ``"sides"``: two dicts (left, right) with ``"seq"``, ``"angles"``,
        ``"names"`` (the lecture's letters of the angles in the order applied), ``"frames"``
        and ``"axes"`` of :func:`euler_step_frames`, ``"frame"`` (the frame after `step` steps),
        ``"before"`` (the frame before the current step), ``"active"`` (the index of the step
        being made or last made, None at step 0) and ``"turned"`` (its angle so far);
        ``"same"``: whether the two frames agree (at step 3 always).

    Examples
    --------
    >>> import numpy as np, rotlib as rl, rotlib.plot as rp
    >>> a = np.radians([50, 40, 35])
    >>> s = rp.intrinsic_extrinsic_state(a, "ZXZ", step=3)
    >>> s["sides"][1]["seq"], s["same"], bool(np.allclose(s["sides"][1]["frame"],
    ...                                                   rl.euler_to_matrix(a, "ZXZ")))
    ('zxz', True, True)
    >>> rp.intrinsic_extrinsic_state(a, "ZXZ", step=1)["same"]
    False
    """
    parse_sequence(seq)
    ang = _one_triple(angles)
    st = float(step)
    if not 0.0 <= st <= 3.0:
        raise ValueError(f"step must be in [0, 3], got {step!r}")
    done = int(np.floor(st))
    frac = st - done
    sides = []
    letters = ("α", "β", "γ")
    for s, a, names in ((seq, ang, letters), (seq[::-1].swapcase(), ang[::-1], letters[::-1])):
        frames, axes = euler_step_frames(a, s)
        if frac > 0.0:  # part of step done + 1: R(f θ, axis) applied to the frame before it
            k, turned = done, frac * a[done]
            frame = axis_angle_to_matrix(axes[k], turned) @ frames[k]
        else:
            k = done - 1 if done > 0 else None
            turned = a[k] if k is not None else 0.0
            frame = frames[done]
        before = frames[k] if k is not None else frames[0]
        sides.append(
            {
                "seq": s,
                "angles": a,
                "names": names,
                "frames": frames,
                "axes": axes,
                "frame": frame,
                "before": before,
                "active": k,
                "turned": float(turned),
            }
        )
    same = bool(np.allclose(sides[0]["frame"], sides[1]["frame"], atol=1e-12))
    return {"step": st, "sides": sides, "same": same}


def _draw_step_panel(ax, side: dict, step: float) -> dict:
    sq = parse_sequence(side["seq"])
    _bare_panel(ax, 1.0, zoom=1.6, lift=0.45)
    draw_frame(ax, None, labels=("x", "y", "z"), colors=_GREY, lw=1.0, alpha=0.7)
    k = side["active"]
    if k is not None:
        u = side["axes"][k]
        color = AXIS_COLORS[sq.axes[k]]
        (line,) = ax.plot(
            *np.array([-0.5 * u, 1.1 * u]).T, color=color, lw=7, alpha=0.3, solid_capstyle="round"
        )
        line.set_gid("rotation-axis")
        ax.text(*(-0.62 * u), f"${_axis_name(sq, k)}$", color=color, fontsize=10)
        draw_frame(ax, side["before"], labels=None, lw=1.2, alpha=0.35, linestyle="--")
        other = (sq.axes[k] + 1) % 3
        start = side["before"][:, other] if sq.intrinsic else np.eye(3)[:, other]
        if abs(side["turned"]) > 1e-6:
            draw_arc(ax, u, 0.55 * start, side["turned"], color="k", lw=1.5)
    shown = int(np.ceil(step)) if step > 0 else 0
    draw_frame(ax, side["frame"], labels=_frame_labels(shown, sq.intrinsic), lw=2.5)
    tips = _tips(ax, side["frame"], "frame")
    kind = "intrinsic: moving axes" if sq.intrinsic else "extrinsic: fixed axes"
    if k is None:
        what = "start: $X_0Y_0Z_0 = xyz$"
    else:
        deg = np.degrees(side["angles"][k])
        what = f"step {k + 1}: {side['names'][k]} = {deg:.0f}° about ${_axis_name(sq, k)}$"
    ax.set_title(f"'{side['seq']}' ({kind})\n{what}", fontsize=10)
    return {"tips": tips}


def draw_intrinsic_extrinsic(fig: Figure, state: dict) -> dict:
    """Draw :func:`intrinsic_extrinsic_state`: two panels side by side, and what they share.

    Each panel shows the world frame grey, the frame before the current step dashed, the step's
    axis as a thick translucent line (gid ``rotation-axis``) with the arc turned so far, and the
    frame after it bold (tip dots gid ``frame-x``, ``-y``, ``-z``). The line below (gid
    ``verdict``) says whether the two frames agree.

    Returns
    -------
    dict
        ``"state"``, ``"tips"`` (two lists of three Line3D: left, right), ``"verdict"`` (Text),
        ``"axes"``.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import numpy as np, rotlib.plot as rp
    >>> from matplotlib.figure import Figure
    >>> s = rp.intrinsic_extrinsic_state(np.radians([50, 40, 35]), "ZXZ", 3)
    >>> rp.draw_intrinsic_extrinsic(Figure(), s)["verdict"].get_text()[:15]
    'the same frame:'
    """
    gs = fig.add_gridspec(1, 2, left=0.0, right=1.0, bottom=0.12, top=0.84, wspace=0.02)
    ax_l = fig.add_subplot(gs[0], projection="3d")
    ax_r = fig.add_subplot(gs[1], projection="3d")
    left = _draw_step_panel(ax_l, state["sides"][0], state["step"])
    right = _draw_step_panel(ax_r, state["sides"][1], state["step"])
    s0, s1 = (side["seq"] for side in state["sides"])
    if state["step"] >= 3.0:
        text, color = (
            f"the same frame: '{s0}' with (α, β, γ) = '{s1}' with (γ, β, α)",
            PALETTE["bluish green"],
        )
    elif state["step"] == 0.0:
        text, color = "both start at the world frame xyz", "0.3"
    elif state["same"]:
        text, color = "the frames agree here (not in general)", "0.3"
    else:
        text, color = "in between, the two frames differ; they meet at step 3", "0.3"
    verdict = fig.supxlabel(text, fontsize=10, color=color)
    verdict.set_gid("verdict")
    return {
        "state": state,
        "tips": [left["tips"], right["tips"]],
        "verdict": verdict,
        "axes": (ax_l, ax_r),
    }


def intrinsic_extrinsic_stepper(angles: ArrayLike | None = None, seq: str = "ZXZ") -> Explorer:
    r"""A step slider 0 … 3: intrinsic about the moving axes beside extrinsic about the fixed ones.

    Parameters
    ----------
    angles : array_like, shape (3,), optional
        :math:`(\alpha, \beta, \gamma)` in radians; default (50°, 40°, 35°), notebook 02's.
    seq : str, default 'ZXZ'

    Returns
    -------
    Explorer
        One control, ``step`` (an integer slider 0 … 3); ``update(step=…)`` redraws with
        :func:`draw_intrinsic_extrinsic`.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import rotlib.plot as rp
    >>> demo = rp.intrinsic_extrinsic_stepper()
    >>> demo.controls["step"].max, demo.update(step=3)["state"]["same"]
    (3, True)
    """
    import ipywidgets as widgets

    ang = np.radians([50.0, 40.0, 35.0]) if angles is None else _one_triple(angles)
    parse_sequence(seq)
    step = widgets.IntSlider(
        value=0,
        min=0,
        max=3,
        step=1,
        description="step",
        continuous_update=False,
        style={"description_width": "3.5em"},
    )

    def state(step):
        return intrinsic_extrinsic_state(ang, seq, step)

    alt = (
        f"Stepper (a step slider 0 to 3 in a live notebook) at step 0: two panels show the world "
        f"frame xyz from which '{seq}' with (α, β, γ) = ({_degrees(ang)}) is built step by step, "
        f"{_sides_in_words(seq)}; after the third step both panels show the same frame."
    )
    return Explorer(
        f"steps-{seq}",
        {"step": step},
        state,
        draw_intrinsic_extrinsic,
        figsize=(8.0, 3.6),
        alt=alt,
    )


def intrinsic_extrinsic_animation(
    angles: ArrayLike | None = None,
    seq: str = "ZXZ",
    frames_per_step: int = 3,
    fps: float = 3.0,
    dpi: float = ANIMATION_DPI,
    *,
    alt=None,
):
    r"""The stepper without a kernel: the three steps on both sides, turned gradually.

    ``3 * frames_per_step + 2`` frames: the start, each step in `frames_per_step` parts, and
    the end held once more. `dpi` sets the frames' resolution: the picture is 7.2 × 3.3 inches,
    so 120 gives 864 × 396 pixels, large enough to read on a slide. `alt` (keyword-only) is the
    text alternative; by default one written for this animation.

    Returns
    -------
    IPython.display.HTML

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import rotlib.plot as rp
    >>> html = rp.intrinsic_extrinsic_animation(frames_per_step=1).data
    >>> 'data-frames="5"' in html
    True
    """
    if isinstance(dpi, bool) or not isinstance(dpi, (int, float)) or not 20 <= dpi <= 300:
        raise ValueError(f"dpi must be a number in [20, 300], got {dpi!r}")
    ang = np.radians([50.0, 40.0, 35.0]) if angles is None else _one_triple(angles)
    m = _frame_count(frames_per_step, 1)
    steps = list(np.linspace(0.0, 3.0, 3 * m + 1)) + [3.0]
    states = [intrinsic_extrinsic_state(ang, seq, s) for s in steps]
    if alt is None:
        alt = (
            f"Two frames built side by side from the world frame xyz in {len(states)} frames: "
            f"'{seq}' with (α, β, γ) = ({_degrees(ang)}), {_sides_in_words(seq)}; each step "
            f"turns gradually about its axis, drawn as a thick line with the arc turned so far "
            f"and the frame before it dashed; in between the two frames differ, after the third "
            f"step they are the same frame."
        )
    return _animation(
        f"steps_{seq}", states, draw_intrinsic_extrinsic, (7.2, 3.3), fps, dpi, alt=alt
    )


def intrinsic_extrinsic_frame_strip(
    angles: ArrayLike | None = None, seq: str = "ZXZ", size: float = 2.2
):
    """Small multiples: steps 0 … 3 in columns, the intrinsic and the extrinsic row.

    Returns
    -------
    fig, axes, states
        `axes` is a (2, 4) array of 3-D Axes; `states` the four
        :func:`intrinsic_extrinsic_state`.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import rotlib.plot as rp
    >>> fig, axes, states = rp.intrinsic_extrinsic_frame_strip()
    >>> axes.shape, [s["same"] for s in states]
    ((2, 4), [True, False, False, True])
    """
    ang = np.radians([50.0, 40.0, 35.0]) if angles is None else _one_triple(angles)
    states = [intrinsic_extrinsic_state(ang, seq, k) for k in range(4)]
    fig = plt.figure(figsize=(4 * size, 2 * size + 0.2), layout="constrained")
    axes = np.empty((2, 4), dtype=object)
    for col, st in enumerate(states):
        for row in range(2):
            ax = fig.add_subplot(2, 4, row * 4 + col + 1, projection="3d")
            _draw_step_panel(ax, st["sides"][row], st["step"])
            ax.title.set_fontsize(8)
            axes[row, col] = ax
    return fig, axes, states
