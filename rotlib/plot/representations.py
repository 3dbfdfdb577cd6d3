r"""Figures for notebook 09 (which representation to use): the evidence behind the pros and cons.

* :func:`plot_operation_costs`: operation counts (trig calls, square roots, divisions,
  multiplications, additions) of conversions and compositions, as grouped bars;
* :func:`representation_speeds` / :func:`plot_interpolation_by_representation`: angular speed
  along the interpolation of Euler angles, of axis-angle (the lecture's slerp) and of quaternions,
  and the angle each turns in all (the detour against the angle between the two ends);
* :func:`composition_drift` / :func:`plot_composition_drift`: how far products of many small
  rotations drift off SO(3) (matrices) or off the unit sphere (quaternions), with and without
  re-normalising;
* :func:`plot_breaking_points`: where Euler angles, axis-angle and quaternions break.
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np

from ..axis_angle import axis_angle_to_matrix, matrix_to_axis_angle
from ..euler import euler_to_matrix
from ..interpolate import axis_angle_slerp, slerp
from ..matrices import rot_x, rot_z
from ..quaternion import Quaternion
from .core import CURVE_STYLES, PALETTE

__all__ = [
    "REPRESENTATION_COLORS",
    "composition_drift",
    "gram_schmidt",
    "plot_breaking_points",
    "plot_composition_drift",
    "plot_interpolation_by_representation",
    "plot_operation_costs",
    "representation_speeds",
]

REPRESENTATION_COLORS = {
    "Euler angles": PALETTE["orange"],
    "axis-angle": PALETTE["reddish purple"],
    "quaternion": PALETTE["blue"],
    "matrix": "0.45",
}
"""One colour per representation, the same in every figure of notebook 09."""

_KINDS = ("trig", "sqrt", "div", "mul", "add")
_HATCHES = ("", "///", "...", "\\\\", "xx", "++", "--")
"""Hatching of the bars of :func:`plot_operation_costs`, one per kind (not told by colour alone)."""


def _color(name: str) -> str:
    first = name.lower().split()[0] if name.split() else ""
    for key, col in REPRESENTATION_COLORS.items():
        if key.lower().split()[0].startswith(first) and first:
            return col
    return PALETTE["vermillion"]


def plot_operation_costs(costs: dict, kinds=_KINDS, ax=None, title="Operations per rotation"):
    """Grouped horizontal bars: for each task (row) the count of each kind of operation.

    Parameters
    ----------
    costs : dict
        ``{task: {"trig": n, "sqrt": n, "div": n, "mul": n, "add": n}}``; missing kinds count 0.
    kinds : sequence of str
        Which kinds to draw, in this order.
    ax : matplotlib Axes, optional

    Returns
    -------
    ax

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import rotlib.plot as rp
    >>> ax = rp.plot_operation_costs({"q p": {"mul": 16, "add": 12}}, kinds=("mul", "add"))
    >>> [round(p.get_width()) for p in ax.patches]
    [16, 12]
    """
    if not isinstance(costs, dict) or not costs:
        raise TypeError(f"costs must be a non-empty dict {{task: {{kind: count}}}}, got {costs!r}")
    if ax is None:
        _, ax = plt.subplots(figsize=(9.5, min(4.5, 0.4 * len(costs) + 1.2)), layout="constrained")
    tasks = list(costs)
    y = np.arange(len(tasks))
    h = 0.8 / len(kinds)
    colors = {
        "trig": PALETTE["vermillion"],
        "sqrt": PALETTE["orange"],
        "div": PALETTE["bluish green"],
        "mul": PALETTE["blue"],
        "add": PALETTE["sky blue"],
    }
    for n, kind in enumerate(kinds):
        vals = [costs[t].get(kind, 0) for t in tasks]
        fallback = CURVE_STYLES[n % len(CURVE_STYLES)]["color"]
        bars = ax.barh(
            y - 0.4 + (n + 0.5) * h,
            vals,
            height=h,
            label=kind,
            color=colors.get(kind, fallback),
            hatch=_HATCHES[n % len(_HATCHES)],
            edgecolor="0.15",
            lw=0.5,
        )
        for bar, val in zip(bars, vals, strict=True):
            if val:
                ax.text(val, bar.get_y() + h / 2, f" {val}", va="center", fontsize=8)
    ax.set_yticks(y, tasks)
    ax.invert_yaxis()
    ax.set_xlabel("number of operations")
    ax.legend(loc="lower right", fontsize=9)
    ax.grid(axis="x", alpha=0.3)
    ax.set_title(title)
    return ax


def _angular_speed(R: np.ndarray, dt: float) -> np.ndarray:
    step = R[1:] @ np.swapaxes(R[:-1], -1, -2)  # the rotation from sample k to sample k + 1
    return matrix_to_axis_angle(step)[1] / dt


def representation_speeds(angles0, angles1, seq: str = "ZXZ", n: int = 201):
    r"""Angular speed along three interpolations between the same two rotations.

    The rotations are given as Euler angles ``angles0``, ``angles1`` in the sequence ``seq``:

    * *Euler angles*: :math:`(1-t)(\alpha_0, \beta_0, \gamma_0) + t(\alpha_1, \beta_1, \gamma_1)`;
    * *axis-angle*: the lecture's slerp of the axes with the angle blended linearly
      (:func:`rotlib.axis_angle_slerp`, notebook 04);
    * *quaternion*: :func:`rotlib.slerp` (notebook 07).

    The speed between samples k and k + 1 is the angle of :math:`R_{k+1}R_k^T` divided by Δt.

    Returns
    -------
    t_mid, speeds
        The midpoints of the n - 1 steps of t, and ``{"Euler angles": ..., "axis-angle": ...,
        "quaternion": ...}`` in rad per unit t.

    Examples
    --------
    >>> import numpy as np, rotlib.plot as rp
    >>> t, w = rp.representation_speeds([0, 0.5, 0], [1.0, 0.5, 0.0], "ZXZ", n=11)
    >>> bool(np.allclose(w["quaternion"], 1.0))
    True
    """
    if not isinstance(n, (int, np.integer)) or n < 3:
        raise ValueError(f"n must be an integer >= 3, got {n!r}")
    e0, e1 = np.asarray(angles0, dtype=float), np.asarray(angles1, dtype=float)
    t = np.linspace(0.0, 1.0, n)
    dt = t[1] - t[0]
    q0, q1 = Quaternion.from_euler(e0, seq), Quaternion.from_euler(e1, seq)
    # the axis-angle pairs with θ in [0, π], as rl.matrix_to_axis_angle reads them off the matrices
    (a0, th0), (a1, th1) = (matrix_to_axis_angle(euler_to_matrix(e, seq)) for e in (e0, e1))
    paths = {
        "Euler angles": euler_to_matrix((1 - t)[:, None] * e0 + t[:, None] * e1, seq),
        "axis-angle": axis_angle_to_matrix(*axis_angle_slerp(a0, th0, a1, th1, t)),
        "quaternion": slerp(q0, q1, t).to_matrix(),
    }
    speeds = {name: _angular_speed(R, dt) for name, R in paths.items()}
    return 0.5 * (t[1:] + t[:-1]), speeds


_LINESTYLES = {"Euler angles": ":", "axis-angle": "-.", "quaternion": "-"}
_SCHEMES = {
    "Euler angles": "Euler angles, linear",
    "axis-angle": "axis-angle, the lecture's slerp",
    "quaternion": "quaternion slerp",
}


def plot_interpolation_by_representation(angles0, angles1, seq: str = "ZXZ", n: int = 201, ax=None):
    """Plot the angle turned so far along each interpolation of :func:`representation_speeds`.

    One curve per representation (the running sum of its steps' angles, from 0 at t = 0), and a
    dashed line at the angle of the rotation from the first end to the second: a curve that ends
    above the line took a detour.

    Returns
    -------
    ax, (t_mid, speeds)
        As :func:`representation_speeds` returns them.
    """
    t_mid, speeds = representation_speeds(angles0, angles1, seq, n)
    if ax is None:
        _, ax = plt.subplots(figsize=(7.5, 3.4), layout="constrained")
    t = np.linspace(0.0, 1.0, n)
    dt = t[1] - t[0]
    for name, w in speeds.items():
        turned = np.concatenate([[0.0], np.cumsum(w) * dt])
        ax.plot(
            t,
            turned,
            _LINESTYLES.get(name, "-"),
            lw=2.5,
            color=_color(name),
            label=_SCHEMES.get(name, name),
        )
    q0 = Quaternion.from_euler(np.asarray(angles0, dtype=float), seq)
    direct = float(Quaternion.from_euler(np.asarray(angles1, dtype=float), seq).angle_to(q0))
    ax.axhline(direct, ls="--", color="k", lw=1, label=f"angle between the ends, {direct:.2f} rad")
    ax.set_xlabel("t")
    ax.set_ylabel("angle turned so far (rad)")
    ax.set_ylim(0.0, None)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=10, loc="upper left")
    ax.set_title("Angle turned between the same two rotations")
    return ax, (t_mid, speeds)


def gram_schmidt(R: np.ndarray) -> np.ndarray:
    r"""The nearest-by-construction rotation: Gram-Schmidt on the columns of (..., 3, 3) matrices.

    :math:`c_0 = r_0/|r_0|`, :math:`c_1 \propto r_1 - (c_0\cdot r_1)c_0`,
    :math:`c_2 = c_0\times c_1`.

    Examples
    --------
    >>> import numpy as np, rotlib.plot as rp
    >>> R = np.array([[1.0, 0.1, 0], [0, 1, 0], [0, 0, 1]])
    >>> M = rp.gram_schmidt(R)
    >>> bool(np.allclose(M.T @ M, np.eye(3))), bool(np.isclose(np.linalg.det(M), 1))
    (True, True)
    """
    R = np.asarray(R, dtype=float)
    r0, r1 = R[..., :, 0], R[..., :, 1]
    c0 = r0 / np.sqrt(np.sum(r0 * r0, axis=-1, keepdims=True))
    c1 = r1 - np.sum(c0 * r1, axis=-1, keepdims=True) * c0
    c1 /= np.sqrt(np.sum(c1 * c1, axis=-1, keepdims=True))
    # c2 = c0 x c1, written out (np.cross is slow on small batches)
    c2 = c0[..., [1, 2, 0]] * c1[..., [2, 0, 1]] - c0[..., [2, 0, 1]] * c1[..., [1, 2, 0]]
    return np.stack([c0, c1, c2], axis=-1)


def _orthogonality_error(R: np.ndarray) -> float:
    return float(np.abs(np.swapaxes(R, -1, -2) @ R - np.eye(3)).max())


def composition_drift(n_steps: int = 10**4, chains: int = 16, rng=0, checkpoints: int = 13):
    r"""Compose ``n_steps`` small rotations, as matrices and as quaternions, and track the drift.

    Each of ``chains`` chains repeats its own small step (axis random, angle in [0.005, 0.02]):
    :math:`R \leftarrow \Delta R\,R` and :math:`q \leftarrow \Delta q\,q`, once as they are and once
    re-normalised after every step (Gram-Schmidt for R, :math:`q/|q|` for q).

    Returns
    -------
    dict
        ``steps`` (the checkpoints, log-spaced), ``matrix`` (largest :math:`|R^TR - I|` entry),
        ``quaternion`` (largest :math:`\big||q| - 1\big|`), ``matrix renormalised``,
        ``quaternion renormalised`` at the checkpoints, and ``angle`` (largest angle between the
        matrix and the quaternion chain at the end, radians).

    Examples
    --------
    >>> import rotlib.plot as rp
    >>> d = rp.composition_drift(n_steps=100, chains=2, checkpoints=3)
    >>> d["steps"].tolist(), bool(d["matrix"][-1] < 1e-12)
    ([1, 10, 100], True)
    """
    if not isinstance(n_steps, (int, np.integer)) or n_steps < 1:
        raise ValueError(f"n_steps must be a positive integer, got {n_steps!r}")
    gen = np.random.default_rng(rng)
    axes = gen.standard_normal((chains, 3))
    dq = Quaternion.from_axis_angle(axes, gen.uniform(0.005, 0.02, chains))
    dR = dq.to_matrix()
    steps = np.unique(np.round(np.logspace(0, np.log10(n_steps), checkpoints)).astype(int))
    # both chains in one batch: rows [:chains] as they are, rows [chains:] repaired each step
    dq2 = Quaternion.from_array(np.concatenate([dq.array, dq.array]))
    dR2 = np.concatenate([dR, dR])
    R = np.broadcast_to(np.eye(3), (2 * chains, 3, 3)).copy()
    q = Quaternion.identity(2 * chains)
    names = ("matrix", "quaternion", "matrix renormalised", "quaternion renormalised")
    out = {k: [] for k in names}
    for k in range(1, int(steps[-1]) + 1):
        R, a = dR2 @ R, (dq2 * q).array.copy()
        R[chains:] = gram_schmidt(R[chains:])
        a[chains:] /= np.sqrt(np.sum(a[chains:] ** 2, axis=-1, keepdims=True))  # q / |q|
        q = Quaternion.from_array(a)
        if k in steps:
            err_q = np.abs(np.sqrt(np.sum(a**2, axis=-1)) - 1)
            out["matrix"].append(_orthogonality_error(R[:chains]))
            out["quaternion"].append(float(err_q[:chains].max()))
            out["matrix renormalised"].append(_orthogonality_error(R[chains:]))
            out["quaternion renormalised"].append(float(err_q[chains:].max()))
    res = {k: np.array(v) for k, v in out.items()}
    res["steps"] = steps
    raw_R, raw_q = gram_schmidt(R[:chains]), q[:chains].normalized()
    res["angle"] = float(np.max(Quaternion.from_matrix(raw_R).angle_to(raw_q)))
    return res


def plot_composition_drift(drift: dict, ax=None):
    """Log-log plot of :func:`composition_drift`'s errors over the number of compositions.

    Returns
    -------
    ax
    """
    if ax is None:
        _, ax = plt.subplots(figsize=(7.5, 3.6), layout="constrained")
    steps = drift["steps"]
    styles = {
        "matrix": ("matrix: max |RᵀR − I|", "-", "o"),
        "quaternion": ("quaternion: max ||q| − 1|", "--", "s"),
        "matrix renormalised": ("matrix, Gram-Schmidt each step", ":", "o"),
        "quaternion renormalised": ("quaternion, q/|q| each step", "-.", "s"),
    }
    for key, (label, ls, marker) in styles.items():
        vals = np.maximum(drift[key], 1e-17)  # an exact 0 would vanish from a log plot
        ax.loglog(steps, vals, ls=ls, marker=marker, ms=3, lw=2, color=_color(key), label=label)
    ax.set_xlabel("number of composed rotations")
    ax.set_ylabel("distance from a rotation")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=9)
    ax.set_title("Drift under repeated composition (float64)")
    return ax


def plot_breaking_points(n: int = 361):
    r"""Three panels: where Euler angles, axis-angle and quaternions break.

    * Euler ZXZ: :math:`|\det J|` of the three rotation axes :math:`(z, R_z(\alpha)x,
      R_z(\alpha)R_x(\beta)z)` over β: zero at β = 0 and π (gimbal lock);
    * axis-angle: what ``rl.matrix_to_axis_angle`` returns for :math:`R(\theta, a)`, θ from 0
      to 2π: the angle folds back at π and the axis flips to −a (and at θ = 0 any axis is right);
    * quaternion: the angle from the start along slerp to q1 and along the long way to −q1
      (``shortest=False``): both end at the same rotation.

    Returns
    -------
    fig, axes, data
        ``data`` holds the curves drawn (``beta``, ``det``, ``theta``, ``angle``, ``axis_dot``,
        ``t``, ``short``, ``long``).
    """
    fig, axes = plt.subplots(1, 3, figsize=(10.0, 3.4), layout="constrained")
    beta = np.linspace(0.0, np.pi, n)
    ez, ex = np.array([0.0, 0.0, 1.0]), np.array([1.0, 0.0, 0.0])
    alpha = 0.7
    cols = [
        np.broadcast_to(ez, (n, 3)),
        np.broadcast_to(rot_z(alpha) @ ex, (n, 3)),
        rot_z(alpha) @ rot_x(beta) @ ez,
    ]
    det = np.abs(np.linalg.det(np.stack(cols, axis=-1)))
    axes[0].plot(beta, det, color=_color("Euler"), lw=2)
    axes[0].set_xlabel("β (rad)")
    axes[0].set_ylabel("|det J|")
    axes[0].set_title("Euler ZXZ: axes lose rank", fontsize=10)

    a = np.array([1.0, 2.0, 2.0]) / 3.0
    theta = np.linspace(0.0, 2 * np.pi, n)
    axis, angle = matrix_to_axis_angle(axis_angle_to_matrix(a, theta))
    axis_dot = axis @ a
    axes[1].plot(theta, angle, color=_color("axis"), lw=2, label="angle returned")
    axes[1].plot(theta, axis_dot, color="k", lw=1.5, ls="--", label="axis · a")
    axes[1].set_xlabel("θ (rad)")
    axes[1].set_ylabel("angle returned (rad), axis · a")
    axes[1].set_title("axis-angle: flips at π", fontsize=10)
    axes[1].legend(fontsize=8, loc="lower left")

    q0 = Quaternion.from_axis_angle([0.0, 0.0, 1.0], 0.0)
    q1 = Quaternion.from_axis_angle([1.0, 1.0, 0.0], 2.0)
    t = np.linspace(0.0, 1.0, n)
    short = slerp(q0, q1, t).angle_to(q0)
    long = slerp(q0, -q1, t, shortest=False).angle_to(q0)
    axes[2].plot(t, short, color=_color("quaternion"), lw=2, label="slerp to q1")
    axes[2].plot(t, long, color=_color("quaternion"), lw=2, ls=":", label="to −q1, no flip")
    axes[2].set_xlabel("t")
    axes[2].set_ylabel("angle from start (rad)")
    axes[2].set_title("quaternion: q and −q", fontsize=10)
    axes[2].legend(fontsize=8, loc="upper left")
    for ax in axes:
        ax.grid(alpha=0.3)
    data = {
        "beta": beta,
        "det": det,
        "theta": theta,
        "angle": angle,
        "axis_dot": axis_dot,
        "t": t,
        "short": short,
        "long": long,
    }
    return fig, axes, data
