r"""Figures for notebook 07 (quaternion interpolation): lerp, nlerp, slerp and their rivals.

* :func:`plot_lerp_chord`: the chord :math:`(1-t)q_0 + tq_1` in the plane of :math:`q_0, q_1`
  (it leaves the unit circle), its normalisation (nlerp: unequal steps) and slerp (equal steps),
  beside :math:`|(1-t)q_0 + tq_1|` over t.
* :func:`interpolation_scheme_paths`, :func:`scheme_angular_speeds`, :func:`plot_scheme_speeds`:
  five ways from :math:`q_0` to :math:`q_1` (slerp, nlerp, the lecture's two axis-angle schemes,
  Euler angles interpolated linearly) and their angular speed, measured by finite differences.
* :func:`plot_body_axis_travel`: where the body's x axis travels on the unit sphere under each.
* :func:`plot_scheme_frame_strip`: small multiples of an aircraft turning along two schemes.
* :func:`plot_short_and_long_way`: slerp with and without the flip :math:`q_1 \to -q_1`.

And the notebook's demonstration (the widget and animation machinery is in
:mod:`rotlib.plot._explorer`): :func:`slerp_explorer`, a t slider over the frames of lerp,
nlerp, slerp and notebook 04's axis-angle lerp and slerp at t, with a marker on each one's
angular-speed curve (:func:`slerp_explorer_state`, :func:`draw_slerp_explorer`), and
:func:`slerp_animation`, its kernel-free form.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure
from numpy.typing import ArrayLike

from ..axis_angle import matrix_to_axis_angle
from ..interpolate import axis_angle_lerp, axis_angle_slerp, lerp, nlerp, slerp
from ..quaternion import Quaternion
from ._explorer import Explorer, _animation, _frame_count, _slider
from .core import (
    AXIS_COLORS,
    CURVE_STYLES,
    PALETTE,
    _bare_panel,
    _sphere,
    _tips,
    draw_frame,
    set_equal_3d,
)
from .tait_bryan import draw_aircraft

__all__ = [
    "INTERPOLATION_SCHEME_STYLES",
    "draw_slerp_explorer",
    "interpolation_scheme_paths",
    "plot_body_axis_travel",
    "plot_lerp_chord",
    "plot_scheme_frame_strip",
    "plot_scheme_speeds",
    "plot_short_and_long_way",
    "scheme_angular_speeds",
    "slerp_animation",
    "slerp_explorer",
    "slerp_explorer_state",
]

INTERPOLATION_SCHEME_STYLES = {
    "slerp": {"color": PALETTE["reddish purple"], "ls": "-", "marker": "^"},
    "nlerp": {"color": PALETTE["orange"], "ls": "--", "marker": "o"},
    "axis-angle lerp": {"color": PALETTE["bluish green"], "ls": "-.", "marker": "s"},
    "axis-angle slerp": {
        "color": PALETTE["sky blue"],
        "ls": (0, (3, 1, 1, 1, 1, 1)),
        "marker": "D",
    },
    "Euler ZYX, linear": {"color": PALETTE["black"], "ls": ":", "marker": "v"},
}
"""Colour, line style and marker of each interpolation scheme, the same in every figure."""


def _one_unit(q: Quaternion, name: str) -> Quaternion:
    if not isinstance(q, Quaternion):
        raise TypeError(f"{name} must be a rotlib.Quaternion, got {type(q).__name__}")
    if q.shape != ():
        raise ValueError(f"{name} must be one quaternion, got a batch of shape {q.shape}")
    if abs(float(q.norm()) - 1.0) > 1e-9:
        raise ValueError(f"{name} must be a unit quaternion, got |{name}| = {float(q.norm()):.6g}")
    return q


def _count(n: int, least: int) -> int:
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < least:
        raise ValueError(f"n must be an integer >= {least}, got {n!r}")
    return int(n)


def _scheme_names(schemes) -> list:
    """The scheme names asked for (default all five), each a key of the styles."""
    if isinstance(schemes, str):
        raise ValueError(f"schemes must be a sequence of scheme names, got the string {schemes!r}")
    names = list(INTERPOLATION_SCHEME_STYLES) if schemes is None else list(schemes)
    unknown = [s for s in names if s not in INTERPOLATION_SCHEME_STYLES]
    if unknown or not names:
        raise ValueError(
            f"unknown schemes {unknown or names}; choose from {list(INTERPOLATION_SCHEME_STYLES)}"
        )
    return names


def interpolation_scheme_paths(q0: Quaternion, q1: Quaternion, t: ArrayLike) -> dict:
    r"""Five interpolations from the rotation :math:`q_0` to :math:`q_1`, as quaternion batches.

    * ``"slerp"``: :func:`rotlib.slerp` (the short way);
    * ``"nlerp"``: :func:`rotlib.nlerp`, the lecture's quaternion lerp (the short way); the raw
      chord :func:`rotlib.lerp` is the same rotation at every t (a quaternion and a positive
      multiple of it rotate alike), so it needs no curve of its own;
    * ``"axis-angle lerp"`` and ``"axis-angle slerp"``: the lecture's schemes of notebook 04 on
      the axes and angles (angle in [0, π]) of the two rotations;
    * ``"Euler ZYX, linear"``: the intrinsic ZYX angles of both ends, interpolated linearly.

    Parameters
    ----------
    q0, q1 : Quaternion
        One unit quaternion each.
    t : array_like, shape (n,)

    Returns
    -------
    dict
        Scheme name (the keys of :data:`INTERPOLATION_SCHEME_STYLES`) to a Quaternion of shape
        (n,).

    Examples
    --------
    >>> import numpy as np, rotlib as rl, rotlib.plot as rp
    >>> q0 = rl.Quaternion.identity()
    >>> q1 = rl.Quaternion.from_axis_angle([0, 0, 1], np.pi / 2)
    >>> paths = rp.interpolation_scheme_paths(q0, q1, np.linspace(0, 1, 5))
    >>> sorted(paths)[:2], paths["slerp"].shape
    (['Euler ZYX, linear', 'axis-angle lerp'], (5,))
    """
    q0, q1 = _one_unit(q0, "q0"), _one_unit(q1, "q1")
    tt = np.asarray(t, dtype=float)
    a, phi = matrix_to_axis_angle(q0.to_matrix())
    b, psi = matrix_to_axis_angle(q1.to_matrix())
    e0, e1 = q0.to_euler("ZYX"), q1.to_euler("ZYX")
    euler = (1.0 - tt)[:, None] * e0 + tt[:, None] * e1
    return {
        "slerp": slerp(q0, q1, tt),
        "nlerp": nlerp(q0, q1, tt),
        "axis-angle lerp": Quaternion.from_axis_angle(*axis_angle_lerp(a, phi, b, psi, tt)),
        "axis-angle slerp": Quaternion.from_axis_angle(*axis_angle_slerp(a, phi, b, psi, tt)),
        "Euler ZYX, linear": Quaternion.from_euler(euler, "ZYX"),
    }


def scheme_angular_speeds(q0: Quaternion, q1: Quaternion, n: int = 201):
    r"""The angular speed along each scheme of :func:`interpolation_scheme_paths`.

    The path is sampled at n equal steps of t; the speed between samples k and k + 1 is the
    angle of the rotation from one to the next, ``q[k + 1].angle_to(q[k])``, divided by Δt.

    Returns
    -------
    t_mid, speeds
        The midpoints of the n - 1 steps and a dict of speeds (rad per unit t) per scheme.

    Examples
    --------
    >>> import numpy as np, rotlib as rl, rotlib.plot as rp
    >>> q1 = rl.Quaternion.from_axis_angle([0, 0, 1], 1.5)
    >>> t, w = rp.scheme_angular_speeds(rl.Quaternion.identity(), q1, n=11)
    >>> t.shape, np.round(w["slerp"][:3], 12)
    ((10,), array([1.5, 1.5, 1.5]))
    """
    n = _count(n, 3)
    t = np.linspace(0.0, 1.0, n)
    dt = t[1] - t[0]
    paths = interpolation_scheme_paths(q0, q1, t)
    speeds = {name: q[1:].angle_to(q[:-1]) / dt for name, q in paths.items()}
    return 0.5 * (t[1:] + t[:-1]), speeds


def plot_scheme_speeds(q0: Quaternion, q1: Quaternion, n: int = 201, ax=None, schemes=None):
    """Plot :func:`scheme_angular_speeds`: one curve per scheme over t.

    Parameters
    ----------
    q0, q1 : Quaternion
    n : int, default 201
        Samples of t.
    ax : matplotlib Axes, optional
    schemes : sequence of str, optional
        Keys of :data:`INTERPOLATION_SCHEME_STYLES` to draw; default all five.

    Returns
    -------
    ax, (t_mid, speeds)
        ``speeds`` holds the schemes drawn.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import rotlib as rl, rotlib.plot as rp
    >>> q1 = rl.Quaternion.from_axis_angle([0, 1, 1], 2.5)
    >>> ax, (t, w) = rp.plot_scheme_speeds(rl.Quaternion.identity(), q1, n=21)
    >>> len(ax.get_lines())  # five schemes and the line of the total angle
    6
    >>> ax, (t, w) = rp.plot_scheme_speeds(rl.Quaternion.identity(), q1, n=21,
    ...                                    schemes=("slerp", "nlerp"))
    >>> sorted(w)
    ['nlerp', 'slerp']
    """
    names = _scheme_names(schemes)
    t_mid, every = scheme_angular_speeds(q0, q1, n)
    speeds = {name: every[name] for name in names}
    if ax is None:
        _, ax = plt.subplots(figsize=(8.0, 3.8), layout="constrained")
    for name, w in speeds.items():
        st = INTERPOLATION_SCHEME_STYLES[name]
        ax.plot(t_mid, w, color=st["color"], ls=st["ls"], lw=2.2, label=name)
    total = float(q1.angle_to(q0))
    ax.axhline(total, color="0.5", lw=0.8)
    ax.text(
        0.01,
        total,
        f" angle from $q_0$ to $q_1$ = {total:.2f} rad",
        va="bottom",
        fontsize=9,
        color="0.35",
    )
    ax.set_xlabel("t")
    ax.set_ylabel("angular speed (rad per unit t)")
    ax.set_ylim(0.0, None)
    ax.set_xlim(0.0, 1.0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=9, loc="lower right", ncol=2)
    ax.set_title("Angular speed: the angle between neighbouring samples / Δt", fontsize=10)
    return ax, (t_mid, speeds)


def _no_tick_labels(ax) -> None:
    ax.set_xticklabels([])
    ax.set_yticklabels([])
    ax.set_zticklabels([])


def plot_body_axis_travel(
    q0: Quaternion,
    q1: Quaternion,
    n: int = 11,
    schemes=None,
    body_axis: int = 0,
    elev: float = 25,
    azim: float = 35,
):
    r"""Where the body's x axis (or y, z) travels on the unit sphere under each scheme.

    The tip of :math:`R(t)\,e` for the body axis e, as a curve, with dots at n equal steps of t
    (so the spacing of the dots shows the timing).

    Parameters
    ----------
    q0, q1 : Quaternion
    n : int, default 11
        Dots per scheme.
    schemes : sequence of str, optional
        Keys of :data:`INTERPOLATION_SCHEME_STYLES`; default all five.
    body_axis : 0, 1 or 2
        x, y or z of the body.

    Returns
    -------
    ax, drawn
        The 3-D Axes and a dict scheme -> (n, 3) array of the dots drawn.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import numpy as np, rotlib as rl, rotlib.plot as rp
    >>> q1 = rl.Quaternion.from_axis_angle([0, 0, 1], np.pi / 2)
    >>> ax, drawn = rp.plot_body_axis_travel(rl.Quaternion.identity(), q1, n=3)
    >>> np.round(drawn["slerp"][1], 6)  # x turned by 45 degrees about z
    array([0.707107, 0.707107, 0.      ])
    """
    n = _count(n, 2)
    if body_axis not in (0, 1, 2):
        raise ValueError(f"body_axis must be 0 (x), 1 (y) or 2 (z), got {body_axis!r}")
    names = _scheme_names(schemes)
    e = np.eye(3)[body_axis]
    dots = interpolation_scheme_paths(q0, q1, np.linspace(0.0, 1.0, n))
    fine = interpolation_scheme_paths(q0, q1, np.linspace(0.0, 1.0, 161))
    fig = plt.figure(figsize=(6.4, 4.6), layout="constrained")
    ax = fig.add_subplot(projection="3d")
    _sphere(ax, 1.05)
    _no_tick_labels(ax)
    ax.view_init(elev=elev, azim=azim)
    drawn = {}
    for name in names:
        st = INTERPOLATION_SCHEME_STYLES[name]
        curve = fine[name].rotate(e)
        pts = dots[name].rotate(e)
        ax.plot(*curve.T, color=st["color"], ls=st["ls"], lw=2.0)
        ax.scatter(
            *pts.T, color=st["color"], marker=st["marker"], s=26, depthshade=False, label=name
        )
        drawn[name] = pts
    start, end = q0.rotate(e), q1.rotate(e)
    ax.scatter(*start, color="k", s=50, depthshade=False)
    ax.scatter(*end, color="k", s=50, marker="X", depthshade=False)
    letter = "xyz"[body_axis]
    ax.text(*(1.15 * start), f"start $R_0{letter}$", fontsize=10, ha="right")
    ax.text(*(1.15 * end), f"end $R_1{letter}$", fontsize=10, ha="left")
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(-0.05, 1.0))
    ax.set_title(f"Where the body's {letter} axis travels ({n} equal steps of t)", fontsize=10)
    return ax, drawn


def plot_scheme_frame_strip(
    q0: Quaternion,
    q1: Quaternion,
    schemes=("slerp", "Euler ZYX, linear"),
    ts=(0.0, 0.25, 0.5, 0.75, 1.0),
    elev: float = 20,
    azim: float = -60,
):
    """Small multiples: an aircraft and its body frame at a few t, one row per scheme.

    Returns
    -------
    axes, matrices
        A 2-D array of 3-D Axes (rows: schemes, columns: t) and a dict scheme -> (len(ts), 3, 3)
        rotation matrices drawn.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import numpy as np, rotlib as rl, rotlib.plot as rp
    >>> q1 = rl.Quaternion.from_axis_angle([0, 0, 1], np.pi / 2)
    >>> axes, Rs = rp.plot_scheme_frame_strip(rl.Quaternion.identity(), q1, ts=(0, 1))
    >>> axes.shape, Rs["slerp"].shape
    ((2, 2), (2, 3, 3))
    """
    names = list(schemes)
    unknown = [s for s in names if s not in INTERPOLATION_SCHEME_STYLES]
    if unknown or not names:
        raise ValueError(f"schemes must be keys of INTERPOLATION_SCHEME_STYLES, got {names}")
    tt = np.asarray(ts, dtype=float)
    if tt.ndim != 1 or tt.size < 1:
        raise ValueError(f"ts must be a list of parameter values, got {ts!r}")
    paths = interpolation_scheme_paths(q0, q1, tt)
    rows, cols = len(names), tt.size
    fig = plt.figure(figsize=(min(2.0 * cols, 10.0), min(2.2 * rows, 4.6)), layout="constrained")
    axes = np.empty((rows, cols), dtype=object)
    matrices = {}
    for r, name in enumerate(names):
        Rs = paths[name].to_matrix()
        matrices[name] = Rs
        for c in range(cols):
            ax = fig.add_subplot(rows, cols, r * cols + c + 1, projection="3d")
            set_equal_3d(ax, 0.9)
            ax.view_init(elev=elev, azim=azim)
            _no_tick_labels(ax)
            ax.set_xlabel("")
            ax.set_ylabel("")
            ax.set_zlabel("")
            draw_frame(ax, None, scale=0.8, labels=None, colors=("0.75",) * 3, lw=0.8)
            draw_aircraft(ax, Rs[c], scale=0.6)
            draw_frame(ax, Rs[c], scale=0.8, labels=None, lw=2.0)
            title = f"t = {tt[c]:g}"
            if c == 0:
                title = f"{name}\n{title}"
            ax.set_title(
                title,
                fontsize=9,
                color=INTERPOLATION_SCHEME_STYLES[name]["color"] if c == 0 else "k",
            )
            axes[r, c] = ax
    return axes, matrices


def plot_lerp_chord(alpha: float = np.pi / 2, n: int = 9, alphas=None):
    r"""lerp, nlerp and slerp in the plane of :math:`q_0` and :math:`q_1`, and the chord's length.

    Left: in the plane spanned by :math:`q_0` and :math:`q_1` (at angle α on the unit sphere of
    :math:`\mathbb R^4`), coordinates :math:`(q\cdot q_0, q\cdot q_\perp)` with
    :math:`q_\perp = (q_1 - \cos\alpha\,q_0)/\sin\alpha`: the chord's points
    :math:`(1-t)q_0 + tq_1` at n equal steps of t (inside the circle), their normalisations
    (nlerp, bunched near the ends) and slerp (equally spaced). Right:
    :math:`|(1-t)q_0 + tq_1|` over t for several α; it reaches 0 at t = 1/2 when α = π.

    Returns
    -------
    (ax_plane, ax_norm), points
        ``points`` maps ``"lerp"``, ``"nlerp"``, ``"slerp"`` to (n, 2) plane coordinates and
        ``"norms"`` to a dict α -> (t, |lerp(t)|).

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import numpy as np, rotlib.plot as rp
    >>> _, pts = rp.plot_lerp_chord(np.pi / 2, n=3)
    >>> np.round(pts["lerp"][1], 6), np.round(pts["nlerp"][1], 6)
    (array([0.5, 0.5]), array([0.707107, 0.707107]))
    """
    n = _count(n, 2)
    al = float(alpha)
    if not 0.0 < al < np.pi:
        raise ValueError(f"alpha must be in (0, pi), got {alpha!r}")
    al_list = [np.pi / 6, np.pi / 3, np.pi / 2, 2 * np.pi / 3, np.pi] if alphas is None else alphas
    # the two ends as quaternions: q0 = 1, q1 = (cos alpha, sin alpha i); plane coordinates
    # are then (s, x)
    q0 = Quaternion.identity()
    q1 = Quaternion(np.cos(al), np.sin(al), 0.0, 0.0)
    t = np.linspace(0.0, 1.0, n)
    points = {
        "lerp": lerp(q0, q1, t).array[:, :2],
        "nlerp": nlerp(q0, q1, t).array[:, :2],
        "slerp": slerp(q0, q1, t).array[:, :2],
    }
    _, (ax, ax2) = plt.subplots(
        1, 2, figsize=(10.0, 4.3), layout="constrained", gridspec_kw={"width_ratios": [1.0, 1.15]}
    )
    s = np.linspace(-0.15, al + 0.15, 200)
    ax.plot(np.cos(s), np.sin(s), color="0.6", lw=1.0)
    ax.plot(*points["lerp"].T, "-", color=PALETTE["vermillion"], lw=1.0)
    for (x0, y0), (x1, y1) in zip(points["lerp"], points["nlerp"], strict=True):
        ax.plot([0.0, x1], [0.0, y1], color="0.85", lw=0.7, zorder=0)
        ax.plot([x0], [y0], "s", color=PALETTE["vermillion"], ms=4)
    ax.plot(
        *points["nlerp"].T, "o", color=PALETTE["orange"], ms=9, mfc="none", mew=2, label="nlerp"
    )
    ax.plot(*points["slerp"].T, "^", color=PALETTE["reddish purple"], ms=5, label="slerp")
    ax.plot([], [], "s", color=PALETTE["vermillion"], ms=4, label="lerp (the chord)")
    ax.text(1.04, -0.08, "$q_0$", fontsize=12)
    ax.text(1.06 * np.cos(al), 1.06 * np.sin(al) + 0.02, "$q_1$", fontsize=12)
    ax.set_aspect("equal")
    ax.set_xlim(-0.25, 1.25)
    ax.set_ylim(-0.2, 1.15)
    ax.set_xlabel(r"$q\cdot q_0$")
    ax.set_ylabel(r"$q\cdot q_\perp$")
    ax.legend(fontsize=9, loc="lower left")
    ax.set_title(rf"$\alpha$ = {np.degrees(al):.0f}°, {n} equal steps of t", fontsize=10)
    ax.grid(alpha=0.3)
    norms = {}
    tf = np.linspace(0.0, 1.0, 201)
    for k, a_k in enumerate(al_list):
        qk = Quaternion(np.cos(a_k), np.sin(a_k), 0.0, 0.0)
        nk = lerp(q0, qk, tf).norm()
        norms[float(a_k)] = (tf, nk)
        st = CURVE_STYLES[k % len(CURVE_STYLES)]
        label = rf"$\alpha$ = {np.degrees(a_k):.0f}°"
        ax2.plot(tf, nk, lw=2, color=st["color"], ls=st["ls"], label=label)
    ax2.set_xlabel("t")
    ax2.set_ylabel(r"$|(1-t)\,q_0 + t\,q_1|$")
    ax2.set_ylim(0.0, 1.05)
    ax2.set_xlim(0.0, 1.0)
    ax2.grid(alpha=0.3)
    ax2.legend(fontsize=9, loc="lower left")
    ax2.set_title(r"The chord leaves the unit sphere ($\cos\alpha = q_0\cdot q_1$)", fontsize=10)
    points["norms"] = norms
    return (ax, ax2), points


def plot_short_and_long_way(
    q0: Quaternion,
    q1: Quaternion,
    n: int = 61,
    body_axis: int = 0,
    elev: float = 30,
    azim: float = -60,
):
    r"""slerp with the flip :math:`q_1\to -q_1` when :math:`q_0\cdot q_1 < 0` and without it.

    Left: where the body's x axis (or y, z) travels on the unit sphere, both ways. Right: the
    angle turned so far (the sum of the angles between neighbouring samples) over t.

    Returns
    -------
    (ax3d, ax2d), data
        ``data`` maps ``"short"`` and ``"long"`` to dicts with ``"tip"`` (n, 3) and ``"turned"``
        (n,) arrays.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import numpy as np, rotlib as rl, rotlib.plot as rp
    >>> q1 = -rl.Quaternion.from_axis_angle([0, 0, 1], 2 * np.pi / 3)  # q0 . q1 < 0
    >>> _, data = rp.plot_short_and_long_way(rl.Quaternion.identity(), q1)
    >>> [round(float(np.degrees(data[k]["turned"][-1])), 6) for k in ("short", "long")]
    [120.0, 240.0]
    """
    q0, q1 = _one_unit(q0, "q0"), _one_unit(q1, "q1")
    n = _count(n, 3)
    if body_axis not in (0, 1, 2):
        raise ValueError(f"body_axis must be 0 (x), 1 (y) or 2 (z), got {body_axis!r}")
    e = np.eye(3)[body_axis]
    t = np.linspace(0.0, 1.0, n)
    data = {}
    for key, shortest in (("short", True), ("long", False)):
        q = slerp(q0, q1, t, shortest=shortest)
        steps = q[1:].angle_to(q[:-1])
        data[key] = {"tip": q.rotate(e), "turned": np.concatenate([[0.0], np.cumsum(steps)])}
    fig = plt.figure(figsize=(10.0, 4.3), layout="constrained")
    ax = fig.add_subplot(1, 2, 1, projection="3d")
    _sphere(ax, 1.05)
    _no_tick_labels(ax)
    ax.view_init(elev=elev, azim=azim)
    styles = {
        "short": (PALETTE["reddish purple"], "-", "with the flip (shortest=True)"),
        "long": (PALETTE["vermillion"], "--", "without the flip (shortest=False)"),
    }
    for key, (color, ls, label) in styles.items():
        ax.plot(*data[key]["tip"].T, color=color, ls=ls, lw=2.2, label=label)
        tip = data[key]["tip"]
        mid = n // 2
        ax.quiver(*tip[mid], *(tip[mid + 1] - tip[mid]), color=color, lw=2, arrow_length_ratio=6.0)
    letter = "xyz"[body_axis]
    ax.scatter(*data["short"]["tip"][0], color="k", s=40, depthshade=False)
    ax.text(*(1.15 * data["short"]["tip"][0]), f"$R_0{letter}$", fontsize=11)
    ax.scatter(*data["short"]["tip"][-1], color="k", s=40, marker="X", depthshade=False)
    ax.text(*(1.15 * data["short"]["tip"][-1]), f"$R_1{letter}$", fontsize=11)
    draw_frame(ax, None, scale=1.0, labels=("x", "y", "z"), colors=AXIS_COLORS, lw=0.8, alpha=0.6)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(-0.05, 1.02))
    ax.set_title(f"The body's {letter} axis, both ways", fontsize=10)
    ax2 = fig.add_subplot(1, 2, 2)
    for key, (color, ls, label) in styles.items():
        ax2.plot(t, np.degrees(data[key]["turned"]), color=color, ls=ls, lw=2.2, label=label)
    ax2.axhline(180.0, color="0.5", lw=0.8)
    ax2.text(0.01, 182.0, "180°", fontsize=9, color="0.35")
    ax2.set_xlabel("t")
    ax2.set_ylabel("angle turned so far (degrees)")
    ax2.set_xlim(0.0, 1.0)
    ax2.set_ylim(0.0, None)
    ax2.grid(alpha=0.3)
    ax2.legend(fontsize=9, loc="upper left")
    ax2.set_title("The long way turns by more than 180°", fontsize=10)
    return (ax, ax2), data


# --- the slerp explorer ---------------------------------------------------------------------------

SLERP_EXPLORER_SCHEMES = ("lerp", "nlerp", "slerp", "axis-angle lerp", "axis-angle slerp")
_LERP_STYLE = {"color": PALETTE["vermillion"], "ls": ":", "marker": "v"}


def _style(name: str) -> dict:
    return _LERP_STYLE if name == "lerp" else INTERPOLATION_SCHEME_STYLES[name]


def _scheme_quaternions(q0: Quaternion, q1: Quaternion, t: np.ndarray) -> dict:
    """The five schemes at the parameters t; lerp normalised (the same rotation as the chord)."""
    paths = interpolation_scheme_paths(q0, q1, t)
    chord = lerp(q0, q1, t)
    out = {"lerp": chord.normalized()}
    out.update({name: paths[name] for name in SLERP_EXPLORER_SCHEMES[1:]})
    return out


def slerp_explorer_state(q0: Quaternion, q1: Quaternion, t: float, n: int = 101) -> dict:
    r"""The numbers behind :func:`slerp_explorer`: the five schemes at t and their speeds.

    Parameters
    ----------
    q0, q1 : Quaternion
        Unit quaternions, one each.
    t : float in [0, 1]
    n : int
        Samples of t for the angular-speed curves.

    Returns
    -------
    dict
        ``"t"``; ``"quaternions"`` and ``"matrices"``: scheme -> the rotation at t (lerp
        normalised for drawing: :math:`(1-t)q_0 + tq_1` over its length, which does not flip
        :math:`q_1` when :math:`q_0\cdot q_1 < 0`, unlike nlerp); ``"lerp_norm"``
        :math:`|(1-t)q_0 + tq_1|`; ``"t_mid"`` (n - 1,) and ``"speeds"`` (scheme -> (n - 1,)),
        the angular speeds by finite differences; ``"marker_speed"``: scheme -> the speed at t
        (interpolated); ``"q0"``, ``"q1"``.

    Examples
    --------
    >>> import numpy as np, rotlib as rl, rotlib.plot as rp
    >>> q1 = rl.Quaternion.from_axis_angle([0, 0, 1], np.pi / 2)
    >>> s = rp.slerp_explorer_state(rl.Quaternion.identity(), q1, 0.5)
    >>> round(float(s["marker_speed"]["slerp"]), 6), round(float(s["lerp_norm"]), 6)
    (1.570796, 0.92388)
    """
    q0, q1 = _one_unit(q0, "q0"), _one_unit(q1, "q1")
    tt = float(t)
    if not 0.0 <= tt <= 1.0:
        raise ValueError(f"t must be in [0, 1], got {t!r}")
    at_t = _scheme_quaternions(q0, q1, np.array([tt]))
    grid = np.linspace(0.0, 1.0, int(n))
    paths = _scheme_quaternions(q0, q1, grid)
    dt = grid[1] - grid[0]
    t_mid = 0.5 * (grid[1:] + grid[:-1])
    speeds = {name: q[1:].angle_to(q[:-1]) / dt for name, q in paths.items()}
    return {
        "t": tt,
        "q0": q0,
        "q1": q1,
        "quaternions": {name: q[0] for name, q in at_t.items()},
        "matrices": {name: q[0].to_matrix() for name, q in at_t.items()},
        "lerp_norm": float(lerp(q0, q1, tt).norm()),
        "t_mid": t_mid,
        "speeds": speeds,
        "marker_speed": {name: float(np.interp(tt, t_mid, w)) for name, w in speeds.items()},
    }


def draw_slerp_explorer(fig: Figure, state: dict) -> dict:
    """Draw :func:`slerp_explorer_state`: one small 3-D panel per scheme, the speeds below.

    Each panel shows the start and end frames faint, the aircraft and the frame at t bold (tip
    dots gid ``<scheme>-x``, ``-y``, ``-z``). Below, the angular speed of each scheme over t,
    a vertical line at t (gid ``t-line``) and a marker on each curve (gid ``marker-<scheme>``).

    Returns
    -------
    dict
        ``"state"``, ``"tips"`` (scheme -> three Line3D), ``"markers"`` (scheme -> Line2D),
        ``"t_line"``, ``"axes"`` (the five 3-D Axes and the speed Axes).

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import numpy as np, rotlib as rl, rotlib.plot as rp
    >>> from matplotlib.figure import Figure
    >>> q1 = rl.Quaternion.from_axis_angle([0, 0, 1], np.pi / 2)
    >>> s = rp.slerp_explorer_state(rl.Quaternion.identity(), q1, 0.25)
    >>> sorted(rp.draw_slerp_explorer(Figure(), s)["markers"])[:2]
    ['axis-angle lerp', 'axis-angle slerp']
    """
    names = SLERP_EXPLORER_SCHEMES
    gs = fig.add_gridspec(
        2,
        len(names),
        height_ratios=(1.3, 1.0),
        left=0.085,
        right=0.975,
        bottom=0.11,
        top=0.9,
        hspace=0.3,
        wspace=0.04,
    )
    R0 = state["q0"].to_matrix()
    tips, axes3d = {}, []
    for c, name in enumerate(names):
        ax = fig.add_subplot(gs[0, c], projection="3d")
        _bare_panel(ax, 0.85, elev=20, azim=-60, zoom=1.5)
        R = state["matrices"][name]
        draw_frame(ax, R0, labels=None, lw=1.0, alpha=0.35, linestyle="--")
        draw_aircraft(ax, R, scale=0.55)
        draw_frame(ax, R, scale=0.8, labels=None, lw=2.2)
        tips[name] = _tips(ax, 0.8 * R, name)
        title = name if name != "lerp" else f"lerp (normalised)\n|q| = {state['lerp_norm']:.2f}"
        ax.set_title(title, fontsize=8.5, color=_style(name)["color"])
        axes3d.append(ax)
    ax_w = fig.add_subplot(gs[1, :])
    markers = {}
    for name in names:
        st = _style(name)
        ax_w.plot(state["t_mid"], state["speeds"][name], color=st["color"], ls=st["ls"], lw=2.0)
    for name in names:
        st = _style(name)
        (m,) = ax_w.plot(
            [state["t"]],
            [state["marker_speed"][name]],
            st["marker"],
            color=st["color"],
            ms=8,
            mec="k",
            label=name,
        )
        m.set_gid(f"marker-{name}")
        markers[name] = m
    t_line = ax_w.axvline(state["t"], color="0.4", lw=1.0)
    t_line.set_gid("t-line")
    ax_w.set_xlim(0.0, 1.0)
    ax_w.set_ylim(0.0, 1.15 * max(w.max() for w in state["speeds"].values()))
    ax_w.set_xlabel("t")
    ax_w.set_ylabel("rad / unit t")
    ax_w.grid(alpha=0.3)
    ax_w.legend(fontsize=7.5, loc="lower center", ncol=5)
    ax_w.set_title(
        f"t = {state['t']:.2f}; above, dashed, the start $q_0$; below, the angular speeds",
        fontsize=9,
    )
    return {
        "state": state,
        "tips": tips,
        "markers": markers,
        "t_line": t_line,
        "axes": (*axes3d, ax_w),
    }


def _default_pair() -> tuple[Quaternion, Quaternion]:
    """Notebook 07's two rotations: ZYX angles (10°, −20°, 20°) and (120°, 50°, −100°)."""
    return (
        Quaternion.from_euler(np.radians([10.0, -20.0, 20.0]), "ZYX"),
        Quaternion.from_euler(np.radians([120.0, 50.0, -100.0]), "ZYX"),
    )


