r"""Figures for notebook 06 (rotation by quaternions).

* :func:`plot_half_angle`: the quaternion's angle α on its circle, and the vector it turns by 2α;
* :func:`plot_double_cover`: a turn of 720° about z: the rotation comes back after 360°, the
  quaternion :math:`(\cos\alpha, \sin\alpha\,z)` only after 720° (at 360° it is :math:`-1`);
* :func:`quaternion_from_trace` and :func:`plot_quaternion_from_matrix_error`: the naive
  trace formula :math:`s = \frac12\sqrt{1 + \operatorname{tr}R}`,
  :math:`u = (R - R^T)^\vee / (4s)` and how it loses accuracy near 180°, against
  :meth:`rotlib.Quaternion.from_matrix` (Markley's branch: the row of the 4x4 matrix
  :math:`K = 4qq^T` with the largest diagonal entry).
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from .. import _validate as v
from ..axis_angle import axis_angle_to_matrix
from ..quaternion import Quaternion
from .core import PALETTE, draw_arc, draw_vector, set_equal_3d

__all__ = [
    "half_angle_turn",
    "plot_double_cover",
    "plot_half_angle",
    "plot_quaternion_from_matrix_error",
    "quaternion_from_trace",
]


def _one_vector(x, name: str) -> np.ndarray:
    a = v.as_vectors(x, name)
    if a.shape != (3,):
        raise ValueError(f"{name} must be one 3-vector, got shape {a.shape}")
    return a


def _angle_about(axis: np.ndarray, p: np.ndarray, r: np.ndarray) -> float:
    """The angle (right-hand rule about `axis`, in [0, 2π)) from p to r, both seen across it."""
    p_perp = p - (p @ axis) * axis
    r_perp = r - (r @ axis) * axis
    ang = np.arctan2(np.cross(p_perp, r_perp) @ axis, p_perp @ r_perp)
    return float(ang % (2 * np.pi))


def half_angle_turn(vec, axis, alpha) -> dict:
    r"""The data of :func:`plot_half_angle`: q, the image of `vec` and the angle it turned.

    Parameters
    ----------
    vec, axis : array_like, shape (3,)
        The vector v and the axis a (normalised here).
    alpha : float
        The quaternion's angle α in radians: :math:`q = (\cos\alpha, \sin\alpha\,a)`.

    Returns
    -------
    dict
        ``"a"`` the unit axis, ``"q"`` the Quaternion, ``"v"``, ``"v_rot"`` the vector part of
        :math:`q\,(0, v)\,q^*` (Hamilton products), and ``"turn"``: the angle from v to v_rot
        about a, measured in the plane across a (in [0, 2π)).

    Examples
    --------
    >>> import numpy as np
    >>> from rotlib.plot import half_angle_turn
    >>> d = half_angle_turn([1, 0, 0], [0, 0, 1], np.pi / 6)
    >>> round(float(np.degrees(d["turn"])), 9)
    60.0
    """
    vv = _one_vector(vec, "vec")
    a = _one_vector(axis, "axis")
    n = float(np.linalg.norm(a))
    if n == 0:
        raise ValueError("axis must not be the zero vector")
    a = a / n
    al = float(alpha)
    q = Quaternion(np.cos(al), *(np.sin(al) * a))
    v_rot = (q * Quaternion(0.0, *vv) * q.conj()).u
    return {"a": a, "q": q, "v": vv, "v_rot": v_rot, "turn": _angle_about(a, vv, v_rot)}


def plot_half_angle(vec, axis, alpha, elev: float = 20, azim: float = -60):
    r"""Left: :math:`q = (\cos\alpha, \sin\alpha\,a)` on its circle; right: v turned by 2α.

    The left panel is the plane of :math:`(s, |u|)` with the unit circle on which every
    :math:`(\cos\alpha, \sin\alpha)` lies; the right panel shows the axis a, v, the image
    :math:`R_q(p)` and the arc swept about a, which is 2α long.

    Returns
    -------
    (ax2d, ax3d), data
        ``data`` as from :func:`half_angle_turn`.

    Examples
    --------
    >>> import numpy as np, matplotlib.pyplot as plt
    >>> from rotlib.plot import plot_half_angle
    >>> (ax2d, ax3d), d = plot_half_angle([1, 0, 0.3], [0, 0, 1], np.radians(50))
    >>> plt.close("all")
    """
    d = half_angle_turn(vec, axis, alpha)
    al = float(alpha)
    fig = plt.figure(figsize=(9.0, 4.2), layout="constrained")
    ax2 = fig.add_subplot(1, 2, 1)
    t = np.linspace(0, np.pi, 181)
    ax2.plot(np.cos(t), np.sin(t), color="0.6", lw=1)
    ax2.plot([-1.1, 1.1], [0, 0], color="0.8", lw=0.8)
    ax2.annotate(
        "",
        xy=(np.cos(al), np.sin(al)),
        xytext=(0, 0),
        arrowprops={"arrowstyle": "->", "color": PALETTE["reddish purple"], "lw": 2},
    )
    ta = np.linspace(0, al, 40)
    ax2.plot(0.3 * np.cos(ta), 0.3 * np.sin(ta), color=PALETTE["reddish purple"], lw=1.5)
    ax2.text(
        0.36 * np.cos(al / 2),
        0.36 * np.sin(al / 2),
        "α",
        color=PALETTE["reddish purple"],
        fontsize=13,
    )
    ax2.text(
        np.cos(al) + 0.04,
        np.sin(al) + 0.04,
        r"$q = (\cos\alpha, \sin\alpha\, a)$",
        color=PALETTE["reddish purple"],
        fontsize=11,
    )
    ax2.set_xlabel("s  (scalar part)")
    ax2.set_ylabel("|u|  (length of the vector part)")
    ax2.set_xlim(-1.15, 1.15)
    ax2.set_ylim(-0.1, 1.25)
    ax2.set_aspect("equal")
    ax2.set_title(f"the quaternion: α = {np.degrees(al):.0f}°", fontsize=11)
    ax3 = fig.add_subplot(1, 2, 2, projection="3d")
    set_equal_3d(ax3, 1.0)
    ax3.view_init(elev=elev, azim=azim)
    a, vv, vr = d["a"], d["v"], d["v_rot"]
    draw_vector(ax3, 1.1 * a, color="k", label="$a$")
    draw_vector(ax3, vv, color=PALETTE["orange"])
    ax3.text(*(1.1 * vv - 0.2 * a), "$v$", color=PALETTE["orange"], fontsize=12)
    draw_vector(ax3, vr, color=PALETTE["reddish purple"], label="$R_q(p)$")
    centre = (vv @ a) * a
    draw_arc(
        ax3, a, vv - centre, 2 * np.pi, center=centre, color="0.5", lw=0.8, ls=":", arrow=False
    )
    draw_arc(ax3, a, vv - centre, d["turn"], center=centre, color=PALETTE["reddish purple"], lw=1.5)
    for lab in ("x", "y", "z"):
        getattr(ax3, f"set_{lab}ticklabels")([])
    ax3.set_title(f"the vector turns by 2α = {np.degrees(d['turn']):.0f}°", fontsize=11)
    return (ax2, ax3), d


def plot_double_cover(n: int = 721):
    r"""A turn about z by θ = 2α from 0 to 720°: the rotation repeats, the quaternion does not.

    Left: against θ, the components :math:`s = \cos\alpha` and :math:`u_z = \sin\alpha` of
    :math:`q = (\cos\alpha, \sin\alpha\,z)` and the x coordinate of the rotated x axis,
    :math:`\cos\theta`. Right: the path of q on the great circle of :math:`S^3` in the plane of
    :math:`(s, u_z)`: once round for 720°, at 360° it is :math:`-1`, the same rotation as 1.

    Returns
    -------
    (ax_left, ax_right), data
        ``data`` has ``"theta"`` (n angles, radians), ``"q"`` (n, 4) quaternions and
        ``"x_rot"`` (n, 3), the images of the x axis (vector parts of :math:`q\,(0, x)\,q^*`).

    Examples
    --------
    >>> import matplotlib.pyplot as plt
    >>> from rotlib.plot import plot_double_cover
    >>> axes, d = plot_double_cover(n=9)
    >>> d["q"][4].round(12).tolist()  # theta = 360 degrees: q = -1
    [-1.0, 0.0, 0.0, 0.0]
    >>> plt.close("all")
    """
    if not isinstance(n, (int, np.integer)) or n < 3:
        raise ValueError(f"n must be an integer >= 3, got {n!r}")
    theta = np.linspace(0.0, 4 * np.pi, n)
    q = Quaternion.from_axis_angle([0.0, 0.0, 1.0], theta)
    x_rot = (q * Quaternion(0.0, 1.0, 0.0, 0.0) * q.conj()).u
    deg = np.degrees(theta)
    fig, (ax1, ax2) = plt.subplots(
        1, 2, figsize=(10.0, 4.0), layout="constrained", gridspec_kw={"width_ratios": [1.6, 1]}
    )
    ax1.plot(deg, q.s, color=PALETTE["reddish purple"], lw=2.5, label=r"$s = \cos\alpha$ (of q)")
    ax1.plot(
        deg, q.u[:, 2], color=PALETTE["blue"], lw=2, ls="--", label=r"$u_z = \sin\alpha$ (of q)"
    )
    ax1.plot(
        deg,
        x_rot[:, 0],
        color=PALETTE["vermillion"],
        lw=1.5,
        ls=":",
        label=r"$\cos\theta$ = x coordinate of $R_q(x)$",
    )
    for mark in (360, 720):
        ax1.axvline(mark, color="0.5", lw=0.8)
    ax1.set_xticks(np.arange(0, 721, 90))
    ax1.set_xlabel("rotation angle θ = 2α (degrees)")
    ax1.set_ylim(-1.15, 1.6)
    ax1.grid(alpha=0.3)
    ax1.legend(fontsize=9, loc="upper right", ncol=2)
    ax1.set_title("the rotation repeats after 360°, the quaternion after 720°", fontsize=11)
    sc = ax2.scatter(q.s, q.u[:, 2], c=deg, cmap="viridis", s=6)
    for d_mark, txt, off in (
        (0, "0°, 720°:\nq = 1", (-0.62, -0.3)),
        (360, "360°:\nq = −1", (0.1, 0.06)),
        (180, "180°", (-0.16, -0.2)),
        (540, "540°", (-0.16, 0.1)),
    ):
        k = int(np.argmin(np.abs(deg - d_mark)))
        ax2.plot(q.s[k], q.u[k, 2], "o", color="k", ms=5)
        ax2.text(q.s[k] + off[0], q.u[k, 2] + off[1], txt, fontsize=9)
    fig.colorbar(sc, ax=ax2, label="θ (degrees)", shrink=0.8)
    ax2.set_xlabel("s")
    ax2.set_ylabel("$u_z$")
    ax2.set_xlim(-1.4, 1.4)
    ax2.set_ylim(-1.4, 1.4)
    ax2.set_aspect("equal")
    ax2.set_title("q on a great circle of $S^3$", fontsize=11)
    return (ax1, ax2), {"theta": theta, "q": q.array, "x_rot": x_rot}


def quaternion_from_trace(R) -> np.ndarray:
    r"""The naive conversion: :math:`s = \frac12\sqrt{1 + \operatorname{tr}R}`,
    :math:`u = (R_{21} - R_{12},\ R_{02} - R_{20},\ R_{10} - R_{01}) / (4s)` (entries counted
    from 0).

    Exact for exact input when :math:`s > 0`; it divides by s, so near 180° (s → 0) every
    rounding error of R is blown up by 1/s, and at 180° it returns NaN. Kept to show why
    :meth:`rotlib.Quaternion.from_matrix` uses the branch method instead.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)

    Returns
    -------
    ndarray, shape (..., 4)
        ``(s, x, y, z)``; NaN where :math:`1 + \operatorname{tr}R \le 0`.

    Examples
    --------
    >>> import numpy as np, rotlib as rl
    >>> from rotlib.plot import quaternion_from_trace
    >>> quaternion_from_trace(rl.rot_z(np.pi / 2)).round(12).tolist()
    [0.707106781187, 0.0, 0.0, 0.707106781187]
    """
    M = v.as_matrices(R, "R")
    one_plus_trace = 1.0 + np.trace(M, axis1=-2, axis2=-1)
    with np.errstate(invalid="ignore", divide="ignore"):
        s = 0.5 * np.sqrt(np.where(one_plus_trace > 0, one_plus_trace, np.nan))
        vee = np.stack(
            [M[..., 2, 1] - M[..., 1, 2], M[..., 0, 2] - M[..., 2, 0], M[..., 1, 0] - M[..., 0, 1]],
            axis=-1,
        )
        u = vee / (4.0 * s[..., None])
    return np.concatenate([s[..., None], u], axis=-1)


def _error_up_to_sign(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.minimum(np.abs(a - b).max(axis=-1), np.abs(a + b).max(axis=-1))


def plot_quaternion_from_matrix_error(ax=None, n: int = 61, axis=(1.0, 2.0, 2.0)):
    r"""Error of the trace formula and of ``Quaternion.from_matrix`` at θ = π − δ (log-log).

    For δ from 1e-12 to 1, the matrix :math:`R(\pi - \delta, a)` is built by Rodrigues' formula
    (:func:`rotlib.axis_angle_to_matrix`), converted back both ways, and compared (up to sign)
    with the exact :math:`(\cos\frac\theta2, \sin\frac\theta2\,a)`.

    Returns
    -------
    ax, errors
        ``errors`` has ``"delta"`` and, per method (``"trace formula"``,
        ``"rl.Quaternion.from_matrix"``), the largest component error for each δ.

    Examples
    --------
    >>> import numpy as np, matplotlib.pyplot as plt
    >>> from rotlib.plot import plot_quaternion_from_matrix_error
    >>> ax, err = plot_quaternion_from_matrix_error(n=5)  # delta = 1e-12, 1e-9, 1e-6, 1e-3, 1
    >>> bool(np.isnan(err["trace formula"][0]))
    True
    >>> bool(err["trace formula"][2] > 1e-6 > err["rl.Quaternion.from_matrix"][2])
    True
    >>> plt.close("all")
    """
    if not isinstance(n, (int, np.integer)) or n < 2:
        raise ValueError(f"n must be an integer >= 2, got {n!r}")
    if ax is None:
        _, ax = plt.subplots(figsize=(7.5, 4.0), layout="constrained")
    a = _one_vector(axis, "axis")
    a = a / np.linalg.norm(a)
    delta = np.logspace(-12, 0, n)
    theta = np.pi - delta
    R = axis_angle_to_matrix(a, theta)
    exact = Quaternion.from_axis_angle(a, theta).array
    errors = {
        "delta": delta,
        "trace formula": _error_up_to_sign(quaternion_from_trace(R), exact),
        "rl.Quaternion.from_matrix": _error_up_to_sign(Quaternion.from_matrix(R).array, exact),
    }
    floor = 1e-18  # an exact zero cannot be drawn on a log axis
    ax.loglog(
        delta,
        np.maximum(errors["trace formula"], floor),
        color=PALETTE["vermillion"],
        lw=2,
        label=r"trace formula  $s = \frac{1}{2}\sqrt{1 + \mathrm{tr}\,R}$, $u = (R - R^T)^\vee/4s$",
    )
    ax.loglog(
        delta,
        np.maximum(errors["rl.Quaternion.from_matrix"], floor),
        color=PALETTE["blue"],
        lw=2,
        ls="--",
        label="rl.Quaternion.from_matrix (largest-component branch)",
    )
    eps = np.finfo(float).eps
    ax.loglog(delta, eps / delta**2, color="0.5", lw=1, ls=":", label="ε / δ²")
    nan = np.isnan(errors["trace formula"])
    if nan.any():
        ax.axvspan(delta[0], delta[nan][-1], color=PALETTE["vermillion"], alpha=0.12, lw=0)
        ax.text(
            delta[0] * 2,
            1e-3,
            "trace formula:\nNaN here\n(1 + tr R ≤ 0\nafter rounding)",
            color=PALETTE["vermillion"],
            fontsize=9,
        )
    ax.set_xlabel("δ = π − θ  (rad): distance of the rotation angle from 180°")
    ax.set_ylabel("largest component error")
    ax.set_ylim(floor / 2, 1.0)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=9, loc="center right")
    ax.set_title("Matrix to quaternion near 180°", fontsize=11)
    return ax, errors
