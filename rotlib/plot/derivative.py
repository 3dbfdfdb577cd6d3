r"""Figures for notebook 08 (the quaternion derivative).

* :func:`spinning_frame_data` / :func:`plot_spinning_frame`: the frame of the lecture's example, a
  frame spinning at a constant angular velocity ω: its axes at a few times, the circles their
  tips run on about :math:`\hat\omega`, and the tip velocities :math:`\omega\times e`;
* :func:`derivative_integration_errors` / :func:`plot_integration_errors`: the error of the
  integrators of :math:`\dot q = \frac12\omega q` against the step size, on a log-log plot;
* :func:`plot_norm_drift`: :math:`|q|` along an integration, for several integrators.
"""

from __future__ import annotations

from collections.abc import Callable

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.ticker import NullFormatter

from .. import _validate as v
from ..calculus import integrate_angular_velocity
from ..quaternion import Quaternion
from .core import AXIS_COLORS, CURVE_STYLES, PALETTE, draw_frame, draw_vector, new_axes

__all__ = [
    "INTEGRATOR_STYLES",
    "derivative_integration_errors",
    "plot_integration_errors",
    "plot_norm_drift",
    "plot_spinning_frame",
    "spinning_frame_data",
]

INTEGRATOR_STYLES = {
    "Euler": {"color": PALETTE["vermillion"], "ls": "-", "marker": "o"},
    "Euler, renormalised": {"color": PALETTE["orange"], "ls": "--", "marker": "s"},
    "RK4": {"color": PALETTE["blue"], "ls": "-.", "marker": "^"},
    "exp": {"color": PALETTE["reddish purple"], "ls": ":", "marker": "D"},
}
"""Colour, line style and marker of the integrators in the figures (other names get those of
:data:`rotlib.plot.CURVE_STYLES`, in order)."""


def _integrator_style(label: str, n: int) -> dict:
    return INTEGRATOR_STYLES.get(label, CURVE_STYLES[n % len(CURVE_STYLES)])


def spinning_frame_data(q0, omega, t_now: float, n: int = 90) -> dict:
    r"""The curves of :func:`plot_spinning_frame`, computed from the exact solution.

    :math:`q(t) = (\cos\frac{|\omega|t}2, \sin\frac{|\omega|t}2\,\hat\omega)\,q_0` (ω in world
    coordinates). Returns a dict of arrays: ``times`` (n,), ``frames`` (n, 3, 3) (columns: the
    body axes in the world), ``velocities`` (3, 3) (row k: :math:`\omega\times e_k` at
    ``t_now``), ``omega`` (3,).

    Examples
    --------
    >>> import numpy as np, rotlib as rl, rotlib.plot as rp
    >>> d = rp.spinning_frame_data(rl.Quaternion.identity(), [0, 0, 1.0], np.pi / 2)
    >>> np.round(d["frames"][-1][:, 0], 12) + 0.0  # x has turned to y
    array([0., 1., 0.])
    """
    if not isinstance(q0, Quaternion) or q0.shape != ():
        raise TypeError("q0 must be one rotlib.Quaternion")
    w = v.as_vectors(omega, "omega")
    if w.shape != (3,) or not np.linalg.norm(w) > 0:
        raise ValueError("omega must be one non-zero 3-vector")
    times = np.linspace(0.0, float(t_now), n)
    rate = float(np.linalg.norm(w))
    steps = Quaternion.from_axis_angle(np.broadcast_to(w / rate, (n, 3)), rate * times)
    frames = (steps * q0).to_matrix()
    vel = np.cross(w, frames[-1].T)  # row k: omega x (axis k at t_now)
    return {"times": times, "frames": frames, "velocities": vel, "omega": w}


def plot_spinning_frame(q0, omega, t_now: float, n_ghosts: int = 3, elev=20, azim=-35):
    r"""The frame of the slide's example: spinning at constant ω (world coordinates), one panel.

    The world frame thin and grey, the body frame at ``t = 0`` and a few later times faint, at
    ``t_now`` bold; dotted, the circles its axis tips have run on about :math:`\hat\omega`; black,
    ω; at each tip, thin, its velocity :math:`\omega\times e_k` (the derivative of the axis).

    Returns
    -------
    ax, data
        The 3-D Axes and the dict of :func:`spinning_frame_data`.

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import numpy as np, rotlib as rl, rotlib.plot as rp
    >>> ax, d = rp.plot_spinning_frame(rl.Quaternion.identity(), [0, 0.5, 1.0], 1.0)
    >>> d["frames"].shape
    (90, 3, 3)
    """
    d = spinning_frame_data(q0, omega, t_now)
    _, ax = new_axes(1, lim=1.25, size=4.4, elev=elev, azim=azim)
    draw_frame(ax, None, labels=None, colors=("0.6",) * 3, lw=1.0, alpha=0.8)
    n = len(d["times"])
    for g in np.linspace(0, n - 1, n_ghosts + 1, dtype=int)[:-1]:
        draw_frame(ax, d["frames"][g], labels=None, lw=1.2, alpha=0.25)
    R = d["frames"][-1]
    draw_frame(ax, R, labels=("$x(t)$", "$y(t)$", "$z(t)$"))
    for k in range(3):
        tips = d["frames"][:, :, k]
        ax.plot(*tips.T, ":", color=AXIS_COLORS[k], lw=1.2)
        draw_vector(ax, 0.35 * d["velocities"][k], origin=R[:, k], color=AXIS_COLORS[k], lw=1.0)
    w_hat = d["omega"] / np.linalg.norm(d["omega"])
    draw_vector(ax, 1.15 * w_hat, color="k", label=r"$\hat\omega$", lw=2.0)
    ax.set_title(
        rf"spinning at $|\omega|$ = {np.linalg.norm(d['omega']):.2f} rad/s, "
        rf"$t$ = 0 … {float(t_now):.2f} s",
        fontsize=10,
    )
    return ax, d


