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
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from ..axis_angle import matrix_to_axis_angle
from ..interpolate import axis_angle_lerp, axis_angle_slerp, lerp, nlerp, slerp
from ..quaternion import Quaternion
from .core import AXIS_COLORS, CURVE_STYLES, PALETTE, draw_frame, set_equal_3d
from .tait_bryan import draw_aircraft

__all__ = [
    "INTERPOLATION_SCHEME_STYLES",
    "interpolation_scheme_paths",
    "plot_body_axis_travel",
    "plot_lerp_chord",
    "plot_scheme_frame_strip",
    "plot_scheme_speeds",
    "plot_short_and_long_way",
    "scheme_angular_speeds",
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


def _one_unit(q: object, name: str) -> Quaternion:
    if not isinstance(q, Quaternion):
        raise TypeError(f"{name} must be a rotlib.Quaternion, got {type(q).__name__}")
    if q.shape != ():
        raise ValueError(f"{name} must be one quaternion, got a batch of shape {q.shape}")
    if abs(float(q.norm()) - 1.0) > 1e-9:
        raise ValueError(f"{name} must be a unit quaternion, got |{name}| = {float(q.norm()):.6g}")
    return q


def _count(n: object, least: int) -> int:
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


def interpolation_scheme_paths(q0: Quaternion, q1: Quaternion, t: object) -> dict:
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


def _sphere(ax, lim: float = 1.05) -> None:
    u, w = np.meshgrid(np.linspace(0, 2 * np.pi, 25), np.linspace(0, np.pi, 13))
    ax.plot_wireframe(np.cos(u) * np.sin(w), np.sin(u) * np.sin(w), np.cos(w), color="0.85", lw=0.5)
    set_equal_3d(ax, lim)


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
    _sphere(ax)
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
    _sphere(ax)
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