def slerp_explorer(q0: Quaternion | None = None, q1: Quaternion | None = None, t: float = 0.3):
    r"""A t slider comparing lerp, nlerp, slerp and the axis-angle lerp and slerp of notebook 04.

    Parameters
    ----------
    q0, q1 : Quaternion, optional
        Default notebook 07's pair, ZYX angles (10°, −20°, 20°) and (120°, 50°, −100°).
    t : float
        The start value of the slider.

    Returns
    -------
    Explorer
        One control, ``t`` on [0, 1] in steps of 0.01; ``update(t=…)`` redraws with
        :func:`draw_slerp_explorer`.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import numpy as np, rotlib as rl, rotlib.plot as rp
    >>> demo = rp.slerp_explorer()
    >>> drawn = demo.update(t=0.5)
    >>> q0, q1 = rp.interpolation._default_pair()
    >>> bool(np.allclose(drawn["state"]["matrices"]["slerp"], rl.slerp(q0, q1, 0.5).to_matrix()))
    True
    """
    import ipywidgets as widgets

    if q0 is None or q1 is None:
        d0, d1 = _default_pair()
        q0 = d0 if q0 is None else q0
        q1 = d1 if q1 is None else q1
    q0, q1 = _one_unit(q0, "q0"), _one_unit(q1, "q1")
    control = _slider(widgets, "t", t, 0.0, 1.0, 0.01, fmt=".2f")
    control.layout.width = "60%"

    def state(t):
        return slerp_explorer_state(q0, q1, t)

    alt = (
        f"Explorer of five interpolations between two rotations at t = {control.value:.2f} (a t "
        "slider in a live notebook): above, lerp (normalised), nlerp, slerp, axis-angle lerp and "
        "axis-angle slerp each as an aircraft and its frame, the start frame dashed; below, each "
        "one's angular speed against t, with a marker on every curve at the current t: slerp's "
        "speed is constant, the others' vary."
    )
    return Explorer(
        "slerp", {"t": control}, state, draw_slerp_explorer, figsize=(9.6, 4.2), alt=alt
    )


