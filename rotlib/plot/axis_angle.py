r"""Figures for the axis-angle notebook (04): Rodrigues' construction and the interpolations.

* :func:`plot_rodrigues` draws the proof of Rodrigues' formula: v split into :math:`v_a` along
  the axis and :math:`v_\perp` across it, :math:`v_\times = a\times v`, the circle on which
  :math:`v_\perp` turns, and the result :math:`v' = v_a + v_\perp'`.
* :func:`plot_trace_formula_error` shows how much of the angle the textbook formula
  :math:`\theta = \arccos\frac{\operatorname{tr}R - 1}{2}` loses near 0 and near π.
* :func:`euler_sphere_construction` / :func:`plot_euler_sphere_construction` draw the
  lecture's proof of Euler's rotation theorem on the sphere (the great circles, the points A, Z,
  B, C, the bisecting circle and O) and why the arc AB is not the rotation angle.
* :func:`plot_vector_slerp` draws the slerp of two unit vectors: the great arc, the unit vector
  :math:`w_\perp` across u, and w as :math:`\alpha u + \beta v`.
* :func:`interpolation_speeds` / :func:`plot_interpolation_speeds` measure the angular speed
  along the lecture's axis-angle lerp and slerp and along the uniform turn about the axis of
  :math:`R_1R_0^T` (Euler's theorem applied to the rotation between the two ends);
  :func:`plot_axis_paths` draws where their rotation axes travel on the unit sphere.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from .. import _validate as v
from ..axis_angle import axis_angle_to_matrix, matrix_to_axis_angle
from ..interpolate import axis_angle_lerp, axis_angle_slerp
from .core import PALETTE, _sphere, draw_arc, draw_vector, plot_speed, set_equal_3d

__all__ = [
    "RODRIGUES_COLORS",
    "UNIFORM_TURN",
    "euler_sphere_construction",
    "interpolation_speeds",
    "plot_axis_paths",
    "plot_euler_sphere_construction",
    "plot_interpolation_speeds",
    "plot_rodrigues",
    "plot_trace_formula_error",
    "plot_vector_slerp",
    "rodrigues_parts",
]

UNIFORM_TURN = "uniform turn about the axis of R₁R₀ᵀ"
r"""The reference path :math:`R(t) = R(t\Theta, c)\,R_0`, where :math:`R_1R_0^T = R(\Theta, c)`."""

RODRIGUES_COLORS = {
    "a": PALETTE["black"],
    "v": "0.35",
    "v_a": PALETTE["reddish purple"],
    "v_perp": PALETTE["orange"],
    "v_cross": PALETTE["sky blue"],
    "v_perp_rot": PALETTE["blue"],
    "v_rot": PALETTE["vermillion"],
}
"""Colours of the pieces of Rodrigues' construction, from rotlib.plot.PALETTE; every piece is
also named by its label at the tip (or along it, for v and v'), so colour is not the only clue."""

PATH_STYLES = {
    "axis-angle lerp": {"color": PALETTE["orange"], "ls": "--", "marker": "o"},
    "axis-angle slerp": {"color": PALETTE["sky blue"], "ls": "-", "marker": "s"},
    UNIFORM_TURN: {"color": PALETTE["reddish purple"], "ls": ":", "marker": "^"},
}


def rodrigues_parts(vec, axis, angle) -> dict:
    r"""The vectors of the lecture's proof of Rodrigues' formula, as a dict of arrays (3,).

    Keys: ``a`` (the unit axis), ``v``, ``v_a`` :math:`=(a\cdot v)a`, ``v_perp``
    :math:`= v - v_a`, ``v_cross`` :math:`= a\times v_\perp`, ``v_perp_rot``
    :math:`=\cos\theta\,v_\perp + \sin\theta\,v_\times` and ``v_rot`` :math:`= v_a + v_\perp'`.
    """
    vv = v.as_vectors(vec, "vec")
    a = v.unit_axes(axis, "axis")
    th = v.as_angles(angle, "angle")
    if vv.shape != (3,) or a.shape != (3,) or th.shape != ():
        raise ValueError("rodrigues_parts takes one vector (3,), one axis (3,) and one angle")
    v_a = float(a @ vv) * a
    v_perp = vv - v_a
    v_cross = np.cross(a, v_perp)
    v_perp_rot = np.cos(th) * v_perp + np.sin(th) * v_cross
    return {
        "a": a,
        "v": vv,
        "v_a": v_a,
        "v_perp": v_perp,
        "v_cross": v_cross,
        "v_perp_rot": v_perp_rot,
        "v_rot": v_a + v_perp_rot,
    }


def plot_rodrigues(vec, axis, angle, lim: float = 1.3, elev: float = 25, azim: float = 60):
    r"""Draw the decomposition of Rodrigues' proof for one vector, axis and angle: two panels.

    Left, in 3-D, from the origin: the axis a (black, its line dashed), v (grey), :math:`v_a`
    (purple) and the result :math:`v'` (pink); from the tip of :math:`v_a`, in the plane across
    the axis: :math:`v_\perp` (orange), :math:`v_\times` (cyan), :math:`v_\perp'` (brown), the
    circle of radius :math:`|v_\perp|` on which :math:`v_\perp` turns (dotted) and the arc it
    sweeps. Right, the same plane seen down the axis (a points at the reader): :math:`v_\perp`
    and :math:`v_\times` are two perpendicular radii of one circle, so
    :math:`v_\perp' = \cos\theta\,v_\perp + \sin\theta\,v_\times` is the ordinary rotation of
    the plane.

    Returns
    -------
    (ax3d, ax2d), parts
        The two Axes and the dict of :func:`rodrigues_parts`.
    """
    p = rodrigues_parts(vec, axis, angle)
    th = float(angle)
    fig = plt.figure(figsize=(9.6, 4.6), layout="constrained")
    ax = fig.add_subplot(1, 2, 1, projection="3d")
    set_equal_3d(ax, lim)
    ax.view_init(elev=elev, azim=azim)
    col = RODRIGUES_COLORS
    a, v_a = p["a"], p["v_a"]
    # the axis: a dashed line through the origin, the unit vector a drawn thin along it
    ax.plot(*np.stack([-0.6 * lim * a, lim * a]).T, color=col["a"], lw=0.8, ls="--")
    draw_vector(ax, a, color=col["a"], label="$a$", lw=1.0)
    # v and v' end where v_perp and v_perp' end: their labels go at the middle instead
    draw_vector(ax, p["v"], color=col["v"])
    ax.text(*(0.55 * p["v"]), "$v$", color=col["v"], fontsize=11)
    draw_vector(ax, v_a, color=col["v_a"], label="$v_a$", lw=3.0)
    draw_vector(ax, p["v_perp"], origin=v_a, color=col["v_perp"], label=r"$v_\perp$")
    draw_vector(ax, p["v_cross"], origin=v_a, color=col["v_cross"], label=r"$v_\times$")
    draw_vector(ax, p["v_perp_rot"], origin=v_a, color=col["v_perp_rot"], label=r"$v_\perp'$")
    draw_vector(ax, p["v_rot"], color=col["v_rot"])
    ax.text(*(0.55 * p["v_rot"]), "$v'$", color=col["v_rot"], fontsize=11)
    # the circle of rotation, centred at the tip of v_a, radius |v_perp|
    draw_arc(
        ax, a, p["v_perp"], 2 * np.pi, center=v_a, color="0.5", n=121, arrow=False, lw=0.8, ls=":"
    )
    draw_arc(ax, a, 0.35 * p["v_perp"], th, center=v_a, color=col["v_perp_rot"], lw=1.2)
    ax.set_title(rf"$v' = v_a + v_\perp'$, $\theta$ = {np.degrees(th):.0f}°", fontsize=10)

    # the plane across the axis, in the basis (v_perp, v_cross) / r
    ax2 = fig.add_subplot(1, 2, 2)
    r = float(np.linalg.norm(p["v_perp"]))
    s = np.linspace(0.0, 2 * np.pi, 181)
    ax2.plot(r * np.cos(s), r * np.sin(s), color="0.5", lw=0.8, ls=":")
    s = np.linspace(0.0, th, 61)
    ax2.plot(0.3 * r * np.cos(s), 0.3 * r * np.sin(s), color=col["v_perp_rot"], lw=1.2)
    ax2.text(
        0.36 * r * np.cos(th / 2),
        0.36 * r * np.sin(th / 2),
        r"$\theta$",
        color=col["v_perp_rot"],
        fontsize=12,
    )
    for name, xy, label in (
        ("v_perp", (r, 0.0), r"$v_\perp$"),
        ("v_cross", (0.0, r), r"$v_\times = a\times v$"),
        ("v_perp_rot", (r * np.cos(th), r * np.sin(th)), r"$v_\perp'$"),
    ):
        ax2.annotate(
            "",
            xy=xy,
            xytext=(0.0, 0.0),
            arrowprops={"arrowstyle": "-|>", "color": col[name], "lw": 2},
        )
        ax2.text(
            1.1 * xy[0], 1.1 * xy[1], label, color=col[name], fontsize=12, ha="center", va="center"
        )
    ax2.plot([0.0], [0.0], "o", color=col["v_a"], ms=5)
    ax2.text(
        0.0,
        -0.16 * r,
        r"tip of $v_a$ ($a$ points at you)",
        color=col["v_a"],
        fontsize=9,
        ha="center",
    )
    ax2.set_aspect("equal")
    ax2.set_xlim(-1.45 * r, 1.45 * r)
    ax2.set_ylim(-1.3 * r, 1.3 * r)
    ax2.axis("off")
    ax2.set_title(
        r"The plane across $a$: $v_\perp' = \cos\theta\,v_\perp + \sin\theta\,v_\times$",
        fontsize=10,
    )
    return (ax, ax2), p


def plot_trace_formula_error(ax=None, n: int = 60):
    r"""Angle error of :math:`\arccos\frac{\operatorname{tr}R-1}{2}` near 0 and near π (log-log).

    For θ = δ and θ = π - δ, δ from 1e-10 to 1e-1, the rotation :math:`R(\theta, a)` about a
    fixed axis is built, and the angle recovered by the trace formula and by
    :func:`rotlib.matrix_to_axis_angle` are compared with θ.

    Returns
    -------
    ax, errors
        ``errors`` maps ``"trace formula, θ = δ"`` etc. to arrays of absolute errors (length n);
        ``errors["delta"]`` holds the δ values.
    """
    if ax is None:
        _, ax = plt.subplots(figsize=(6.4, 3.4), layout="constrained")
    delta = np.logspace(-10, -1, n)
    axis = np.array([1.0, 2.0, 2.0]) / 3.0
    errors = {"delta": delta}
    styles = {}
    for where, theta in (("θ = δ", delta), ("θ = π − δ", np.pi - delta)):
        R = axis_angle_to_matrix(axis, theta)
        cos_t = np.clip((np.trace(R, axis1=-2, axis2=-1) - 1.0) / 2.0, -1.0, 1.0)
        errors[f"trace formula, {where}"] = np.abs(np.arccos(cos_t) - theta)
        errors[f"rl.matrix_to_axis_angle, {where}"] = np.abs(matrix_to_axis_angle(R)[1] - theta)
        styles[f"trace formula, {where}"] = "-" if where == "θ = δ" else "--"
        styles[f"rl.matrix_to_axis_angle, {where}"] = (
            "-." if where == "θ = δ" else (0, (5, 1.5, 1, 1.5, 1, 1.5))
        )
    floor = 1e-18  # exact zeros cannot be drawn on a log axis
    for name, ls in styles.items():
        color = PALETTE["vermillion"] if name.startswith("trace") else PALETTE["blue"]
        ax.loglog(delta, np.maximum(errors[name], floor), ls=ls, color=color, lw=2, label=name)
    ax.loglog(delta, delta, color="0.6", lw=1, ls=":", label="error = δ (all digits lost)")
    ax.set_xlabel("δ (rad)")
    ax.set_ylabel("|angle error| (rad)")
    ax.set_ylim(floor / 2, 1.0)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    ax.set_title("Recovering θ from R: trace formula vs rotlib", fontsize=10)
    return ax, errors


def _paths(axis0, angle0, axis1, angle1, n):
    t = np.linspace(0.0, 1.0, n)
    a = v.unit_axes(axis0, "axis0")
    b = v.unit_axes(axis1, "axis1")
    if a.shape != (3,) or b.shape != (3,):
        raise ValueError("give one axis (3,) for each end")
    phi = float(v.as_angles(angle0, "angle0"))
    psi = float(v.as_angles(angle1, "angle1"))
    out = {}
    for name, f in (("axis-angle lerp", axis_angle_lerp), ("axis-angle slerp", axis_angle_slerp)):
        axes, angles = f(a, phi, b, psi, t)
        out[name] = (axes, axis_angle_to_matrix(axes, angles))
    # Euler's theorem for the rotation between the ends: R1 R0^T = R(Theta, c); turn about c
    # at a constant rate, R(t) = R(t Theta, c) R0
    R0, R1 = axis_angle_to_matrix(a, phi), axis_angle_to_matrix(b, psi)
    c, big_theta = matrix_to_axis_angle(R1 @ R0.T)
    Rt = axis_angle_to_matrix(c, t * big_theta) @ R0
    out[UNIFORM_TURN] = (matrix_to_axis_angle(Rt)[0], Rt)
    return t, out


def interpolation_speeds(axis0, angle0, axis1, angle1, n: int = 201):
    r"""Angular speed along three interpolations from :math:`R(\varphi, a)` to :math:`R(\psi, b)`.

    The lecture's axis-angle lerp and slerp, and the uniform turn :math:`R(t\Theta, c)\,R_0`
    about the axis c of the rotation :math:`R_1R_0^T = R(\Theta, c)` between the two ends.
    The path is sampled at n equal steps of t; the speed between samples k and k + 1 is the
    angle of :math:`R_{k+1}R_k^T` (the rotation from one sample to the next) divided by Δt.

    Returns
    -------
    t_mid, speeds
        Midpoints of the t steps (n - 1) and a dict ``{"axis-angle lerp": ..., "axis-angle
        slerp": ..., UNIFORM_TURN: ...}`` of speeds in rad per unit t.

    Examples
    --------
    >>> import numpy as np, rotlib.plot as rp
    >>> t, speeds = rp.interpolation_speeds([1, 0, 0], 1.0, [0, 1, 0], 2.0, n=11)
    >>> bool(np.ptp(speeds[rp.UNIFORM_TURN]) < 1e-9), bool(np.ptp(speeds["axis-angle lerp"]) > 0.1)
    (True, True)
    """
    if not isinstance(n, (int, np.integer)) or n < 3:
        raise ValueError(f"n must be an integer >= 3, got {n!r}")
    t, paths = _paths(axis0, angle0, axis1, angle1, n)
    dt = t[1] - t[0]
    speeds = {}
    for name, (_, R) in paths.items():
        step = R[1:] @ np.swapaxes(R[:-1], -1, -2)
        speeds[name] = matrix_to_axis_angle(step)[1] / dt
    return 0.5 * (t[1:] + t[:-1]), speeds


def plot_interpolation_speeds(axis0, angle0, axis1, angle1, n: int = 201, ax=None):
    """Plot :func:`interpolation_speeds` (one curve per interpolation, with rotlib.plot.plot_speed).

    Returns
    -------
    ax, (t_mid, speeds)
    """
    t_mid, speeds = interpolation_speeds(axis0, angle0, axis1, angle1, n)
    ax = plot_speed(t_mid, speeds, ax=ax, title="Angular speed along the interpolated rotations")
    for line, name in zip(ax.get_lines(), speeds, strict=True):
        line.set_color(PATH_STYLES[name]["color"])
        line.set_linestyle(PATH_STYLES[name]["ls"])
    top = max(float(np.max(s)) for s in speeds.values())
    ax.set_ylim(0.0, 1.5 * top)  # room for the legend above the curves
    ax.legend(loc="upper right", fontsize=9)
    return ax, (t_mid, speeds)


def plot_axis_paths(axis0, angle0, axis1, angle1, n: int = 11, point=(0.0, 0.0, 1.0)):
    r"""Where the three interpolations go, on the unit sphere, dots at n equal steps of t.

    Left: the rotation axis. Axis-angle lerp and slerp move it along the great arc from a to b
    (lerp's normalised chord lies in the plane of a and b). The axis of the uniform turn
    :math:`R(t\Theta, c)R_0` runs along the same arc whenever the short way between the ends is
    taken (notebook 07 shows why: it is quaternion slerp). The paths differ in their timing: equal
    steps of t are unequal steps on the arc. The view looks down the normal of that plane.

    Right: what the object does, the path :math:`R(t)\,p` of one of its points p (default: the
    tip of its k axis). Here the three paths differ.

    Returns
    -------
    (ax_axis, ax_point), drawn
        The two 3-D Axes and ``{"axis": {...}, "point": {...}}``, each a dict of the (n, 3)
        arrays of dots drawn, keyed like the legend.
    """
    if not isinstance(n, (int, np.integer)) or n < 2:
        raise ValueError(f"n must be an integer >= 2, got {n!r}")
    pt = v.as_vectors(point, "point")
    if pt.shape != (3,):
        raise ValueError(f"point must be one vector (3,), got shape {pt.shape}")
    _, paths = _paths(axis0, angle0, axis1, angle1, n)
    _, fine = _paths(axis0, angle0, axis1, angle1, 101)
    a = paths["axis-angle lerp"][0][0]
    b = paths["axis-angle lerp"][0][-1]
    normal = np.cross(a, b)
    if np.linalg.norm(normal) < 1e-9:
        normal = np.array([0.0, 0.0, 1.0])
    normal = normal / np.linalg.norm(normal)
    elev = float(np.degrees(np.arcsin(np.clip(normal[2], -1.0, 1.0))))
    azim = float(np.degrees(np.arctan2(normal[1], normal[0])))
    fig = plt.figure(figsize=(10.0, 4.8), layout="constrained")
    ax1 = fig.add_subplot(1, 2, 1, projection="3d")
    ax2 = fig.add_subplot(1, 2, 2, projection="3d")
    set_equal_3d(ax1, 1.1)
    set_equal_3d(ax2, 1.1)
    ax1.view_init(elev=elev, azim=azim)
    ax1.set_axis_off()  # seen down the normal, the coordinate axes would only clutter
    ax2.view_init(elev=22, azim=-55)
    drawn = {"axis": {}, "point": {}}
    for ax, kind in ((ax1, "axis"), (ax2, "point")):
        _sphere(ax)
        for k, (name, (axes, R)) in enumerate(paths.items()):
            st = PATH_STYLES[name]
            dots = axes if kind == "axis" else R @ pt
            curve = fine[name][0] if kind == "axis" else fine[name][1] @ pt
            ax.plot(*curve.T, color=st["color"], ls=st["ls"], lw=1.2)
            ax.scatter(
                *dots.T,
                color=st["color"],
                marker=st["marker"],
                s=34 - 9 * k,
                depthshade=False,
                label=name,
            )
            drawn[kind][name] = dots
    draw_vector(ax1, a, color="k", label="$a$", lw=1.5)
    draw_vector(ax1, b, color="k", label="$b$", lw=1.5)
    draw_vector(ax2, pt, color="0.5", label="$p$", lw=1.0)
    ax1.set_title(f"the rotation axis ({n} equal steps of t)", fontsize=10)
    ax2.set_title(r"a point p of the object, $R(t)\,p$", fontsize=10)
    ax2.legend(fontsize=8, loc="upper left")
    return (ax1, ax2), drawn


# --- Euler's rotation theorem: the construction on the sphere -----------------------------------


def _unit(x: np.ndarray) -> np.ndarray:
    return x / np.linalg.norm(x)


def _great_arc(p: np.ndarray, q: np.ndarray, n: int = 61) -> np.ndarray:
    """Points of the shorter great arc from unit p to unit q, shape (n, 3)."""
    ang = np.arctan2(np.linalg.norm(np.cross(p, q)), p @ q)
    if ang < 1e-12:
        return np.repeat(p[None], n, axis=0)
    perp = _unit(q - (p @ q) * p)
    s = np.linspace(0.0, ang, n)[:, None]
    return np.cos(s) * p + np.sin(s) * perp


def _circle(normal: np.ndarray, n: int = 181) -> np.ndarray:
    """The great circle across the unit `normal`, shape (n, 3)."""
    e1 = _unit(np.cross(normal, [1.0, 0.0, 0.0] if abs(normal[0]) < 0.9 else [0.0, 1.0, 0.0]))
    e2 = np.cross(normal, e1)
    s = np.linspace(0.0, 2 * np.pi, n)[:, None]
    return np.cos(s) * e1 + np.sin(s) * e2


def euler_sphere_construction(R, green_normal=(0.0, 0.0, 1.0)) -> dict:
    r"""The points of the lecture's proof of Euler's theorem, for a rotation R (not the identity).

    A great circle (green, across ``green_normal``) is rotated to the red one (across
    :math:`R\,n`); they cross at A and Z = −A. B = :math:`R^TA` is the point of the green circle
    that R takes to A, C = :math:`RA` the image of A. The blue great circle through A bisects the
    angle BAC, and O is its point with arc AO = arc BO (the one nearer to A and B).

    Returns
    -------
    dict
        Unit vectors ``A, Z, B, C, O`` and the normals ``n_green, n_red, n_blue`` (3,);
        ``axis, theta`` from :func:`rotlib.matrix_to_axis_angle`; ``delta``, the angle of B from
        the axis line (radians, in [0, π/2]); ``arc_AB``, the great-arc length from B to A, and
        ``angle_at_O``, the spherical angle BOA.

    Examples
    --------
    >>> import numpy as np, rotlib as rl, rotlib.plot as rp
    >>> R = rl.axis_angle_to_matrix([1, 2, 2], 1.5)
    >>> d = rp.euler_sphere_construction(R, green_normal=[1, 0, 0])
    >>> bool(np.allclose(R @ d["O"], d["O"])), round(float(d["angle_at_O"]), 6)
    (True, 1.5)
    """
    M = np.asarray(R, dtype=float)
    if M.shape != (3, 3):
        raise ValueError(f"R must be one 3x3 rotation matrix, got shape {M.shape}")
    n_g = _unit(v.as_vectors(green_normal, "green_normal"))
    n_r = M @ n_g
    cross = np.cross(n_g, n_r)
    if np.linalg.norm(cross) < 1e-9:
        raise ValueError("the green circle is mapped onto itself; choose another green_normal")
    A = _unit(cross)
    B, C = M.T @ A, M @ A
    if np.linalg.norm(B - A) < 1e-9:
        raise ValueError("R fixes A (A is on the axis); choose another green_normal")
    tB, tC = _unit(B - (B @ A) * A), _unit(C - (C @ A) * A)
    d = _unit(tB + tC)  # the bisector of the angle BAC, tangent at A
    # O = cos(f) A + sin(f) d with O.A = O.B: tan f = (1 - A.B) / (d.B)
    f = np.arctan2(1.0 - A @ B, d @ B)
    O = np.cos(f) * A + np.sin(f) * d
    axis, theta = matrix_to_axis_angle(M)
    if O @ axis < 0:  # the angle at O is measured with the right hand about O
        axis, theta = -axis, 2 * np.pi - theta
    tb, ta = _unit(B - (B @ O) * O), _unit(A - (A @ O) * O)
    angle_at_O = float(np.arctan2(np.cross(tb, ta) @ O, tb @ ta)) % (2 * np.pi)
    delta = float(np.arccos(np.clip(abs(B @ axis), 0.0, 1.0)))
    return {
        "A": A,
        "Z": -A,
        "B": B,
        "C": C,
        "O": O,
        "n_green": n_g,
        "n_red": n_r,
        "n_blue": _unit(np.cross(A, d)),
        "axis": np.asarray(axis),
        "theta": float(theta),
        "delta": delta,
        "arc_AB": float(np.arccos(np.clip(A @ B, -1.0, 1.0))),
        "angle_at_O": angle_at_O,
    }


def plot_euler_sphere_construction(
    R, green_normal=(0.0, 0.0, 1.0), elev: float = 30, azim: float = -60
):
    r"""Draw the proof of Euler's theorem on the sphere, and the arc AB against the angle.

    Left, in 3-D: the green great circle, its image (red), their crossing points A and Z, the
    pre-image B of A and the image C of A, the blue circle bisecting the angle BAC, the point O
    on it and the axis line SO (black). B travels to A on the small circle about O (dotted,
    magenta, the spherical angle θ at O), not along the great arc BA (dashed).

    Right: for the rotation angle θ of R, the length of the great arc from a point to its image
    against the point's angle δ from the axis,
    :math:`\cos(\text{arc}) = \cos^2\delta + \sin^2\delta\cos\theta`. It reaches θ only at
    δ = 90°; the dot is B.

    Returns
    -------
    (ax3d, ax2d), data
        The two Axes and the dict of :func:`euler_sphere_construction`, plus ``"curve"``: the
        (δ, arc) arrays of the right panel, in radians.
    """
    d = euler_sphere_construction(R, green_normal)
    fig = plt.figure(figsize=(10.0, 4.5), layout="constrained")
    ax = fig.add_subplot(1, 2, 1, projection="3d")
    set_equal_3d(ax, 1.0)
    ax.set_box_aspect((1, 1, 1), zoom=1.3)
    ax.set_axis_off()
    ax.view_init(elev=elev, azim=azim)
    _sphere(ax)
    for key, color, ls in (
        ("n_green", PALETTE["bluish green"], "-"),
        ("n_red", PALETTE["vermillion"], "-."),
        ("n_blue", PALETTE["blue"], (0, (8, 3))),
    ):
        ax.plot(*_circle(d[key]).T, color=color, lw=1.6, ls=ls)
    O, axis, theta = d["O"], d["axis"], d["theta"]
    ax.plot(*np.stack([-1.25 * O, 1.25 * O]).T, color="k", lw=1.2)
    # B's path to A: the small circle about the axis (the rotation really moves B this way)
    h = (d["B"] @ axis) * axis
    s = np.linspace(0.0, theta, 61)[:, None]
    radial = d["B"] - h
    small = h + np.cos(s) * radial + np.sin(s) * np.cross(axis, radial)
    ax.plot(
        *small.T,
        color=PALETTE["reddish purple"],
        lw=2.2,
        ls=":",
        label=f"B → A about the axis: angle θ = {np.degrees(theta):.0f}° at O",
    )
    ax.plot(
        *_great_arc(d["B"], d["A"]).T,
        color="k",
        lw=1.5,
        ls="--",
        label=f"great arc BA: {np.degrees(d['arc_AB']):.0f}°",
    )
    ax.legend(fontsize=9, loc="lower center", bbox_to_anchor=(0.5, -0.02))
    for name in ("A", "Z", "B", "C", "O"):
        p = d[name]
        ax.scatter(*p, color="k", s=18, depthshade=False)
        ax.text(*(1.1 * p), name, fontsize=12)
    ax.text(0, 0, 0, "S", fontsize=11)
    ax.set_title(
        "great circles: green (solid), its image red (dash-dot),\n"
        "bisector blue (long dashes); axis SO",
        fontsize=10,
    )

    ax2 = fig.add_subplot(1, 2, 2)
    delta = np.linspace(0.0, np.pi / 2, 181)
    arc = np.arccos(np.clip(np.cos(delta) ** 2 + np.sin(delta) ** 2 * np.cos(theta), -1, 1))
    ax2.plot(
        np.degrees(delta),
        np.degrees(arc),
        color="k",
        lw=2,
        label="great arc from a point to its image",
    )
    ax2.axhline(
        np.degrees(min(theta, 2 * np.pi - theta)),
        color=PALETTE["reddish purple"],
        lw=1.5,
        ls=":",
        label=f"rotation angle θ = {np.degrees(min(theta, 2 * np.pi - theta)):.0f}°",
    )
    ax2.plot(np.degrees(d["delta"]), np.degrees(d["arc_AB"]), "o", color="k", ms=7)
    ax2.annotate(
        "arc BA",
        (np.degrees(d["delta"]), np.degrees(d["arc_AB"])),
        xytext=(8, -14),
        textcoords="offset points",
        fontsize=11,
    )
    ax2.set_xlabel("angle δ of the point from the axis (°)", fontsize=10)
    ax2.set_ylabel("length of the great arc (°)", fontsize=10)
    ax2.set_xlim(0, 90)
    ax2.set_ylim(0, None)
    ax2.grid(alpha=0.3)
    ax2.legend(fontsize=9, loc="lower right")
    ax2.set_title("the arc equals θ only at δ = 90°", fontsize=10)
    d["curve"] = (delta, arc)
    return (ax, ax2), d


# --- slerp of two vectors -----------------------------------------------------------------------


def plot_vector_slerp(u, v_, t: float, elev: float = 30, azim: float = -50):
    r"""Draw the slerp of two unit vectors: on the sphere (left) and in their plane (right).

    Left: the unit sphere, the great arc from u to v, and w at angle tθ from u on it. Right, the
    plane of u and v seen flat: the unit circle, u, v, the unit vector
    :math:`w_\perp = (v - \cos\theta\,u)/\sin\theta` across u (dashed), and w drawn two ways:
    :math:`\cos t\theta\,u + \sin t\theta\,w_\perp` and :math:`\alpha u + \beta v` (the
    parallelogram, dotted), with :math:`\alpha = \frac{\sin(1-t)\theta}{\sin\theta}`,
    :math:`\beta = \frac{\sin t\theta}{\sin\theta}`.

    Returns
    -------
    (ax3d, ax2d), data
        ``data`` holds ``u, v, w, w_perp`` (3,), ``alpha``, ``beta``, ``theta`` and ``xy``: the
        2-D coordinates drawn on the right, a dict of (2,) arrays in the basis (u, w_perp).
    """
    uu, vv = _unit(v.as_vectors(u, "u")), _unit(v.as_vectors(v_, "v"))
    if uu.shape != (3,) or vv.shape != (3,):
        raise ValueError("give two vectors (3,)")
    tt = float(t)
    theta = float(np.arctan2(np.linalg.norm(np.cross(uu, vv)), uu @ vv))
    if not 1e-6 < theta < np.pi - 1e-6:
        raise ValueError("u and v must not be parallel")
    w_perp = (vv - np.cos(theta) * uu) / np.sin(theta)
    alpha, beta = np.sin((1 - tt) * theta) / np.sin(theta), np.sin(tt * theta) / np.sin(theta)
    w = np.cos(tt * theta) * uu + np.sin(tt * theta) * w_perp

    fig = plt.figure(figsize=(10.0, 4.5), layout="constrained")
    ax = fig.add_subplot(1, 2, 1, projection="3d")
    set_equal_3d(ax, 1.0)
    ax.set_box_aspect((1, 1, 1), zoom=1.3)
    ax.set_axis_off()
    ax.view_init(elev=elev, azim=azim)
    _sphere(ax)
    normal = np.cross(uu, vv) / np.sin(theta)
    ax.plot(*_circle(normal).T, color="0.6", lw=0.8, ls="--")
    ax.plot(*_great_arc(uu, vv).T, color="0.3", lw=2.5)
    draw_vector(ax, uu, color=PALETTE["vermillion"], label="$u$")
    draw_vector(ax, vv, color=PALETTE["blue"], label="$v$")
    draw_vector(ax, w, color=PALETTE["reddish purple"], label="$w$")
    draw_arc(ax, normal, 0.35 * uu, tt * theta, color=PALETTE["reddish purple"], lw=1.2)
    ax.set_title(
        rf"on the sphere: $w$ at $t\theta$ from $u$, on the great arc (t = {tt:.3g})", fontsize=10
    )

    ax2 = fig.add_subplot(1, 2, 2)
    xy = {
        name: np.array([vec @ uu, vec @ w_perp])
        for name, vec in (
            ("u", uu),
            ("v", vv),
            ("w", w),
            ("w_perp", w_perp),
            ("alpha u", alpha * uu),
            ("beta v", beta * vv),
        )
    }
    s = np.linspace(0, 2 * np.pi, 181)
    ax2.plot(np.cos(s), np.sin(s), color="0.7", lw=0.8)
    s = np.linspace(0, theta, 61)
    ax2.plot(np.cos(s), np.sin(s), color="0.3", lw=2)
    labels = {
        "u": ("$u$", PALETTE["vermillion"], "-"),
        "v": ("$v$", PALETTE["blue"], "-"),
        "w": ("$w$", PALETTE["reddish purple"], "-"),
        "w_perp": (r"$w_\perp$", "0.4", "--"),
    }
    for name, (label, color, ls) in labels.items():
        ax2.annotate(
            "",
            xy=xy[name],
            xytext=(0.0, 0.0),
            arrowprops={"arrowstyle": "-|>", "color": color, "lw": 2, "ls": ls},
        )
        ax2.text(*(1.12 * xy[name]), label, color=color, fontsize=13, ha="center", va="center")
    # the parallelogram alpha u + beta v = w
    for p, q in ((xy["alpha u"], xy["w"]), (xy["beta v"], xy["w"])):
        ax2.plot(*np.stack([p, q]).T, color=PALETTE["reddish purple"], lw=1, ls=":")
    ax2.plot(*xy["alpha u"], "o", color=PALETTE["vermillion"], ms=5)
    ax2.text(
        xy["alpha u"][0],
        -0.12,
        r"$\alpha u$",
        color=PALETTE["vermillion"],
        fontsize=12,
        ha="center",
    )
    ax2.plot(*xy["beta v"], "o", color=PALETTE["blue"], ms=5)
    ax2.text(*(xy["beta v"] + [-0.16, 0.0]), r"$\beta v$", color=PALETTE["blue"], fontsize=12)
    s = np.linspace(0, tt * theta, 31)
    ax2.plot(0.3 * np.cos(s), 0.3 * np.sin(s), color=PALETTE["reddish purple"], lw=1.2)
    ax2.text(
        0.36 * np.cos(tt * theta / 2),
        0.36 * np.sin(tt * theta / 2),
        r"$t\theta$",
        color=PALETTE["reddish purple"],
        fontsize=12,
    )
    ax2.set_aspect("equal")
    lo = min(-0.3, float(xy["v"][0]) - 0.25)
    ax2.set_xlim(lo, 1.35)
    ax2.set_ylim(-0.25, 1.25)
    ax2.axis("off")
    ax2.set_title(
        rf"the plane of $u, v$: $\alpha$ = {alpha:.2f}, $\beta$ = {beta:.2f}", fontsize=10
    )
    return (ax, ax2), {
        "u": uu,
        "v": vv,
        "w": w,
        "w_perp": w_perp,
        "alpha": float(alpha),
        "beta": float(beta),
        "theta": theta,
        "xy": xy,
    }