def derivative_integration_errors(
    q0,
    omega: Callable[[float], object],
    exact: Callable[[np.ndarray], Quaternion],
    t_end: float,
    n_steps,
    methods: dict,
) -> dict:
    r"""The largest error of each integrator over ``[0, t_end]``, for each number of steps.

    Parameters
    ----------
    q0 : Quaternion
    omega : callable ``omega(t) -> (3,)``, world coordinates
    exact : callable ``exact(times) -> Quaternion (T,)``, the exact solution
    t_end : float
    n_steps : sequence of int
        Numbers of equal steps; the step sizes are ``t_end / n``.
    methods : dict
        ``{label: (method, normalize)}`` for :func:`rotlib.integrate_angular_velocity`.

    Returns
    -------
    dict
        ``{"h": array of step sizes, label: array of largest errors}``; the error is the largest
        component difference up to the sign q ≡ −q.

    Examples
    --------
    >>> import numpy as np, rotlib as rl, rotlib.plot as rp
    >>> w = np.array([0, 0, 1.0])
    >>> ex = lambda t: rl.Quaternion.from_axis_angle(np.broadcast_to(w, (len(t), 3)), t)
    >>> e = rp.derivative_integration_errors(rl.Quaternion.identity(), lambda t: w, ex, 1.0,
    ...                                      [10, 20], {"exp": ("exp", False)})
    >>> bool(e["exp"].max() < 1e-14)
    True
    """
    out = {"h": np.array([t_end / n for n in n_steps])}
    for label, (method, normalize) in methods.items():
        errs = []
        for n in n_steps:
            t = np.linspace(0.0, t_end, n + 1)
            q = integrate_angular_velocity(q0, omega, t, method=method, normalize=normalize)
            ref = exact(t).array
            diff = np.minimum(np.abs(q.array - ref).max(-1), np.abs(q.array + ref).max(-1))
            errs.append(diff.max())
        out[label] = np.array(errs)
    return out


def plot_integration_errors(errors: dict, slopes: dict | None = None, ax=None, title=None):
    """Log-log plot of the largest error against the step size h, one line per integrator.

    Parameters
    ----------
    errors : dict
        As returned by :func:`derivative_integration_errors`.
    slopes : dict, optional
        ``{label: slope}`` written into the legend ("RK4, slope 4.0").

    Returns
    -------
    ax
    """
    if ax is None:
        _, ax = plt.subplots(figsize=(6.4, 4.0), layout="constrained")
    h = errors["h"]
    for n, (label, err) in enumerate((k, e) for k, e in errors.items() if k != "h"):
        name = label if not slopes or label not in slopes else f"{label}, slope {slopes[label]:.1f}"
        ax.loglog(h, err, label=name, lw=1.8, ms=5, **_integrator_style(label, n))
    ax.set_xticks(h, [f"{x:g}" for x in h])  # the step sizes themselves, not powers of ten
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.set_xlabel("step size h (s)")
    ax.set_ylabel("largest error of q")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=9)
    if title:
        ax.set_title(title, fontsize=10)
    return ax


def plot_norm_drift(t, norms: dict, title=None):
    r"""Two panels: :math:`|q|` along the integration (left) and :math:`\big||q| - 1\big|` on a
    log scale (right), one line per integrator (``norms``: ``{label: array like t}``).

    Returns
    -------
    (ax_left, ax_right)

    Examples
    --------
    >>> import matplotlib; matplotlib.use("Agg")
    >>> import numpy as np, rotlib.plot as rp
    >>> t = np.linspace(0, 1, 5)
    >>> left, right = rp.plot_norm_drift(t, {"Euler": 1 + t**2, "exp": np.ones(5)})
    >>> len(left.get_lines()), len(right.get_lines())
    (2, 1)
    """
    tt = v.as_float_array(t, "t")
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9.6, 3.6), layout="constrained")
    for k, (label, n) in enumerate(norms.items()):
        nn = v.as_float_array(n, label)
        style = _integrator_style(label, k)
        a1.plot(tt, nn, label=label, lw=1.8, color=style["color"], ls=style["ls"])
        dev = np.abs(nn - 1.0)
        if np.any(dev > 0):  # exactly 1 everywhere has nothing to show on a log scale
            keep = dev > 0
            a2.semilogy(
                tt[keep],
                dev[keep],
                style["marker"],
                ms=3,
                ls="none",
                label=label,
                color=style["color"],
            )
    a1.set_ylabel("|q|")
    a2.set_ylabel("| |q| − 1 |")
    for a in (a1, a2):
        a.set_xlabel("t (s)")
        a.grid(alpha=0.3)
    a1.legend(fontsize=9)
    if title:
        fig.suptitle(title, fontsize=10)
    return a1, a2