def slerp_animation(
    q0: Quaternion | None = None,
    q1: Quaternion | None = None,
    n_frames: int = 13,
    fps=3.0,
    *,
    alt=None,
):
    r"""The slerp explorer without a kernel: t from 0 to 1 in `n_frames` equal steps.

    `alt` (keyword-only) is the text alternative; by default one written for this animation.

    Returns
    -------
    IPython.display.HTML

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import rotlib.plot as rp
    >>> 'data-frames="2"' in rp.slerp_animation(n_frames=2).data
    True
    """
    if q0 is None or q1 is None:
        d0, d1 = _default_pair()
        q0 = d0 if q0 is None else q0
        q1 = d1 if q1 is None else q1
    n = _frame_count(n_frames)
    states = [slerp_explorer_state(q0, q1, t) for t in np.linspace(0.0, 1.0, n)]
    if alt is None:
        alt = (
            f"Five interpolations from q0 to q1 as t runs from 0 to 1 in {n} frames: above, lerp "
            "(normalised), nlerp, slerp, axis-angle lerp and axis-angle slerp each as an aircraft "
            "and its frame turning from the dashed start frame to the end; below, each one's "
            "angular speed against t, with a marker on every curve moving with t: slerp's speed "
            "is constant, the others' vary."
        )
    return _animation("slerp", states, draw_slerp_explorer, (8.0, 3.6), fps, alt=alt)
